"""Stage 37: how far ``--scale auto`` enlarges a small pair (the model's ``auto_min_scale``: 0.5 = up to 2x, 0.625,
0.75), through the engine on ``auto``'s backend with the shipped folder.

Held-out generated photo pairs (sharp and default rendering, 256x512; seeds ``--first`` .. ``--last`` - 1; only the
pairs ``auto`` enlarges at 0.5) and Motorcycle (a check): bad-2 / EPE pooled, the confidence's AUC over the optimal,
and the seconds per set (one warm-up pass per shape first, so no compile is timed).

    PYTHONPATH=. python bench/analysis/stage37/min_scale_probe.py --first 64 --last 128 \
        --json bench/results/default_model/analysis_stage37/min_scale_new.json
"""

from __future__ import annotations

import argparse
import dataclasses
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

MIN_SCALES = (0.5, 0.625, 0.75)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--first", type=int, default=64)
    ap.add_argument("--last", type=int, default=128)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    sets = {k: (v if k == "motorcycle" else v[args.first:]) for k, v in probe_sets(args.last, 1e9).items()}
    engine = StereoEngine(EngineConfig(scale="auto"))
    base = engine._info
    # the pairs auto enlarges with the shipped setting (0.5): the others run at scale 1 under every setting
    sets = {k: [p for p in v if engine.predict(p[0], p[1]).scale < 1.0] for k, v in sets.items()}
    out: dict = {"first": args.first, "last": args.last, "backend": engine.backend.label,
                 "pairs": {k: len(v) for k, v in sets.items()}, "rows": {}}
    print(out["pairs"], flush=True)
    for s in MIN_SCALES:
        engine._info = dataclasses.replace(base, auto_min_scale=s)
        for part in ("motorcycle", "photo_sharp", "photo"):
            engine.predict(*sets[part][0][:2])  # compile this setting's shape
            t0 = time.perf_counter()
            row = out["rows"].setdefault(part, {})
            row[str(s)] = {**score(engine, sets[part]), "seconds": time.perf_counter() - t0}
            print(f"{part:12s} min scale {s:<6g}", json.dumps({k: round(v, 4) for k, v in row[str(s)].items()}),
                  flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
