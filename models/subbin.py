"""Sub-bin correction of the soft-argmin disparity (pixel-locking).

The regulariser scores D/4 coarse levels; linear x4 along disparity (``volume_ops``, align_corners=False)
puts coarse level j at candidate ``4 j + 1.5``, the *nodes*, and the fine score is piecewise linear between
them. The exponential of a piecewise-linear score is sharpest at a node, so a confident distribution can only
be narrow there: the trained network pulls its soft-argmin towards the nodes (on its own training pairs 48 %
of the predictions lie within 0.5 px of a node, against 25 % of the true disparities; a true offset of
±1.6 px from a node comes out as about ±0.6 px). It is a bias of the representation, not of a scene: the same
per-phase error shows on procedural pairs, photo pairs and Motorcycle.

The correction is a periodic, piecewise-linear function r of the phase ``(d - 1.5) mod 4`` added to the
disparity where it is made (1/4 resolution for ``upsample`` 'maps' / 'convex', full resolution for
'volume'), before the upsampling and the refinement: ``d' = d + r(phase(d))``. Its ``K`` values sit at the
bin centres ``(k + 0.5) 4 / K`` and are fitted once per model on training-distribution pairs
(:func:`fit_table`, ``python -m models.subbin_fit``): the median true position per phase bin, made monotone;
no weight of the network changes. The table lives in ``DSMConfig.subbin_table`` (empty: off).
"""

from __future__ import annotations

import numpy as np
import torch

from dsm_infer.contract import FEATURE_STRIDE

#: Candidates between two nodes (the coarse level spacing) and the position of node 0.
PERIOD = FEATURE_STRIDE
NODE_OFFSET = (FEATURE_STRIDE - 1) / 2


def phase_of(disparity):
    """Phase in [0, PERIOD) of a disparity (tensor or array) relative to the nodes ``4 j + 1.5``."""
    x = disparity - NODE_OFFSET
    if isinstance(x, torch.Tensor):
        return x - PERIOD * torch.floor(x / PERIOD)
    return np.mod(x, PERIOD)


def correct(disparity: torch.Tensor, table: tuple[float, ...], limit: float | None = None) -> torch.Tensor:
    """``disparity + r(phase)``, r the periodic linear interpolation of ``table`` at the bin centres, kept
    within [0, limit] (the candidates' range, as the soft-argmin's own output) where ``limit`` is given.

    Written with Floor, Gather and elementwise ops only, so the graphs keep dynamic shapes."""
    k = len(table)
    values = torch.tensor(table, dtype=disparity.dtype, device=disparity.device)
    u = phase_of(disparity) * (k / PERIOD) - 0.5  # in [-0.5, k - 0.5): bin centres at integers
    i0 = torch.floor(u)
    frac = u - i0
    lo = torch.remainder(i0, k).long()
    hi = torch.remainder(i0 + 1, k).long()
    out = disparity + values[lo] * (1 - frac) + values[hi] * frac
    return out if limit is None else out.clamp(0.0, limit)


def _isotonic(y: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Weighted least-squares non-decreasing fit of ``y`` (pool adjacent violators)."""
    blocks: list[list[float]] = []  # [mean, weight, count]
    for yi, wi in zip(y, w):
        blocks.append([float(yi), float(wi), 1])
        while len(blocks) > 1 and blocks[-2][0] > blocks[-1][0]:
            m2, w2, c2 = blocks.pop()
            m1, w1, c1 = blocks.pop()
            blocks.append([(m1 * w1 + m2 * w2) / (w1 + w2), w1 + w2, c1 + c2])
    return np.concatenate([np.full(c, m) for m, _, c in blocks])


def fit_table(pred: np.ndarray, gt: np.ndarray, bins: int = 32, max_error: float = 2.0) -> tuple[float, ...]:
    """The table of :func:`correct` for predictions ``pred`` of ground truth ``gt``.

    Per phase bin of ``pred``: the median true position ``y = phase + (gt - pred)`` over the pixels with
    ``|gt - pred| < max_error`` (the locking is a sub-bin effect; gross errors would only add noise). The
    medians are then made non-decreasing in the phase (weighted pool-adjacent-violators over three periods,
    ``y(p + 4) = y(p) + 4``), so the corrected disparity never folds back on a slanted surface, and the
    table is ``y - bin centre``.

    Raises:
        ValueError: a bin without pixels (too few pairs for this many bins).
    """
    pred = np.asarray(pred, dtype=np.float64).ravel()
    res = np.asarray(gt, dtype=np.float64).ravel() - pred
    keep = np.abs(res) < max_error
    idx = np.minimum((phase_of(pred[keep]) * (bins / PERIOD)).astype(int), bins - 1)
    res = res[keep]
    centres = (np.arange(bins) + 0.5) * (PERIOD / bins)
    med, count = np.empty(bins), np.empty(bins)
    for b in range(bins):
        r = res[idx == b]
        if r.size == 0:
            raise ValueError(f"phase bin {b} of {bins} has no pixels within {max_error} px; use more pairs")
        med[b], count[b] = centres[b] + np.median(r), r.size
    y = _isotonic(np.concatenate([med - PERIOD, med, med + PERIOD]), np.tile(count, 3))[bins:2 * bins]
    return tuple(round(float(v), 4) for v in y - centres)
