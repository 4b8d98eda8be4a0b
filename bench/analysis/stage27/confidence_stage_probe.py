"""Probe: a confidence for the hybrid's final disparity (``models.confidence.ConfidenceStage``), fit on cached crops.

Why: the shipped model takes SGBM's value where its fusion stage says so (stage 26b), and its matchability (the
entropy of the network's own volume) ranks the errors of that hybrid less well than it ranked the network's
(Motorcycle bad-2 sparsification 5.3x optimal at scale 1, 3.9x before). This fits the stage on stage 25's cache
(``bench/analysis/stage16/cache_frozen.py``: 1,600 training crops of stage 15's mix; SGBM's maps from
``sgbm_fusion_probe.py``), every shipped weight frozen, and scores the bad-2 sparsification AUC over the optimal
(summed over a set's pairs, as ``bench/ablation.py`` ranks) of: the matchability; the candidates' agreement
``-|d_sgbm - d_net|``; the fusion's certainty ``|logit|``; and the stage, on the held-out generated pairs and on
Motorcycle (a check) at scale 1 and enlarged 2x.

    PYTHONPATH=. python bench/analysis/stage27/confidence_stage_probe.py --cache /tmp/probe --steps 1500 \
        --json bench/results/default_model/analysis_stage27/confidence_stage_probe.json

With ``--bf16-cache DIR`` (``cache_frozen.py --bf16``: the same crops, the network's score and matchability under
bf16, stage 27d) each step's window reads that cache's CSPN disparity and matchability with probability 0.5, and
the scores are given for both caches' inputs (``sharp_bf16``, ``photo_bf16``; Motorcycle ``1.0_bf16``, ``0.5_bf16``).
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
from bench.analysis.stage25.sgbm_fusion_probe import with_sgbm  # noqa: E402
from dsm_eval.confidence import Sparsification, sparsify  # noqa: E402
from models.checkpoint import load_model  # noqa: E402
from dsm_infer.classical.occlusion import right_view_batch  # noqa: E402
from models.confidence import ConfidenceStage  # noqa: E402
from models.occlusion import refill  # noqa: E402

CHECKPOINT = ROOT / "models/checkpoints/dsm-fast-default.pt"
SIGNALS = ("matchability", "agreement", "fusion_certainty", "stage")


def hybrid(base, left, right, dc, m, ds, sv, right_view=None):
    """The shipped fusion (hard choice) and re-match stages on cached CSPN output, then (``right_view``: SGBM's
    right-view disparity and validity, stage 30c) the occlusion refill: (final, fusion logit, ln, rn)."""
    ln, rn = base.normalize(left.float()), base.normalize(right.float())
    with torch.no_grad():
        z = base.fusion.logit(ln, dc, ds, sv, m, rn)
        final = base.rematch(ln, rn, torch.where(z > 0, ds, dc), m).clamp(0, 256)
        if right_view is not None:
            final = refill(final, *right_view)[0]
    return final, z, ln, rn


def with_right_view(left, right, hint) -> tuple[torch.Tensor, torch.Tensor]:
    """SGBM's right-view disparity and validity (the engine's function) for a (1, 3, H, W) pair, range from ``hint``."""
    d, v = right_view_batch(left.float().numpy(), right.float().numpy(), hint.detach().float().numpy())
    return torch.from_numpy(d), torch.from_numpy(v)


def signals(base, stage, left, right, dc, m, ds, sv, right_view=None):
    final, z, ln, rn = hybrid(base, left, right, dc, m, ds, sv, right_view)
    with torch.no_grad():
        c = stage(ln, rn, final, dc, ds, sv, z, m)
    return final, {"matchability": m, "agreement": -(ds - dc).abs(), "fusion_certainty": z.abs(), "stage": c}


def ranking(items) -> dict:
    """{signal: pooled AUC / optimal} and the set's bad-2 from [(final, gt, valid, {signal: map})]."""
    out, bad = {}, []
    for name in SIGNALS:
        sp = [sparsify(f, g, v, s[name]) for f, g, v, s in items]
        out[name] = Sparsification((), sum(x.auc for x in sp), sum(x.optimal for x in sp)).ratio
    for f, g, v, _ in items:
        bad.append(np.abs(f - g)[v] > 2)
    out["bad2"] = 100 * float(np.concatenate(bad).mean())
    return out


def np2(t, h, w):
    return t[0, 0, :h, :w].float().numpy()


def held_out(base, stage, held) -> dict:
    stage.eval()
    res = {}
    for name, its in held.items():
        items = []
        for it in its:
            f = it.get("full", it)
            h, w = it["gt"].shape[-2:]
            final, sig = signals(base, stage, f["left"], f["right"], f["dcspn"], f["m"], f["ds"], f["sv"],
                                 (f["dr"], f["vr"]) if "dr" in f else None)
            items.append((np2(final, h, w), np2(it["gt"], h, w), np2(it["valid"], h, w) > 0,
                          {k: np2(v, h, w) for k, v in sig.items()}))
        res[name] = ranking(items)
    stage.train()
    print(json.dumps(res), flush=True)
    return res


