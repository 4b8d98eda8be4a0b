"""Siamese 2D feature extractor (the authors' ``uni_net``): stem, residual UNet, linear 3x3 head.

Output: ``cfg.feature_dim`` channels at 1/4 resolution (OFFICIAL_ARCH §3.1).
"""

from __future__ import annotations

from torch import nn

from .blocks import ConvBN, conv
from .config import DSMConfig
from .unet import UNet


class FeatureNet(nn.Module):
    def __init__(self, cfg: DSMConfig):
        super().__init__()
        self.stem = ConvBN(2, 3, cfg.feature_stem, norm=cfg.feature_norm)
        self.unet = UNet(2, cfg.feature_stem, cfg.feature_unet, cfg.feature_norm)
        self.head = conv(2, cfg.feature_dim, cfg.feature_dim)

    def forward(self, x):
        """Args: x: (B, 3, H, W) normalised image. Returns (B, C, H/4, W/4)."""
        return self.head(self.unet(self.stem(x)))
