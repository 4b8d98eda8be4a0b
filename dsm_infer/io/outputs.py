"""The files ``dsm infer`` writes for one pair, all atomically (temporary name, then rename).

For the left image ``S.png`` and output folder OUT:

==========================  ==================================================================
``S_disparity.png``         uint16, KITTI convention round(d * 256), 0 only for invalid pixels
``S_disparity.pfm``         float32 disparity in px (standard PFM, ``cv2.imread`` reads it back)
``S_disparity_color.png``   8-bit colour view over ``color_range`` (default each image's 2nd..98th percentiles); the range in its text chunk
``S_matchability.pfm``      float32 M = sum P log P (<= 0, higher = more matchable)
``S_matchability.png``      8-bit gray on the fixed scale 255 * (1 + M / log D)
``S_uncertainty.pfm``       float32 expected |error| of the initial disparity in px
``S_uncertainty.png``       8-bit gray 255 * min(b / 8 px, 1): black = certain, white = 8 px or more
``S_confidence.pfm``        a model with a confidence stage: float32 probability (0..1) of an error within 2 px
``S_confidence.png``        the same: 8-bit gray 255 * c (black = surely wrong, white = surely right)
``S_panel.png``             optional: left | disparity colour | matchability, labelled, with colour bars
``S_valid.png``             uint8 mask of the trusted pixels, 255 = trusted (:mod:`.validity`)
``S_info.json``             input paths, inference time, size, scale, calibration, thresholds (for the report)
``S_depth.pfm``             with a calibration: float32 depth in m, 0 where not trusted (:mod:`.depth`)
``S_depth.png``             with a calibration: uint16 depth in mm, 0 where not trusted or beyond 65.535 m
``S_points.ply``            with ``DepthConfig.ply``: trusted pixels as binary PLY, float32 xyz m + uchar rgb
==========================  ==================================================================
"""

from __future__ import annotations

import contextlib
import json
import logging
import os
from pathlib import Path
from typing import Callable, Iterable

import cv2
import numpy as np

from .atomic import write_bytes
from .colormap import (DEFAULT_COLOR_RANGE, color_limits, confidence_gray, disparity_color, matchability_gray,
                       uncertainty_gray)
from ..geometry.depth import DepthConfig, depth_png, point_cloud
from .disparity_png import PNG16_PARAMS, write_disparity_png
from ..errors import OutputError
from .panel import make_panel as _labelled_panel
from .pfm import write_pfm
from .pngtext import add_text
from .ply import write_ply
from ..types import StereoResult
from ..geometry.validity import ValidityConfig, validity_png

logger = logging.getLogger(__name__)

SUFFIXES = {
    "disparity_png": "_disparity.png",
    "disparity_pfm": "_disparity.pfm",
    "disparity_color": "_disparity_color.png",
    "matchability_pfm": "_matchability.pfm",
    "matchability_png": "_matchability.png",
    "uncertainty_pfm": "_uncertainty.pfm",
    "uncertainty_png": "_uncertainty.png",
    "valid": "_valid.png",
    "info": "_info.json",
}
PANEL_SUFFIX = "_panel.png"
#: Files written only for a model with a confidence stage (``StereoResult.confidence``).
CONFIDENCE_SUFFIXES = {"confidence_pfm": "_confidence.pfm", "confidence_png": "_confidence.png"}
#: Files written only with a calibration (``points``: with ``DepthConfig.ply`` too).
DEPTH_SUFFIXES = {"depth_pfm": "_depth.pfm", "depth_png": "_depth.png", "points": "_points.ply"}


def output_paths(out_dir: Path, stem: str, panel: bool = False, depth: bool = False,
                 ply: bool = False, pfm: bool = True, confidence: bool = False) -> dict[str, Path]:
    """The files written for left image stem ``stem``, keyed by kind (``depth``: with a calibration;
    ``ply``: the point cloud too; ``pfm`` off: without the float PFMs, see ``write_outputs``; ``confidence``: a
    model with a confidence stage)."""
    suffixes = dict(SUFFIXES)
    if confidence:
        suffixes.update(CONFIDENCE_SUFFIXES)
    if panel:
        suffixes["panel"] = PANEL_SUFFIX
    if depth:
        suffixes.update({k: v for k, v in DEPTH_SUFFIXES.items() if ply or k != "points"})
    if not pfm:
        suffixes = {k: v for k, v in suffixes.items() if not v.endswith(".pfm")}
    return {kind: Path(out_dir) / f"{stem}{suffix}" for kind, suffix in suffixes.items()}


