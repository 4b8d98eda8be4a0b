"""Stage 38: the refine graph of enlarged runs, its fusion and confidence stages fit on what enlarged runs see.

On ``cache_enlarged.py``'s cache (crops enlarged 2x as the engine enlarges a pair, SGBM on them), through that
graph's own stages (the CSPN's disparity, the fusion of enlarged runs, no re-match: ``DSMNet.refine_with_confidence
(enlarged=True)``), every shipped weight frozen:

- ``--fusion-steps N``: first refits the fusion of enlarged runs (the two-candidate stage of ``stage25/
  sgbm_fusion_probe.py``, ZNCC inputs, width 12, from the shipped weights; L1 with left-only pixels twice, plus the
  nearer-candidate cross-entropy), then fits the confidence on its output;
- the confidence stage (``models.confidence.ConfidenceStage``, from zero as stage 27c), cross-entropy plus
  ``--rank`` times stage 37e's pairwise ranking term, towards "bad-2" counted in the input's pixels
  (``--threshold input``: over 4 px of the enlarged pair's, what a user reads once the maps come back) or in the
  network's (``network``: over 2 px, how the shipped stage was fit).

Scores (bad-2 counted in input px): the held-out enlarged sets' bad-2 / EPE and the bad-2 sparsification AUC over
the optimal (pooled over a set's pairs) of the shipped stage and the fitted one; Motorcycle enlarged 2x (a check),
the maps restored to the input size by blocks as the engine restores them.

    PYTHONPATH=. python bench/analysis/stage38/enlarged_stage_probe.py --cache /tmp/probe_enl --steps 2000 --rank 1 \
        --save /tmp/probe_enl/confidence_a.pt --json bench/results/default_model/analysis_stage38/probe_a.json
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

from bench.analysis.stage16.cache_frozen import CHECKPOINT, padded_tensor  # noqa: E402
from bench.analysis.stage16.post_stage_probe import optimise, probe_lr, sample_window, window_l1  # noqa: E402
from bench.analysis.stage25.sgbm_fusion_probe import FusionZNCC  # noqa: E402
from bench.analysis.stage27.confidence_stage_probe import ranking_loss  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from bench.analysis.stage38.cache_enlarged import frozen_enlarged  # noqa: E402
from bench.real_pairs import load_motorcycle  # noqa: E402
from dsm_eval.confidence import Sparsification, sparsify  # noqa: E402
from dsm_infer.runtime.scaling import resize_views, restore_blocks  # noqa: E402
from models.checkpoint import load_model  # noqa: E402
from models.confidence import ConfidenceStage  # noqa: E402

#: The enlargement the cache and Motorcycle's check run at (input px per network px).
SCALE = 0.5


def refine_enlarged(base, fusion, stage, left, right, dc, m, ds, sv):
    """(final disparity, shipped confidence logit, ``stage``'s logit or None) of the graph of enlarged runs with
    ``fusion`` in it, on cached maps."""
    ln, rn = base.normalize(left.float()), base.normalize(right.float())
    with torch.no_grad():
        final, z = fusion(ln, dc, ds, sv, m, rn, with_logit=True)
        shipped = base.confidence_enlarged(ln, rn, final, dc, ds, sv, z, m)
    return final, shipped, (None if stage is None else stage(ln, rn, final, dc, ds, sv, z, m)), z, ln, rn


def pooled(items) -> dict:
    """bad-2 %, EPE and, per signal, AUC / optimal pooled over ``items``: [(final, gt, valid, {name: conf})]."""
    out = {}
    for name in items[0][3]:
        sp = [sparsify(f, g, v, s[name]) for f, g, v, s in items]
        out[name] = Sparsification((), sum(x.auc for x in sp), sum(x.optimal for x in sp)).ratio
    err = np.concatenate([np.abs(f - g)[v] for f, g, v, _ in items])
    out["bad2"], out["epe"] = 100 * float((err > 2).mean()), float(err.mean())
    return out


def held_out(base, fusion, stage, held) -> dict:
    res = {}
    with torch.no_grad():
        for name, its in held.items():
            items = []
            for it in its:
                final, shipped, c, *_ = refine_enlarged(base, fusion, stage, it["left"], it["right"], it["dcspn"],
                                                        it["m"], it["ds"], it["sv"])
                sig = {"matchability": it["m"], "shipped": shipped, **({"stage": c} if c is not None else {})}
                np2 = lambda t: t[0, 0].float().numpy()  # noqa: E731
                items.append((np2(final) * SCALE, np2(it["gt"]) * SCALE, np2(it["valid"]) > 0,
                              {k: np2(v) for k, v in sig.items()}))
            res[name] = pooled(items)
    print(json.dumps(res), flush=True)
    return res


def motorcycle(base, fusion, stage) -> dict:
    """Motorcycle enlarged 2x through the graph of enlarged runs, restored by blocks (the engine's
    ``scaling.restore_blocks``) for each confidence."""
    left, right, gt = load_motorcycle()
    h, w = gt.shape
    lv, rv = resize_views(left, right, SCALE)
    hh, ww = lv.shape[:2]
    lt, rt = padded_tensor(lv), padded_tensor(rv)
    maps = frozen_enlarged(base, lt, rt)
    with torch.no_grad():
        final, shipped, c, *_ = refine_enlarged(base, fusion, stage, lt, rt, maps["dcspn"], maps["m"], maps["ds"],
                                                maps["sv"])
    crop = lambda t: t[0, 0, :hh, :ww].float().numpy()  # noqa: E731
    sig = {"shipped": shipped, **({"stage": c} if c is not None else {})}
    restored = {k: restore_blocks(crop(final), crop(v), (h, w), SCALE) for k, v in sig.items()}
    d = next(iter(restored.values()))[0]
    res = pooled([(d, np.nan_to_num(gt), np.isfinite(gt), {k: v[1] for k, v in restored.items()})])
    print("Motorcycle 2x", json.dumps(res), flush=True)
    return res


def fit_fusion(base, cache, steps: int) -> torch.nn.Module:
    """The fusion of enlarged runs refit on the cache from its shipped weights; returns the model's stage with them."""
    fus = FusionZNCC(base.fusion_enlarged.head.weight.shape[1])
    fus.load_state_dict(base.fusion_enlarged.state_dict())
    opt = torch.optim.Adam(fus.parameters(), lr=1e-3)
    g, t0 = torch.Generator().manual_seed(1), time.time()
    for step in range(1, steps + 1):
        for pg in opt.param_groups:
            pg["lr"] = probe_lr(step, steps)
        win = sample_window(cache, g)
        dc, ds = win(cache["dcspn"]), win(cache["ds"])
        ln, rn = base.normalize(win(cache["left"]).float()), base.normalize(win(cache["right"]).float())
        out = fus(ln, dc, ds, win(cache["sv"]), win(cache["m"]), rn)
        loss, v, gt = window_l1(out, win, cache)
        optimise(opt, loss + fus.target_loss(dc, ds, gt, v), step, t0)
    stage = copy.deepcopy(base.fusion_enlarged)
    stage.load_state_dict(fus.state_dict())
    return stage.eval()


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cache", type=Path, required=True)
    ap.add_argument("--extra-cache", type=Path, default=None,
                    help="a second cache_enlarged.py cache (other seeds) whose training crops join --cache's")
    ap.add_argument("--checkpoint", type=Path, default=CHECKPOINT)
    ap.add_argument("--steps", type=int, default=2000, help="the confidence stage's steps")
    ap.add_argument("--fusion-steps", type=int, default=0, help="refit the fusion first for this many steps")
    ap.add_argument("--width", type=int, default=8)
    ap.add_argument("--rank", type=float, default=1.0)
    ap.add_argument("--threshold", choices=("input", "network"), default="input")
    ap.add_argument("--save", type=Path, default=None, help="write the confidence stage's weights here")
    ap.add_argument("--save-fusion", type=Path, default=None, help="write the refit fusion's weights here")
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--seed", type=int, default=0,
                    help="offsets the stage's initial weights and its window and ranking-pair streams (fit-to-fit "
                         "spread)")
    args = ap.parse_args(argv)
    torch.set_num_threads(2)
    torch.manual_seed(args.seed)
    base = load_model(args.checkpoint).eval()
    if base.fusion_enlarged is None:
        raise SystemExit(f"{args.checkpoint}: no refine stages of enlarged runs (DSMConfig.enlarged_stages)")
    for p in base.parameters():
        p.requires_grad_(False)
    cache = torch.load(args.cache / "c_train.pt")
    if args.extra_cache:
        more = torch.load(args.extra_cache / "c_train.pt")
        for k in list(cache):  # key by key, so that the two caches and their union are not all held at once
            cache[k] = torch.cat([cache[k], more.pop(k)])
        del more
    held = torch.load(args.cache / "c_eval.pt")
    log: dict = {k: (str(v) if isinstance(v, Path) else v) for k, v in vars(args).items()}
    fusion = base.fusion_enlarged
    log["shipped"] = {"held_out": held_out(base, fusion, None, held), "motorcycle": motorcycle(base, fusion, None)}
    if args.fusion_steps:
        fusion = fit_fusion(base, cache, args.fusion_steps)
        if args.save_fusion:
            torch.save(fusion.state_dict(), args.save_fusion)
        log["fusion"] = {"held_out": held_out(base, fusion, None, held), "motorcycle": motorcycle(base, fusion, None)}
    k = 1 / SCALE if args.threshold == "input" else 1.0
    stage = ConfidenceStage(args.width)
    opt = torch.optim.Adam(stage.parameters(), lr=1e-3)
    g, pairs_g = torch.Generator().manual_seed(1 + 10 * args.seed), torch.Generator().manual_seed(3 + 10 * args.seed)
    t0 = time.time()
    for step in range(1, args.steps + 1):
        for pg in opt.param_groups:
            pg["lr"] = probe_lr(step, args.steps)
        win = sample_window(cache, g)
        final, _, logit, *_ = refine_enlarged(base, fusion, stage, win(cache["left"]), win(cache["right"]),
                                              win(cache["dcspn"]), win(cache["m"]), win(cache["ds"]), win(cache["sv"]))
        gt = win(cache["gt"])
        v = win(cache["valid"]) & (gt > 0) & (gt < base.cfg.max_disparity - 1)
        loss = ConfidenceStage.loss(logit, final / k, gt / k, v)
        if args.rank:
            loss = loss + args.rank * ranking_loss(logit, final / k, gt / k, v, pairs_g)
        optimise(opt, loss, step, t0)
    stage.eval()
    if args.save:
        torch.save(stage.state_dict(), args.save)
    log["stage"] = {"held_out": held_out(base, fusion, stage, held), "motorcycle": motorcycle(base, fusion, stage)}
    write_result(args.json, log)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
