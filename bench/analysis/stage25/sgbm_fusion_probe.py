"""Probe: a learned per-pixel fusion of the shipped model's disparity with SGBM's, trained on cached crops.

Why (``sgbm_oracle.py``): at the input's own scale the shipped model is *less* precise than SGBM on the pixels
SGBM's own checks keep (Motorcycle 9.6 against 6.3 % bad-2; the held-out sharp photo pairs 11.8 against 8.9 %),
and a classical matcher's error behaviour does not depend on the training domain. The stage reads both
disparities (SGBM's holes filled as the KITTI devkit does), SGBM's validity, their difference, the matchability
and the grey image, and gives a weight ``w`` per pixel: ``d = d_net + w (d_sgbm - d_net)``; the shipped re-match
stage (frozen) follows, as in the model. Loss: L1 of the final disparity (left-only pixels twice) plus a
cross-entropy of ``w`` towards the candidate nearer the truth where exactly one is within 1 px.

At the end it also scores the trained stage with a hard choice (``w > 0.5`` takes SGBM's value), the rule
"SGBM wherever its checks keep the pixel" for comparison, and Motorcycle run as ``--scale auto`` runs it (2x)
through the frozen PyTorch model, SGBM and the stage (``--checks-only`` reruns only these on saved weights).
``--background W`` adds a third candidate, the model's smallest disparity over W px to the left (where a left-only
pixel's background lies), chosen by a softmax (:class:`FusionBackground`).

    PYTHONPATH=. python bench/analysis/stage25/sgbm_fusion_probe.py --cache /tmp/probe --steps 1200 \
        --json bench/results/default_model/analysis_stage25/sgbm_fusion_probe.json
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
from torch import nn

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.analysis.stage16.post_stage_probe import (optimise, probe_lr, sample_window, score_held_out,  # noqa: E402
                                                     window_l1)
from bench.analysis.stage25.sgbm_oracle import sgbm_for  # noqa: E402
from models.checkpoint import load_model  # noqa: E402
from models.fine import MATCHABILITY_SCALE  # noqa: E402
from models.fusion import ZNCC_WINDOW, FusionStage, candidate_maps  # noqa: E402
from models.rematch import zncc_scores  # noqa: E402

CHECKPOINT = ROOT / "models/checkpoints/dsm-fast-default.pt"


class Fusion(FusionStage):
    """The shipped stage (:class:`models.fusion.FusionStage`) as the probe trains and scores it: the blend in every
    mode, its last logit kept for the target loss and the hard choice."""

    def __init__(self, width: int = 24):
        super().__init__(width)
        self.last = None

    def forward(self, ln, d, ds, sv, m, rn=None):
        self.last = self.logit(ln, d, ds, sv, m, rn)
        return d + torch.sigmoid(self.last) * (ds - d)

    def hard(self, d, ds):
        """The last call's hard choice (SGBM where its weight passed 0.5)."""
        return torch.where(self.last > 0, ds, d)

    def target_loss(self, d, ds, gt, v):
        """Cross-entropy of the weight towards the candidate within 1 px of the truth, where exactly one is."""
        en, es = (d - gt).abs(), (ds - gt).abs()
        one = v & ((en < 1) ^ (es < 1))
        if not one.any():
            return self.last.sum() * 0
        return F.binary_cross_entropy_with_logits(self.last[one], (es < 1)[one].float())


def background(d: torch.Tensor, w: int) -> torch.Tensor:
    """The smallest disparity over [x - w + 1, x] (where a left-only pixel's background lies)."""
    return -F.max_pool2d(F.pad(-d, (w - 1, 0, 0, 0), mode="replicate"), (1, w), 1)


