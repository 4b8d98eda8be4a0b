"""What a :class:`~models.train_config.TrainConfig` trains and validates on: a real dataset, or procedural
pairs mixed with photo-based ones, the right view augmented; fixed procedural and photo validation sets."""

from __future__ import annotations

import torch
from torch.utils.data import Dataset

from dsm_data.procedural import ProceduralConfig

from .dataset import (MixedTrainSet, PhotoTrainSet, ProceduralTrainSet, RealTrainSet, photo_thin_val_batch,
                      photo_val_batch, procedural_val_batch)
from .train_config import TrainConfig
from .variants import get_config

#: The model's top disparity level is left out of photo-based pairs (their largest disparity stays below).
_PHOTO_RANGE_MARGIN = 1.0


def procedural_config(cfg: TrainConfig, hw: tuple[int, int] | None = None) -> ProceduralConfig:
    """Generator settings of a run: pairs of exactly the crop size (or ``hw``), disparities within the
    model's range."""
    h, w = hw or cfg.crop_hw
    return ProceduralConfig(height=h, width=w, max_disparity=float(get_config(cfg.variant).max_disparity))


def make_train_set(cfg: TrainConfig) -> Dataset:
    """The training stream: a real dataset when ``data_root`` is set, else procedural pairs mixed with
    photo-based ones (``photo_fraction``), the right view augmented (``eraser_prob``, ``jitter_prob``)."""
    if cfg.data_root:
        return RealTrainSet(cfg.data_root, cfg.data_kind, cfg.crop_hw, seed=cfg.seed)
    procedural = ProceduralTrainSet(cfg.procedural_length, cfg.crop_hw, seed_offset=cfg.seed_offset,
                                    procedural_cfg=procedural_config(cfg))
    if cfg.photo_fraction == 0.0 and cfg.eraser_prob == 0.0 and cfg.jitter_prob == 0.0:
        return procedural
    from dsm_data.augment import AugmentConfig  # noqa: PLC0415
    from dsm_data.photo.generator import PhotoPairConfig  # noqa: PLC0415
    from dsm_data.photo.scene import SceneConfig  # noqa: PLC0415
    from dsm_data.photo.thin import ThinConfig  # noqa: PLC0415
    from dsm_data.stereo_augment import RightViewAugmentConfig  # noqa: PLC0415

    sources, weights = [procedural], [1.0 - cfg.photo_fraction]
    if cfg.photo_fraction > 0:
        top = min(cfg.photo_max_disparity, float(get_config(cfg.variant).max_disparity) - _PHOTO_RANGE_MARGIN)
        scene = SceneConfig(max_disparity=(min(SceneConfig.max_disparity[0], top), top))
        photo_cfg = PhotoPairConfig(scene=scene, enlarge_prob=cfg.photo_enlarge_prob,
                                    thin=ThinConfig(prob=cfg.photo_thin_prob), supersample=cfg.photo_supersample,
                                    augment=AugmentConfig(noise_sigma=(0.0, cfg.photo_noise_max)))
        sources.append(PhotoTrainSet(cfg.photo_length, cfg.crop_hw, seed_offset=cfg.seed_offset,
                                     photo_cfg=photo_cfg, cache=cfg.photo_cache))
        weights.append(cfg.photo_fraction)
    right_aug = RightViewAugmentConfig(eraser_prob=cfg.eraser_prob, jitter_prob=cfg.jitter_prob,
                                       jitter_max=cfg.jitter_max)
    return MixedTrainSet(sources, weights, seed=cfg.seed, right_aug=right_aug)


def procedural_validation(cfg: TrainConfig) -> list[dict[str, torch.Tensor]] | None:
    """The fixed procedural validation batches (seeds 1_000_000 + i) at ``val_hw``, None when ``val_pairs``
    is 0."""
    if cfg.val_pairs <= 0:
        return None
    return procedural_val_batch(cfg.val_pairs, cfg.val_hw, procedural_config(cfg, cfg.val_hw))


def photo_validation(cfg: TrainConfig) -> list[dict[str, torch.Tensor]]:
    """The fixed photo-based validation batches (held-out photographs), empty when ``photo_val_pairs`` is 0."""
    return photo_val_batch(cfg.photo_val_pairs, cfg.crop_hw, cfg.photo_cache) if cfg.photo_val_pairs else []


def thin_validation(cfg: TrainConfig) -> list[dict[str, torch.Tensor]]:
    """Photo-based validation batches with thin structures in every pair (the same seeds and held-out
    photographs as :func:`photo_validation`), empty when ``photo_thin_val_pairs`` is 0."""
    n = cfg.photo_thin_val_pairs
    return photo_thin_val_batch(n, cfg.crop_hw, cfg.photo_cache) if n else []