def remove_stale_temporaries(out_dir: Path, stems: Iterable[str]) -> list[Path]:
    """Delete the temporary files that a run killed while writing pairs ``stems`` left in ``out_dir``
    (:func:`.atomic.atomic_path` names them ``.S_disparity.XXXXXXXX.tmp.png``), in one pass over the folder;
    returns them. Call it before a run writes anything: other stems' temporaries are never matched."""
    targets = {(p.stem, p.suffix) for stem in stems
               for p in output_paths(out_dir, stem, panel=True, depth=True, ply=True, confidence=True).values()}
    removed = []
    with os.scandir(out_dir) as entries:
        for entry in entries:
            base, tmp, suffix = entry.name[1:].rpartition(".tmp")
            target, _, _ = base.rpartition(".")  # ".{target}.{random}.tmp{suffix}"; the random part has no dot
            if entry.name.startswith(".") and tmp and (target, suffix) in targets:
                with contextlib.suppress(OSError):
                    os.unlink(entry.path)
                    removed.append(Path(entry.path))
    return removed


def write_png(path: Path, img: np.ndarray, text: dict[str, str] | None = None) -> None:
    """Encode ``img`` as PNG (with ``text`` chunks) and write it atomically.

    Raises:
        OutputError: the image cannot be encoded or written.
    """
    try:
        ok, buf = cv2.imencode(".png", img, PNG16_PARAMS if img.dtype == np.uint16 else ())
    except cv2.error as exc:
        raise OutputError(f"cannot encode {path}: {str(exc).strip().splitlines()[-1]}") from exc
    if not ok:
        raise OutputError(f"cannot encode {path}")
    write_bytes(path, add_text(buf.tobytes(), text) if text else buf.tobytes())


def make_panel(left: np.ndarray, result: StereoResult, max_disparity: int,
               color_max: float | None = None) -> np.ndarray:
    """Side-by-side view: left | disparity colour | matchability, labelled, with colour bars (:mod:`.panel`).

    Args:
        left: (H, W, 3) uint8 BGR left image.
        result: the engine's result for the pair.
        max_disparity: the model's max disparity (matchability scale, default colour range).
        color_max: top of the disparity colour range; None uses ``max_disparity``.

    Returns:
        (H, 3W, 3) uint8 BGR.
    """
    return _labelled_panel(left, result.disparity, result.matchability, max_disparity, 0.0,
                           color_max or max_disparity)


