"""Evaluation regions beyond "every pixel with ground truth": the band around depth discontinuities.

Edges are where a 1/4-resolution cost volume and bilinear upsampling smear disparity over a few pixels,
so an error measured only there shows whether the disparity's edges follow the objects' edges.
"""

from __future__ import annotations

import cv2
import numpy as np

#: A ground-truth disparity step of more than this between neighbouring pixels is a depth edge (px).
EDGE_JUMP_PX = 1.0
#: Half-width of the band around the edges, px.
EDGE_RADIUS_PX = 2


def depth_edge_band(gt: np.ndarray, valid: np.ndarray, jump: float = EDGE_JUMP_PX,
                    radius: int = EDGE_RADIUS_PX) -> np.ndarray:
    """(H, W) bool: valid pixels within ``radius`` px of a ground-truth disparity step above ``jump`` px
    (between 4-neighbours that both have ground truth)."""
    d = np.asarray(gt, dtype=np.float32)
    ok = np.asarray(valid, bool) & np.isfinite(d)
    step = np.zeros(d.shape, bool)
    dx = (np.abs(np.diff(d, axis=1)) > jump) & ok[:, 1:] & ok[:, :-1]
    dy = (np.abs(np.diff(d, axis=0)) > jump) & ok[1:, :] & ok[:-1, :]
    step[:, 1:] |= dx
    step[:, :-1] |= dx
    step[1:, :] |= dy
    step[:-1, :] |= dy
    kernel = cv2.getStructuringElement(cv2.MORPH_RECT, (2 * radius + 1, 2 * radius + 1))
    return cv2.dilate(step.astype(np.uint8), kernel).astype(bool) & ok
