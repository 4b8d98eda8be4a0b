"""Stage 37: the CSPN's kernel net refit for the hybrid, through the frozen fusion and re-match stages.

The kernel net was trained (stages 1-13) when the CSPN's output was the model's answer; since stages 15 and 26 it
feeds the fusion stage (which takes SGBM's value where that is better) and the re-match stage. This retrains only
the kernel net on the model's final disparity: the initial disparity and matchability as the engine gives them
(``cache_initial.py``), the CSPN, the fusion stage (its training blend) and the re-match stage, every other weight
frozen; L1 over the valid pixels with the left-only ones (the generators' exact occlusion masks) counted twice
(``post_stage_probe.window_l1``), Adam at ``--lr`` with the probes' 50-step warm-up and halvings at 50 / 75 %, batches
of 4 random 128x256 windows of stage 25's 1,600 cached crops, seeds torch 0 / windows 1.

Scored in PyTorch (the fusion's hard choice, as exported) on the cache's held-out sets (24 sharp, 16 default photo
pairs of 256x512; Motorcycle at scale 1 as a check) and Motorcycle enlarged 2x, for the shipped kernel net and the
refit one: bad-2 / EPE, left-only bad-2, and the confidence stage's (unchanged) AUC over the optimal.

    PYTHONPATH=. python bench/analysis/stage37/cspn_refit_probe.py --cache /tmp/probe --steps 1000 \
        --json bench/results/default_model/analysis_stage37/cspn_refit.json
"""

from __future__ import annotations

import argparse
import copy
import json
import sys
import time
from pathlib import Path

import numpy as np
import torch

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.analysis.anisotropic_scale_probe import EXPORT_SETTINGS, SHIPPED_CHECKPOINT  # noqa: E402
from bench.analysis.stage16.cache_frozen import padded_tensor  # noqa: E402
from bench.analysis.stage16.post_stage_probe import optimise, probe_lr, sample_window, window_l1  # noqa: E402
from bench.analysis.stage25.sgbm_fusion_probe import with_sgbm  # noqa: E402
from bench.analysis.stage37.cache_initial import initial_maps  # noqa: E402
from dsm_eval.confidence import mean_sparsification, sparsify  # noqa: E402
from models.checkpoint import load_model  # noqa: E402


def final(net, left, right, d0, m, ds, sv, confidence: bool = False):
    """The model's refine stages on given initial maps: (final disparity, confidence logit or None)."""
    conf = net.confidence
    if not confidence:
        net.confidence = None
    try:
        return net.refine_with_confidence(left, d0, m, right, sgbm=ds, sgbm_valid=sv)
    finally:
        net.confidence = conf


def held_out_inputs(cache: Path) -> dict[str, list[dict]]:
    """Per held-out set, per item: the padded inputs, the initial maps, SGBM's maps and the truth."""
    held, init = torch.load(cache / "c_eval.pt"), torch.load(cache / "c_eval_init.pt")
    sets: dict[str, list[dict]] = {}
    for name, items in held.items():
        for it, (d0, m) in zip(items, init[name]):
            f = it.get("full", it)
            h, w = it["gt"].shape[-2:]
            ds, sv = with_sgbm(it["left"], it["right"], d0[..., :h, :w])
            pad = (0, f["left"].shape[-1] - w, 0, f["left"].shape[-2] - h)
            sets.setdefault(name, []).append(dict(
                left=f["left"].float(), right=f["right"].float(), d0=d0, m=m,
                ds=torch.nn.functional.pad(ds, pad, mode="replicate"), sv=torch.nn.functional.pad(sv, pad),
                gt=it["gt"], valid=it["valid"], noc=it["noc"]))
    return sets


def motorcycle_2x(net) -> dict:
    """Motorcycle enlarged 2x as ``auto`` runs it (the enlarged refine graph: no re-match stage), maps brought back by
    blocks: bad-2 / EPE / AUC over the optimal."""
    from bench.real_pairs import load_motorcycle
    from dsm_infer.runtime.scaling import resize_views, restore_blocks

    left, right, gt = load_motorcycle()
    lv, rv = resize_views(left, right, 0.5)
    hh, ww = lv.shape[:2]
    lt, rt = padded_tensor(lv), padded_tensor(rv)
    d0, m = initial_maps(net, lt, rt)
    ds, sv = with_sgbm(lt[..., :hh, :ww], rt[..., :hh, :ww], d0[..., :hh, :ww])
    pad = (0, lt.shape[-1] - ww, 0, lt.shape[-2] - hh)
    with torch.no_grad():
        out, logit = net.refine_with_confidence(lt, d0, m, rt, sgbm=torch.nn.functional.pad(ds, pad, mode="replicate"),
                                                sgbm_valid=torch.nn.functional.pad(sv, pad), enlarged=True)
    d, c = restore_blocks(out[0, 0, :hh, :ww].numpy(), torch.sigmoid(logit)[0, 0, :hh, :ww].numpy(), gt.shape, 0.5)
    return score_maps([(d, c, np.nan_to_num(gt), np.isfinite(gt), None)])


