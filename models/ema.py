"""An exponential moving average (EMA) of a run's weights, kept beside the trained weights.

Fine-tunes of the default model wander around a plateau: the 8-pair validation EPEs of stage 6 swing by
10-40 % between checks 150 steps apart, so the weights of the run's last step are one draw from that
scatter. The EMA ``w_ema <- decay * w_ema + (1 - decay) * w`` after every optimiser step (Polyak averaging
with a horizon of about ``1 / (1 - decay)`` steps, as timm's ``ModelEmaV2`` and most detection recipes keep
it) is a second candidate from the same run at no extra training cost. Unlike
:mod:`models.average` (the mean of a few saved checkpoints), it weighs every step of the last horizon.

Every floating-point entry of the state dict is averaged, BatchNorm running statistics included; integer
entries (``num_batches_tracked``) follow the model. The average starts at the run's starting weights (a
warm start's, so no bias correction is needed). ``TrainConfig.ema_decay`` turns it on; training checkpoints
then carry it as ``ema_model``, and it resumes with them.

    python -m models.ema OUT.pt CKPT.pt    # a checkpoint whose weights are CKPT's average, for export
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import Any, Sequence

import torch

from .checkpoint import EMA_ENTRY, RUN_STATE_ENTRIES, TRAIN_FORMAT, CheckpointError, read_checkpoint, save_state


class WeightEMA:
    """The running average of ``model``'s state dict (see the module docstring).

    Args:
        model: the network being trained; the average starts at its current weights.
        decay: weight of the old average at each update, in (0, 1).
    """

    def __init__(self, model: torch.nn.Module, decay: float) -> None:
        if not 0.0 < decay < 1.0:
            raise ValueError(f"EMA decay must lie in (0, 1), got {decay}")
        self.decay = decay
        self.shadow = {k: v.detach().clone() for k, v in model.state_dict().items()}

    @torch.no_grad()
    def update(self, model: torch.nn.Module) -> None:
        """Fold ``model``'s current weights into the average (once per optimiser step taken)."""
        for k, v in model.state_dict().items():
            s = self.shadow[k]
            if s.is_floating_point():
                s.mul_(self.decay).add_(v.detach().to(s.dtype), alpha=1.0 - self.decay)
            else:
                s.copy_(v)

    def state_dict(self) -> dict[str, torch.Tensor]:
        return {k: v.clone() for k, v in self.shadow.items()}

    def load_state_dict(self, state: dict[str, torch.Tensor]) -> None:
        """Restore a saved average (from a resumed checkpoint's ``ema_model``).

        Raises:
            CheckpointError: its entries or shapes differ from the model's.
        """
        if state.keys() != self.shadow.keys() or any(state[k].shape != v.shape for k, v in self.shadow.items()):
            raise CheckpointError("the checkpoint's weight average does not fit the model")
        self.shadow = {k: v.detach().to(self.shadow[k].device, copy=True) for k, v in state.items()}


def ema_checkpoint(path: str | os.PathLike) -> dict[str, Any]:
    """The training checkpoint ``path`` with its weight average as the weights and no run state (for
    export, not for resuming).

    Raises:
        CheckpointError: unreadable, not a training checkpoint, or a run without ``ema_decay``.
    """
    obj = read_checkpoint(path, (TRAIN_FORMAT,))
    if EMA_ENTRY not in obj:
        raise CheckpointError(f"{path}: the run kept no weight average (train with --ema-decay)")
    out = {k: v for k, v in obj.items() if k not in RUN_STATE_ENTRIES}
    out["model"] = obj[EMA_ENTRY]
    out["ema_of"] = str(path)
    out["ema_decay"] = obj["config"].get("ema_decay")
    return out


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m models.ema", description=__doc__.splitlines()[0])
    ap.add_argument("out", type=Path, help="the checkpoint to write (the average as its weights)")
    ap.add_argument("checkpoint", type=Path, help="a training checkpoint of a run with ema_decay")
    args = ap.parse_args(argv)
    try:
        save_state(args.out, ema_checkpoint(args.checkpoint))
    except CheckpointError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
