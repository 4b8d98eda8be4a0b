"""Residual building blocks shared by the 2D and 3D parts of DSM (OFFICIAL_ARCH §2.1-2.2).

No convolution in the base model has a bias; every BatchNorm uses PyTorch defaults. The normalisation is
BatchNorm (the paper) unless a block is built with ``norm`` ``instance`` (per image and channel over space,
as domain-normalised stereo features) or ``pixel`` (per pixel over channels: no batch and no image
statistics, so a tile of an image gets the features the whole image would). See ``DSMConfig.feature_norm``.
"""

from __future__ import annotations

import torch
from torch import nn

#: The normalisations a block can be built with.
NORMS = ("batch", "instance", "pixel")


def conv(dim: int, cin: int, cout: int, *, kernel: int = 3, stride: int = 1) -> nn.Module:
    """Bias-free convolution with 'same' padding for odd kernels."""
    cls = nn.Conv2d if dim == 2 else nn.Conv3d
    return cls(cin, cout, kernel, stride=stride, padding=kernel // 2, bias=False)


def deconv(dim: int, cin: int, cout: int) -> nn.Module:
    """Bias-free transposed conv (k3, s2, p1, output_padding 1): doubles every spatial size exactly."""
    cls = nn.ConvTranspose2d if dim == 2 else nn.ConvTranspose3d
    return cls(cin, cout, 3, stride=2, padding=1, output_padding=1, bias=False)


class PixelNorm(nn.Module):
    """Normalise each pixel's channel vector to zero mean and unit variance, then a per-channel affine
    (``weight``, ``bias``: the same names and shapes as BatchNorm's, so BatchNorm weights warm-start it)."""

    def __init__(self, channels: int, eps: float = 1e-5):
        super().__init__()
        self.weight = nn.Parameter(torch.ones(channels))
        self.bias = nn.Parameter(torch.zeros(channels))
        self.eps = eps

    def forward(self, x):
        mean = x.mean(dim=1, keepdim=True)
        var = (x - mean).pow(2).mean(dim=1, keepdim=True)
        shape = (1, -1) + (1,) * (x.dim() - 2)
        return (x - mean) * torch.rsqrt(var + self.eps) * self.weight.view(shape) + self.bias.view(shape)


def bn(dim: int, channels: int, norm: str = "batch") -> nn.Module:
    """The normalisation layer of a block (``norm``: one of :data:`NORMS`)."""
    if norm == "batch":
        return nn.BatchNorm2d(channels) if dim == 2 else nn.BatchNorm3d(channels)
    if norm == "instance":
        return (nn.InstanceNorm2d if dim == 2 else nn.InstanceNorm3d)(channels, affine=True)
    if norm == "pixel":
        return PixelNorm(channels)
    raise ValueError(f"norm must be one of {', '.join(NORMS)}, got {norm!r}")


class ConvBN(nn.Module):
    """conv -> BatchNorm (-> ReLU): the authors' ``Sequential(conv, bn, relu)`` stems."""

    def __init__(self, dim: int, cin: int, cout: int, *, stride: int = 1, relu: bool = True,
                 transposed: bool = False, kernel: int = 3, norm: str = "batch"):
        super().__init__()
        self.conv = deconv(dim, cin, cout) if transposed else conv(dim, cin, cout, kernel=kernel,
                                                                   stride=stride)
        self.bn = bn(dim, cout, norm)
        self.relu = nn.ReLU(inplace=True) if relu else nn.Identity()

    def forward(self, x):
        return self.relu(self.bn(self.conv(x)))


class ResBlock(nn.Module):
    """ResNet basic block in 2D or 3D; a 1x1 projection shortcut when stride != 1 or widths differ."""

    def __init__(self, dim: int, cin: int, cout: int, *, stride: int = 1, norm: str = "batch"):
        super().__init__()
        self.conv1 = conv(dim, cin, cout, stride=stride)
        self.bn1 = bn(dim, cout, norm)
        self.conv2 = conv(dim, cout, cout)
        self.bn2 = bn(dim, cout, norm)
        self.relu = nn.ReLU(inplace=True)
        self.shortcut = None
        if stride != 1 or cin != cout:
            self.shortcut = nn.Sequential()
            self.shortcut.add_module("conv", conv(dim, cin, cout, kernel=1, stride=stride))
            self.shortcut.add_module("bn", bn(dim, cout, norm))

    def forward(self, x):
        out = self.relu(self.bn1(self.conv1(x)))
        out = self.bn2(self.conv2(out))
        identity = x if self.shortcut is None else self.shortcut(x)
        return self.relu(out + identity)


def stage(dim: int, cin: int, cout: int, blocks: int, *, stride: int, norm: str = "batch") -> nn.Sequential:
    """``blocks`` residual blocks; the first carries the stride and the width change."""
    layers = [ResBlock(dim, cin, cout, stride=stride, norm=norm)]
    layers += [ResBlock(dim, cout, cout, norm=norm) for _ in range(blocks - 1)]
    return nn.Sequential(*layers)
