"""Training DSM (Zhang et al., ICPR 2020) on CPUs: the entry point :func:`train`.

The recipe follows the authors' train.py (OFFICIAL_ARCH §5, §8): Adam, piecewise-constant learning rate
at fractions of the run, random crops only, the three-term loss. Additions for a fixed CPU budget: bf16
autocast where the CPU has native bf16 (AMX makes bf16 convs 2-5x faster; the loss is computed in fp32),
gradient accumulation, a NaN guard that skips the step (the authors zeroed the gradients but still stepped), a
wall-clock budget that stops with a checkpoint, and an exact resume.

Where the parts live: :mod:`models.trainer` (the :class:`~models.trainer.Trainer`: step, validate,
checkpoint, the loop), :mod:`models.train_data` (training stream and validation sets of a config),
:mod:`models.checkpoint` (formats, save/load), :mod:`models.run_log` (``log.csv``, ``curves.png``,
progress line), :mod:`models.train_config` and :mod:`models.recipe` (the configuration).

Run folder (``TrainConfig.out_dir``):
    ``last.pt``       full state after the latest finished step (resume reads it).
    ``step_N.pt``     periodic full states; only the newest ``keep_checkpoints`` are kept.
    ``best.pt``       weights of the best validation EPE (model + configs, no optimiser).
    ``log.csv``       one row per log/validation step.
    ``curves.png``    loss and EPE curves, redrawn at each log row.
    ``config.json``   the run's TrainConfig.
    ``segments.jsonl`` one line per process that trained the run: UTC start/end, steps, training seconds,
                      median step time, and the machine (CPU model, SIMD flags incl. AMX, threads, torch).
"""

from __future__ import annotations

import torch
from torch.utils.data import Dataset

from .checkpoint import load_weights
from .run_log import CSV_FIELDS
from .train_config import TrainConfig
from .train_data import make_train_set, procedural_config
from .trainer import Trainer, TrainResult, evaluate

__all__ = ["CSV_FIELDS", "TrainConfig", "TrainResult", "Trainer", "evaluate", "load_weights", "make_train_set",
           "procedural_config", "train"]


def train(cfg: TrainConfig, *, resume: bool = False, train_set: Dataset | None = None,
          val_batches: list[dict[str, torch.Tensor]] | None = None,
          max_new_steps: int | None = None) -> TrainResult:
    """Train (or continue training) a DSM variant.

    Args:
        cfg: the run. With ``resume`` and an existing ``out_dir/last.pt``, only its run-control fields
            (``RUN_CONTROL_FIELDS``) are used; the recipe comes from the checkpoint.
        resume: continue from ``out_dir/last.pt`` if it exists (else start fresh), so the same command
            both starts and restarts a run.
        train_set: a stream-position-indexed dataset (see ``models.dataset``) instead of the one
            ``cfg`` describes (tests).
        val_batches: validation batches instead of the procedural validation pairs (tests).
        max_new_steps: stop (with a checkpoint, resumable) after this many steps of this call.

    Returns:
        TrainResult.

    Raises:
        TrainConfigError: a bad configuration, an unusable checkpoint, or ``out_dir`` already holds a run
            and ``resume`` is off.
        FileNotFoundError: ``finetune_from`` does not exist.
    """
    return Trainer(cfg, resume=resume, train_set=train_set, val_batches=val_batches).run(max_new_steps)
