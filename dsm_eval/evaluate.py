"""One evaluation loop: a predictor over a dataset with ground truth, scored with :mod:`dsm_eval.metrics`.

``dsm eval``, ``bench/accuracy.py`` and the KITTI training-split scoring (:mod:`dsm_eval.kitti.evaluate`)
all run :func:`evaluate`. It predicts each sample once, records the groups of
:func:`~dsm_eval.metrics.group_counts` (all, non-occluded, the paper's matchable/unmatchable split, the
quantile split by matchability), and hands every (sample, result) to optional *scorers* for what a caller
adds on top: the KITTI devkit's numbers, a classical matcher scored on the same pixels.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from typing import Callable, Iterable, Protocol, Sequence

import numpy as np

from dsm_data.sample import StereoSample
from dsm_infer.errors import DatasetError, InputMismatchError
from dsm_infer.types import StereoResult

from .metrics import (DEFAULT_MATCHABLE_FRACTION, PAPER_UNCERTAINTY_THRESHOLD, ErrorCounts, MetricAccumulator,
                      format_metrics_table, group_counts)

logger = logging.getLogger(__name__)

#: How the JSON reports name the paper's rule.
MATCHABLE_RULE = f"uncertainty B < {PAPER_UNCERTAINTY_THRESHOLD:g} px (paper Table 3: 1/B > 1)"
#: Printed by ``dsm eval`` on a KITTI tree: which of the two KITTI scorers gives the reference figures.
KITTI_REFERENCE_NOTE = ("KITTI reference figures: 'dsm kitti ROOT --split training' scores as the official devkit "
                        "(1/256 px PNG quantisation, background interpolation); the table above is on the "
                        "float maps")


class Predictor(Protocol):
    """Anything with the engine's ``predict``: (H, W, 3) uint8 BGR left and right -> :class:`StereoResult`."""

    def predict(self, left: np.ndarray, right: np.ndarray) -> StereoResult:
        """Predict the left-view disparity (and matchability) of one rectified pair."""
        ...


class Scorer(Protocol):
    """Something that scores each prediction its own way (e.g. :class:`dsm_eval.kitti.evaluate.DevkitScorer`)."""

    def add(self, sample: StereoSample, result: StereoResult) -> None:
        """Score one sample's prediction."""
        ...


#: Extra groups for the main table, computed per sample (e.g. a generator's weak regions).
GroupFn = Callable[[StereoSample, StereoResult], dict[str, ErrorCounts]]


@dataclass(frozen=True)
class EvalReport:
    """What :func:`evaluate` measured.

    Attributes:
        samples: samples evaluated.
        names: their names, in order.
        metrics: per-image error counts by group (see :func:`~dsm_eval.metrics.group_counts`).
        matchable_fraction: the quantile split's share of "most matchable" pixels.
        predict_seconds: wall time spent inside ``predictor.predict``, summed.
    """

    samples: int
    names: tuple[str, ...]
    metrics: MetricAccumulator
    matchable_fraction: float
    predict_seconds: float

    def table(self) -> str:
        """Plain-text table: pixel-weighted rates per group, then the per-image mean of all pixels."""
        return format_metrics_table(self.metrics, self.matchable_fraction)

    def summary(self) -> dict:
        """JSON-able: the rule, the fraction and every group's pixel-weighted and per-image-mean metrics."""
        return {"samples": self.samples, "matchable_rule": MATCHABLE_RULE,
                "matchable_fraction": self.matchable_fraction, "groups": self.metrics.summary()}


def evaluate(predictor: Predictor, dataset: Sequence[StereoSample], *, limit: int | None = None,
             matchable_fraction: float = DEFAULT_MATCHABLE_FRACTION, scorers: Iterable[Scorer] = (),
             extra_groups: GroupFn | None = None,
             progress: Callable[[StereoSample], None] | None = None) -> EvalReport:
    """Predict every sample of ``dataset`` (or its first ``limit``) and score it against its ground truth.

    Args:
        predictor: e.g. a :class:`dsm_infer.engine.StereoEngine`.
        dataset: indexable samples with ``disparity`` and ``valid`` (e.g. ``dsm_data.readers.open_dataset``).
        limit: evaluate only the first ``limit`` samples.
        matchable_fraction: share of each image's GT pixels in the "most matchable" quantile group.
        scorers: also given every (sample, result), in order.
        extra_groups: more groups for the main table, per sample.
        progress: called after each sample.

    Returns:
        The report.

    Raises:
        DatasetError: no samples, or a sample without ground truth.
        InputMismatchError: the predictor returned a disparity of another size than the input.
    """
    n = len(dataset) if limit is None else min(limit, len(dataset))
    if n == 0:
        where = getattr(dataset, "root", "dataset")
        raise DatasetError(f"{where}: no samples in the {getattr(dataset, 'split', 'given')} split")
    scorers = list(scorers)
    acc = MetricAccumulator()
    names: list[str] = []
    seconds = 0.0
    for i in range(n):
        sample = dataset[i]
        if sample.disparity is None or sample.valid is None:
            raise DatasetError(f"{sample.name}: no ground truth to evaluate against")
        t0 = time.perf_counter()
        result = predictor.predict(sample.left, sample.right)
        seconds += time.perf_counter() - t0
        if result.disparity.shape != sample.left.shape[:2]:
            raise InputMismatchError(f"{sample.name}: the predictor returned {result.disparity.shape}, input is "
                                     f"{sample.left.shape[:2]}; evaluation needs the input's resolution")
        groups = group_counts(result.disparity, sample.disparity, sample.valid, noc=sample.noc,
                              uncertainty=result.uncertainty, matchability=result.matchability,
                              fraction=matchable_fraction)
        if extra_groups is not None:
            groups.update(extra_groups(sample, result))
        for group, counts in groups.items():
            acc.add(group, counts)
        for scorer in scorers:
            scorer.add(sample, result)
        names.append(sample.name)
        if progress is not None:
            progress(sample)
    logger.info("evaluated %d samples (%.2f s inference per sample)", n, seconds / n)
    return EvalReport(samples=n, names=tuple(names), metrics=acc, matchable_fraction=matchable_fraction,
                      predict_seconds=seconds)
