"""3D cost-volume regulariser (the authors' ``reg_net``): stem, 3D residual UNet, linear score head.

With ``reg_stride`` 2 (a CPU choice, see :class:`models.config.DSMConfig`) the stem halves the volume and
a per-voxel branch adds the fine cost to the head's coarse prediction, brought to 1/4 either by sub-voxel
shuffling (``reg_upsample`` 'shuffle'), by shuffling and a [1, 2, 1] low-pass in space that removes the
shuffle's period-2 pattern ('smooth'), or trilinearly together with the UNet's features ('trilinear').
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from .blocks import ConvBN, conv
from .config import DSMConfig
from .tracing import exporting
from .volume_ops import lowpass_hw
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
        width = cfg.reg_unet.filters[0]
        self.trilinear = cfg.reg_stride == 2 and cfg.reg_upsample == "trilinear"
        self.smooth = cfg.reg_stride == 2 and cfg.reg_upsample == "smooth"
        self.stem = ConvBN(3, cfg.volume_channels, cfg.reg_stem, stride=cfg.reg_stride)
        self.unet = UNet(3, cfg.reg_stem, cfg.reg_unet)
        self.head = conv(3, width, 1 if self.trilinear else cfg.reg_stride ** 3)
        fine_in = cfg.volume_channels + (width if self.trilinear else 0)
        self.fine = FineCost(fine_in, cfg.reg_fine) if cfg.reg_stride == 2 else None

    def adapt_state(self, state: dict[str, torch.Tensor], prefix: str = "") -> dict[str, torch.Tensor]:
        """Warm start 'trilinear' from a 'shuffle' checkpoint: the coarse head is the mean of the eight
        child filters (the parent's mean child score) and the fine branch's new inputs, the upsampled UNet
        features, start at zero weight, so the warm-started net is the shuffle net's output smoothed.
        Entries that already fit are returned unchanged."""
        if not self.trilinear:
            return state
        state = dict(state)
        head, hidden = prefix + "head.weight", prefix + "fine.hidden.conv.weight"
        if head in state and state[head].shape[0] == 8 and self.head.weight.shape[0] == 1:
            state[head] = state[head].mean(dim=0, keepdim=True)
        own = self.fine.hidden.conv.weight
        if hidden in state and state[hidden].shape[1] < own.shape[1] and state[hidden].shape[0] == own.shape[0]:
            old = state[hidden]
            pad = old.new_zeros(old.shape[0], own.shape[1] - old.shape[1], *old.shape[2:])
            state[hidden] = torch.cat([old, pad], dim=1)
        return state

    def trunk(self, volume):
        """The stem and the 3D UNet. Args: volume (B, C, D/4, H/4, W/4). Returns the UNet's features."""
        return self.unet(self.stem(_channels_last(volume)))

    #: The submodules after the trunk: what ``adapt_state`` changes and a head fit trains.
    HEAD_MODULES = ("head", "fine")

    def head_parameters(self) -> list[nn.Parameter]:
        """The parameters of :attr:`HEAD_MODULES`."""
        return [p for name in self.HEAD_MODULES if getattr(self, name) is not None
                for p in getattr(self, name).parameters()]

    def head_score(self, volume, features):
        """The score (B, D/4, H/4, W/4) (higher = likelier) from the volume and the trunk's features."""
        volume = _channels_last(volume)
        out = self.head(features)
        if self.fine is None:
            return out.squeeze(1)
        if not self.trilinear:
            coarse = shuffle_up3d(out)
            return (lowpass_hw(coarse) if self.smooth else coarse) + self.fine(volume)
        up = F.interpolate(torch.cat([out, features], dim=1), scale_factor=2.0, mode="trilinear",
                           align_corners=False)
        return up[:, 0] + self.fine(torch.cat([volume, up[:, 1:]], dim=1))

    def forward(self, volume):
        """Args: volume: (B, C, D/4, H/4, W/4). Returns the score (B, D/4, H/4, W/4) (higher = likelier)."""
        return self.head_score(volume, self.trunk(volume))


def _channels_last(volume: torch.Tensor) -> torch.Tensor:
    # oneDNN's 3D convolutions with few channels are ~5-10x faster (backward especially) in channels-last
    # layout on CPU. Layout only: the values are identical (a no-op when already so, and when exporting).
    return volume if exporting() else volume.contiguous(memory_format=torch.channels_last_3d)
