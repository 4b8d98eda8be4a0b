"""Named variants, configs only (timm-style names): torch-free, so ``cli.py`` lists them without torch.

The CLI, export and tests look variants up by name here; :mod:`models.registry` builds the networks.
"""

from __future__ import annotations

import dataclasses

from .config import DSMConfig, UNetConfig

#: The authors' base model ("unet"), layer for layer: their SceneFlow checkpoint loads into it.
dsm = DSMConfig()

#: The paper's lightweight model: absolute-difference volume, one block per 3D encoder stage,
#: 3D widths 16/32/64/128 (OFFICIAL_ARCH §9.1).
dsm_light = dataclasses.replace(
    dsm, volume="absdiff", reg_stem=16, reg_unet=UNetConfig(1, 1, (), (16, 32, 64, 128), 4, "3d"))

#: CPU-sized model for the shipped default: every DSM component (absdiff volume as the lightweight model,
#: 192 disparities, entropy matchability, uncertainty head, CSPN) with narrower layers, one block per
#: stage, and the volume ops at 1/4 resolution ('maps'), so it trains in CPU-hours and runs a KITTI-sized
#: pair in seconds on 2 cores.
dsm_small = DSMConfig(
    volume="absdiff", upsample="maps",
    feature_stem=8, feature_unet=UNetConfig(1, 1, (8, 16), (16, 32, 48, 64), 1, "2d"),
    reg_stem=8, reg_unet=UNetConfig(1, 1, (), (8, 16, 32, 48), 4, "3d"),
    uncert_width=16,
    refine_stem=16, refine_unet=UNetConfig(1, 1, (), (16, 32), 2, "refine"))

#: Faster CPU model: dsm-small's features and 2D parts; the 3D UNet runs from 1/8 (stride-2 stem,
#: widths 16/32/48), a sub-voxel head gives the 1/4 score and a per-voxel branch adds the fine cost
#: (``reg_stride`` 2): ~8x less 3D work than dsm-small, the part onnxruntime runs slowest.
dsm_fast = dataclasses.replace(
    dsm_small, reg_stem=16, reg_unet=UNetConfig(1, 1, (), (16, 32, 48), 4, "3d"), reg_stride=2)

#: Tiny model for tests: 64 disparities.
dsm_test = DSMConfig(
    max_disparity=64, volume="absdiff",
    feature_stem=4, feature_unet=UNetConfig(1, 1, (4, 8), (8, 8, 8, 8), 1, "2d"),
    reg_stem=4, reg_unet=UNetConfig(1, 1, (), (4, 4, 8, 8), 4, "3d"),
    uncert_width=4, refine_stem=4, refine_unet=UNetConfig(1, 1, (), (4, 8), 2, "refine"),
    refine_iterations=24)

VARIANTS: dict[str, DSMConfig] = {
    "dsm": dsm,
    "dsm-light": dsm_light,
    "dsm-small": dsm_small,
    "dsm-fast": dsm_fast,
    "dsm-test": dsm_test,
}

#: The variant the shipped default model uses.
DEFAULT_VARIANT = "dsm-fast"


def get_config(name: str, **overrides) -> DSMConfig:
    """Config of a named variant, with field overrides (e.g. ``refine=False`` for an ablation)."""
    if name not in VARIANTS:
        raise KeyError(f"unknown variant {name!r}; known: {', '.join(VARIANTS)}")
    return dataclasses.replace(VARIANTS[name], **overrides)


def variant_of(cfg: DSMConfig) -> str:
    """Name of the registered variant equal to ``cfg`` (ignoring the ablation switches: the refinement's,
    the feature normalisation, the regulariser's upsampling, convex for 'maps' upsampling, the
    soft-argmin window, the matchability low-pass and the sub-bin table, the input-scale hint, and the
    stages added after the CSPN: hypothesis selection, the fine, fusion, re-match and confidence stages and the
    occlusion refill), or
    'custom'."""
    plain = DSMConfig.__dataclass_fields__  # the defaults of the fields ignored here
    base = dataclasses.replace(cfg, refine=True, refine_matchability=True, feature_norm="batch",
                               reg_upsample="shuffle", softargmin_window=0, matchability_lowpass=False, subbin_table=(),
                               upsample="maps" if cfg.upsample == "convex" else cfg.upsample,
                               **{k: plain[k].default for k in (
                                   "auto_min_scale", "select_windows", "select_width", "fine_width", "fine_radius",
                                   "fine_step", "rematch_width", "rematch_radius", "rematch_step", "rematch_window",
                                   "fusion_width", "fusion_zncc", "confidence_width", "enlarged_stages",
                                   "confidence_occlusion", "occlusion_refill")})
    for name, v in VARIANTS.items():
        if v == base:
            return name
    return "custom"
