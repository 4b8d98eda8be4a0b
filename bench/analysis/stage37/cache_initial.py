"""Stage 37: the shipped network's initial disparity and matchability on stage 25's cached crops, as the engine gives
them (the export's settings: soft-argmin window 12, the matchability low-pass), for probes that retrain the CSPN.

Adds ``c_train_init.pt`` (``d0``, ``m``: (N, 1, 192, 384)) and ``c_eval_init.pt`` (per held-out set, per item: the
same on the item's ``full`` padded inputs where it has them) beside ``cache_frozen.py``'s files.

    PYTHONPATH=. python bench/analysis/stage37/cache_initial.py --cache /tmp/probe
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

from bench.analysis.anisotropic_scale_probe import EXPORT_SETTINGS, SHIPPED_CHECKPOINT  # noqa: E402
from models.checkpoint import load_model  # noqa: E402


def initial_maps(model, left: torch.Tensor, right: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(initial disparity, matchability) of ``model``, each (B, 1, H, W), fp32, no gradient."""
    with torch.no_grad():
        d, m, _ = model.matchability(model.score(left.float(), right.float()), left.float())
    return d.float(), m.float()


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cache", type=Path, required=True)
    args = ap.parse_args(argv)
    torch.set_num_threads(2)
    model = load_model(SHIPPED_CHECKPOINT, **EXPORT_SETTINGS).eval()
    held = torch.load(args.cache / "c_eval.pt")
    out_eval = {name: [initial_maps(model, it.get("full", it)["left"], it.get("full", it)["right"]) for it in items]
                for name, items in held.items()}
    torch.save(out_eval, args.cache / "c_eval_init.pt")
    cache = torch.load(args.cache / "c_train.pt")
    n = cache["left"].shape[0]
    d0, m = [], []
    t0 = time.time()
    for i in range(0, n, 4):
        d, mm = initial_maps(model, cache["left"][i:i + 4], cache["right"][i:i + 4])
        d0.append(d)
        m.append(mm)
        if i % 200 == 0:
            print(f"{i} crops, {time.time() - t0:.0f} s", flush=True)
    torch.save({"d0": torch.cat(d0), "m": torch.cat(m)}, args.cache / "c_train_init.pt")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
