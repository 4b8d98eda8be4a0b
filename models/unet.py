"""The generic residual UNet of DSM, in 2D or 3D (OFFICIAL_ARCH §2.3).

Bottom stages run first and are not skips; every encoder output is a skip; each decoder stage is
deconv -> concat(upsampled, skip) -> conv (2f -> f) -> residual stage. Only the very first stage keeps the
resolution, every later bottom/encoder stage halves it.
"""

from __future__ import annotations

import torch
from torch import nn

from .blocks import conv, deconv, stage
from .config import UNetConfig


class DecoderStage(nn.Module):
    """Upsample x2, concatenate the skip, fuse 2f -> f, then a residual stage."""

    def __init__(self, dim: int, cin: int, cout: int, blocks: int, norm: str = "batch"):
        super().__init__()
        self.up = deconv(dim, cin, cout)
        self.fuse = conv(dim, 2 * cout, cout)
        self.blocks = stage(dim, cout, cout, blocks, stride=1, norm=norm)

    def forward(self, x, skip):
        return self.blocks(self.fuse(torch.cat([self.up(x), skip], dim=1)))


class UNet(nn.Module):
    """Residual UNet.

    Args:
        dim: 2 or 3.
        inplanes: channels of the input tensor.
        cfg: stage widths and block counts.
        norm: the normalisation of every block (``blocks.NORMS``).
    """

    def __init__(self, dim: int, inplanes: int, cfg: UNetConfig, norm: str = "batch"):
        super().__init__()
        self.bottom = nn.ModuleList()
        self.encoder = nn.ModuleList()
        prev, idx = inplanes, 0
        for f in cfg.bottom:
            self.bottom.append(stage(dim, prev, f, cfg.enc, stride=1 if idx == 0 else 2, norm=norm))
            prev, idx = f, idx + 1
        for f in cfg.filters:
            self.encoder.append(stage(dim, prev, f, cfg.enc, stride=1 if idx == 0 else 2, norm=norm))
            prev, idx = f, idx + 1
        self.decoder = nn.ModuleList()
        for f in cfg.filters[-2::-1]:
            self.decoder.append(DecoderStage(dim, prev, f, cfg.dec, norm))
            prev = f

    def forward(self, x):
        for s in self.bottom:
            x = s(x)
        skips = []
        for s in self.encoder:
            x = s(x)
            skips.append(x)
        for i, s in enumerate(self.decoder):
            x = s(x, skips[-2 - i])
        return x
