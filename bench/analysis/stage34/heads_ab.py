"""Stage 34: the whole pair on ``auto``'s backend with the int8 refine graph's output layers in bf16 and in f32.

Two engines on the shipped model at scale 1, alternated per repeat, and OpenCV SGBM (192 disparities, as the bench)
between them: medians, the ratio to SGBM of each, and the largest disparity difference between the two.

    PYTHONPATH=. python bench/analysis/stage34/heads_ab.py --repeats 15 \
        --json bench/results/default_model/analysis_stage34/heads_ab_375x1242.json
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from bench.machine import machine_info  # noqa: E402
from bench.profile_graphs import pair  # noqa: E402
from bench.sgbm_ref import SGBMConfig, make_sgbm, sgbm_dense  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.engine import StereoEngine  # noqa: E402
from dsm_infer.runtime import openvino as ovr  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--size", default="375x1242")
    ap.add_argument("--repeats", type=int, default=15)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    h, w = (int(v) for v in args.size.split("x"))
    left, right = (v[0].transpose(1, 2, 0).astype(np.uint8).copy() for v in pair(h, w))
    engines = {}
    for name, heads in (("bf16_heads", ovr.BF16_CONVS), ("f32_heads", None)):
        ovr.BF16_CONVS = heads
        engines[name] = StereoEngine(EngineConfig(scale="1", threads=2))
        engines[name].predict(left, right)  # compile
    matcher = make_sgbm(SGBMConfig(num_disparities=192))
    times: dict[str, list[float]] = {k: [] for k in (*engines, "sgbm")}
    outs = {}
    for _ in range(args.repeats):
        for name, eng in engines.items():
            t0 = time.perf_counter()
            outs[name] = eng.predict(left, right).disparity
            times[name].append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        sgbm_dense(matcher, left, right)
        times["sgbm"].append(time.perf_counter() - t0)
    med = {k: statistics.median(v) for k, v in times.items()}
    diff = np.abs(outs["bf16_heads"] - outs["f32_heads"])
    out = {"size": [h, w], "repeats": args.repeats, "backend": engines["bf16_heads"].backend.label,
           "median_s": med, "vs_sgbm": {k: med[k] / med["sgbm"] for k in engines},
           "bf16_vs_f32_heads": {"max_px": float(diff.max()), "p999_px": float(np.percentile(diff, 99.9)),
                                 "over_half_px": float((diff > 0.5).mean())},
           "runs_s": times, "machine": machine_info(2)}
    for k in times:
        print(f"{k:11s} {med[k]:.4f} s" + (f"  {out['vs_sgbm'][k]:.2f}x SGBM" if k in engines else ""))
    print("bf16 vs f32 heads:", out["bf16_vs_f32_heads"])
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