class FusionBackground(Fusion):
    """Three candidates: the model's disparity, SGBM's, and the model's smallest over ``window`` px to the left;
    softmax weights in training, the arg-max at inference."""

    def __init__(self, width: int = 24, window: int = 40):
        super().__init__(width)
        self.window = window
        self.body[0] = nn.Conv2d(7, width, 3, padding=1)
        self.head = nn.Conv2d(width, 3, 3, padding=1)
        nn.init.zeros_(self.head.weight)
        with torch.no_grad():
            self.head.bias.copy_(torch.tensor([2.0, 0.0, 0.0]))

    def candidates(self, d, ds):
        return torch.cat([d, ds, background(d, self.window)], 1)

    def forward(self, ln, d, ds, sv, m):
        c = self.candidates(d, ds)
        grey = ln.mean(1, keepdim=True)
        x = torch.cat([d / 64, ds / 64, sv, (ds - d).clamp(-16, 16) / 8, (c[:, 2:] - d).clamp(-32, 0) / 8,
                       m / MATCHABILITY_SCALE, grey], 1)
        self.last = self.head(self.body(x))
        return (torch.softmax(self.last, 1) * c).sum(1, keepdim=True)

    def hard(self, d, ds):
        return self.candidates(d, ds).gather(1, self.last.argmax(1, keepdim=True))

    def target_loss(self, d, ds, gt, v):
        dist = (self.candidates(d, ds) - gt).abs()
        near = dist < 1
        ok = v[:, 0] & near.any(1) & ~near.all(1)
        ce = F.cross_entropy(self.last, dist.argmin(1), reduction="none")[ok]
        return ce.mean() if ce.numel() else self.last.sum() * 0


class FusionZNCC(Fusion):
    """The two-way stage with the classical evidence of each candidate (``FusionStage(zncc=True)``: the 7x7 grey ZNCC at
    the network's disparity and at SGBM's, and their difference). Its first convolution is built after the head, as in
    the run that trained the shipped stage, so the seeds give that run's weights."""

    needs_right = True

    def __init__(self, width: int = 24):
        super().__init__(width)
        self.zncc = True
        self.body[0] = nn.Conv2d(9, width, 3, padding=1)


class FusionEvidence(FusionZNCC):
    """:class:`FusionZNCC` with more matching evidence per candidate (stage 35): the ZNCC over 3x3 windows (an edge
    straddles fewer of its pixels), and how much the 7x7 ZNCC at the candidate beats the better of its values 1 px
    either side (a peak or a slope), each with the two candidates' difference: 15 input channels."""

    def __init__(self, width: int = 24):
        super().__init__(width)
        self.body[0] = nn.Conv2d(15, width, 3, padding=1)

    def logit(self, left_norm, disparity, sgbm, sgbm_valid, matchability, right_norm=None):
        grey, rg = left_norm.mean(dim=1, keepdim=True), right_norm.mean(dim=1, keepdim=True)
        maps = candidate_maps(grey, disparity, sgbm, sgbm_valid, matchability)
        z7 = [zncc_scores(grey, rg, x, (-1.0, 0.0, 1.0), ZNCC_WINDOW) for x in (disparity, sgbm)]
        z = torch.cat([a[:, 1:2] for a in z7], dim=1)
        z3 = torch.cat([zncc_scores(grey, rg, x, (0.0,), 3) for x in (disparity, sgbm)], dim=1)
        peak = torch.cat([a[:, 1:2] - torch.maximum(a[:, :1], a[:, 2:]) for a in z7], dim=1)
        maps += [z, z[:, 1:] - z[:, :1], z3, z3[:, 1:] - z3[:, :1], peak, peak[:, 1:] - peak[:, :1]]
        return self.head(self.body(torch.cat(maps, dim=1)))


#: Windows (px) of the region evidence of :class:`FusionAggregate` (stage 41).
AGG_WINDOWS = (15, 41)


