"""Result types returned by the engine. Values, never state kept on the engine."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class StereoResult:
    """Everything the engine computes for one pair, cropped back to the input size.

    Attributes:
        disparity: (H, W) float32, the final disparity in px (refined, or initial with refinement off).
        initial: (H, W) float32, the soft-argmin disparity before refinement.
        matchability: (H, W) float32, M = sum P log P (<= 0, higher = more matchable).
        uncertainty: (H, W) float32, expected |error| of the initial disparity in px (Laplacian scale).
        refined: whether ``disparity`` went through the CSPN refinement.
        timings: seconds per stage (e.g. ``initial``, ``matchability``, ``refine``, ``total``; ``coarse``
            for the coarse pass of the ``auto`` scale).
        scale: input pixels per network pixel the maps were computed at (1: as given; 0.5: enlarged 2x).
    """

    disparity: np.ndarray
    initial: np.ndarray
    matchability: np.ndarray
    uncertainty: np.ndarray
    refined: bool
    timings: dict[str, float] = field(default_factory=dict)
    scale: float = 1.0
