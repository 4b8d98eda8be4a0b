"""The KITTI Stereo 2015 / 2012 folder layout: the one place that knows its folder names, frame names and
counts. The dataset reader (:mod:`dsm_data.readers.kitti`) and the KITTI packaging and scoring
(:mod:`dsm_eval.kitti`) both use it.

Layouts (FORMATS §1.1, §2.1, §9)::

    2015 (data_scene_flow)   {training,testing}/image_2/NNNNNN_10.png   left
                             {training,testing}/image_3/NNNNNN_10.png   right
                             training/disp_occ_0, disp_noc_0, obj_map   GT (uint16/256) and objects
    2012 (data_stereo_flow)  {training,testing}/colored_0, colored_1    colour left/right
                             (falling back to the grayscale image_0, image_1)
                             training/disp_occ, disp_noc                GT

Only the reference frame ``_10`` is used; ``_11`` is the next frame. The evaluators look for exactly
``%06d_10.png`` for ``i`` in ``range(N)`` with N = 200 (2015 test and train), 195 (2012 test) and 194
(2012 train); :attr:`KittiLayout.missing` lists the ones this tree lacks.
"""

from __future__ import annotations

import logging
import os
import re
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from dsm_infer.errors import ImageError, KittiError

logger = logging.getLogger(__name__)

BENCHMARKS = ("2015", "2012")
SPLITS = ("testing", "training")
#: Number of pairs the official evaluators expect, by (benchmark, split).
EXPECTED_COUNTS = {("2015", "testing"): 200, ("2015", "training"): 200,
                   ("2012", "testing"): 195, ("2012", "training"): 194}
#: (left, right) image folders in order of preference.
IMAGE_DIRS = {"2015": (("image_2", "image_3"),),
              "2012": (("colored_0", "colored_1"), ("image_0", "image_1"))}
#: Training GT folders: (all pixels "occ", non-occluded "noc", object map or None).
GT_DIRS = {"2015": ("disp_occ_0", "disp_noc_0", "obj_map"), "2012": ("disp_occ", "disp_noc", None)}

#: The reference frame of a pair (``_11`` is the next frame, not used for stereo).
FRAME_SUFFIX = "_10.png"
_NAME = re.compile(r"^\d{6}_10\.png$")
#: How many names an error message lists before "... (N in all)".
SHOWN_NAMES = 5


def expected_names(benchmark: str, split: str) -> list[str]:
    """The frame names (without ``.png``) the evaluator reads, e.g. ``000000_10`` ... ``000199_10``."""
    _check_args(benchmark, split)
    return [f"{i:06d}_10" for i in range(EXPECTED_COUNTS[(benchmark, split)])]


def _check_args(benchmark: str, split: str) -> None:
    if benchmark not in BENCHMARKS:
        raise KittiError(f"unknown KITTI benchmark {benchmark!r}; expected one of {', '.join(BENCHMARKS)}")
    if split not in SPLITS:
        raise KittiError(f"unknown KITTI split {split!r}; expected one of {', '.join(SPLITS)}")


def summarize_names(names: list[str] | tuple[str, ...], limit: int = SHOWN_NAMES) -> str:
    """``"a, b, c, ... (12 in all)"`` for error messages."""
    names = list(names)
    if len(names) <= limit:
        return ", ".join(names)
    return ", ".join(names[:limit]) + f", ... ({len(names)} in all)"


@dataclass(frozen=True)
class KittiPair:
    """One frame of a KITTI split.

    Attributes:
        name: frame name without extension, e.g. ``000005_10``.
        left: left image path.
        right: right image path.
        disp_occ: GT over all pixels with GT (training only).
        disp_noc: GT over non-occluded pixels (training only).
        obj_map: 2015 object map, 0 = background, > 0 = foreground (2015 training only).
    """

    name: str
    left: Path
    right: Path
    disp_occ: Path | None = None
    disp_noc: Path | None = None
    obj_map: Path | None = None

    @property
    def filename(self) -> str:
        """``NNNNNN_10.png``, the name of this frame's result file."""
        return self.name + ".png"


