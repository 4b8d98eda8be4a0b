"""Visualisations of disparity, matchability and uncertainty (8-bit BGR/gray images for people, not tools).

* disparity colour: ``cv2.COLORMAP_TURBO`` (blue = far/low disparity, red = near/high) over a range chosen by
  ``--color-range`` (:func:`parse_color_range`, :func:`color_limits`): by default (``auto``,
  :data:`DEFAULT_COLOR_RANGE`) the 2nd..98th percentiles of each image's disparities, so every scene uses the
  whole palette (the fixed 0..192 px range painted most scenes one blue, issue 36); ``fixed`` spans 0..the
  model's max disparity, comparable across the images of a sequence or of different runs; ``LO:HI`` a given
  range in px. Values beyond are clipped; the range used is written into the PNG's text chunk
  (:func:`dsm_infer.io.pngtext.add_text`).
* matchability, on a fixed scale: M = sum P log P lies in ``[-log D, 0]`` nats for D disparity bins; it is
  mapped linearly to gray ``255 * (1 + M / log D)``: 0 (black) = uniform distribution (unmatchable), 255
  (white) = a single certain match.
* uncertainty, on a fixed scale: gray ``255 * min(b / UNCERTAINTY_PNG_MAX, 1)`` with ``UNCERTAINTY_PNG_MAX``
  = 8 px: 0 (black) = certain, 255 (white) = 8 px or more of expected error; the default trust limit of 3 px
  is gray 96.
* confidence (a probability in [0, 1]): gray ``255 * c``: black = surely wrong by more than 2 px, white = surely
  within 2 px.
"""

from __future__ import annotations

import logging

import cv2
import numpy as np

from ..contract import max_entropy
from ..errors import DsmError

logger = logging.getLogger(__name__)

#: Uncertainty (px) shown white in ``S_uncertainty.png``.
UNCERTAINTY_PNG_MAX = 8.0
#: Percentiles of the finite disparities that span the colour range with ``--color-range auto``.
AUTO_PERCENTILES = (2.0, 98.0)
#: The disparity colour range when none is given (library and CLI): each image's percentiles.
DEFAULT_COLOR_RANGE = "auto"


class ColorRangeError(DsmError, ValueError):
    """A ``--color-range`` that is not ``auto``, ``fixed`` or ``LO:HI``."""


def parse_color_range(text: str) -> str | tuple[float, float]:
    """``"auto"`` / ``"fixed"`` as given, ``"LO:HI"`` -> (LO, HI) in px.

    Raises:
        ColorRangeError: anything else, or LO >= HI.
    """
    t = str(text).strip().lower()
    if t in ("auto", "fixed"):
        return t
    try:
        lo, hi = (float(v) for v in t.split(":"))
    except ValueError:
        raise ColorRangeError(f"--color-range must be auto, fixed or LO:HI (px), got {text!r}") from None
    if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
        raise ColorRangeError(f"--color-range LO:HI needs LO < HI, got {text!r}")
    return lo, hi


def color_limits(disp: np.ndarray, spec: str | tuple[float, float], max_disparity: float) -> tuple[float, float]:
    """The (lo, hi) disparity range of the colour view: ``fixed`` 0..max disparity, ``auto`` the 2nd..98th
    percentiles of the finite disparities (at least 1 px wide), or the given pair."""
    spec = parse_color_range(spec) if isinstance(spec, str) else spec
    if spec == "fixed":
        return 0.0, float(max_disparity)
    if spec == "auto":
        d = np.asarray(disp, dtype=np.float32)
        d = d[np.isfinite(d)]
        if d.size == 0:
            return 0.0, float(max_disparity)
        lo, hi = (float(v) for v in np.percentile(d, AUTO_PERCENTILES))
        return lo, max(hi, lo + 1.0)
    return float(spec[0]), float(spec[1])


def disparity_color(disp: np.ndarray, vmax: float, vmin: float = 0.0) -> np.ndarray:
    """Colour view of a disparity map.

    Args:
        disp: (H, W) disparity in px.
        vmax: disparity shown as the top colour (e.g. the model's max disparity).
        vmin: disparity shown as the bottom colour.

    Returns:
        (H, W, 3) uint8 BGR; non-finite pixels are black.
    """
    d = np.asarray(disp, dtype=np.float32)
    finite = np.isfinite(d)
    u8 = np.clip((np.where(finite, d, vmin) - vmin) * (255.0 / (float(vmax) - vmin)), 0, 255).round().astype(np.uint8)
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


def confidence_gray(confidence: np.ndarray) -> np.ndarray:
    """(H, W) uint8 confidence on the fixed scale of the module docstring (non-finite: black)."""
    c = np.nan_to_num(np.asarray(confidence, dtype=np.float32), nan=0.0)
    return np.clip(255.0 * c, 0, 255).round().astype(np.uint8)


def uncertainty_gray(uncertainty: np.ndarray) -> np.ndarray:
    """(H, W) uint8 uncertainty on the fixed scale of the module docstring (non-finite: white)."""
    u = np.nan_to_num(np.asarray(uncertainty, dtype=np.float32), nan=UNCERTAINTY_PNG_MAX, posinf=UNCERTAINTY_PNG_MAX)
    return np.clip(255.0 * u / UNCERTAINTY_PNG_MAX, 0, 255).round().astype(np.uint8)
