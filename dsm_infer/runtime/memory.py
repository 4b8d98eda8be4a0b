"""Peak memory of the three graphs per padded pixel, and the largest tile that fits a memory budget.

A model's peak resident memory while it runs on an h x w window is close to linear in the window's area:
``fixed_bytes + bytes_per_px * h * w`` above the process's memory after loading the sessions. The two
numbers are measured by running the graphs on a few windows of different area (:data:`MEASURE_SHAPES`) and
reading the process's peak RSS (Linux ``VmHWM``, reset through ``/proc/self/clear_refs``), as a line on or
above every measured window — at export (stored in the graphs' ``dsm.memory`` metadata, each backend measured
in a process of its own, see :mod:`export.measure_memory`) or, for graphs without it, once at load — and windows
are planned :data:`FIT_MARGIN` above that line.

They depend on the backend (measured with dsm-fast: onnxruntime's CPU provider ~0.9 kB per padded pixel,
OpenVINO fp32 ~1.7 kB, OpenVINO bf16 ~1.1 kB). OpenVINO keeps the working memory of the largest shape it
has run until its session is released, so the *first* run at each window shape is what is measured,
and a budget that holds for the largest window holds for every later one.

The same windows are then run once more in the *strip mode* (freed heap pages handed back before each
graph, :func:`release_free_memory`) to fit three phases separately (:data:`PHASES`): the initial and refine
graphs' peak, what is held when the matchability graph starts, and that graph's own working memory. Where a
variant's matchability graph holds a full-resolution volume (``dsm-light``, ``dsm``: 192 bins x 4 bytes per
pixel and more), it sets the whole run's peak; on onnxruntime's CPU provider the engine can then run that
graph in horizontal strips (:func:`strip_rows`) and size its windows by the other phases
(``window_budget_px(..., strips=True)``), which makes the windows larger and their overlapping context a
smaller share of the work.

This module measures nothing by itself and knows no engine: :func:`measure` takes the run to measure as a
callable (the engine's ``measure_memory``), so the engine imports it and not the reverse.
"""

from __future__ import annotations

import ctypes
import functools
import logging
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from ..errors import MemoryBudgetError

__all__ = ["FIT_MARGIN", "MemoryBudgetError", "MemoryProfile", "free_bytes", "measure", "strip_rows",
           "window_budget_px"]

logger = logging.getLogger(__name__)

MB = 1 << 20
#: Bytes per padded image pixel held for a whole prediction besides the windows' own memory: the padded
#: uint8 pair (6), the blender's four maps and weight sum (20), the blended and the unpadded output maps
#: (16 + 16), and a few pairs of uint8 images in flight in folder mode (14).
IMAGE_BYTES_PER_PX = 72
#: Windows of the measurement, (h, w): the two smaller for the model's fixed costs, the largest (10.7x the first)
#: for the slope that windows many times larger extrapolate. With the two smaller alone (until 2026-12-23) windows
#: of 0.3-1.5 MP peaked 1.04-1.14x above the line (``bench/memory_fit.py``).
MEASURE_SHAPES = ((128, 384), (256, 576), (512, 1024))
#: Runs per measured window at export on onnxruntime's CPU provider, the highest peak kept: its peak varied by up
#: to ~20 % between processes (512x1024: 361-450 MB above the baseline in three measurements). OpenVINO's windows
#: and a measurement at load (graphs without the metadata) run once.
MEASURE_REPEATS = 2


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


@functools.lru_cache(maxsize=1)
def _malloc_trim() -> Callable[[int], int] | None:
    try:
        return ctypes.CDLL(None).malloc_trim  # glibc
    except (OSError, AttributeError):
        return None


def release_free_memory() -> None:
    """Hand the C heap's free pages back to the system (glibc ``malloc_trim``; a no-op elsewhere).

    onnxruntime (arena off) frees a graph's tensors when its run ends, but glibc keeps freed chunks below its
    mmap threshold resident, so a process's RSS after a graph is about half that graph's peak. The strip
    mode trims between graphs so that each one's peak is what it needs on top of the live tensors.
    """
    trim = _malloc_trim()
    if trim is not None:
        trim(0)


def peak_since_reset(fn: Callable[[], None]) -> int | None:
    """Run ``fn``; the process's peak resident memory during it, or None where it cannot be measured."""
    try:
        Path("/proc/self/clear_refs").write_text("5")  # resets VmHWM to the current RSS (Linux >= 4.0)
    except OSError:
        fn()
        return None
    fn()
    return _status_bytes("VmHWM")


