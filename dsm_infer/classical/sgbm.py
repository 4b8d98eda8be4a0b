"""OpenCV StereoSGBM, tuned the usual way: the classical matcher the benchmarks compare against, and the candidate
the default model's refine graph reads beside its own disparity (:mod:`.candidate`).

Settings: 192 disparities from 0, block 5, P1 = 8 * 3 * 5**2 = 600 and P2 = 32 * 3 * 5**2 = 2400 (the OpenCV
sample's rule for 3-channel input), uniqueness ratio 10, speckle filtering (window 100 px, range 2 px), left-right
check ``disp12MaxDiff`` 1, ``preFilterCap`` 63, and the 3-way mode (``STEREO_SGBM_MODE_SGBM_3WAY``).

SGBM leaves pixels without an estimate (no match, failed uniqueness or left-right check, speckles, and the left
band x < numDisparities where the search range leaves the image); :func:`sgbm_dense` fills them as the KITTI devkit
does (:func:`.fill.interpolate_background`, FORMATS §1.4).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from .fill import interpolate_background


@dataclass(frozen=True)
class SGBMConfig:
    """StereoSGBM parameters.

    Attributes:
        num_disparities: search range [min_disparity, min_disparity + num_disparities); multiple of 16.
        block_size: matching block side (odd).
        min_disparity: smallest disparity searched.
        uniqueness_ratio: margin in % by which the best cost must beat the second best.
        speckle_window: largest speckle region (px) that is invalidated; 0 turns speckle filtering off.
        speckle_range: largest disparity variation within a connected component (px; OpenCV multiplies
            it by 16).
        disp12_max_diff: allowed left-right check difference (px); -1 turns the check off.
        pre_filter_cap: clipping of the x-derivative prefilter.
        channels: image channels, used in the P1/P2 rule.
    """

    num_disparities: int = 192
    block_size: int = 5
    min_disparity: int = 0
    uniqueness_ratio: int = 10
    speckle_window: int = 100
    speckle_range: int = 2
    disp12_max_diff: int = 1
    pre_filter_cap: int = 63
    channels: int = 3

    @property
    def p1(self) -> int:
        """Penalty for a disparity change of 1 between neighbours: 8 * channels * block**2."""
        return 8 * self.channels * self.block_size ** 2

    @property
    def p2(self) -> int:
        """Penalty for larger disparity changes: 32 * channels * block**2."""
        return 32 * self.channels * self.block_size ** 2

    def to_dict(self) -> dict[str, int | str]:
        """JSON-able record of the settings, P1/P2 and mode included."""
        return {"num_disparities": self.num_disparities, "block_size": self.block_size,
                "min_disparity": self.min_disparity, "P1": self.p1, "P2": self.p2,
                "uniqueness_ratio": self.uniqueness_ratio, "speckle_window": self.speckle_window,
                "speckle_range": self.speckle_range, "disp12_max_diff": self.disp12_max_diff,
                "pre_filter_cap": self.pre_filter_cap, "mode": "SGBM_3WAY",
                "holes": "filled by the KITTI devkit's background interpolation"}


def make_sgbm(cfg: SGBMConfig = SGBMConfig()) -> cv2.StereoSGBM:
    """Build the matcher.

    Args:
        cfg: the parameters.

    Returns:
        A ``cv2.StereoSGBM`` in 3-way mode.
    """
    return cv2.StereoSGBM_create(
        minDisparity=cfg.min_disparity, numDisparities=cfg.num_disparities, blockSize=cfg.block_size,
        P1=cfg.p1, P2=cfg.p2, disp12MaxDiff=cfg.disp12_max_diff, preFilterCap=cfg.pre_filter_cap,
        uniquenessRatio=cfg.uniqueness_ratio, speckleWindowSize=cfg.speckle_window,
        speckleRange=cfg.speckle_range, mode=cv2.STEREO_SGBM_MODE_SGBM_3WAY)


def sgbm_disparity(matcher: cv2.StereoSGBM, left: np.ndarray, right: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Raw SGBM disparity and its validity.

    Args:
        matcher: from :func:`make_sgbm`.
        left: (H, W, 3) uint8 BGR left image.
        right: (H, W, 3) uint8 BGR right image.

    Returns:
        (disparity (H, W) float32 px, valid (H, W) bool). OpenCV returns fixed-point disparity x16 and
        marks a missing estimate with (minDisparity - 1) x 16; those pixels are invalid.

    Raises:
        ValueError: the images are not wider than minDisparity + numDisparities.
    """
    w = left.shape[1]
    if w <= matcher.getMinDisparity() + matcher.getNumDisparities():
        # OpenCV then fails with a nonsensical allocation error (a negative size).
        raise ValueError(f"StereoSGBM needs images wider than its {matcher.getNumDisparities()} disparities "
                         f"(+ minDisparity), got width {w}")
    raw = matcher.compute(left, right)
    valid = raw > (matcher.getMinDisparity() - 1) * 16
    return raw.astype(np.float32) / 16.0, valid


def sgbm_dense(matcher: cv2.StereoSGBM, left: np.ndarray, right: np.ndarray) -> tuple[np.ndarray, float]:
    """SGBM disparity with the holes filled as the KITTI devkit does.

    Args:
        matcher: from :func:`make_sgbm`.
        left: (H, W, 3) uint8 BGR left image.
        right: (H, W, 3) uint8 BGR right image.

    Returns:
        (dense disparity (H, W) float32 px, density: the fraction of pixels SGBM itself estimated).
    """
    disp, valid = sgbm_disparity(matcher, left, right)
    return interpolate_background(disp, valid), float(valid.mean())
