"""Torch training datasets: procedural pairs and real stereo datasets, randomly cropped.

Both datasets are indexed by a *stream position* ``p`` (0, 1, 2, ... over the whole run, across epochs),
not by a file index, and everything random about item ``p`` (which pair, which crop window) is derived
from ``p`` alone. Items are therefore identical in any DataLoader worker and after a resume, with no
global random state involved. ``len(dataset)`` is the size of one epoch.

The only augmentation is a random crop with the same window for left, right and disparity, as in the
authors' training code (OFFICIAL_ARCH §8).
"""

from __future__ import annotations

import dataclasses
import logging
from typing import Any, Callable

import numpy as np
import torch
from torch.utils.data import Dataset

from dsm_infer.contract import STRIDE
from dsm_data.procedural import VAL_SEED_OFFSET, ProceduralConfig, generate_pair
from dsm_data.sample import StereoSample
from dsm_data.stereo_augment import OFF as RIGHT_AUG_OFF
from dsm_data.stereo_augment import RightViewAugmentConfig, augment_right

logger = logging.getLogger(__name__)


def check_crop(crop_hw: tuple[int, int]) -> tuple[int, int]:
    """Validate a training crop size: positive multiples of ``STRIDE``.

    Raises:
        ValueError: a side is not a positive multiple of ``STRIDE``.
    """
    h, w = (int(v) for v in crop_hw)
    if h <= 0 or w <= 0 or h % STRIDE or w % STRIDE:
        raise ValueError(f"crop {h}x{w} must be positive multiples of {STRIDE}")
    return h, w


def crop_window(hw: tuple[int, int], crop_hw: tuple[int, int], rng: np.random.Generator | None
                ) -> tuple[int, int]:
    """Top-left corner of a crop: uniform at random, or centred when ``rng`` is None.

    Raises:
        ValueError: the image is smaller than the crop.
    """
    (h, w), (ch, cw) = hw, crop_hw
    if h < ch or w < cw:
        raise ValueError(f"image {h}x{w} is smaller than the crop {ch}x{cw}")
    if rng is None:
        return (h - ch) // 2, (w - cw) // 2
    return int(rng.integers(0, h - ch + 1)), int(rng.integers(0, w - cw + 1))


def sample_to_tensors(sample: StereoSample, crop_hw: tuple[int, int],
                      rng: np.random.Generator | None, keep_noc: bool = False) -> dict[str, torch.Tensor]:
    """Crop a sample (same window for every map) and convert it to training tensors.

    Args:
        sample: a pair with ground truth (``disparity`` must be set).
        crop_hw: crop height and width, multiples of ``STRIDE``.
        rng: picks the window; None takes the centre window (validation).
        keep_noc: also return ``noc`` where the sample has one (scoring, and the mixed training stream for the
            occlusion-weighted loss).

    Returns:
        ``left``/``right`` (3, H, W) float32 BGR 0..255, ``disparity`` (1, H, W) float32 with 0 where
        not valid, ``valid`` (1, H, W) float32 0/1; with ``keep_noc``, ``noc`` (1, H, W) float32 0/1: valid
        and seen by the right camera too (not occluded, not left of the right view).

    Raises:
        ValueError: no ground truth, or the sample is smaller than the crop.
    """
    if sample.disparity is None:
        raise ValueError(f"sample {sample.name!r} has no ground-truth disparity")
    y, x = crop_window(sample.left.shape[:2], crop_hw, rng)
    win = (slice(y, y + crop_hw[0]), slice(x, x + crop_hw[1]))
    disp = np.asarray(sample.disparity[win], dtype=np.float32)
    valid = np.isfinite(disp) & (disp > 0)
    if sample.valid is not None:
        valid &= sample.valid[win].astype(bool)
    # 0 marks invalid pixels for the loss mask (KITTI convention), so no NaN/inf reaches the loss.
    disp = np.where(valid, disp, 0.0).astype(np.float32)

    def image(a: np.ndarray) -> torch.Tensor:
        return torch.from_numpy(np.ascontiguousarray(a[win].transpose(2, 0, 1), dtype=np.float32))

    out = {
        "left": image(sample.left),
        "right": image(sample.right),
        "disparity": torch.from_numpy(disp[None]),
        "valid": torch.from_numpy(valid[None].astype(np.float32)),
    }
    if keep_noc and sample.noc is not None:
        out["noc"] = torch.from_numpy((valid & sample.noc[win].astype(bool))[None].astype(np.float32))
    return out


