"""Shared fixtures: a tiny seeded random-weight ONNX trio, built once per session (needs torch + onnx)."""

from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def onnx_model_dir(tmp_path_factory) -> Path:
    """Folder with initial/matchability/refine.onnx of the 'dsm-test' variant (max disparity 64)."""
    pytest.importorskip("torch")
    pytest.importorskip("onnx")
    from export.export import export_random_init

    out = tmp_path_factory.mktemp("dsm_test_model")
    export_random_init("dsm-test", out, seed=0, check=True, parity_sizes=((64, 128),))
    return out
