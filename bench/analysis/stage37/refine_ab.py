"""Stage 37: model folders against the shipped one through the engine, at scale 1 and ``--scale auto``.

``--model NAME=DIR`` adds a folder (e.g. the shipped checkpoint exported without the CSPN); ``--precision`` the
engine's (``fp32`` compares folders exported without int8 graphs fairly). Held-out generated photo pairs (sharp and
default rendering, 256x512; seeds ``--first`` .. ``--last`` - 1) and Motorcycle (a check): bad-2 / EPE pooled and the
confidence's bad-2 sparsification AUC over the optimal, and the seconds each set took.

    PYTHONPATH=. python bench/analysis/stage37/refine_ab.py --model no_cspn=/tmp/exp37_0 --precision fp32 \
        --first 0 --last 32 --json bench/results/default_model/analysis_stage37/first_look.json
    PYTHONPATH=. python bench/analysis/stage37/refine_ab.py --model thin=/tmp/exp37b --first 64 --last 128 --thin 24 \
        --json bench/results/default_model/analysis_stage37/thin_new.json
"""

from __future__ import annotations

import argparse
import json
import sys
import time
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


def thin_pairs(first: int, count: int) -> list:
    """Held-out sharp photo pairs (256x512) with thin see-through structures in each, seeds ``first`` ..
    ``first + count - 1``: [(left, right, gt, valid)]."""
    from anisotropic_scale_probe import _pair  # noqa: PLC0415
    from dsm_data.photo.thin import ThinConfig  # noqa: PLC0415
    from models.dataset import photo_val_batch, sharp_photo_config  # noqa: PLC0415

    batch = photo_val_batch(first + count, (256, 512), photo_cfg=sharp_photo_config(thin=ThinConfig(prob=1.0)))
    return [_pair(b) for b in batch[first:]]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", action="append", default=[], help="NAME=DIR, a model folder to compare")
    ap.add_argument("--no-shipped", action="store_true", help="leave the shipped folder's rows out")
    ap.add_argument("--precision", default="auto")
    ap.add_argument("--scales", default="1,auto")
    ap.add_argument("--first", type=int, default=0)
    ap.add_argument("--last", type=int, default=32)
    ap.add_argument("--thin", type=int, default=0,
                    help="also this many held-out sharp photo pairs with thin see-through structures in each "
                         "(seeds --first ..; stage 37b)")
    ap.add_argument("--max-memory", type=int, default=EngineConfig.default("max_memory"),
                    help="the engines' budget (MB; the process's resident memory counts, the generated pairs too)")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    sets = {k: (v if k == "motorcycle" else v[args.first:]) for k, v in probe_sets(args.last, 1e9).items()}
    if args.thin:
        sets["thin"] = thin_pairs(args.first, args.thin)
    models = ([] if args.no_shipped else [("shipped", None)])
    models += [(name, Path(folder)) for name, folder in (m.split("=", 1) for m in args.model)]
    out: dict = {"first": args.first, "last": args.last, "precision": args.precision,
                 "models": {k: str(v) for k, v in models}, "rows": {}}
    for scale in args.scales.split(","):
        for name, folder in models:
            engine = StereoEngine(EngineConfig(scale=scale, model_dir=folder, precision=args.precision,
                                               max_memory=args.max_memory))
            out["backend"] = engine.backend.label
            for part in sets:
                t0 = time.perf_counter()
                row = out["rows"].setdefault(f"{part}/{scale}", {})
                row[name] = {**score(engine, sets[part]), "seconds": time.perf_counter() - t0}
                print(f"{part:12s} scale {scale:4s} {name:16s}",
                      json.dumps({k: round(v, 4) for k, v in row[name].items()}), flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
