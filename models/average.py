"""Checkpoint averaging: the uniform mean of several checkpoints of one training trajectory.

Neighbouring checkpoints of one run scatter by a few per cent on the validation sets (stage 4 at steps 301
and 353: procedural EPE 7.404 / 7.459, photo 4.906 / 4.762); their mean sits nearer the middle of that
scatter (as in Polyak averaging and fairseq's ``average_checkpoints``). Every floating-point tensor is
averaged, BatchNorm running statistics included (an approximation that holds for weights this close);
integer tensors (``num_batches_tracked``) and everything besides the weights come from the last checkpoint,
whose run state (optimiser, RNG, weight average) is dropped: the result is for export, not for resuming.

    python -m models.average OUT.pt CKPT1.pt CKPT2.pt ...
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import Any, Sequence

import torch

from .checkpoint import RUN_STATE_ENTRIES, CheckpointError, clean_state_dict, read_checkpoint, save_state


def average_checkpoints(paths: Sequence[str | os.PathLike]) -> dict[str, Any]:
    """The checkpoint whose weights are the mean of ``paths``' weights (see the module docstring).

    Raises:
        CheckpointError: fewer than two files, an unreadable one, or weights that differ in names or shapes.
    """
    if len(paths) < 2:
        raise CheckpointError("averaging needs at least two checkpoints")
    objs = [read_checkpoint(p) for p in paths]
    states = [clean_state_dict(o["model"]) for o in objs]
    first = states[0]
    for p, sd in zip(paths[1:], states[1:]):
        if sd.keys() != first.keys() or any(sd[k].shape != first[k].shape for k in first):
            raise CheckpointError(f"{p}: its weights differ in names or shapes from {paths[0]}")
    last = states[-1]
    mean = {k: (torch.stack([sd[k] for sd in states]).mean(0) if last[k].is_floating_point() else last[k].clone())
            for k in last}
    out = {k: v for k, v in objs[-1].items() if k not in RUN_STATE_ENTRIES}
    out["model"] = mean
    out["averaged_from"] = [str(p) for p in paths]
    return out


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m models.average", description=__doc__.splitlines()[0])
    ap.add_argument("out", type=Path, help="the averaged checkpoint to write")
    ap.add_argument("checkpoints", nargs="+", type=Path, help="checkpoints of one run, oldest first")
    args = ap.parse_args(argv)
    try:
        save_state(args.out, average_checkpoints(args.checkpoints))
    except CheckpointError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"{args.out}: mean of {len(args.checkpoints)} checkpoints")
    return 0


if __name__ == "__main__":
    sys.exit(main())
