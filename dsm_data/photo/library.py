"""The local cache of photographs (filled by :mod:`dsm_data.photo.fetch`) and its train/val split.

A machine without the cache fails loudly with :class:`PhotoLibraryError`: the photo-based generator never
falls back to noise textures.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
from pathlib import Path

import cv2
import numpy as np

from dsm_infer.errors import DsmError

from .collections import COLLECTIONS, FORBIDDEN_NAMES

MANIFEST = "manifest.json"
#: Photographs are decoded once and kept at most this many pixels on their longer side.
MAX_SIDE = 2048
#: One photograph in this many (by a hash of its name, stable across machines) is held out for validation.
VAL_EVERY = 8
SPLITS = ("train", "val")


class PhotoLibraryError(DsmError, RuntimeError):
    """The photograph cache is missing, incomplete or unreadable."""


def default_cache_dir() -> Path:
    env = os.environ.get("DSM_PHOTO_CACHE")
    return Path(env) if env else Path.home() / ".cache" / "dsm" / "photos"


def split_names(names: list[str]) -> dict[str, str]:
    """Split of each ``collection/file`` name: ranked by the SHA-1 of the name, every ``VAL_EVERY``-th
    is ``"val"`` (a fixed, machine-independent choice that does not depend on file order)."""
    ranked = sorted(names, key=lambda n: hashlib.sha1(n.encode()).hexdigest())
    return {n: "val" if i % VAL_EVERY == 0 else "train" for i, n in enumerate(ranked)}


@functools.lru_cache(maxsize=64)
def _decode(path: str) -> np.ndarray:
    img = cv2.imread(path, cv2.IMREAD_COLOR)
    if img is None:
        raise PhotoLibraryError(f"cannot decode {path}")
    scale = MAX_SIDE / max(img.shape[:2])
    if scale < 1.0:
        img = cv2.resize(img, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)
    img.setflags(write=False)
    return img


class PhotoLibrary:
    """The photographs of one split, in a fixed order (collection order, then file order).

    Args:
        cache: the cache folder (default :func:`default_cache_dir`).
        split: ``"train"``, ``"val"`` or ``"all"``.

    Raises:
        PhotoLibraryError: a collection is missing (with the command that fetches it) or the split is empty.
    """

    def __init__(self, cache: str | os.PathLike | None = None, split: str = "train"):
        if split not in (*SPLITS, "all"):
            raise PhotoLibraryError(f"split must be one of {SPLITS + ('all',)}, got {split!r}")
        self.cache = Path(cache) if cache else default_cache_dir()
        self.split = split
        every: list[str] = []
        missing = [c.name for c in COLLECTIONS if not (self.cache / c.name / MANIFEST).is_file()]
        if missing:
            raise PhotoLibraryError(f"photo collections {missing} are not in {self.cache}: run "
                                    f"'python -m dsm_data.photo.fetch --cache {self.cache}'")
        for c in COLLECTIONS:
            manifest = json.loads((self.cache / c.name / MANIFEST).read_text())
            for entry in manifest["files"]:
                if entry["file"] in FORBIDDEN_NAMES:
                    continue
                every.append(f"{c.name}/{entry['file']}")
        splits = split_names(every)
        names = [n for n in every if split == "all" or splits[n] == split]
        if not names:
            raise PhotoLibraryError(f"no photographs in split {split!r} of {self.cache}")
        self.names = tuple(names)

    def __len__(self) -> int:
        return len(self.names)

    def image(self, i: int) -> np.ndarray:
        """Photograph ``i`` as read-only (H, W, 3) uint8 BGR, longer side at most ``MAX_SIDE``."""
        return _decode(str(self.cache / self.names[i % len(self.names)]))