def _item_rng(*key: int) -> np.random.Generator:
    return np.random.default_rng([int(k) for k in key])


class ProceduralTrainSet(Dataset):
    """Procedural stereo pairs: stream position ``p`` is the pair of seed ``seed_offset + p % length``.

    Args:
        length: distinct training pairs (one epoch); the seeds are ``seed_offset .. seed_offset+length-1``.
        crop_hw: crop height and width (multiples of ``STRIDE``); the generated pair must be at least
            this large (generating at the crop size wastes nothing). The window is drawn from the seed.
        seed_offset: first training seed.
        procedural_cfg: configuration of the generator.
        generate: the generator ``(seed, cfg) -> StereoSample`` (tests pass a stand-in).

    Raises:
        ValueError: the seed range reaches the validation seeds, or a bad crop.
    """

    def __init__(self, length: int, crop_hw: tuple[int, int], seed_offset: int = 0,
                 procedural_cfg: ProceduralConfig = ProceduralConfig(),
                 generate: Callable[[int, Any], StereoSample] = generate_pair):
        if length <= 0 or seed_offset < 0 or seed_offset + length > VAL_SEED_OFFSET:
            raise ValueError(f"training seeds {seed_offset}..{seed_offset + length - 1} must lie in "
                             f"[0, {VAL_SEED_OFFSET}): seeds from {VAL_SEED_OFFSET} on are the validation split")
        self.length, self.crop_hw, self.seed_offset = length, check_crop(crop_hw), seed_offset
        self.procedural_cfg, self._generate = procedural_cfg, generate

    def __len__(self) -> int:
        return self.length

    def seed_of(self, p: int) -> int:
        return self.seed_offset + p % self.length

    def sample(self, p: int) -> StereoSample:
        return self._generate(self.seed_of(p), self.procedural_cfg)

    def __getitem__(self, p: int) -> dict[str, torch.Tensor]:
        return sample_to_tensors(self.sample(p), self.crop_hw, _item_rng(self.seed_of(p), 1))


class PhotoTrainSet(Dataset):
    """Pairs made from single photographs (``dsm_data.photo``): position ``p`` is the pair of seed
    ``seed_offset + p % length``, generated at exactly the crop size.

    Args:
        length: distinct training pairs (one epoch).
        crop_hw: crop height and width (multiples of ``STRIDE``).
        seed_offset: first training seed.
        photo_cfg: generator configuration (its height/width are replaced by the crop).
        cache: photograph cache folder (None: ``$DSM_PHOTO_CACHE`` or ``~/.cache/dsm/photos``).
        split: ``"train"`` or ``"val"`` photographs.

    Raises:
        PhotoLibraryError: the photographs are not in the cache (never a silent fallback).
        ValueError: the seed range reaches the validation seeds, or a bad crop.
    """

    def __init__(self, length: int, crop_hw: tuple[int, int], seed_offset: int = 0,
                 photo_cfg: Any = None, cache: str | None = None, split: str = "train"):
        from dsm_data.photo.generator import PhotoPairConfig  # noqa: PLC0415
        from dsm_data.photo.library import PhotoLibrary  # noqa: PLC0415

        if split == "train" and (length <= 0 or seed_offset < 0 or seed_offset + length > VAL_SEED_OFFSET):
            raise ValueError(f"training seeds {seed_offset}..{seed_offset + length - 1} must lie in "
                             f"[0, {VAL_SEED_OFFSET})")
        self.length, self.crop_hw, self.seed_offset = length, check_crop(crop_hw), seed_offset
        cfg = photo_cfg if photo_cfg is not None else PhotoPairConfig()
        self.photo_cfg = dataclasses.replace(cfg, height=self.crop_hw[0], width=self.crop_hw[1])
        self.library = PhotoLibrary(cache, split)

    def __len__(self) -> int:
        return self.length

    def sample(self, p: int) -> StereoSample:
        from dsm_data.photo.generator import generate_photo_pair  # noqa: PLC0415

        return generate_photo_pair(self.seed_offset + p % self.length, self.photo_cfg, self.library)

    def __getitem__(self, p: int) -> dict[str, torch.Tensor]:
        return sample_to_tensors(self.sample(p), self.crop_hw, None)


