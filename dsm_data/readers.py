"""Readers for stereo datasets in their native layouts (numpy + OpenCV only, no torch).

Supported layouts (see ``FORMATS.md`` sections 1, 2, 4 and 6):

``sceneflow``   FlyingThings3D ``frames_{cleanpass,finalpass}/{TRAIN,TEST}/{A,B,C}/NNNN/{left,right}/NNNN.png``
                with ``disparity/{TRAIN,TEST}/{A,B,C}/NNNN/left/NNNN.pfm``; Monkaa
                ``frames_*/<scene>/{left,right}/`` and Driving
                ``frames_*/<focal>/<direction>/<speed>/{left,right}/``, each with the matching ``disparity/``
                tree. The root is one subset (holding ``frames_*`` and ``disparity``), a folder of subsets
                (``FlyingThings3D/``, ``Monkaa/``, ``Driving/``), or the archives unpacked side by side
                (``flyingthings3d_frames_cleanpass/frames_cleanpass``, ``flyingthings3d_disparity/disparity``,
                as PSMNet lists them). Monkaa and Driving have no test split and belong to ``training``.
``kitti2015``   ``{training,testing}/image_2|image_3/NNNNNN_10.png``; training GT ``disp_occ_0`` (all GT
                pixels), ``disp_noc_0`` (non-occluded) as uint16 PNG / 256 (0 = no GT), ``obj_map``.
``kitti2012``   ``{training,testing}/colored_0|colored_1`` (or grayscale ``image_0|image_1``), GT
                ``disp_occ`` and ``disp_noc``.
``middlebury``  2014 scenes ``<Scene>-{perfect,imperfect}/im0.png, im1.png, disp0.pfm, calib.txt`` and
                MiddEval3 ``{training,test}{F,H,Q}/<Scene>/im0.png, im1.png, disp0GT.pfm, mask0nocc.png,
                calib.txt``. +INF (and values <= 0) mean no GT; ``mask0nocc.png == 255`` is non-occluded.
``procedural``  a folder written by :func:`dsm_data.procedural.write_procedural_split`.

Every dataset lists its files once, when opened, in a sorted deterministic order, and checks that each
left image has its right image and (for splits with ground truth) its disparity, so a broken tree fails
at once with a :class:`~dsm_infer.errors.DatasetError` that names what is missing. Samples are loaded
lazily by ``dataset[i]``.
"""

from __future__ import annotations

import json
import logging
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator

import cv2
import numpy as np

from dsm_infer.disparity_png import read_disparity_png
from dsm_infer.errors import DatasetError, ImageError, InputMismatchError
from dsm_infer.imageio import read_image, to_bgr8
from dsm_infer.pfm import read_pfm
from .procedural import FORMAT_TAG as PROCEDURAL_FORMAT_TAG
from .procedural import META_FILE as PROCEDURAL_META_FILE
from .sample import StereoSample

logger = logging.getLogger(__name__)

KINDS = ("procedural", "sceneflow", "kitti2015", "kitti2012", "middlebury")
_TRAIN_SPLITS = ("training", "train")
_TEST_SPLITS = ("testing", "test")
_SCENEFLOW_IMAGE_SUFFIXES = (".png", ".webp")
_SCENEFLOW_PASSES = ("finalpass", "cleanpass")
_MIDDLEBURY_RES = ("F", "H", "Q")

__all__ = ["KINDS", "PairFiles", "StereoDataset", "detect_kind", "open_dataset", "open_kitti2012",
           "open_kitti2015", "open_middlebury", "open_procedural", "open_sceneflow", "parse_middlebury_calib",
           "to_bgr8"]


@dataclass(frozen=True)
class PairFiles:
    """The files of one sample.

    Attributes:
        name: identifier unique within the dataset.
        left: left image.
        right: right image.
        disparity: left-view ground-truth disparity, or None (test splits).
        noc: non-occluded ground truth or mask (format depends on the dataset), or None.
        extra: further files by role (``obj_map``, ``calib``, ``weak``).
    """

    name: str
    left: Path
    right: Path
    disparity: Path | None = None
    noc: Path | None = None
    extra: dict[str, Path] = field(default_factory=dict)


