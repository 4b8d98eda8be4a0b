"""Stage 29 revisited after stage 33: the matching and SGBM at 2x, the refine graph at 1x, the 2x maps brought back by
blocks (``scaling.restore_blocks``, the matchability choosing inside an edge block) instead of by interpolation.

Modes, on the engine's ``auto`` backend: ``scale1``; ``all_2x`` (what ``auto`` runs on these pairs); ``hyb_interp``
(stage 29's last column: the initial disparity, matchability and uncertainty interpolated back, SGBM's 2x disparity
area-averaged); ``hyb_blocks`` (the initial disparity by blocks); ``hyb_blocks_sgbm`` (SGBM's 2x disparity by blocks
too). Held-out generated photo pairs (sharp and default rendering, 256x512, largest disparity <= 90 px; stage 29's
sets) and Motorcycle (a check): bad-2 % / EPE px pooled, the confidence's AUC over the optimal, seconds per set.

    PYTHONPATH=. python bench/analysis/stage29/hybrid_blocks_probe.py --pairs 32 \
        --json bench/results/default_model/analysis_stage29/hybrid_blocks_probe.json
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[3]
for p in (ROOT, ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from anisotropic_scale_probe import probe_sets  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from bench.analysis.stage33.block_restore_probe import Pooled  # noqa: E402
from dsm_infer import contract as C  # noqa: E402
from dsm_infer.classical.candidate import candidate  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.engine import StereoEngine  # noqa: E402
from dsm_infer.runtime.padding import Padder  # noqa: E402
from dsm_infer.runtime.scaling import resize_views, restore_blocks, restore_map  # noqa: E402

SCALE = 0.5


def hybrid(engines, left, right, initial_blocks: bool, sgbm_blocks: bool):
    """Disparity and confidence: the initial and matchability graphs and SGBM on the pair enlarged 2x, the refine
    graph at the input's size on their maps brought back."""
    hw = left.shape[:2]
    lv, rv = resize_views(left, right, SCALE)
    net = engines["1x_norefine"].predict(lv, rv)  # the enlarged pair's maps at its own size
    m = net.matchability
    d = restore_blocks(net.initial, m, hw, SCALE)[0] if initial_blocks else restore_map(net.initial, hw, SCALE)
    cand, valid = candidate(lv, rv, net.initial)
    if sgbm_blocks:
        c = restore_blocks(cand.astype(np.float32), m, hw, SCALE)[0]
    else:
        c = cv2.resize(cand, (hw[1], hw[0]), interpolation=cv2.INTER_AREA) * np.float32(SCALE)
    v = (cv2.resize(valid.astype(np.float32), (hw[1], hw[0]), interpolation=cv2.INTER_AREA) > 0.5).astype(np.float32)
    pad = Padder(hw, multiple=C.STRIDE, mode="edge")
    maps = [x.astype(np.float32) for x in (d, restore_map(m, hw, 1.0), restore_map(net.uncertainty, hw, SCALE), c, v)]
    lp, rp, dp, mp, up, cp, vp = pad.pad(left, right, *maps)
    out = engines["1x"]._run(lp, rp, {}, first={"initial": dp, "matchability": mp, "uncertainty": up},
                             classical={C.SGBM: cp, C.SGBM_VALID: vp, C.SGBM_RIGHT: 0 * vp, C.SGBM_RIGHT_VALID: 0 * vp})
    return pad.unpad(out["disparity"]), pad.unpad(out["confidence"])


MODES = {"scale1": lambda e, l, r: (lambda x: (x.disparity, x.confidence))(e["1x"].predict(l, r)),
         "all_2x": lambda e, l, r: (lambda x: (x.disparity, x.confidence))(e["2x"].predict(l, r)),
         "hyb_interp": lambda e, l, r: hybrid(e, l, r, False, False),
         "hyb_blocks": lambda e, l, r: hybrid(e, l, r, True, False),
         "hyb_blocks_sgbm": lambda e, l, r: hybrid(e, l, r, True, True)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pairs", type=int, default=32)
    ap.add_argument("--max-disparity", type=float, default=90.0)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    sets = probe_sets(args.pairs, args.max_disparity)
    engines = {"1x": StereoEngine(EngineConfig(scale="1x")), "2x": StereoEngine(EngineConfig(scale="2x")),
               "1x_norefine": StereoEngine(EngineConfig(scale="1x", refine=False))}
    out: dict = {"pairs": {k: len(v) for k, v in sets.items()}, "backend": engines["1x"].backend.label, "rows": {}}
    for name, pairs in sets.items():
        for mode, fn in MODES.items():
            pooled, sec = Pooled(), 0.0
            for left, right, gt, valid in pairs:
                t0 = time.perf_counter()
                d, c = fn(engines, left, right)
                sec += time.perf_counter() - t0
                pooled.add(d, gt, valid, c)
            out["rows"][f"{name}/{mode}"] = r = {**pooled.result(), "seconds": round(sec, 2)}
            print(f"{name:12s} {mode:16s} bad-2 {r['bad2']:6.2f} EPE {r['epe']:.3f} ratio {r['auc_ratio']:.2f} "
                  f"{sec:.1f} s", flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
