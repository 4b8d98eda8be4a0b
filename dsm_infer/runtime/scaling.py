"""Input scale: the network sees the pair resized by ``1 / S``, and the maps come back at the input size.

``S`` is input pixels per network pixel: ``S = 2`` runs a 4K pair at half size (its disparities then fit a
model whose range is 192), ``S = 0.5`` runs a small pair at twice its size. The disparity is scaled back
by ``S`` (it is in pixels of the resized pair), and so is the uncertainty (pixels too); matchability is
a property of each pixel's distribution and is only resampled.

Why ``auto`` upsamples small pairs: the default models estimate disparity from a 1/4-resolution cost
volume, and their sub-pixel precision, not their matching, limits them on real photographs (Motorcycle,
741x500: bad-2 19.1 % at S = 1, 10.6 % at S = 0.5 for the earlier default; shared/MEASURED.md). ``auto``
first runs a coarse pass at half size (or smaller for large pairs), reads the disparities the scene
actually has, and picks the finest scale at
which (a) they stay inside the model's range with a margin, (b) the network sees at most
``max_pixels``, and (c) the pair is enlarged at most ``1 / MIN_SCALE`` times (or as the model's graphs say:
``contract.META_AUTO_MIN_SCALE``, 1 for a model with a fine stage that does not need the enlargement). The same
rule shrinks a pair whose disparities exceed the range (the saturation that otherwise returns wrong, clipped values).

A resized run's disparity and confidence come back by blocks (:func:`restore_blocks`): a bilinear resize would
mix the two sides of a depth edge; the other maps are resized (:func:`restore_map`).
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from ..contract import FEATURE_STRIDE


#: Scales ``auto`` chooses from (few distinct values, so the per-shape work of a provider repeats).
SCALE_STEPS = (0.5, 0.625, 0.75, 1.0, 1.25, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0)
#: The finest scale ``auto`` picks: the pair enlarged at most 2x.
MIN_SCALE = 0.5
#: ``auto`` keeps this percentile of the coarse disparities below ``RANGE_USE`` of the model's range. High,
#: because the half-size pass under-reads small near objects (examples/: a triangle on 0.9 % of the pixels
#: at 112 px shows on 0.15 % at > 90 px in the coarse pass, so the 99.5th percentile missed it).
DISPARITY_PERCENTILE = 99.9
RANGE_USE = 0.8
#: Scale of the coarse pass of ``auto`` for pairs up to ``max_pixels / 4`` at that scale.
COARSE_SCALE = 2.0
#: Share of a pair's pixels at the top of the range above which a result counts as saturated (warned).
SATURATED_SHARE = 0.01


#: Window (score levels either side of the most likely one) of the coarse pass's soft-argmin over the score volume
#: (:func:`score_disparity`): 3 levels = 12 px, the shipped export's window.
RANGE_WINDOW_LEVELS = 3


def score_disparity(score: np.ndarray) -> np.ndarray:
    """The disparity a score volume says, at its own 1/4 resolution, in px of the network's input: the soft-argmin
    over the levels within ``RANGE_WINDOW_LEVELS`` of the most likely one (the matchability graph's mean, without
    its upsampling). Level j is disparity ``4 j + 1.5`` (the graph's linear x4 upsampling along disparity,
    ``align_corners=False``). What ``auto``'s coarse pass reads the scene's range from: the initial graph alone,
    so the coarse shape needs no matchability or refine graph.

    Args:
        score: (1, L, h, w) float32, the initial graph's output.

    Returns:
        (h, w) float32.
    """
    s = score[0].astype(np.float32, copy=False)
    peak = s.argmax(axis=0)
    levels = np.arange(s.shape[0], dtype=np.float32)[:, None, None]
    near = np.abs(levels - peak[None]) <= RANGE_WINDOW_LEVELS
    e = np.where(near, np.exp(s - s.max(axis=0, keepdims=True)), 0.0)
    mean = (e * levels).sum(axis=0) / e.sum(axis=0)
    return (FEATURE_STRIDE * mean + (FEATURE_STRIDE - 1) / 2).astype(np.float32)


def resized_hw(hw: tuple[int, int], scale: float) -> tuple[int, int]:
    """Size of the network's input for an input of ``hw`` at scale ``scale`` (at least 32 px a side)."""
    return max(32, round(hw[0] / scale)), max(32, round(hw[1] / scale))


def resize_views(left: np.ndarray, right: np.ndarray, scale: float) -> tuple[np.ndarray, np.ndarray]:
    """Both views resized by ``1 / scale`` (area averaging down, bicubic up)."""
    if scale == 1.0:
        return left, right
    h, w = resized_hw(left.shape[:2], scale)
    interp = cv2.INTER_AREA if scale > 1.0 else cv2.INTER_CUBIC
    return (cv2.resize(left, (w, h), interpolation=interp), cv2.resize(right, (w, h), interpolation=interp))


def restore_map(a: np.ndarray, hw: tuple[int, int], factor: float) -> np.ndarray:
    """A network-size map back at the input size ``hw``, multiplied by ``factor``."""
    if a.shape == tuple(hw) and factor == 1.0:
        return a
    out = cv2.resize(a, (hw[1], hw[0]), interpolation=cv2.INTER_LINEAR) if a.shape != tuple(hw) else a
    return np.ascontiguousarray(out * np.float32(factor), dtype=np.float32)


