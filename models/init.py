"""The authors' initialisation (OFFICIAL_ARCH §8) and a randomisation for parity tests."""

from __future__ import annotations

import torch
from torch import nn

from .blocks import PixelNorm, ResBlock
from .unet import DecoderStage

_NORMS = (nn.BatchNorm2d, nn.BatchNorm3d, nn.InstanceNorm2d, nn.InstanceNorm3d, PixelNorm)


def init_weights(model: nn.Module) -> None:
    """Xavier-uniform for stems/heads of the feature and 3D nets, residual and decoder convs; BN 1/0 with
    every residual block's bn2 and the uncertainty head's second BN at weight 0 (identity start); the CSPN
    kernel head at zero (refinement starts as the identity)."""
    feats, reg = model.features, model.regularizer
    xavier = [feats.stem.conv, feats.head, reg.stem.conv, reg.head]
    if reg.fine is not None:
        xavier += [reg.fine.hidden.conv, reg.fine.out]
    for m in model.modules():
        if isinstance(m, ResBlock):
            xavier += [m.conv1, m.conv2]
        elif isinstance(m, DecoderStage):
            xavier += [m.up, m.fuse]
    for c in xavier:
        nn.init.xavier_uniform_(c.weight)
    for m in model.modules():
        if isinstance(m, _NORMS) and m.weight is not None:
            nn.init.ones_(m.weight)
            nn.init.zeros_(m.bias)
    for m in model.modules():
        if isinstance(m, ResBlock):
            nn.init.zeros_(m.bn2.weight)
    nn.init.zeros_(model.uncertainty.conv2.bn.weight)
    if model.refinement is not None:
        nn.init.zeros_(model.refinement.kernel.head.weight)


@torch.no_grad()
def randomize(model: nn.Module, seed: int = 0) -> nn.Module:
    """Give every parameter and BatchNorm statistic a non-trivial random value (seeded), so that parity
    tests exercise every layer (the real initialisation zeroes some, making branches identities)."""
    g = torch.Generator().manual_seed(seed)
    for m in model.modules():
        if isinstance(m, (nn.Conv2d, nn.Conv3d, nn.ConvTranspose2d, nn.ConvTranspose3d)):
            fan_in = m.weight[0].numel() if not isinstance(m, (nn.ConvTranspose2d, nn.ConvTranspose3d)) \
                else m.weight.shape[0] * m.weight[0, 0].numel()
            m.weight.copy_(torch.randn(m.weight.shape, generator=g) * (1.0 / fan_in) ** 0.5)
        elif isinstance(m, _NORMS):
            c = m.weight.numel()
            m.weight.copy_(1.0 + 0.2 * torch.randn(c, generator=g))
            m.bias.copy_(0.1 * torch.randn(c, generator=g))
            if isinstance(m, (nn.BatchNorm2d, nn.BatchNorm3d)):
                m.running_mean.copy_(0.1 * torch.randn(c, generator=g))
                m.running_var.copy_(1.0 + 0.2 * torch.rand(c, generator=g))
    if model.refinement is not None:
        # Non-negative affinities: the kernel head reads ReLU features, disparity and entropy (all >= 0)
        # with positive weights, so every kernel is a convex combination and 24 CSPN steps stay stable.
        # With random signs the diffusion amplifies float rounding by orders of magnitude.
        head = model.refinement.kernel.head
        head.weight.abs_()
        head.weight[:, head.in_channels - (5 if model.cfg.refine_matchability else 4):][:, :3] = 0.0
    return model
