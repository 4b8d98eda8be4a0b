"""Stage 39 probe: does the confidence stage rank better when it reads the left-right check of SGBM's right view?

With ``--fill-occlusions`` the engine already runs SGBM on the right view and refills the pixels it contradicts
(stage 30b); the confidence stage (27c / 37e) reads the refilled disparity but not the check itself. Here the stage
gets two more inputs, computed on the disparity it describes: where the right view knows the pixel (the right pixel
``round(x - d)`` inside the image and SGBM valid there, 0/1), and there ``|D_R(x - round(d)) - d|`` (clipped at
``DIFF_CLIP``, over ``DIFF_SCALE``). On stage 25's cache (``stage16/cache_frozen.py``, SGBM's right view from
``confidence_stage_probe.py --refill``), the refill in the loop, stage 37e's recipe (width 8, 2,000 steps,
cross-entropy plus the ranking term, weight 1). ``--lrc`` adds the inputs; without it the same fit is the control.
``--mixed P``: each window has its right view withheld with probability P (no refill, the inputs 0: the option off).
Scores: AUC over the optimal of the stage on the held-out cached sets and on Motorcycle at scale 1 (a check), with the
right view and, where ``--mixed``, without it.

    PYTHONPATH=. python bench/analysis/stage39/lrc_confidence_probe.py --cache /tmp/probe --lrc \
        --json bench/results/default_model/analysis_stage39/probe_lrc.json
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.analysis.stage16.post_stage_probe import optimise, probe_lr, sample_window  # noqa: E402
from bench.analysis.stage25.sgbm_fusion_probe import motorcycle_inputs  # noqa: E402
from bench.analysis.stage27.confidence_stage_probe import CHECKPOINT, ranking_loss, with_right_view  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from bench.analysis.stage32.occlusion_stage_probe import refill_cache  # noqa: E402
from bench.analysis.stage38.enlarged_stage_probe import pooled  # noqa: E402
from bench.real_pairs import load_motorcycle  # noqa: E402
from models.checkpoint import load_model  # noqa: E402
from models.confidence import INPUTS, ConfidenceStage  # noqa: E402
from models.fusion import DIFF_CLIP, DIFF_SCALE, dilated_body  # noqa: E402
from models.occlusion import _columns, _gather_x, refill  # noqa: E402


def lr_check(d, right_disparity, right_valid) -> torch.Tensor:
    """(B, 2, H, W): known (0/1) and, where known, |D_R(x - round(d)) - d| clipped and scaled."""
    xr = _columns(d) - torch.round(d)
    inside = (xr >= 0) & (xr <= _columns(d)[..., -1:])
    known = (inside & (_gather_x(right_valid, xr) > 0.5)).float()
    diff = (_gather_x(right_disparity, xr) - d).abs().clamp(max=DIFF_CLIP) / DIFF_SCALE
    return torch.cat([known, known * diff], dim=1)


class LRCConfidence(ConfidenceStage):
    """:class:`ConfidenceStage` with :func:`lr_check`'s two inputs last."""

    def __init__(self, width: int = 8):
        super().__init__(width)
        self.body = dilated_body(INPUTS + 2, width)

    def forward(self, left_norm, right_norm, final, network, sgbm, sgbm_valid, fusion_logit, matchability,
                right_disparity=None, right_valid=None):
        x = self.inputs(left_norm, right_norm, final, network, sgbm, sgbm_valid, fusion_logit, matchability)
        x = torch.cat([x, lr_check(final.float(), right_disparity.float(), right_valid.float())], dim=1)
        return self.head(self.body(x))


def run(base, stage, left, right, dc, m, ds, sv, dr, vr):
    """(final, logit): the shipped fusion (hard) and re-match stages, the refill with (dr, vr), the stage."""
    ln, rn = base.normalize(left.float()), base.normalize(right.float())
    with torch.no_grad():
        z = base.fusion.logit(ln, dc, ds, sv, m, rn)
        final = base.rematch(ln, rn, torch.where(z > 0, ds, dc), m).clamp(0, 256)
        final = refill(final, dr, vr)[0]
    extra = (dr, vr) if isinstance(stage, LRCConfidence) else ()
    return final, stage(ln, rn, final, dc, ds, sv, z, m, *extra)


