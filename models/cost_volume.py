"""Cost volumes over quarter-resolution shifts 0 .. D/4 - 1 (OFFICIAL_ARCH §4.3, §9.1).

Columns x < i of shift i are zero in every channel. Written with zero padding, static slices and a
shift mask built from the dynamic width, so it exports to ONNX with dynamic H and W and also works for
images narrower than the disparity range.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

from .tracing import exporting


def _shifted(right: torch.Tensor, levels: int) -> torch.Tensor:
    """(B, C, H, W) -> (B, C, levels, H, W) holding right(x - i), zero where x < i."""
    slices = [right] + [F.pad(right, (i, 0))[..., :-i] for i in range(1, levels)]
    return torch.stack(slices, dim=2)


def _mask(ref: torch.Tensor, levels: int) -> torch.Tensor:
    """(1, 1, levels, 1, W) float mask of x >= i."""
    x = torch.arange(ref.shape[-1], device=ref.device)
    i = torch.arange(levels, device=ref.device)
    return (x.view(1, -1) >= i.view(-1, 1)).to(ref.dtype).view(1, 1, levels, 1, -1)


def concat_volume(left: torch.Tensor, right: torch.Tensor, levels: int) -> torch.Tensor:
    """Concatenation volume.

    Args:
        left: (B, C, H, W) left features.
        right: (B, C, H, W) right features.
        levels: number of shifts.

    Returns:
        (B, 2C, levels, H, W): channels [0, C) = left(x), [C, 2C) = right(x - i), zero where x < i.
    """
    mask = _mask(left, levels)
    lv = left.unsqueeze(2) * mask
    return torch.cat([lv, _shifted(right, levels) * mask], dim=1)


def absdiff_volume(left: torch.Tensor, right: torch.Tensor, levels: int) -> torch.Tensor:
    """Absolute-difference volume (B, C, levels, H, W): |right(x - i) - left(x)|, zero where x < i."""
    if exporting():
        return _absdiff_slices(left, right, levels)
    return (_shifted(right, levels) - left.unsqueeze(2)).abs() * _mask(left, levels)


def _absdiff_slices(left: torch.Tensor, right: torch.Tensor, levels: int) -> torch.Tensor:
    """Export form of :func:`absdiff_volume`, same values: one cache-sized slice per shift, and the
    columns x < i read ``left`` itself (|l - l| = 0) instead of a mask, so the full volume is written
    once (by the final concat) rather than four times (stack, sub, abs, mask): ~0.06 s less of
    onnxruntime's initial graph at 384x1248 (dsm-fast).
    Narrow images work: for i >= W the whole row reads ``left``."""
    slices = [(right - left).abs()]
    for i in range(1, levels):
        shifted = torch.cat([left[..., :i], right[..., :-i]], dim=-1)
        slices.append((shifted - left).abs())
    return torch.stack(slices, dim=2)


def build_volume(kind: str, left: torch.Tensor, right: torch.Tensor, levels: int) -> torch.Tensor:
    return concat_volume(left, right, levels) if kind == "concat" else absdiff_volume(left, right, levels)
