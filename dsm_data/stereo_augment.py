"""Right-view augmentations that change what the right camera sees, not the ground truth (RAFT-Stereo's).

- **Eraser**: rectangles of the right view painted with its mean colour (occluders seen by one camera
  only; the left ground truth stays, the match is simply not visible).
- **Vertical jitter**: the right view moved up or down by a fraction of a pixel to ~2 px, as imperfect
  rectification leaves real pairs (Middlebury's among them); the network learns to match across it.

Both act on the right view only and are drawn from the generator passed in, so a pair stays
deterministic from its seed.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np


@dataclass(frozen=True)
class RightViewAugmentConfig:
    """Attributes:
        eraser_prob: probability that a pair gets erased rectangles.
        eraser_count: number of rectangles (low, high), inclusive.
        eraser_size: rectangle side in px (low, high), drawn per side.
        jitter_prob: probability of a vertical shift of the right view.
        jitter_max: largest shift in px (uniform in [-max, max]).
    """

    eraser_prob: float = 0.5
    eraser_count: tuple[int, int] = (1, 2)
    eraser_size: tuple[int, int] = (50, 100)
    jitter_prob: float = 0.5
    jitter_max: float = 1.5

    def __post_init__(self) -> None:
        for name in ("eraser_prob", "jitter_prob"):
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise ValueError(f"{name} must be a probability, got {getattr(self, name)}")
        if self.jitter_max < 0 or self.eraser_size[0] < 1 or self.eraser_count[0] < 0:
            raise ValueError("jitter_max >= 0, eraser sizes >= 1 and counts >= 0 are required")


OFF = RightViewAugmentConfig(eraser_prob=0.0, jitter_prob=0.0)


def augment_right(right: np.ndarray, rng: np.random.Generator,
                  cfg: RightViewAugmentConfig = RightViewAugmentConfig()) -> np.ndarray:
    """Return an augmented copy of the (H, W, 3) uint8 right view (the input is not modified)."""
    out = right.copy()
    h, w = out.shape[:2]
    if rng.uniform() < cfg.jitter_prob and cfg.jitter_max > 0:
        dy = rng.uniform(-cfg.jitter_max, cfg.jitter_max)
        m = np.float32([[1, 0, 0], [0, 1, dy]])
        out = cv2.warpAffine(out, m, (w, h), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT)
    if rng.uniform() < cfg.eraser_prob:
        mean = out.reshape(-1, 3).mean(axis=0)
        for _ in range(int(rng.integers(cfg.eraser_count[0], cfg.eraser_count[1] + 1))):
            eh, ew = (int(rng.integers(cfg.eraser_size[0], cfg.eraser_size[1] + 1)) for _ in range(2))
            y0, x0 = int(rng.integers(0, max(1, h - eh))), int(rng.integers(0, max(1, w - ew)))
            out[y0:y0 + eh, x0:x0 + ew] = mean.astype(np.uint8)
    return out
