"""Fetch the photograph collections of :mod:`dsm_data.photo.collections` into a local cache.

Run once at set-up time (the training commands do not download anything)::

    python -m dsm_data.photo.fetch [--cache DIR]

Debian collections are downloaded with ``apt-get download`` (no root needed, nothing installed) and
unpacked with ``dpkg-deb -x`` into a temporary folder; only the listed photographs and the package's
``copyright`` file are kept. Each collection is written to ``DIR/<name>.partial`` and renamed to
``DIR/<name>`` when complete, with a ``manifest.json`` (source, package version, licence, file names and
SHA-256), so an interrupted fetch never leaves a collection that looks complete.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import logging
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from .collections import COLLECTIONS, FORBIDDEN_NAMES, Collection
from .library import MANIFEST, PhotoLibraryError, default_cache_dir

logger = logging.getLogger(__name__)


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _run(cmd: list[str], cwd: Path) -> str:
    try:
        res = subprocess.run(cmd, cwd=cwd, check=True, capture_output=True, text=True)
    except FileNotFoundError as exc:
        raise PhotoLibraryError(f"{cmd[0]} is not available: the Debian collections need apt-get and "
                                f"dpkg-deb") from exc
    except subprocess.CalledProcessError as exc:
        tail = (exc.stderr or exc.stdout or "").strip().splitlines()[-1:]
        raise PhotoLibraryError(f"{' '.join(cmd)} failed: {' '.join(tail)}") from exc
    return res.stdout


def _unpack_debian(package: str, work: Path) -> tuple[Path, str]:
    _run(["apt-get", "download", package], work)
    debs = sorted(work.glob(f"{package}_*.deb"))
    if not debs:
        raise PhotoLibraryError(f"apt-get download {package} produced no .deb")
    root = work / "root"
    _run(["dpkg-deb", "-x", str(debs[0]), str(root)], work)
    version = _run(["dpkg-deb", "-f", str(debs[0]), "Version"], work).strip()
    return root, version


def _skimage_root() -> tuple[Path, str]:
    try:
        import skimage  # noqa: PLC0415
        import skimage.data  # noqa: PLC0415
    except ImportError as exc:
        raise PhotoLibraryError("the 'skimage' collection needs scikit-image (pip install '.[train]')") from exc
    return Path(skimage.data.__file__).parent, skimage.__version__


def cache_name(rel: str, files: tuple[str, ...]) -> str:
    """File name in the cache: the base name, or the whole path joined by ``_`` where base names repeat
    (KDE's wallpapers are all ``contents/images/<size>.jpg`` inside a folder named after the picture)."""
    base = Path(rel).name
    if sum(Path(f).name == base for f in files) == 1:
        return base
    return "_".join(p for p in Path(rel).parts if p not in ("usr", "share", "wallpapers", "contents", "images"))


def fetch_collection(c: Collection, cache: Path) -> Path:
    """Fetch one collection into ``cache / c.name`` (replacing an older copy) and return that folder.

    Raises:
        PhotoLibraryError: the source cannot be fetched or lacks a listed file.
    """
    dest = cache / c.name
    partial = cache / f"{c.name}.partial"
    shutil.rmtree(partial, ignore_errors=True)
    partial.mkdir(parents=True)
    with tempfile.TemporaryDirectory(prefix="dsm-photos-") as tmp:
        if c.package:
            root, version = _unpack_debian(c.package, Path(tmp))
            copyright_file = root / "usr/share/doc" / c.package / "copyright"
            if copyright_file.exists():
                shutil.copyfile(copyright_file, partial / "COPYRIGHT")
        else:
            root, version = _skimage_root()
        entries = []
        for rel in c.files:
            src = root / rel
            if Path(rel).name in FORBIDDEN_NAMES:
                raise PhotoLibraryError(f"{c.name}: {rel} is a view of a stereo dataset and cannot be training data")
            if not src.is_file():
                raise PhotoLibraryError(f"{c.name}: {rel} is missing from {c.source} {version}")
            out = partial / cache_name(rel, c.files)
            shutil.copyfile(src, out)
            entries.append({"file": out.name, "path": rel, "sha256": _sha256(out)})
    manifest = {"name": c.name, "source": c.source, "version": version, "licence": c.licence, "files": entries}
    (partial / MANIFEST).write_text(json.dumps(manifest, indent=2) + "\n")
    shutil.rmtree(dest, ignore_errors=True)
    os.replace(partial, dest)
    return dest


def fetch_all(cache: Path, names: list[str] | None = None) -> list[Path]:
    """Fetch the named collections (all when None) into ``cache``."""
    cache.mkdir(parents=True, exist_ok=True)
    chosen = [c for c in COLLECTIONS if names is None or c.name in names]
    unknown = set(names or ()) - {c.name for c in COLLECTIONS}
    if unknown:
        raise PhotoLibraryError(f"unknown collection(s) {sorted(unknown)}; known: {[c.name for c in COLLECTIONS]}")
    return [fetch_collection(c, cache) for c in chosen]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cache", type=Path, default=None, help="cache folder (default: $DSM_PHOTO_CACHE or "
                    "~/.cache/dsm/photos)")
    ap.add_argument("--only", nargs="*", default=None, help="collection names (default: all)")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    cache = args.cache or default_cache_dir()
    try:
        for path in fetch_all(cache, args.only):
            n = len(json.loads((path / MANIFEST).read_text())["files"])
            print(f"{path}: {n} photographs")
    except PhotoLibraryError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
