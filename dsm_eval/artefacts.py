"""Artefact measures of output maps: the periodic grid a strided network can print into them.

A network that predicts each coarse cell's children with their own filters (or upsamples with a fixed
stencil) leaves a pattern that repeats every ``period`` pixels. :func:`grid_amplitude` measures it as the
spread of the map's high-pass residual over the ``period`` phases of x and of y: every pixel at phase j
(x mod period == j) is averaged, so texture and edges, which fall on every phase alike, average out, and
what stays is the part that depends on the position within the cell.
"""

from __future__ import annotations

import cv2
import numpy as np

#: The grid period of the shipped models' strided stages at network resolution (1/8 volume cells), px.
GRID_PERIOD = 8


def grid_amplitude(values: np.ndarray, period: int = GRID_PERIOD, valid: np.ndarray | None = None) -> float:
    """Root-mean-square of the phase means of ``values``'s high-pass residual over x and y.

    Args:
        values: (H, W) map (e.g. matchability in nats, or disparity in px).
        period: the grid period in px.
        valid: (H, W) bool, pixels to use (default: every finite one).

    Returns:
        sqrt(var_j mean_{x = j mod p} r + var_j mean_{y = j mod p} r) in the map's unit, where r is the map
        minus its box blur over one period (a grid of amplitude a gives about a / sqrt(2) per axis it varies
        along; a smooth map gives ~0).
    """
    v = np.asarray(values, dtype=np.float64)
    ok = np.isfinite(v) if valid is None else (np.asarray(valid, bool) & np.isfinite(v))
    filled = np.where(ok, v, 0.0)
    k = (period + 1) | 1  # odd, just over one period: the blur holds no trace of the grid
    weight = cv2.blur(ok.astype(np.float64), (k, k), borderType=cv2.BORDER_REFLECT)
    smooth = cv2.blur(filled, (k, k), borderType=cv2.BORDER_REFLECT) / np.maximum(weight, 1e-9)
    r = np.where(ok, v - smooth, 0.0)
    total = 0.0
    for axis in (0, 1):
        n = r.shape[axis]
        phase = np.arange(n) % period
        sums = np.bincount(phase, weights=r.sum(axis=1 - axis), minlength=period)
        counts = np.bincount(phase, weights=ok.sum(axis=1 - axis).astype(np.float64), minlength=period)
        means = sums / np.maximum(counts, 1.0)
        total += float(np.var(means))
    return float(np.sqrt(total))
