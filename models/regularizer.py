"""3D cost-volume regulariser (the authors' ``reg_net``): stem, 3D residual UNet, linear score head.

With ``reg_stride`` 2 (a CPU choice, see :class:`models.config.DSMConfig`) the stem halves the volume,
the head predicts each coarse voxel's 2x2x2 children and a per-voxel branch adds the fine cost.
"""

from __future__ import annotations

import torch
from torch import nn

from .blocks import ConvBN, conv
from .config import DSMConfig
from .tracing import exporting
from .unet import UNet


def shuffle_up3d(x: torch.Tensor) -> torch.Tensor:
    """(B, 8, D, H, W) -> (B, 2D, 2H, 2W): channel 4i + 2j + k becomes child (i, j, k) of each voxel."""
    x = x.unflatten(1, (2, 2, 2)).permute(0, 4, 1, 5, 2, 6, 3)  # (B, D, 2, H, 2, W, 2)
    return x.flatten(5, 6).flatten(3, 4).flatten(1, 2)


class FineCost(nn.Module):
    """Per-voxel matching cost on the 1/4 volume: 1x1x1 conv -> BN -> ReLU -> 1x1x1 conv to one channel."""

    def __init__(self, cin: int, width: int):
        super().__init__()
        self.hidden = ConvBN(3, cin, width, kernel=1)
        self.out = conv(3, width, 1, kernel=1)

    def forward(self, volume):
        return self.out(self.hidden(volume)).squeeze(1)


class Regularizer(nn.Module):
    def __init__(self, cfg: DSMConfig):
        super().__init__()
        self.stem = ConvBN(3, cfg.volume_channels, cfg.reg_stem, stride=cfg.reg_stride)
        self.unet = UNet(3, cfg.reg_stem, cfg.reg_unet)
        self.head = conv(3, cfg.reg_unet.filters[0], cfg.reg_stride ** 3)
        self.fine = FineCost(cfg.volume_channels, cfg.reg_fine) if cfg.reg_stride == 2 else None

    def forward(self, volume):
        """Args: volume: (B, C, D/4, H/4, W/4). Returns the score (B, D/4, H/4, W/4) (higher = likelier)."""
        if not exporting():
            # oneDNN's 3D convolutions with few channels are ~5-10x faster (backward especially) in
            # channels-last layout on CPU. Layout only: the values are identical.
            volume = volume.contiguous(memory_format=torch.channels_last_3d)
        out = self.head(self.unet(self.stem(volume)))
        if self.fine is None:
            return out.squeeze(1)
        return shuffle_up3d(out) + self.fine(volume)
