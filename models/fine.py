"""Fine stage: local re-matching at 1/2 resolution around the refined disparity (ours, not the paper's).

The network matches at 1/4 resolution (the cost volume) and regularises at 1/8, so its disparity is only as
precise as a 1/4-resolution volume allows: at the input's own scale the shipped model needs the image enlarged
2x to beat a classical matcher (docs/model-card.md). A hand-made probe (zero-mean NCC of 7x7 windows at
d0 + k/2 for |k/2| <= 3 px) already lowered Motorcycle's bad-2 from 16.2 to 13.1 % at scale 1, so the
precision is there in the images. This stage learns that step, as cascade cost volumes (Gu et al., CVPR 2020)
and RAFT-Stereo's / CREStereo's local correlation look-ups do:

1. a small siamese CNN computes features of both views at 1/2 resolution, L2-normalised per pixel (cosine
   correlation; the per-pixel normalisation is DSMNet's domain-invariant idea and independent of tiling);
2. around ``d2`` (the disparity at 1/2 resolution) it correlates the left features with the right features
   sampled at ``x - (d2 + o_k)`` for K offsets ``o_k`` within +-radius (linear along x: a local cost volume of
   K channels, built one offset at a time so no K x C x H x W tensor exists);
3. a 2D CNN reads the correlations, the left features and the matchability, and gives K logits; the offset
   is the soft-argmin ``sum_k softmax_k o_k`` (bounded by the radius), upsampled x2 and added to the full-
   resolution disparity.

The head is zero at the start: a uniform softmax over symmetric offsets gives exactly zero, so a network
without the stage, loaded into one with it, gives its own output (the warm start *is* the network), and the
gradient of each logit is ``(o_k - delta) p_k dL/d delta`` from the first step: no gate to open.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

#: Matchability (nats, <= 0) enters the CNN divided by this.
MATCHABILITY_SCALE = 4.0


def offsets(radius: float, step: float) -> tuple[float, ...]:
    """The candidate offsets in full-resolution px: -radius, -radius + step, ..., radius (symmetric)."""
    k = round(radius / step)
    if k < 1 or abs(k * step - radius) > 1e-6:
        raise ValueError(f"fine radius {radius} must be a positive multiple of the step {step}")
    return tuple(i * step for i in range(-k, k + 1))


def sample_along_x(x: torch.Tensor, disparity: torch.Tensor) -> torch.Tensor:
    """``x`` at (y, x - d), linear along x, edge values beyond the image.

    Args:
        x: (B, C, H, W).
        disparity: (B, 1, H, W) px at this resolution.

    Returns:
        (B, C, H, W).
    """
    b, c, h, w = x.shape
    cols = torch.arange(w, dtype=disparity.dtype, device=disparity.device).view(1, 1, 1, w)
    src = (cols - disparity).clamp(0, w - 1)
    x0 = src.floor()
    frac = src - x0
    # the indices clamped again as integers: a runtime that computes the float clamp in bf16 (OpenVINO on a bf16
    # CPU) rounds w - 1 up to w for w > 256, out of range for the gather
    i0 = x0.long().clamp(0, w - 1)
    i1 = (i0 + 1).clamp(max=w - 1)
    v0 = torch.gather(x, 3, i0.expand(b, c, h, w))
    v1 = torch.gather(x, 3, i1.expand(b, c, h, w))
    return v0 + frac * (v1 - v0)


class FineFeatures(nn.Module):
    """(B, 3, H, W) normalised image -> (B, width, H/2, W/2), unit L2 norm per pixel."""

    def __init__(self, width: int):
        super().__init__()
        stem = max(8, width * 2 // 3)
        self.body = nn.Sequential(
            nn.Conv2d(3, stem, 3, stride=2, padding=1), nn.LeakyReLU(0.1),
            nn.Conv2d(stem, width, 3, padding=1), nn.LeakyReLU(0.1),
            nn.Conv2d(width, width, 3, padding=1))

    def forward(self, x):
        f = self.body(x)
        return f / (f.pow(2).sum(dim=1, keepdim=True) + 1e-6).sqrt()


class FineStage(nn.Module):
    """Args: width: channels of the features and the CNN; radius, step: the offsets, full-resolution px."""

    def __init__(self, width: int = 24, radius: float = 4.0, step: float = 1.0):
        super().__init__()
        if width < 4:
            raise ValueError(f"fine width must be >= 4, got {width}")
        self.offsets = offsets(radius, step)
        k = len(self.offsets)
        self.features = FineFeatures(width)
        layers: list[nn.Module] = []
        cin = k + width + 1  # correlations, left features, matchability
        for dilation in (1, 2, 4):
            layers += [nn.Conv2d(cin, width, 3, padding=dilation, dilation=dilation), nn.LeakyReLU(0.1)]
            cin = width
        self.body = nn.Sequential(*layers)
        self.head = nn.Conv2d(width, k, 3, padding=1)
        nn.init.zeros_(self.head.weight)
        nn.init.zeros_(self.head.bias)

    def correlations(self, fl: torch.Tensor, fr: torch.Tensor, d2: torch.Tensor) -> torch.Tensor:
        """(B, K, H/2, W/2): cosine correlation of the left features with the right ones at x - (d2 + o_k / 2),
        linear along x, edge values beyond the image.

        The correlation is linear in the right features, so it is the same linear interpolation of the dot
        products at whole columns: those at the J columns the offsets span (J = radius + 2 here) are computed
        once and the K correlations interpolated between them; J gathers of C channels instead of 2K (the
        direct form, ``sample_along_x`` per offset, is what the tests compare it with).
        """
        b, c, h, w = fl.shape
        half = torch.tensor(self.offsets, dtype=d2.dtype, device=d2.device).view(1, -1, 1, 1) / 2.0
        cols = torch.arange(w, dtype=d2.dtype, device=d2.device).view(1, 1, 1, w)
        pos = (cols - d2 - half).clamp(0, w - 1)  # (B, K, h, w), the last offset the leftmost column
        base = pos[:, -1:].floor()
        span = int(math.ceil((self.offsets[-1] - self.offsets[0]) / 2.0)) + 2
        dots = []
        for j in range(span):
            idx = (base.long() + j).clamp(0, w - 1).expand(b, c, h, w)  # integer clamp: see sample_along_x
            dots.append((fl * torch.gather(fr, 3, idx)).sum(dim=1, keepdim=True))
        g = torch.cat(dots, dim=1)  # (B, J, h, w)
        rel = pos - base
        i0 = rel.floor()
        t = rel - i0
        i0 = i0.long().clamp(0, span - 2)
        g0 = torch.gather(g, 1, i0)
        g1 = torch.gather(g, 1, i0 + 1)
        return g0 + t * (g1 - g0)

    def correlations_direct(self, fl: torch.Tensor, fr: torch.Tensor, d2: torch.Tensor) -> torch.Tensor:
        """The same as :meth:`correlations`, one linear sampling of the right features per offset."""
        return torch.cat([(fl * sample_along_x(fr, d2 + o / 2.0)).sum(dim=1, keepdim=True) for o in self.offsets],
                         dim=1)

    def delta(self, left_norm, right_norm, disparity, matchability) -> torch.Tensor:
        """The offset (B, 1, H/2, W/2) in full-resolution px, before the x2 upsampling."""
        f = self.features(torch.cat([left_norm, right_norm], dim=0))
        fl, fr = f.chunk(2, dim=0)
        d2 = F.avg_pool2d(disparity, 2) / 2.0
        m2 = F.avg_pool2d(matchability, 2) / MATCHABILITY_SCALE
        logits = self.head(self.body(torch.cat([self.correlations(fl, fr, d2), fl, m2], dim=1)))
        o = torch.tensor(self.offsets, dtype=logits.dtype, device=logits.device).view(1, -1, 1, 1)
        return (torch.softmax(logits, dim=1) * o).sum(dim=1, keepdim=True)

    def forward(self, left_norm, right_norm, disparity, matchability):
        """Args: left_norm, right_norm (B, 3, H, W) normalised images; disparity (B, 1, H, W) px;
        matchability (B, 1, H, W) nats (<= 0). H and W even. Returns (B, 1, H, W) px, fp32."""
        # fp32 even under bf16 autocast: the sub-pixel offset is the point of the stage.
        with torch.autocast(device_type=disparity.device.type, enabled=False):
            d = disparity.float()
            delta = self.delta(left_norm.float(), right_norm.float(), d, matchability.float())
            return d + F.interpolate(delta, scale_factor=2.0, mode="bilinear", align_corners=False)