def motorcycle(base, stage, bf16: bool = False, refill_on: bool = False) -> dict:
    """Motorcycle at input scale 1 and 0.5 (enlarged 2x, as ``auto`` picks), maps restored to the input size;
    ``bf16``: also with the network's score and matchability under bf16 autocast (keys ``1.0_bf16``, ``0.5_bf16``)."""
    from bench.analysis.stage16 import cache_frozen
    from bench.analysis.stage25.sgbm_fusion_probe import motorcycle_inputs
    from bench.real_pairs import load_motorcycle
    from dsm_infer.runtime.scaling import restore_map

    stage.eval()
    left, right, gt = load_motorcycle()
    h, w = gt.shape
    known = np.isfinite(gt)
    res = {}
    for scale, on in [(1.0, False), (0.5, False)] + ([(1.0, True), (0.5, True)] if bf16 else []):
        cache_frozen.BF16["on"] = on
        lt, rt, dc, m, dr, ds, sv, (hh, ww) = motorcycle_inputs(base, left, right, scale)
        right_view = None
        if refill_on:  # on the unpadded pair, padded as SGBM's left maps are
            d_r, v_r = with_right_view(lt[..., :hh, :ww], rt[..., :hh, :ww], dr[..., :hh, :ww])
            pad = (0, lt.shape[-1] - ww, 0, lt.shape[-2] - hh)
            right_view = (F.pad(d_r, pad, mode="replicate"), F.pad(v_r, pad))
        final, sig = signals(base, stage, lt, rt, dc, m, ds, sv, right_view)
        back = lambda t: restore_map(np2(t, hh, ww), (h, w), scale)  # noqa: E731
        res[str(scale) + ("_bf16" if on else "")] = ranking([(back(final), np.nan_to_num(gt), known,
                                                                {k: back(v) for k, v in sig.items()})])
    cache_frozen.BF16["on"] = False
    stage.train()
    print("Motorcycle", json.dumps(res), flush=True)
    return res


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cache", type=Path, required=True)
    ap.add_argument("--checkpoint", type=Path, default=CHECKPOINT,
                    help="the frozen model (default: the shipped one; --attach writes onto it)")
    ap.add_argument("--steps", type=int, default=1500)
    ap.add_argument("--eval-every", type=int, default=500)
    ap.add_argument("--width", type=int, default=12)
    ap.add_argument("--occlusion", action="store_true", help="the stage also reads the occlusion margin (stage 27b)")
    ap.add_argument("--band", action="store_true", help="the stage also reads the fattening margin (stage 42)")
    ap.add_argument("--left-only-weight", type=float, default=1.0,
                    help="stage 42: the cross-entropy of the left-only pixels (the generators' exact masks) counted "
                         "this many times")
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--save", type=Path, default=None, help="write the stage's weights here")
    ap.add_argument("--load", type=Path, default=None, help="start from these weights (with --steps 0: score them)")
    ap.add_argument("--bf16-cache", type=Path, default=None,
                    help="a cache_frozen.py --bf16 twin of --cache: half the windows read its network outputs")
    ap.add_argument("--refill", action="store_true",
                    help="stage 30c: the occlusion refill (SGBM's right view per crop) before the confidence stage")
    ap.add_argument("--rank", type=float, default=0.0,
                    help="stage 37e: add this weight times a pairwise ranking loss (each window's bad-2 pixels against "
                         "as many of its good ones, softplus of the logit difference) to the cross-entropy")
    ap.add_argument("--attach", type=Path, default=None,
                    help="write the shipped checkpoint with this stage in it (models/confidence.py) to this "
                         "path; give the run's --steps and --width, which the checkpoint records")
    args = ap.parse_args(argv)
    torch.set_num_threads(2)
    torch.manual_seed(0)
    base = load_model(args.checkpoint).eval()
    for p in base.parameters():
        p.requires_grad_(False)
    stage = ConfidenceStage(args.width, args.occlusion, args.band)
    if args.load:
        stage.load_state_dict(torch.load(args.load))
    if args.attach:
        attach(stage, args)
        return 0
    opt = torch.optim.Adam(stage.parameters(), lr=1e-3)
    cache = torch.load(args.cache / "c_train.pt")
    cache["ds"], cache["sv"] = torch.load(args.cache / "c_train_sgbm.pt")
    held = torch.load(args.cache / "c_eval.pt")
    held.pop("moto")  # scored at both scales by motorcycle()
    twin = None
    if args.bf16_cache:
        twin = torch.load(args.bf16_cache / "c_train.pt")
        assert torch.equal(twin["gt"], cache["gt"]), "the bf16 cache holds other crops"
        twin = {k: twin[k] for k in ("dcspn", "m")}
        held_bf16 = torch.load(args.bf16_cache / "c_eval.pt")
        held_bf16.pop("moto")
        for name, items in held_bf16.items():
            held[name + "_bf16"] = items
    for items in held.values():
        for it in items:
            ds, sv = with_sgbm(it["left"], it["right"], it["drem"])
            it["ds"], it["sv"] = ds, sv
            if args.refill:
                it["dr"], it["vr"] = with_right_view(it["left"], it["right"], it["drem"])
    if args.refill:
        rv = args.cache / "c_train_sgbm_right.pt"
        if rv.exists():
            cache["dr"], cache["vr"] = torch.load(rv)
        else:
            maps = [with_right_view(cache["left"][i:i + 1], cache["right"][i:i + 1], cache["dcspn"][i:i + 1])
                    for i in range(cache["gt"].shape[0])]
            cache["dr"], cache["vr"] = torch.cat([x[0] for x in maps]), torch.cat([x[1] for x in maps])
            torch.save((cache["dr"], cache["vr"]), rv)
    log = {"steps": args.steps, "width": args.width, "occlusion": args.occlusion, "band": args.band,
           "left_only_weight": args.left_only_weight, "refill": args.refill,
           "rank": args.rank,
           "bf16_cache": str(args.bf16_cache) if args.bf16_cache else None,
           "scores": {"0": held_out(base, stage, held)}}
    g = torch.Generator().manual_seed(1)
    coin = torch.Generator().manual_seed(2)  # its own stream: the windows are 27c's
    pairs_g = torch.Generator().manual_seed(3)  # the ranking loss's pairs: their own stream too
    t0 = time.time()
    for step in range(1, args.steps + 1):
        for pg in opt.param_groups:
            pg["lr"] = probe_lr(step, args.steps)
        win = sample_window(cache, g)
        src = twin if twin is not None and torch.rand((), generator=coin) < 0.5 else cache
        dc, m, ds = win(src["dcspn"]), win(src["m"]), win(cache["ds"])
        final, z, ln, rn = hybrid(base, win(cache["left"]), win(cache["right"]), dc, m, ds, win(cache["sv"]),
                                  (win(cache["dr"]), win(cache["vr"])) if args.refill else None)
        gt = win(cache["gt"])
        v = win(cache["valid"]) & (gt > 0) & (gt < 191)
        logit = stage(ln, rn, final, dc, ds, win(cache["sv"]), z, m)
        weight = (1.0 + (args.left_only_weight - 1.0) * (~win(cache["noc"])).float()
                  if args.left_only_weight != 1.0 else None)
        loss = ConfidenceStage.loss(logit, final, gt, v, weight)
        if args.rank:
            loss = loss + args.rank * ranking_loss(logit, final, gt, v, pairs_g)
        optimise(opt, loss, step, t0)
        if step % args.eval_every == 0:
            log["scores"][str(step)] = held_out(base, stage, held)
    if args.save:
        torch.save(stage.state_dict(), args.save)
    log["motorcycle"] = motorcycle(base, stage, bf16=twin is not None, refill_on=args.refill)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(log, indent=2) + "\n")
    return 0


