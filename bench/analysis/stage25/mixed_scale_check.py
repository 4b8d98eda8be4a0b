"""Motorcycle: the shipped model at scale 1 with SGBM run on the pair enlarged 2x (brought back by area), fused
by the stage-25 probe's stage (``sgbm_fusion_probe.py``'s saved weights, DIR/fusion.pt), by the hand rule, and SGBM
at 2x alone. A check of one design, printed (figures in docs/experiments/stages.md, stage 25).

    PYTHONPATH=. python bench/analysis/stage25/mixed_scale_check.py --cache /tmp/probe
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import cv2
import numpy as np
import torch
import torch.nn.functional as F

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.analysis.stage16.cache_frozen import CHECKPOINT, frozen, padded_tensor  # noqa: E402
from bench.analysis.stage25.sgbm_fusion_probe import Fusion, make_forward, with_sgbm  # noqa: E402
from bench.real_pairs import load_motorcycle  # noqa: E402
from dsm_infer.runtime.scaling import resize_views  # noqa: E402
from models.checkpoint import load_model  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cache", type=Path, default=Path("/tmp/probe"), help="where the fusion probe saved its stage")
    args = ap.parse_args(argv)
    torch.set_num_threads(2)
    model = load_model(CHECKPOINT).eval()
    fus = Fusion()
    fus.load_state_dict(torch.load(args.cache / "fusion.pt"))
    fus.eval()
    left, right, gt = load_motorcycle()
    h, w = gt.shape
    known, truth = np.isfinite(gt), np.nan_to_num(gt)
    lt, rt = padded_tensor(left), padded_tensor(right)
    with torch.no_grad():
        dc, m, dr = frozen(model, lt, rt)
        # SGBM at 2x (range from the model's disparity, doubled), brought back to 1x by area; valid where more than
        # half of a pixel's 2x children were
        l2, r2 = resize_views(left, right, 0.5)
        hint2 = F.interpolate(dr[..., :h, :w], size=l2.shape[:2], mode="bilinear") * 2
        h2, w2 = l2.shape[:2]
        ds2, sv2 = with_sgbm(padded_tensor(l2)[..., :h2, :w2], padded_tensor(r2)[..., :h2, :w2], hint2)
        ds1 = cv2.resize(ds2[0, 0].numpy(), (w, h), interpolation=cv2.INTER_AREA) / 2
        sv1 = (cv2.resize(sv2[0, 0].numpy(), (w, h), interpolation=cv2.INTER_AREA) > 0.5).astype(np.float32)
        pad = (0, lt.shape[-1] - w, 0, lt.shape[-2] - h)
        ds = F.pad(torch.from_numpy(ds1)[None, None], pad, mode="replicate")
        sv = F.pad(torch.from_numpy(sv1)[None, None], pad)
        maps = {"net": dr, "sgbm2x": ds, **{mode: make_forward(model, fus, mode)(lt, rt, dc, m, ds, sv)
                                            for mode in ("soft", "hard", "sgbm_where_valid")}}
        for name, d in maps.items():
            e = np.abs(d[0, 0, :h, :w].numpy() - truth)[known]
            print(name, round(100 * float((e > 2).mean()), 2), round(float(e.mean()), 3))
    return 0


if __name__ == "__main__":
    sys.exit(main())
