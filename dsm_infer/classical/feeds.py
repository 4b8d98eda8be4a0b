"""The classical maps a refine graph reads, by its declared input names: SGBM's filled disparity and validity (the
fusion stage's candidate, :mod:`.candidate`) and SGBM's right-view disparity and validity (the occlusion refill,
:mod:`.occlusion`), each from the same SGBM settings, with the search range read from the network's disparity.

One function per layout, so that the engine, the export's parity check, the int8 calibration and the PyTorch model
feed a graph the same maps.
"""

from __future__ import annotations

from collections.abc import Collection

import numpy as np

from .. import contract as C
from .candidate import candidate, candidate_batch
from .occlusion import right_view_batch, right_view_disparity


def window_maps(names: Collection[str], left: np.ndarray, right: np.ndarray, hint: np.ndarray,
                threads: int = 0, right_view: bool = True) -> dict[str, np.ndarray]:
    """The maps among ``names`` for one window: left, right (H, W, 3) uint8 BGR, hint (H, W) px -> name -> (H, W)
    float32 (validity as 0/1). ``right_view`` False: the right-view maps say "nothing known" (zero disparity,
    validity 0), so a graph's occlusion refill changes nothing, and SGBM does not run for them."""
    out: dict[str, np.ndarray] = {}
    if C.SGBM in names:
        out[C.SGBM], out[C.SGBM_VALID] = candidate(left, right, hint, threads)
    if C.SGBM_RIGHT in names:
        if right_view:
            d, v = right_view_disparity(left, right, hint, threads)
        else:
            d = v = np.zeros(left.shape[:2], np.float32)
        out[C.SGBM_RIGHT], out[C.SGBM_RIGHT_VALID] = d.astype(np.float32), v.astype(np.float32)
    return out


def batch_maps(names: Collection[str], left: np.ndarray, right: np.ndarray, hint: np.ndarray) -> dict[str, np.ndarray]:
    """The maps among ``names`` for a batch: left, right (B, 3, H, W) float BGR 0..255, hint (B, 1, H, W) px ->
    name -> (B, 1, H, W) float32."""
    out: dict[str, np.ndarray] = {}
    if C.SGBM in names:
        out[C.SGBM], out[C.SGBM_VALID] = candidate_batch(left, right, hint)
    if C.SGBM_RIGHT in names:
        out[C.SGBM_RIGHT], out[C.SGBM_RIGHT_VALID] = right_view_batch(left, right, hint)
    return out
