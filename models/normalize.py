"""In-graph input normalisation (the authors did it in their data loader; we do it in the model so the
engine feeds raw BGR 0..255 and the exported graphs record it). Constants live in dsm_infer.contract."""

from __future__ import annotations

import torch
from torch import nn

from dsm_infer.contract import NORM_DIVISOR, NORM_EPS, NORM_MEAN_BGR, NORM_STD_BGR


class Normalize(nn.Module):
    """(x / 256 - mean_bgr) / (std_bgr + 1e-8) on (B, 3, H, W) raw BGR input."""

    def __init__(self):
        super().__init__()
        self.register_buffer("mean", torch.tensor(NORM_MEAN_BGR).view(1, 3, 1, 1), persistent=False)
        self.register_buffer("inv_std", 1.0 / (torch.tensor(NORM_STD_BGR).view(1, 3, 1, 1) + NORM_EPS),
                             persistent=False)

    def forward(self, x):
        return (x / NORM_DIVISOR - self.mean) * self.inv_std
