"""The stage-25 fusion probe's stage on the 50 procedural validation pairs (384x768, the ablation's set), beside
the shipped model and SGBM: the ship rules' procedural condition, which the probe's cache does not hold.

    PYTHONPATH=. python bench/analysis/stage25/procedural_check.py --cache /tmp/probe [--background 40]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import torch

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.analysis.stage16.cache_frozen import CHECKPOINT, frozen  # noqa: E402
from bench.analysis.stage25.sgbm_fusion_probe import Fusion, FusionBackground, make_forward, with_sgbm  # noqa: E402
from models.checkpoint import load_model  # noqa: E402
from dsm_data.procedural import ProceduralConfig, generate_pair, split_seeds  # noqa: E402
from models.dataset import sample_to_tensors  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cache", type=Path, required=True, help="where the probe saved its stage")
    ap.add_argument("--background", type=int, default=0)
    ap.add_argument("--n", type=int, default=50)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    torch.set_num_threads(2)
    base = load_model(CHECKPOINT).eval()
    fus = FusionBackground(window=args.background) if args.background else Fusion()
    fus.load_state_dict(torch.load(args.cache / ("fusion_background.pt" if args.background else "fusion.pt")))
    fus.eval()
    errs: dict[str, list[torch.Tensor]] = {k: [] for k in ("model", "sgbm", "stage_soft", "stage_hard")}
    per_pair: dict[str, list[float]] = {k: [] for k in errs}
    with torch.no_grad():
        cfg = ProceduralConfig(height=384, width=768)
        for seed in split_seeds("val", args.n):
            b = {k: v[None] for k, v in sample_to_tensors(generate_pair(seed, cfg), (384, 768), None).items()}
            dc, m, dr = frozen(base, b["left"], b["right"])
            ds, sv = with_sgbm(b["left"], b["right"], dr)
            v = b["valid"].bool()
            staged = {f"stage_{mode}": make_forward(base, fus, mode)(b["left"], b["right"], dc, m, ds, sv)
                      for mode in ("soft", "hard")}
            for k, d in {"model": dr, "sgbm": ds, **staged}.items():
                e = (d - b["disparity"]).abs()[v]
                errs[k].append(e)
                per_pair[k].append(e.mean().item())
    res = {}
    for k, es in errs.items():
        e = torch.cat(es)
        res[k] = {"epe": e.mean().item(), "median_pair_epe": float(torch.tensor(per_pair[k]).median()),
                  "bad1": 100 * (e > 1).float().mean().item(), "bad2": 100 * (e > 2).float().mean().item(),
                  "bad3": 100 * (e > 3).float().mean().item()}
        print(k, {a: round(x, 3) for a, x in res[k].items()}, flush=True)
    if args.json:
        args.json.write_text(json.dumps(res, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
