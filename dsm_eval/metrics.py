"""Disparity error metrics: EPE, bad-tau (> 1, 2, 3 px), KITTI D1, and the DSM paper's matchable/unmatchable split.

Every metric is computed over a boolean ``valid`` mask (the pixels that have ground truth). Per-image
results are kept as *counts* (:class:`ErrorCounts`), so a set can be aggregated either pixel-weighted (sum
the counts, divide once: how the KITTI 2015 devkit aggregates D1) or as a mean of per-image rates (how
the KITTI 2012 devkit, GwcNet and RAFT-Stereo aggregate). The two give different numbers; say which.

D1 is exactly the KITTI devkit's outlier test (``evaluate_scene_flow.cpp``, ``disparityErrorsOutlier``)::

    d_err = fabs(d_gt-d_est)>ABS_THRESH && fabs(d_gt-d_est)/fabs(d_gt)>REL_THRESH    // 3.0 and 0.05

computed in float32 like the devkit's ``float`` maps, with both comparisons strict.

The matchable/unmatchable split follows Table 3 of Zhang et al., "Learning Stereo Matchability in
Disparity Regression Networks" (ICPR 2020): *"We consider a pixel as matchable if its attenuation weight
1 / B(x, y) is larger than 1"*, i.e. the predicted Laplacian scale (our ``uncertainty``) is below 1 px.
Two alternatives split on the matchability M = sum P log P itself (<= 0, higher is more matchable): a fixed
threshold, and a quantile (the most matchable fraction of each image's valid pixels).
"""

from __future__ import annotations

import logging
import math
from dataclasses import asdict, dataclass
from typing import Iterable

import numpy as np

from dsm_infer.errors import InputMismatchError

logger = logging.getLogger(__name__)

#: KITTI D1: an outlier has an error of more than ABS_THRESH px *and* more than REL_THRESH of the GT.
D1_ABS_THRESH = 3.0
D1_REL_THRESH = 0.05
#: Thresholds of the bad-tau rates kept in :class:`ErrorCounts` (px, strict ``>``).
BAD_THRESHOLDS = (1.0, 2.0, 3.0)
#: The paper's Table 3 rule: matchable iff 1 / B > 1, i.e. uncertainty B < this value (px).
PAPER_UNCERTAINTY_THRESHOLD = 1.0

MATCHABLE = "matchable"
UNMATCHABLE = "unmatchable"


def _check_shapes(pred: np.ndarray, gt: np.ndarray, valid: np.ndarray) -> None:
    if pred.shape != gt.shape or valid.shape != gt.shape or gt.ndim != 2:
        raise InputMismatchError(
            f"prediction {pred.shape}, ground truth {gt.shape} and valid mask {valid.shape} must be the same (H, W)")


def abs_error(pred: np.ndarray, gt: np.ndarray) -> np.ndarray:
    """Absolute disparity error |gt - pred| in float32, as the devkit's ``fabs(d_gt-d_est)`` on float maps.

    Args:
        pred: (H, W) predicted disparity in px.
        gt: (H, W) ground-truth disparity in px.

    Returns:
        (H, W) float32 error; non-finite where ``pred`` is not finite.
    """
    return np.abs(np.asarray(gt, dtype=np.float32) - np.asarray(pred, dtype=np.float32))


def d1_outliers(err: np.ndarray, gt: np.ndarray) -> np.ndarray:
    """KITTI D1 outlier test: ``err > 3`` and ``err / |gt| > 0.05``, both strict.

    The division is done in float32 as in the devkit, and the comparisons against the double constants in
    float64 (C++ promotes the float to double there; numpy would otherwise compare in float32). A GT of 0
    gives ``err / 0 = inf`` (an outlier when ``err > 3``), again as in C++.

    Args:
        err: (H, W) float32 absolute error (see :func:`abs_error`).
        gt: (H, W) ground-truth disparity in px.

    Returns:
        (H, W) bool outlier mask (False where ``err`` is NaN).
    """
    err32 = np.asarray(err, dtype=np.float32)
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = err32 / np.abs(np.asarray(gt, dtype=np.float32))
    return (err32.astype(np.float64) > D1_ABS_THRESH) & (rel.astype(np.float64) > D1_REL_THRESH)


