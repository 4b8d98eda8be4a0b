"""Confidence as a metric: sparsification curves and their area (Poggi et al., "On the confidence of stereo
matching in a deep-learning era: a quantitative evaluation", TPAMI 2021).

Rank a pair's pixels with ground truth by a confidence (most confident first), keep the top p of them, and measure
the error rate among the kept ones: at p = 5 %, 10 %, ... 100 % that is the sparsification curve. Its area (AUC) is
low when the confidence puts the wrong pixels last. The best any confidence can do, for a pair with error rate
e (the curve's value at 100 %), keeps every right pixel first: curve(p) = max(0, 1 - (1 - e) / p), whose area is
``e + (1 - e) ln(1 - e)`` (the "optimal AUC"). The ratio AUC / optimal says how far a confidence is from ranking
perfectly (1 = perfect), independent of how many errors the disparity has.

The area is the trapezoid rule over the sampled fractions, with the first sample held from 0 (a rectangle
[0, 5 %]): curves sampled in 5 % steps, as in the paper's evaluation. Ties in the confidence (a quantised left-right
difference, a binary mask) are broken by a fixed pseudo-random order of the pixels, not by their raster order (which
would rank the top rows first), so a constant confidence gives a curve close to flat at ``e``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from dsm_data.sample import StereoSample
from dsm_infer.types import StereoResult

#: The kept fractions of the curve: 5 %, 10 %, ... 100 %.
FRACTIONS = tuple(round(0.05 * i, 2) for i in range(1, 21))
#: The error threshold of the headline curve on real photographs (bad-2, as on Middlebury).
DEFAULT_TAU_PX = 2.0


def optimal_auc(error_rate: float) -> float:
    """Area under the best possible sparsification curve of a pair with this error rate (0..1)."""
    e = min(max(float(error_rate), 0.0), 1.0)
    return e if e >= 1.0 else e + (1.0 - e) * math.log1p(-e)


def area(curve: np.ndarray, fractions: tuple[float, ...] = FRACTIONS) -> float:
    """Trapezoid area over ``fractions``, the first value held from 0."""
    c = np.asarray(curve, np.float64)
    p = np.asarray(fractions, np.float64)
    return float(c[0] * p[0] + np.sum((c[1:] + c[:-1]) * np.diff(p)) / 2.0)


def sparsification_curve(bad: np.ndarray, confidence: np.ndarray,
                         fractions: tuple[float, ...] = FRACTIONS) -> np.ndarray:
    """Error rate among the most confident ``p`` of the pixels, for each ``p`` of ``fractions``.

    Args:
        bad: (N,) bool, the pixel is wrong (e.g. |d - d_gt| > 2 px).
        confidence: (N,) float, higher = more confident.
        fractions: kept fractions, ascending, in (0, 1].

    Returns:
        (len(fractions),) error rates in 0..1.

    Raises:
        ValueError: no pixels, or shapes that differ.
    """
    bad = np.asarray(bad, bool).ravel()
    conf = np.asarray(confidence, np.float64).ravel()
    if bad.shape != conf.shape or bad.size == 0:
        raise ValueError(f"sparsification needs as many confidences as pixels (>0), got {conf.size} and {bad.size}")
    tie = np.random.default_rng(0).permutation(bad.size)
    order = np.lexsort((tie, -conf))
    cum = np.cumsum(bad[order])
    n = bad.size
    kept = np.maximum(1, np.round(np.asarray(fractions) * n).astype(np.int64))
    return cum[kept - 1] / kept


@dataclass(frozen=True)
class Sparsification:
    """One confidence's sparsification of one pair (or the mean over pairs).

    Attributes:
        curve: error rates at ``FRACTIONS``, 0..1.
        auc: its area.
        optimal: the optimal area for the pair's error rate.
    """

    curve: tuple[float, ...]
    auc: float
    optimal: float

    @property
    def ratio(self) -> float:
        """AUC / optimal (1 = perfect ranking); inf where the pair has no errors and the AUC is not 0."""
        if self.optimal > 0:
            return self.auc / self.optimal
        return 1.0 if self.auc == 0 else math.inf

    def to_dict(self) -> dict:
        return {"fractions": list(FRACTIONS), "curve": [round(v, 6) for v in self.curve], "auc": round(self.auc, 6),
                "optimal_auc": round(self.optimal, 6), "ratio": round(self.ratio, 4)}


def sparsify(pred: np.ndarray, gt: np.ndarray, valid: np.ndarray, confidence: np.ndarray,
             tau: float = DEFAULT_TAU_PX) -> Sparsification:
    """The sparsification of one pair's disparity ranked by ``confidence`` (all (H, W); higher = more confident),
    errors over ``tau`` px, on the pixels where ``valid`` and the ground truth is finite.

    Raises:
        ValueError: no valid pixel, or shapes that differ.
    """
    if not (pred.shape == gt.shape == valid.shape == confidence.shape):
        raise ValueError(f"sparsification: shapes differ {pred.shape}, {gt.shape}, {valid.shape}, {confidence.shape}")
    m = valid.astype(bool) & np.isfinite(gt) & np.isfinite(pred) & np.isfinite(confidence)
    bad = np.abs(pred[m] - gt[m]) > tau
    curve = sparsification_curve(bad, confidence[m])
    return Sparsification(curve=tuple(float(v) for v in curve), auc=area(curve), optimal=optimal_auc(float(bad.mean())))


def mean_sparsification(items: list[Sparsification]) -> Sparsification:
    """The mean curve, AUC and optimal AUC over pairs (the ratio is then mean AUC / mean optimal)."""
    if not items:
        raise ValueError("no sparsification to average")
    return Sparsification(curve=tuple(float(v) for v in np.mean([s.curve for s in items], axis=0)),
                          auc=float(np.mean([s.auc for s in items])),
                          optimal=float(np.mean([s.optimal for s in items])))


#: The confidences a :class:`StereoResult` carries: matchability M (higher = sharper distribution), the
#: negated uncertainty -b (smaller expected error = more confident) and, from a model with a confidence stage, its
#: confidence (the probability of an error within 2 px).
CONFIDENCES = {
    "matchability": lambda r: r.matchability,
    "uncertainty": lambda r: None if r.uncertainty is None else -r.uncertainty,
    "confidence": lambda r: r.confidence,
}


@dataclass
class SparsificationScorer:
    """A :class:`dsm_eval.evaluate.Scorer`: each pair's bad-``tau`` sparsification by matchability, by uncertainty
    and by the confidence where the model gives one, averaged over pairs by :meth:`summary`."""

    tau: float = DEFAULT_TAU_PX
    per_pair: dict[str, list[Sparsification]] = field(default_factory=lambda: {k: [] for k in CONFIDENCES})

    def add(self, sample: StereoSample, result: StereoResult) -> None:
        if sample.disparity is None or sample.valid is None:
            return
        for name, get in CONFIDENCES.items():
            conf = get(result)
            if conf is None:
                continue
            try:
                self.per_pair[name].append(sparsify(result.disparity, sample.disparity, sample.valid, conf, self.tau))
            except ValueError:  # a pair without a valid pixel counts nowhere
                continue

    def summary(self) -> dict:
        """``{confidence: Sparsification.to_dict() of the mean over pairs, with "pairs"}``, confidences with
        pairs only."""
        return {name: {**mean_sparsification(items).to_dict(), "pairs": len(items), "tau_px": self.tau}
                for name, items in self.per_pair.items() if items}

    def table(self) -> str:
        """Plain text: one line per confidence."""
        lines = [f"bad-{self.tau:g} sparsification (Poggi et al. 2021): AUC / optimal AUC, lower is better"]
        for name, s in self.summary().items():
            lines.append(f"  {name:<13} AUC {100 * s['auc']:.2f} %  optimal {100 * s['optimal_auc']:.2f} %  "
                         f"ratio {s['ratio']:.2f}x  (bad-{self.tau:g} of the most confident 50 %: "
                         f"{100 * s['curve'][9]:.1f} %, {s['pairs']} pairs)")
        return "\n".join(lines)