def score(base, stage, held, moto, withheld: bool) -> dict:
    """AUC / optimal of the stage (and bad-2 / EPE) on each held-out set and Motorcycle at scale 1; ``withheld``:
    the right view unknown (validity 0), as the engine with the option off."""
    stage.eval()
    res = {}
    with torch.no_grad():
        for name, its in {**held, "motorcycle": moto}.items():
            items = []
            for it in its:
                f = it.get("full", it)
                h, w = it["gt"].shape[-2:]
                vr = f["vr"] * 0 if withheld else f["vr"]
                final, c = run(base, stage, f["left"], f["right"], f["dcspn"], f["m"], f["ds"], f["sv"], f["dr"], vr)
                np2 = lambda t: t[0, 0, :h, :w].float().numpy()  # noqa: E731
                items.append((np2(final), np2(it["gt"]), np2(it["valid"]) > 0, {"stage": np2(c)}))
            res[name] = pooled(items)
    stage.train()
    print(("withheld " if withheld else "") + json.dumps(res), flush=True)
    return res


def motorcycle_item(base) -> dict:
    left, right, gt = load_motorcycle()
    lt, rt, dc, m, dr, ds, sv, (hh, ww) = motorcycle_inputs(base, left, right, 1.0)
    d_r, v_r = with_right_view(lt[..., :hh, :ww], rt[..., :hh, :ww], dr[..., :hh, :ww])
    pad = (0, lt.shape[-1] - ww, 0, lt.shape[-2] - hh)
    return dict(gt=torch.from_numpy(np.nan_to_num(gt))[None, None], valid=torch.from_numpy(np.isfinite(gt))[None, None],
                full=dict(left=lt, right=rt, dcspn=dc, m=m, ds=ds, sv=sv, dr=F.pad(d_r, pad, mode="replicate"),
                          vr=F.pad(v_r, pad)))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cache", type=Path, required=True)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--width", type=int, default=8)
    ap.add_argument("--rank", type=float, default=1.0)
    ap.add_argument("--lrc", action="store_true", help="the stage reads the left-right check")
    ap.add_argument("--mixed", type=float, default=0.0, help="probability a window's right view is withheld")
    ap.add_argument("--save", type=Path, default=None)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    torch.set_num_threads(2)
    torch.manual_seed(0)
    base = load_model(CHECKPOINT).eval()
    for p in base.parameters():
        p.requires_grad_(False)
    stage = LRCConfidence(args.width) if args.lrc else ConfidenceStage(args.width)
    cache, held = refill_cache(args.cache)
    moto = [motorcycle_item(base)]
    opt = torch.optim.Adam(stage.parameters(), lr=1e-3)
    g, coin, pairs_g = (torch.Generator().manual_seed(s) for s in (1, 2, 3))
    t0 = time.time()
    for step in range(1, args.steps + 1):
        for pg in opt.param_groups:
            pg["lr"] = probe_lr(step, args.steps)
        win = sample_window(cache, g)
        vr = win(cache["vr"])
        if args.mixed and torch.rand((), generator=coin) < args.mixed:
            vr = vr * 0
        final, logit = run(base, stage, win(cache["left"]), win(cache["right"]), win(cache["dcspn"]), win(cache["m"]),
                           win(cache["ds"]), win(cache["sv"]), win(cache["dr"]), vr)
        gt = win(cache["gt"])
        v = win(cache["valid"]) & (gt > 0) & (gt < 191)
        loss = ConfidenceStage.loss(logit, final, gt, v)
        if args.rank:
            loss = loss + args.rank * ranking_loss(logit, final, gt, v, pairs_g)
        optimise(opt, loss, step, t0)
    if args.save:
        torch.save(stage.state_dict(), args.save)
    log = {k: (str(v) if isinstance(v, Path) else v) for k, v in vars(args).items()}
    log["with_right_view"] = score(base, stage, held, moto, False)
    if args.mixed:
        log["withheld"] = score(base, stage, held, moto, True)
    write_result(args.json, log)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
