"""3D cost-volume regulariser (the authors' ``reg_net``): stem, 3D residual UNet, linear score head."""

from __future__ import annotations

import torch
from torch import nn

from .blocks import ConvBN, conv
from .config import DSMConfig
from .unet import UNet


class Regularizer(nn.Module):
    def __init__(self, cfg: DSMConfig):
        super().__init__()
        self.stem = ConvBN(3, cfg.volume_channels, cfg.reg_stem)
        self.unet = UNet(3, cfg.reg_stem, cfg.reg_unet)
        self.head = conv(3, cfg.reg_unet.filters[0], 1)

    def forward(self, volume):
        """Args: volume: (B, C, D/4, H/4, W/4). Returns the score (B, D/4, H/4, W/4) (higher = likelier)."""
        if not torch.jit.is_tracing() and not torch.onnx.is_in_onnx_export():
            # oneDNN's 3D convolutions with few channels are ~5-10x faster (backward especially) in
            # channels-last layout on CPU. Layout only: the values are identical.
            volume = volume.contiguous(memory_format=torch.channels_last_3d)
        return self.head(self.unet(self.stem(volume))).squeeze(1)
