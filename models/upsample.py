"""Learned convex x4 upsampling of the 1/4-resolution disparity and matchability (``upsample='convex'``).

Each full-resolution pixel is a convex combination of the 3x3 coarse pixels around its own coarse pixel
(RAFT's upsampling), with weights predicted per pixel from the left image (its 4x4 blocks, space-to-depth)
and the score volume at 1/4. A disparity edge can so land on the image edge inside a 4x4 cell instead of
being smeared over it by bilinear interpolation, and no value leaves the range of its neighbours.

The weights start as bilinear x4 (align_corners=False) mixed with 2 % of a uniform 3x3 average, so a
warm-started model begins where 'maps' left it and every neighbour's weight can still learn.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from dsm_infer.contract import FEATURE_STRIDE

from .blocks import ConvBN
from .tracing import exporting

#: Share of the uniform 3x3 average in the initial weights (keeps every logit finite and learnable).
UNIFORM_SHARE = 0.02
#: (dy, dx) of the 9 coarse neighbours, raster order.
_TAPS = tuple((dy, dx) for dy in (-1, 0, 1) for dx in (-1, 0, 1))


def bilinear_logits(factor: int = FEATURE_STRIDE, uniform: float = UNIFORM_SHARE) -> torch.Tensor:
    """(9 * factor**2,) logits whose softmax over the 9 taps (per sub-pixel) is bilinear x``factor``
    (align_corners=False) mixed with ``uniform`` of the 3x3 average; index tap * factor**2 + i * factor + j
    for sub-pixel row i, column j."""
    # sub-pixel i samples the coarse grid at offset (2i + 1 - factor) / (2 factor) from its own cell
    w1 = torch.zeros(factor, 3, dtype=torch.float64)
    for i in range(factor):
        off = (2 * i + 1 - factor) / (2 * factor)
        if off < 0:
            w1[i, 0], w1[i, 1] = -off, 1 + off
        else:
            w1[i, 1], w1[i, 2] = 1 - off, off
    w = torch.einsum("ia,jb->abij", w1, w1).reshape(9, factor, factor)  # tap (a, b) raster = 3a + b
    w = (1 - uniform) * w + uniform / 9
    return w.log().reshape(-1).float()


class ConvexUpsampler(nn.Module):
    """Predicts the per-pixel convex weights and applies them to (B, C, H/4, W/4) maps.

    For export it is written with static channel slices, ``pixel_unshuffle`` and ``pixel_shuffle`` (ONNX
    SpaceToDepth / DepthToSpace) rather than reshapes over dynamic sizes, so the graph keeps static channel
    counts; in training with ``unfold`` and one softmax (a few autograd nodes instead of ~60; same values).
    """

    def __init__(self, levels: int, width: int = 32, factor: int = FEATURE_STRIDE):
        super().__init__()
        self.factor = factor
        self.guide = nn.Sequential(ConvBN(2, 3 * factor * factor + levels, width), ConvBN(2, width, width))
        self.weights = nn.Conv2d(width, 9 * factor * factor, 1)
        nn.init.zeros_(self.weights.weight)
        with torch.no_grad():
            self.weights.bias.copy_(bilinear_logits(factor))

    def mask(self, left_norm: torch.Tensor, score: torch.Tensor) -> torch.Tensor:
        """(B, 9 f^2, H/4, W/4) convex weights, channel tap * f^2 + sub-pixel, summing to 1 over the 9 taps
        of each sub-pixel; from the normalised left image's 4x4 blocks and the score volume (shifted by its
        per-pixel maximum, so only its shape matters)."""
        score = score - score.amax(dim=1, keepdim=True)
        guide = torch.cat([F.pixel_unshuffle(left_norm, self.factor), score], dim=1)
        logits = self.weights(self.guide(guide))
        n = self.factor * self.factor
        if not exporting():  # training and eager inference: one softmax node
            b, _, h, w = logits.shape
            return torch.softmax(logits.view(b, 9, n, h, w), dim=1).view(b, 9 * n, h, w)
        taps = [logits[:, k * n:(k + 1) * n] for k in range(9)]
        top = taps[0]
        for t in taps[1:]:
            top = torch.maximum(top, t)
        e = [torch.exp(t - top) for t in taps]  # softmax over the taps, written out
        z = e[0]
        for t in e[1:]:
            z = z + t
        return torch.cat([t / z for t in e], dim=1)

    def forward(self, maps: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """(B, C, H/4, W/4) maps -> (B, C, H, W); neighbours outside the map repeat its edge."""
        h, w = maps.shape[-2:]
        n = self.factor * self.factor
        p = F.pad(maps, (1, 1, 1, 1), mode="replicate")
        if not exporting():  # training and eager inference: unfold, one product and one sum per map
            b, c = maps.shape[:2]
            taps = F.unfold(p, 3).view(b, c, 9, 1, h, w)  # raster order of the 3x3 window = _TAPS
            out = (mask.view(b, 1, 9, n, h, w) * taps).sum(dim=2).view(b, c * n, h, w)
            return F.pixel_shuffle(out, self.factor)
        out = []
        for c in range(maps.shape[1]):
            acc = None
            for k, (dy, dx) in enumerate(_TAPS):
                term = mask[:, k * n:(k + 1) * n] * p[:, c:c + 1, 1 + dy:1 + dy + h, 1 + dx:1 + dx + w]
                acc = term if acc is None else acc + term
            out.append(F.pixel_shuffle(acc, self.factor))
        return torch.cat(out, dim=1)


__all__ = ["ConvexUpsampler", "bilinear_logits", "UNIFORM_SHARE"]