@dataclass(frozen=True)
class ErrorCounts:
    """Sufficient statistics of one image (or a sum of images) over some set of GT pixels.

    Attributes:
        n: number of GT pixels counted.
        n_invalid_pred: of those, pixels whose prediction is not finite. They count as outliers in every
            bad-tau and D1 count and are left out of ``abs_err_sum`` (the EPE is over the finite ones).
        abs_err_sum: sum of |gt - pred| over the finite predictions (float64).
        bad1: pixels with error > 1 px.
        bad2: pixels with error > 2 px.
        bad3: pixels with error > 3 px.
        d1: KITTI D1 outliers (> 3 px and > 5 %).
    """

    n: int = 0
    n_invalid_pred: int = 0
    abs_err_sum: float = 0.0
    bad1: int = 0
    bad2: int = 0
    bad3: int = 0
    d1: int = 0

    def __add__(self, other: ErrorCounts) -> ErrorCounts:
        return ErrorCounts(*(a + b for a, b in zip(_as_tuple(self), _as_tuple(other))))

    def to_metrics(self) -> DisparityMetrics:
        """Rates of these counts (NaN where no pixel was counted)."""
        n_finite = self.n - self.n_invalid_pred

        def pct(k: int) -> float:
            return 100.0 * k / self.n if self.n else math.nan

        return DisparityMetrics(
            n_pixels=self.n,
            epe=self.abs_err_sum / n_finite if n_finite else math.nan,
            bad1=pct(self.bad1), bad2=pct(self.bad2), bad3=pct(self.bad3), d1=pct(self.d1))


def _as_tuple(c: ErrorCounts) -> tuple:
    """The fields of ``c`` in declaration order (cheaper than ``dataclasses.astuple``)."""
    return (c.n, c.n_invalid_pred, c.abs_err_sum, c.bad1, c.bad2, c.bad3, c.d1)


@dataclass(frozen=True)
class DisparityMetrics:
    """Rates over a set of pixels.

    Attributes:
        n_pixels: GT pixels counted (for a per-image mean: summed over the images that had any).
        epe: mean absolute error in px (end-point error).
        bad1: % of pixels with error > 1 px.
        bad2: % of pixels with error > 2 px.
        bad3: % of pixels with error > 3 px.
        d1: % of KITTI D1 outliers (> 3 px and > 5 % of the GT).
    """

    n_pixels: int
    epe: float
    bad1: float
    bad2: float
    bad3: float
    d1: float

    def to_dict(self) -> dict[str, float | int | None]:
        """JSON-able dict; NaN becomes None."""
        return {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in asdict(self).items()}


def error_counts(pred: np.ndarray, gt: np.ndarray, valid: np.ndarray) -> ErrorCounts:
    """Count errors of ``pred`` against ``gt`` over ``valid``.

    Args:
        pred: (H, W) predicted disparity in px.
        gt: (H, W) ground-truth disparity in px (any value where not valid).
        valid: (H, W) bool, the pixels to count.

    Returns:
        The counts for these pixels.

    Raises:
        InputMismatchError: the three arrays are not the same (H, W).
    """
    pred, gt, valid = np.asarray(pred), np.asarray(gt), np.asarray(valid, dtype=bool)
    _check_shapes(pred, gt, valid)
    p = pred[valid].astype(np.float32)
    g = gt[valid].astype(np.float32)
    err = abs_error(p, g)
    finite = np.isfinite(err)
    n_bad_pred = int(np.count_nonzero(~finite))
    if n_bad_pred:
        logger.debug("%d GT pixels have a non-finite prediction; counted as outliers", n_bad_pred)
    # A non-finite prediction is an outlier for every threshold: give it an infinite error.
    err = np.where(finite, err, np.float32(np.inf))
    err64 = err.astype(np.float64)
    return ErrorCounts(
        n=int(g.size), n_invalid_pred=n_bad_pred, abs_err_sum=float(err64[finite].sum()),
        bad1=int(np.count_nonzero(err64 > BAD_THRESHOLDS[0])),
        bad2=int(np.count_nonzero(err64 > BAD_THRESHOLDS[1])),
        bad3=int(np.count_nonzero(err64 > BAD_THRESHOLDS[2])),
        d1=int(np.count_nonzero(d1_outliers(err, g))))


