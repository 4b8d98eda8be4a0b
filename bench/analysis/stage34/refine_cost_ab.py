"""Stage 34: cheaper refine graphs against the shipped one, through the engine on ``auto``'s backend.

Rows: the shipped folder with the int8 refine graph's output layers in f32 (as before stage 34) and in bf16
(``openvino.bf16_convolutions``), and model folders exported with the CSPN step's new form at 24 and fewer steps
(``--model NAME=DIR``, bf16 heads). At scale 1 and ``--scale auto`` on stage 30's held-out generated photo pairs
(sharp and default rendering, 256x512) and Motorcycle (a check): bad-2 / EPE pooled and the confidence's bad-2
sparsification AUC over the optimal.

    PYTHONPATH=. python bench/analysis/stage34/refine_cost_ab.py --model new24=/tmp/exp35 --model new12=/tmp/exp35_12 \
        --model new8=/tmp/exp35_8 --json bench/results/default_model/analysis_stage34/refine_cost_ab.json
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
for p in (ROOT, ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from anisotropic_scale_probe import probe_sets  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from bench.analysis.stage30.refill_graph_ab import score  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.engine import StereoEngine  # noqa: E402
from dsm_infer.runtime import openvino as ovr  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", action="append", default=[], help="NAME=DIR, a model folder to compare")
    ap.add_argument("--pairs", type=int, default=64)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    sets = probe_sets(args.pairs, 1e9)
    parts = {"motorcycle": sets["motorcycle"], "photo_sharp": sets["photo_sharp"], "photo": sets["photo"]}
    rows = [("shipped_f32_heads", None, None), ("shipped", None, ovr.BF16_CONVS)]
    rows += [(name, Path(folder), ovr.BF16_CONVS) for name, folder in (m.split("=", 1) for m in args.model)]
    out: dict = {"pairs": {k: len(v) for k, v in parts.items()}, "models": {r[0]: str(r[1]) for r in rows},
                 "rows": {}}
    for name, folder, heads in rows:
        ovr.BF16_CONVS = heads
        for scale in ("1", "auto"):
            engine = StereoEngine(EngineConfig(scale=scale, model_dir=folder))
            out["backend"] = engine.backend.label
            for part, pairs in parts.items():
                row = out["rows"].setdefault(f"{part}/{scale}", {})
                row[name] = score(engine, pairs)
                print(f"{part:12s} scale {scale:4s} {name:18s}",
                      json.dumps({k: round(v, 4) for k, v in row[name].items()}), flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
