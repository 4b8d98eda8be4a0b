"""Stage 37f: the checkpoint whose scale-1 refine graph has 37b's fusion and 37f's confidence, and whose refine graph
of enlarged runs keeps the stages it had (``DSMConfig.enlarged_stages``).

Reads ``--scale1`` (the shipped checkpoint with 37b's fusion attached: ``sgbm_fusion_probe.py --attach``) and the
confidence stage's saved weights (``confidence_stage_probe.py --save``), takes the fusion and confidence stages of
``--enlarged`` (the checkpoint shipped before) as the enlarged-run stages, and writes ``--out``, checked by loading
it back.

    PYTHONPATH=. python bench/analysis/stage37/attach_stages.py --scale1 /tmp/ckpt37b_fusion.pt \
        --confidence /tmp/probe_thin/confidence_w8_rank.pt --enlarged models/checkpoints/dsm-fast-default.pt \
        --out /tmp/ckpt37f.pt
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import torch

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from models.checkpoint import TRAIN_FORMAT, load_model, read_checkpoint, save_state  # noqa: E402

#: Where the scale-1 stages were fit (bench/analysis/stage37/cache_thin.py) and how.
CACHE = ("bench/analysis/stage37/cache_thin.py --base /tmp/probe --train 800: stage 25's cache (bench/analysis/stage16/"
         "cache_frozen.py --train 1600, stage 15's mix, seeds from 900000) and 800 crops of the same mix with thin "
         "see-through structures in every photo pair (seeds from 910000)")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scale1", type=Path, required=True)
    ap.add_argument("--confidence", type=Path, required=True)
    ap.add_argument("--enlarged", type=Path, required=True)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--fit-cache", choices=("thin", "stage25"), default="thin",
                    help="where the scale-1 stages were fit: stage 37b's union cache (its fusion and the confidence "
                         "fit on it) or stage 25's (the shipped fusion kept, the confidence fit there: stage 37g)")
    args = ap.parse_args(argv)
    obj, old = read_checkpoint(args.scale1), read_checkpoint(args.enlarged)
    key = "model_config" if obj["format"] == TRAIN_FORMAT else "config"
    state = {k: v for k, v in obj["model"].items() if not k.startswith(("confidence.", "fusion_enlarged.",
                                                                        "confidence_enlarged."))}
    state.update({f"confidence.{k}": v for k, v in torch.load(args.confidence).items()})
    for stage in ("fusion", "confidence"):
        state.update({f"{stage}_enlarged.{k[len(stage) + 1:]}": v for k, v in old["model"].items()
                      if k.startswith(stage + ".")})
    thin = args.fit_cache == "thin"
    fusion_fit = {**obj["fusion_fit"], "cache": CACHE, "stage": "37b"} if thin else obj["fusion_fit"]
    confidence_fit = {**obj["confidence_fit"], "stage": "37f" if thin else "37g", "ranking_term": 1.0}
    if thin:
        confidence_fit.update(cache=CACHE, frozen="every other weight (the shipped model's, with stage 37b's fusion)")
    enlarged_fit = {"stage": confidence_fit["stage"], "fusion": old["fusion_fit"], "confidence": old["confidence_fit"],
                    "note": "the fusion and confidence stages shipped before, unchanged"}
    save_state(args.out, {**obj, key: {**obj[key], "enlarged_stages": True}, "model": state,
                          "fusion_fit": fusion_fit, "confidence_fit": confidence_fit, "enlarged_fit": enlarged_fit})
    model = load_model(args.out)
    assert model.fusion_enlarged is not None and all(
        torch.equal(getattr(model, f"{s}_enlarged").head.weight, old["model"][f"{s}.head.weight"])
        for s in ("fusion", "confidence"))
    print(f"wrote {args.out}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
