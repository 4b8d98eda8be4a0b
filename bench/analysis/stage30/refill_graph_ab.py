"""Stage 30b: the shipped model against a model folder whose refine graph refills occlusions, through the engine.

Both on ``auto``'s backend, at scale 1 and with ``--scale auto``, on held-out generated photo pairs (sharp and default
rendering, 256x512; the first ``--seen`` pairs of each are stage 30's, the rest were not used before) and Motorcycle (a
check): bad-2 / EPE pooled, and the confidence's bad-2 sparsification AUC over the optimal (mean curve over the
set's pairs), per model, scale and part of the set.

    PYTHONPATH=. python bench/analysis/stage30/refill_graph_ab.py --model-dir /tmp/export30b --pairs 64 \
        --json bench/results/default_model/analysis_stage30/refill_graph_ab.json
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[3]
for p in (ROOT, ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from anisotropic_scale_probe import probe_sets  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from dsm_eval.confidence import mean_sparsification, sparsify  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.engine import StereoEngine  # noqa: E402


def score(engine: StereoEngine, pairs) -> dict[str, float]:
    bad = n = 0
    err = 0.0
    sp = []
    for left, right, gt, valid in pairs:
        r = engine.predict(left, right)
        e = np.abs(r.disparity - gt)[valid]
        bad, n, err = bad + int((e > 2).sum()), n + e.size, err + float(e.sum())
        sp.append(sparsify(r.disparity, np.where(valid, gt, np.nan), valid, r.confidence))
    m = mean_sparsification(sp)
    return {"bad2": 100.0 * bad / n, "epe": err / n, "auc_ratio": m.auc / m.optimal, "auc": m.auc}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model-dir", type=Path, required=True)
    ap.add_argument("--pairs", type=int, default=64)
    ap.add_argument("--seen", type=int, default=32)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    sets = probe_sets(args.pairs, 1e9)
    parts = {"motorcycle": sets["motorcycle"]}
    for name in ("photo_sharp", "photo"):
        parts[f"{name}_seen"] = sets[name][:args.seen]
        parts[f"{name}_new"] = sets[name][args.seen:]
    out: dict = {"model_dir": str(args.model_dir), "pairs": {k: len(v) for k, v in parts.items()}, "rows": {}}
    for model, folder in (("shipped", None), ("refill", args.model_dir)):
        for scale in ("1", "auto"):
            engine = StereoEngine(EngineConfig(scale=scale, model_dir=folder))
            out["backend"] = engine.backend.label
            for part, pairs in parts.items():
                row = out["rows"].setdefault(f"{part}/{scale}", {})
                row[model] = score(engine, pairs)
                scores = json.dumps({k: round(v, 4) for k, v in row[model].items()})
                print(f"{part:18s} scale {scale:4s} {model:8s}", scores, flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
