"""How well the memory planner's line predicts a window's real peak, from small windows to large ones.

The engine plans windows from a profile fitted on three small windows (``dsm_infer.runtime.memory.MEASURE_SHAPES``,
stored at export) and extrapolates it to windows many times larger. This runs one engine per backend in a fresh
process each, runs the three graphs once on windows from the profile's own shapes up to 1024x1504 (Motorcycle
enlarged 2x, padded), reads the process's peak resident memory per window (the engine's own probe, each shape's
first run, as a plain run goes) and prints it against the profile's prediction. ``memory.FIT_MARGIN`` has to
cover the largest ratio.

    python bench/memory_fit.py [--model-dir dsm_infer/weights] [--backends openvino-int8 cpu-fp32]
        [--windows 128x384 1024x1504] [--json bench/results/memory_fit_amd.json]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.machine import machine_info  # noqa: E402

WINDOWS = ((128, 384), (256, 576), (384, 768), (512, 1024), (768, 1024), (1024, 1504))
BACKENDS = ("openvino-int8", "openvino-fp32", "cpu-fp32")


def measure_backend(model_dir: Path, label: str, windows=WINDOWS) -> dict:
    """In this process: each window's peak against the profile's prediction, for one backend."""
    import numpy as np  # noqa: PLC0415

    from dsm_infer.runtime import memory as M  # noqa: PLC0415
    from export.measure_memory import engine_for  # noqa: PLC0415

    engine = engine_for(model_dir, label)
    if engine is None:
        return {"backend": label, "skipped": "the engine resolves to another backend here"}
    profile = engine.memory_profile()
    baseline = engine._baseline
    rng = np.random.default_rng(0)
    rows = []
    for h, w in windows:
        phases = engine.window_peaks(h, w, rng=rng)
        peak = max(phases["initial"], phases["matchability"], phases.get("refine", 0))
        predicted = baseline + profile.window_bytes(h * w)
        rows.append({"window": f"{h}x{w}", "px": h * w, "peak_mb": round(peak / M.MB, 1),
                     "predicted_mb": round(predicted / M.MB, 1), "ratio": round(peak / predicted, 4),
                     "over_line_ratio": round((peak - baseline) / (predicted - baseline), 4)})
    return {"backend": label, "baseline_mb": round(baseline / M.MB, 1), "profile": profile.to_dict(),
            "profile_source": profile.source, "fit_margin": M.FIT_MARGIN, "rows": rows}


def _hw(text: str) -> tuple[int, int]:
    try:
        h, w = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"use HxW, e.g. 128x384, not {text!r}") from None
    return h, w


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model-dir", type=Path, default=ROOT / "dsm_infer" / "weights")
    ap.add_argument("--backends", nargs="+", default=list(BACKENDS))
    ap.add_argument("--windows", nargs="+", type=_hw, default=list(WINDOWS), metavar="HxW",
                    help="the windows to run, e.g. 128x384 (default: up to 1024x1504)")
    ap.add_argument("--json", type=Path)
    ap.add_argument("--one", help=argparse.SUPPRESS)  # internal: measure this backend and print its JSON
    args = ap.parse_args(argv)
    windows = [tuple(w) for w in args.windows]
    if args.one:
        print(json.dumps(measure_backend(args.model_dir, args.one, windows)))
        return 0
    results = []
    for label in args.backends:  # a fresh process per backend, so no other engine's memory moves its peaks
        proc = subprocess.run([sys.executable, __file__, "--model-dir", str(args.model_dir), "--one", label,
                               "--windows", *(f"{h}x{w}" for h, w in windows)],
                              capture_output=True, text=True, check=True)
        r = json.loads(proc.stdout.strip().splitlines()[-1])
        results.append(r)
        if "rows" not in r:
            print(f"{label:14s} {r['skipped']}")
            continue
        print(f"{label} (baseline {r['baseline_mb']:.0f} MB, profile {r['profile']['bytes_per_px']:.0f} B/px "
              f"+ {r['profile']['fixed_bytes'] / 2**20:.0f} MB, {r['profile_source']})")
        print(f"  {'window':>10s} {'px':>9s} {'peak MB':>8s} {'line MB':>8s} {'above the line':>15s}")
        for row in r["rows"]:
            print(f"  {row['window']:>10s} {row['px']:>9,d} {row['peak_mb']:8.0f} {row['predicted_mb']:8.0f} "
                  f"{row['over_line_ratio']:14.3f}x")
    worst = max((row["over_line_ratio"] for r in results for row in r.get("rows", [])), default=None)
    if worst is not None:
        print(f"largest peak over the line: {worst:.3f}x (the planner's margin: "
              f"{results[0].get('fit_margin', '?')}x)")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"machine": machine_info(0), "windows": [list(w) for w in windows],
                                         "results": results, "largest_over_line": worst}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
