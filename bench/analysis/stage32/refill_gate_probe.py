"""Stage 32 probe: the occlusion refill applied only where the shipped confidence stage rates the refilled value
higher than the value it replaces (by a margin), against the refill everywhere and none; and the oracle's bound
(each pixel the better of the two). PyTorch on stage 25's cache (held-out sharp and default photo pairs) and on
Motorcycle (a check) at scale 1 and enlarged 2x, shipped weights, nothing trained: bad-2 and the confidence's bad-2
sparsification AUC over the optimal (summed over a set's pairs), the confidence of the value kept.

    PYTHONPATH=. python bench/analysis/stage32/refill_gate_probe.py --cache /tmp/probe \
        --json bench/results/default_model/analysis_stage32/refill_gate_probe.json
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.analysis.stage25.sgbm_fusion_probe import with_sgbm  # noqa: E402
from bench.analysis.stage27.confidence_stage_probe import CHECKPOINT, np2, with_right_view  # noqa: E402
from dsm_eval.confidence import sparsify  # noqa: E402
from models.checkpoint import load_model  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from models.occlusion import refill  # noqa: E402

MARGINS = (0.0, 0.1, 0.2)


def variants(base, left, right, dc, m, ds, sv, right_view) -> dict:
    """name -> (disparity, confidence) for: no refill, the refill, the gated refills."""
    stage = base.confidence
    ln, rn = base.normalize(left.float()), base.normalize(right.float())
    with torch.no_grad():
        z = base.fusion.logit(ln, dc, ds, sv, m, rn)
        f0 = base.rematch(ln, rn, torch.where(z > 0, ds, dc), m).clamp(0, 256)
        f1, done = refill(f0, *right_view)
        c0 = torch.sigmoid(stage(ln, rn, f0, dc, ds, sv, z, m))
        c1 = torch.sigmoid(stage(ln, rn, f1, dc, ds, sv, z, m))
    out = {"off": (f0, c0), "refill": (f1, c1)}
    for margin in MARGINS:
        take = (done > 0.5) & (c1 > c0 + margin)
        out[f"gate_{margin:g}"] = (torch.where(take, f1, f0), torch.where(take, c1, c0))
    return out


def scores(items) -> dict:
    """[(truth, valid, {name: (disparity, confidence)})] -> name -> bad-2 / AUC ratio, and the oracle's bad-2."""
    res = {}
    for k in items[0][2]:
        sp = [sparsify(v[k][0], g, val, v[k][1]) for g, val, v in items]
        bad = np.concatenate([np.abs(v[k][0] - g)[val] > 2 for g, val, v in items])
        res[k] = {"bad2": round(100 * float(bad.mean()), 3),
                  "auc_ratio": round(sum(x.auc for x in sp) / sum(x.optimal for x in sp), 3)}
    best = np.concatenate([np.minimum(np.abs(v["off"][0] - g), np.abs(v["refill"][0] - g))[val] > 2
                           for g, val, v in items])
    res["oracle"] = {"bad2": round(100 * float(best.mean()), 3)}
    return res


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cache", type=Path, required=True)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    torch.set_num_threads(2)
    base = load_model(CHECKPOINT).eval()
    out = {}
    held = torch.load(args.cache / "c_eval.pt")
    held.pop("moto")
    for name, its in held.items():
        items = []
        for it in its:
            f = it.get("full", it)
            h, w = it["gt"].shape[-2:]
            ds, sv = with_sgbm(f["left"], f["right"], f["drem"])
            rv = with_right_view(f["left"], f["right"], f["drem"])
            vs = variants(base, f["left"], f["right"], f["dcspn"], f["m"], ds, sv, rv)
            items.append((np2(it["gt"], h, w), np2(it["valid"], h, w) > 0,
                          {k: (np2(a, h, w), np2(b, h, w)) for k, (a, b) in vs.items()}))
        out[name] = scores(items)
        print(name, json.dumps(out[name]), flush=True)
    from bench.analysis.stage25.sgbm_fusion_probe import motorcycle_inputs
    from bench.real_pairs import load_motorcycle
    from dsm_infer.runtime.scaling import restore_map

    left, right, gt = load_motorcycle()
    h, w = gt.shape
    for scale in (1.0, 0.5):
        lt, rt, dc, m, dr, ds, sv, (hh, ww) = motorcycle_inputs(base, left, right, scale)
        d_r, v_r = with_right_view(lt[..., :hh, :ww], rt[..., :hh, :ww], dr[..., :hh, :ww])
        pad = (0, lt.shape[-1] - ww, 0, lt.shape[-2] - hh)
        vs = variants(base, lt, rt, dc, m, ds, sv, (F.pad(d_r, pad, mode="replicate"), F.pad(v_r, pad)))

        def back(t):
            return restore_map(np2(t, hh, ww), (h, w), scale)

        key = f"motorcycle_{scale:g}"
        out[key] = scores([(np.nan_to_num(gt), np.isfinite(gt), {k: (back(a), back(b)) for k, (a, b) in vs.items()})])
        print(key, json.dumps(out[key]), flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
