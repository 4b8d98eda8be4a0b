"""Fit a model's sub-bin (pixel-locking) table on training-distribution pairs (:mod:`models.subbin`).

The pairs are the training generators' (photo-based and procedural, mixed as in training, at the training
crop), with seeds from ``CALIBRATION_SEED_OFFSET``: neither a recipe's training seeds nor the validation
seeds, so the validation sets and Motorcycle that score the result play no part in it. The disparity is
compared where the network makes it (1/4 resolution for 'maps' / 'convex'), against the ground truth at
the same positions, on pixels whose ground truth is smooth there.

    python -m models.subbin_fit IN.pt OUT.pt [--pairs 48] [--softargmin-window 12]

OUT is IN with ``subbin_table`` set in its model config (and the given weight-free overrides), without
optimiser state: for export and scoring, not for resuming.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import torch

from dsm_infer.contract import FEATURE_STRIDE
from dsm_infer.errors import DsmError

from .checkpoint import FORMAT, RUN_STATE_ENTRIES, TRAIN_FORMAT, load_model, read_checkpoint, save_state
from .subbin import fit_table

#: First seed of the calibration pairs (recipes train below it; validation starts at 1_000_000).
CALIBRATION_SEED_OFFSET = 900_000


@dataclasses.dataclass(frozen=True)
class FitConfig:
    """Attributes: pairs (in all), photo_fraction (the rest procedural), crop (H, W), bins of the table,
    max_error (px: pixels further off are gross errors, not locking), flat (px: the largest ground-truth
    range within a 1/4 cell that counts as smooth)."""

    pairs: int = 48
    photo_fraction: float = 0.75
    crop: tuple[int, int] = (256, 512)
    bins: int = 32
    max_error: float = 2.0
    flat: float = 2.0


def ground_truth_at(disparity: np.ndarray, valid: np.ndarray, stride: int) -> tuple[np.ndarray, np.ndarray]:
    """Ground truth at the centres of ``stride`` x ``stride`` cells (where align_corners=False puts the
    coarse samples: the mean of the central 2 x 2) and each cell's range (inf where a pixel is invalid)."""
    h, w = disparity.shape[0] // stride, disparity.shape[1] // stride
    cells = disparity[:h * stride, :w * stride].reshape(h, stride, w, stride)
    ok = valid[:h * stride, :w * stride].reshape(h, stride, w, stride).all(axis=(1, 3))
    mid = slice(stride // 2 - 1, stride // 2 + 1) if stride > 1 else slice(0, 1)
    centre = cells[:, mid, :, mid].mean(axis=(1, 3))
    spread = np.where(ok, cells.max(axis=(1, 3)) - cells.min(axis=(1, 3)), np.inf)
    return centre, spread


def fit_model(model, cfg: FitConfig = FitConfig(), cache: str | None = None) -> tuple[tuple[float, ...], dict]:
    """The table for ``model`` (its own ``subbin_table`` is ignored) and a record of the fit."""
    from .dataset import PhotoTrainSet, ProceduralTrainSet  # noqa: PLC0415

    n_photo = int(round(cfg.pairs * cfg.photo_fraction))
    sources = []
    if n_photo:
        sources.append(("photo", PhotoTrainSet(n_photo, cfg.crop, CALIBRATION_SEED_OFFSET, cache=cache)))
    if cfg.pairs - n_photo:
        sources.append(("procedural", ProceduralTrainSet(cfg.pairs - n_photo, cfg.crop, CALIBRATION_SEED_OFFSET)))
    stride = 1 if model.cfg.upsample == "volume" else FEATURE_STRIDE
    preds, gts = [], []
    for _, ds in sources:
        for i in range(len(ds)):
            b = ds[i]
            with torch.no_grad():
                d, _ = model.soft_argmin(model.score(b["left"][None], b["right"][None]))
            gt, spread = ground_truth_at(b["disparity"][0].numpy(), b["valid"][0].numpy() > 0.5, stride)
            keep = spread < cfg.flat
            preds.append(d[0, 0].numpy()[keep])
            gts.append(gt[keep])
    pred, gt = np.concatenate(preds), np.concatenate(gts)
    table = fit_table(pred, gt, cfg.bins, cfg.max_error)
    record = {"pairs": {name: len(ds) for name, ds in sources}, "seed_offset": CALIBRATION_SEED_OFFSET,
              "crop": list(cfg.crop), "bins": cfg.bins, "max_error": cfg.max_error, "pixels": int(pred.size),
              "within_max_error": int((np.abs(gt - pred) < cfg.max_error).sum())}
    return table, record


def fitted_checkpoint(path: str | Path, cfg: FitConfig = FitConfig(), cache: str | None = None,
                      **overrides) -> dict[str, Any]:
    """The checkpoint ``path`` with a fitted ``subbin_table`` (see the module docstring).

    Raises:
        CheckpointError: as :func:`load_model`.
    """
    model = load_model(path, **overrides, subbin_table=())
    table, record = fit_model(model, cfg, cache)
    obj = read_checkpoint(path)
    out = {k: v for k, v in obj.items() if k not in (*RUN_STATE_ENTRIES, "model_config", "config", "format")}
    out |= {"format": FORMAT, "config": dataclasses.replace(model.cfg, subbin_table=table).to_dict(),
            "model": model.state_dict(), "subbin_fit": record}
    if obj["format"] == TRAIN_FORMAT:
        out["train_config"] = obj.get("config")
    return out


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m models.subbin_fit", description=__doc__.splitlines()[0])
    ap.add_argument("checkpoint", type=Path)
    ap.add_argument("out", type=Path)
    ap.add_argument("--pairs", type=int, default=FitConfig.pairs)
    ap.add_argument("--bins", type=int, default=FitConfig.bins)
    ap.add_argument("--softargmin-window", type=int, default=None,
                    help="the window the model will be exported with (the table depends on it)")
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)
    overrides = {} if args.softargmin_window is None else {"softargmin_window": args.softargmin_window}
    try:
        obj = fitted_checkpoint(args.checkpoint, FitConfig(pairs=args.pairs, bins=args.bins), **overrides)
    except (DsmError, ValueError) as exc:  # CheckpointError, PhotoLibraryError; too few pixels in a bin
        print(f"error: {exc}", file=sys.stderr)
        return 2
    save_state(args.out, obj)
    rec = obj["subbin_fit"]
    print(f"{args.out}: subbin_table of {rec['bins']} bins from {rec['within_max_error']} of {rec['pixels']} "
          f"pixels ({rec['pairs']}): {obj['config']['subbin_table']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
