"""Occlusion refill inside the refine graph: the final disparity checked against SGBM's right-view disparity, the
pixels it contradicts refilled from those it does not (stages 30 and 30b, docs/experiments/stages.md).

The engine's numpy version is :mod:`dsm_infer.classical.occlusion` (the check is the same; the fill there is the KITTI
devkit's :func:`dsm_infer.classical.fill.interpolate_background`). Here, in a form the ONNX exporter and OpenVINO
take: the right view's disparity is read at the nearest right pixel ``round(x - d)`` (one gather), and the fill's
nearest passing pixel either side is searched up to ``REACH`` px with a one-sided running max over the column indices
(a side with none within reach counts as empty; the devkit's column pass for rows without any passing pixel is not
done, those pixels keep their value). A run with a passing pixel on both sides takes the lower of the two (the
background's side of an occlusion), a run with one side only takes that side's.

No weights; no gradient is needed through it (the confidence stage after it reads its output detached).
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

#: Largest |D_R(x - d) - d| (px) a pixel may have and pass; the engine's numpy check uses the same.
MAX_DIFFERENCE_PX = 2.0
#: How far (px) either side the fill looks for a passing pixel, 2^k - 1 (stage 30b: at scale 1, 0.2 % of the failing
#: pixels of the held-out sharp photo pairs and none of Motorcycle's had their farther side beyond 128 px).
REACH = 127


#: The right-hand search's marker for "no passing pixel" (a column index no image reaches).
NONE = 1.0e6


def _columns(x: torch.Tensor) -> torch.Tensor:
    """(1, 1, 1, W) float column indices, broadcastable over ``x`` (B, 1, H, W)."""
    return torch.arange(x.shape[-1], dtype=torch.float32, device=x.device).view(1, 1, 1, -1)


def _gather_x(x: torch.Tensor, index: torch.Tensor) -> torch.Tensor:
    """``x`` (B, 1, H, W) read at integer column ``index`` (same shape, float, clamped to the image)."""
    i = index.clamp(0, x.shape[-1] - 1).to(torch.int64).clamp(0, x.shape[-1] - 1)
    return torch.gather(x, 3, i)


def _running_max(v: torch.Tensor, reach: int, empty: float, towards_left: bool) -> torch.Tensor:
    """The max of ``v`` over [x - reach, x] (``towards_left``) or [x, x + reach] along x, ``empty`` beyond the image;
    ``reach + 1`` a power of two. By doubling (max with a copy shifted 1, 2, 4, ... px): log2(reach + 1) shifts, where
    a 128-wide max-pool cost OpenVINO 10 ms at 384x1248 against 0.8 ms."""
    if reach + 1 & reach:
        raise ValueError(f"reach + 1 must be a power of two, got reach {reach}")
    m, s = v, 1
    while s <= reach:
        shifted = F.pad(m, (s, 0), value=empty)[..., :-s] if towards_left else F.pad(m, (0, s), value=empty)[..., s:]
        m, s = torch.maximum(m, shifted), 2 * s
    return m


def contradicted(disparity: torch.Tensor, right_disparity: torch.Tensor, right_valid: torch.Tensor,
                 tau: float = MAX_DIFFERENCE_PX) -> torch.Tensor:
    """(B, 1, H, W) bool: ``|D_R(x - round(d)) - d| > tau`` where that right pixel is in the image and valid."""
    xr = _columns(disparity) - torch.round(disparity)
    inside = (xr >= 0) & (xr <= _columns(disparity)[..., -1:])
    dr = _gather_x(right_disparity, xr)
    vr = _gather_x(right_valid, xr) > 0.5
    return inside & vr & ((dr - disparity).abs() > tau)


def refill(disparity: torch.Tensor, right_disparity: torch.Tensor, right_valid: torch.Tensor,
           tau: float = MAX_DIFFERENCE_PX, reach: int = REACH) -> tuple[torch.Tensor, torch.Tensor]:
    """(refilled disparity, refilled mask as float 0/1), each (B, 1, H, W); fp32."""
    d = disparity.float()
    bad = contradicted(d, right_disparity.float(), right_valid.float(), tau)
    # Broadcast arithmetic, not expand_as / full_like: their runtime shapes leave ONNX's shape inference without the
    # channel count, which the engine checks.
    # No Python number from the image's size either: the exporter would freeze the traced example's.
    cols = _columns(d) + 0.0 * d
    keep = 1.0 - bad.float()
    # nearest passing column at or left of x within reach (-1: none), and at or right of x (NONE: none)
    left_i = _running_max(keep * (cols + 1.0) - 1.0, reach, -1.0, towards_left=True)
    right_i = -_running_max(keep * (NONE - cols) - NONE, reach, -NONE, towards_left=False)
    has_l, has_r = left_i >= 0, right_i < NONE
    d_l, d_r = _gather_x(d, left_i), _gather_x(d, right_i)
    fill = torch.where(has_l & has_r, torch.minimum(d_l, d_r), torch.where(has_l, d_l, torch.where(has_r, d_r, d)))
    done = (bad & (has_l | has_r)).float()
    return d + done * (fill - d), done
