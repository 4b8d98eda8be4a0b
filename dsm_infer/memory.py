"""Peak memory of the three graphs per padded pixel, and the largest tile that fits a memory budget.

A model's peak resident memory while it runs on an h x w window is close to linear in the window's area:
``fixed_bytes + bytes_per_px * h * w`` above the process's memory after loading the sessions. The two
numbers are measured by running the graphs on two windows of different area and reading the process's
peak RSS (Linux ``VmHWM``, reset through ``/proc/self/clear_refs``) — at export (stored in the graphs'
``dsm.memory`` metadata, see :func:`measure_model`) or, for graphs without it, once at load.

They depend on the backend (measured with dsm-fast: onnxruntime's CPU provider ~0.9 kB per padded pixel,
OpenVINO fp32 ~1.7 kB, OpenVINO bf16 ~1.1 kB). OpenVINO keeps the working memory of the largest shape it
has run until its session is released, so the *first* run at each window shape is what is measured,
and a budget that holds for the largest window holds for every later one.

``python -m dsm_infer.memory MODEL_DIR`` prints the measurement for every available backend as JSON.
"""

from __future__ import annotations

import json
import logging
import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from .errors import MemoryBudgetError

__all__ = ["MemoryBudgetError", "MemoryProfile", "measure", "measure_model", "window_budget_px"]

logger = logging.getLogger(__name__)

MB = 1 << 20
#: Bytes per padded image pixel held for a whole prediction besides the windows' own memory: the padded
#: uint8 pair (6), the blender's four maps and weight sum (20), the blended and the unpadded output maps
#: (16 + 16), and a few pairs of uint8 images in flight in folder mode (14).
IMAGE_BYTES_PER_PX = 72
#: Windows of the measurement, (h, w): two areas in a ratio of 3, large enough for the model's fixed costs
#: to show as the intercept, small enough to take well under a second with dsm-fast.
MEASURE_SHAPES = ((128, 384), (256, 576))


def _status_bytes(key: str) -> int | None:
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith(key + ":"):
                return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        return None
    return None


def rss_bytes() -> int | None:
    """The process's resident memory now (None where /proc is unavailable)."""
    return _status_bytes("VmRSS")


def peak_since_reset(fn: Callable[[], None]) -> int | None:
    """Run ``fn``; the process's peak resident memory during it, or None where it cannot be measured."""
    try:
        Path("/proc/self/clear_refs").write_text("5")  # resets VmHWM to the current RSS (Linux >= 4.0)
    except OSError:
        fn()
        return None
    fn()
    return _status_bytes("VmHWM")


@dataclass(frozen=True)
class MemoryProfile:
    """Peak memory of one window's run above the memory after loading: ``fixed_bytes + bytes_per_px * area``.

    Attributes:
        bytes_per_px: per padded window pixel.
        fixed_bytes: the intercept (compiled kernels, weights' working copies); >= 0.
        source: ``metadata`` or ``measured at load``.
    """

    bytes_per_px: float
    fixed_bytes: float
    source: str = "metadata"

    def window_bytes(self, area: int) -> float:
        return self.fixed_bytes + self.bytes_per_px * area

    def to_dict(self) -> dict[str, float]:
        return {"bytes_per_px": round(self.bytes_per_px, 1), "fixed_bytes": round(self.fixed_bytes)}


def measure(run_window: Callable[[int, int], None], baseline: int,
            shapes: tuple[tuple[int, int], ...] = MEASURE_SHAPES) -> MemoryProfile | None:
    """Measure a model's memory from the first runs at two window shapes, smaller first.

    Args:
        run_window: runs the three graphs on an (h, w) window.
        baseline: the process's resident memory after loading the sessions, bytes.
        shapes: the two windows.

    Returns:
        The profile, or None where peak memory cannot be read (not Linux).
    """
    (h0, w0), (h1, w1) = shapes
    p0 = peak_since_reset(lambda: run_window(h0, w0))
    p1 = peak_since_reset(lambda: run_window(h1, w1))
    if p0 is None or p1 is None:
        return None
    a0, a1 = h0 * w0, h1 * w1
    bpp = max((p1 - p0) / (a1 - a0), 1.0)
    fixed = max(p1 - baseline - bpp * a1, 0.0)
    return MemoryProfile(bytes_per_px=bpp, fixed_bytes=fixed, source="measured at load")


def window_budget_px(profile: MemoryProfile, budget_mb: int, baseline: int, image_px: int) -> int:
    """The largest window area (px) whose run keeps the process under ``budget_mb``.

    Args:
        profile: the model's memory on the backend in use.
        budget_mb: the budget, MB.
        baseline: resident memory after loading the sessions, bytes.
        image_px: padded pixels of the whole image (its buffers are held throughout).

    Returns:
        The area; <= 0 when not even the image's own buffers fit.
    """
    free = budget_mb * MB - baseline - IMAGE_BYTES_PER_PX * image_px - profile.fixed_bytes
    return int(math.floor(free / profile.bytes_per_px))


def measure_model(model_dir: Path, labels: tuple[str, ...] | None = None) -> dict[str, dict[str, float]]:
    """Measure a model folder on every available backend (or on ``labels``), each in a fresh engine.

    Meant to run in a process of its own (``python -m dsm_infer.memory``), so that no other allocation
    (e.g. PyTorch's during an export) moves the peak.
    """
    from .config import EngineConfig  # noqa: PLC0415
    from .engine import StereoEngine  # noqa: PLC0415
    from .providers import openvino_devices  # noqa: PLC0415

    if labels is None:
        labels = ("cpu-fp32",) + (("openvino-fp32", "openvino-bf16") if openvino_devices()[0] else ())
    out = {}
    for label in labels:
        provider, precision = label.split("-")
        engine = StereoEngine(EngineConfig(model_dir=model_dir, provider=provider, precision=precision))
        if engine.backend.label != label:
            continue
        profile = engine.measure_memory()
        if profile is not None:
            out[label] = profile.to_dict()
        del engine
    return out


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) not in (1, 2):
        print("usage: python -m dsm_infer.memory MODEL_DIR [LABEL,LABEL]", file=sys.stderr)
        return 2
    labels = tuple(args[1].split(",")) if len(args) == 2 else None
    print(json.dumps(measure_model(Path(args[0]), labels)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
