"""The one-command experience: `dsm infer LEFT RIGHT -o OUT` on one pair, in a fresh process, as a user runs it.

The other benchmarks time warm engines (each shape compiled, medians after a warm-up). A user who runs the command
once on a pair also pays Python's start, the imports, loading the model, OpenVINO's compile of every graph for each
shape the run visits (``--scale auto``: the coarse pass's and the enlarged pass's) and writing the outputs. This
runs the CLI as a subprocess on Motorcycle (scikit-image's copy, written to PNG first; a check pair) and reports the
wall time per configuration, medians of ``--repeats``:

- ``openvino, cache warm``: the defaults, with OpenVINO's compiled-graph cache already holding every shape;
- ``openvino, cache empty``: the defaults with ``DSM_CACHE_DIR`` pointing at an empty folder (a first run ever);
- ``onnxruntime``: ``--provider cpu`` (nothing to compile);

and, from each run's own log line, the engine's time in ``predict`` (compiles included) and the final pass's graph
runs alone (initial + matchability + refine, no compile, no coarse pass). Beside them,
SGBM with the scene's range as a user would run it: a fresh Python process that reads the PNGs, matches and writes
a 16-bit PNG.

    python bench/cold_start.py [--repeats 3] [--json bench/results/cold_start_amd.json]
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import cv2

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.machine import machine_info  # noqa: E402
from bench.real_pairs import load_motorcycle, scene_range  # noqa: E402
from bench.sgbm_ref import SGBMConfig  # noqa: E402

#: The engine's summary line (``dsm -v infer``): "...; initial 0.41 s, matchability 0.12 s, ...; total 1.63 s".
_TOTAL = re.compile(r"total ([0-9.]+) s")
_STAGES = re.compile(r"(initial|matchability|refine|coarse) ([0-9.]+) s")

SGBM_SCRIPT = """
import sys, cv2, numpy as np
sys.path.insert(0, {root!r})
from bench.sgbm_ref import SGBMConfig, make_sgbm, sgbm_dense
left, right = cv2.imread(sys.argv[1]), cv2.imread(sys.argv[2])
d = sgbm_dense(make_sgbm(SGBMConfig(num_disparities={nd})), left, right)[0]
cv2.imwrite(sys.argv[3], np.clip(d * 256.0, 0, 65535).astype(np.uint16))
"""


def timed(cmd: list[str], env: dict[str, str]) -> tuple[float, str]:
    """Wall seconds of one subprocess run, and its stderr; a failed run raises with its last line."""
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, cwd=ROOT)
    wall = time.perf_counter() - t0
    if proc.returncode:
        tail = (proc.stderr.strip().splitlines() or ["(no output)"])[-1]
        raise RuntimeError(f"{' '.join(cmd[:4])}... failed ({proc.returncode}): {tail}")
    return wall, proc.stderr


def engine_seconds(log: str) -> tuple[float | None, dict[str, float]]:
    """The engine's total and per-stage seconds from a ``dsm -v infer`` log (None where absent)."""
    total = _TOTAL.findall(log)
    return (float(total[-1]) if total else None), {k: float(v) for k, v in _STAGES.findall(log)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        left, right, gt = load_motorcycle()
        cv2.imwrite(str(tmp / "left.png"), left)
        cv2.imwrite(str(tmp / "right.png"), right)
        infer = [sys.executable, "cli.py", "-v", "infer", str(tmp / "left.png"), str(tmp / "right.png")]
        base_env = {**os.environ, "PYTHONPATH": str(ROOT)}
        configs = {
            "openvino, cache warm": ([], {}),
            "openvino, cache empty": ([], {"DSM_CACHE_DIR": "<fresh>"}),
            "onnxruntime": (["--provider", "cpu"], {}),
        }
        timed(infer + ["-o", str(tmp / "warmup")], base_env)  # fills the shared cache for "cache warm"
        rows = {}
        for name, (extra, env_extra) in configs.items():
            walls, engine, stages = [], [], []
            for k in range(args.repeats):
                env = dict(base_env)
                for key, value in env_extra.items():
                    env[key] = str(Path(tempfile.mkdtemp(dir=tmp))) if value == "<fresh>" else value
                wall, log = timed(infer + ["-o", str(tmp / f"out_{len(rows)}_{k}")] + extra, env)
                total, per_stage = engine_seconds(log)
                walls.append(wall)
                engine.append(total)
                stages.append(per_stage)
            rows[name] = {"wall_s": statistics.median(walls), "walls_s": walls,
                          "engine_total_s": statistics.median(e for e in engine if e is not None)
                          if any(e is not None for e in engine) else None,
                          "graphs_s": statistics.median(sum(v for k, v in st.items() if k != "coarse") for st in stages),
                          "engine_stages_s": stages[len(stages) // 2]}
            r = rows[name]
            print(f"{name:24s} wall {r['wall_s']:6.2f} s   predict {r['engine_total_s'] or 0:5.2f} s   final pass's "
                  f"graphs {r['graphs_s']:5.2f} s", flush=True)
        script = tmp / "sgbm.py"
        script.write_text(SGBM_SCRIPT.format(root=str(ROOT), nd=scene_range(gt)))
        sgbm = [timed([sys.executable, str(script), str(tmp / "left.png"), str(tmp / "right.png"),
                       str(tmp / f"sgbm_{k}.png")], base_env)[0] for k in range(args.repeats)]
        rows["sgbm script (scene range)"] = {"wall_s": statistics.median(sgbm), "walls_s": sgbm}
        print(f"{'sgbm script':24s} wall {statistics.median(sgbm):6.2f} s", flush=True)

    report = {"pair": "Motorcycle (scikit-image), 741x500", "repeats": args.repeats,
              "sgbm_num_disparities": SGBMConfig(num_disparities=scene_range(gt)).num_disparities,
              "loadavg_end": os.getloadavg(), "machine": machine_info(0), "rows": rows}
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(report, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