def write_outputs(result: StereoResult, out_dir: Path, stem: str, *, max_disparity: int,
                  left: np.ndarray | None = None, panel: bool = False,
                  color_max: float | None = None, validity: ValidityConfig | None = None,
                  depth: DepthConfig | None = None, info: dict | None = None,
                  color_range: str | tuple[float, float] = DEFAULT_COLOR_RANGE, pfm: bool = True,
                  extra: dict[Path, Callable[[Path], None]] | None = None) -> list[Path]:
    """Write every output file of one pair; on failure remove the ones already written by this call.

    Args:
        result: the engine's result.
        out_dir: existing output folder.
        stem: the left image's file name without suffix.
        max_disparity: the model's max disparity (fixed visualisation scales).
        left: (H, W, 3) uint8 BGR left image; needed when ``panel`` is set.
        panel: also write ``S_panel.png``.
        color_max: top of the disparity colour range; None uses ``max_disparity``.
        validity: thresholds of ``S_valid.png`` (and of the depth outputs); None: the defaults.
        depth: calibration and point-cloud options; None or without a calibration: no depth files. The
            point cloud needs ``left``.
        info: entries for ``S_info.json`` (e.g. ``name``, ``left``, ``right``, ``seconds``).
        color_range: the disparity colour range, ``fixed`` (0..max disparity), ``auto`` (2nd..98th
            percentiles) or (lo, hi) px (:func:`.colormap.color_limits`); ``color_max`` overrides it.
        pfm: write the float PFMs (disparity, matchability, uncertainty, depth: 4.3 MB a 741x500 pair); off,
            the 8/16-bit PNGs hold the maps (``S_disparity.png``: 1/256 px; ``S_depth.png``: mm).
        extra: more files, path -> writer (e.g. :mod:`dsm_infer.batch.prepare`'s rectified views), written with
            the others and before ``S_info.json``.

    Returns:
        The paths written.

    Raises:
        OutputError: a file cannot be written.
        CalibrationError: the calibration does not fit the image.
    """
    depth = depth or DepthConfig()
    validity = validity or ValidityConfig()
    calibration = depth.calibration_for(stem)
    paths = output_paths(out_dir, stem, panel, depth=calibration is not None, ply=depth.ply, pfm=pfm,
                         confidence=result.confidence is not None)
    if (panel or "points" in paths) and left is None:
        raise ValueError("panel and point cloud need the left image")
    valid = result.validity(validity)
    z = None if calibration is None else result.depth(calibration, validity)
    h, w = result.disparity.shape
    lo, hi = (0.0, float(color_max)) if color_max else color_limits(result.disparity, color_range, max_disparity)
    color_text = {"disparity_range": f"{lo:.2f}:{hi:.2f} px", "colormap": "TURBO (OpenCV)"}
    record = {**(info or {}), "size": [w, h], "scale": result.scale, "refined": result.refined,
              "occlusions_filled": result.occlusions_filled,
              "validity": validity.describe(lr_check=result.right_disparity is not None,
                                            confidence=result.confidence is not None),
              "invalid_zero": validity.invalid_zero, "color_range": [lo, hi],
              "calibration": None if calibration is None else calibration.for_image(h, w).describe()}
    # --invalid-zero: untrusted pixels are 0 in the disparity files (the KITTI PNG's "no value").
    disparity = np.where(valid, result.disparity, np.float32(0)) if validity.invalid_zero else result.disparity
    writers = {
        "disparity_png": lambda p: write_disparity_png(p, result.disparity,
                                                       valid if validity.invalid_zero else None),
        "disparity_pfm": lambda p: write_pfm(p, disparity),
        "disparity_color": lambda p: write_png(p, disparity_color(result.disparity, hi, lo), color_text),
        "matchability_pfm": lambda p: write_pfm(p, result.matchability),
        "matchability_png": lambda p: write_png(p, matchability_gray(result.matchability, max_disparity)),
        "uncertainty_pfm": lambda p: write_pfm(p, result.uncertainty),
        "uncertainty_png": lambda p: write_png(p, uncertainty_gray(result.uncertainty)),
        "confidence_pfm": lambda p: write_pfm(p, result.confidence),
        "confidence_png": lambda p: write_png(p, confidence_gray(result.confidence)),
        "panel": lambda p: write_png(p, _labelled_panel(left, result.disparity, result.matchability, max_disparity,
                                                          lo, hi), color_text),
        "valid": lambda p: write_png(p, validity_png(valid)),
        "info": lambda p: write_bytes(p, (json.dumps(record, indent=1) + "\n").encode()),
        "depth_pfm": lambda p: write_pfm(p, z),
        "depth_png": lambda p: write_png(p, depth_png(z)),
        "points": lambda p: write_ply(p, *point_cloud(z, left, calibration, depth.max_depth),
                                      comment=f"dsm {stem}: trusted pixels, metres, left camera frame"),
    }
    written: list[Path] = []
    # S_info.json last: a pair whose info file exists has all its files (the report and --skip-existing
    # can rely on it even after a run was killed mid-pair).
    order = [(writers[kind], path) for kind, path in paths.items() if kind != "info"]
    order += [(writer, path) for path, writer in (extra or {}).items()] + [(writers["info"], paths["info"])]
    try:
        for writer, path in order:
            writer(path)
            written.append(path)
    except BaseException:
        for p in written:
            with contextlib.suppress(OSError):
                p.unlink()
        raise
    logger.debug("wrote %d files for %s", len(written), stem)
    return written


def prepare_output_dir(out_dir: Path) -> Path:
    """Create ``out_dir`` if needed and check that files can be created in it.

    Raises:
        OutputError: it exists as a file, or cannot be created or written.
    """
    out_dir = Path(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise OutputError(f"output {out_dir} exists and is not a folder")
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"cannot create output folder {out_dir}: {exc.strerror or exc}") from exc
    write_bytes(out_dir / ".dsm-write-test", b"")
    with contextlib.suppress(OSError):
        (out_dir / ".dsm-write-test").unlink()
    return out_dir
