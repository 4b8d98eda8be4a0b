"""Stage 38e (a probe): does the mean logit of several fits of one confidence recipe rank better than any one?

Fits of 38b's recipe differ by ±6 % on Motorcycle and ±1-2 % on the generated pairs (stage 38). This scores each
saved fit (``enlarged_stage_probe.py --save``) and the mean of their logits, through the refine graph of enlarged
runs on ``cache_enlarged.py``'s held-out sets and on Motorcycle enlarged 2x (a check), as the probe scores.

    PYTHONPATH=. python bench/analysis/stage38/ensemble_probe.py --cache /tmp/probe_enl \
        --weights /tmp/probe_enl/confidence_b.pt /tmp/probe_enl/confidence_b_seed1.pt \
        /tmp/probe_enl/confidence_b_seed2.pt
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import torch
from torch import nn

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.analysis.stage16.cache_frozen import CHECKPOINT  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from bench.analysis.stage38.enlarged_stage_probe import held_out, motorcycle  # noqa: E402
from models.checkpoint import load_model  # noqa: E402
from models.confidence import ConfidenceStage  # noqa: E402


class MeanLogit(nn.Module):
    """The mean of its stages' logits."""

    def __init__(self, stages: list[nn.Module]):
        super().__init__()
        self.stages = nn.ModuleList(stages)

    def forward(self, *args):
        return torch.stack([s(*args) for s in self.stages]).mean(0)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cache", type=Path, required=True)
    ap.add_argument("--weights", type=Path, nargs="+", required=True)
    ap.add_argument("--width", type=int, default=8)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    torch.set_num_threads(2)
    base = load_model(CHECKPOINT).eval()
    held = torch.load(args.cache / "c_eval.pt")
    stages = []
    for w in args.weights:
        s = ConfidenceStage(args.width)
        s.load_state_dict(torch.load(w))
        stages.append(s.eval())
    log = {}
    for name, stage in [(w.name, s) for w, s in zip(args.weights, stages)] + [("mean_logit", MeanLogit(stages))]:
        print(name, flush=True)
        log[name] = {"held_out": held_out(base, base.fusion_enlarged, stage, held),
                     "motorcycle": motorcycle(base, base.fusion_enlarged, stage)}
    write_result(args.json, log)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
