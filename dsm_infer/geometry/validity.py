"""Which pixels to trust: ``S_valid.png`` and the point cloud's selection, from three documented criteria.

A pixel of the left view is *trusted* when all of these hold:

1. its disparity is finite and its match lies inside the right view: ``x - d >= 0`` (the leftmost
   columns of the left view, as wide as the disparity, are seen by the left camera only; there the
   network extrapolates);
2. its matchability M = sum P log P (nats, <= 0) is at least ``min_matchability`` (the disparity
   distribution is peaked enough);
3. its uncertainty (the Laplacian scale b, px) is at most ``max_uncertainty``;
4. with the left-right check (``EngineConfig.lr_check``: a second pass on the mirrored pair gives the
   right view's disparity d_R), the right view agrees: ``|d - d_R(x - d)| <= max_lr_difference`` (the
   classical test for occlusions and mismatches: an occluded left pixel has no right pixel that maps back
   to it);
5. with ``min_confidence`` set and a model with a confidence stage (``StereoResult.confidence``: the probability
   that the disparity is within 2 px), that confidence is at least ``min_confidence``.

A threshold of None switches its criterion off. The defaults were chosen by measurement on procedural
validation pairs (``python bench/validity.py``, ``bench/results/validity.json``; the figures are in the
README's Outputs section).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field

import cv2
import numpy as np

from ..errors import DsmError

logger = logging.getLogger(__name__)


class ValidityError(DsmError, ValueError):
    """A threshold out of its range."""


@dataclass(frozen=True)
class ValidityConfig:
    """Thresholds of the trusted-pixel mask (see the module docstring).

    Attributes:
        min_matchability: smallest matchability M (nats, <= 0) of a trusted pixel; None: no limit.
        max_uncertainty: largest uncertainty (px) of a trusted pixel; None: no limit.
    """

    min_matchability: float | None = field(default=-1.5, metadata={
        "help": "Trusted pixels have matchability M (nats, <= 0; see S_matchability.pfm) at least this."})
    max_uncertainty: float | None = field(default=3.0, metadata={
        "help": "Trusted pixels have uncertainty (px, see S_uncertainty.pfm) at most this."})
    min_confidence: float | None = field(default=None, metadata={
        "help": "Trusted pixels have confidence (0..1, the probability of an error within 2 px; S_confidence.pfm, "
                "a model with a confidence stage) at least this; unset: not used."})
    max_lr_difference: float = field(default=1.0, metadata={
        "min": 0.0, "help": "With --lr-check: trusted pixels differ from the right view's disparity by at "
                            "most this (px)."})
    invalid_zero: bool = field(default=False, metadata={
        "help": "Write the untrusted pixels as 0 (invalid, the KITTI convention) in S_disparity.png/.pfm."})

    def __post_init__(self) -> None:
        if self.min_matchability is not None and not (math.isfinite(self.min_matchability)
                                                      and self.min_matchability <= 0):
            raise ValidityError(f"--min-matchability is in nats and <= 0, got {self.min_matchability}")
        if self.max_uncertainty is not None and not (math.isfinite(self.max_uncertainty)
                                                     and self.max_uncertainty > 0):
            raise ValidityError(f"--max-uncertainty must be a positive number of px, got {self.max_uncertainty}")
        if self.min_confidence is not None and not 0.0 <= self.min_confidence <= 1.0:
            raise ValidityError(f"--min-confidence is a probability in [0, 1], got {self.min_confidence}")
        if not (math.isfinite(self.max_lr_difference) and self.max_lr_difference >= 0):
            raise ValidityError(f"--max-lr-difference must be >= 0 px, got {self.max_lr_difference}")

    def describe(self, lr_check: bool = False, confidence: bool = False) -> str:
        """The criteria in one line (for ``S_info.json`` and the report); ``lr_check``: it was applied;
        ``confidence``: the model gave a confidence (so ``min_confidence``, where set, was applied)."""
        parts = ["x - d >= 0"]
        if self.min_matchability is not None:
            parts.append(f"M >= {self.min_matchability:g} nats")
        if self.max_uncertainty is not None:
            parts.append(f"uncertainty <= {self.max_uncertainty:g} px")
        if confidence and self.min_confidence is not None:
            parts.append(f"confidence >= {self.min_confidence:g}")
        if lr_check:
            parts.append(f"|d - d_R| <= {self.max_lr_difference:g} px")
        return ", ".join(parts)


def check_confidence(config: ValidityConfig, gives_confidence: bool) -> None:
    """Raise ValidityError where ``min_confidence`` is set for a model that gives no confidence (checked before a
    run, so that no pair is written with the criterion left out)."""
    if config.min_confidence is not None and not gives_confidence:
        raise ValidityError("--min-confidence needs a model with a confidence stage (its refine graph outputs "
                            "'confidence'); this model has none")


def in_right_view(disparity: np.ndarray) -> np.ndarray:
    """(H, W) bool: the disparity is finite and the match x - d lies inside the right view (x - d >= 0)."""
    d = np.asarray(disparity, dtype=np.float32)
    x = np.arange(d.shape[1], dtype=np.float32)[None, :]
    with np.errstate(invalid="ignore"):
        return np.isfinite(d) & (x - d >= 0)


def lr_consistent(disparity: np.ndarray, right_disparity: np.ndarray, max_difference: float) -> np.ndarray:
    """(H, W) bool: the left-right check. The right view's disparity is read (linearly interpolated) where
    each left pixel's match lands, x - d; a pixel passes when the two differ by at most ``max_difference``
    px (and the match lies inside the right view).

    Args:
        disparity: (H, W) disparity in px of the left view.
        right_disparity: (H, W) disparity in px of the right view (right pixel x matches left x + d_R).
        max_difference: the tolerance in px.
    """
    d = np.asarray(disparity, dtype=np.float32)
    h, w = d.shape
    xr = np.arange(w, dtype=np.float32)[None, :] - d
    inside = in_right_view(d) & (xr <= w - 1)
    map_x = np.where(inside, xr, -1.0).astype(np.float32)
    map_y = np.broadcast_to(np.arange(h, dtype=np.float32)[:, None], (h, w)).astype(np.float32)
    d_r = cv2.remap(np.asarray(right_disparity, dtype=np.float32), map_x, map_y, cv2.INTER_LINEAR,
                    borderMode=cv2.BORDER_REPLICATE)
    with np.errstate(invalid="ignore"):
        return inside & (np.abs(d - d_r) <= max_difference)


def validity_mask(disparity: np.ndarray, matchability: np.ndarray, uncertainty: np.ndarray,
                  config: ValidityConfig = ValidityConfig(),
                  right_disparity: np.ndarray | None = None, confidence: np.ndarray | None = None) -> np.ndarray:
    """The trusted pixels.

    Args:
        disparity: (H, W) disparity in px of the left view.
        matchability: (H, W) M = sum P log P in nats.
        uncertainty: (H, W) expected |error| in px.
        config: the thresholds.
        right_disparity: (H, W) disparity of the right view (``StereoResult.right_disparity``); given, the
            left-right check applies.
        confidence: (H, W) probability of an error within 2 px (``StereoResult.confidence``); given, with
            ``config.min_confidence`` set, criterion 5 applies (a warning where it is set and not given).

    Returns:
        (H, W) bool, True = trusted.
    """
    valid = in_right_view(disparity)
    with np.errstate(invalid="ignore"):
        if config.min_matchability is not None:
            valid &= np.asarray(matchability) >= config.min_matchability
        if config.max_uncertainty is not None:
            valid &= np.asarray(uncertainty) <= config.max_uncertainty
    if config.min_confidence is not None:
        if confidence is None:
            logger.warning("--min-confidence left out: this model gives no confidence (no confidence stage)")
        else:
            with np.errstate(invalid="ignore"):
                valid &= np.asarray(confidence) >= config.min_confidence
    if right_disparity is not None:
        valid &= lr_consistent(disparity, right_disparity, config.max_lr_difference)
    return valid


def validity_png(valid: np.ndarray) -> np.ndarray:
    """(H, W) uint8 image of a mask: 255 = trusted, 0 = not."""
    return np.where(valid, np.uint8(255), np.uint8(0))
