"""Which pixels to trust: ``S_valid.png`` and the point cloud's selection, from three documented criteria.

A pixel of the left view is *trusted* when all of these hold:

1. its disparity is finite and its match lies inside the right view: ``x - d >= 0`` (the leftmost
   columns of the left view, as wide as the disparity, are seen by the left camera only; there the
   network extrapolates);
2. its matchability M = sum P log P (nats, <= 0) is at least ``min_matchability`` (the disparity
   distribution is peaked enough);
3. its uncertainty (the Laplacian scale b, px) is at most ``max_uncertainty``.

A threshold of None switches its criterion off. The defaults were chosen by measurement on procedural
validation pairs (``python bench/validity.py``, ``bench/results/validity.json``; the figures are in the
README's Outputs section).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field

import numpy as np

from .errors import DsmError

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

    def __post_init__(self) -> None:
        if self.min_matchability is not None and not (math.isfinite(self.min_matchability)
                                                      and self.min_matchability <= 0):
            raise ValidityError(f"--min-matchability is in nats and <= 0, got {self.min_matchability}")
        if self.max_uncertainty is not None and not (math.isfinite(self.max_uncertainty)
                                                     and self.max_uncertainty > 0):
            raise ValidityError(f"--max-uncertainty must be a positive number of px, got {self.max_uncertainty}")

    def describe(self) -> str:
        """The criteria in one line (for ``S_info.json`` and the report)."""
        parts = ["x - d >= 0"]
        if self.min_matchability is not None:
            parts.append(f"M >= {self.min_matchability:g} nats")
        if self.max_uncertainty is not None:
            parts.append(f"uncertainty <= {self.max_uncertainty:g} px")
        return ", ".join(parts)


def in_right_view(disparity: np.ndarray) -> np.ndarray:
    """(H, W) bool: the disparity is finite and the match x - d lies inside the right view (x - d >= 0)."""
    d = np.asarray(disparity, dtype=np.float32)
    x = np.arange(d.shape[1], dtype=np.float32)[None, :]
    with np.errstate(invalid="ignore"):
        return np.isfinite(d) & (x - d >= 0)


def validity_mask(disparity: np.ndarray, matchability: np.ndarray, uncertainty: np.ndarray,
                  config: ValidityConfig = ValidityConfig()) -> np.ndarray:
    """The trusted pixels.

    Args:
        disparity: (H, W) disparity in px of the left view.
        matchability: (H, W) M = sum P log P in nats.
        uncertainty: (H, W) expected |error| in px.
        config: the thresholds.

    Returns:
        (H, W) bool, True = trusted.
    """
    valid = in_right_view(disparity)
    with np.errstate(invalid="ignore"):
        if config.min_matchability is not None:
            valid &= np.asarray(matchability) >= config.min_matchability
        if config.max_uncertainty is not None:
            valid &= np.asarray(uncertainty) <= config.max_uncertainty
    return valid


def validity_png(valid: np.ndarray) -> np.ndarray:
    """(H, W) uint8 image of a mask: 255 = trusted, 0 = not."""
    return np.where(valid, np.uint8(255), np.uint8(0))
