"""The classical baseline both benchmarks compare against: OpenCV StereoSGBM (its settings and the hole fill now live
in the engine, :mod:`dsm_infer.classical.sgbm`, whose refine graph reads SGBM as a candidate; re-exported here), and
SGBM's left-right check as a confidence for the sparsification comparison.

SGBM is scored densely on every GT pixel, its holes filled as the KITTI devkit does, like a KITTI submission.
"""

from __future__ import annotations

import cv2
import numpy as np

from dsm_infer.classical.sgbm import SGBMConfig, make_sgbm, sgbm_dense, sgbm_disparity

__all__ = ["SGBMConfig", "make_sgbm", "sgbm_dense", "sgbm_disparity", "sgbm_lr_confidence"]


def sgbm_lr_confidence(matcher: cv2.StereoSGBM, left: np.ndarray, right: np.ndarray,
                       disparity: np.ndarray) -> np.ndarray:
    """SGBM's left-right check as a confidence: ``-|d_L(x) - d_R(x - d_L)|`` (higher = more confident), the
    right view's disparity from the mirrored pair; pixels SGBM left empty, and those whose match leaves the right
    view, rank last (-1e6).

    Args:
        matcher: from :func:`make_sgbm`.
        left, right: (H, W, 3) uint8 BGR.
        disparity: (H, W) SGBM's left disparity (holes filled or not).

    Returns:
        (H, W) float32.
    """
    raw_left, valid_left = sgbm_disparity(matcher, left, right)
    d_r, valid_r = sgbm_disparity(matcher, np.ascontiguousarray(right[:, ::-1]), np.ascontiguousarray(left[:, ::-1]))
    d_r, valid_r = d_r[:, ::-1], valid_r[:, ::-1]
    h, w = disparity.shape
    xs = np.round(np.arange(w)[None, :] - disparity).astype(np.int64)
    inside = (xs >= 0) & (xs < w)
    xs = np.clip(xs, 0, w - 1)
    rows = np.arange(h)[:, None]
    diff = np.abs(disparity - d_r[rows, xs])
    ok = valid_left & inside & valid_r[rows, xs]
    return np.where(ok, -diff, -1e6).astype(np.float32)
