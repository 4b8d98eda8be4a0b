"""Hole filling of a sparse disparity map as the KITTI devkit does it (FORMATS §1.4): SGBM's holes are filled this
way before ``bench/`` scores it and before the refine graph reads it as a candidate (:mod:`.candidate`)."""

from __future__ import annotations

import numpy as np

#: The devkit's marker for an invalid disparity (``setInvalid`` stores -1; ``isValid`` is ``d >= 0``).
INVALID = -1.0


def interpolate_background(disparity: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """The devkit's ``DisparityImage::interpolateBackground()``, vectorised; results are identical.

    Per row: a run of invalid pixels with a valid pixel on both sides gets the smaller (background) of the
    two neighbours; the pixels left of the first valid pixel get its value, those right of the last valid
    pixel get that one. Rows without any valid pixel are untouched by the row pass. Per column (after the
    row pass, every row is either fully valid or fully invalid): the rows above the first valid row copy
    it, the rows below the last valid row copy that. A fully invalid row *between* valid rows stays
    invalid (-1), and so does an image without any valid pixel; the devkit scores such pixels against -1.

    Args:
        disparity: (H, W) disparity in px; ignored where not ``valid``.
        valid: (H, W) bool, the pixels with an estimate.

    Returns:
        (H, W) float32 dense disparity, -1 where nothing could be filled.
    """
    d = np.asarray(disparity, dtype=np.float32)
    v = np.asarray(valid, dtype=bool)
    if d.shape != v.shape or d.ndim != 2:
        raise ValueError(f"disparity {d.shape} and valid {v.shape} must be the same (H, W)")
    h, w = d.shape
    out = np.where(v, d, np.float32(INVALID)).astype(np.float32)
    if h == 0 or w == 0:
        return out
    cols = np.arange(w, dtype=np.int32)  # int32 indices: half the memory of the default int64 (a 4K map's 8 MP)
    # Index of the nearest valid pixel to the left (-1 if none) and to the right (w if none), per row.
    prev = np.maximum.accumulate(np.where(v, cols, np.int32(-1)), axis=1)
    nxt = np.minimum.accumulate(np.where(v, cols, np.int32(w))[:, ::-1], axis=1)[:, ::-1]
    has_prev, has_next = prev >= 0, nxt < w
    rows = np.arange(h)[:, None]
    d_prev = out[rows, np.clip(prev, 0, w - 1)]
    d_next = out[rows, np.clip(nxt, 0, w - 1)]
    hole = ~v
    interior = hole & has_prev & has_next
    out[interior] = np.minimum(d_prev, d_next)[interior]
    left_end = hole & ~has_prev & has_next
    out[left_end] = d_next[left_end]
    right_end = hole & has_prev & ~has_next
    out[right_end] = d_prev[right_end]
    # Column pass: only whole rows can still be invalid here.
    row_ok = v.any(axis=1)
    if row_ok.any():
        first = int(np.argmax(row_ok))
        last = h - 1 - int(np.argmax(row_ok[::-1]))
        out[:first] = out[first]
        out[last + 1:] = out[last]
    return out