#: Largest spread (max - min, input px) of an input pixel's 2x2 network-size block that is still interpolated when a
#: resized run's disparity comes back (:func:`restore_blocks`): a wider block straddles a depth edge (stage 33).
BLOCK_SPREAD_PX = 2.0


def restore_blocks(disparity: np.ndarray, confidence: np.ndarray, hw: tuple[int, int], factor: float,
                   spread_px: float = BLOCK_SPREAD_PX) -> tuple[np.ndarray, np.ndarray]:
    """A resized run's disparity and confidence back at the input size ``hw``, by blocks, not averaged across edges.

    Each input pixel reads the 2x2 network pixels its bilinear resize would interpolate (:func:`restore_map`). Where
    their disparities (times ``factor``) differ by at most ``spread_px`` the pixel takes that interpolation, as
    before; where they differ by more, the block straddles a depth edge, the interpolation is a value neither side
    has, and the pixel takes the value of the block's most confident network pixel. The confidence is the block's
    lowest: an input pixel is as sure as its least sure part. For enlarged runs (the network's maps larger, stage 33)
    and shrunk ones (smaller, stage 33b; docs/experiments/stages.md).

    Args:
        disparity, confidence: (h, w) float32 network-size maps.
        hw: (H, W), the input size.
        factor: what the disparity is multiplied by (the scale, input px per network px).

    Returns:
        (disparity, confidence), each (H, W) float32.
    """
    big_h, big_w = disparity.shape
    h, w = hw
    if (big_h, big_w) == (2 * h, 2 * w):  # the usual 2x: the blocks are strided views
        rows, cols = (slice(0, 2 * h, 2), slice(1, 2 * h, 2)), (slice(0, 2 * w, 2), slice(1, 2 * w, 2))

        def part(a, yi, xi):
            return a[rows[yi], cols[xi]]
    else:
        def corners(n_big: int, n: int) -> tuple[np.ndarray, np.ndarray]:
            src = (np.arange(n) + 0.5) * (n_big / n) - 0.5
            i0 = np.clip(np.floor(src).astype(np.int64), 0, n_big - 1)
            return i0, np.minimum(i0 + 1, n_big - 1)

        ys, xs = corners(big_h, h), corners(big_w, w)

        def part(a, yi, xi):
            return np.take(np.take(a, ys[yi], axis=0), xs[xi], axis=1)

    lo = hi = surest = part(disparity, 0, 0)
    least = best = part(confidence, 0, 0)
    for yi, xi in ((0, 1), (1, 0), (1, 1)):
        d, c = part(disparity, yi, xi), part(confidence, yi, xi)
        lo, hi, least = np.minimum(lo, d), np.maximum(hi, d), np.minimum(least, c)
        surer = c > best  # ties: the first, in raster order
        surest, best = np.where(surer, d, surest), np.where(surer, c, best)
    f = np.float32(factor)
    edge = (hi - lo) * f > spread_px
    return (np.ascontiguousarray(np.where(edge, surest * f, restore_map(disparity, hw, factor)), dtype=np.float32),
            np.ascontiguousarray(least, dtype=np.float32))


def coarse_scale(hw: tuple[int, int], max_pixels: int, min_side: int = 32) -> float:
    """Scale of the coarse pass: half size (its range covers twice the model's), or smaller for large
    pairs (at most ``max_pixels / 4``); the pair as it is when half size would be under ``min_side``.

    The coarse pass must see the scene's largest disparities inside its range: a model asked for a
    disparity beyond its range does not pile up at the top of the range, it finds a wrong, smaller match
    (a 240 px shift read as ~67 px by the 192-px default at scale 1), so a pass at scale 1 cannot tell."""
    if min(hw) / COARSE_SCALE < min_side:
        return 1.0
    return _snap_up(max(COARSE_SCALE, math.sqrt(hw[0] * hw[1] / (max_pixels / 4.0))))


def too_close(disparity: np.ndarray, scale: float, max_disparity: int) -> bool:
    """Whether a pass at ``scale`` saw disparities (input px) near the top of its range, so that larger ones
    it could not see may exist: the coarse pass is then redone at twice the scale."""
    return _top(disparity) / scale > RANGE_USE * max_disparity


def saturated(disparity_net: np.ndarray, max_disparity: int) -> bool:
    """Whether a pass ran out of range: too many pixels at the top of the model's range."""
    return float((disparity_net >= 0.95 * (max_disparity - 1)).mean()) > SATURATED_SHARE


def choose_scale(disparity: np.ndarray, max_disparity: int, hw: tuple[int, int], max_pixels: int,
                 min_scale: float = MIN_SCALE) -> float:
    """The finest scale in ``SCALE_STEPS`` that keeps the pair's disparities (in input pixels) inside
    ``RANGE_USE`` of the range and the network input within ``max_pixels``, and is at least ``min_scale`` (the
    model's, ``contract.META_AUTO_MIN_SCALE``; ``MIN_SCALE`` where it records none)."""
    d_top = _top(disparity)
    need_range = d_top / (RANGE_USE * max_disparity)
    need_pixels = math.sqrt(hw[0] * hw[1] / max_pixels)
    return _snap_up(max(min_scale, need_range, need_pixels))


def _top(disparity: np.ndarray) -> float:
    return float(np.percentile(disparity, DISPARITY_PERCENTILE)) if disparity.size else 0.0


def _snap_up(s: float) -> float:
    for step in SCALE_STEPS:
        if step >= s - 1e-9:
            return step
    return float(math.ceil(s))