#: With strips, the planner sizes windows so that the matchability graph can still run on strips of at least
#: this share of a window's area (halos included), which bounds the strips' extra work.
MIN_STRIP_FRACTION = 0.5
#: The phases of one window's run that :func:`measure` fits: the peak of the initial and the refine graph
#: (``other``), the resident memory when the matchability graph starts (``held``) and that graph's own
#: working memory above it, per pixel of the rows it is given (``match``).
PHASES = ("other", "held", "match")


@dataclass(frozen=True)
class MemoryProfile:
    """Peak memory of one window's run above the memory after loading: ``fixed_bytes + bytes_per_px * area``.

    Attributes:
        bytes_per_px: per padded window pixel.
        fixed_bytes: the intercept (compiled kernels, weights' working copies); >= 0.
        source: ``metadata`` or ``measured at load``.
        phases: the same kind of fit per phase of the run (:data:`PHASES`), where measured; with them the
            engine can run the matchability graph in strips and size windows by the other phases.
    """

    bytes_per_px: float
    fixed_bytes: float
    source: str = "metadata"
    phases: dict[str, "MemoryProfile"] | None = None

    def _pieces(self, strips: bool) -> list[tuple[float, float]]:
        """(fixed, per px) of the linear parts whose maximum is a window's peak."""
        if not (strips and self.phases):
            return [(self.fixed_bytes, self.bytes_per_px)]
        other, held, match = (self.phases[p] for p in PHASES)
        return [(other.fixed_bytes, other.bytes_per_px),
                (held.fixed_bytes + match.fixed_bytes, held.bytes_per_px + MIN_STRIP_FRACTION * match.bytes_per_px)]

    def window_bytes(self, area: int, strips: bool = False) -> float:
        """Peak bytes of a window of ``area`` px; ``strips``: with the matchability graph in strips."""
        return max(f + b * area for f, b in self._pieces(strips))

    def to_dict(self) -> dict:
        out = {"bytes_per_px": round(self.bytes_per_px, 1), "fixed_bytes": round(self.fixed_bytes)}
        if self.phases:
            out["phases"] = {k: v.to_dict() for k, v in self.phases.items()}
        return out

    @classmethod
    def from_dict(cls, d: dict, source: str = "metadata") -> "MemoryProfile":
        phases = d.get("phases")
        return cls(float(d["bytes_per_px"]), float(d["fixed_bytes"]), source,
                   {k: cls.from_dict(v, source) for k, v in phases.items()} if phases else None)


def _envelope(points: list[tuple[int, float]], offset: float, floor: float = 1.0) -> MemoryProfile:
    """A line over (area, bytes) points, less ``offset``: its slope through the two largest windows (>= ``floor``,
    what extrapolates to larger ones), its intercept the least that puts every point on or under it (>= 0)."""
    (a0, q0), (a1, q1) = sorted(points)[-2:]
    bpp = max((q1 - q0) / (a1 - a0), floor)
    fixed = max(max(q - offset - bpp * a for a, q in points), 0.0)
    return MemoryProfile(bytes_per_px=bpp, fixed_bytes=fixed, source="measured at load")