class FusionAggregate(FusionZNCC):
    """:class:`FusionZNCC` with the region's evidence (stage 41, ``agg``): box means over each of :data:`AGG_WINDOWS`
    of the candidates' ZNCC difference, SGBM's validity and their clipped disagreement (15 input channels). With
    ``context`` (``ctx``) a second dilated CNN runs on the 15 maps average-pooled 4x, its output brought back
    bilinearly and read by the head beside the full-resolution body's."""

    def __init__(self, width: int = 24, context: int = 0):
        super().__init__(width)
        self.body[0] = nn.Conv2d(9 + 3 * len(AGG_WINDOWS), width, 3, padding=1)
        self.context = None
        if context:
            from models.fusion import dilated_body
            self.context = dilated_body(9 + 3 * len(AGG_WINDOWS), context)
            self.head = nn.Conv2d(width + context, 1, 3, padding=1)
            nn.init.zeros_(self.head.weight)
            nn.init.constant_(self.head.bias, -2.0)

    def logit(self, left_norm, disparity, sgbm, sgbm_valid, matchability, right_norm=None):
        from models.rematch import box_mean
        grey, rg = left_norm.mean(dim=1, keepdim=True), right_norm.mean(dim=1, keepdim=True)
        maps = candidate_maps(grey, disparity, sgbm, sgbm_valid, matchability)
        z = torch.cat([zncc_scores(grey, rg, x, (0.0,), ZNCC_WINDOW) for x in (disparity, sgbm)], dim=1)
        zd = z[:, 1:] - z[:, :1]
        region = torch.cat([zd, sgbm_valid, maps[3].abs()], dim=1)
        maps += [z, zd] + [box_mean(region, w) for w in AGG_WINDOWS]
        x = torch.cat(maps, dim=1)
        hidden = self.body(x)
        if self.context is not None:
            c = self.context(F.avg_pool2d(x, 4, ceil_mode=True))
            hidden = torch.cat([hidden, F.interpolate(c, scale_factor=4, mode="bilinear",
                                                      align_corners=False)[..., :x.shape[-2], :x.shape[-1]]], dim=1)
        return self.head(hidden)


def with_sgbm(left, right, hint):
    ds, sv = sgbm_for(left, right, hint)
    return torch.from_numpy(ds)[None, None], torch.from_numpy(sv.astype("float32"))[None, None]


#: The maps each cached item carries for the stage (SGBM's filled disparity, its validity), in ``forward`` order.
SGBM_MAPS = ("ds", "sv")