def compute_metrics(pred: np.ndarray, gt: np.ndarray, valid: np.ndarray) -> DisparityMetrics:
    """EPE, > 1/2/3 px and D1 of one image over ``valid`` (see :func:`error_counts` for the arguments)."""
    return error_counts(pred, gt, valid).to_metrics()


def bad_pixel_rate(pred: np.ndarray, gt: np.ndarray, valid: np.ndarray, tau: float) -> float:
    """Percentage of ``valid`` pixels with |gt - pred| > ``tau`` px (non-finite predictions count as bad).

    Returns:
        The rate in %, NaN when ``valid`` is empty.
    """
    pred, gt, valid = np.asarray(pred), np.asarray(gt), np.asarray(valid, dtype=bool)
    _check_shapes(pred, gt, valid)
    err = abs_error(pred[valid], gt[valid]).astype(np.float64)
    if err.size == 0:
        return math.nan
    return 100.0 * float(np.count_nonzero(~(err <= tau))) / err.size


# ---- aggregation ----------------------------------------------------------------------------------


def pixel_weighted(counts: Iterable[ErrorCounts]) -> DisparityMetrics:
    """Aggregate over a set by summing the counts and dividing once (the KITTI 2015 devkit's way).

    Args:
        counts: one entry per image.

    Returns:
        The set's rates (NaN when no pixel was counted at all).
    """
    total = ErrorCounts()
    for c in counts:
        total = total + c
    return total.to_metrics()


def per_image_mean(counts: Iterable[ErrorCounts]) -> DisparityMetrics:
    """Aggregate over a set as the mean of per-image rates (the KITTI 2012 devkit's and GwcNet's way).

    Images that have no counted pixel (e.g. no unmatchable pixel in a split) are left out of the mean,
    since their rates are undefined; ``n_pixels`` is the total over the images kept.

    Args:
        counts: one entry per image.

    Returns:
        The mean rates (NaN when no image had any pixel).
    """
    per = [c.to_metrics() for c in counts if c.n > 0]
    if not per:
        return ErrorCounts().to_metrics()

    def mean(field: str) -> float:
        vals = [getattr(m, field) for m in per if not math.isnan(getattr(m, field))]
        return float(np.mean(vals)) if vals else math.nan

    return DisparityMetrics(n_pixels=sum(m.n_pixels for m in per), epe=mean("epe"), bad1=mean("bad1"),
                            bad2=mean("bad2"), bad3=mean("bad3"), d1=mean("d1"))


class MetricAccumulator:
    """Collects per-image :class:`ErrorCounts` under group names ("all", "matchable", ...).

    Example::

        acc = MetricAccumulator()
        for pred, gt, valid, unc in images:
            acc.add("all", error_counts(pred, gt, valid))
            for group, c in split_counts(pred, gt, valid, paper_split(unc)).items():
                acc.add(group, c)
        acc.summary()   # {"all": {"pixel_weighted": {...}, "per_image_mean": {...}, "images": n}, ...}
    """

    def __init__(self) -> None:
        self._counts: dict[str, list[ErrorCounts]] = {}

    def add(self, group: str, counts: ErrorCounts) -> None:
        """Record one image's counts for ``group``."""
        self._counts.setdefault(group, []).append(counts)

    @property
    def groups(self) -> list[str]:
        """Group names in the order they were first added."""
        return list(self._counts)

    def counts(self, group: str) -> list[ErrorCounts]:
        """The per-image counts of ``group`` (empty list if never added)."""
        return list(self._counts.get(group, []))

    def pixel_weighted(self, group: str) -> DisparityMetrics:
        """Pixel-weighted rates of ``group``."""
        return pixel_weighted(self._counts.get(group, []))

    def per_image_mean(self, group: str) -> DisparityMetrics:
        """Mean of per-image rates of ``group``."""
        return per_image_mean(self._counts.get(group, []))

    def summary(self) -> dict[str, dict]:
        """JSON-able dict: for every group, both aggregations and the number of images."""
        return {g: {"images": len(c), "pixel_weighted": self.pixel_weighted(g).to_dict(),
                    "per_image_mean": self.per_image_mean(g).to_dict()} for g, c in self._counts.items()}


