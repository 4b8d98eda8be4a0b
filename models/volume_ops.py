"""Probability-volume operations: upsampling, softmax, soft-argmin and entropy (OFFICIAL_ARCH §4.5-4.7).

Softmax is never materialised as its own op: with e = exp(x - max) and Z = sum(e),
d_hat = sum(d e) / Z and M = sum(P log P) = sum(e x) / Z - max - log Z. This is mathematically the
authors' softmax + soft-argmin + entropy (they clamp P >= 1e-9 inside the log, which changes M by
less than 2e-6 nats), and it avoids onnxruntime's slow Softmax over a non-last axis.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

from dsm_infer.contract import FEATURE_STRIDE


def upsample_score(score: torch.Tensor) -> torch.Tensor:
    """(B, D/4, H/4, W/4) -> (B, D, H, W): trilinear x4 in disparity, height and width, align_corners=False.

    Written separably (trilinear interpolation is linear along each axis in turn): linear along disparity
    (:func:`upsample_disparity_axis`, a matrix product), then bilinear in height and width. The values are
    ``F.interpolate(..., mode="trilinear")``'s up to float rounding (3e-5 on unit-range scores). Why: OpenVINO's
    CPU plugin compiles a 5-D trilinear ``Interpolate`` with per-output-element tables, ~12.4 kB per output
    image pixel at 192 levels held for as long as the compiled shape lives (measured at 128x288 and 192x384:
    dsm-light's matchability graph held 434 / 867 MB after compiling), against ~0.1-0.4 kB for this form.
    """
    up = upsample_disparity_axis(score)
    return F.interpolate(up, scale_factor=float(FEATURE_STRIDE), mode="bilinear", align_corners=False)


def disparity_upsampling_matrix(levels: int, dtype=torch.float32, device=None) -> torch.Tensor:
    """(FEATURE_STRIDE * levels, levels) matrix U of linear x4 interpolation (align_corners=False, edges
    clamped): column j is the upsampled unit vector e_j, as ``F.interpolate`` computes it."""
    eye = torch.eye(levels, dtype=dtype, device=device).unsqueeze(0)
    return F.interpolate(eye, scale_factor=float(FEATURE_STRIDE), mode="linear", align_corners=False)[0].T


def upsample_disparity_axis(score: torch.Tensor) -> torch.Tensor:
    """(B, D/4, h, w) -> (B, D, h, w): linear x4 along disparity only, align_corners=False.

    Written as one matrix product with the constant interpolation matrix: onnxruntime runs it as a GEMM,
    ~10x faster than its Resize along a non-last axis (same values up to float rounding)."""
    b, levels, h, w = score.shape
    u = disparity_upsampling_matrix(levels, score.dtype, score.device)
    return torch.matmul(u, score.reshape(b, levels, h * w)).reshape(b, u.shape[0], h, w)


def upsample_map(x: torch.Tensor) -> torch.Tensor:
    """(B, 1, H/4, W/4) -> (B, 1, H, W), bilinear, align_corners=False (values unchanged: disparities are
    already in full-resolution pixels)."""
    return F.interpolate(x, scale_factor=float(FEATURE_STRIDE), mode="bilinear", align_corners=False)


def lowpass_hw(x: torch.Tensor) -> torch.Tensor:
    """(B, C, H, W) -> same shape: the [1, 2, 1] / 4 filter along H and then W, borders replicated.

    Its response is zero at the period-2 frequency, so the pattern that the stride-2 regulariser's per-child
    filters leave at 1/4 (an 8-px grid at full resolution: ``reg_upsample`` 'smooth' applies it to the coarse
    score, ``matchability_lowpass`` to the matchability map) goes; every other frequency f (cycles per 1/4
    sample) is attenuated by cos^2(pi f).
    """
    p = F.pad(x, (1, 1, 1, 1), mode="replicate")  # slices relative to the ends: the graph keeps dynamic H, W
    p = (p[..., :-2, :] + 2 * p[..., 1:-1, :] + p[..., 2:, :]) * 0.25
    return (p[..., :-2] + 2 * p[..., 1:-1] + p[..., 2:]) * 0.25


def softargmin_and_matchability(score: torch.Tensor, window: int = 0) -> tuple[torch.Tensor, torch.Tensor]:
    """Soft-argmin disparity and matchability from a full-resolution score volume.

    Args:
        score: (B, D, H, W) scores over candidates d = 0 .. D-1 (softmax of +score, no negation).
        window: 0: the disparity is the mean over all D candidates (the paper). k > 0: the mean over the
            candidates within k of the most likely one (renormalised), so a two-mode distribution at a
            depth edge gives its stronger mode instead of a value between foreground and background.
            Matchability is always the entropy of the whole distribution.

    Returns:
        disparity (B, 1, H, W) in px and matchability M = sum P log P (B, 1, H, W), in [-log D, 0].
    """
    d = torch.arange(score.shape[1], dtype=score.dtype, device=score.device).view(1, -1, 1, 1)
    m = score.amax(dim=1, keepdim=True)
    shifted = score - m
    e = torch.exp(shifted)
    z = e.sum(dim=1, keepdim=True)
    if window > 0:
        peak = score.argmax(dim=1, keepdim=True).to(score.dtype)
        ew = torch.where((d - peak).abs() <= window, e, torch.zeros_like(e))
        disparity = (ew * d).sum(dim=1, keepdim=True) / ew.sum(dim=1, keepdim=True)
    else:
        disparity = (e * d).sum(dim=1, keepdim=True) / z
    matchability = (e * shifted).sum(dim=1, keepdim=True) / z - torch.log(z)
    return disparity, matchability