class MixedTrainSet(Dataset):
    """A stream drawing each position from one of several sources, then augmenting the right view.

    Position ``p`` picks source ``k`` with probability ``weights[k]`` from ``(seed, p)`` and takes that
    source's sample at ``p``; the right-view augmentation (eraser, vertical jitter) is drawn from
    ``(seed, p)`` too, so the stream is identical in every worker and after a resume.

    Args:
        sources: datasets with ``sample(p) -> StereoSample`` and ``crop_hw``.
        weights: relative share of each source.
        seed: seed of the choice and of the augmentation.
        right_aug: right-view augmentation.
    """

    def __init__(self, sources: list[Any], weights: list[float], seed: int = 0,
                 right_aug: RightViewAugmentConfig = RIGHT_AUG_OFF):
        if len(sources) != len(weights) or not sources or min(weights) < 0 or sum(weights) <= 0:
            raise ValueError("MixedTrainSet needs one non-negative weight per source, not all zero")
        self.sources, self.seed, self.right_aug = sources, seed, right_aug
        self.cum = np.cumsum(np.asarray(weights, np.float64) / float(sum(weights)))
        self.crop_hw = sources[0].crop_hw

    def __len__(self) -> int:
        return max(len(s) for s in self.sources)

    def source_of(self, p: int) -> int:
        return int(min(np.searchsorted(self.cum, _item_rng(self.seed, p, 7).uniform(), side="right"),
                       len(self.sources) - 1))

    def __getitem__(self, p: int) -> dict[str, torch.Tensor]:
        sample = self.sources[self.source_of(p)].sample(p)
        rng = _item_rng(self.seed, p, 8)
        if self.right_aug is not RIGHT_AUG_OFF:
            sample = dataclasses.replace(sample, right=augment_right(sample.right, rng, self.right_aug))
        # The occlusion mask travels with every mixed batch (both generators make it exactly): the loss uses it
        # where ``loss_occluded`` is set.
        return sample_to_tensors(sample, self.crop_hw, rng, keep_noc=True)


class RealTrainSet(Dataset):
    """A real stereo dataset (``dsm_data.readers.open_dataset``), shuffled per epoch, cropped.

    Stream position ``p`` is in epoch ``p // len``; each epoch visits every pair once in an order drawn
    from ``(seed, epoch)``, and the crop window is drawn from ``(seed, p)``.

    Args:
        root: dataset folder.
        kind: reader kind for ``open_dataset`` ("auto", "sceneflow", "kitti", ...).
        crop_hw: crop height and width, multiples of ``STRIDE``.
        seed: shuffling and cropping seed.
        dataset: an already opened sequence of StereoSample (tests); overrides ``root``/``kind``.

    Raises:
        ValueError: an empty dataset or a bad crop.
    """

    def __init__(self, root: Any, kind: str = "auto", crop_hw: tuple[int, int] = (256, 512), seed: int = 0,
                 dataset: Any = None):
        if dataset is None:
            from dsm_data.readers import open_dataset  # noqa: PLC0415
            dataset = open_dataset(root, kind=kind)
        if len(dataset) == 0:
            raise ValueError(f"dataset {root} has no samples")
        self.dataset, self.crop_hw, self.seed = dataset, check_crop(crop_hw), seed
        self._perm: tuple[int, np.ndarray] | None = None

    def __len__(self) -> int:
        return len(self.dataset)

    def index_of(self, p: int) -> int:
        epoch, pos = divmod(p, len(self.dataset))
        if self._perm is None or self._perm[0] != epoch:  # one permutation per epoch, cached per worker
            self._perm = (epoch, _item_rng(self.seed, epoch).permutation(len(self.dataset)))
        return int(self._perm[1][pos])

    def __getitem__(self, p: int) -> dict[str, torch.Tensor]:
        return sample_to_tensors(self.dataset[self.index_of(p)], self.crop_hw, _item_rng(self.seed, p, 2))


