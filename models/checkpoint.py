"""Checkpoints, in one place: the formats, saving (atomic), reading, rebuilding a model, loading weights.

Two formats share the ``model`` entry (a state dict):

* ``FORMAT`` (``dsm-checkpoint``): a model for inference and export, ``{'format', 'variant', 'config',
  'model', ...}`` (``dsm convert-official`` writes it);
* ``TRAIN_FORMAT`` (``dsm-train-1``): a training state (``models.trainer``), with the model config under
  ``model_config``, the :class:`~models.train_config.TrainConfig` under ``config``, and the optimiser, RNG
  and clock state (and, with ``ema_decay``, the weight average ``ema_model``) for an exact resume.

Files are read with ``weights_only=True``; ``module.`` and ``_orig_mod.`` prefixes are stripped so
DataParallel / torch.compile states load too.
"""

from __future__ import annotations

import dataclasses

import os
from pathlib import Path
from typing import Any

import torch

from dsm_infer.io.atomic import atomic_path
from dsm_infer.errors import DsmError

from .config import DSMConfig
from .net import DSMNet
from .variants import variant_of

FORMAT = "dsm-checkpoint"
TRAIN_FORMAT = "dsm-train-1"
_PREFIXES = ("module.", "_orig_mod.")
#: The training checkpoint entry holding the run's weight average (``models.ema``).
EMA_ENTRY = "ema_model"
#: Entries of a training checkpoint that belong to one point of the run (for resuming it), not to the weights:
#: the optimiser, the RNG state and the weight average. Files for export drop them.
RUN_STATE_ENTRIES = ("optimizer", "rng", EMA_ENTRY)


class CheckpointError(DsmError):
    """A checkpoint that cannot be read or does not match the architecture."""


def torch_load(path: str | os.PathLike):
    """``torch.load`` on the CPU with ``weights_only=True``.

    Raises:
        CheckpointError: missing, or not a readable PyTorch file.
    """
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: no such checkpoint file")
    try:
        return torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises many types for a corrupt or foreign file
        raise CheckpointError(f"{path}: not a readable PyTorch checkpoint ({type(exc).__name__})") from exc


def clean_state_dict(sd: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    """``sd`` without DataParallel / torch.compile key prefixes."""
    out = {}
    for k, v in sd.items():
        for p in _PREFIXES:
            if k.startswith(p):
                k = k[len(p):]
        out[k] = v
    return out


def save_state(path: str | os.PathLike, obj: dict[str, Any]) -> None:
    """``torch.save`` to a temporary file in the same folder, then rename: never a torn checkpoint."""
    with atomic_path(path) as tmp:
        torch.save(obj, tmp)


def save_checkpoint(path: str | os.PathLike, model: DSMNet, **extra: Any) -> None:
    """Write ``model`` in ``FORMAT`` (and any extra entries) atomically."""
    save_state(path, {"format": FORMAT, "variant": variant_of(model.cfg), "config": model.cfg.to_dict(),
                      "model": model.state_dict(), **extra})


def read_checkpoint(path: str | os.PathLike, formats: tuple[str, ...] = (FORMAT, TRAIN_FORMAT)) -> dict[str, Any]:
    """Load a checkpoint dict (weights_only) of one of ``formats``.

    Raises:
        CheckpointError: missing, unreadable, or not one of ours.
    """
    obj = torch_load(path)
    if not isinstance(obj, dict) or obj.get("format") not in formats:
        what = "training checkpoint" if formats == (TRAIN_FORMAT,) else "checkpoint"
        raise CheckpointError(f"{path}: not a dsm {what} (for the authors' checkpoint use "
                              "'dsm convert-official' first)")
    return obj


def load_model(path: str | os.PathLike, **overrides) -> DSMNet:
    """Rebuild the network stored in a checkpoint, in eval mode; ``overrides``: config fields that change
    no weight (e.g. ``softargmin_window``, ``refine_iterations``).

    Raises:
        CheckpointError: as :func:`read_checkpoint`, or weights that do not fit the stored config.
    """
    obj = read_checkpoint(path)
    cfg = DSMConfig.from_dict(obj["model_config" if obj["format"] == TRAIN_FORMAT else "config"])
    try:
        model = DSMNet(dataclasses.replace(cfg, **overrides) if overrides else cfg)
    except ValueError as exc:  # an override this network cannot take, e.g. matchability_lowpass with 'volume'
        raise CheckpointError(f"{path}: {exc}") from None
    try:
        model.load_state_dict(clean_state_dict(obj["model"]), strict=True)
    except RuntimeError as exc:
        first = str(exc).splitlines()[1].strip() if len(str(exc).splitlines()) > 1 else str(exc)
        raise CheckpointError(f"{path}: weights do not fit the stored config: {first}") from exc
    return model.eval()


def load_weights(model: torch.nn.Module, path: str | os.PathLike, *, partial: bool = False) -> tuple[int, int]:
    """Load weights from a bare state dict, one of our checkpoints, or a ``{'state_dict': ..}``.

    Args:
        model: the network to load into.
        path: the file.
        partial: load only the entries whose name and shape match the model (warm start of another
            variant, after the model's ``adapt_state`` where it has one); the rest keep their
            initialisation. Otherwise every key and shape must match.

    Returns:
        (entries loaded, model entries left as initialised).

    Raises:
        CheckpointError: no such file, not a readable PyTorch file, the keys or shapes do not match the model (one
            line: how many, the first few, and the ``partial`` way out), or, with ``partial``, no entry matches.
    """
    obj = torch_load(path)
    if isinstance(obj, dict) and isinstance(obj.get("model"), dict):
        obj = obj["model"]
    elif isinstance(obj, dict) and isinstance(obj.get("state_dict"), dict):
        obj = obj["state_dict"]
    state = clean_state_dict(obj)
    if not partial:
        mismatch = _mismatch(model.state_dict(), state)
        if mismatch:
            raise CheckpointError(f"{path}: its weights do not fit this model ({mismatch}); finetune_partial "
                                  "(--finetune-partial) loads only the entries that match by name and shape")
        model.load_state_dict(state, strict=True)
        return len(state), 0
    if hasattr(model, "adapt_state"):
        state = model.adapt_state(state)
    own = model.state_dict()
    match = {k: v for k, v in state.items() if k in own and own[k].shape == v.shape}
    if not match:
        raise CheckpointError(f"no entry of {path} matches the model by name and shape")
    model.load_state_dict(match, strict=False)
    return len(match), len(own) - len(match)


def _mismatch(own: dict[str, torch.Tensor], state: dict[str, torch.Tensor], shown: int = 3) -> str:
    """What keeps ``state`` from loading strictly into a model with ``own`` entries, in a few words ('' if nothing)."""
    parts = []
    for what, keys in (("unexpected", [k for k in state if k not in own]),
                       ("missing", [k for k in own if k not in state]),
                       ("of another shape", [k for k in state if k in own and own[k].shape != state[k].shape])):
        if keys:
            parts.append(f"{len(keys)} {what}: {', '.join(keys[:shown])}{', ...' if len(keys) > shown else ''}")
    return "; ".join(parts)
