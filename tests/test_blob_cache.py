"""The OpenVINO blob cache's size bound (dsm_infer/runtime/blob_cache.py): the oldest blobs go first, only blobs,
the newest stays, and a compile prunes the folder its core writes to."""

from __future__ import annotations

import os

import pytest

from dsm_infer.runtime import blob_cache
from dsm_infer.runtime import openvino as openvino_runtime


def _blob(root, name, size, age_s):
    p = root / name
    p.write_bytes(b"x" * size)
    t = 1_700_000_000 - age_s
    os.utime(p, (t, t))
    return p


def test_prune_deletes_the_oldest_blobs_until_within_the_bound_and_nothing_else(tmp_path):
    old, mid, new = (_blob(tmp_path, f"{n}.blob", 1000, age) for n, age in (("a", 300), ("b", 200), ("c", 100)))
    other = _blob(tmp_path, "notes.txt", 5000, 400)  # not a blob: neither counted nor deleted
    assert blob_cache.prune(tmp_path, 2500) == 1000
    assert not old.exists() and mid.exists() and new.exists() and other.exists()
    assert blob_cache.prune(tmp_path, 2000) == 0  # within the bound: nothing goes
    assert blob_cache.prune(tmp_path, 0) == 1000 and not mid.exists() and new.exists()  # the newest stays
    assert blob_cache.prune(tmp_path, None) == 0 and other.exists()
    assert blob_cache.prune(tmp_path / "missing", 0) == 0


def test_a_blob_read_recently_outlives_one_written_later(tmp_path):
    """Least recently used first: a blob written long ago but read since (its access time) stays; the one written
    after it and never read goes."""
    read_often = _blob(tmp_path, "a.blob", 1000, 300)
    written_once = _blob(tmp_path, "b.blob", 1000, 200)
    newest = _blob(tmp_path, "c.blob", 1000, 100)
    t = 1_700_000_000
    os.utime(read_often, (t - 50, t - 300))  # read 50 s ago
    assert blob_cache.prune(tmp_path, 2000) == 1000
    assert read_often.exists() and not written_once.exists() and newest.exists()


def test_the_bound_comes_from_the_environment(monkeypatch):
    monkeypatch.delenv("DSM_CACHE_MAX_MB", raising=False)
    assert blob_cache.max_bytes() == blob_cache.DEFAULT_MAX_MB * 2**20
    monkeypatch.setenv("DSM_CACHE_MAX_MB", "0.5")
    assert blob_cache.max_bytes() == 2**19
    monkeypatch.setenv("DSM_CACHE_MAX_MB", "0")
    assert blob_cache.max_bytes() is None
    monkeypatch.setenv("DSM_CACHE_MAX_MB", "lots")
    assert blob_cache.max_bytes() == blob_cache.DEFAULT_MAX_MB * 2**20


@pytest.mark.skipif(not openvino_runtime.status()[0], reason="OpenVINO unusable here")
def test_a_compile_prunes_the_folder_its_core_writes_to(onnx_model_dir, tmp_path, monkeypatch):
    import openvino as ov

    from dsm_infer import contract as C

    core = ov.Core()
    core.set_property({"CACHE_DIR": str(tmp_path)})
    monkeypatch.setattr(openvino_runtime, "core", lambda: core)
    stale = _blob(tmp_path, "stale.blob", 4096, 10**6)
    monkeypatch.setenv("DSM_CACHE_MAX_MB", str(1 / 2**20))  # 1 byte: all but the newest blob go
    graph = openvino_runtime.OpenVINOGraph(onnx_model_dir / C.INITIAL.filename, "fp32")
    graph.prepare({C.LEFT: (1, 3, 32, 64), C.RIGHT: (1, 3, 32, 64)})
    blobs = list(tmp_path.glob("*.blob"))
    assert not stale.exists() and len(blobs) == 1  # the blob just written stays, however small the bound