def procedural_val_batch(count: int, crop_hw: tuple[int, int],
                         procedural_cfg: ProceduralConfig = ProceduralConfig()) -> list[dict[str, torch.Tensor]]:
    """The fixed validation pairs (seeds ``VAL_SEED_OFFSET + i``), centre-cropped, each with a batch dim."""
    out = []
    for i in range(count):
        t = sample_to_tensors(generate_pair(VAL_SEED_OFFSET + i, procedural_cfg), crop_hw, None)
        out.append({k: v[None] for k, v in t.items()})
    return out


def photo_val_batch(count: int, crop_hw: tuple[int, int], cache: str | None = None, photo_cfg: Any = None
                    ) -> list[dict[str, torch.Tensor]]:
    """Fixed photo-based validation pairs: seeds ``VAL_SEED_OFFSET + i`` on the held-out photographs
    (``photo_cfg``: the generator's settings, default :class:`~dsm_data.photo.generator.PhotoPairConfig`),
    each with ``noc`` besides ``valid`` (the pixels the right camera sees too)."""
    val = PhotoTrainSet(count, crop_hw, seed_offset=VAL_SEED_OFFSET, photo_cfg=photo_cfg, cache=cache, split="val")
    out = []
    for i in range(count):
        t = sample_to_tensors(val.sample(i), val.crop_hw, None, keep_noc=True)
        out.append({k: v[None] for k, v in t.items()})
    return out


def photo_thin_val_batch(count: int, crop_hw: tuple[int, int], cache: str | None = None
                         ) -> list[dict[str, torch.Tensor]]:
    """:func:`photo_val_batch`'s seeds and photographs with thin see-through structures in every pair
    (``dsm_data/photo/thin.py``)."""
    from dsm_data.photo.generator import PhotoPairConfig  # noqa: PLC0415
    from dsm_data.photo.thin import ThinConfig  # noqa: PLC0415

    return photo_val_batch(count, crop_hw, cache, photo_cfg=PhotoPairConfig(thin=ThinConfig(prob=1.0)))


#: The photo generator's settings for sharp pairs: both views rendered on a 2x finer grid and shrunk by pixel
#: area, per-view sensor noise up to 2 grey levels (the default draws up to 4). The default photo set hides the
#: sub-pixel evidence real pairs carry: a weight-free ZNCC re-match hurts its bad-2 (31.7 -> 34.4 %) and helps
#: Motorcycle's (16.2 -> 13.1 %); noise is the largest cause, the softer right view another (stage 15 in
#: docs/experiments/stages.md). These settings are a middle step: the hand rule still loses bad-2 here.
SHARP_SUPERSAMPLE = 2
SHARP_NOISE_MAX = 2.0


def sharp_photo_config(**fields: Any) -> Any:
    """The photo generator's settings rendered sharp (``SHARP_SUPERSAMPLE``, ``SHARP_NOISE_MAX``), with ``fields``
    (e.g. the pair size) set too."""
    from dsm_data.augment import AugmentConfig  # noqa: PLC0415
    from dsm_data.photo.generator import PhotoPairConfig  # noqa: PLC0415

    return PhotoPairConfig(supersample=SHARP_SUPERSAMPLE, augment=AugmentConfig(noise_sigma=(0.0, SHARP_NOISE_MAX)),
                           **fields)


def photo_sharp_val_batch(count: int, crop_hw: tuple[int, int], cache: str | None = None
                          ) -> list[dict[str, torch.Tensor]]:
    """:func:`photo_val_batch`'s seeds and photographs rendered sharp (:func:`sharp_photo_config`)."""
    return photo_val_batch(count, crop_hw, cache, photo_cfg=sharp_photo_config())
