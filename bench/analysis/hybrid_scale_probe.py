"""Where does the 2x enlargement pay: in the matching, or also in the refine graph? A weight-free probe.

``--scale auto`` runs small pairs enlarged 2x: all three graphs see four times the pixels. This runs, on the same
pairs, (a) the pair at scale 1; (b) all three graphs at 2x (what ``auto`` does on them); (c) the initial and
matchability graphs at 2x, their disparity and matchability brought back to the input's size (the engine's own
``restore_map``), and the refine graph (CSPN + re-match) at scale 1 on the original views. Held-out generated photo
pairs (sharp and default rendering, 256x512, largest disparity <= ``--max-disparity`` px so a 2x enlargement stays
within the network's range) and Motorcycle (a check). bad-2 % and EPE pooled over each set's pixels, and the
engine's seconds per set (onnxruntime fp32, so every graph runs on the same backend).

    PYTHONPATH=. python bench/analysis/hybrid_scale_probe.py --pairs 32 \
        --json bench/results/default_model/hybrid_scale_probe.json
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
for p in (ROOT, ROOT / "bench", ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from anisotropic_scale_probe import probe_arguments, probe_sets, write_report  # noqa: E402
from dsm_infer import contract as C  # noqa: E402
from dsm_infer.config import DEFAULT_MODEL_DIR, EngineConfig  # noqa: E402
from dsm_infer.engine import StereoEngine  # noqa: E402
from dsm_infer.runtime.padding import Padder  # noqa: E402

MODES = ("scale1", "all_2x", "match_2x_refine_1x")


def refine_at_input(session, left, right, disparity, matchability) -> np.ndarray:
    """The refine graph on the unpadded (H, W) maps and views at their own size (padded to the stride)."""
    pad = Padder(left.shape[:2])
    lt, rt, d, m = pad.pad(left, right, disparity, matchability)
    feeds = {C.LEFT: np.ascontiguousarray(lt.transpose(2, 0, 1)[None], np.float32),
             C.RIGHT: np.ascontiguousarray(rt.transpose(2, 0, 1)[None], np.float32),
             C.DISPARITY: np.ascontiguousarray(d[None, None], np.float32),
             C.MATCHABILITY: np.ascontiguousarray(m[None, None], np.float32)}
    names = [i.name for i in session.get_inputs()]
    (out,) = session.run([C.REFINED], {n: feeds[n] for n in names})
    return pad.unpad(out[0, 0])


def run_set(engines, refine, pairs) -> dict[str, dict[str, float]]:
    stats = {m: {"bad": 0, "err": 0.0, "n": 0, "s": 0.0} for m in MODES}
    for left, right, gt, valid in pairs:
        for mode in MODES:
            t0 = time.perf_counter()
            if mode == "scale1":
                d = engines["1x"].predict(left, right).disparity
            elif mode == "all_2x":
                d = engines["2x"].predict(left, right).disparity
            else:
                r = engines["2x_norefine"].predict(left, right)
                d = refine_at_input(refine, left, right, r.disparity, r.matchability)
            stats[mode]["s"] += time.perf_counter() - t0
            err = np.abs(d - gt)[valid]
            stats[mode]["bad"] += int((err > 2.0).sum())
            stats[mode]["err"] += float(err.sum())
            stats[mode]["n"] += err.size
    return {m: {"bad2": 100.0 * s["bad"] / max(s["n"], 1), "epe": s["err"] / max(s["n"], 1), "seconds": s["s"]}
            for m, s in stats.items()}


def main(argv: list[str] | None = None) -> int:
    import onnxruntime as ort  # noqa: PLC0415

    args = probe_arguments(__doc__).parse_args(argv)
    sets = probe_sets(args.pairs, args.max_disparity)
    cfg = {"provider": "cpu", "precision": "fp32"}
    engines = {"1x": StereoEngine(EngineConfig(scale="1x", **cfg)), "2x": StereoEngine(EngineConfig(scale="2x", **cfg)),
               "2x_norefine": StereoEngine(EngineConfig(scale="2x", refine=False, **cfg))}
    opts = ort.SessionOptions()
    refine = ort.InferenceSession(str(DEFAULT_MODEL_DIR / C.REFINE.filename), opts, providers=["CPUExecutionProvider"])
    print({k: len(v) for k, v in sets.items()}, f"pairs (photo sets: largest disparity <= {args.max_disparity:g} px)")
    out = {}
    for name, pairs in sets.items():
        out[name] = run_set(engines, refine, pairs)
        print(name + ": " + "  ".join(f"{m} bad-2 {v['bad2']:6.2f} % EPE {v['epe']:.3f} ({v['seconds']:.1f} s)"
                                      for m, v in out[name].items()), flush=True)
    write_report(args, sets, sets=out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