class StereoDataset:
    """A list of stereo samples on disk, loaded lazily.

    Attributes:
        kind: dataset kind (one of ``KINDS``).
        root: the folder it was opened from.
        split: the split that was read.
        names: sample names, in dataset order.
        files: the :class:`PairFiles` of every sample, in dataset order.
    """

    def __init__(self, kind: str, root: Path, split: str, files: list[PairFiles],
                 loader: Callable[[PairFiles], StereoSample]) -> None:
        self.kind = kind
        self.root = root
        self.split = split
        self.files = files
        self.names = [f.name for f in files]
        self._loader = loader

    def __len__(self) -> int:
        return len(self.files)

    def __getitem__(self, i: int) -> StereoSample:
        """Load sample ``i`` (negative indices count from the end).

        Raises:
            IndexError: ``i`` out of range.
            ImageError: an image cannot be read.
            InputMismatchError: left, right and ground truth differ in size.
        """
        if not -len(self) <= i < len(self):
            raise IndexError(f"sample {i} out of range: {self.kind} dataset {self.root} has {len(self)} samples")
        return self._loader(self.files[i])

    def __iter__(self) -> Iterator[StereoSample]:
        for i in range(len(self)):
            yield self[i]

    def __repr__(self) -> str:
        return f"StereoDataset(kind={self.kind!r}, root={str(self.root)!r}, split={self.split!r}, n={len(self)})"


# ---- shared helpers -------------------------------------------------------------------------------


def _is_train(split: str) -> bool:
    return split.lower() in _TRAIN_SPLITS


def _is_test(split: str) -> bool:
    return split.lower() in _TEST_SPLITS


def _check_split(split: str, kind: str) -> None:
    if not (_is_train(split) or _is_test(split)):
        raise DatasetError(f"unknown {kind} split {split!r}: expected 'training' or 'testing'")


def _missing(root: Path, what: str, paths: list[Path]) -> DatasetError:
    """A DatasetError naming up to three missing files and how many there are."""
    shown = ", ".join(str(p) for p in paths[:3])
    more = f" and {len(paths) - 3} more" if len(paths) > 3 else ""
    return DatasetError(f"{root}: {len(paths)} {what} missing: {shown}{more}")


def _listing(folder: Path) -> dict[str, Path]:
    """Files of a folder by name (empty when the folder does not exist)."""
    try:
        with os.scandir(folder) as it:
            return {e.name: Path(e.path) for e in it if e.is_file()}
    except FileNotFoundError:
        return {}
    except OSError as exc:
        raise DatasetError(f"{folder}: cannot list folder ({exc.strerror or exc})") from exc


def _check_shapes(name: str, left: np.ndarray, right: np.ndarray, *maps: np.ndarray | None) -> None:
    if left.shape != right.shape:
        raise InputMismatchError(f"{name}: left image is {left.shape[1]}x{left.shape[0]} but right image is "
                                 f"{right.shape[1]}x{right.shape[0]}")
    for m in maps:
        if m is not None and m.shape[:2] != left.shape[:2]:
            raise InputMismatchError(f"{name}: ground truth is {m.shape[1]}x{m.shape[0]} but the images are "
                                     f"{left.shape[1]}x{left.shape[0]}")


