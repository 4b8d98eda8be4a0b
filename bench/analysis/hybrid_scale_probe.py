"""Where does the 2x enlargement pay: in the matching, in SGBM, or also in the refine graph? A weight-free probe.

``--scale auto`` runs small pairs enlarged 2x: all three graphs (and SGBM, the fusion stage's candidate) see four
times the pixels. This runs, on the same pairs: (a) the pair at scale 1; (b) everything at 2x (what ``auto`` did on
them up to stage 28); (c) the initial and matchability graphs at 2x, their maps brought back to the input's size
(``restore_map``), SGBM and the refine graph (CSPN, fusion, re-match, confidence) at scale 1 on the original views;
(d) as (c) with SGBM run on the enlarged pair and its disparity brought back (area), its validity where more than
half the enlarged pixels were valid. Held-out generated photo pairs (sharp and default rendering, 256x512, largest
disparity <= ``--max-disparity`` px so a 2x enlargement stays within the network's range) and Motorcycle (a check).
bad-2 % and EPE pooled over each set's pixels, and the seconds per set, on the engine's ``auto`` backend
(``--precision``).

    PYTHONPATH=. python bench/analysis/hybrid_scale_probe.py --pairs 32 \
        --json bench/results/default_model/analysis_stage29/hybrid_scale_probe.json
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[2]
for p in (ROOT, ROOT / "bench", ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from anisotropic_scale_probe import probe_arguments, probe_sets, write_report  # noqa: E402
from dsm_infer import contract as C  # noqa: E402
from dsm_infer.classical.candidate import candidate  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.engine import StereoEngine  # noqa: E402
from dsm_infer.runtime.padding import Padder  # noqa: E402
from dsm_infer.runtime.scaling import resize_views  # noqa: E402

MODES = ("scale1", "all_2x", "match_2x_refine_1x", "match_sgbm_2x_refine_1x")
SCALE = 0.5


def refine_at_input(engine: StereoEngine, first, left, right, sgbm_enlarged: bool) -> np.ndarray:
    """The refine graph at the input's size on ``first`` (a result at ``SCALE`` without the refine graph), SGBM's
    candidate from the input pair or from the enlarged one."""
    hw = left.shape[:2]
    if sgbm_enlarged:
        lv, rv = resize_views(left, right, SCALE)
        hint = cv2.resize(first.initial, (lv.shape[1], lv.shape[0]), interpolation=cv2.INTER_LINEAR) / SCALE
        cand, valid = candidate(lv, rv, hint)
        cand = cv2.resize(cand, (hw[1], hw[0]), interpolation=cv2.INTER_AREA) * np.float32(SCALE)
        valid = (cv2.resize(valid, (hw[1], hw[0]), interpolation=cv2.INTER_AREA) > 0.5).astype(np.float32)
    else:
        cand, valid = candidate(left, right, first.initial)
    pad = Padder(hw, multiple=C.STRIDE, mode="edge")
    lp, rp, d, m, u, c, v = pad.pad(left, right, first.initial, first.matchability, first.uncertainty,
                                    cand.astype(np.float32), valid.astype(np.float32))
    maps = engine._run(lp, rp, {}, first={"initial": d, "matchability": m, "uncertainty": u},
                       classical={C.SGBM: c, C.SGBM_VALID: v})
    return pad.unpad(maps["disparity"])


def run_set(engines, pairs) -> dict[str, dict[str, float]]:
    stats = {m: {"bad": 0, "err": 0.0, "n": 0, "s": 0.0} for m in MODES}
    for left, right, gt, valid in pairs:
        for mode in MODES:
            t0 = time.perf_counter()
            if mode == "scale1":
                d = engines["1x"].predict(left, right).disparity
            elif mode == "all_2x":
                d = engines["2x"].predict(left, right).disparity
            else:
                first = engines["2x_norefine"].predict(left, right)
                d = refine_at_input(engines["1x"], first, left, right, mode.startswith("match_sgbm"))
            stats[mode]["s"] += time.perf_counter() - t0
            err = np.abs(d - gt)[valid]
            stats[mode]["bad"] += int((err > 2.0).sum())
            stats[mode]["err"] += float(err.sum())
            stats[mode]["n"] += err.size
    return {m: {"bad2": 100.0 * s["bad"] / max(s["n"], 1), "epe": s["err"] / max(s["n"], 1), "seconds": s["s"]}
            for m, s in stats.items()}


def main(argv: list[str] | None = None) -> int:
    ap = probe_arguments(__doc__)
    ap.add_argument("--precision", default="auto")
    args = ap.parse_args(argv)
    sets = probe_sets(args.pairs, args.max_disparity)
    cfg = {"precision": args.precision}
    engines = {"1x": StereoEngine(EngineConfig(scale="1x", **cfg)), "2x": StereoEngine(EngineConfig(scale="2x", **cfg)),
               "2x_norefine": StereoEngine(EngineConfig(scale="2x", refine=False, **cfg))}
    print({k: len(v) for k, v in sets.items()}, f"pairs (photo sets: largest disparity <= {args.max_disparity:g} px),",
          engines["1x"].backend.label)
    out = {}
    for name, pairs in sets.items():
        out[name] = run_set(engines, pairs)
        print(name + ": " + "  ".join(f"{m} bad-2 {v['bad2']:6.2f} % EPE {v['epe']:.3f} ({v['seconds']:.1f} s)"
                                      for m, v in out[name].items()), flush=True)
    write_report(args, sets, backend=engines["1x"].backend.label, sets=out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
