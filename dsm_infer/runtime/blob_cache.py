"""A size bound on OpenVINO's folder of compiled graphs (``CACHE_DIR``: one blob per graph and input shape).

OpenVINO writes a blob for every graph, input shape and precision it compiles and never deletes one: a folder of
mixed image sizes, the strips of large images, or a re-exported model (whose blobs no run reads again) grow it
without end (this machine's test and benchmark runs left 812 blobs, 1.5 GB, in one day). After each compile the
engine calls :func:`prune`, which deletes the blobs least recently used first (the later of a blob's access and
modification times: Linux's default ``relatime`` mounts refresh the access time on the first read after a write and
then at most daily, so a blob that every run reads stays ahead of one written once; on a ``noatime`` mount the
order is by write time) until the folder is within the bound: ``$DSM_CACHE_MAX_MB`` (default
:data:`DEFAULT_MAX_MB`; 0: no bound). A deleted blob only costs a compile the next time its shape runs; one being
read by another process stays readable (POSIX keeps an open file's data until it is closed).
"""

from __future__ import annotations

import logging
import os
from pathlib import Path

logger = logging.getLogger(__name__)

#: Default bound on the cache folder, MB (a 375x1242 window's three int8 graphs take ~10 MB; an enlarged Motorcycle
#: window's matchability graph alone 71 MB). Set well above what a run writes (this project's test suite writes
#: ~0.5 GB of blobs for models it exports, never read again), so that even where eviction falls back to write time
#: (``noatime``) a blob read in every run is recompiled once in many runs, not every other one.
DEFAULT_MAX_MB = 4096
#: What OpenVINO names its blobs.
BLOB_SUFFIX = ".blob"


def max_bytes() -> int | None:
    """The bound from ``$DSM_CACHE_MAX_MB`` (unset or unreadable: the default; 0 or less: None, no bound)."""
    text = os.environ.get("DSM_CACHE_MAX_MB", "").strip()
    try:
        mb = float(text) if text else DEFAULT_MAX_MB
    except ValueError:
        logger.warning("DSM_CACHE_MAX_MB=%r is not a number; using %d MB", text, DEFAULT_MAX_MB)
        mb = DEFAULT_MAX_MB
    return int(mb * 1024 * 1024) if mb > 0 else None


def prune(root: Path, limit: int | None) -> int:
    """Delete the oldest blobs in ``root`` until their total size is at most ``limit`` bytes.

    "Oldest" is the least recently used: the later of access and modification time (see the module). Only ``*.blob``
    files directly in ``root`` are counted and deleted, and the newest stays whatever its size (the one just compiled
    or read); files that vanish meanwhile (another process pruning) are skipped. Returns the number of
    bytes deleted.
    """
    if limit is None:
        return 0
    blobs = []
    try:
        with os.scandir(root) as it:
            for entry in it:
                if entry.name.endswith(BLOB_SUFFIX) and entry.is_file(follow_symlinks=False):
                    try:
                        st = entry.stat(follow_symlinks=False)
                    except OSError:
                        continue
                    blobs.append((max(st.st_atime, st.st_mtime), st.st_size, entry.path))
    except OSError:
        return 0
    total = sum(size for _, size, _ in blobs)
    freed = 0
    for _, size, path in sorted(blobs)[:-1]:
        if total - freed <= limit:
            break
        try:
            os.unlink(path)
        except OSError:
            continue
        freed += size
    if freed:
        logger.debug("OpenVINO cache %s: %.1f MB of the oldest blobs deleted (bound %.0f MB)", root,
                     freed / 2**20, limit / 2**20)
    return freed
