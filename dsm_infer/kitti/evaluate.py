"""Run a predictor over a KITTI training split (or read existing result PNGs) and score it with the devkit's rules.

Each prediction is first encoded as the submission PNG would be and decoded again
(:func:`dsm_infer.kitti.devkit.as_submitted`), so the numbers are those the official evaluator would give
for the same maps: 1/256 px quantisation and clipping included. Optionally the disparity PNGs and the
matchability/uncertainty maps are kept (see :func:`dsm_infer.kitti.submission.keep_outputs`).
"""

from __future__ import annotations

import logging
from pathlib import Path

from ..disparity_png import read_disparity_png
from ..errors import KittiError
from .devkit import DevkitReport, as_submitted
from .layout import KittiLayout, read_obj_map
from .pngheader import read_png_header
from .submission import Predictor, ProgressFn, keep_outputs, predict_frame

logger = logging.getLogger(__name__)


def evaluate_training(predictor: Predictor, layout: KittiLayout, *, keep_dir: str | Path | None = None,
                      allow_partial: bool = False, limit: int | None = None,
                      progress: ProgressFn | None = None) -> DevkitReport:
    """Predict every training frame of ``layout`` and evaluate it as the devkit does.

    Args:
        predictor: e.g. a :class:`dsm_infer.engine.StereoEngine`.
        layout: a ``training`` layout from :func:`dsm_infer.kitti.layout.find_kitti`.
        keep_dir: also write ``disparity/``, ``matchability/``, ``uncertainty/`` maps there.
        allow_partial: evaluate even if frames are missing (the numbers are then not the full set's).
        limit: evaluate only the first ``limit`` frames (implies a partial set).
        progress: called after each frame with (name, False).

    Returns:
        The report; ``report.table()`` and ``report.summary()`` give the numbers.

    Raises:
        KittiError: not a training layout, frames missing (without ``allow_partial`` or ``limit``), or a
            result of the wrong size.
        ImageError: an image or GT file is unreadable.
    """
    if layout.split != "training":
        raise KittiError(f"evaluation needs the training split (ground truth), got {layout.split}")
    layout.require_complete(allow_partial or limit is not None)
    pairs = list(layout.pairs)[: limit if limit is not None else None]
    if not pairs:
        raise KittiError(f"{layout.left_dir}: no frames to evaluate")
    keep = Path(keep_dir) if keep_dir is not None else None
    report = DevkitReport(layout.benchmark)
    for pair in pairs:
        result = predict_frame(predictor, pair)
        if keep is not None:
            keep_outputs(keep, pair.name, result)
        est, est_valid = as_submitted(result.disparity)
        if pair.disp_noc is None or pair.disp_occ is None:
            raise KittiError(f"{pair.name}: no ground truth (not a training layout)")
        gt_noc = read_disparity_png(pair.disp_noc)
        gt_occ = read_disparity_png(pair.disp_occ)
        obj = read_obj_map(pair.obj_map) if pair.obj_map is not None else None
        report.add(pair.name, est, est_valid, gt_noc, gt_occ, obj)
        if progress is not None:
            progress(pair.name, False)
    logger.info("evaluated %d KITTI %s training frames", report.num_images, layout.benchmark)
    return report


def evaluate_result_pngs(layout: KittiLayout, results_dir: str | Path, *, allow_partial: bool = False,
                         progress: ProgressFn | None = None) -> DevkitReport:
    """Score existing result PNGs (e.g. another method's, or an unzipped submission) on the training GT.

    Reads ``results_dir/NNNNNN_10.png``, or ``results_dir/disp_0/NNNNNN_10.png`` for 2015 when that folder
    exists, and, like the devkit, stops at the first file that is not 1-channel 16-bit of the GT's size.

    Args:
        layout: a ``training`` layout.
        results_dir: folder with the result PNGs.
        allow_partial: score only the frames that have a result (otherwise every frame needs one).
        progress: called after each frame with (name, False).

    Raises:
        KittiError: not a training layout, results missing, or a result in the wrong format/size.
    """
    if layout.split != "training":
        raise KittiError(f"evaluation needs the training split (ground truth), got {layout.split}")
    results = Path(results_dir)
    if layout.benchmark == "2015" and (results / "disp_0").is_dir():
        results = results / "disp_0"
    if not results.is_dir():
        raise KittiError(f"{results}: no such folder")
    layout.require_complete(allow_partial)
    have = [p for p in layout.pairs if (results / p.filename).is_file()]
    lacking = [p.name for p in layout.pairs if not (results / p.filename).is_file()]
    if lacking and not allow_partial:
        raise KittiError(f"{results}: found {len(have)}/{len(layout.pairs)} result PNGs; missing "
                         f"{', '.join(lacking[:5])}{', ...' if len(lacking) > 5 else ''}")
    if not have:
        raise KittiError(f"{results}: no result PNGs")
    report = DevkitReport(layout.benchmark)
    for pair in have:
        path = results / pair.filename
        info = read_png_header(path)
        h, w = pair.image_size()
        if not info.is_kitti_disparity or (info.height, info.width) != (h, w):
            raise KittiError(f"{path}: input must be png, 1 channel, 16 bit, {w} x {h} px (it is "
                             f"{info.color_name}, {info.bit_depth} bit, {info.width} x {info.height} px)")
        est, est_valid = read_disparity_png(path)
        if pair.disp_noc is None or pair.disp_occ is None:
            raise KittiError(f"{pair.name}: no ground truth (not a training layout)")
        obj = read_obj_map(pair.obj_map) if pair.obj_map is not None else None
        report.add(pair.name, est, est_valid, read_disparity_png(pair.disp_noc), read_disparity_png(pair.disp_occ),
                   obj)
        if progress is not None:
            progress(pair.name, False)
    return report
