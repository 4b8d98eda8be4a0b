"""Occlusions found by the classical left-right check against SGBM's right-view disparity, and refilled.

Why (docs/experiments/stages.md, stage 30): the pixels only the left camera sees carry most of the default model's
error on real pairs (Motorcycle at its own scale: 5.3 of 9.4 bad-2 points, 62 % of them too near), because a pixel
next to a foreground edge takes the occluder's disparity. Such a pixel maps into the right view onto background,
whose right-view disparity is smaller: the left-right check finds it. SGBM on the mirrored pair gives that right
view's disparity at SGBM's cost (~one more SGBM pass); a pixel whose disparity ``d`` has ``|D_R(x - d) - d| > tau``
where ``D_R`` is valid is refilled from the pixels that pass, as the KITTI devkit fills holes (the lower of a run's
two ends: the background's side of an occlusion).

The same functions serve the engine and ``bench/analysis/stage30/occlusion_fill_probe.py``.
"""

from __future__ import annotations

from collections.abc import Collection

import numpy as np

from .. import contract as C
from ..errors import ConfigError
from .candidate import opencv_threads, search_range, to_u8
from .fill import interpolate_background
from .sgbm import SGBMConfig, make_sgbm, sgbm_disparity

#: Largest |D_R(x - d) - d| (px) a pixel may have and pass (stage 30: the best of 1, 2, 3 px on generated pairs).
MAX_DIFFERENCE_PX = 2.0


def right_view_disparity(left: np.ndarray, right: np.ndarray, hint: np.ndarray,
                         threads: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """SGBM's disparity of the right view (right pixel x matches left pixel x + d) and its validity, from the mirrored
    pair, with the engine's SGBM settings and its range read from ``hint`` (the left view's disparity, px).

    Args:
        left, right: (H, W, 3) uint8 BGR, W >= 17.
        hint: (H, W) px.
        threads: OpenCV threads for SGBM (as :func:`.candidate.candidate`); 0: OpenCV's setting as it is.

    Returns:
        (disparity (H, W) float32 px, valid (H, W) bool), SGBM's holes not filled.
    """
    n = search_range(hint, left.shape[1])
    with opencv_threads(threads):
        d, v = sgbm_disparity(make_sgbm(SGBMConfig(num_disparities=n)), np.ascontiguousarray(right[:, ::-1]),
                              np.ascontiguousarray(left[:, ::-1]))
    return np.ascontiguousarray(d[:, ::-1]), np.ascontiguousarray(v[:, ::-1])


def right_view_batch(left: np.ndarray, right: np.ndarray, hint: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`right_view_disparity` for each pair of a batch: left, right (B, 3, H, W) float BGR 0..255, hint
    (B, 1, H, W) px -> (disparity, valid as float 0/1), each (B, 1, H, W) float32."""
    pairs = [right_view_disparity(to_u8(left, i), to_u8(right, i), hint[i, 0]) for i in range(left.shape[0])]
    return (np.stack([p[0] for p in pairs])[:, None].astype(np.float32),
            np.stack([p[1] for p in pairs])[:, None].astype(np.float32))


def inconsistent(disparity: np.ndarray, right_disparity: np.ndarray, right_valid: np.ndarray,
                 tau: float = MAX_DIFFERENCE_PX) -> np.ndarray:
    """(H, W) bool: the pixels whose disparity the right view contradicts, ``|D_R(x - d) - d| > tau`` at the nearest
    right pixel, where that pixel lies in the image and ``D_R`` is valid there (elsewhere nothing is known)."""
    d = np.asarray(disparity, dtype=np.float32)
    h, w = d.shape
    xs = np.arange(w, dtype=np.int32)[None, :] - np.rint(d).astype(np.int32)
    inside = (xs >= 0) & (xs < w)
    xc = np.clip(xs, 0, w - 1)
    rows = np.arange(h, dtype=np.int32)[:, None]
    return inside & right_valid[rows, xc] & (np.abs(right_disparity[rows, xc] - d) > tau)


def refill_occluded(disparity: np.ndarray, right_disparity: np.ndarray, right_valid: np.ndarray,
                    tau: float = MAX_DIFFERENCE_PX) -> tuple[np.ndarray, np.ndarray]:
    """``disparity`` with the pixels that fail the check (:func:`inconsistent`) refilled by the devkit's background
    interpolation of the pixels that pass; where nothing can be filled (a row and column without a passing pixel),
    the pixel keeps its value.

    Returns:
        (disparity (H, W) float32, refilled (H, W) bool).
    """
    d = np.asarray(disparity, dtype=np.float32)
    bad = inconsistent(d, right_disparity, right_valid, tau)
    if not bad.any():
        return d, bad
    filled = interpolate_background(d, ~bad)
    out = np.where(bad & (filled >= 0), filled, d).astype(np.float32)
    return out, bad & (filled >= 0)


def check_fill_occlusions(wanted: bool, refine_inputs: Collection[str]) -> None:
    """Raise ConfigError where ``EngineConfig.fill_occlusions`` is asked of a model whose refine graph has no occlusion
    refill (it does not take ``contract.SGBM_RIGHT``); checked before a run, by the engine and by the Ray driver."""
    if wanted and C.SGBM_RIGHT not in refine_inputs:
        raise ConfigError("--fill-occlusions needs a model with the occlusion refill (its refine graph takes "
                          f"'{C.SGBM_RIGHT}'); this model has none")
