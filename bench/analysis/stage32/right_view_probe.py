"""Stage 32 probe: cheaper right views for the occlusion refill, and the refill gated or marked instead of applied.

Through the engine on ``auto``'s backend, the shipped model folder, held-out generated photo pairs (sharp and default
rendering, 256x512) and Motorcycle (a check), at scale 1 and ``auto``; bad-2 / EPE pooled and the confidence's bad-2
sparsification AUC over the optimal (mean curve over a set's pairs). With ``--fill-occlusions`` on, the refine
graph's right-view inputs come from:

- ``mirror``: SGBM on the mirrored pair (what ships, one more SGBM pass);
- ``warp``: SGBM's left disparity (its valid pixels) forward-warped to the right view, the largest disparity
  winning where several land on one column (occlusion order), no second SGBM pass; ``warp_gap``: the same with
  one-pixel holes between two landed columns closed by the larger of them;
- ``union``: the mirrored pass where it is valid, the warp elsewhere.

``--mark`` instead keeps the refill off and multiplies the confidence of the pixels the check finds (numpy, the
mirrored pass) by 1e-3, 0.1 and 0.5: whether ranking them last helps the confidence.

    PYTHONPATH=. python bench/analysis/stage32/right_view_probe.py --pairs 32 \
        --json bench/results/default_model/analysis_stage32/right_view_probe.json
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[3]
for p in (ROOT, ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from anisotropic_scale_probe import probe_sets  # noqa: E402
from bench.analysis.stage30.refill_graph_ab import score  # noqa: E402
from dsm_eval.confidence import mean_sparsification, sparsify  # noqa: E402
from dsm_infer import contract as C  # noqa: E402
from dsm_infer import engine as E  # noqa: E402
from dsm_infer.classical.candidate import candidate  # noqa: E402
from dsm_infer.classical.occlusion import inconsistent, right_view_disparity  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402

SOURCES = ("mirror", "warp", "warp_gap", "union")
MARKS = (1e-3, 0.1, 0.5)


def warped_right_view(d: np.ndarray, valid: np.ndarray, close_gaps: bool) -> tuple[np.ndarray, np.ndarray]:
    """The right view's disparity from a left one: each valid left pixel lands on right column ``x - round(d)``, the
    largest disparity kept (a nearer surface hides a farther one); (disparity, valid) (H, W)."""
    h, w = d.shape
    xs = np.arange(w, dtype=np.int64)[None, :] - np.rint(d).astype(np.int64)
    ok = valid & (xs >= 0) & (xs < w)
    flat = (np.arange(h, dtype=np.int64)[:, None] * w + xs)[ok]
    out = np.full(h * w, -1.0, np.float32)
    np.maximum.at(out, flat, d[ok].astype(np.float32))
    out = out.reshape(h, w)
    if close_gaps:
        lft = np.pad(out, ((0, 0), (1, 0)), constant_values=-1)[:, :-1]
        rgt = np.pad(out, ((0, 0), (0, 1)), constant_values=-1)[:, 1:]
        out = np.where((out < 0) & (lft >= 0) & (rgt >= 0), np.maximum(lft, rgt), out)
    v = out >= 0
    return np.where(v, out, 0).astype(np.float32), v


class RightViewSource:
    """Replaces the engine's classical maps so that the right view comes from ``self.mode``."""

    def __init__(self):
        self.mode = "mirror"
        self._orig = E.window_maps

    def __call__(self, names, left, right, hint, threads=0, right_view=True):
        if self.mode == "mirror" or C.SGBM_RIGHT not in names or not right_view:
            return self._orig(names, left, right, hint, threads, right_view)
        if self.mode == "union":
            out = self._orig(names, left, right, hint, threads, right_view)
            d, v = warped_right_view(out[C.SGBM], out[C.SGBM_VALID] > 0.5, True)
            mv = out[C.SGBM_RIGHT_VALID] > 0.5
            out[C.SGBM_RIGHT] = np.where(mv, out[C.SGBM_RIGHT], d).astype(np.float32)
            out[C.SGBM_RIGHT_VALID] = (mv | v).astype(np.float32)
            return out
        out = {}
        out[C.SGBM], out[C.SGBM_VALID] = candidate(left, right, hint, threads)
        d, v = warped_right_view(out[C.SGBM], out[C.SGBM_VALID] > 0.5, self.mode == "warp_gap")
        out[C.SGBM_RIGHT], out[C.SGBM_RIGHT_VALID] = d, v.astype(np.float32)
        return out


def marked(engine, pairs) -> dict:
    """The refill off; the confidence of the pixels the left-right check finds scaled by each of MARKS."""
    curves: dict[str, list] = {"shipped": [], **{f"x{m:g}": [] for m in MARKS}}
    for left, right, gt, valid in pairs:
        r = engine.predict(left, right)
        dr, vr = right_view_disparity(left, right, r.disparity)
        found = inconsistent(r.disparity, dr, vr)
        truth = np.where(valid, gt, np.nan)
        curves["shipped"].append(sparsify(r.disparity, truth, valid, r.confidence))
        for m in MARKS:
            curves[f"x{m:g}"].append(sparsify(r.disparity, truth, valid, np.where(found, r.confidence * m,
                                                                                     r.confidence)))
    out = {}
    for k, v in curves.items():
        s = mean_sparsification(v)
        out[k] = {"auc_ratio": round(s.auc / s.optimal, 4), "auc": round(s.auc, 5)}
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pairs", type=int, default=32)
    ap.add_argument("--mark", action="store_true")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    sets = probe_sets(args.pairs, 1e9)
    parts = {k: sets[k] for k in ("motorcycle", "photo_sharp", "photo")}
    source = RightViewSource()
    E.window_maps = source
    out: dict = {"pairs": {k: len(v) for k, v in parts.items()}, "rows": {}}
    for scale in ("1", "auto"):
        engine = E.StereoEngine(EngineConfig(scale=scale, fill_occlusions=not args.mark))
        out["backend"] = engine.backend.label
        for mode in (("mark",) if args.mark else SOURCES):
            source.mode = "mirror" if args.mark else mode
            for part, pairs in parts.items():
                t = time.perf_counter()
                row = marked(engine, pairs) if args.mark else score(engine, pairs)
                if not args.mark:
                    row["seconds_per_pair"] = (time.perf_counter() - t) / len(pairs)
                out["rows"][f"{part}/{scale}/{mode}"] = row
                print(f"{part:12s} {scale:4s} {mode:9s}", json.dumps(row), flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
