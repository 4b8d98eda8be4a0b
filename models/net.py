"""The DSM network (Zhang et al., "Learning Stereo Matchability in Disparity Regression Networks",
ICPR 2020): siamese features -> cost volume -> 3D UNet -> probability volume -> soft-argmin disparity,
entropy matchability -> uncertainty head, and matchability-aware CSPN refinement.

Implemented from the architecture facts in shared/OFFICIAL_ARCH.md; no code of the authors is used.
The forward is split into the three stages that become the three ONNX graphs (see dsm_infer.contract).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import nn

from dsm_infer import contract as C
from dsm_infer.contract import FEATURE_STRIDE, REFINED_CLAMP

from .config import DSMConfig
from .cost_volume import build_volume
from .features import FeatureNet
from .fine import FineStage
from .confidence import ConfidenceStage
from .fusion import FusionStage
from .normalize import Normalize
from .occlusion import refill as occlusion_refill
from .refine import Refinement
from .rematch import RematchStage
from .regularizer import Regularizer
from .hold_mean import hold_means
from .hypotheses import HypothesisSelect
from .subbin import correct as subbin_correct
from .uncertainty import UncertaintyNet
from .upsample import ConvexUpsampler
from .volume_ops import (lowpass_hw, softargmin_and_matchability, upsample_disparity_axis, upsample_map,
                         upsample_score)


def classical_maps(names: tuple[str, ...], left: torch.Tensor, right: torch.Tensor,
                   hint: torch.Tensor) -> tuple[torch.Tensor, ...]:
    """The classical maps ``names`` (``contract.SGBM``, ``SGBM_VALID``, ``SGBM_RIGHT``, ``SGBM_RIGHT_VALID``) for a
    batch of raw BGR pairs, from the engine's own function (:func:`dsm_infer.classical.feeds.batch_maps`), the
    search range from ``hint`` (px); no gradient, on ``hint``'s device."""
    from dsm_infer.classical.feeds import batch_maps

    with torch.no_grad():
        maps = batch_maps(names, *(t.detach().float().cpu().numpy() for t in (left, right, hint)))
    return tuple(torch.from_numpy(maps[n]).to(hint.device) for n in names)


@dataclass
class DSMOutput:
    """Each (B, 1, H, W): initial and refined disparity (px), log_scale s = log b, matchability M <= 0."""

    initial: torch.Tensor
    log_scale: torch.Tensor
    refined: torch.Tensor
    matchability: torch.Tensor
    #: Training only (``forward(..., hold_windows=...)``): the matchability again, through a path whose gradient
    #: cannot move the soft-argmin means (``models.hold_mean``, ``DSMNet._maps``); None otherwise.
    held_matchability: torch.Tensor | None = None
    #: With the confidence stage: the logit of "|refined - truth| <= 2 px" (``models.confidence``); None otherwise.
    confidence_logit: torch.Tensor | None = None