def ranking_loss(logit, final, truth, valid, g: torch.Generator, pairs: int = 2048) -> torch.Tensor:
    """Mean over the windows of ``softplus(logit_bad - logit_good)`` for up to ``pairs`` random pairs of a bad-2 pixel
    and a good one of the same window: the order the bad-2 sparsification curve reads, within each image."""
    bad = valid & ((final - truth).abs() > 2.0)
    good = valid & ~bad
    terms = []
    for b in range(logit.shape[0]):
        lb, lg = logit[b][bad[b]], logit[b][good[b]]
        k = min(pairs, lb.numel(), lg.numel())
        if k == 0:
            continue
        ib = torch.randint(0, lb.numel(), (k,), generator=g)
        ig = torch.randint(0, lg.numel(), (k,), generator=g)
        terms.append(F.softplus(lb[ib] - lg[ig]).mean())
    return torch.stack(terms).mean() if terms else logit.sum() * 0


def attach(stage: ConfidenceStage, args) -> None:
    """The shipped checkpoint with the stage in it, ``confidence_width`` set and the fit recorded under
    ``confidence_fit``; checked by loading it back."""
    from models.checkpoint import TRAIN_FORMAT, read_checkpoint, save_state

    obj = read_checkpoint(args.checkpoint)
    key = "model_config" if obj["format"] == TRAIN_FORMAT else "config"
    state = {k: v for k, v in obj["model"].items() if not k.startswith("confidence.")}
    state.update({f"confidence.{k}": v for k, v in stage.state_dict().items()})
    fit = {"script": "bench/analysis/stage27/confidence_stage_probe.py",
           "cache": "bench/analysis/stage16/cache_frozen.py --train 1600 (stage 15's mix, seeds from 900000)",
           "steps": args.steps, "width": args.width,
           "torch_seed": 0, "window_seed": 1, "frozen": "every other weight (the shipped model's)"}
    fit["occlusion"] = args.occlusion
    save_state(args.attach, {**obj, key: {**obj[key], "confidence_width": args.width,
                                          "confidence_occlusion": args.occlusion}, "model": state,
                             "confidence_fit": fit})
    model = load_model(args.attach)
    assert model.confidence is not None and torch.equal(model.confidence.head.weight, stage.head.weight)
    print(f"wrote {args.attach}", flush=True)


if __name__ == "__main__":
    sys.exit(main())
