"""Stage 37b: stage 25's cache (``stage16/cache_frozen.py``) with crops that carry thin see-through structures.

Writes ``--out`` with ``c_train.pt`` / ``c_train_sgbm.pt``: stage 25's 1,600 crops (from ``--base``) followed by
``--train`` new crops of the same mix with thin structures (bars, fences, rings, spoked wheels; ``dsm_data/photo/
thin.py``) in every photo pair (seeds from ``--seed``), the frozen shipped model's maps and SGBM's candidate on them;
and ``c_eval.pt``: the base's held-out sets plus ``thin``, 16 held-out sharp photo pairs (256x512) with thin
structures in each, so the fusion probes score it beside the others.

    PYTHONPATH=. python bench/analysis/stage37/cache_thin.py --base /tmp/probe --out /tmp/probe_thin --train 800
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import torch

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

import bench.analysis.stage16.cache_frozen as cf  # noqa: E402
from bench.analysis.stage25.sgbm_fusion_probe import with_sgbm  # noqa: E402
from dsm_data.photo.thin import ThinConfig  # noqa: E402
from models.checkpoint import load_model  # noqa: E402
from models.dataset import photo_val_batch, sharp_photo_config  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--base", type=Path, required=True)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--train", type=int, default=800)
    ap.add_argument("--seed", type=int, default=910000)
    ap.add_argument("--thin-val", type=int, default=16)
    args = ap.parse_args(argv)
    torch.set_num_threads(2)
    model = load_model(cf.CHECKPOINT).eval()
    args.out.mkdir(parents=True, exist_ok=True)
    held = torch.load(args.base / "c_eval.pt")
    items = []
    for b in photo_val_batch(args.thin_val, (256, 512), photo_cfg=sharp_photo_config(thin=ThinConfig(prob=1.0))):
        dc, m, dr = cf.frozen(model, b["left"], b["right"])
        items.append(dict(left=b["left"], right=b["right"], dcspn=dc, m=m, drem=dr, gt=b["disparity"],
                          valid=b["valid"].bool(), noc=b["noc"].bool()))
    held["thin"] = items
    torch.save(held, args.out / "c_eval.pt")
    new = cf.train_cache(model, args.train, args.seed, photo_thin_prob=1.0)  # thin structures in every photo pair
    t0 = time.time()
    sg = [with_sgbm(new["left"][i:i + 1], new["right"][i:i + 1], new["dcspn"][i:i + 1]) for i in range(args.train)]
    print(f"SGBM on {args.train} crops: {time.time() - t0:.0f} s", flush=True)
    base = torch.load(args.base / "c_train.pt")
    torch.save({k: torch.cat([base[k], new[k]]) for k in base}, args.out / "c_train.pt")
    ds, sv = torch.load(args.base / "c_train_sgbm.pt")
    torch.save((torch.cat([ds, torch.cat([p[0] for p in sg])]), torch.cat([sv, torch.cat([p[1] for p in sg])])),
               args.out / "c_train_sgbm.pt")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