class DSMNet(nn.Module):
    def __init__(self, cfg: DSMConfig):
        super().__init__()
        self.cfg = cfg
        self.normalize = Normalize()
        self.features = FeatureNet(cfg)
        self.regularizer = Regularizer(cfg)
        self.uncertainty = UncertaintyNet(cfg)
        self.refinement = Refinement(cfg) if cfg.refine else None
        self.select = HypothesisSelect(cfg.select_windows, cfg.select_width) if cfg.select_windows else None
        self.fine = FineStage(cfg.fine_width, cfg.fine_radius, cfg.fine_step) if cfg.fine_width else None
        self.rematch = (RematchStage(cfg.rematch_width, cfg.rematch_radius, cfg.rematch_step, cfg.rematch_window)
                        if cfg.rematch_width else None)
        self.fusion = FusionStage(cfg.fusion_width, cfg.fusion_zncc) if cfg.fusion_width else None
        self.confidence = (ConfidenceStage(cfg.confidence_width, cfg.confidence_occlusion) if cfg.confidence_width
                           else None)
        # the fusion and confidence of enlarged runs' refine graph, where they differ from the scale-1 ones (stage 37h)
        self.fusion_enlarged = FusionStage(cfg.fusion_width, cfg.fusion_zncc) if cfg.enlarged_stages else None
        self.confidence_enlarged = (ConfidenceStage(cfg.confidence_width, cfg.confidence_occlusion)
                                    if cfg.enlarged_stages else None)
        self.upsampler = (ConvexUpsampler(cfg.max_disparity // FEATURE_STRIDE, cfg.upsample_width)
                          if cfg.upsample == "convex" else None)

    def adapt_state(self, state: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        """A state dict of a related config made to fit this one where a warm start is defined
        (:meth:`Regularizer.adapt_state`); used by ``load_weights(partial=True)``."""
        return self.regularizer.adapt_state(state, "regularizer.")

    def volume(self, left, right):
        """The cost volume (B, C, D/4, H/4, W/4) of a pair of raw BGR 0..255 images (B, 3, H, W)."""
        x = torch.cat([self.normalize(left), self.normalize(right)], dim=0)
        k = self.cfg.feature_upscale
        if k > 1:  # the features of the enlarged pair, pooled back onto the 1/4 grid
            x = F.interpolate(x, scale_factor=float(k), mode="bicubic", align_corners=False)
            f = F.avg_pool2d(self.features(x), k)
        else:
            f = self.features(x)
        fl, fr = f.chunk(2, dim=0)
        return build_volume(self.cfg.volume, fl, fr, self.cfg.volume_levels)

    def score(self, left, right):
        """Stage 1. Args: left, right (B, 3, H, W) raw BGR 0..255. Returns (B, D/4, H/4, W/4)."""
        return self.regularizer(self.volume(left, right))

    def soft_argmin(self, score):
        """Soft-argmin disparity and entropy matchability where they are made (1/4 resolution, full resolution
        for ``upsample`` 'volume'), fp32, before any sub-bin correction, low-pass or upsampling."""
        volume = upsample_score if self.cfg.upsample == "volume" else upsample_disparity_axis
        return softargmin_and_matchability(volume(score.float()), self.cfg.softargmin_window)

    def matchability(self, score, left=None):
        """Stage 2. Args: score; left (B, 3, H, W) raw BGR, needed only by ``upsample='convex'``.
        Returns (disparity, matchability, log_scale), each (B, 1, H, W)."""
        disparity, m, _ = self._maps(score, left)
        return disparity, m, self.uncertainty(-m)

    def _maps(self, score, left=None, hold_windows: tuple[int, ...] = ()):
        """Disparity and matchability at full resolution, and with ``hold_windows`` the matchability again (equal in
        value) whose gradient reaches ``score`` only off the directions that move the soft-argmin means of those
        windows (``models.hold_mean``), upsampled with the convex mask taken without a gradient, so that path cannot
        reshape the disparity's upsampling either (a loss on the matchability's order that must leave the disparity
        where it is); else None."""
        if self.upsampler is not None and left is None:
            raise ValueError("upsample='convex' needs the left image in the matchability stage")
        if hold_windows and self.cfg.upsample == "volume":
            raise ValueError("held matchability needs the 1/4-resolution soft-argmin (upsample != 'volume')")
        # fp32 even under bf16 autocast: an 8-bit mantissa cannot hold a soft-argmin over 192 bins
        # (0.5 px steps at d = 100) nor the small per-bin probabilities its gradient needs.
        with torch.autocast(device_type=score.device.type, enabled=False):
            score = score.float()
            disparity, m = self.soft_argmin(score)
            held = self.soft_argmin(hold_means(score, hold_windows))[1] if hold_windows else None
            if self.cfg.subbin_table:
                disparity = subbin_correct(disparity, self.cfg.subbin_table, self.cfg.max_disparity - 1)
            if self.cfg.upsample != "volume":
                if self.cfg.matchability_lowpass:
                    m, held = lowpass_hw(m), None if held is None else lowpass_hw(held)
                if self.upsampler is None:
                    disparity, m = upsample_map(disparity), upsample_map(m)
                    held = None if held is None else upsample_map(held)
                else:
                    mask = self.upsampler.mask(self.normalize(left.float()), score)
                    disparity, m = self.upsampler(disparity, mask), self.upsampler(m, mask)
                    held = None if held is None else self.upsampler(held, mask.detach())
        return disparity, m, held

    @property
    def refine_needs_right(self) -> bool:
        """The refine stage reads the right image (hypothesis selection, fine, fusion and re-match stages)."""
        return any(s is not None for s in (self.select, self.fine, self.fusion, self.rematch))

    @property
    def refine_needs_sgbm(self) -> bool:
        """The refine stage reads SGBM's two maps (the fusion stage)."""
        return self.fusion is not None

    @property
    def refine_needs_sgbm_right(self) -> bool:
        """The refine stage reads SGBM's right-view maps (the occlusion refill)."""
        return self.cfg.occlusion_refill

    def refine(self, left, disparity, matchability, right=None, sgbm=None, sgbm_valid=None, sgbm_right=None,
               sgbm_right_valid=None):
        """Stage 3: the CSPN, then the hypothesis selection, the fine, the fusion and the re-match stage where the
        config has them (which need ``right``, raw BGR like ``left``), then the occlusion refill. ``sgbm``,
        ``sgbm_valid``: the fusion stage's candidate (:mod:`dsm_infer.classical.candidate`); ``sgbm_right``,
        ``sgbm_right_valid``: the refill's right view (:mod:`dsm_infer.classical.occlusion`); SGBM's maps are computed
        here from ``disparity`` when not given, the right view's are not (no refill without them). Returns the refined
        disparity (B, 1, H, W); the input when all are off."""
        return self.refine_with_confidence(left, disparity, matchability, right, sgbm, sgbm_valid, sgbm_right,
                                           sgbm_right_valid)[0]

    def refine_with_confidence(self, left, disparity, matchability, right=None, sgbm=None, sgbm_valid=None,
                               sgbm_right=None, sgbm_right_valid=None, enlarged: bool = False):
        """:meth:`refine` and, with the confidence stage, its logit of "|refined - truth| <= 2 px" (B, 1, H, W),
        computed on the refilled disparity; (refined, None) without it. ``enlarged``: the refine stages of enlarged
        runs (``contract.REFINE_ENLARGED``): without the re-match stage (stage 36), and with the model's fusion and
        confidence stages for enlarged runs where it has them (``enlarged_stages``, stage 37h)."""
        if self.refine_needs_right and right is None:
            raise ValueError("select_windows and the fine, fusion and re-match stages need the right image in the "
                             "refine stage")
        out = disparity if self.refinement is None else \
            self.refinement(self.normalize(left), disparity, -matchability)
        if self.select is not None:
            out = self.select(self.normalize(left), self.normalize(right), out)
        if self.fine is not None:
            out = self.fine(self.normalize(left), self.normalize(right), out, matchability).clamp(*REFINED_CLAMP)
        own = enlarged and self.fusion_enlarged is not None
        fusion, confidence = (self.fusion_enlarged, self.confidence_enlarged) if own else (self.fusion, self.confidence)
        if fusion is not None:
            if sgbm is None or sgbm_valid is None:
                sgbm, sgbm_valid = classical_maps((C.SGBM, C.SGBM_VALID), left, right, disparity)
            network = out
            out, logit = fusion(self.normalize(left), out, sgbm, sgbm_valid, matchability,
                                self.normalize(right) if fusion.zncc else None, with_logit=True)
        if self.rematch is not None and not enlarged:
            out = self.rematch(self.normalize(left), self.normalize(right), out, matchability).clamp(*REFINED_CLAMP)
        if self.cfg.occlusion_refill and sgbm_right is not None and sgbm_right_valid is not None:
            # only where the right view's maps are given (the engine's --fill-occlusions; the export's parity
            # check): without them nothing is known, as the engine's zeros say, and nothing is refilled
            out, _ = occlusion_refill(out, sgbm_right, sgbm_right_valid)
        if confidence is None:
            return out, None
        # Its inputs detached: the confidence's loss trains the stage alone, never the disparity it describes.
        return out, confidence(self.normalize(left), self.normalize(right), *(t.detach() for t in (
            out, network, sgbm, sgbm_valid, logit, matchability)))

    def forward(self, left, right, hold_windows: tuple[int, ...] = ()) -> DSMOutput:
        """The whole network; with ``hold_windows`` also the held matchability (:meth:`_maps`; training)."""
        disparity, m, held = self._maps(self.score(left, right), left, hold_windows)
        s = self.uncertainty(-m)
        refined, confidence = self.refine_with_confidence(left, disparity, m, right)
        return DSMOutput(initial=disparity, log_scale=s, refined=refined, matchability=m, held_matchability=held,
                         confidence_logit=confidence)
