"""Write the golden outputs of the shipped default model (``tests/golden/default_model.npz``).

A fixed tiny pair (a 64x128 crop of ``examples/``) goes through the engine with the default
``EngineConfig`` on onnxruntime's own CPU provider in fp32 (:data:`CONFIG`: the one backend every install
has, so the file does not depend on which plugins this machine has); every map is kept on a coarse grid (every ``STEP``-th pixel) plus its full-resolution
mean, so the file stays a few KB. ``tests/test_golden.py`` compares the current outputs with it. Rerun
this script when the shipped model changes on purpose::

    python tests/golden/make_golden.py
"""

from __future__ import annotations

import hashlib
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))  # this checkout's dsm_infer and weights, not an installed copy
GOLDEN = Path(__file__).resolve().parent / "default_model.npz"
#: The crop of examples/left.png and examples/right.png: rows, columns (a multiple of 32 each, no padding).
CROP = (slice(128, 192), slice(256, 384))
#: Keep every STEP-th pixel of each map (in both directions).
STEP = 8
MAPS = ("disparity", "initial", "matchability", "uncertainty", "confidence")
#: The engine settings of the golden run: the defaults, on the reference backend.
CONFIG = {"provider": "cpu", "precision": "fp32"}


def golden_pair() -> tuple[np.ndarray, np.ndarray]:
    """The fixed tiny pair: (64, 128, 3) uint8 BGR crops of the example pair."""
    from dsm_infer.io.imageio import read_image

    return tuple(np.ascontiguousarray(read_image(ROOT / "examples" / f"{side}.png")[CROP])
                 for side in ("left", "right"))


def model_digest(model_dir: Path) -> str:
    """SHA-256 over the three graphs, to tell a changed model from changed outputs."""
    from dsm_infer.contract import GRAPHS

    h = hashlib.sha256()
    for spec in GRAPHS:
        h.update((model_dir / spec.filename).read_bytes())
    return h.hexdigest()


def golden_outputs() -> dict[str, np.ndarray]:
    """The shipped model's outputs on :func:`golden_pair`, reduced as stored in the golden file."""
    from dsm_infer.config import EngineConfig
    from dsm_infer.engine import StereoEngine

    config = EngineConfig(**CONFIG)
    result = StereoEngine(config).predict(*golden_pair())
    out: dict[str, np.ndarray] = {"model_sha256": np.array(model_digest(config.resolved_model_dir))}
    for name in MAPS:
        full = getattr(result, name)
        if full is None:  # a model without a confidence stage
            continue
        out[name] = np.ascontiguousarray(full[::STEP, ::STEP], dtype=np.float32)
        out[f"{name}_mean"] = np.float64(full.mean(dtype=np.float64))
    return out


def main() -> int:
    np.savez_compressed(GOLDEN, **golden_outputs())
    print(f"wrote {GOLDEN} ({GOLDEN.stat().st_size} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
