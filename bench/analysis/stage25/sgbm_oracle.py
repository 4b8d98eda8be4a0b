"""How much a classical candidate could add: SGBM beside the shipped model's disparity on the cached pairs.

On stage 16's cache (``bench/analysis/stage16/cache_frozen.py``), per held-out set: bad-2 of the shipped model
(after its re-match stage), of SGBM (the bench's settings, its range set from the model's own disparity, holes
filled as the KITTI devkit does) and of the per-pixel oracle of the two; also where SGBM's left-right-checked
pixels alone beat the model, and how far off the model is where SGBM is right (within 1 px, its checks keeping
the pixel) and the model is not (over 2 px): within 3 / 6 px, a local re-match's reach, or beyond.

    PYTHONPATH=. python bench/analysis/stage25/sgbm_oracle.py --cache /tmp/probe
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import torch

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.sgbm_ref import SGBMConfig, make_sgbm, sgbm_disparity  # noqa: E402
from dsm_eval.kitti.devkit import interpolate_background  # noqa: E402
from dsm_infer.classical.candidate import search_range  # noqa: E402


def to_u8(t: torch.Tensor) -> np.ndarray:
    return np.ascontiguousarray(t[0].float().clamp(0, 255).round().byte().permute(1, 2, 0).numpy())


def sgbm_for(left, right, disparity_hint: torch.Tensor) -> tuple[np.ndarray, np.ndarray]:
    """(filled SGBM disparity, SGBM's own validity), its range from the hint as the engine sets it
    (:func:`dsm_infer.classical.candidate.search_range`); holes left by the fill stay -1 here."""
    n = search_range(disparity_hint.detach().float().numpy(), left.shape[-1])
    d, v = sgbm_disparity(make_sgbm(SGBMConfig(num_disparities=n)), to_u8(left), to_u8(right))
    return interpolate_background(d, v), v


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cache", type=Path, required=True)
    args = ap.parse_args(argv)
    held = torch.load(args.cache / "c_eval.pt")
    for name, items in held.items():
        e_net, e_sg, e_or, vis, sgv, miss = [], [], [], [], [], []
        for it in items:
            ds, v = sgbm_for(it["left"], it["right"], it["drem"])
            gt = it["gt"][0, 0].numpy()
            m = it["valid"][0, 0].numpy()
            en = np.abs(it["drem"][0, 0].numpy() - gt)[m]
            es = np.abs(ds - gt)[m]
            e_net.append(en); e_sg.append(es); e_or.append(np.minimum(en, es))
            vis.append(it["noc"][0, 0].numpy()[m]); sgv.append(v[m])
            miss.append(en[v[m] & (es <= 1) & (en > 2)])
        en, es, eo, vi, sv, mi = map(np.concatenate, (e_net, e_sg, e_or, vis, sgv, miss))
        b = lambda e, k=None: 100 * float(((e if k is None else e[k]) > 2).mean())  # noqa: E731
        print(f"{name}: bad-2 net {b(en):.2f} sgbm {b(es):.2f} oracle {b(eo):.2f} | visible net {b(en, vi):.2f} "
              f"sgbm {b(es, vi):.2f} | SGBM-valid pixels ({100 * sv.mean():.0f} %): net {b(en, sv):.2f} "
              f"sgbm {b(es, sv):.2f} | left-only net {b(en, ~vi):.2f} sgbm {b(es, ~vi):.2f} | SGBM right, model wrong: "
              f"{100 * mi.size / en.size:.2f} % of the pixels, model off by <= 3 px {100 * (mi <= 3).mean():.0f} %, "
              f"<= 6 px {100 * (mi <= 6).mean():.0f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
