"""StereoEngine on the tiny random-weight trio: shapes, validation, tiling, contract checks."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from dsm_infer import contract as C
from dsm_infer.config import EngineConfig
from dsm_infer.engine import StereoEngine
from dsm_infer.errors import ContractError, ImageError, InputMismatchError, ModelNotFoundError
from dsm_infer.runtime import openvino as openvino_runtime
from dsm_infer.runtime.providers import CPU_FP32, Backend
from dsm_infer.runtime.session import load_model, make_session

from conftest import textured_pair

onnx = pytest.importorskip("onnx")


@pytest.fixture(scope="module")
def engine(onnx_model_dir) -> StereoEngine:
    return StereoEngine(EngineConfig(model_dir=onnx_model_dir))


@pytest.mark.parametrize("hw", [(32, 32), (33, 65), (70, 100)])
def test_predict_shapes_and_ranges(engine, hw):
    left, right = textured_pair(*hw)
    res = engine.predict(left, right)
    for name in ("disparity", "initial", "matchability", "uncertainty"):
        a = getattr(res, name)
        assert a.shape == hw and a.dtype == np.float32 and np.all(np.isfinite(a)), name
    assert res.refined
    assert res.matchability.max() <= 1e-5
    assert res.matchability.min() >= -math.log(engine.max_disparity) - 1e-3
    assert res.uncertainty.min() > 0
    assert 0 <= res.initial.min() and res.initial.max() <= engine.max_disparity
    assert {"initial", "matchability", "refine", "total"} <= set(res.timings)


def test_metadata_exposed(engine):
    assert engine.variant == "dsm-test"
    assert engine.max_disparity == 64
    assert engine.info.refine_iterations == 24


def test_no_refine_returns_initial(onnx_model_dir):
    eng = StereoEngine(EngineConfig(model_dir=onnx_model_dir, refine=False))
    left, right = textured_pair(64, 96)
    res = eng.predict(left, right)
    assert not res.refined and "refine" not in res.timings
    np.testing.assert_array_equal(res.disparity, res.initial)


def test_engine_keeps_no_results(engine):
    before = dict(vars(engine))
    left, right = textured_pair(40, 64)
    engine.predict(left, right)
    assert dict(vars(engine)).keys() == before.keys()
    assert all(vars(engine)[k] is v for k, v in before.items())


def test_input_validation(engine):
    left, right = textured_pair(64, 96)
    with pytest.raises(InputMismatchError, match="96x64"):
        engine.predict(left, right[:, :90])
    small_l, small_r = textured_pair(31, 96)
    with pytest.raises(ImageError, match="at least 32"):
        engine.predict(small_l, small_r)
    with pytest.raises(ImageError, match="unsupported"):
        engine.predict(left.astype(np.int32), right)
    with pytest.raises(ImageError, match="shape"):
        engine.predict(np.zeros((64, 96, 5), np.uint8), right)


def test_predict_converts_gray_16bit_and_bgra(engine):
    """predict() converts the layouts read_image converts (issue 15: the README promised it)."""
    left, right = textured_pair(64, 96)
    gray_l, gray_r = left[..., 0], right[..., 0]
    want = engine.predict(np.repeat(gray_l[..., None], 3, 2), np.repeat(gray_r[..., None], 3, 2)).disparity
    np.testing.assert_array_equal(engine.predict(gray_l, gray_r).disparity, want)
    np.testing.assert_array_equal(engine.predict(gray_l[..., None], gray_r[..., None]).disparity, want)
    wide_l, wide_r = (g.astype(np.uint16) * 257 for g in (gray_l, gray_r))
    np.testing.assert_array_equal(engine.predict(wide_l, wide_r).disparity, want)
    alpha = np.full((64, 96, 1), 255, np.uint8)
    bgra = engine.predict(np.concatenate([left, alpha], 2), np.concatenate([right, alpha], 2))
    np.testing.assert_array_equal(bgra.disparity, engine.predict(left, right).disparity)


def test_tiled_matches_untiled(onnx_model_dir):
    # Disparities near the test model's D = 64: the tiles' left context must cover them (issue 15).
    left, right = textured_pair(200, 960, shift=56, seed=3)
    # onnxruntime's CPU provider: the tiling is the subject, and its plan there comes from the memory the export
    # measured, where OpenVINO's (measured when the engine loads a folder without its figure) varies with the load.
    whole = StereoEngine(EngineConfig(model_dir=onnx_model_dir, scale="1", provider="cpu"))
    tiled = StereoEngine(EngineConfig(model_dir=onnx_model_dir, scale="1", tile_pixels=224 * 448, provider="cpu"))
    assert len(whole.tile_plan(left.shape[:2])) == 1
    plan = tiled.tile_plan(left.shape[:2])
    assert len(plan) >= 3 and len({t.shape for t in plan}) == 1
    a, b = whole.predict(left, right), tiled.predict(left, right)
    for name, tol in (("disparity", 0.5), ("initial", 0.5), ("uncertainty", 0.1), ("matchability", 0.05)):
        err = np.abs(getattr(a, name) - getattr(b, name))
        assert np.mean(err <= tol) >= 0.99, f"{name}: {np.mean(err <= tol):.4f} within {tol}"


# ---- contract checks -------------------------------------------------------------------------------

#: The two readers of the contract's facts: onnxruntime's sessions, and OpenVINO's reading of the files (the
#: OpenVINO path checks through it and builds no onnxruntime session).
READERS = [CPU_FP32] + ([Backend("openvino", "fp32")] if openvino_runtime.status()[0] else [])


def _copy(src: Path, dst: Path) -> Path:
    shutil.copytree(src, dst)
    return dst


def _edit(path: Path, fn) -> None:
    model = onnx.load(str(path))
    fn(model)
    onnx.save(model, str(path))


@pytest.mark.parametrize("backend", READERS, ids=lambda b: b.label)
def test_renamed_output_is_contract_error(onnx_model_dir, tmp_path, backend):
    d = _copy(onnx_model_dir, tmp_path / "m")

    def rename(model):
        for node in model.graph.node:
            node.output[:] = ["scores" if o == C.SCORE else o for o in node.output]
        model.graph.output[0].name = "scores"

    _edit(d / "initial.onnx", rename)
    with pytest.raises(ContractError, match="graph 'initial' has no output 'score'"):
        load_model(d, backend=backend)


@pytest.mark.parametrize("backend", READERS, ids=lambda b: b.label)
def test_wrong_channels_is_contract_error(onnx_model_dir, tmp_path, backend):
    d = _copy(onnx_model_dir, tmp_path / "m")

    def channels(name: str, n: int):
        return lambda model: setattr(next(i for i in model.graph.input if i.name == name).type.tensor_type.shape
                                     .dim[1], "dim_value", n)

    # onnxruntime loads this graph and the contract check refuses it; OpenVINO's shape inference already refuses to
    # read it (its reason, on one line)
    _edit(d / "refine.onnx", channels(C.DISPARITY, 2))
    cpu = backend.provider == "cpu"
    with pytest.raises(ContractError, match="graph 'refine' input 'disparity' has channels 2, engine expects 1" if cpu
                       else r"cannot load graph .*refine.onnx: Data batch channel count \(6\)") as info:
        load_model(d, backend=backend)
    assert "\n" not in str(info.value)
    shutil.copy(onnx_model_dir / "refine.onnx", d / "refine.onnx")
    _edit(d / "matchability.onnx", channels(C.SCORE, 12))
    with pytest.raises(ContractError, match="graph 'matchability' input 'score' has channels 12, engine expects 16"):
        load_model(d, backend=backend)


@pytest.mark.parametrize("backend", READERS, ids=lambda b: b.label)
def test_metadata_mismatch_is_contract_error(onnx_model_dir, tmp_path, backend):
    d = _copy(onnx_model_dir, tmp_path / "m")

    def set_meta(key, value):
        def fn(model):
            for p in model.metadata_props:
                if p.key == key:
                    p.value = value
        return fn

    _edit(d / "refine.onnx", set_meta(C.META_VARIANT, "dsm-light"))
    with pytest.raises(ContractError, match="different models"):
        load_model(d, backend=backend)
    _edit(d / "refine.onnx", set_meta(C.META_VARIANT, "dsm-test"))
    _edit(d / "matchability.onnx", set_meta(C.META_FORMAT_VERSION, "99"))
    with pytest.raises(ContractError, match="format_version"):
        load_model(d, backend=backend)


@pytest.mark.parametrize("backend", READERS, ids=lambda b: b.label)
def test_both_readers_give_the_same_model_info(onnx_model_dir, backend):
    sessions, info = load_model(onnx_model_dir, backend=backend)
    assert info == load_model(onnx_model_dir)[1]
    assert (set(sessions) == {g.name for g in C.GRAPHS}) == (backend.provider == "cpu")


def test_truncated_graph_is_contract_error(onnx_model_dir, tmp_path):
    d = _copy(onnx_model_dir, tmp_path / "m")
    data = (d / "refine.onnx").read_bytes()
    (d / "refine.onnx").write_bytes(data[: len(data) // 3])
    for backend in READERS:
        with pytest.raises(ContractError, match="cannot load graph .*refine.onnx"):
            load_model(d, backend=backend)
    with pytest.raises(ContractError, match="refine.onnx") as info:
        StereoEngine(EngineConfig(model_dir=d))
    assert "\n" not in str(info.value)


def test_missing_model(tmp_path, onnx_model_dir):
    with pytest.raises(ModelNotFoundError, match="does not exist"):
        load_model(tmp_path / "nope")
    d = _copy(onnx_model_dir, tmp_path / "m")
    (d / "matchability.onnx").unlink()
    with pytest.raises(ModelNotFoundError, match="matchability.onnx"):
        load_model(d)


def test_missing_default_model_says_how_to_export(tmp_path, monkeypatch):
    """As in a source checkout without weights: the default model folder is empty."""
    import dsm_infer.config
    import dsm_infer.runtime.session

    empty = tmp_path / "weights"
    empty.mkdir()
    for module in (dsm_infer.config, dsm_infer.runtime.session):
        monkeypatch.setattr(module, "DEFAULT_MODEL_DIR", empty)
    with pytest.raises(ModelNotFoundError, match="no default model is installed.*dsm export"):
        StereoEngine()


def test_make_session_threads(onnx_model_dir, monkeypatch):
    monkeypatch.setenv("OMP_NUM_THREADS", "1")
    sess = make_session(onnx_model_dir / "matchability.onnx", intra_op_threads=0)
    assert sess.get_providers()[-1] == "CPUExecutionProvider"
    sess = make_session(onnx_model_dir / "matchability.onnx", providers=["CPUExecutionProvider"],
                        intra_op_threads=2)
    assert sess.get_providers() == ["CPUExecutionProvider"]


def test_onnxruntime_failure_is_one_line_inference_error(onnx_model_dir):
    from onnxruntime.capi import onnxruntime_pybind11_state as state

    from dsm_infer.errors import InferenceError

    class Failing:
        def run(self, *args, **kwargs):
            raise state.RuntimeException("[ONNXRuntimeError] : 6 : Failed to allocate memory\nstack...")

    eng = StereoEngine(EngineConfig(model_dir=onnx_model_dir, provider="cpu"))
    eng._sessions[C.INITIAL.name] = Failing()
    left, right = textured_pair(40, 64)
    with pytest.raises(InferenceError, match="lower --max-memory") as info:
        eng.predict(left, right)
    assert "\n" not in str(info.value)


def test_public_api():
    import dsm_infer

    assert dsm_infer.StereoEngine is StereoEngine and dsm_infer.EngineConfig is EngineConfig


def test_on_tile_progress(onnx_model_dir):
    left, right = textured_pair(64, 1184)
    eng = StereoEngine(EngineConfig(model_dir=onnx_model_dir, tile_pixels=224 * 320, scale="1"))
    calls = []
    eng.predict(left, right, on_tile=lambda done, total: calls.append((done, total)))
    n = len(eng.tile_plan((64, 1184)))
    assert n > 1 and calls == [(i + 1, n) for i in range(n)]
    # With scale auto the tiles are those of the final pass (known after the coarse pass): 1..n of n.
    auto = StereoEngine(EngineConfig(model_dir=onnx_model_dir, tile_pixels=224 * 320, scale="auto"))
    calls = []
    auto.predict(left, right, on_tile=lambda done, total: calls.append((done, total)))
    n = calls[-1][1]
    assert calls == [(i + 1, n) for i in range(n)]


def test_the_memory_baseline_is_read_at_first_use_not_at_construction(onnx_model_dir, monkeypatch):
    """``engine = StereoEngine(...)`` builds the new engine while the one it replaces is still alive: the budget's
    baseline must be the process's memory once the new engine runs, not while the old one still held its graphs."""
    import dsm_infer.engine as engine_module

    readings = iter([10 * 2 ** 30, 300 * 2 ** 20, 5 * 2 ** 30])  # the old engine alive; gone; a later allocation
    monkeypatch.setattr(engine_module, "rss_bytes", lambda: next(readings))
    eng = StereoEngine(EngineConfig(model_dir=onnx_model_dir, provider="cpu"))
    next(readings)  # construction read nothing: the old engine's 10 GiB is skipped here
    assert eng._baseline == 300 * 2 ** 20
    assert eng._baseline == 300 * 2 ** 20  # read once, then kept
