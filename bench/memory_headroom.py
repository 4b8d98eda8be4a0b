"""What the memory budget leaves a process that holds memory of its own: Motorcycle with the defaults.

The budget (``--max-memory``) counts the whole process's resident memory, so an application that holds some of
its own leaves the engine less: where the enlarged pass of a small pair sits near the budget's edge, a few hundred
MB more tile it. For each budget and each amount held (a numpy array written before the engine starts), a fresh
process runs Motorcycle (scikit-image's copy) with the defaults three times; printed and written: the median of the
second and third runs, the process's peak resident memory (``VmHWM``), and the tiles and mode (plain or strips)
the plan used at the scale run.

    python bench/memory_headroom.py --budgets 2048 2560 --held 0 150 400 700 \
        --json bench/results/memory_headroom_amd_avx512.json
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.machine import machine_info  # noqa: E402


def run_here(budget: int, held_mb: int, runs: int) -> dict:
    """In this process: hold ``held_mb`` MB, then time ``runs`` predictions of Motorcycle with the defaults."""
    import numpy as np  # noqa: PLC0415

    held = np.ones(held_mb * 2**20 // 8) if held_mb else None  # written, so resident
    from bench.real_pairs import load_motorcycle  # noqa: PLC0415
    from dsm_infer.config import EngineConfig  # noqa: PLC0415
    from dsm_infer.engine import StereoEngine  # noqa: PLC0415
    from dsm_infer.runtime.scaling import resized_hw  # noqa: PLC0415

    left, right, _ = load_motorcycle()
    engine = StereoEngine(EngineConfig(max_memory=budget))
    times, result = [], None
    for _ in range(runs):
        t0 = time.perf_counter()
        result = engine.predict(left, right)
        times.append(time.perf_counter() - t0)
    hw = resized_hw(left.shape[:2], result.scale)
    tiles, strips = len(engine.tile_plan(hw)), engine._strip_mode(hw)
    peak = next(int(line.split()[1]) for line in Path("/proc/self/status").read_text().splitlines()
                if line.startswith("VmHWM:"))
    del held
    return {"budget_mb": budget, "held_mb": held_mb, "backend": engine.backend.label, "scale": result.scale,
            "tiles": tiles, "strip_mode": strips, "seconds": statistics.median(times[1:]) if runs > 1 else times[0],
            "first_seconds": times[0], "peak_rss_mb": round(peak / 1024, 1)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--budgets", nargs="+", type=int, default=[2048, 2560])
    ap.add_argument("--held", nargs="+", type=int, default=[0, 150, 400, 700], help="MB the process holds")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--json", type=Path)
    ap.add_argument("--child", nargs=2, type=int, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        print(json.dumps(run_here(*args.child, args.runs)))
        return 0
    rows = []
    print(f"{'budget MB':>9} {'held MB':>7} {'backend':>14} {'tiles':>5} {'mode':>6} {'time s':>7} {'peak MB':>8}")
    for held in args.held:
        for budget in args.budgets:
            out = subprocess.run([sys.executable, __file__, "--child", str(budget), str(held), "--runs",
                                  str(args.runs)], capture_output=True, text=True, check=True, cwd=ROOT)
            row = json.loads(out.stdout.strip().splitlines()[-1])
            rows.append(row)
            mode = "strips" if row["strip_mode"] else "plain"
            print(f"{budget:>9} {held:>7} {row['backend']:>14} {row['tiles']:>5} {mode:>6} {row['seconds']:>7.3f} "
                  f"{row['peak_rss_mb']:>8.0f}", flush=True)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"machine": machine_info(0), "rows": rows}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
