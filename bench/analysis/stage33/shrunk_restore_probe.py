"""Stage 33 probe: the block restore for a shrunk run (``--scale`` > 1, the network smaller than the input), where
the maps are enlarged back and a bilinear resize mixes the two sides of a depth edge too.

Through the engine on ``auto``'s backend at a fixed ``--scale`` (2: half size), held-out generated photo pairs
``--first``..``--last`` (sharp and default rendering, 256x512) and Motorcycle (a check): the bilinear resize of the
disparity and the confidence (before stage 33b) against ``runtime.scaling.restore_blocks`` on the shrunk run (its 2x2
bilinear support: the average where it spans at most 2 px, else the most confident pixel's value; the confidence the
support's lowest). bad-2 / EPE pooled, the confidence's AUC over the optimal (mean curve) and its absolute AUC.

    PYTHONPATH=. python bench/analysis/stage33/shrunk_restore_probe.py --scale 2 \
        --json bench/results/default_model/analysis_stage33/shrunk_restore_probe.json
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
from bench.analysis.stage33.block_restore_probe import linear, score  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from dsm_infer import engine as E  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.runtime.scaling import restore_blocks  # noqa: E402


class Blocks:
    """The engine's restore, with a shrunk run's disparity and confidence resized bilinearly while not ``on`` (what
    shipped before stage 33b; enlarged runs keep stage 33's block restore either way)."""

    def __init__(self):
        self.on = False
        blocks = self

        def restore(disparity, confidence, hw, factor):
            if factor > 1.0 and not blocks.on:
                return linear(disparity, confidence, hw, factor)
            return restore_blocks(disparity, confidence, hw, factor)

        E.restore_blocks = restore

    def compare(self, engine, pairs) -> dict:
        """``score`` of ``pairs`` with shrunk runs resized bilinearly and by blocks: {"linear": ..., "blocks": ...}."""
        out = {}
        for mode in ("linear", "blocks"):
            self.on = mode == "blocks"
            out[mode] = score(engine, pairs, enlarged_only=False)
        return out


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
        row = blocks.compare(engine, pairs)
        out["sets"][name] = row
        print(name, json.dumps(row), flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
