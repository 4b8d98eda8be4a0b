"""Result types returned by the engine. Values, never state kept on the engine."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from .geometry.calibration import Calibration
    from .geometry.validity import ValidityConfig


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
        right_disparity: (H, W) float32 disparity of the right view (right pixel x matches left pixel
            x + d), from the mirrored pair, with ``EngineConfig.lr_check``; else None. With it,
            :meth:`validity` applies the left-right check.
        confidence: (H, W) float32 in [0, 1], the probability that ``disparity`` is within
            ``contract.CONFIDENCE_TAU_PX`` px of the truth (higher = more confident), from a model with a
            confidence stage (the refine graph's optional output); else None.
        occlusions_filled: whether the refine graph checked the disparity against SGBM's right view and refilled
            the pixels it contradicts (``EngineConfig.fill_occlusions``, a model with the refill).

    With a calibration the result also gives what ``dsm infer --calib ... --ply`` writes:
    :meth:`validity` (``S_valid.png``), :meth:`depth` (``S_depth.pfm``) and :meth:`points` (``S_points.ply``).
    """

    disparity: np.ndarray
    initial: np.ndarray
    matchability: np.ndarray
    uncertainty: np.ndarray
    refined: bool
    timings: dict[str, float] = field(default_factory=dict)
    scale: float = 1.0
    right_disparity: np.ndarray | None = None
    confidence: np.ndarray | None = None
    occlusions_filled: bool = False

    def validity(self, config: "ValidityConfig | None" = None) -> np.ndarray:
        """(H, W) bool, the trusted pixels (criteria and default thresholds: :mod:`dsm_infer.geometry.validity`)."""
        from .geometry.validity import ValidityConfig, validity_mask

        return validity_mask(self.disparity, self.matchability, self.uncertainty, config or ValidityConfig(),
                             right_disparity=self.right_disparity, confidence=self.confidence)

    def depth(self, calibration: "Calibration", validity: "ValidityConfig | None" = None,
              trusted_only: bool = True) -> np.ndarray:
        """(H, W) float32 depth in metres, 0 where not trusted (or everywhere finite with ``trusted_only``
        off); the calibration is scaled to the image when it states another size (:mod:`.calibration`)."""
        from .geometry.depth import depth_from_disparity

        return depth_from_disparity(self.disparity, calibration, self.validity(validity) if trusted_only else None)

    def points(self, left: np.ndarray, calibration: "Calibration", validity: "ValidityConfig | None" = None,
               max_depth: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """The trusted pixels as 3D points with their colours (what ``S_points.ply`` holds).

        Args:
            left: (H, W, 3) uint8 BGR, the left image the result was computed from (as :func:`dsm_infer.read_image`
                gives it).
            calibration: the pair's calibration; scaled to the image when it states another size.
            validity: which pixels are trusted (default thresholds when None), as :meth:`validity`.
            max_depth: farthest depth kept, metres; None keeps all.

        Returns:
            A tuple ``(xyz, rgb)`` of N points, one per trusted pixel with a depth, in row-major pixel order:
            ``xyz`` (N, 3) float32, metres in the left camera frame (x right, y down, z forward, origin at the
            left camera's optical centre); ``rgb`` (N, 3) uint8, the left image's colour, red first.
        """
        from .geometry.depth import point_cloud

        return point_cloud(self.depth(calibration, validity), left, calibration, max_depth)