def _read_mask(path: Path) -> np.ndarray:
    """Read an 8-bit mask image as (H, W) uint8 (first channel if it has several)."""
    img = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise ImageError(f"{path}: not a readable image")
    if img.ndim == 3:
        img = img[:, :, 0]
    if img.dtype == np.uint16:
        img = (img // 257).astype(np.uint8)
    return img


def _read_pfm_disparity(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """PFM disparity as (disparity with invalid set to 0, valid); +INF, NaN and d <= 0 are invalid."""
    d = read_pfm(path)
    if d.ndim == 3:  # some tools write 3 identical channels
        d = d[:, :, 0]
    valid = np.isfinite(d) & (d > 0)
    return np.where(valid, d, 0.0).astype(np.float32), valid


# ---- SceneFlow ------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _SceneFlowSubset:
    """One SceneFlow subset: its frames folder per render pass and its disparity folder."""

    name: str
    frames: dict[str, Path]
    disparity: Path


def _sceneflow_subsets(root: Path) -> list[_SceneFlowSubset]:
    """SceneFlow subsets at or below root, in either of the two common layouts.

    Freiburg archives unpacked into one folder per subset: ``<subset>/frames_cleanpass``,
    ``<subset>/frames_finalpass``, ``<subset>/disparity`` (or root itself is such a folder). Unpacked
    side by side as PSMNet lists them: ``<x>_frames_cleanpass/frames_cleanpass``,
    ``<x>_disparity/disparity`` for x in flyingthings3d, monkaa, driving.
    """
    def direct(p: Path) -> _SceneFlowSubset | None:
        frames = {ps: p / f"frames_{ps}" for ps in _SCENEFLOW_PASSES if (p / f"frames_{ps}").is_dir()}
        if frames and (p / "disparity").is_dir():
            return _SceneFlowSubset(p.name, frames, p / "disparity")
        return None

    if not root.is_dir():
        return []
    own = direct(root)
    if own is not None:
        return [own]
    subdirs = sorted(p for p in root.iterdir() if p.is_dir())
    subsets = [sub for sub in map(direct, subdirs) if sub is not None]
    for p in subdirs:  # side-by-side layout
        if not p.name.endswith("_disparity") or not (p / "disparity").is_dir():
            continue
        prefix = p.name[: -len("_disparity")]
        candidates = {ps: root / f"{prefix}_frames_{ps}" / f"frames_{ps}" for ps in _SCENEFLOW_PASSES}
        frames = {ps: c for ps, c in candidates.items() if c.is_dir()}
        if frames:
            subsets.append(_SceneFlowSubset(prefix, frames, p / "disparity"))
    return sorted(subsets, key=lambda sub: sub.name)


def _sceneflow_pairs(subset: _SceneFlowSubset, split: str, render_pass: str | None, prefix: str) -> list[PairFiles]:
    if render_pass is None:
        render_pass = next(ps for ps in _SCENEFLOW_PASSES if ps in subset.frames)
    if render_pass not in subset.frames:
        raise DatasetError(f"SceneFlow subset {subset.name}: no frames_{render_pass} folder")
    frames = subset.frames[render_pass]
    disparity = subset.disparity
    split_dirs = {p.name.upper(): p for p in frames.iterdir() if p.is_dir() and p.name.upper() in ("TRAIN", "TEST")}
    if split_dirs:  # FlyingThings3D: TRAIN / TEST, each with A, B, C
        want = "TRAIN" if _is_train(split) else "TEST"
        if want not in split_dirs:
            logger.info("%s has no %s folder", frames, want)
            return []
        tops = [split_dirs[want]]
    elif _is_train(split):  # Monkaa, Driving: training data only
        tops = [frames]
    else:
        return []

    pairs: list[PairFiles] = []
    missing_right: list[Path] = []
    missing_gt: list[Path] = []
    for top in tops:
        left_dirs = sorted(p for p in top.rglob("left") if p.is_dir())
        for left_dir in left_dirs:
            rel_dir = left_dir.relative_to(frames)
            rights = _listing(left_dir.parent / "right")
            gts = _listing(disparity / rel_dir)
            for name, left in sorted(_listing(left_dir).items()):
                if left.suffix.lower() not in _SCENEFLOW_IMAGE_SUFFIXES:
                    continue
                right = rights.get(name)
                gt = gts.get(Path(name).stem + ".pfm")
                if right is None:
                    missing_right.append(left_dir.parent / "right" / name)
                if gt is None:
                    missing_gt.append(disparity / rel_dir / (Path(name).stem + ".pfm"))
                if right is None or gt is None:
                    continue
                sample = "/".join((*rel_dir.parent.parts, Path(name).stem))
                pairs.append(PairFiles(f"{prefix}{sample}", left, right, gt))
    if missing_right:
        raise _missing(frames, "right images", missing_right)
    if missing_gt:
        raise _missing(disparity, "disparity files (disparity/.../left/*.pfm)", missing_gt)
    return pairs


def _load_sceneflow(f: PairFiles) -> StereoSample:
    left, right = read_image(f.left), read_image(f.right)
    disp = read_pfm(f.disparity)
    if disp.ndim == 3:
        disp = disp[:, :, 0]
    _check_shapes(f.name, left, right, disp)
    valid = np.isfinite(disp)
    return StereoSample(f.name, left, right, np.where(valid, disp, 0.0).astype(np.float32), valid, None)


def open_sceneflow(root: str | os.PathLike, split: str = "training", render_pass: str | None = None) -> StereoDataset:
    """Open SceneFlow (FlyingThings3D, Monkaa, Driving) in the Freiburg layout.

    Args:
        root: one subset (holding ``frames_*pass`` and ``disparity``), a folder of such subsets, or a
            folder with the archives unpacked side by side (``flyingthings3d_frames_cleanpass/
            frames_cleanpass``, ``flyingthings3d_disparity/disparity``, ...).
        split: ``training`` (FlyingThings3D TRAIN, Monkaa, Driving) or ``testing`` (FlyingThings3D TEST).
        render_pass: ``finalpass`` or ``cleanpass``; default: finalpass where present, else cleanpass.

    Returns:
        The dataset; names are ``[<subset>/]<path below the pass folder without left/>/<frame>``, e.g.
        ``TRAIN/A/0000/0006`` or ``Monkaa/a_rain_of_stones_x2/0006``.

    Raises:
        DatasetError: no SceneFlow subset, a bad split, or a left image without its right image or GT.
    """
    root = Path(root)
    _check_split(split, "sceneflow")
    if render_pass is not None and render_pass not in _SCENEFLOW_PASSES:
        raise DatasetError(f"unknown SceneFlow render pass {render_pass!r}: expected one of {_SCENEFLOW_PASSES}")
    subsets = _sceneflow_subsets(root)
    if not subsets:
        raise DatasetError(f"{root}: not a SceneFlow folder: expected frames_finalpass/ or frames_cleanpass/ "
                           "next to disparity/, or sub-folders (FlyingThings3D/, Monkaa/, Driving/) holding them")
    files: list[PairFiles] = []
    single = len(subsets) == 1 and subsets[0].disparity.parent == root
    for subset in subsets:
        files += _sceneflow_pairs(subset, split, render_pass, "" if single else f"{subset.name}/")
    logger.info("sceneflow %s: %d pairs from %d subset(s) in %s", split, len(files), len(subsets), root)
    return StereoDataset("sceneflow", root, split, files, _load_sceneflow)


# ---- KITTI ----------------------------------------------------------------------------------------


def _kitti_split_dir(root: Path, split: str, markers: tuple[str, ...], kind: str) -> Path:
    """The folder holding the image sub-folders: ``root/<split>`` or root itself."""
    _check_split(split, kind)
    if any((root / m).is_dir() for m in markers):
        return root
    name = "training" if _is_train(split) else "testing"
    d = root / name
    if not d.is_dir():
        raise DatasetError(f"{root}: no {name}/ folder (expected {kind} layout {name}/{markers[0]}/...)")
    return d


def _kitti_pairs(base: Path, left_dir: str, right_dir: str, gt_dir: str | None, noc_dir: str | None,
                 extra_dirs: dict[str, str], require_gt: bool) -> list[PairFiles]:
    lefts = {n: p for n, p in _listing(base / left_dir).items() if n.endswith("_10.png")}
    if not lefts:
        raise DatasetError(f"{base / left_dir}: no left images (*_10.png)")
    rights = _listing(base / right_dir)
    gts = _listing(base / gt_dir) if gt_dir else {}
    nocs = _listing(base / noc_dir) if noc_dir else {}
    extras = {role: _listing(base / d) for role, d in extra_dirs.items()}
    if require_gt and gt_dir and not gts:
        raise DatasetError(f"{base}: no ground truth: expected {gt_dir}/NNNNNN_10.png next to {left_dir}/")
    missing_right = [base / right_dir / n for n in sorted(lefts) if n not in rights]
    if missing_right:
        raise _missing(base, f"right images ({right_dir}/)", missing_right)
    if gts:
        missing_gt = [base / gt_dir / n for n in sorted(lefts) if n not in gts]
        if missing_gt:
            raise _missing(base, f"ground-truth files ({gt_dir}/)", missing_gt)
    if nocs:
        missing_noc = [base / noc_dir / n for n in sorted(lefts) if n not in nocs]
        if missing_noc:
            raise _missing(base, f"non-occluded ground-truth files ({noc_dir}/)", missing_noc)
    pairs = []
    for n in sorted(lefts):
        extra = {role: listing[n] for role, listing in extras.items() if n in listing}
        pairs.append(PairFiles(n[:-4], lefts[n], rights[n], gts.get(n), nocs.get(n), extra))
    return pairs


def _read_images_and_gt(f: PairFiles, read_disparity, read_noc):
    """Left, right, GT disparity and its valid mask, non-occluded mask (within valid) of ``f``; GT parts None
    where ``f`` has none. ``read_disparity(path) -> (disp, valid)``; ``read_noc(path) -> bool mask``."""
    left, right = read_image(f.left), read_image(f.right)
    disp = valid = noc = None
    if f.disparity is not None:
        disp, valid = read_disparity(f.disparity)
    if f.noc is not None:
        noc = read_noc(f.noc)
        if valid is not None:
            noc &= valid
    return left, right, disp, valid, noc


def _load_kitti(f: PairFiles) -> StereoSample:
    left, right, disp, valid, noc = _read_images_and_gt(f, read_disparity_png,
                                                        lambda p: read_disparity_png(p)[1])
    extra: dict[str, Any] = {}
    if "obj_map" in f.extra:
        extra["obj_map"] = _read_mask(f.extra["obj_map"])
    _check_shapes(f.name, left, right, disp, noc, extra.get("obj_map"))
    return StereoSample(f.name, left, right, disp, valid, noc, extra)


def open_kitti2015(root: str | os.PathLike, split: str = "training") -> StereoDataset:
    """Open KITTI 2015 stereo (``data_scene_flow``).

    Args:
        root: the folder holding ``training/`` and ``testing/``, or one of them.
        split: ``training`` (with GT) or ``testing`` (images only).

    Returns:
        The dataset; names are ``NNNNNN_10``; samples carry ``noc`` from ``disp_noc_0`` and
        ``extra["obj_map"]`` (uint8, 0 = background) where present.

    Raises:
        DatasetError: missing folders, or a left image without its right image or ground truth.
    """
    root = Path(root)
    base = _kitti_split_dir(root, split, ("image_2",), "kitti2015")
    has_gt = (base / "disp_occ_0").is_dir()
    if _is_train(split) and not has_gt and base.name == "training":
        raise DatasetError(f"{base}: no disp_occ_0/ folder (KITTI 2015 training ground truth)")
    files = _kitti_pairs(base, "image_2", "image_3", "disp_occ_0" if has_gt else None,
                         "disp_noc_0" if (base / "disp_noc_0").is_dir() else None,
                         {"obj_map": "obj_map"} if (base / "obj_map").is_dir() else {}, has_gt)
    logger.info("kitti2015 %s: %d pairs in %s", split, len(files), base)
    return StereoDataset("kitti2015", root, split, files, _load_kitti)


def open_kitti2012(root: str | os.PathLike, split: str = "training") -> StereoDataset:
    """Open KITTI 2012 stereo (``data_stereo_flow``).

    Colour images (``colored_0``/``colored_1``) are used where present, else the grayscale
    ``image_0``/``image_1`` (converted to 3-channel BGR).

    Args:
        root: the folder holding ``training/`` and ``testing/``, or one of them.
        split: ``training`` (with GT ``disp_occ``, ``disp_noc``) or ``testing``.

    Returns:
        The dataset; names are ``NNNNNN_10``.

    Raises:
        DatasetError: missing folders, or a left image without its right image or ground truth.
    """
    root = Path(root)
    base = _kitti_split_dir(root, split, ("colored_0", "image_0"), "kitti2012")
    if (base / "colored_0").is_dir():
        left_dir, right_dir = "colored_0", "colored_1"
    elif (base / "image_0").is_dir():
        left_dir, right_dir = "image_0", "image_1"
    else:
        raise DatasetError(f"{base}: no colored_0/ or image_0/ folder (KITTI 2012 left images)")
    has_gt = (base / "disp_occ").is_dir()
    if _is_train(split) and not has_gt and base.name == "training":
        raise DatasetError(f"{base}: no disp_occ/ folder (KITTI 2012 training ground truth)")
    files = _kitti_pairs(base, left_dir, right_dir, "disp_occ" if has_gt else None,
                         "disp_noc" if (base / "disp_noc").is_dir() else None, {}, has_gt)
    logger.info("kitti2012 %s: %d pairs (%s) in %s", split, len(files), left_dir, base)
    return StereoDataset("kitti2012", root, split, files, _load_kitti)


# ---- Middlebury -----------------------------------------------------------------------------------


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


def _is_middlebury_scene(p: Path) -> bool:
    return (p / "im0.png").is_file()


def _middlebury_scene_dirs(root: Path, split: str) -> list[Path]:
    if _is_middlebury_scene(root):
        return [root]
    if not root.is_dir():
        return []
    subdirs = sorted(p for p in root.iterdir() if p.is_dir())
    scenes = [p for p in subdirs if _is_middlebury_scene(p)]
    if scenes:  # a 2014 scenes folder, or one trainingX / testX folder of MiddEval3
        return scenes
    # A MiddEval3 root: pick the split folder.
    by_name = {p.name: p for p in subdirs}
    if split in by_name:
        return _middlebury_scene_dirs(by_name[split], split)
    _check_split(split, "middlebury")
    prefix = "training" if _is_train(split) else "test"
    candidates = [by_name[f"{prefix}{r}"] for r in _MIDDLEBURY_RES if f"{prefix}{r}" in by_name]
    if not candidates:
        return []
    if len(candidates) > 1:
        logger.info("%s: several resolutions (%s); using %s (pass split=%r etc. to choose)", root,
                    ", ".join(c.name for c in candidates), candidates[0].name, f"{prefix}Q")
    return _middlebury_scene_dirs(candidates[0], split)


def _load_middlebury(f: PairFiles) -> StereoSample:
    left, right, disp, valid, noc = _read_images_and_gt(f, _read_pfm_disparity, lambda p: _read_mask(p) == 255)
    extra: dict[str, Any] = {}
    if "calib" in f.extra:
        extra["calib"] = parse_middlebury_calib(f.extra["calib"])
    _check_shapes(f.name, left, right, disp, noc)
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
        raise _missing(root, "right images (im1.png)", missing_right)
    if missing_gt:
        raise _missing(root, "ground-truth disparities (disp0GT.pfm or disp0.pfm)", missing_gt)
    logger.info("middlebury: %d scenes in %s", len(files), root)
    return StereoDataset("middlebury", root, split, files, _load_middlebury)


# ---- procedural folders ---------------------------------------------------------------------------


def _load_procedural(f: PairFiles) -> StereoSample:
    left, right = read_image(f.left), read_image(f.right)
    disp = valid = noc = None
    extra: dict[str, Any] = {}
    if f.disparity is not None:
        disp = read_pfm(f.disparity)
        valid = np.isfinite(disp)
        disp = np.where(valid, disp, 0.0).astype(np.float32)
    if f.noc is not None:
        noc = _read_mask(f.noc) == 255
    if "weak" in f.extra:
        extra["weak"] = _read_mask(f.extra["weak"]) == 255
    _check_shapes(f.name, left, right, disp, noc, extra.get("weak"))
    return StereoSample(f.name, left, right, disp, valid, noc, extra)


def open_procedural(root: str | os.PathLike, split: str = "training") -> StereoDataset:
    """Open a folder written by :func:`~dsm_data.procedural.write_procedural_split`.

    Args:
        root: folder with ``left/``, ``right/``, ``disparity/`` (and ``noc/``, ``weak/``,
            ``procedural.json``).
        split: ignored (the folder holds one split, recorded in ``procedural.json``).

    Returns:
        The dataset; names are the file stems (``NNNNNN``); samples carry ``extra["weak"]``.

    Raises:
        DatasetError: missing folders, a bad ``procedural.json``, or an image without its partners.
    """
    root = Path(root)
    meta_path = root / PROCEDURAL_META_FILE
    names: list[str] | None = None
    if meta_path.is_file():
        try:
            meta = json.loads(meta_path.read_text())
        except (OSError, ValueError) as exc:
            raise DatasetError(f"{meta_path}: not readable JSON ({exc})") from exc
        if not isinstance(meta, dict) or meta.get("format") != PROCEDURAL_FORMAT_TAG:
            raise DatasetError(f"{meta_path}: not a procedural split (format tag {PROCEDURAL_FORMAT_TAG!r} missing)")
        names = [str(n) for n in meta.get("names", [])] or None
    if not (root / "left").is_dir() or not (root / "right").is_dir():
        raise DatasetError(f"{root}: not a procedural folder: expected left/, right/ and disparity/ "
                           f"(and {PROCEDURAL_META_FILE})")
    lefts = {Path(n).stem: p for n, p in _listing(root / "left").items() if n.endswith(".png")}
    if names is None:
        names = sorted(lefts)
    listings = {sub: _listing(root / sub) for sub in ("right", "disparity", "noc", "weak")}
    missing = [root / "left" / f"{n}.png" for n in names if n not in lefts]
    missing += [root / sub / f"{n}{ext}" for n in names for sub, ext in (("right", ".png"), ("disparity", ".pfm"))
                if f"{n}{ext}" not in listings[sub]]
    if missing:
        raise _missing(root, "procedural files", missing)
    files = []
    for n in sorted(names):
        weak = listings["weak"].get(f"{n}.png")
        files.append(PairFiles(n, lefts[n], listings["right"][f"{n}.png"], listings["disparity"][f"{n}.pfm"],
                               listings["noc"].get(f"{n}.png"), {"weak": weak} if weak else {}))
    logger.info("procedural: %d pairs in %s", len(files), root)
    return StereoDataset("procedural", root, split, files, _load_procedural)


# ---- detection and the common entry point ---------------------------------------------------------


def detect_kind(root: str | os.PathLike) -> str:
    """Guess a dataset's kind from its folder layout.

    Args:
        root: dataset folder.

    Returns:
        One of ``KINDS``.

    Raises:
        DatasetError: root is not a folder, or no known layout matches.
    """
    root = Path(root)
    if not root.is_dir():
        raise DatasetError(f"{root}: no such folder")
    if (root / PROCEDURAL_META_FILE).is_file() or all((root / d).is_dir() for d in ("left", "right", "disparity")):
        return "procedural"
    bases = [root] + [root / s for s in ("training", "testing") if (root / s).is_dir()]
    if any((b / "image_2").is_dir() for b in bases):
        return "kitti2015"
    if any((b / "colored_0").is_dir() or (b / "image_0").is_dir() for b in bases):
        return "kitti2012"
    if _sceneflow_subsets(root):
        return "sceneflow"
    subdirs = [p for p in root.iterdir() if p.is_dir()]
    if (_is_middlebury_scene(root) or any(_is_middlebury_scene(p) for p in subdirs)
            or any(p.name[:-1] in ("training", "test") and p.name[-1:] in _MIDDLEBURY_RES for p in subdirs)):
        return "middlebury"
    raise DatasetError(
        f"{root}: unknown dataset layout; expected one of: procedural (left/, right/, disparity/, "
        f"{PROCEDURAL_META_FILE}), KITTI 2015 (training/image_2, image_3, disp_occ_0), KITTI 2012 "
        "(training/colored_0 or image_0, disp_occ), SceneFlow (frames_finalpass/ or frames_cleanpass/ with "
        "disparity/), Middlebury (<Scene>/im0.png, im1.png, disp0.pfm or MiddEval3 trainingQ/<Scene>/...)")


_OPENERS: dict[str, Callable[[Path, str], StereoDataset]] = {
    "procedural": open_procedural,
    "sceneflow": open_sceneflow,
    "kitti2015": open_kitti2015,
    "kitti2012": open_kitti2012,
    "middlebury": open_middlebury,
}


def open_dataset(root: str | os.PathLike, kind: str = "auto", split: str = "training") -> StereoDataset:
    """Open a stereo dataset in its native layout.

    Args:
        root: dataset folder.
        kind: ``auto`` (detect from the folder, see :func:`detect_kind`), ``kitti`` (detect 2015 or 2012)
            or one of ``KINDS``.
        split: ``training`` or ``testing`` (see the per-kind ``open_*`` functions for details).

    Returns:
        A lazily loading :class:`StereoDataset`.

    Raises:
        DatasetError: unknown kind, unknown layout, or missing or mismatched files.
    """
    root = Path(root)
    if kind in ("auto", "kitti"):
        detected = detect_kind(root)
        if kind == "kitti" and detected not in ("kitti2015", "kitti2012"):
            raise DatasetError(f"{root}: not a KITTI folder (looks like {detected}); expected training/image_2 "
                               "(KITTI 2015) or training/colored_0 or image_0 (KITTI 2012)")
        kind = detected
        logger.debug("%s: detected %s", root, kind)
    elif kind not in _OPENERS:
        raise DatasetError(f"unknown dataset kind {kind!r}: expected 'auto' or one of {', '.join(KINDS)}")
    if not root.is_dir():
        raise DatasetError(f"{root}: no such folder")
    return _OPENERS[kind](root, split)
