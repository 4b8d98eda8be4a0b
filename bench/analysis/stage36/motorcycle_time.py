"""Stage 36: Motorcycle with the defaults, the shipped folder against the one without the re-match stage, in one
process (engines alternated per repeat, SGBM with the scene's 64 disparities between them): medians.

    PYTHONPATH=. python bench/analysis/stage36/motorcycle_time.py --model-dir /tmp/exp_without_rematch --repeats 7 \
        --json bench/results/default_model/analysis_stage36/motorcycle_time.json
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from bench.machine import machine_info  # noqa: E402
from bench.real_pairs import load_motorcycle  # noqa: E402
from bench.sgbm_ref import SGBMConfig, make_sgbm, sgbm_dense  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.engine import StereoEngine  # noqa: E402

BUDGET_MB = 16384


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model-dir", type=Path, required=True)
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    left, right, _ = load_motorcycle()
    # a budget both engines fit in together (one process holds both; with the default budget the second one would
    # run in the strip mode, as a process holding another engine's memory should)
    engines = {"shipped": StereoEngine(EngineConfig(max_memory=BUDGET_MB)),
               "without_rematch": StereoEngine(EngineConfig(model_dir=args.model_dir, max_memory=BUDGET_MB))}
    for eng in engines.values():
        eng.predict(left, right)  # compile both shapes
    matcher = make_sgbm(SGBMConfig(num_disparities=64))
    times: dict[str, list[float]] = {k: [] for k in (*engines, "sgbm")}
    for i in range(args.repeats):
        order = list(engines.items()) if i % 2 == 0 else list(engines.items())[::-1]
        for name, eng in order:
            t0 = time.perf_counter()
            eng.predict(left, right)
            times[name].append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        sgbm_dense(matcher, left, right)
        times["sgbm"].append(time.perf_counter() - t0)
    med = {k: statistics.median(v) for k, v in times.items()}
    out = {"median_s": med, "vs_sgbm": {k: med[k] / med["sgbm"] for k in engines},
           "speedup": med["shipped"] / med["without_rematch"], "backend": engines["shipped"].backend.label,
           "runs_s": times, "machine": machine_info(0)}
    for k, v in med.items():
        print(f"{k:16s} {v:.3f} s" + (f"  {out['vs_sgbm'][k]:.1f}x SGBM" if k in engines else ""))
    print(f"speed-up {out['speedup']:.2f}x")
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