@dataclass(frozen=True)
class KittiLayout:
    """The pairs found in one split of a KITTI tree.

    Attributes:
        benchmark: ``"2015"`` or ``"2012"``.
        split: ``"testing"`` or ``"training"``.
        root: the split folder (``.../testing``).
        left_dir: folder of the left images.
        right_dir: folder of the right images.
        pairs: the frames found, sorted by name.
        expected_count: how many frames the evaluator expects.
    """

    benchmark: str
    split: str
    root: Path
    left_dir: Path
    right_dir: Path
    pairs: tuple[KittiPair, ...]
    expected_count: int

    @property
    def missing(self) -> tuple[str, ...]:
        """Expected frame names that this tree lacks."""
        have = {p.name for p in self.pairs}
        return tuple(n for n in expected_names(self.benchmark, self.split) if n not in have)

    @property
    def extra(self) -> tuple[str, ...]:
        """Frames found whose number is outside the evaluator's range (ignored by it)."""
        want = set(expected_names(self.benchmark, self.split))
        return tuple(p.name for p in self.pairs if p.name not in want)

    @property
    def is_complete(self) -> bool:
        """All expected frames are present."""
        return not self.missing

    def check_complete(self, allow_partial: bool = False, limit: int | None = None) -> None:
        """The completeness rule of every KITTI run: all expected frames, unless ``allow_partial`` or, on the
        training split, a ``limit`` (which asks for a partial set).

        Raises:
            KittiError: frames are missing and neither applies.
        """
        missing = self.missing
        if missing and not (allow_partial or (self.split == "training" and limit is not None)):
            raise KittiError(
                f"found {self.expected_count - len(missing)}/{self.expected_count} KITTI {self.benchmark} "
                f"{self.split} pairs in {self.left_dir}; missing {summarize_names(missing)} "
                "(the evaluator needs all of them; use --allow-partial to go on anyway)")

    def require_complete(self, allow_partial: bool = False, limit: int | None = None) -> None:
        """:meth:`check_complete`, and a warning when the run goes on with a partial set.

        Raises:
            KittiError: as :meth:`check_complete`.
        """
        self.check_complete(allow_partial, limit)
        if self.missing:
            logger.warning("KITTI %s %s: %d of %d frames missing, going on (partial set)",
                           self.benchmark, self.split, len(self.missing), self.expected_count)

    def frames_to_run(self, limit: int | None = None) -> tuple[KittiPair, ...]:
        """The frames a run processes, in order: for ``testing`` those the evaluator reads (frames outside
        its range are skipped), for ``training`` every frame found, or its first ``limit``."""
        if self.split == "testing":
            extra = set(self.extra)
            return tuple(p for p in self.pairs if p.name not in extra)
        return self.pairs[:limit]


def _resolve_split_dir(root: Path, benchmark: str, split: str) -> Path:
    other = next(s for s in SPLITS if s != split)
    if root.name == other:
        # e.g. ".../training" given with split "testing": never submit training images by mistake.
        raise KittiError(f"{root} is the {other} split; give the dataset root or its {split}/ folder")
    candidates = [root / split, root]
    for cand in candidates:
        if any((cand / left).is_dir() for left, _ in IMAGE_DIRS[benchmark]):
            return cand
    wanted = " or ".join(f"{left}/" for left, _ in IMAGE_DIRS[benchmark])
    raise KittiError(f"{root}: no {split}/{wanted} folder (expected a KITTI {benchmark} tree)")


