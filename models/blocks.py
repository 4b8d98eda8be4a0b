"""Residual building blocks shared by the 2D and 3D parts of DSM (OFFICIAL_ARCH §2.1-2.2).

No convolution in the base model has a bias; every BatchNorm uses PyTorch defaults.
"""

from __future__ import annotations

from torch import nn


def conv(dim: int, cin: int, cout: int, *, kernel: int = 3, stride: int = 1) -> nn.Module:
    """Bias-free convolution with 'same' padding for odd kernels."""
    cls = nn.Conv2d if dim == 2 else nn.Conv3d
    return cls(cin, cout, kernel, stride=stride, padding=kernel // 2, bias=False)


def deconv(dim: int, cin: int, cout: int) -> nn.Module:
    """Bias-free transposed conv (k3, s2, p1, output_padding 1): doubles every spatial size exactly."""
    cls = nn.ConvTranspose2d if dim == 2 else nn.ConvTranspose3d
    return cls(cin, cout, 3, stride=2, padding=1, output_padding=1, bias=False)


def bn(dim: int, channels: int) -> nn.Module:
    return nn.BatchNorm2d(channels) if dim == 2 else nn.BatchNorm3d(channels)


class ConvBN(nn.Module):
    """conv -> BatchNorm (-> ReLU): the authors' ``Sequential(conv, bn, relu)`` stems."""

    def __init__(self, dim: int, cin: int, cout: int, *, stride: int = 1, relu: bool = True,
                 transposed: bool = False, kernel: int = 3):
        super().__init__()
        self.conv = deconv(dim, cin, cout) if transposed else conv(dim, cin, cout, kernel=kernel,
                                                                   stride=stride)
        self.bn = bn(dim, cout)
        self.relu = nn.ReLU(inplace=True) if relu else nn.Identity()

    def forward(self, x):
        return self.relu(self.bn(self.conv(x)))


class ResBlock(nn.Module):
    """ResNet basic block in 2D or 3D; a 1x1 projection shortcut when stride != 1 or widths differ."""

    def __init__(self, dim: int, cin: int, cout: int, *, stride: int = 1):
        super().__init__()
        self.conv1 = conv(dim, cin, cout, stride=stride)
        self.bn1 = bn(dim, cout)
        self.conv2 = conv(dim, cout, cout)
        self.bn2 = bn(dim, cout)
        self.relu = nn.ReLU(inplace=True)
        self.shortcut = None
        if stride != 1 or cin != cout:
            self.shortcut = nn.Sequential()
            self.shortcut.add_module("conv", conv(dim, cin, cout, kernel=1, stride=stride))
            self.shortcut.add_module("bn", bn(dim, cout))

    def forward(self, x):
        out = self.relu(self.bn1(self.conv1(x)))
        out = self.bn2(self.conv2(out))
        identity = x if self.shortcut is None else self.shortcut(x)
        return self.relu(out + identity)


def stage(dim: int, cin: int, cout: int, blocks: int, *, stride: int) -> nn.Sequential:
    """``blocks`` residual blocks; the first carries the stride and the width change."""
    layers = [ResBlock(dim, cin, cout, stride=stride)]
    layers += [ResBlock(dim, cout, cout) for _ in range(blocks - 1)]
    return nn.Sequential(*layers)
