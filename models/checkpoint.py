"""Our checkpoint format: ``{'format': 'dsm-checkpoint', 'variant', 'config', 'model', ...}``.

Training checkpoints add optimizer/scheduler state; :func:`load_model` reads only what inference needs.
``module.`` and ``_orig_mod.`` prefixes are stripped so DataParallel / torch.compile states load too.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import torch

from dsm_infer.atomic import atomic_path

from .config import DSMConfig
from .net import DSMNet
from .official import CheckpointError, torch_load
from .registry import variant_of

FORMAT = "dsm-checkpoint"
#: Training checkpoints (models/train.py) hold the model config under ``model_config`` and the
#: training config under ``config``.
TRAIN_FORMAT = "dsm-train-1"


def clean_state_dict(sd: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    out = {}
    for k, v in sd.items():
        for p in ("module.", "_orig_mod."):
            if k.startswith(p):
                k = k[len(p):]
        out[k] = v
    return out


def save_checkpoint(path: str | os.PathLike, model: DSMNet, **extra: Any) -> None:
    """Write ``model`` (and any extra entries, e.g. optimizer state) atomically."""
    obj = {"format": FORMAT, "variant": variant_of(model.cfg), "config": model.cfg.to_dict(),
           "model": model.state_dict(), **extra}
    with atomic_path(path) as tmp:
        torch.save(obj, tmp)


def read_checkpoint(path: str | os.PathLike) -> dict[str, Any]:
    """Load a checkpoint dict (weights_only).

    Raises:
        CheckpointError: missing, unreadable, or not one of ours.
    """
    obj = torch_load(path)
    if not isinstance(obj, dict) or obj.get("format") not in (FORMAT, TRAIN_FORMAT):
        raise CheckpointError(f"{path}: not a dsm checkpoint (for the authors' checkpoint use "
                              "'dsm convert-official' first)")
    return obj


def load_model(path: str | os.PathLike) -> DSMNet:
    """Rebuild the network stored in a checkpoint, in eval mode.

    Raises:
        CheckpointError: as :func:`read_checkpoint`, or weights that do not fit the stored config.
    """
    obj = read_checkpoint(path)
    model = DSMNet(DSMConfig.from_dict(obj["model_config" if obj["format"] == TRAIN_FORMAT else "config"]))
    try:
        model.load_state_dict(clean_state_dict(obj["model"]), strict=True)
    except RuntimeError as exc:
        first = str(exc).splitlines()[1].strip() if len(str(exc).splitlines()) > 1 else str(exc)
        raise CheckpointError(f"{path}: weights do not fit the stored config: {first}") from exc
    return model.eval()
