"""Stage 33 probe: at the input's size, a pixel whose neighbourhood spans a depth edge takes the value of its most
confident neighbour (the block restore's rule applied to every pixel, not only to enlarged blocks).

Through the engine on ``auto``'s backend at ``--scale`` (1 or auto, the block restore included), held-out generated
photo pairs ``--first``..``--last`` (sharp and default rendering, 256x512) and Motorcycle (a check): a pixel whose
3x3 (``snap3``) or 1x3 (``snapH``) neighbourhood spans more than ``t`` px takes the value of the neighbourhood's most
confident pixel, its confidence the neighbourhood's lowest (``cmin3``: that confidence alone). bad-2 / EPE pooled,
the confidence's AUC over the optimal (mean curve) and its absolute AUC.

    PYTHONPATH=. python bench/analysis/stage33/edge_snap_probe.py --scale 1 \
        --json bench/results/default_model/analysis_stage33/edge_snap_scale1.json
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[3]
for p in (ROOT, ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from anisotropic_scale_probe import probe_sets  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from bench.analysis.stage33.block_restore_probe import Pooled  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.engine import StereoEngine  # noqa: E402


def neighbours(a: np.ndarray, rows: int) -> np.ndarray:
    """(K, H, W): ``a`` shifted over a ``rows`` x 3 neighbourhood (edges replicated)."""
    r = rows // 2
    p = np.pad(a, ((r, r), (1, 1)), mode="edge")
    h, w = a.shape
    return np.stack([p[r + dy:r + dy + h, 1 + dx:1 + dx + w] for dy in range(-r, r + 1) for dx in (-1, 0, 1)])


def snap(d: np.ndarray, c: np.ndarray, rows: int, t: float) -> tuple[np.ndarray, np.ndarray]:
    ds, cs = neighbours(d, rows), neighbours(c, rows)
    surest = np.take_along_axis(ds, cs.argmax(axis=0)[None], axis=0)[0]
    return np.where(ds.max(axis=0) - ds.min(axis=0) > t, surest, d), cs.min(axis=0)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scale", default="1")
    ap.add_argument("--first", type=int, default=0)
    ap.add_argument("--last", type=int, default=32)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    sets = probe_sets(args.last, 1e9)
    engine = StereoEngine(EngineConfig(scale=args.scale))
    out: dict = {"scale": args.scale, "backend": engine.backend.label, "first": args.first, "last": args.last,
                 "sets": {}}
    for name in ("motorcycle", "photo_sharp", "photo"):
        pairs = sets[name] if name == "motorcycle" else sets[name][args.first:args.last]
        acc: dict[str, Pooled] = {}
        for left, right, gt, valid in pairs:
            r = engine.predict(left, right)
            d, c = r.disparity, r.confidence
            cands = {"shipped": (d, c), "cmin3": (d, neighbours(c, 3).min(axis=0))}
            for t in (2.0, 4.0):
                cands[f"snap3_t{t:g}"] = snap(d, c, 3, t)
                cands[f"snapH_t{t:g}"] = snap(d, c, 1, t)
            for k, (dd, cc) in cands.items():
                acc.setdefault(k, Pooled()).add(dd, gt, valid, cc)
        rows = {k: a.result() for k, a in acc.items()}
        out["sets"][name] = rows
        print(name, json.dumps(rows), flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
