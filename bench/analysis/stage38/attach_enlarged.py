"""Stage 38: the shipped checkpoint with the refine stages of enlarged runs replaced by ``enlarged_stage_probe.py``'s
fits (its ``--save`` confidence, and its ``--save-fusion`` fusion where given); the scale-1 stages untouched. Writes
``--out``, checked by loading it back, with the fit recorded under ``enlarged_fit``.

    PYTHONPATH=. python bench/analysis/stage38/attach_enlarged.py --confidence /tmp/probe_enl/confidence_a.pt \
        --out /tmp/ckpt38a.pt
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import torch

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.analysis.stage16.cache_frozen import CHECKPOINT  # noqa: E402
from models.checkpoint import load_model, read_checkpoint, save_state  # noqa: E402

CACHE = ("bench/analysis/stage38/cache_enlarged.py --train 1600: crops of stage 15's mix (seeds from 930000), a "
         "half-size window of each enlarged 2x bicubic, SGBM on it")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--checkpoint", type=Path, default=CHECKPOINT)
    ap.add_argument("--confidence", type=Path, required=True)
    ap.add_argument("--fusion", type=Path, default=None)
    ap.add_argument("--threshold", choices=("input", "network"), default="input")
    ap.add_argument("--steps", type=int, default=2000, help="the confidence fit's steps, recorded")
    ap.add_argument("--fusion-steps", type=int, default=1200, help="the fusion refit's steps, recorded")
    ap.add_argument("--stage", default="38a", help="the stage's name, recorded in the checkpoint")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    obj = read_checkpoint(args.checkpoint)
    new = {"confidence_enlarged": torch.load(args.confidence)}
    if args.fusion:
        new["fusion_enlarged"] = torch.load(args.fusion)
    state = {k: v for k, v in obj["model"].items() if not k.startswith(tuple(f"{s}." for s in new))}
    for stage, weights in new.items():
        state.update({f"{stage}.{k}": v for k, v in weights.items()})
    old = obj["enlarged_fit"]
    fit = {"stage": args.stage, "script": "bench/analysis/stage38/enlarged_stage_probe.py", "cache": CACHE,
           "fusion": (old["fusion"] if not args.fusion else
                      {"steps": args.fusion_steps, "from": "the fusion shipped before",
                       "width": int(new["fusion_enlarged"]["head.weight"].shape[1]), "zncc": True}),
           "confidence": {"steps": args.steps, "width": int(new["confidence_enlarged"]["head.weight"].shape[1]),
                          "ranking_term": 1.0, "torch_seed": 0, "window_seed": 1,
                          "threshold": "bad-2 in input px (4 network px)" if args.threshold == "input"
                          else "2 network px"},
           "frozen": "every other weight (the shipped model's)"}
    save_state(args.out, {**obj, "model": state, "enlarged_fit": fit})
    model = load_model(args.out)
    for stage, weights in new.items():
        assert torch.equal(getattr(model, stage).head.weight, weights["head.weight"])
    assert torch.equal(model.confidence.head.weight, obj["model"]["confidence.head.weight"])
    print(f"wrote {args.out}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