def make_forward(base, fus, mode: str):
    """``forward(left, right, cspn_disparity, matchability, sgbm, sgbm_valid)``: the stage (``soft`` weight,
    ``hard`` choice, or the hand rule ``sgbm_where_valid``), then the shipped re-match stage."""
    def forward(left, right, dc, m, ds, sv):
        ln, rn = base.normalize(left.float()), base.normalize(right.float())
        d = fus(ln, dc, ds, sv, m, rn) if getattr(fus, "needs_right", False) else fus(ln, dc, ds, sv, m)
        if mode == "hard":
            d = fus.hard(dc, ds)
        elif mode == "sgbm_where_valid":
            d = torch.where(sv > 0, ds, dc)
        return base.rematch(ln, rn, d, m).clamp(0, 191)
    return forward


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cache", type=Path, required=True)
    ap.add_argument("--steps", type=int, default=1200)
    ap.add_argument("--eval-every", type=int, default=300)
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--background", type=int, default=0,
                    help="also a third candidate: the model's smallest disparity over this many px to the left")
    ap.add_argument("--width", type=int, default=24, help="channels of the stage's CNN")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--zncc", action="store_true",
                    help="also the ZNCC of each candidate (FusionZNCC: the classical evidence of which one matches)")
    ap.add_argument("--evidence", action="store_true",
                    help="FusionEvidence: the ZNCC evidence with 3x3 windows and the 7x7 peak at each candidate too")
    ap.add_argument("--context", choices=("agg", "ctx"), default=None,
                    help="stage 41: FusionAggregate, the region's evidence (agg), with a 1/4-resolution CNN (ctx)")
    ap.add_argument("--seed", type=int, default=0, help="offsets the torch and window seeds (0: 26b's own)")
    ap.add_argument("--attach", type=Path, default=None,
                    help="write the shipped checkpoint with this stage in it (models/fusion.py) to this path")
    ap.add_argument("--checks-only", action="store_true",
                    help="load the saved stage (DIR/fusion.pt, or fusion_background.pt) and run the final checks")
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)
    torch.manual_seed(args.seed)
    base = load_model(CHECKPOINT)
    base.rematch.eval()
    for p in base.rematch.parameters():
        p.requires_grad_(False)
    fus = (FusionAggregate(args.width, 16 if args.context == "ctx" else 0) if args.context else
           FusionBackground(args.width, args.background) if args.background else
           FusionEvidence(args.width) if args.evidence else FusionZNCC(args.width) if args.zncc else Fusion(args.width))
    name = ((f"fusion_{args.context}" if args.context else "fusion_background" if args.background else
             "fusion_evidence" if args.evidence else
             "fusion_zncc" if args.zncc else "fusion")
            + ("" if args.width == 24 else f"_w{args.width}") + (f"_seed{args.seed}" if args.seed else "") + ".pt")
    opt = torch.optim.Adam(fus.parameters(), lr=1e-3)
    cache = torch.load(args.cache / "c_train.pt")
    sg = args.cache / "c_train_sgbm.pt"
    if sg.exists():
        cache["ds"], cache["sv"] = torch.load(sg)
    else:
        t0 = time.time()
        pairs = [with_sgbm(cache["left"][i:i + 1], cache["right"][i:i + 1], cache["dcspn"][i:i + 1])
                 for i in range(cache["gt"].shape[0])]
        cache["ds"], cache["sv"] = torch.cat([p[0] for p in pairs]), torch.cat([p[1] for p in pairs])
        torch.save((cache["ds"], cache["sv"]), sg)
        print(f"SGBM on {len(pairs)} crops: {time.time() - t0:.0f} s", flush=True)
    held = torch.load(args.cache / "c_eval.pt")
    for items in held.values():
        for it in items:
            f = it.get("full", it)
            # the range from the model's own disparity (what the engine would have); on the unpadded pair
            ds, sv = with_sgbm(it["left"], it["right"], it["drem"])
            h, w = ds.shape[-2:]
            pad = (0, f["left"].shape[-1] - w, 0, f["left"].shape[-2] - h)
            f["ds"], f["sv"] = F.pad(ds, pad, mode="replicate"), F.pad(sv, pad)

    forward = make_forward(base, fus, "soft")

    def evaluate() -> dict:
        fus.eval()
        res = score_held_out(held, forward, SGBM_MAPS)
        fus.train()
        print(" | ".join(f"{k}: EPE {v['epe']:.3f} bad-1 {v['bad1']:.2f} bad-2 {v['bad2']:.2f} (visible "
                         f"{v['bad2_visible']:.2f}, left-only {v['bad2_left_only']:.2f})" for k, v in res.items()),
              flush=True)
        return res

    if args.checks_only:
        fus.load_state_dict(torch.load(args.cache / name))
        if args.attach:
            attach(fus, args, args.attach)
            return 0
        log = {"steps": args.steps, "checks": final_checks(base, fus, held)}
        if args.json:
            args.json.write_text(json.dumps(log, indent=2) + "\n")
        return 0
    log = {"steps": args.steps, "scores": {"0": evaluate()}}
    g = torch.Generator().manual_seed(1 + args.seed)
    t0 = time.time()
    for step in range(1, args.steps + 1):
        for pg in opt.param_groups:
            pg["lr"] = probe_lr(step, args.steps)
        win = sample_window(cache, g)
        dc, ds = win(cache["dcspn"]), win(cache["ds"])
        out = forward(win(cache["left"]), win(cache["right"]), dc, win(cache["m"]), ds, win(cache["sv"]))
        loss, v, gt = window_l1(out, win, cache)
        loss = loss + fus.target_loss(dc, ds, gt, v)
        optimise(opt, loss, step, t0)
        if step % args.eval_every == 0:
            log["scores"][str(step)] = evaluate()
    torch.save(fus.state_dict(), args.cache / name)
    if args.attach:
        attach(fus, args, args.attach)
    log["checks"] = final_checks(base, fus, held)
    if args.json:
        args.json.write_text(json.dumps(log, indent=2) + "\n")
    return 0


