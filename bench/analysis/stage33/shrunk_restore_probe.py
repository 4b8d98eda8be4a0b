"""Stage 33 probe: the block restore for a shrunk run (``--scale`` > 1, the network smaller than the input), where
the maps are enlarged back and a bilinear resize mixes the two sides of a depth edge too.

Through the engine on ``auto``'s backend at a fixed ``--scale`` (2: half size), held-out generated photo pairs
``--first``..``--last`` (sharp and default rendering, 256x512) and Motorcycle (a check): the shipped bilinear resize of
the disparity and the confidence against ``runtime.scaling.restore_enlarged`` applied to the shrunk run (its 2x2
bilinear support: the average where it spans at most 2 px, else the most confident pixel's value; the confidence the
support's lowest). bad-2 / EPE pooled, the confidence's AUC over the optimal (mean curve) and its absolute AUC.

    PYTHONPATH=. python bench/analysis/stage33/shrunk_restore_probe.py --scale 2 \
        --json bench/results/default_model/analysis_stage33/shrunk_restore_probe.json
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from pathlib import Path


ROOT = Path(__file__).resolve().parents[3]
for p in (ROOT, ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from anisotropic_scale_probe import probe_sets  # noqa: E402
from bench.analysis.stage33.block_restore_probe import score  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from dsm_infer import engine as E  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.runtime.scaling import restore_enlarged  # noqa: E402


class Blocks:
    """Wraps the engine so that a shrunk run's disparity and confidence come back by blocks while ``on``."""

    def __init__(self):
        self.on, self.net = False, None
        self._predict, self._at_scale = E.StereoEngine._predict, E.StereoEngine.predict_at_scale
        blocks = self

        def keep(engine, left, right, **kw):
            blocks.net = blocks._predict(engine, left, right, **kw)
            return blocks.net

        def at_scale(engine, left, right, scale, **kw):
            res = blocks._at_scale(engine, left, right, scale, **kw)
            if blocks.on and scale > 1.0:
                d, c = restore_enlarged(blocks.net.disparity, blocks.net.confidence, left.shape[:2], scale)
                res = dataclasses.replace(res, disparity=d, confidence=c)
            return res

        E.StereoEngine._predict, E.StereoEngine.predict_at_scale = keep, at_scale


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scale", default="2")
    ap.add_argument("--first", type=int, default=0)
    ap.add_argument("--last", type=int, default=32)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    sets = probe_sets(args.last, 1e9)
    blocks = Blocks()
    engine = E.StereoEngine(EngineConfig(scale=args.scale))
    out: dict = {"scale": args.scale, "backend": engine.backend.label, "first": args.first, "last": args.last,
                 "sets": {}}
    for name in ("motorcycle", "photo_sharp", "photo"):
        pairs = sets[name] if name == "motorcycle" else sets[name][args.first:args.last]
        row = {}
        for mode in ("linear", "blocks"):
            blocks.on = mode == "blocks"
            row[mode] = score(engine, pairs, enlarged_only=False)
        out["sets"][name] = row
        print(name, json.dumps(row), flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
