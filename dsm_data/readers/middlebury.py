"""Middlebury 2014 scenes and MiddEval3 (``im0.png``, ``im1.png``, ``disp0[GT].pfm``, ``mask0nocc.png``,
``calib.txt``)."""

from __future__ import annotations

import logging
import os
from pathlib import Path
from typing import Any

import numpy as np

from dsm_infer.errors import DatasetError

from ..sample import StereoSample
from .common import (PairFiles, StereoDataset, check_shapes, check_split, is_train, missing_error, read_images_and_gt,
                     read_mask, read_pfm_disparity)

#: MiddEval3 resolutions, in order of preference: full, half, quarter.
MIDDLEBURY_RES = ("F", "H", "Q")

logger = logging.getLogger(__name__)

def parse_middlebury_calib(path: str | os.PathLike) -> dict[str, Any]:
    """Parse a Middlebury ``calib.txt``.

    Args:
        path: the file (``key=value`` lines).

    Returns:
        A dict: ``cam0``/``cam1`` as (3, 3) float64 arrays, integral values (``width``, ``height``,
        ``ndisp``, ``isint``, ``vmin``, ``vmax``) as int, other numbers (``doffs``, ``baseline`` in mm,
        ``dyavg``, ``dymax``) as float, anything else as the stripped string.

    Raises:
        DatasetError: unreadable file or a line that is not ``key=value``.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="ascii", errors="replace")
    except OSError as exc:
        raise DatasetError(f"{path}: {exc.strerror or exc}") from exc
    calib: dict[str, Any] = {}
    for lineno, raw in enumerate(text.splitlines(), 1):
        line = raw.strip()
        if not line:
            continue
        key, sep, value = line.partition("=")
        if not sep or not key.strip():
            raise DatasetError(f"{path}:{lineno}: expected key=value, got {line!r}")
        key, value = key.strip(), value.strip()
        if value.startswith("["):
            try:
                rows = [[float(t) for t in row.split()] for row in value.strip("[]").split(";")]
                calib[key] = np.array(rows, dtype=np.float64)
            except ValueError as exc:
                raise DatasetError(f"{path}:{lineno}: bad matrix {value!r}") from exc
            continue
        try:
            number = float(value)
        except ValueError:
            calib[key] = value
            continue
        calib[key] = int(number) if number.is_integer() and "." not in value and "e" not in value.lower() else number
    return calib


def is_middlebury_scene(p: Path) -> bool:
    return (p / "im0.png").is_file()


def _middlebury_scene_dirs(root: Path, split: str) -> list[Path]:
    if is_middlebury_scene(root):
        return [root]
    if not root.is_dir():
        return []
    subdirs = sorted(p for p in root.iterdir() if p.is_dir())
    scenes = [p for p in subdirs if is_middlebury_scene(p)]
    if scenes:  # a 2014 scenes folder, or one trainingX / testX folder of MiddEval3
        return scenes
    # A MiddEval3 root: pick the split folder.
    by_name = {p.name: p for p in subdirs}
    if split in by_name:
        return _middlebury_scene_dirs(by_name[split], split)
    check_split(split, "middlebury")
    prefix = "training" if is_train(split) else "test"
    candidates = [by_name[f"{prefix}{r}"] for r in MIDDLEBURY_RES if f"{prefix}{r}" in by_name]
    if not candidates:
        return []
    if len(candidates) > 1:
        logger.info("%s: several resolutions (%s); using %s (pass split=%r etc. to choose)", root,
                    ", ".join(c.name for c in candidates), candidates[0].name, f"{prefix}Q")
    return _middlebury_scene_dirs(candidates[0], split)


def _load_middlebury(f: PairFiles) -> StereoSample:
    left, right, disp, valid, noc = read_images_and_gt(f, read_pfm_disparity, lambda p: read_mask(p) == 255)
    extra: dict[str, Any] = {}
    if "calib" in f.extra:
        extra["calib"] = parse_middlebury_calib(f.extra["calib"])
    check_shapes(f.name, left, right, disp, noc)
    return StereoSample(f.name, left, right, disp, valid, noc, extra)


def open_middlebury(root: str | os.PathLike, split: str = "training") -> StereoDataset:
    """Open Middlebury 2014 scenes or MiddEval3.

    Args:
        root: a scene folder, a folder of scenes (2014 ``<Scene>-perfect`` folders, or one MiddEval3
            ``trainingQ``-like folder), or a MiddEval3 root holding ``training{F,H,Q}``/``test{F,H,Q}``.
        split: for a MiddEval3 root: ``training``/``testing`` (the full-resolution folder present first,
            F, then H, then Q) or an exact folder name such as ``trainingQ``; ignored otherwise.

    Returns:
        The dataset; names are the scene folder names. Samples carry ``extra["calib"]`` (see
        :func:`parse_middlebury_calib`) and ``noc`` from ``mask0nocc.png`` where present.

    Raises:
        DatasetError: no scene folders, or a scene without im1.png, or a training scene without GT.
    """
    root = Path(root)
    scenes = _middlebury_scene_dirs(root, split)
    if not scenes:
        raise DatasetError(f"{root}: not a Middlebury folder: expected <Scene>/im0.png, im1.png, disp0.pfm "
                           "(2014) or training{F,H,Q}/<Scene>/im0.png, im1.png, disp0GT.pfm (MiddEval3)")
    files, missing_right, missing_gt = [], [], []
    for scene in scenes:
        gt = next((scene / n for n in ("disp0GT.pfm", "disp0.pfm") if (scene / n).is_file()), None)
        if not (scene / "im1.png").is_file():
            missing_right.append(scene / "im1.png")
            continue
        gt_expected = scene.parent.name.startswith("training") or scene.name.endswith(("-perfect", "-imperfect"))
        if gt is None and gt_expected:
            missing_gt.append(scene / ("disp0.pfm" if scene.name.endswith("perfect") else "disp0GT.pfm"))
            continue
        mask = scene / "mask0nocc.png"
        extra = {"calib": scene / "calib.txt"} if (scene / "calib.txt").is_file() else {}
        files.append(PairFiles(scene.name, scene / "im0.png", scene / "im1.png", gt,
                               mask if mask.is_file() else None, extra))
    if missing_right:
        raise missing_error(root, "right images (im1.png)", missing_right)
    if missing_gt:
        raise missing_error(root, "ground-truth disparities (disp0GT.pfm or disp0.pfm)", missing_gt)
    logger.info("middlebury: %d scenes in %s", len(files), root)
    return StereoDataset("middlebury", root, split, files, _load_middlebury)

