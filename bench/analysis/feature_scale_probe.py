"""What the 2x enlargement buys: finer features, or a finer matching grid? A weight-free probe.

``--scale auto`` runs small pairs enlarged 2x, and on Motorcycle that is worth 3.6 points of bad-2 over scale 1; the
hybrid probe put most of it in the initial and matchability graphs. Those graphs do two things at the pair's
resolution: the 2D feature net (stride 4) and the matching grid after it (the 1/4-resolution cost volume, the 3D
regulariser from 1/8, the soft-argmin, the convex upsampling). This runs the shipped model in PyTorch (its export
settings) four ways, a 2x2 of where each part runs:

- ``f1_g1``: both at scale 1 (what ``--scale 1`` does);
- ``f2_g2``: both at 2x (what ``auto`` does on these pairs);
- ``f1_g2``: the features computed at scale 1 and upsampled 2x (bilinear) onto the 2x grid, the rest at 2x;
- ``f2_g1``: the features computed at 2x and shrunk 2x (area) onto the scale-1 grid, the rest at scale 1.

If ``f1_g2`` keeps most of ``f2_g2``'s gain, the matching grid (the volume's and the regulariser's resolution) is what
scale 1 lacks, not the features; if ``f2_g1`` does, it is the features. Pairs as the other enlargement probes:
held-out generated photo pairs (sharp and default rendering, 256x512, largest disparity <= ``--max-disparity``) and
Motorcycle (a check); each pair padded to a multiple of 32 at scale 1 (edge replication) so both grids align;
bad-2 % and EPE pooled over each set's pixels.

    PYTHONPATH=. python bench/analysis/feature_scale_probe.py --pairs 32 \\
        --json bench/results/default_model/feature_scale_probe.json
"""

from __future__ import annotations

import sys
from pathlib import Path

import cv2
import numpy as np
import torch
import torch.nn.functional as F

ROOT = Path(__file__).resolve().parents[2]
for p in (ROOT, ROOT / "bench", ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from anisotropic_scale_probe import (EXPORT_SETTINGS, SHIPPED_CHECKPOINT, probe_arguments,  # noqa: E402
                                     probe_sets, write_report)
from models.checkpoint import load_model  # noqa: E402
from models.cost_volume import build_volume  # noqa: E402

MODES = {"f1_g1": (1, 1), "f2_g2": (2, 2), "f1_g2": (1, 2), "f2_g1": (2, 1)}  # (feature scale, grid scale)


def _tensor(img: np.ndarray) -> torch.Tensor:
    return torch.from_numpy(np.ascontiguousarray(img.transpose(2, 0, 1)))[None].float()


def _enlarge(img: np.ndarray, s: int) -> np.ndarray:
    return img if s == 1 else cv2.resize(img, (img.shape[1] * s, img.shape[0] * s), interpolation=cv2.INTER_CUBIC)


@torch.no_grad()
def predict(model, left: np.ndarray, right: np.ndarray, feature_scale: int, grid_scale: int) -> np.ndarray:
    """The refined disparity (H, W) in input px, features at ``feature_scale`` and the rest at ``grid_scale``."""
    h, w = left.shape[:2]
    ph, pw = -h % 32, -w % 32
    lp, rp = (cv2.copyMakeBorder(x, 0, ph, 0, pw, cv2.BORDER_REPLICATE) for x in (left, right))
    lf, rf = (_tensor(_enlarge(x, feature_scale)) for x in (lp, rp))
    lg, rg = (_tensor(_enlarge(x, grid_scale)) for x in (lp, rp))
    f = model.features(torch.cat([model.normalize(lf), model.normalize(rf)], dim=0))
    size = (lg.shape[2] // 4, lg.shape[3] // 4)
    if feature_scale < grid_scale:
        f = F.interpolate(f, size=size, mode="bilinear", align_corners=False)
    elif feature_scale > grid_scale:
        f = F.interpolate(f, size=size, mode="area")
    fl, fr = f.chunk(2, dim=0)
    score = model.regularizer(build_volume(model.cfg.volume, fl, fr, model.cfg.volume_levels))
    disparity, m = model.matchability(score, lg)[:2]
    refined = model.refine(lg, disparity, m, rg)[0, 0].numpy() / grid_scale
    if grid_scale > 1:
        refined = cv2.resize(refined, (refined.shape[1] // grid_scale, refined.shape[0] // grid_scale),
                             interpolation=cv2.INTER_AREA)
    return refined[:h, :w]


def run_set(model, pairs) -> dict[str, dict[str, float]]:
    stats = {m: [0, 0.0, 0] for m in MODES}
    for left, right, gt, valid in pairs:
        for mode, (fs, gs) in MODES.items():
            err = np.abs(predict(model, left, right, fs, gs) - gt)[valid]
            stats[mode][0] += int((err > 2.0).sum())
            stats[mode][1] += float(err.sum())
            stats[mode][2] += err.size
    return {m: {"bad2": 100.0 * b / max(n, 1), "epe": e / max(n, 1)} for m, (b, e, n) in stats.items()}


def main(argv: list[str] | None = None) -> int:
    args = probe_arguments(__doc__).parse_args(argv)
    torch.set_num_threads(2)
    sets = probe_sets(args.pairs, args.max_disparity)
    model = load_model(SHIPPED_CHECKPOINT, **EXPORT_SETTINGS)
    print({k: len(v) for k, v in sets.items()}, f"pairs (photo sets: largest disparity <= {args.max_disparity:g} px)")
    out = {}
    for name, pairs in sets.items():
        out[name] = run_set(model, pairs)
        print(name + ": " + "  ".join(f"{m} bad-2 {v['bad2']:6.2f} % EPE {v['epe']:.3f}" for m, v in out[name].items()),
              flush=True)
    write_report(args, sets, modes={m: {"feature_scale": fs, "grid_scale": gs} for m, (fs, gs) in MODES.items()},
                 sets=out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
