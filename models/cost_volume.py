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

    Built channels-last, (B, 1, H, W, C) slices concatenated along the shift axis and permuted to
    (B, C, D, H, W) at the end: OpenVINO keeps convolution outputs channels-last and runs 3D convolutions on
    (B, D, H, W, C) memory, so with this form its layout reorders around the volume (one per shift before the
    concat, and the whole volume into the regulariser's first convolution) go: 38 -> 3 ms of the int8 initial
    graph at 384x1248, the shipped engine 0.465 -> 0.437 s at 375x1242 on the AMD EPYC; onnxruntime's time is
    unchanged (docs/benchmarks.md). Narrow images work: for i >= W the whole row reads ``left``."""
    lt = left.permute(0, 2, 3, 1).unsqueeze(1)  # (B, 1, H, W, C)
    rt = right.permute(0, 2, 3, 1).unsqueeze(1)
    slices = [(rt - lt).abs()]
    for i in range(1, levels):
        shifted = torch.cat([lt[:, :, :, :i], rt[:, :, :, :-i]], dim=3)
        slices.append((shifted - lt).abs())
    return torch.cat(slices, dim=1).permute(0, 4, 1, 2, 3)


def build_volume(kind: str, left: torch.Tensor, right: torch.Tensor, levels: int) -> torch.Tensor:
    return concat_volume(left, right, levels) if kind == "concat" else absdiff_volume(left, right, levels)
