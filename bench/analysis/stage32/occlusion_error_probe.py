"""Stage 32 probe: where the left-only pixels' error sits after the occlusion refill, and what a better fill could win.

Through the engine on ``auto``'s backend (refill off), at ``--scale`` 1 or ``auto``, on held-out generated photo
pairs (sharp and default rendering, 256x512) and Motorcycle (a check), with the refill redone in numpy
(:mod:`dsm_infer.classical.occlusion`, the graph's twin). Pixels are split by the truth into left-only (hidden from
the right camera by a nearer pixel: ``models.confidence.occlusion_margin`` of the true disparity >= 0), the left band
the right view does not reach (``x < d``), and the rest; every figure is a share (%) of the set's valid pixels:
bad-2 per part before and after the refill, the left-only pixels the check finds, and fills with the left-only mask
known exactly: the devkit's fill from the network's values (``oracle_detect``), the devkit's fill from the *true*
disparity of the visible pixels (``oracle_truth_fill``), and per-run constant or linear fills from the background's
side (``*_const``, ``*_linear_k``: a least-squares line over the ``k`` visible pixels before the run).

    PYTHONPATH=. python bench/analysis/stage32/occlusion_error_probe.py --pairs 16 --scale 1 \
        --json bench/results/default_model/analysis_stage32/occlusion_error_scale1.json
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import torch

ROOT = Path(__file__).resolve().parents[3]
for p in (ROOT, ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from anisotropic_scale_probe import probe_sets  # noqa: E402
from dsm_infer.classical.fill import interpolate_background  # noqa: E402
from dsm_infer.classical.occlusion import inconsistent, refill_occluded, right_view_disparity  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.engine import StereoEngine  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from models.confidence import occlusion_margin  # noqa: E402


def fill_runs(d: np.ndarray, bad: np.ndarray, usable: np.ndarray, k: int = 8, linear: bool = False) -> np.ndarray:
    """``d`` with each row's runs of ``bad`` pixels filled from the lower of the two ends (pixels that are not bad and
    ``usable``; one end where the other is the image border): that end's value, or (``linear``) a least-squares line
    over the ``k`` usable pixels beyond it, slope clipped to +-1, not above the higher end."""
    out = d.copy()
    h, w = d.shape
    for y in range(h):
        b = bad[y] | ~usable[y]
        if not bad[y].any():
            continue
        row = d[y]
        edges = np.flatnonzero(np.diff(np.concatenate([[0], b.astype(np.int8), [0]])))
        for a, e in zip(edges[::2], edges[1::2]):
            la, rb = a - 1, e
            has_l, has_r = la >= 0, rb < w
            if not (has_l or has_r):
                continue
            left_side = (row[la] <= row[rb]) if has_l and has_r else has_l
            x0 = la if left_side else rb
            xs = np.arange(a, e)
            fill = np.full(xs.shape, row[x0], np.float32)
            if linear:
                seg = np.arange(max(0, la - k + 1), la + 1) if left_side else np.arange(rb, min(w, rb + k))
                seg = seg[~b[seg]]
                if seg.size >= 3:
                    s = float(np.clip(np.polyfit(seg, row[seg], 1)[0], -1, 1))
                    fill = row[x0] + s * (xs - x0)
                    if has_l and has_r:
                        fill = np.minimum(fill, max(row[la], row[rb]))
            out[y, a:e] = np.where(bad[y, a:e], np.maximum(fill, 0), row[a:e])
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pairs", type=int, default=16)
    ap.add_argument("--scale", default="1")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    sets = probe_sets(args.pairs, 1e9)
    engine = StereoEngine(EngineConfig(scale=args.scale))
    out: dict = {"scale": args.scale, "backend": engine.backend.label,
                 "pairs": {k: len(v) for k, v in sets.items()}, "sets": {}}
    for name in ("motorcycle", "photo_sharp", "photo"):
        acc: dict[str, float] = {}

        def add(key: str, value) -> None:
            acc[key] = acc.get(key, 0.0) + float(value)

        for left, right, gt, valid in sets[name]:
            d0 = engine.predict(left, right).disparity
            occ = (occlusion_margin(torch.from_numpy(gt)[None, None], 128)[0, 0].numpy() >= 0) & valid
            band = (np.arange(gt.shape[1])[None] - gt < 0) & valid & ~occ
            rest = valid & ~occ & ~band
            dr, vr = right_view_disparity(left, right, d0)
            d1, refilled = refill_occluded(d0, dr, vr)
            found = inconsistent(d0, dr, vr)

            def bad(x, part):
                return int(((np.abs(x - gt) > 2) & part).sum())

            add("valid", valid.sum())
            add("left_only", occ.sum())
            add("band", band.sum())
            for tag, x in (("before", d0), ("refill", d1)):
                add(f"bad_{tag}", bad(x, valid))
                add(f"left_only_bad_{tag}", bad(x, occ))
                add(f"band_bad_{tag}", bad(x, band))
                add(f"rest_bad_{tag}", bad(x, rest))
            add("left_only_found", (found & occ).sum())
            add("visible_found", (found & ~occ & valid).sum())
            add("left_only_bad_refill_not_found", bad(d1, occ & ~refilled))
            truth_fill = interpolate_background(np.where(occ, -1, gt).astype(np.float32), valid & ~occ)
            net_fill = interpolate_background(d0, ~occ)
            add("left_only_bad_oracle_detect", bad(np.where(occ & (net_fill >= 0), net_fill, d0), occ))
            add("left_only_bad_oracle_truth_fill", bad(np.where(occ & (truth_fill >= 0), truth_fill, d0), occ))
            usable = valid & ~occ
            for src, base in (("truth", gt.astype(np.float32)), ("network", d0)):
                add(f"left_only_bad_{src}_const", bad(fill_runs(base, occ, usable), occ))
                for k in (4, 8, 16):
                    add(f"left_only_bad_{src}_linear_k{k}", bad(fill_runs(base, occ, usable, k, True), occ))
            add("bad_found_const", bad(fill_runs(d0, found, np.ones_like(found)), valid))
            add("bad_found_linear_k8", bad(fill_runs(d0, found, np.ones_like(found), 8, True), valid))
        n = acc.pop("valid")
        out["sets"][name] = {k: round(100 * v / n, 2) for k, v in acc.items()}
        print(name, json.dumps(out["sets"][name]), flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
