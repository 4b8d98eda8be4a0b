"""Fixed-scale visualisations of disparity and matchability (8-bit BGR/gray images for people, not tools).

Scales are fixed so that images of a sequence, or of different runs, are comparable (no per-image
min-max stretching, no flicker):

* disparity colour: ``cv2.COLORMAP_TURBO`` over ``[0, vmax]`` px, with ``vmax`` the model's max disparity
  by default (blue = far/zero disparity, red = near/``vmax``); values beyond are clipped.
* matchability: M = sum P log P lies in ``[-log D, 0]`` nats for D disparity bins; it is mapped linearly
  to gray ``255 * (1 + M / log D)``: 0 (black) = uniform distribution (unmatchable), 255 (white) = a single
  certain match.
"""

from __future__ import annotations

import logging

import cv2
import numpy as np

from .contract import max_entropy

logger = logging.getLogger(__name__)


def disparity_color(disp: np.ndarray, vmax: float) -> np.ndarray:
    """Colour view of a disparity map.

    Args:
        disp: (H, W) disparity in px.
        vmax: disparity shown as the top colour (e.g. the model's max disparity).

    Returns:
        (H, W, 3) uint8 BGR; non-finite pixels are black.
    """
    d = np.asarray(disp, dtype=np.float32)
    finite = np.isfinite(d)
    u8 = np.clip(np.where(finite, d, 0.0) * (255.0 / float(vmax)), 0, 255).round().astype(np.uint8)
    color = cv2.applyColorMap(u8, cv2.COLORMAP_TURBO)
    color[~finite] = 0
    return color


def matchability_gray(match: np.ndarray, max_disparity: int) -> np.ndarray:
    """Matchability on the fixed scale described in the module docstring.

    Args:
        match: (H, W) M = sum P log P (<= 0).
        max_disparity: the model's number of disparity bins D.

    Returns:
        (H, W) uint8.
    """
    lo = max_entropy(max_disparity)
    m = np.nan_to_num(np.asarray(match, dtype=np.float32), nan=-lo)
    return np.clip(255.0 * (1.0 + m / lo), 0, 255).round().astype(np.uint8)