def _pick_image_dirs(split_dir: Path, benchmark: str) -> tuple[Path, Path]:
    for left, right in IMAGE_DIRS[benchmark]:
        ldir, rdir = split_dir / left, split_dir / right
        if ldir.is_dir() and any(_NAME.match(f) for f in os.listdir(ldir)):
            if not rdir.is_dir():
                raise KittiError(f"{split_dir}: {left}/ has images but the right-view folder {right}/ is missing")
            if left != IMAGE_DIRS[benchmark][0][0]:
                logger.info("KITTI %s: no %s/, using the grayscale %s/ and %s/",
                            benchmark, IMAGE_DIRS[benchmark][0][0], left, right)
            return ldir, rdir
    raise KittiError(f"{split_dir}: no NNNNNN_10.png images in "
                     + " or ".join(f"{left}/" for left, _ in IMAGE_DIRS[benchmark]))


def find_kitti(root: str | os.PathLike, benchmark: str, split: str = "testing") -> KittiLayout:
    """Find the pairs (and, for ``training``, the GT files) of a KITTI tree.

    Args:
        root: the dataset root holding ``testing/`` and ``training/`` (``data_scene_flow``), or a split
            folder itself.
        benchmark: ``"2015"`` or ``"2012"``.
        split: ``"testing"`` or ``"training"``.

    Returns:
        The layout; check :attr:`KittiLayout.missing` (or call ``require_complete``) before relying on
        the count.

    Raises:
        KittiError: no such tree, a left image without its right image, or training GT missing.
    """
    _check_args(benchmark, split)
    root = Path(root)
    if not root.is_dir():
        raise KittiError(f"{root}: no such folder")
    split_dir = _resolve_split_dir(root, benchmark, split)
    left_dir, right_dir = _pick_image_dirs(split_dir, benchmark)
    names = sorted(f[:-4] for f in os.listdir(left_dir) if _NAME.match(f))
    no_right = [n for n in names if not (right_dir / f"{n}.png").is_file()]
    if no_right:
        raise KittiError(f"{right_dir}: right images missing for {summarize_names(no_right)}")

    gt: dict[str, Path | None] = {"disp_occ": None, "disp_noc": None, "obj_map": None}
    if split == "training":
        occ, noc, obj = GT_DIRS[benchmark]
        for key, folder in (("disp_occ", occ), ("disp_noc", noc), ("obj_map", obj)):
            if folder is None:
                continue
            if not (split_dir / folder).is_dir():
                raise KittiError(f"{split_dir}: ground-truth folder {folder}/ is missing")
            gt[key] = split_dir / folder
        for key, folder in gt.items():
            if folder is None:
                continue
            lacking = [n for n in names if not (folder / f"{n}.png").is_file()]
            if lacking:
                raise KittiError(f"{folder}: ground truth missing for {summarize_names(lacking)}")

    def gt_path(key: str, name: str) -> Path | None:
        folder = gt[key]
        return None if folder is None else folder / f"{name}.png"

    pairs = tuple(KittiPair(name=n, left=left_dir / f"{n}.png", right=right_dir / f"{n}.png",
                            disp_occ=gt_path("disp_occ", n), disp_noc=gt_path("disp_noc", n),
                            obj_map=gt_path("obj_map", n)) for n in names)
    layout = KittiLayout(benchmark=benchmark, split=split, root=split_dir, left_dir=left_dir,
                         right_dir=right_dir, pairs=pairs, expected_count=EXPECTED_COUNTS[(benchmark, split)])
    logger.debug("KITTI %s %s: %d pairs in %s (%d missing, %d extra)", benchmark, split, len(pairs),
                 left_dir, len(layout.missing), len(layout.extra))
    return layout


def read_obj_map(path: Path) -> np.ndarray:
    """Read a 2015 object map as (H, W) bool, True = foreground (``obj_map > 0``, as the devkit).

    Raises:
        ImageError: missing or unreadable.
    """
    if not path.is_file():
        raise ImageError(f"{path}: no such file")
    img = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if img is None:
        raise ImageError(f"{path}: not a readable image")
    return img.any(axis=2) if img.ndim == 3 else img > 0
