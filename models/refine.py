"""Matchability-aware CSPN refinement (paper Sec. 3.4; the authors' ``refine_net``, OFFICIAL_ARCH §3.4, §4.9).

A kernel net (stride-2 stem, residual UNet at 1/2, deconv back to 1/1, 3x3 head on [features, input])
predicts 8 neighbour affinities per pixel; the 3x3 kernel is [1 - sum(a_hat), a_hat_1..8] with
a_hat = a / (sum|a| + 1e-9), so it sums to 1. The initial disparity is then diffused ``iterations`` times
with the same kernel, neighbours outside the image reading 0.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from dsm_infer.contract import REFINED_CLAMP

from .blocks import ConvBN, conv
from .config import DSMConfig
from .tracing import exporting
from .unet import UNet

#: (dy, dx) of kernel channels 1..8: channel k reads the value at (y - dy, x - dx); centre first, then
#: clockwise from the upper-left. This binds the kernel head's output channels to directions.
NEIGHBOURS = ((1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1), (0, 1))


class KernelNet(nn.Module):
    """Predicts the (B, 9, H, W) propagation kernel from the image, disparity and (optionally) entropy."""

    def __init__(self, cfg: DSMConfig):
        super().__init__()
        cin = 5 if cfg.refine_matchability else 4
        self.stem = ConvBN(2, cin, cfg.refine_stem, stride=2)
        self.unet = UNet(2, cfg.refine_stem, cfg.refine_unet)
        self.up = ConvBN(2, cfg.refine_unet.filters[0], cfg.refine_stem, transposed=True)
        self.head = conv(2, cfg.refine_stem + cin, len(NEIGHBOURS))

    def forward(self, x):
        """Args: x: (B, 5 or 4, H, W) = [normalised left BGR, disparity, entropy]. Returns (B, 9, H, W)."""
        a = self.head(torch.cat([self.up(self.unet(self.stem(x))), x], dim=1))
        a = a / (a.abs().sum(dim=1, keepdim=True) + 1e-9)
        centre = 1.0 - a.sum(dim=1, keepdim=True)
        return torch.cat([centre, a], dim=1)


#: Kernel channel -> position in ``F.unfold``'s raster order of the 3x3 neighbourhood (row-major over
#: (y-1..y+1, x-1..x+1)); channel k reads (y - dy, x - dx), i.e. raster index (1 - dy) * 3 + (1 - dx).
_RASTER = [4] + [(1 - dy) * 3 + (1 - dx) for dy, dx in NEIGHBOURS]


def propagate(kernel: torch.Tensor, disparity: torch.Tensor, iterations: int) -> torch.Tensor:
    """CSPN diffusion: d <- sum_k kernel_k * d(y - dy_k, x - dx_k), zero outside the image.

    Args:
        kernel: (B, 9, H, W), centre first.
        disparity: (B, 1, H, W) initial disparity.
        iterations: number of steps (same kernel each step, no re-injection).

    Returns:
        (B, 1, H, W) diffused disparity (not clamped).
    """
    if exporting():
        return _propagate_slices(kernel, disparity, iterations)
    return _propagate_unfold(kernel, disparity, iterations)


def _propagate_unfold(kernel: torch.Tensor, disparity: torch.Tensor, iterations: int) -> torch.Tensor:
    """Training path: one unfold + multiply + sum per step (3 autograd nodes instead of ~28)."""
    b, _, h, w = disparity.shape
    order = torch.empty(9, dtype=torch.long, device=kernel.device)
    order[torch.tensor(_RASTER, device=kernel.device)] = torch.arange(9, device=kernel.device)
    k = kernel.index_select(1, order).reshape(b, 9, h * w)
    d = disparity
    for _ in range(iterations):
        d = (F.unfold(d, 3, padding=1) * k).sum(dim=1, keepdim=True).view(b, 1, h, w)
    return d


def _propagate_slices(kernel: torch.Tensor, disparity: torch.Tensor, iterations: int) -> torch.Tensor:
    """Export path: zero padding and static slices only (ONNX has no im2col before opset 18)."""
    d = disparity
    for _ in range(iterations):
        p = F.pad(d, (1, 1, 1, 1))
        acc = kernel[:, :1] * d
        for k, (dy, dx) in enumerate(NEIGHBOURS, start=1):
            y0, x0 = 1 - dy, 1 - dx  # padded row/col where the read for output row 0 / col 0 starts
            y1 = y0 - 2 if y0 - 2 < 0 else None
            x1 = x0 - 2 if x0 - 2 < 0 else None
            acc = acc + kernel[:, k:k + 1] * p[:, :, y0:y1, x0:x1]
        d = acc
    return d


class Refinement(nn.Module):
    def __init__(self, cfg: DSMConfig):
        super().__init__()
        self.use_matchability = cfg.refine_matchability
        self.iterations = cfg.refine_iterations
        self.kernel = KernelNet(cfg)

    def forward(self, left_norm, disparity, entropy):
        """Args: left_norm (B, 3, H, W), disparity (B, 1, H, W) px, entropy (B, 1, H, W) nats.
        Returns refined disparity (B, 1, H, W) clamped to [0, 256]."""
        parts = [left_norm, disparity] + ([entropy] if self.use_matchability else [])
        kernel = self.kernel(torch.cat(parts, dim=1))
        # fp32 diffusion even under bf16 autocast: 24 steps rounded to an 8-bit mantissa would add
        # ~0.5 px of noise at d = 100.
        with torch.autocast(device_type=disparity.device.type, enabled=False):
            out = propagate(kernel.float(), disparity.float(), self.iterations)
        return out.clamp(*REFINED_CLAMP)
