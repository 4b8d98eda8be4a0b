"""Golden outputs: a fixed tiny pair through the shipped default model must give the stored maps.

An unintended change of the engine's outputs (padding, tiling, normalisation, a graph) fails here. When the
shipped model changes on purpose, regenerate the file: ``python tests/golden/make_golden.py``.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from dsm_infer import contract as C
from dsm_infer.config import DEFAULT_MODEL_DIR

_SCRIPT = Path(__file__).resolve().parent / "golden" / "make_golden.py"
_spec = importlib.util.spec_from_file_location("make_golden", _SCRIPT)
make_golden = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(make_golden)

#: Tolerances: px for disparities and the uncertainty, nats for matchability (onnxruntime on another CPU
#: may pick other kernels; the parity tolerance of the export is 1e-3 px).
ATOL = {"disparity": 1e-3, "initial": 1e-3, "uncertainty": 1e-3, "matchability": 1e-4, "confidence": 1e-3}

pytestmark = pytest.mark.skipif(not (DEFAULT_MODEL_DIR / C.INITIAL.filename).is_file(),
                                reason="no default model shipped in dsm_infer/weights/")


def test_golden_file_is_small():
    assert make_golden.GOLDEN.stat().st_size < 16_000


def test_default_model_matches_golden_outputs(tmp_path):
    with np.load(make_golden.GOLDEN) as z:
        golden = {k: z[k] for k in z.files}
    actual = make_golden.golden_outputs()
    if str(actual["model_sha256"]) != str(golden["model_sha256"]):
        pytest.fail(f"the shipped model in {DEFAULT_MODEL_DIR} is not the one the golden outputs were made with; "
                    "if it changed on purpose, regenerate them: python tests/golden/make_golden.py")
    bad = []
    for name in make_golden.MAPS:
        if (name in actual) != (name in golden):
            bad.append(f"{name}: {'only the model' if name in actual else 'only the golden file'} has it")
            continue
        if name not in actual:
            continue
        if not np.allclose(actual[name], golden[name], rtol=0, atol=ATOL[name]):
            bad.append(f"{name}: max |diff| {np.abs(actual[name] - golden[name]).max():.3g}")
        if not np.isclose(actual[f"{name}_mean"], golden[f"{name}_mean"], rtol=1e-5, atol=ATOL[name] / 10):
            bad.append(f"{name} mean: {float(actual[name + '_mean']):.6g} vs {float(golden[name + '_mean']):.6g}")
    if bad:
        failures = tmp_path / "failures"
        failures.mkdir()
        np.savez(failures / "actual.npz", **actual)
        np.savez(failures / "expected.npz", **golden)
        pytest.fail(f"outputs differ from {make_golden.GOLDEN.name} ({'; '.join(bad)}); "
                    f"actual and expected in {failures}")
