"""Head fit: before a warm-started run trains the whole network, fit the regulariser's head (the part
``adapt_state`` changed, e.g. shuffle -> trilinear) to the network it was started from.

Everything before the head (features, cost volume, 3D UNet) is the same in both networks, so it runs once per
batch without gradients; only the head and the fine branch learn, by the KL divergence of the old network's
1/4-resolution disparity distribution to the new one's. No ground truth is used. A warm start that changed
the head otherwise spends its first training steps recovering what the old head knew (session 5: the
trilinear run from stage 2 was still behind the unchanged net after 885 steps).
"""

from __future__ import annotations

import dataclasses
import logging
import math
import time
from typing import Iterator

import torch
import torch.nn.functional as F

from .net import DSMNet

logger = logging.getLogger(__name__)


class HeadFitError(ValueError):
    """The two networks do not share what runs before the head."""


@dataclasses.dataclass(frozen=True)
class HeadFitResult:
    """Attributes: steps done; mean KL (nats per 1/4-resolution pixel) over the first and the last tenth of
    the steps; seconds spent."""

    steps: int
    kl_first: float
    kl_last: float
    seconds: float

    def to_dict(self) -> dict[str, float]:
        return dataclasses.asdict(self)


def _trunk_state(net: DSMNet) -> dict[str, torch.Tensor]:
    """The state (weights and buffers) outside the regulariser's head modules."""
    prefixes = tuple(f"regularizer.{name}." for name in net.regularizer.HEAD_MODULES)
    return {k: v for k, v in net.state_dict().items() if not k.startswith(prefixes)}


def check_shared_trunk(student: DSMNet, teacher: DSMNet) -> None:
    """Raises HeadFitError unless both networks have the same weights before the regulariser's head."""
    s, t = _trunk_state(student), _trunk_state(teacher)
    if s.keys() != t.keys():
        raise HeadFitError("head fit: the networks differ before the head (" +
                           ", ".join(sorted(s.keys() ^ t.keys())[:3]) + ")")
    differ = [k for k in s if s[k].shape != t[k].shape or not torch.equal(s[k], t[k])]
    if differ:
        raise HeadFitError(f"head fit: {len(differ)} weights before the head differ (e.g. {differ[0]})")


def distribution_kl(teacher_score: torch.Tensor, student_score: torch.Tensor) -> torch.Tensor:
    """Mean over pixels of KL(softmax(teacher) || softmax(student)) along the disparity axis (dim 1), nats."""
    t = F.log_softmax(teacher_score.float(), dim=1)
    s = F.log_softmax(student_score.float(), dim=1)
    return (t.exp() * (t - s)).sum(dim=1).mean()


def fit_head(student: DSMNet, teacher: DSMNet, batches: Iterator[dict[str, torch.Tensor]], steps: int,
             lr: float = 1e-3, bf16: bool = False) -> HeadFitResult:
    """Train ``student``'s regulariser head for ``steps`` Adam steps towards ``teacher``'s distributions.

    Args:
        student: the warm-started network (its head changed); left in train mode, only its head updated.
        teacher: the network it was started from (not changed).
        batches: training batches (``left``, ``right``; labels unused).
        steps: optimiser steps.
        lr: Adam learning rate of the head.
        bf16: the trunk and heads under bf16 autocast (the KL stays fp32).

    Raises:
        HeadFitError: the networks do not share their trunk.
    """
    check_shared_trunk(student, teacher)
    params = student.regularizer.head_parameters()
    opt = torch.optim.Adam(params, lr=lr)
    teacher.eval()
    # running BatchNorm statistics in the trunk stay as trained; the fine branch's adapt to its new inputs
    student.eval()
    if student.regularizer.fine is not None:
        student.regularizer.fine.train()
    kls: list[float] = []
    t0 = time.monotonic()
    try:
        for _ in range(steps):
            b = next(batches)
            with torch.no_grad(), torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16):
                volume = student.volume(b["left"], b["right"])
                features = student.regularizer.trunk(volume)
                target = teacher.regularizer.head_score(volume, features)
            with torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16):
                score = student.regularizer.head_score(volume, features)
            loss = distribution_kl(target, score)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            kls.append(loss.item())
    finally:
        student.train()
    tenth = max(1, math.ceil(len(kls) / 10))
    result = HeadFitResult(steps=len(kls), kl_first=float(sum(kls[:tenth]) / tenth) if kls else math.nan,
                           kl_last=float(sum(kls[-tenth:]) / tenth) if kls else math.nan,
                           seconds=time.monotonic() - t0)
    logger.info("head fit: %d steps, KL %.4f -> %.4f nats (%.0f s)", result.steps, result.kl_first,
                result.kl_last, result.seconds)
    return result
