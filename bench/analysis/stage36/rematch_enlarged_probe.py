"""Stage 36: the shipped model against the same weights without the re-match stage, on the runs ``auto`` enlarges.

The model folder ``--model-dir`` is the shipped checkpoint with ``rematch_width 0`` (the stage's weights dropped),
exported as the shipped graphs are (int8 included). Both through the engine on ``auto``'s backend at ``--scale auto``,
on held-out generated photo pairs (sharp and default rendering, 256x512; seeds ``--first`` .. ``--last`` - 1, only the
pairs ``auto`` enlarges) and Motorcycle (a check): bad-2 / EPE pooled, the confidence's AUC over the optimal.

    PYTHONPATH=. python bench/analysis/stage36/rematch_enlarged_probe.py --model-dir /tmp/exp_without_rematch \
        --first 64 --last 128 --json bench/results/default_model/analysis_stage36/rematch_enlarged_new.json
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
from bench.analysis.stage33.block_restore_probe import score  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.engine import StereoEngine  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model-dir", type=Path, required=True)
    ap.add_argument("--first", type=int, default=64)
    ap.add_argument("--last", type=int, default=128)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    sets = {k: (v if k == "motorcycle" else v[args.first:]) for k, v in probe_sets(args.last, 1e9).items()}
    out: dict = {"first": args.first, "last": args.last, "model_dir": str(args.model_dir), "rows": {}}
    for name, folder in (("shipped", None), ("without_rematch", args.model_dir)):
        engine = StereoEngine(EngineConfig(scale="auto", model_dir=folder))
        out["backend"] = engine.backend.label
        for part in ("motorcycle", "photo_sharp", "photo"):
            row = out["rows"].setdefault(part, {})
            row[name] = score(engine, sets[part])  # only the pairs the engine runs enlarged
            print(f"{part:12s} {name:16s}", json.dumps(row[name]), flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