# ---- matchable / unmatchable split (paper Table 3) ------------------------------------------------


def paper_split(uncertainty: np.ndarray, threshold: float = PAPER_UNCERTAINTY_THRESHOLD) -> np.ndarray:
    """The paper's Table 3 rule: a pixel is matchable iff its attenuation weight 1 / B > 1, i.e. B < 1 px.

    Args:
        uncertainty: (H, W) Laplacian scale B in px (``StereoResult.uncertainty``).
        threshold: B below this (strictly) is matchable; the paper uses 1.

    Returns:
        (H, W) bool, True for matchable pixels (False where B is not finite).
    """
    b = np.asarray(uncertainty, dtype=np.float64)
    return b < threshold


def threshold_split(matchability: np.ndarray, threshold: float) -> np.ndarray:
    """Split on the matchability M = sum P log P (<= 0, higher is more matchable): matchable iff M >= threshold.

    Args:
        matchability: (H, W) M in nats (``StereoResult.matchability``); e.g. -1.0 keeps pixels whose
            disparity distribution has an entropy of at most 1 nat.
        threshold: the cut, in nats (<= 0).

    Returns:
        (H, W) bool, True for matchable pixels (False where M is not finite).
    """
    return np.asarray(matchability, dtype=np.float64) >= threshold


def quantile_split(score: np.ndarray, valid: np.ndarray, fraction: float = 0.5) -> np.ndarray:
    """Mark the ``fraction`` of ``valid`` pixels with the highest ``score`` as matchable.

    With ``score = matchability`` this gives "the most matchable 50 % vs the rest" of each image. Exactly
    ``round(fraction * n_valid)`` pixels are marked; ties are broken by raster order (earlier pixel first),
    so the split is deterministic. Pass ``-uncertainty`` to rank by the uncertainty instead.

    Args:
        score: (H, W) higher = more matchable; non-finite scores rank last.
        valid: (H, W) bool, the pixels to rank (the GT pixels).
        fraction: in [0, 1].

    Returns:
        (H, W) bool, True for the matchable pixels (always False outside ``valid``).

    Raises:
        ValueError: ``fraction`` outside [0, 1].
    """
    if not 0.0 <= fraction <= 1.0:
        raise ValueError(f"fraction must be in [0, 1], got {fraction}")
    s = np.asarray(score, dtype=np.float64)
    v = np.asarray(valid, dtype=bool)
    if s.shape != v.shape:
        raise InputMismatchError(f"score {s.shape} and valid mask {v.shape} differ in shape")
    flat_idx = np.flatnonzero(v)
    vals = s.reshape(-1)[flat_idx]
    vals = np.where(np.isfinite(vals), vals, -np.inf)
    k = int(round(fraction * flat_idx.size))
    # Stable sort of -score: highest first, ties in raster order.
    order = np.argsort(-vals, kind="stable")
    out = np.zeros(v.size, dtype=bool)
    out[flat_idx[order[:k]]] = True
    return out.reshape(v.shape)


def split_counts(pred: np.ndarray, gt: np.ndarray, valid: np.ndarray,
                 matchable: np.ndarray) -> dict[str, ErrorCounts]:
    """Error counts of the matchable and the unmatchable pixels of ``valid``.

    Args:
        pred: (H, W) predicted disparity in px.
        gt: (H, W) ground truth in px.
        valid: (H, W) bool GT mask.
        matchable: (H, W) bool from :func:`paper_split`, :func:`threshold_split` or :func:`quantile_split`.

    Returns:
        ``{"matchable": counts, "unmatchable": counts}``; the two partition ``valid``.
    """
    m = np.asarray(matchable, dtype=bool)
    v = np.asarray(valid, dtype=bool)
    if m.shape != v.shape:
        raise InputMismatchError(f"matchable mask {m.shape} and valid mask {v.shape} differ in shape")
    return {MATCHABLE: error_counts(pred, gt, v & m), UNMATCHABLE: error_counts(pred, gt, v & ~m)}


