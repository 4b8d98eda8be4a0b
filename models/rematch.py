"""Re-match stage: a learned read-out of a fixed full-resolution ZNCC cost around the disparity (ours).

The network matches at 1/4 resolution, so at the input's own scale its disparity is only as precise as that
volume allows (docs/model-card.md). The learned 1/2-resolution correlation of :mod:`models.fine` never became
informative in training (stage 14: its head got no consistent gradient from an uninformative cost), while the
hand-made re-match of ``bench/analysis/zncc_rematch_probe.py`` (zero-mean normalised cross-correlation of grey
7x7 windows at ``d + o`` for ``|o| <= 3`` px in 0.5 px steps) took Motorcycle at scale 1 from 16.2 to 13.1 %
bad-2. This stage keeps that cost fixed and learns only how to read it:

1. grey images (the mean of the normalised channels; ZNCC does not see gain or offset);
2. for each offset ``o_k`` the right image sampled at ``x - (d + o_k)`` (linear along x) and the ZNCC of the
   two windows, from separable box means (``mean(lr) - mean(l) mean(r)`` over the two standard deviations);
3. a small full-resolution CNN reads the K scores and the matchability and gives K logits, added to
   ``beta * score`` (one learned gain on the raw cost, stored scaled: ``BETA_SCALE``); the offset is the
   soft-argmin ``sum_k softmax_k o_k``.

Both the head and ``beta`` start at zero: uniform logits over symmetric offsets give exactly zero, so a network
without the stage, loaded into one with it, gives its own output. Unlike the fine stage, the cost is informative
from the first step, so ``beta``'s gradient ``sum_k score_k (o_k - delta) p_k dL/d delta`` has a consistent
sign where the score peaks at the needed offset.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from .fine import MATCHABILITY_SCALE, offsets, sample_along_x

#: ``beta`` is stored divided by this: a soft-argmin over ZNCC scores (which differ by ~0.1 between neighbouring
#: offsets) needs logits ~20x the scores to be peaked, and Adam moves a parameter by ~lr a step, so a plain gain
#: at lr 1e-3 would need thousands of steps to get there.
BETA_SCALE = 20.0
#: Variance floor of a window (grey levels of the normalised image, squared): flat windows score 0.
VARIANCE_FLOOR = 1e-4


def box_mean(x: torch.Tensor, window: int) -> torch.Tensor:
    """Mean over a ``window`` x ``window`` neighbourhood (separable, borders averaged over what lies inside)."""
    pad = window // 2
    x = F.avg_pool2d(x, (window, 1), stride=1, padding=(pad, 0), count_include_pad=False)
    return F.avg_pool2d(x, (1, window), stride=1, padding=(0, pad), count_include_pad=False)


def zncc_scores(left_grey: torch.Tensor, right_grey: torch.Tensor, disparity: torch.Tensor,
                offs: tuple[float, ...], window: int) -> torch.Tensor:
    """(B, K, H, W): ZNCC in [-1, 1] of the left windows with the right ones at ``x - (d + o_k)``.

    Args:
        left_grey, right_grey: (B, 1, H, W).
        disparity: (B, 1, H, W) px.
    """
    k = len(offs)
    r = torch.cat([sample_along_x(right_grey, disparity + o) for o in offs], dim=1)  # (B, K, H, W)
    # Box filters over K-channel maps, not K one-channel ones: OpenVINO pools a many-channel tensor several times
    # faster per pixel (one filter over all 3K + 2 maps would need a concat and a split that cost as much again).
    mr, mrr, mlr = box_mean(r, window), box_mean(r * r, window), box_mean(left_grey * r, window)
    ml, mll = box_mean(torch.cat([left_grey, left_grey * left_grey], dim=1), window).chunk(2, dim=1)
    vl = (mll - ml * ml).clamp(min=VARIANCE_FLOOR)
    vr = (mrr - mr * mr).clamp(min=VARIANCE_FLOOR)
    return (mlr - ml * mr) * torch.rsqrt(vl * vr)


class RematchStage(nn.Module):
    """Args: width: CNN channels; radius, step: the offsets (px); window: ZNCC window side (odd)."""

    def __init__(self, width: int = 16, radius: float = 3.0, step: float = 0.5, window: int = 7):
        super().__init__()
        if width < 4 or window < 3 or window % 2 == 0:
            raise ValueError(f"rematch: width >= 4 and an odd window >= 3, got width {width}, window {window}")
        self.offsets = offsets(radius, step)
        self.window = window
        k = len(self.offsets)
        self.body = nn.Sequential(
            nn.Conv2d(k + 1, width, 3, padding=1), nn.LeakyReLU(0.1),
            nn.Conv2d(width, width, 3, padding=2, dilation=2), nn.LeakyReLU(0.1),
            nn.Conv2d(width, width, 3, padding=4, dilation=4), nn.LeakyReLU(0.1))
        self.head = nn.Conv2d(width, k, 3, padding=1)
        nn.init.zeros_(self.head.weight)
        nn.init.zeros_(self.head.bias)
        self.beta = nn.Parameter(torch.zeros(()))

    def distribution(self, left_norm, right_norm, disparity, matchability) -> tuple[torch.Tensor, torch.Tensor]:
        """The ZNCC scores and the probabilities over the offsets, each (B, K, H, W)."""
        s = zncc_scores(left_norm.mean(dim=1, keepdim=True), right_norm.mean(dim=1, keepdim=True), disparity,
                        self.offsets, self.window)
        hidden = self.body(torch.cat([s, matchability / MATCHABILITY_SCALE], dim=1))
        logits = self.head(hidden) + (BETA_SCALE * self.beta) * s
        return s, torch.softmax(logits, dim=1)

    def delta(self, left_norm, right_norm, disparity, matchability) -> torch.Tensor:
        """The offset (B, 1, H, W) px."""
        _, p = self.distribution(left_norm, right_norm, disparity, matchability)
        o = torch.tensor(self.offsets, dtype=p.dtype, device=p.device).view(1, -1, 1, 1)
        return (p * o).sum(dim=1, keepdim=True)

    def forward(self, left_norm, right_norm, disparity, matchability):
        """Args: left_norm, right_norm (B, 3, H, W) normalised images; disparity (B, 1, H, W) px;
        matchability (B, 1, H, W) nats (<= 0). Returns (B, 1, H, W) px, fp32."""
        with torch.autocast(device_type=disparity.device.type, enabled=False):
            d = disparity.float()
            return d + self.delta(left_norm.float(), right_norm.float(), d, matchability.float())