def measure(run_window: Callable[[int, int, bool], dict[str, int] | None], baseline: int,
            shapes: tuple[tuple[int, int], ...] | None = None, repeats: int = 1) -> MemoryProfile | None:
    """Measure a model's memory from runs at a few window shapes, smaller first.

    Args:
        run_window: ``run_window(h, w, trim)`` runs the three graphs on an (h, w) window (with
            :func:`release_free_memory` before each graph where ``trim``) and returns the process's resident
            memory per phase, bytes: ``initial``, ``matchability`` and ``refine`` (each graph's peak, see
            :func:`peak_since_reset`) and ``held`` (before the matchability graph); None where peak memory
            cannot be read.
        baseline: the process's resident memory after loading the sessions, bytes.
        shapes: the windows, at least two of different areas (None: :data:`MEASURE_SHAPES`).
        repeats: runs per window and mode; each phase's highest peak counts (:data:`MEASURE_REPEATS` at export).

    Returns:
        The profile: the whole run's peak from untrimmed runs (the first at each shape, as a plain run goes),
        and :data:`PHASES` from trimmed ones (as the strip mode runs), each a line on or above every measured
        window (:func:`_envelope`); None where peak memory cannot be read (not Linux).
    """
    shapes = MEASURE_SHAPES if shapes is None else shapes
    plain = [[run_window(h, w, False) for _ in range(repeats)] for h, w in shapes]
    trimmed = [[run_window(h, w, True) for _ in range(repeats)] for h, w in shapes]
    if not all(r for runs in plain + trimmed for r in runs):
        return None
    areas = [h * w for h, w in shapes]

    def fit(per_shape: list[list[dict[str, int]]], key: Callable[[dict[str, int]], float], offset: float,
            floor: float = 1.0) -> MemoryProfile:
        return _envelope([(a, max(key(r) for r in runs)) for a, runs in zip(areas, per_shape)], offset, floor)

    whole = fit(plain, lambda r: max(r["initial"], r["matchability"], r.get("refine", 0)), baseline)
    phases = {"other": fit(trimmed, lambda r: max(r["initial"], r.get("refine", 0)), baseline),
              "held": fit(trimmed, lambda r: r["held"], baseline, floor=0.0),
              "match": fit(trimmed, lambda r: max(r["matchability"] - r["held"], 0), 0.0)}
    return MemoryProfile(bytes_per_px=whole.bytes_per_px, fixed_bytes=whole.fixed_bytes,
                         source="measured at load", phases=phases)


#: A window's peak over its profile's line, at most, in a process other than the one that measured it: with each
#: backend measured in a process of its own (:mod:`export.measure_memory`), the line over three windows and each
#: window's higher of two runs (:func:`measure`), windows of 49k-1.54M px then peaked at most 1.035x above it on
#: OpenVINO and 1.07x (9 MB, a small window) on the CPU provider (the shipped dsm-fast, ``bench/memory_fit.py``,
#: 2026-12-23, ``bench/results/memory_fit_amd.json``;
#: before, a two-window line measured after other backends in one process was up to 1.35x under, and Motorcycle
#: enlarged 2x, planned as one window at the default budget's edge, peaked at 2,071-2,119 MB against 2,048).
#: Every window is planned as if its peak were this much higher.
FIT_MARGIN = 1.05


def free_bytes(budget_mb: int, baseline: int, image_px: int) -> float:
    """What a ``budget_mb`` budget leaves for the windows once loaded (``baseline``) with an image's buffers, in
    the profile's units: the bytes its line may predict for them (the real bytes over :data:`FIT_MARGIN`)."""
    return (budget_mb * MB - baseline - IMAGE_BYTES_PER_PX * image_px) / FIT_MARGIN


def window_budget_px(profile: MemoryProfile, budget_mb: int, baseline: int, image_px: int,
                     strips: bool = False) -> int:
    """The largest window area (px) whose run keeps the process under ``budget_mb``.

    Args:
        profile: the model's memory on the backend in use.
        budget_mb: the budget, MB.
        baseline: resident memory after loading the sessions, bytes.
        image_px: padded pixels of the whole image (its buffers are held throughout).
        strips: the matchability graph runs in strips (:func:`strip_rows`), so only the other phases and the
            smallest strips it allows bound the window; needs ``profile.phases``.

    Returns:
        The area; <= 0 when not even the image's own buffers fit.
    """
    free = free_bytes(budget_mb, baseline, image_px)
    whole = int(math.floor((free - profile.fixed_bytes) / profile.bytes_per_px))
    if not (strips and profile.phases):
        return whole
    return max(whole, int(math.floor(min((free - f) / b for f, b in profile._pieces(True)))))


def strip_rows(profile: MemoryProfile, free: float, hw: tuple[int, int], halo: int, multiple: int) -> int | None:
    """Rows each matchability strip keeps, so that its run fits ``free`` bytes beside what the window holds.

    Args:
        profile: with ``phases``.
        free: bytes the budget leaves for a window (:func:`free_bytes`).
        hw: (h, w) of the window.
        halo: context rows above and below each strip.
        multiple: strip heights and origins are multiples of this.

    Returns:
        None when the whole window fits in one run; else the kept rows per strip (a multiple of ``multiple``,
        at least one ``multiple``).
    """
    if not profile.phases:
        return None
    h, w = hw
    held, match = profile.phases["held"], profile.phases["match"]
    area = (free - held.fixed_bytes - held.bytes_per_px * h * w - match.fixed_bytes) / match.bytes_per_px
    if area >= h * w:
        return None
    rows = (int(area // w) - 2 * halo) // multiple * multiple
    return max(rows, multiple) if rows < h else None