# ---- per-image groups and the Table-3 style report ------------------------------------------------

#: Default fraction for the quantile split ("the most matchable 50 % vs the rest").
DEFAULT_MATCHABLE_FRACTION = 0.5


def group_counts(pred: np.ndarray, gt: np.ndarray, valid: np.ndarray, *, noc: np.ndarray | None = None,
                 uncertainty: np.ndarray | None = None, matchability: np.ndarray | None = None,
                 fraction: float = DEFAULT_MATCHABLE_FRACTION) -> dict[str, ErrorCounts]:
    """All the groups ``dsm eval`` reports for one image.

    Groups: ``all`` (``valid``); ``noc`` (``valid & noc``, when ``noc`` is given); ``matchable`` /
    ``unmatchable`` by the paper's rule B < 1 px (when ``uncertainty`` is given); ``top_matchability`` /
    ``rest_matchability``: the ``fraction`` most matchable valid pixels by M and the rest (when
    ``matchability`` is given).

    Args:
        pred: (H, W) predicted disparity in px.
        gt: (H, W) GT disparity in px.
        valid: (H, W) bool GT mask.
        noc: (H, W) bool non-occluded mask, or None.
        uncertainty: (H, W) Laplacian scale B in px, or None.
        matchability: (H, W) M = sum P log P, or None.
        fraction: share of valid pixels in ``top_matchability``.

    Returns:
        Group name -> counts, in the order above.
    """
    valid = np.asarray(valid, dtype=bool) & np.isfinite(np.asarray(gt, dtype=np.float64))
    out = {"all": error_counts(pred, gt, valid)}
    if noc is not None:
        out["noc"] = error_counts(pred, gt, valid & np.asarray(noc, dtype=bool))
    if uncertainty is not None:
        out.update(split_counts(pred, gt, valid, paper_split(uncertainty)))
    if matchability is not None:
        top = split_counts(pred, gt, valid, quantile_split(matchability, valid, fraction))
        out["top_matchability"], out["rest_matchability"] = top[MATCHABLE], top[UNMATCHABLE]
    return out


_GROUP_LABELS = {"all": "all", "noc": "non-occluded", MATCHABLE: "matchable (B < 1 px)",
                 UNMATCHABLE: "unmatchable (B >= 1 px)"}


def format_metrics_table(acc: MetricAccumulator, fraction: float = DEFAULT_MATCHABLE_FRACTION) -> str:
    """Plain-text table of an accumulator filled with :func:`group_counts`: pixel-weighted rates per group.

    The last line gives the per-image mean of the ``all`` group, the other common aggregation.
    """
    labels = dict(_GROUP_LABELS)
    labels["top_matchability"] = f"most matchable {100 * fraction:.0f} % (M)"
    labels["rest_matchability"] = f"least matchable {100 * (1 - fraction):.0f} % (M)"
    total = acc.pixel_weighted("all").n_pixels if "all" in acc.groups else 0

    def num(v: float, fmt: str) -> str:
        return "-" if math.isnan(v) else format(v, fmt)

    head = f"{'pixels':34s}{'share':>8s}{'EPE px':>9s}{'>1px %':>9s}{'>3px %':>9s}{'D1 %':>9s}"
    lines = [head]
    for g in acc.groups:
        m = acc.pixel_weighted(g)
        share = 100.0 * m.n_pixels / total if total else math.nan
        lines.append(f"{labels.get(g, g):34s}{num(share, '.1f'):>8s}{num(m.epe, '.3f'):>9s}"
                     f"{num(m.bad1, '.2f'):>9s}{num(m.bad3, '.2f'):>9s}{num(m.d1, '.2f'):>9s}")
    if "all" in acc.groups:
        m = acc.per_image_mean("all")
        lines.append(f"{'all, mean over images':34s}{'':>8s}{num(m.epe, '.3f'):>9s}"
                     f"{num(m.bad1, '.2f'):>9s}{num(m.bad3, '.2f'):>9s}{num(m.d1, '.2f'):>9s}")
    return "\n".join(lines)
