"""Confidence stage: how likely the hybrid's final disparity is within 2 px of the truth (ours, not the paper's).

Why (docs/experiments/stages.md, stage 27): since the fusion stage (:mod:`models.fusion`) takes SGBM's value at some
pixels, the paper's matchability (the entropy of the network's own cost volume) no longer describes the disparity
the model gives: it cannot know where SGBM was taken nor how much the two candidates agreed, and its ranking of
the errors fell behind the optimal one (Motorcycle bad-2 sparsification 3.9x -> 5.3x optimal at scale 1). The
evidence for the hybrid's value is local and cheap: whether the two candidates agree, how sure the fusion's choice
was, SGBM's own check, how well the final disparity matches (7x7 grey ZNCC) and how much it varies nearby.

A small full-resolution CNN (the fusion stage's shape: dilations 1, 2, 4, 8, 1) reads those maps with the
matchability and the grey image and gives a logit; trained with a binary cross-entropy towards "|error| <= 2 px"
on the valid pixels, every other weight frozen. The refine graph outputs ``sigmoid(logit)``: a probability in
[0, 1], higher = more confident (``dsm_infer.contract.CONFIDENCE``). The matchability keeps the paper's meaning.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from dsm_infer.contract import CONFIDENCE_TAU_PX

from .fine import MATCHABILITY_SCALE
from .fusion import DIFF_CLIP, DIFF_SCALE, DISPARITY_SCALE, ZNCC_WINDOW, dilated_body, zero_head
from .rematch import zncc_scores

#: The error bound the stage is trained to predict (px): bad-2, the headline on real photographs.
TAU_PX = CONFIDENCE_TAU_PX
#: The fusion logit enters clipped to +-LOGIT_CLIP and divided by LOGIT_SCALE.
LOGIT_CLIP = 8.0
LOGIT_SCALE = 4.0
#: Side of the window over which the final disparity's local range (max - min) is read (px).
RANGE_WINDOW = 5
#: The head's initial bias: sigmoid(2) = 0.88, about the share of right pixels.
INITIAL_BIAS = 2.0
INPUTS = 9
#: How far to the right (px) the occlusion cue looks for a nearer pixel that hides this one from the right camera.
OCCLUSION_REACH = 64


def occlusion_margin(d: torch.Tensor, reach: int = OCCLUSION_REACH) -> torch.Tensor:
    """(B, 1, H, W): ``max_{k=1..reach} (d(x + k) - k) - d(x)``, px. Where it is >= 0, a pixel up to ``reach`` px to
    the right lands on the same right-image column or beyond it with a larger disparity, so the right camera cannot
    see this one (the left-only pixels beside a foreground edge): the classical occlusion test on a disparity map.
    One max-pool of ``d(x') - x'`` over the ``reach`` columns right of x (columns past the image never count)."""
    w = d.shape[-1]
    x = torch.arange(w, dtype=d.dtype, device=d.device).view(1, 1, 1, w)
    g = F.pad(d - x, (0, reach + 1), value=-1e4)[..., 1:]  # g(x + 1) .. g(x + reach) under the window at x
    return F.max_pool2d(g, (1, reach), 1)[..., :w] + x - d


def fattening_margin(d: torch.Tensor, reach: int = OCCLUSION_REACH) -> torch.Tensor:
    """(B, 1, H, W): ``d(x) - min_{k=1..reach} (d(x - k) + k)``, px: the mirror of :func:`occlusion_margin`. Where it
    is >= 0, a pixel up to ``reach`` px to the left has a disparity lower by at least its distance, so the two cannot
    both be seen by the right camera: this pixel lies in the band right of a foreground edge, as wide as the jump,
    where a foreground fattened over the left-only background sits (stage 42). One min-pool of ``d(x') - x'`` over
    the ``reach`` columns left of x (columns before the image never count)."""
    w = d.shape[-1]
    x = torch.arange(w, dtype=d.dtype, device=d.device).view(1, 1, 1, w)
    h = d - x
    p = F.pad(-h, (reach, 0), value=-1e4)  # -h(x - reach) .. -h(x - 1) under the window at x
    return h + F.max_pool2d(p, (1, reach), 1)[..., :w]


def local_range(d: torch.Tensor, window: int = RANGE_WINDOW) -> torch.Tensor:
    """(B, 1, H, W): max - min of ``d`` over a ``window`` x ``window`` neighbourhood (edge pixels: the part inside).
    Separable (a row max, then a column max: the same values; OpenVINO runs the two 5-tap pools in under half the
    time of one 5x5 pool at full resolution)."""
    p = window // 2

    def box_max(x):
        return F.max_pool2d(F.max_pool2d(x, (1, window), 1, (0, p)), (window, 1), 1, (p, 0))

    return box_max(d) + box_max(-d)


class ConfidenceStage(nn.Module):
    """Args: width: the CNN's channels; occlusion: also read :func:`occlusion_margin` of the final disparity; band:
    also read its :func:`fattening_margin`."""

    def __init__(self, width: int = 12, occlusion: bool = False, band: bool = False):
        super().__init__()
        if width < 4:
            raise ValueError(f"confidence stage: width >= 4, got {width}")
        self.occlusion = occlusion
        self.band = band
        self.body = dilated_body(INPUTS + occlusion + band, width)
        self.head = zero_head(width, INITIAL_BIAS)

    def forward(self, left_norm, right_norm, final, network, sgbm, sgbm_valid, fusion_logit, matchability):
        """Args: see :meth:`inputs`. Returns the logit (B, 1, H, W) of "|final - truth| <= TAU_PX", in fp32."""
        x = self.inputs(left_norm, right_norm, final, network, sgbm, sgbm_valid, fusion_logit, matchability)
        with torch.autocast(device_type=final.device.type, enabled=False):
            return self.head(self.body(x))

    def inputs(self, left_norm, right_norm, final, network, sgbm, sgbm_valid, fusion_logit, matchability):
        """The CNN's input maps, concatenated (B, INPUTS [+ 1 with ``occlusion``, + 1 with ``band``], H, W), fp32.

        Args: left_norm, right_norm (B, 3, H, W) normalised images; final (B, 1, H, W) px, the disparity the model
        gives; network, sgbm (B, 1, H, W) px, the two candidates the fusion chose between; sgbm_valid (B, 1, H, W) 0/1;
        fusion_logit (B, 1, H, W), positive where SGBM's value was taken; matchability (B, 1, H, W) nats."""
        with torch.autocast(device_type=final.device.type, enabled=False):
            grey, rg = left_norm.float().mean(dim=1, keepdim=True), right_norm.float().mean(dim=1, keepdim=True)
            d = final.float()

            def diff(x):
                return (x.float() - d).clamp(-DIFF_CLIP, DIFF_CLIP) / DIFF_SCALE

            maps = [d / DISPARITY_SCALE, diff(network), diff(sgbm), sgbm_valid.float(),
                    fusion_logit.float().clamp(-LOGIT_CLIP, LOGIT_CLIP) / LOGIT_SCALE,
                    matchability.float() / MATCHABILITY_SCALE, grey,
                    zncc_scores(grey, rg, d, (0.0,), ZNCC_WINDOW),
                    local_range(d).clamp(max=DIFF_CLIP) / DIFF_SCALE]
            if self.occlusion:
                maps.append(occlusion_margin(d).clamp(-DIFF_CLIP, DIFF_CLIP) / DIFF_SCALE)
            if self.band:
                maps.append(fattening_margin(d).clamp(-DIFF_CLIP, DIFF_CLIP) / DIFF_SCALE)
            return torch.cat(maps, dim=1)

    @staticmethod
    def loss(logit: torch.Tensor, final: torch.Tensor, truth: torch.Tensor, valid: torch.Tensor,
             weight: torch.Tensor | None = None) -> torch.Tensor:
        """Binary cross-entropy towards ``|final - truth| <= TAU_PX`` over the ``valid`` pixels; with ``weight``
        (B, 1, H, W) their weighted mean."""
        if not valid.any():
            return logit.sum() * 0
        target = ((final - truth).abs() <= TAU_PX).float()
        if weight is None:
            return F.binary_cross_entropy_with_logits(logit[valid], target[valid])
        bce = F.binary_cross_entropy_with_logits(logit[valid], target[valid], reduction="none")
        return (bce * weight[valid]).sum() / weight[valid].sum()