def attach(fus: Fusion, args, out: Path) -> None:
    """The shipped checkpoint with the two-candidate stage in it as ``models.fusion.FusionStage`` (same layers),
    ``fusion_width`` set and the fit recorded under ``fusion_fit``; checked by loading it back."""
    from models.checkpoint import TRAIN_FORMAT, read_checkpoint, save_state

    if type(fus) not in (Fusion, FusionZNCC):
        raise SystemExit("--attach: only the two-candidate stages have a shipped form (models/fusion.py)")
    obj = read_checkpoint(CHECKPOINT)
    key = "model_config" if obj["format"] == TRAIN_FORMAT else "config"
    state = {k: v for k, v in obj["model"].items() if not k.startswith("fusion.")}
    state.update({f"fusion.{k}": v for k, v in fus.state_dict().items()})
    fit = {"script": "bench/analysis/stage25/sgbm_fusion_probe.py", "cache": "bench/analysis/stage16/cache_frozen.py "
           "--train 1600 (stage 15's mix, seeds from 900000)", "steps": args.steps, "width": args.width,
           "torch_seed": 0, "window_seed": 1, "frozen": "every other weight (the shipped model's)"}
    fit["zncc"] = fus.zncc
    save_state(out, {**obj, key: {**obj[key], "fusion_width": args.width, "fusion_zncc": fit["zncc"]}, "model": state,
                     "fusion_fit": fit})
    model = load_model(out)
    assert model.fusion is not None and torch.equal(model.fusion.head.weight, fus.head.weight)
    print(f"wrote {out}", flush=True)


def final_checks(base, fus, held) -> dict:
    """Hard choice and the SGBM-where-valid rule on the held-out sets; Motorcycle at scale 1 and 2x."""
    fus.eval()
    out = {"held_out": {}, "motorcycle": {}}
    with torch.no_grad():
        for mode in ("soft", "hard", "sgbm_where_valid"):
            out["held_out"][mode] = score_held_out(held, make_forward(base, fus, mode), SGBM_MAPS)
            print(mode, out["held_out"][mode], flush=True)
        out["motorcycle"] = motorcycle_scales(base, fus)
    return out


def motorcycle_inputs(base, left, right, scale: float):
    """The pair at input ``scale`` (0.5: enlarged 2x) padded to /32, the frozen model's (CSPN disparity, matchability,
    re-match output) on it, SGBM's candidate and validity (range from the model, on the unpadded pair, then padded)
    and the unpadded size: ``(lt, rt, dc, m, dr, ds, sv, (h, w))``."""
    from bench.analysis.stage16.cache_frozen import frozen, padded_tensor
    from dsm_infer.runtime.scaling import resize_views

    lv, rv = resize_views(left, right, scale)
    hh, ww = lv.shape[:2]
    lt, rt = padded_tensor(lv), padded_tensor(rv)
    dc, m, dr = frozen(base, lt, rt)
    ds, sv = with_sgbm(lt[..., :hh, :ww], rt[..., :hh, :ww], dr[..., :hh, :ww])
    pad = (0, lt.shape[-1] - ww, 0, lt.shape[-2] - hh)
    return lt, rt, dc, m, dr, F.pad(ds, pad, mode="replicate"), F.pad(sv, pad), (hh, ww)


def motorcycle_scales(base, fus) -> dict:
    """bad-2 / EPE / left-only bad-2 of the model, SGBM (range from the model) and the stage (soft, hard) on
    Motorcycle at input scale 1 and 0.5 (enlarged 2x, as ``auto`` picks), maps restored to the input size."""
    from bench.analysis.errors.motorcycle_errors import left_only
    from bench.real_pairs import load_motorcycle
    from dsm_infer.runtime.scaling import restore_map

    left, right, gt = load_motorcycle()
    h, w = gt.shape
    known = np.isfinite(gt)
    lo = left_only(gt) & known
    truth = np.nan_to_num(gt)
    res: dict = {}
    for scale in (1.0, 0.5):
        lt, rt, dc, m, dr, ds, sv, (hh, ww) = motorcycle_inputs(base, left, right, scale)
        maps = {"model": dr, "sgbm": ds, **{f"stage_{mode}": make_forward(base, fus, mode)(lt, rt, dc, m, ds, sv)
                                            for mode in ("soft", "hard")}}
        row = {}
        for name, d in maps.items():
            e = np.abs(restore_map(d[0, 0, :hh, :ww].numpy(), (h, w), scale) - truth)
            row[name] = {"bad2": 100 * float((e[known] > 2).mean()), "epe": float(e[known].mean()),
                         "bad2_left_only": 100 * float((e[lo] > 2).mean())}
        res[str(scale)] = row
        print("Motorcycle at scale", scale, row, flush=True)
    return res


if __name__ == "__main__":
    sys.exit(main())
