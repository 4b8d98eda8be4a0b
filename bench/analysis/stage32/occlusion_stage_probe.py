"""Stage 32 probe: a learned correction after the occlusion refill (docs/experiments/stages.md, stage 32).

The shipped model's hybrid (fusion, re-match) on stage 25's cache, then the weight-free refill from SGBM's right view
(:func:`models.occlusion.refill`), then a small full-resolution CNN that reads the refilled disparity and what the
refill did, and adds a residual (zero-initialised head: it starts as the refill). Every shipped weight frozen. Scores
bad-2 / EPE of the final disparity on the cache's held-out sets and on Motorcycle (a check) at scale 1 and 2x:
without the refill, with it, and with the stage after it.

    PYTHONPATH=. python bench/analysis/stage32/occlusion_stage_probe.py --cache /tmp/probe --steps 2000 \
        --json bench/results/default_model/analysis_stage32/occlusion_stage_probe.json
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

from bench.analysis.stage16.post_stage_probe import optimise, probe_lr, sample_window, window_l1  # noqa: E402
from bench.analysis.stage25.sgbm_fusion_probe import with_sgbm  # noqa: E402
from bench.analysis.stage27.confidence_stage_probe import CHECKPOINT, np2, with_right_view  # noqa: E402
from models.checkpoint import load_model  # noqa: E402
from models.confidence import occlusion_margin  # noqa: E402
from models.fine import MATCHABILITY_SCALE, sample_along_x  # noqa: E402
from models.fusion import DIFF_CLIP, DIFF_SCALE, DISPARITY_SCALE, ZNCC_WINDOW, dilated_body, zero_head  # noqa: E402
from models.occlusion import refill  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from models.rematch import zncc_scores  # noqa: E402

INPUTS = 11


class OcclusionCorrection(nn.Module):
    """refilled disparity + what the refill did + image -> refilled + residual (px)."""

    def __init__(self, width: int = 16):
        super().__init__()
        self.body = dilated_body(INPUTS, width)
        self.head = zero_head(width, 0.0)

    def forward(self, ln, rn, before, after, done, right_d, right_v, matchability):
        grey, rg = ln.mean(dim=1, keepdim=True), rn.mean(dim=1, keepdim=True)
        d = after

        def clip(x):
            return x.clamp(-DIFF_CLIP, DIFF_CLIP) / DIFF_SCALE

        seen = sample_along_x(right_d, d)  # the right view's disparity where the refilled value lands
        seen_v = sample_along_x(right_v, d)
        maps = [d / DISPARITY_SCALE, clip(before - d), done, clip(seen - d) * seen_v, seen_v,
                clip(occlusion_margin(d)), zncc_scores(grey, rg, d, (0.0,), ZNCC_WINDOW),
                matchability / MATCHABILITY_SCALE, ln]
        return d + self.head(self.body(torch.cat(maps, dim=1)))


def refill_cache(path: Path) -> tuple[dict, dict]:
    """Stage 25's cache at ``path`` with SGBM's left and right views (``c_train_sgbm.pt``, ``c_train_sgbm_right.pt``:
    ``confidence_stage_probe.py --refill``) on the training crops and on each held-out item (Motorcycle left out):
    (training cache, held-out sets)."""
    cache = torch.load(path / "c_train.pt")
    cache["ds"], cache["sv"] = torch.load(path / "c_train_sgbm.pt")
    cache["dr"], cache["vr"] = torch.load(path / "c_train_sgbm_right.pt")
    held = torch.load(path / "c_eval.pt")
    held.pop("moto")
    for items in held.values():
        for it in items:
            it["ds"], it["sv"] = with_sgbm(it["left"], it["right"], it["drem"])
            it["dr"], it["vr"] = with_right_view(it["left"], it["right"], it["drem"])
    return cache, held


def hybrid(base, left, right, dc, m, ds, sv, dr, vr):
    """(before the refill, after it, refilled mask, ln, rn) from the cached CSPN output."""
    ln, rn = base.normalize(left.float()), base.normalize(right.float())
    with torch.no_grad():
        z = base.fusion.logit(ln, dc, ds, sv, m, rn)
        f0 = base.rematch(ln, rn, torch.where(z > 0, ds, dc), m).clamp(0, 256)
        f1, done = refill(f0, dr, vr)
    return f0, f1, done, ln, rn


def scores(items) -> dict:
    out = {}
    for k in items[0][2]:
        e = np.concatenate([np.abs(v[k] - g)[val] for g, val, v in items])
        out[k] = {"bad2": round(100 * float((e > 2).mean()), 3), "epe": round(float(e.mean()), 4)}
    return out


def run_all(base, stage, left, right, dc, m, ds, sv, dr, vr):
    f0, f1, done, ln, rn = hybrid(base, left, right, dc, m, ds, sv, dr, vr)
    with torch.no_grad():
        f2 = stage(ln, rn, f0, f1, done, dr, vr, m)
    return {"off": f0, "refill": f1, "stage": f2}


def held_out(base, stage, held) -> dict:
    stage.eval()
    res = {}
    for name, its in held.items():
        items = []
        for it in its:
            f = it.get("full", it)
            h, w = it["gt"].shape[-2:]
            vs = run_all(base, stage, f["left"], f["right"], f["dcspn"], f["m"], f["ds"], f["sv"], f["dr"], f["vr"])
            items.append((np2(it["gt"], h, w), np2(it["valid"], h, w) > 0, {k: np2(v, h, w) for k, v in vs.items()}))
        res[name] = scores(items)
    stage.train()
    print(json.dumps(res), flush=True)
    return res


def motorcycle(base, stage) -> dict:
    from bench.analysis.stage25.sgbm_fusion_probe import motorcycle_inputs
    from bench.real_pairs import load_motorcycle
    from dsm_infer.runtime.scaling import restore_map

    stage.eval()
    left, right, gt = load_motorcycle()
    h, w = gt.shape
    res = {}
    for scale in (1.0, 0.5):
        lt, rt, dc, m, dr, ds, sv, (hh, ww) = motorcycle_inputs(base, left, right, scale)
        d_r, v_r = with_right_view(lt[..., :hh, :ww], rt[..., :hh, :ww], dr[..., :hh, :ww])
        pad = (0, lt.shape[-1] - ww, 0, lt.shape[-2] - hh)
        vs = run_all(base, stage, lt, rt, dc, m, ds, sv, F.pad(d_r, pad, mode="replicate"), F.pad(v_r, pad))
        res[str(scale)] = scores([(np.nan_to_num(gt), np.isfinite(gt),
                                   {k: restore_map(np2(v, hh, ww), (h, w), scale) for k, v in vs.items()})])
    stage.train()
    print("Motorcycle", json.dumps(res), flush=True)
    return res


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cache", type=Path, required=True)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--eval-every", type=int, default=500)
    ap.add_argument("--width", type=int, default=16)
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--save", type=Path, default=None)
    args = ap.parse_args(argv)
    torch.set_num_threads(2)
    torch.manual_seed(0)
    base = load_model(CHECKPOINT).eval()
    for p in base.parameters():
        p.requires_grad_(False)
    stage = OcclusionCorrection(args.width)
    opt = torch.optim.Adam(stage.parameters(), lr=1e-3)
    cache, held = refill_cache(args.cache)
    log = {"steps": args.steps, "width": args.width, "scores": {}}
    g = torch.Generator().manual_seed(1)
    t0 = time.time()
    for step in range(1, args.steps + 1):
        for pg in opt.param_groups:
            pg["lr"] = probe_lr(step, args.steps)
        win = sample_window(cache, g)
        f0, f1, done, ln, rn = hybrid(base, win(cache["left"]), win(cache["right"]), win(cache["dcspn"]),
                                      win(cache["m"]), win(cache["ds"]), win(cache["sv"]), win(cache["dr"]),
                                      win(cache["vr"]))
        out = stage(ln, rn, f0, f1, done, win(cache["dr"]), win(cache["vr"]), win(cache["m"]))
        loss, _, _ = window_l1(out, win, cache)
        optimise(opt, loss, step, t0)
        if step % args.eval_every == 0 or step == args.steps:
            log["scores"][str(step)] = held_out(base, stage, held)
    log["minutes"] = round((time.time() - t0) / 60, 1)
    if args.save:
        torch.save(stage.state_dict(), args.save)
    log["motorcycle"] = motorcycle(base, stage)
    write_result(args.json, log)
    return 0


if __name__ == "__main__":
    sys.exit(main())
