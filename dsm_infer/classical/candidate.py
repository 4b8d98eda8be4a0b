"""SGBM as a candidate for the refine graph: its disparity (holes filled) and its own validity, searched over a range
read from the network's initial disparity.

Why (docs/experiments/stages.md, stage 25): at the input's own scale the network, which matches at 1/4 resolution,
loses fine structures (spokes, bars) that SGBM, matching at full resolution, keeps; on the pixels SGBM's own checks
keep, SGBM is the more precise of the two. A model with a fusion stage (:mod:`models.fusion`) chooses per pixel
between its CSPN's disparity and this map, before its re-match stage.

The same function feeds the graph everywhere (engine, export parity, int8 calibration, the PyTorch model), so the
candidate a model was trained with is the one it sees.
"""

from __future__ import annotations

import contextlib
import math

import cv2
import numpy as np

from .fill import interpolate_background
from .sgbm import SGBMConfig, make_sgbm, sgbm_disparity

#: SGBM's search range: the hint's RANGE_QUANTILE-th percentile + RANGE_MARGIN px, rounded up to a multiple of 16 and
#: kept within [16, RANGE_MAX] and below the image's width (SGBM needs an image wider than its range).
RANGE_QUANTILE = 99.5
RANGE_MARGIN = 8.0
RANGE_MAX = 256


def search_range(hint: np.ndarray, width: int) -> int:
    """SGBM's number of disparities for an image ``width`` px wide whose disparity is about ``hint`` (px)."""
    finite = np.asarray(hint, dtype=np.float32)
    finite = finite[np.isfinite(finite)]
    top = (float(np.percentile(finite, RANGE_QUANTILE)) if finite.size else 0.0) + RANGE_MARGIN
    n = min(RANGE_MAX, max(16, 16 * math.ceil(top / 16)))
    return max(16, min(n, 16 * ((width - 1) // 16)))


@contextlib.contextmanager
def opencv_threads(threads: int):
    """OpenCV's thread count set to ``threads`` inside the block and restored after it (the setting is
    process-wide); 0: left as it is."""
    before = cv2.getNumThreads()
    if threads:
        cv2.setNumThreads(threads)
    try:
        yield
    finally:
        if threads:
            cv2.setNumThreads(before)


def candidate(left: np.ndarray, right: np.ndarray, hint: np.ndarray, threads: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """SGBM's filled disparity and its validity.

    Args:
        left, right: (H, W, 3) uint8 BGR, W >= 17.
        hint: (H, W) px, the network's disparity (sets the search range).
        threads: OpenCV threads for SGBM (its 3-way mode is parallel); 0: OpenCV's setting as it is. OpenCV's
            setting is process-wide, so it is restored afterwards.

    Returns:
        (disparity (H, W) float32 px, valid (H, W) float32: 1 where SGBM's own checks kept the pixel, else 0). Where
        the fill leaves a pixel empty (no valid pixel in its row and none above or below), the hint's value.
    """
    n = search_range(hint, left.shape[1])
    with opencv_threads(threads):
        raw, valid = sgbm_disparity(make_sgbm(SGBMConfig(num_disparities=n)), left, right)
    filled = interpolate_background(raw, valid)
    filled = np.where(filled < 0, np.asarray(hint, dtype=np.float32), filled).astype(np.float32)
    return filled, valid.astype(np.float32)


def to_u8(image_nchw: np.ndarray, index: int = 0) -> np.ndarray:
    """One image of a (B, 3, H, W) float batch (BGR 0..255) as (H, W, 3) uint8, rounded."""
    return np.ascontiguousarray(np.clip(np.rint(image_nchw[index]), 0, 255).astype(np.uint8).transpose(1, 2, 0))


def candidate_batch(left: np.ndarray, right: np.ndarray, hint: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`candidate` for each pair of a batch: left, right (B, 3, H, W) float BGR 0..255, hint (B, 1, H, W) px ->
    (disparity, valid), each (B, 1, H, W) float32."""
    pairs = [candidate(to_u8(left, i), to_u8(right, i), hint[i, 0]) for i in range(left.shape[0])]
    return (np.stack([p[0] for p in pairs])[:, None], np.stack([p[1] for p in pairs])[:, None])
