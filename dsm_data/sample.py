"""One stereo sample with optional ground truth."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass
class StereoSample:
    """A rectified pair and, where known, its left-view ground truth.

    Attributes:
        name: identifier unique within its dataset (e.g. ``000010_10`` or ``Adirondack``).
        left: (H, W, 3) uint8 BGR left image.
        right: (H, W, 3) uint8 BGR right image.
        disparity: (H, W) float32 left-view disparity in px, or None; value unspecified where not valid.
        valid: (H, W) bool, where ``disparity`` holds ground truth, or None.
        noc: (H, W) bool, valid and visible in both views (non-occluded), or None when unknown.
        extra: dataset-specific maps, e.g. ``obj_map`` (KITTI 2015 foreground objects) or ``weak``
            (procedural weakly-matchable regions).
    """

    name: str
    left: np.ndarray
    right: np.ndarray
    disparity: np.ndarray | None = None
    valid: np.ndarray | None = None
    noc: np.ndarray | None = None
    extra: dict[str, Any] = field(default_factory=dict)