def score_maps(maps) -> dict:
    """Pooled bad-2 / EPE (and left-only bad-2 where the masks are given) and the mean AUC over the optimal."""
    errs, occ, sp = [], [], []
    for d, c, gt, valid, noc in maps:
        e = np.abs(d - gt)[valid]
        errs.append(e)
        if noc is not None:
            occ.append(~noc[valid])
        sp.append(sparsify(d, np.where(valid, gt, np.nan), valid, c))
    e = np.concatenate(errs)
    s = mean_sparsification(sp)
    out = {"bad2": 100.0 * float((e > 2).mean()), "epe": float(e.mean()), "auc_ratio": s.auc / s.optimal}
    if occ:
        o = np.concatenate(occ)
        out["bad2_left_only"] = 100.0 * float((e[o] > 2).mean())
        out["bad2_visible"] = 100.0 * float((e[~o] > 2).mean())
    return out


def evaluate(net, sets) -> dict:
    net.eval()
    res = {}
    with torch.no_grad():
        for name, items in sets.items():
            maps = []
            for it in items:
                out, logit = final(net, it["left"], it["right"], it["d0"], it["m"], it["ds"], it["sv"], True)
                h, w = it["gt"].shape[-2:]
                maps.append((out[0, 0, :h, :w].numpy(), torch.sigmoid(logit)[0, 0, :h, :w].numpy(),
                             it["gt"][0, 0].numpy(), it["valid"][0, 0].numpy(), it["noc"][0, 0].numpy()))
            res[name] = score_maps(maps)
    res["moto_2x"] = motorcycle_2x(net)
    print(" | ".join(f"{k}: " + " ".join(f"{a} {b:.3f}" for a, b in v.items()) for k, v in res.items()), flush=True)
    return res


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cache", type=Path, required=True)
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--lr", type=float, default=2e-4, help="peak learning rate")
    ap.add_argument("--eval-every", type=int, default=250)
    ap.add_argument("--truncate", type=float, default=0.0,
                    help="px: the L1 of each pixel capped at this (a loss that ignores errors beyond it, as bad-2 "
                         "does); 0: plain L1")
    ap.add_argument("--save", type=Path, default=None, help="write the refit kernel net's state here")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    torch.set_num_threads(2)
    torch.manual_seed(0)
    net = load_model(SHIPPED_CHECKPOINT, **EXPORT_SETTINGS)
    for p in net.parameters():
        p.requires_grad_(False)
    kernel = net.refinement.kernel
    for p in kernel.parameters():
        p.requires_grad_(True)
    sets = held_out_inputs(args.cache)
    log: dict = {"steps": args.steps, "lr": args.lr, "truncate": args.truncate,
                 "scores": {"shipped": evaluate(net, sets)}}
    cache = torch.load(args.cache / "c_train.pt")
    cache.update(torch.load(args.cache / "c_train_init.pt"))
    cache["ds"], cache["sv"] = torch.load(args.cache / "c_train_sgbm.pt")
    opt = torch.optim.Adam(kernel.parameters(), lr=args.lr)
    g = torch.Generator().manual_seed(1)
    t0 = time.time()
    for step in range(1, args.steps + 1):
        net.eval()  # the kernel net's batch norms keep their statistics (batches of 4 windows)
        net.fusion.train()  # the fusion blends, as it was trained
        for pg in opt.param_groups:
            pg["lr"] = probe_lr(step, args.steps) * args.lr / 1e-3
        win = sample_window(cache, g)
        out, _ = final(net, win(cache["left"]).float(), win(cache["right"]).float(), win(cache["d0"]),
                       win(cache["m"]), win(cache["ds"]), win(cache["sv"]))
        loss, _, _ = window_l1(out, win, cache, cap=args.truncate or None)
        optimise(opt, loss, step, t0)
        if step % args.eval_every == 0 or step == args.steps:
            log["scores"][str(step)] = evaluate(net, sets)
    log["train_s"] = time.time() - t0
    if args.save:
        torch.save(copy.deepcopy(kernel.state_dict()), args.save)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(log, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
