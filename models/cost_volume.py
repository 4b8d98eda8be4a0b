"""Cost volumes over quarter-resolution shifts 0 .. D/4 - 1 (OFFICIAL_ARCH §4.3, §9.1).

Written with static slices and zero padding only, so it exports to ONNX with dynamic H and W.
Columns x < i of shift i are zero in every channel.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F


def concat_volume(left: torch.Tensor, right: torch.Tensor, levels: int) -> torch.Tensor:
    """Concatenation volume.

    Args:
        left: (B, C, H, W) left features.
        right: (B, C, H, W) right features.
        levels: number of shifts.

    Returns:
        (B, 2C, levels, H, W): channels [0, C) = left(x), [C, 2C) = right(x - i), zero where x < i.
    """
    slices = [torch.cat([left, right], dim=1)]
    for i in range(1, levels):
        pair = torch.cat([left[..., i:], right[..., :-i]], dim=1)
        slices.append(F.pad(pair, (i, 0)))
    return torch.stack(slices, dim=2)


def absdiff_volume(left: torch.Tensor, right: torch.Tensor, levels: int) -> torch.Tensor:
    """Absolute-difference volume (B, C, levels, H, W): |right(x - i) - left(x)|, zero where x < i."""
    slices = [(left - right).abs()]
    for i in range(1, levels):
        slices.append(F.pad((left[..., i:] - right[..., :-i]).abs(), (i, 0)))
    return torch.stack(slices, dim=2)


def build_volume(kind: str, left: torch.Tensor, right: torch.Tensor, levels: int) -> torch.Tensor:
    return concat_volume(left, right, levels) if kind == "concat" else absdiff_volume(left, right, levels)
