"""Validate a KITTI submission zip the way the evaluation server will read it, listing every problem.

The server unzips into ``data/`` and reads ``data/disp_0/%06d_10.png`` (2015, i < 200) or
``data/%06d_10.png`` (2012, i < 195). It stops unless every file exists, and unless each one is
``png, 1 channel, 16 bit`` of exactly the GT's (= the input image's) size (FORMATS §1.4, §2.2). This
module checks all of that, plus things that are legal but almost certainly a bug (a map with no valid
pixel, unexpected entries), without unpacking the zip to disk.
"""

from __future__ import annotations

import logging
import os
import re
import zipfile
from pathlib import Path

import cv2
import numpy as np

from dsm_data.readers.kitti_layout import KittiLayout, expected_names, find_kitti, summarize_names
from dsm_infer.errors import ImageError

from .pngheader import parse_png_header, read_png_header

logger = logging.getLogger(__name__)

#: Name of the folder (inside the 2015 zip) holding the left-view disparities.
DISP_0 = "disp_0"
_FRAME = re.compile(r"(\d{6}_10)\.png$")
#: Folders a 2015 zip may hold besides ``disp_0/`` (scene-flow submissions); their content is not checked.
_OTHER_2015_FOLDERS = ("disp_1/", "flow/")


def zip_member(benchmark: str, name: str) -> str:
    """The zip entry of frame ``name`` (``NNNNNN_10``) for ``benchmark``."""
    return f"{DISP_0}/{name}.png" if benchmark == "2015" else f"{name}.png"


def check_submission(zip_path: str | os.PathLike, benchmark: str, images_root: str | os.PathLike | None = None,
                     *, layout: KittiLayout | None = None, allow_partial: bool = False) -> list[str]:
    """Check a submission zip and return every problem found (an empty list means it will be accepted).

    Args:
        zip_path: the zip.
        benchmark: ``"2015"`` or ``"2012"``.
        images_root: a KITTI tree whose ``testing`` images give the expected sizes; without it (and
            without ``layout``) sizes are not checked.
        layout: an already found layout to take the sizes from (overrides ``images_root``).
        allow_partial: do not report missing frames (used to self-check a deliberately partial zip).

    Returns:
        Human-readable problems, one per line, in zip order then frame order.

    Raises:
        KittiError: unknown benchmark, or ``images_root`` is not a KITTI tree.
    """
    names = expected_names(benchmark, "testing")
    if layout is None and images_root is not None:
        layout = find_kitti(images_root, benchmark, "testing")
    sizes: dict[str, Path] = {p.name: p.left for p in layout.pairs} if layout is not None else {}

    path = Path(zip_path)
    if not path.is_file():
        return [f"{path}: no such file"]
    try:
        zf = zipfile.ZipFile(path)
    except (zipfile.BadZipFile, OSError) as exc:
        return [f"{path}: not a readable zip file ({exc})"]

    problems: list[str] = []
    with zf:
        infos = zf.infolist()
        members: dict[str, zipfile.ZipInfo] = {}
        for info in infos:
            if info.filename in members:
                problems.append(f"{info.filename}: appears more than once in the zip")
            members[info.filename] = info
        want = {zip_member(benchmark, n): n for n in names}
        problems += _layout_problems(benchmark, list(members), want)
        present = [n for n in names if zip_member(benchmark, n) in members]
        if len(present) < len(names) and not allow_partial:
            folder = f"{DISP_0} folder" if benchmark == "2015" else "zip root"
            missing = [n for n in names if zip_member(benchmark, n) not in members]
            problems.append(f"found {len(present)}/{len(names)} images in the {folder}; missing "
                            f"{summarize_names(missing)}")
        for name in present:
            member = zip_member(benchmark, name)
            problems += _file_problems(member, zf.read(member), sizes.get(name) if sizes else None,
                                       sized=bool(sizes))
    return problems


def _layout_problems(benchmark: str, entries: list[str], want: dict[str, str]) -> list[str]:
    """Entries that the evaluator would not read, with a hint at the usual mistakes."""
    problems: list[str] = []
    stray = [e for e in entries if e not in want and not (benchmark == "2015" and e == DISP_0 + "/")]
    if benchmark == "2015":
        stray = [e for e in stray if not e.startswith(_OTHER_2015_FOLDERS)]
    frames_elsewhere = [e for e in stray if _FRAME.search(e)]
    if frames_elsewhere:
        example = frames_elsewhere[0]
        where = f"{DISP_0}/NNNNNN_10.png" if benchmark == "2015" else "NNNNNN_10.png at the zip root"
        problems.append(f"{len(frames_elsewhere)} result PNGs are not where the evaluator reads them "
                        f"(e.g. {example}); KITTI {benchmark} expects {where}")
    for e in stray:
        if e in frames_elsewhere or e.endswith("/"):
            continue
        problems.append(f"{e}: unexpected entry (ignored by the evaluator)")
    return problems


def _file_problems(member: str, data: bytes, image: Path | None, *, sized: bool) -> list[str]:
    try:
        info = parse_png_header(data, member)
    except ImageError as exc:
        return [str(exc)]
    problems: list[str] = []
    if info.color_type != 0:
        problems.append(f"{member}: colour type {info.color_name}, the evaluator needs 1-channel gray")
    if info.bit_depth != 16:
        problems.append(f"{member}: {info.bit_depth}-bit, the evaluator needs 16-bit")
    if sized:
        if image is None:
            problems.append(f"{member}: no input image to compare its size with")
        else:
            try:
                want = read_png_header(image)
            except ImageError as exc:
                problems.append(f"{member}: cannot read the input image's size ({exc})")
            else:
                if (info.width, info.height) != (want.width, want.height):
                    problems.append(f"{member}: {info.width} x {info.height} px, its input image is "
                                    f"{want.width} x {want.height} px")
    decoded = cv2.imdecode(np.frombuffer(data, dtype=np.uint8), cv2.IMREAD_UNCHANGED)
    if decoded is None:
        problems.append(f"{member}: the PNG data is corrupt (cannot be decoded)")
    elif info.is_kitti_disparity and not np.any(decoded):
        problems.append(f"{member}: has no valid pixel (all 0); the evaluator would score it as -1 everywhere")
    return problems
