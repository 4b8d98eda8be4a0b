"""Shared fixtures and pair-making helpers.

``onnx_model_dir``: a tiny seeded random-weight ONNX trio, built once per session (needs torch + onnx).
Helpers (import them with ``from conftest import ...``): :func:`textured_pair` makes a synthetic pair
with a known disparity, :func:`shifted_sample` the same as a sample with ground truth, :func:`write_pair`
writes a pair as PNG files, :func:`photo_like` a photograph-like image. ``photo_cache``: a photograph cache
laid out as ``python -m dsm_data.photo.fetch`` writes it, of synthetic photographs. ``int8_model``: that trio
with int8 graphs, quantized once per session.
"""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from dsm_data.sample import StereoSample


def textured_pair(h: int, w: int, shift: int = 6, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Smooth random texture with right(x) = left(x + shift): a left pixel at x matches the right pixel at
    x - shift, i.e. disparity +shift (the left view sees every point further right).

    Returns:
        (left, right), each (h, w, 3) uint8 BGR, C-contiguous.
    """
    rng = np.random.default_rng(seed)
    base = rng.integers(0, 256, (h, w + shift, 3), dtype=np.uint8)
    base = cv2.GaussianBlur(base, (5, 5), 0)
    return np.ascontiguousarray(base[:, :w]), np.ascontiguousarray(base[:, shift:])


def shifted_sample(seed: int, hw: tuple[int, int] = (64, 128), shift: int = 6) -> StereoSample:
    """Stand-in for the procedural generator: a :class:`~dsm_data.sample.StereoSample` of smooth random
    texture whose right view is the left shifted by ``shift`` px, with its GT (valid where x >= shift)."""
    rng = np.random.default_rng(seed)
    h, w = hw
    tex = cv2.GaussianBlur(rng.uniform(0, 255, (h, w + shift, 3)).astype(np.float32), (5, 5), 1.0)
    tex = tex.clip(0, 255).astype(np.uint8)
    left, right = tex[:, :w], tex[:, shift:shift + w]  # right(x - shift) == left(x)
    disp = np.full(hw, shift, np.float32)
    valid = np.zeros(hw, bool)
    valid[:, shift:] = True
    return StereoSample(f"shift{seed}", np.ascontiguousarray(left), np.ascontiguousarray(right), disp, valid)


def write_pair(folder: Path, left: np.ndarray, right: np.ndarray, name: str = "pair.png") -> tuple[Path, Path]:
    """Write ``left`` and ``right`` as ``folder/left/NAME`` and ``folder/right/NAME`` (folders created).

    Returns:
        The two paths.
    """
    paths = folder / "left" / name, folder / "right" / name
    for path, img in zip(paths, (left, right)):
        path.parent.mkdir(parents=True, exist_ok=True)
        assert cv2.imwrite(str(path), img), path
    return paths


@pytest.fixture(scope="session")
def onnx_model_dir(tmp_path_factory) -> Path:
    """Folder with initial/matchability/refine.onnx of the 'dsm-test' variant (max disparity 64)."""
    pytest.importorskip("torch")
    pytest.importorskip("onnx")
    from export.export import export_random_init

    out = tmp_path_factory.mktemp("dsm_test_model")
    export_random_init("dsm-test", out, seed=0, check=True, parity_sizes=((64, 128),))
    return out


def photo_like(h: int, w: int, seed: int) -> np.ndarray:
    """A photo-like image: smooth colour blobs plus detail a few pixels wide (stands in for a photograph;
    detail finer than that would be blurred by the two bilinear resamplings of a warp-back check)."""
    rng = np.random.default_rng(seed)
    coarse = cv2.resize(rng.uniform(0, 255, (h // 16, w // 16, 3)).astype(np.float32), (w, h),
                        interpolation=cv2.INTER_CUBIC)
    fine = cv2.GaussianBlur(rng.uniform(-150, 150, (h, w, 3)).astype(np.float32), (0, 0), 2.0)
    return np.clip(coarse + fine, 0, 255).astype(np.uint8)


@pytest.fixture(scope="session")
def photo_cache(tmp_path_factory) -> Path:
    """A cache laid out as ``fetch`` writes it, with two small synthetic photographs per collection."""
    from dsm_data.photo.collections import COLLECTIONS  # noqa: PLC0415
    from dsm_data.photo.library import MANIFEST  # noqa: PLC0415

    root = tmp_path_factory.mktemp("photos")
    seed = 0
    for c in COLLECTIONS:
        d = root / c.name
        d.mkdir()
        files = []
        for k in range(2):
            name = f"p{k}.png"
            cv2.imwrite(str(d / name), photo_like(300, 560, seed))
            seed += 1
            files.append({"file": name, "path": name, "sha256": ""})
        (d / MANIFEST).write_text(json.dumps({"name": c.name, "files": files}))
    return root


#: Windows of the engine's memory measurement at load (``memory.MEASURE_SHAPES``) for tests whose subject is not
#: the memory plan and whose pairs fit one window either way: the int8 gate's engines measure the candidate graphs
#: (~13 s each on this model at the engine's own windows, up to 512x1024).
SMALL_MEMORY_PROBE = ((64, 128), (96, 192), (128, 256))


@pytest.fixture
def small_memory_probe(monkeypatch):
    from dsm_infer.runtime import memory  # noqa: PLC0415

    monkeypatch.setattr(memory, "MEASURE_SHAPES", SMALL_MEMORY_PROBE)


@pytest.fixture(scope="session")
def int8_model(onnx_model_dir, tmp_path_factory, photo_cache):
    """``onnx_model_dir`` with int8 graphs, quantized once per session through the export's gate (NNCF on 4
    calibration pairs of 64x128, a gate that passes anything): ``(folder, report)``, or None where NNCF or
    OpenVINO is unusable. Tests that change the folder work on a copy (:func:`copy_model`)."""
    import importlib.util
    import shutil

    from dsm_infer.runtime import memory
    from dsm_infer.runtime import openvino as openvino_runtime

    if importlib.util.find_spec("nncf") is None or not openvino_runtime.status()[0]:
        return None
    from export.int8 import quantize_model

    d = tmp_path_factory.mktemp("int8_model")
    for p in onnx_model_dir.iterdir():
        shutil.copy(p, d / p.name)
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("DSM_PHOTO_CACHE", str(photo_cache))
        mp.setattr(memory, "MEASURE_SHAPES", SMALL_MEMORY_PROBE)
        report = quantize_model(d, calibration=4, validation=2, hw=(64, 128), max_drop=100.0,
                                motorcycle_scale="2")
    return d, report


def copy_model(src: Path, dst: Path) -> Path:
    """A copy of a model folder (its graphs, int8 ones included)."""
    import shutil

    shutil.copytree(src, dst)
    return dst
