"""Frozen configuration dataclasses of the DSM network and its losses.

The defaults are the authors' base ("unet") model as documented in shared/OFFICIAL_ARCH.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, asdict, fields
from typing import Any

from dsm_infer.contract import FEATURE_STRIDE, STRIDE


#: The values ``auto_min_scale`` may take: the engine's scale steps up to 1 (``dsm_infer.runtime.scaling``).
AUTO_MIN_SCALES = (0.5, 0.625, 0.75, 1.0)


@dataclass(frozen=True)
class UNetConfig:
    """The generic residual UNet (OFFICIAL_ARCH §2.3).

    Attributes:
        enc: residual blocks per bottom and encoder stage.
        dec: residual blocks per decoder stage.
        bottom: widths of the stages before the encoder (their outputs are not skips).
        filters: encoder stage widths; every encoder output is a skip, the last is the deepest.
        initial_scale: start of the naming counter (only used to reproduce the authors' stage names).
        prefix: stage-name prefix ('2d', '3d', 'refine'), only used for the authors' names.
    """

    enc: int
    dec: int
    bottom: tuple[int, ...]
    filters: tuple[int, ...]
    initial_scale: int
    prefix: str

    @property
    def num_downsamples(self) -> int:
        """Stride-2 stages: every stage but the very first."""
        return len(self.bottom) + len(self.filters) - 1


@dataclass(frozen=True)
class DSMConfig:
    """The whole network. Defaults reproduce the authors' base model layer for layer.

    Attributes:
        max_disparity: D; disparities [0, D-1] at full resolution, D/4 levels in the cost volume.
        volume: 'concat' (features of both views, the base model) or 'absdiff' (the lightweight model).
        feature_stem: width of the feature net's first conv.
        feature_unet: the 2D feature UNet; its output width is ``feature_unet.filters[0]``.
        feature_upscale: the 2D features are computed on the pair enlarged this many times (bicubic) and
            area-pooled back onto the 1/4 grid (1: as given, the paper). 2 gives the matching the features of an
            enlarged pair at the cost of the feature net alone (4x its work), the rest of the network at the
            pair's own scale (ours, an experiment: docs/experiments/stages.md, stage 23).
        feature_norm: normalisation of the feature net: 'batch' (the paper), 'instance' (per image and
            channel, as domain-normalised features; a tile then sees other statistics than the whole image)
            or 'pixel' (per pixel over channels; independent of batch, image and tiling).
        reg_stem: width of the 3D regulariser's first conv.
        reg_unet: the 3D UNet.
        reg_stride: 1 (the paper): the 3D UNet runs on the 1/4-resolution volume. 2 (a CPU choice): the
            stem halves the volume (1/8 in space, 8 px per level), the UNet runs from there, the head
            predicts the 1/4 score by sub-voxel shuffling (a 3x3x3 conv to 8 channels = the 2x2x2
            children of each coarse voxel), and a per-voxel branch on the 1/4 volume (two 1x1x1 convs)
            adds the fine matching cost. 8x less 3D work at the same disparity range.
        reg_fine: hidden width of that per-voxel branch (only with ``reg_stride`` 2).
        reg_upsample: how the stride-2 regulariser reaches the 1/4 score. 'shuffle': the head predicts the
            2x2x2 children of each coarse voxel (each child position has its own filter, so the score and
            the matchability carry a period-2 pattern: an 8-px grid in space and stripes every 8 px of
            disparity). 'smooth': as 'shuffle', then a [1, 2, 1] / 4 low-pass along height and width of that
            coarse score (``volume_ops.lowpass_hw``), zero at the period-2 frequency: no 8-px grid in space
            (the stripes along disparity stay), the same weights as 'shuffle', so a shuffle checkpoint loads
            strictly. 'trilinear': the head predicts one coarse score, which is trilinearly upsampled x2
            together with the UNet's output features; the per-voxel branch sees those features beside the
            1/4 volume (translation-invariant: no period). A 'shuffle' checkpoint warm-starts it
            (``Regularizer.adapt_state``).
        uncert_width: width of the uncertainty head.
        refine: run the CSPN refinement (Table 2 ablation switch).
        refine_matchability: feed matchability to the refinement's kernel net (Table 2 switch).
        refine_stem: width of the kernel net's first (stride-2) conv.
        refine_unet: the kernel net's UNet.
        refine_iterations: CSPN propagation steps.
        select_windows: hypothesis selection after the CSPN (:mod:`models.hypotheses`, ours, not the paper's):
            odd window sizes whose local max and min of the disparity are candidates beside it, each checked
            against the right image at full resolution; the refine graph then also takes the right image.
            Empty: off.
        select_width: channels of the selection's CNN.
        fine_width: the fine stage after the CSPN (:mod:`models.fine`, ours, not the paper's): local re-matching
            at 1/2 resolution around the refined disparity, this many channels; the refine graph then also takes
            the right image. 0: off.
        fine_radius: the fine stage's offsets reach +-this many px (full resolution) around the disparity.
        fine_step: spacing of the fine stage's offsets, px (full resolution).
        rematch_width: the re-match stage after the fine stage (:mod:`models.rematch`, ours): a learned read-out
            of a fixed full-resolution ZNCC cost around the disparity, this many CNN channels; the refine graph
            then also takes the right image. 0: off.
        rematch_radius, rematch_step: its offsets (px, full resolution): -radius .. radius in steps.
        rematch_window: its ZNCC window side (odd, px).
        fusion_width: the fusion stage between the CSPN and the re-match stage (:mod:`models.fusion`, ours): a
            per-pixel choice between the network's disparity and SGBM's (holes filled), this many CNN channels; the
            refine graph then also takes the right image and SGBM's two maps (``contract.SGBM``). 0: off.
        fusion_zncc: the fusion stage also reads each candidate's 7x7 grey ZNCC (stage 26b).
        confidence_width: the confidence stage after the re-match stage (:mod:`models.confidence`, ours): the
            probability that the refined disparity is within 2 px, from the fusion's evidence, this many CNN
            channels; the refine graph then also outputs ``contract.CONFIDENCE``. Needs the fusion stage. 0: off.
        confidence_occlusion: the confidence stage also reads the occlusion margin of the refined disparity
            (:func:`models.confidence.occlusion_margin`; stage 27b).
        enlarged_stages: the refine graph of enlarged runs (``contract.REFINE_ENLARGED``) has a fusion and a confidence
            stage of its own (the same shapes), so the scale-1 ones can be fit for the input's own scale while enlarged
            runs keep theirs (the default's since stage 37h: a scale-1 confidence fit with a ranking term). Needs
            both stages.
        occlusion_refill: after the re-match stage, the disparity is checked against SGBM's right-view disparity
            and the pixels it contradicts are refilled (:mod:`models.occlusion`, stage 30b); the refine graph then
            also takes ``contract.SGBM_RIGHT`` and ``SGBM_RIGHT_VALID``. Needs the fusion stage.
        upsample: where the x4 upsampling happens. 'volume' (the paper): trilinear on the score volume,
            then softmax / soft-argmin / entropy on the full-resolution D x H x W volume. 'maps': linear x4
            along disparity only, the volume ops at 1/4, then bilinear x4 of disparity and matchability;
            16x less volume work (a CPU choice, measured in the README). 'convex': as 'maps', but the x4 of
            disparity and matchability is a learned convex combination of 3x3 coarse neighbours with weights
            from the left image and the score (:mod:`models.upsample`); the matchability graph then also
            takes the left image.
        upsample_width: width of the convex upsampler's guide convolutions (only with 'convex').
        matchability_lowpass: low-pass the 1/4 matchability map by [1, 2, 1] / 4 along height and width
            (``volume_ops.lowpass_hw``) before its x4 upsampling (not with ``upsample`` 'volume', where it is
            made at full resolution): removes the 8-px grid the shuffle head leaves in it, and only from
            matchability (the uncertainty and the refinement then read the low-passed map; the initial
            disparity is untouched). No weights change (``dsm export --matchability-lowpass``).
        subbin_table: the sub-bin (pixel-locking) correction of the soft-argmin disparity, K values of a
            periodic function of the disparity's phase between the coarse levels (:mod:`models.subbin`), fitted
            per model on training-distribution pairs (``python -m models.subbin_fit``); applied where the
            disparity is made, before its upsampling and the refinement. Empty: off. No weights change.
        auto_min_scale: the finest input scale the engine's ``--scale auto`` may pick for this model (input px per
            network px: 0.5 = enlarged 2x, which a 1/4-resolution volume needs for sub-pixel precision; 1 = never
            enlarged, for a model whose fine stage gives that precision itself). Recorded in the graphs'
            metadata (``contract.META_AUTO_MIN_SCALE``); no weights change (``dsm export --auto-min-scale``).
        softargmin_window: 0: soft-argmin over all D candidates (the paper). k > 0: over the candidates
            within k px of the most likely one (``volume_ops.softargmin_and_matchability``); no weights
            change, so a checkpoint can be exported either way (``dsm export --softargmin-window``).
    """

    max_disparity: int = 192
    volume: str = "concat"
    feature_stem: int = 16
    feature_unet: UNetConfig = UNetConfig(4, 2, (16, 32), (32, 32, 64, 128), 1, "2d")
    feature_norm: str = "batch"
    feature_upscale: int = 1
    reg_stem: int = 32
    reg_unet: UNetConfig = UNetConfig(3, 1, (), (32, 32, 64, 128), 4, "3d")
    reg_stride: int = 1
    reg_fine: int = 8
    reg_upsample: str = "shuffle"
    uncert_width: int = 32
    refine: bool = True
    refine_matchability: bool = True
    refine_stem: int = 32
    refine_unet: UNetConfig = UNetConfig(3, 2, (), (32, 64), 2, "refine")
    refine_iterations: int = 24
    select_windows: tuple[int, ...] = ()
    select_width: int = 16
    fine_width: int = 0
    fine_radius: float = 4.0
    fine_step: float = 1.0
    rematch_width: int = 0
    rematch_radius: float = 3.0
    rematch_step: float = 0.5
    rematch_window: int = 7
    fusion_width: int = 0
    fusion_zncc: bool = False
    confidence_width: int = 0
    confidence_occlusion: bool = False
    enlarged_stages: bool = False
    occlusion_refill: bool = False
    upsample: str = "volume"
    upsample_width: int = 32
    softargmin_window: int = 0
    auto_min_scale: float = 0.5
    matchability_lowpass: bool = False
    subbin_table: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        if self.matchability_lowpass and self.upsample == "volume":
            raise ValueError("matchability_lowpass needs upsample 'maps' or 'convex' (a 1/4 matchability map)")
        if self.upsample not in ("volume", "maps", "convex"):
            raise ValueError(f"upsample must be 'volume', 'maps' or 'convex', got {self.upsample!r}")
        if self.refine_iterations < 1:
            raise ValueError(f"refine_iterations must be >= 1, got {self.refine_iterations}")
        if any(w < 3 or w % 2 == 0 for w in self.select_windows):
            raise ValueError(f"select_windows must be odd sizes >= 3, got {self.select_windows!r}")
        if self.fine_width < 0 or (self.fine_width and not 0 < self.fine_step <= self.fine_radius):
            raise ValueError(f"fine stage: width >= 0 and 0 < step <= radius, got width {self.fine_width}, "
                             f"radius {self.fine_radius}, step {self.fine_step}")
        if self.rematch_width and (self.rematch_width < 4 or not 0 < self.rematch_step <= self.rematch_radius
                                   or self.rematch_window < 3 or self.rematch_window % 2 == 0):
            raise ValueError(f"rematch stage: width 0 or >= 4, 0 < step <= radius and an odd window >= 3, got width "
                             f"{self.rematch_width}, radius {self.rematch_radius}, step {self.rematch_step}, "
                             f"window {self.rematch_window}")
        if self.fusion_width and self.fusion_width < 4:
            raise ValueError(f"fusion stage: width 0 or >= 4, got {self.fusion_width}")
        if self.fusion_zncc and not self.fusion_width:
            raise ValueError("fusion_zncc needs the fusion stage (fusion_width >= 4)")
        if self.confidence_width and (self.confidence_width < 4 or not self.fusion_width):
            raise ValueError(f"confidence stage: width 0 or >= 4, and the fusion stage (fusion_width >= 4), got "
                             f"width {self.confidence_width}, fusion_width {self.fusion_width}")
        if self.confidence_occlusion and not self.confidence_width:
            raise ValueError("confidence_occlusion needs the confidence stage (confidence_width >= 4)")
        if self.enlarged_stages and not self.confidence_width:
            raise ValueError("enlarged_stages needs the fusion and confidence stages (confidence_width >= 4)")
        if self.occlusion_refill and not self.fusion_width:
            raise ValueError("occlusion_refill needs the fusion stage (fusion_width >= 4)")
        if self.auto_min_scale not in AUTO_MIN_SCALES:
            raise ValueError(f"auto_min_scale must be one of {AUTO_MIN_SCALES}, got {self.auto_min_scale}")
        if self.softargmin_window < 0:
            raise ValueError(f"softargmin_window must be >= 0, got {self.softargmin_window}")
        if self.subbin_table and (len(self.subbin_table) < 4
                                  or not all(math.isfinite(v) and abs(v) < FEATURE_STRIDE for v in self.subbin_table)):
            raise ValueError(f"subbin_table must be empty or at least 4 finite values within +-{FEATURE_STRIDE} px, "
                             f"got {self.subbin_table!r}")
        if self.feature_upscale not in (1, 2):
            raise ValueError(f"feature_upscale must be 1 or 2, got {self.feature_upscale}")
        if self.feature_norm not in ("batch", "instance", "pixel"):
            raise ValueError(f"feature_norm must be 'batch', 'instance' or 'pixel', got {self.feature_norm!r}")
        if self.volume not in ("concat", "absdiff"):
            raise ValueError(f"volume must be 'concat' or 'absdiff', got {self.volume!r}")
        if 2 ** self.feature_unet.num_downsamples != STRIDE:
            raise ValueError(f"the feature UNet must downsample to 1/{STRIDE}")
        if 2 ** len(self.feature_unet.bottom) != FEATURE_STRIDE:
            raise ValueError(f"the feature UNet must output at 1/{FEATURE_STRIDE}")
        if self.reg_upsample not in ("shuffle", "smooth", "trilinear"):
            raise ValueError(f"reg_upsample must be 'shuffle', 'smooth' or 'trilinear', got {self.reg_upsample!r}")
        if self.reg_stride not in (1, 2):
            raise ValueError(f"reg_stride must be 1 or 2, got {self.reg_stride}")
        levels = self.max_disparity // FEATURE_STRIDE
        reg_div = self.reg_stride * 2 ** self.reg_unet.num_downsamples
        if FEATURE_STRIDE * reg_div > STRIDE:
            raise ValueError(f"the 3D UNet must not downsample below 1/{STRIDE}")
        if self.max_disparity % FEATURE_STRIDE or levels % reg_div:
            raise ValueError(f"max_disparity must be a multiple of {FEATURE_STRIDE * reg_div} "
                             f"for this 3D UNet, got {self.max_disparity}")

    @property
    def feature_dim(self) -> int:
        return self.feature_unet.filters[0]

    @property
    def volume_channels(self) -> int:
        return 2 * self.feature_dim if self.volume == "concat" else self.feature_dim

    @property
    def volume_levels(self) -> int:
        return self.max_disparity // FEATURE_STRIDE

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "DSMConfig":
        kw = dict(d)
        for f in fields(cls):
            if f.name.endswith("_unet") and isinstance(kw.get(f.name), dict):
                u = dict(kw[f.name])
                u["bottom"], u["filters"] = tuple(u["bottom"]), tuple(u["filters"])
                kw[f.name] = UNetConfig(**u)
        for name in ("subbin_table", "select_windows"):
            if isinstance(kw.get(name), list):
                kw[name] = tuple(kw[name])
        return cls(**kw)


@dataclass(frozen=True)
class LossConfig:
    """L = w_i * L1(initial) + w_j * L_joint + w_r * L1(refined) (paper Eq. 4, each weight 1).

    A weight of 0 switches a term off (Table 2 ablation rows: initial loss, matchability loss).
    L_joint is the Laplacian negative log-likelihood |d - d_gt| * exp(-s) + s with s = log b
    (the paper's Eq. 3 drops the minus sign in the exponent).
    """

    initial: float = 1.0
    joint: float = 1.0
    refined: float = 1.0
    #: Extra weight of the refined L1 on left-only pixels (valid, not seen by the right camera), given the
    #: occlusion mask; 0: off.
    occluded: float = 0.0
    #: Weight of the matchability ranking loss (:func:`models.losses.ranking_loss`); 0: off.
    rank: float = 0.0
    #: A pixel is unmatchable for the ranking loss when its refined error exceeds this (px), or it is left-only.
    rank_threshold: float = 2.0
    #: Temperature of the ranking loss's logistic, in nats of matchability.
    rank_temperature: float = 0.5
    #: Weight of the confidence stage's cross-entropy (:meth:`models.confidence.ConfidenceStage.loss`), where the
    #: network has the stage; its inputs are detached, so it trains the stage alone.
    confidence: float = 1.0
