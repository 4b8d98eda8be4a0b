"""Uncertainty head (the authors' ``uncert_net``): matchability -> Laplacian log-scale s = log b.

Input is the positive entropy H = -M, as in the authors' code; the raw input is broadcast-added to the
32-channel features before the last conv (OFFICIAL_ARCH §3.3).
"""

from __future__ import annotations

from torch import nn

from .blocks import ConvBN, conv
from .config import DSMConfig


class UncertaintyNet(nn.Module):
    def __init__(self, cfg: DSMConfig):
        super().__init__()
        w = cfg.uncert_width
        self.conv1 = ConvBN(2, 1, w)
        self.conv2 = ConvBN(2, w, w)
        self.conv3 = conv(2, w, 1)

    def forward(self, entropy):
        """Args: entropy: (B, 1, H, W) nats. Returns s = log b, (B, 1, H, W)."""
        return self.conv3(self.conv2(self.conv1(entropy)) + entropy)
