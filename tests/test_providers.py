"""Backends (onnxruntime CPU provider, OpenVINO runtime fp32/bf16), their fallback, and memory-budgeted tiling
(the auto rule, int8 and strips on OpenVINO: ``test_openvino.py``)."""

from __future__ import annotations

import logging

import numpy as np
import pytest

from dsm_infer import contract as C
from dsm_infer.runtime import providers
from dsm_infer.config import DEFAULT_MODEL_DIR, EngineConfig
from dsm_infer.engine import StereoEngine
from dsm_infer.errors import MemoryBudgetError
from dsm_infer.runtime.memory import FIT_MARGIN, IMAGE_BYTES_PER_PX, MemoryProfile, window_budget_px
from dsm_infer.runtime.providers import CPU_FP32, Backend, resolve_backend

HAVE_OPENVINO = bool(providers.openvino_devices()[0])
needs_openvino = pytest.mark.skipif(not HAVE_OPENVINO, reason="OpenVINO is not installed or unusable here: "
                                    f"{providers.openvino_devices()[1]}")
#: OpenVINO fp32 vs onnxruntime's CPU provider on the refined disparity, px (as the export parity check).
PARITY_ATOL_PX = 1e-3


def textured(h: int, w: int, shift: int = 6, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    base = rng.integers(0, 256, (h, w + shift, 3), dtype=np.uint8)
    return np.ascontiguousarray(base[:, shift:]), np.ascontiguousarray(base[:, :-shift])


@pytest.fixture(autouse=True)
def fresh_messages():
    providers._said.clear()
    yield
    providers._said.clear()


def _warnings(caplog) -> list[str]:
    return [r.getMessage() for r in caplog.records if r.levelno >= logging.WARNING]


# ---- choosing a backend ----------------------------------------------------------------------------


def test_config_validates_provider_and_precision():
    with pytest.raises(ValueError, match="provider"):
        EngineConfig(provider="cuda")
    with pytest.raises(ValueError, match="precision"):
        EngineConfig(precision="fp16")
    with pytest.raises(ValueError, match="bf16 needs provider openvino"):
        EngineConfig(provider="cpu", precision="bf16")
    with pytest.raises(ValueError, match="max_memory"):
        EngineConfig(max_memory=0)


def test_cpu_is_cpu():
    assert resolve_backend("cpu", "auto") == CPU_FP32 and CPU_FP32.label == "cpu-fp32"


@pytest.mark.parametrize("provider,precision", [("openvino", "auto"), ("auto", "bf16"), ("openvino", "bf16")])
def test_missing_openvino_falls_back_with_one_warning(monkeypatch, caplog, provider, precision):
    monkeypatch.setattr(providers, "openvino_devices", lambda: ((), "the openvino package is not installed"))
    with caplog.at_level(logging.INFO, logger="dsm_infer"):
        assert resolve_backend(provider, precision) == CPU_FP32
        assert resolve_backend(provider, precision) == CPU_FP32
    warns = _warnings(caplog)
    assert len(warns) == 1 and "not installed" in warns[0] and "CPU provider" in warns[0]


def test_auto_without_openvino_is_cpu_without_warning(monkeypatch, caplog):
    monkeypatch.setattr(providers, "openvino_devices", lambda: ((), "not installed"))
    with caplog.at_level(logging.INFO, logger="dsm_infer"):
        assert resolve_backend("auto", "auto") == CPU_FP32
    assert not _warnings(caplog)


@needs_openvino
def test_auto_picks_bf16_only_with_bf16_instructions(monkeypatch):
    monkeypatch.setattr(providers, "openvino_capabilities", lambda: frozenset({"FP32", "BF16", "INT8"}))
    monkeypatch.setattr(providers, "cpu_has_bf16", lambda: True)
    assert resolve_backend("auto", "auto") == Backend("openvino", "bf16")
    assert resolve_backend("auto", "fp32") == Backend("openvino", "fp32")
    monkeypatch.setattr(providers, "cpu_has_bf16", lambda: False)
    assert resolve_backend("auto", "auto") == Backend("openvino", "fp32")


# ---- OpenVINO: parity, fallback on failure ---------------------------------------------------------


def _engine(model_dir, provider, precision="fp32", **kw) -> StereoEngine:
    return StereoEngine(EngineConfig(model_dir=model_dir, provider=provider, precision=precision, scale="1", **kw))


@needs_openvino
@pytest.mark.parametrize("which,hw", [("test", (96, 224)), ("test", (160, 320)), ("shipped", (128, 448))])
def test_openvino_fp32_matches_cpu_provider(onnx_model_dir, which, hw):
    model_dir = onnx_model_dir if which == "test" else DEFAULT_MODEL_DIR
    if not (model_dir / C.INITIAL.filename).is_file():
        pytest.skip("no packaged model")
    left, right = textured(*hw)
    ov, cpu = _engine(model_dir, "openvino"), _engine(model_dir, "cpu")
    assert ov.backend.label == "openvino-fp32" and cpu.backend.label == "cpu-fp32"
    a, b = ov.predict(left, right), cpu.predict(left, right)
    assert ov.backend.label == "openvino-fp32"  # no fallback happened
    assert float(np.abs(a.disparity - b.disparity).max()) <= PARITY_ATOL_PX
    assert float(np.abs(a.initial - b.initial).max()) <= PARITY_ATOL_PX


@needs_openvino
def test_openvino_bf16_runs_close_to_fp32(onnx_model_dir):
    left, right = textured(96, 224)
    eng = _engine(onnx_model_dir, "openvino", "bf16")
    if not providers.cpu_has_bf16():
        assert eng.backend.label == "openvino-fp32"
        return
    a = eng.predict(left, right)
    b = _engine(onnx_model_dir, "cpu").predict(left, right)
    assert eng.backend.label == "openvino-bf16" and np.isfinite(a.disparity).all()
    assert float(np.median(np.abs(a.disparity - b.disparity))) < 1.0


def _replace_openvino_graph(eng: StereoEngine, name: str, make) -> None:
    """Make the engine's OpenVINO session of graph ``name`` ``make(real session)``, for every window shape."""
    original = eng._graphs

    def graphs(hw, **kw):
        sessions = dict(original(hw, **kw))
        if eng.backend.provider == "openvino":
            sessions[name] = make(sessions[name])
        return sessions

    eng._graphs = graphs


@needs_openvino
def test_openvino_run_failure_falls_back_once(onnx_model_dir, caplog):
    from onnxruntime.capi import onnxruntime_pybind11_state as state

    class Failing:
        def run(self, *args, **kwargs):
            raise state.RuntimeException("[ONNXRuntimeError] : 6 : OpenVINO-EP: compile failed\nstack...")

    left, right = textured(96, 224)
    eng = _engine(onnx_model_dir, "openvino")
    _replace_openvino_graph(eng, C.INITIAL.name, lambda real: Failing())
    with caplog.at_level(logging.WARNING, logger="dsm_infer"):
        res = eng.predict(left, right)
        eng.predict(left, right)
    warns = _warnings(caplog)
    assert eng.backend == CPU_FP32 and np.isfinite(res.disparity).all()
    assert len(warns) == 1 and "compile failed" in warns[0] and "\n" not in warns[0]
    ref = _engine(onnx_model_dir, "cpu").predict(left, right)
    np.testing.assert_allclose(res.disparity, ref.disparity, atol=1e-5)


@needs_openvino
def test_openvino_non_finite_output_falls_back(onnx_model_dir, caplog):
    eng = _engine(onnx_model_dir, "openvino")

    class NaN:
        def __init__(self, real):
            self.real = real

        def run(self, names, feeds):
            return [np.full_like(x, np.nan) for x in self.real.run(names, feeds)]

    _replace_openvino_graph(eng, C.MATCH.name, NaN)
    with caplog.at_level(logging.WARNING, logger="dsm_infer"):
        res = eng.predict(*textured(96, 224))
    assert eng.backend == CPU_FP32 and np.isfinite(res.disparity).all()
    assert any("non-finite" in w for w in _warnings(caplog))


@needs_openvino
def test_openvino_load_failure_falls_back(onnx_model_dir, monkeypatch, caplog):
    from dsm_infer.runtime.openvino import OpenVINOGraph

    monkeypatch.setattr(OpenVINOGraph, "config", lambda self: {"INFERENCE_PRECISION_HINT": "no-such-precision"})
    with caplog.at_level(logging.WARNING, logger="dsm_infer"):
        eng = _engine(onnx_model_dir, "openvino")
        res = eng.predict(*textured(64, 96))  # the first compile fails: the window reruns on onnxruntime
    assert eng.backend == CPU_FP32 and np.isfinite(res.disparity).all()
    warns = _warnings(caplog)
    assert len(warns) == 1 and "cannot compile" in warns[0] and "\n" not in warns[0]


# ---- memory budget -----------------------------------------------------------------------------------


def test_window_budget_arithmetic():
    p = MemoryProfile(bytes_per_px=1000.0, fixed_bytes=10 * 2**20)
    # 1000 MB budget, 100 MB resident, a 1 MPix image (72 MB of buffers): 828 MB for a window's real peak, which
    # may run FIT_MARGIN above the profile's line; 10 MB of it fixed
    assert window_budget_px(p, 1000, 100 * 2**20, 2**20) == int(((1000 - 100 - 72) / FIT_MARGIN - 10) * 2**20 / 1000)


def test_the_measured_line_bounds_every_measured_window_and_keeps_each_windows_highest_run():
    from dsm_infer.runtime.memory import measure

    base = 100 * 2**20
    bumps = {49152: 30e6, 147456: 0.0, 524288: 5e6}  # one small window far above a straight line
    calls: list[tuple[int, int, bool]] = []

    def run(h, w, trim):
        calls.append((h, w, trim))
        nth = sum(c == (h, w, trim) for c in calls)
        q = base + 20e6 + 1000.0 * h * w + bumps[h * w] * (nth == 2)  # the second run of each window is higher
        return {"initial": q, "matchability": q - 1e6, "refine": q - 2e6, "held": base + 10e6}

    p = measure(run, base, shapes=((128, 384), (256, 576), (512, 1024)), repeats=2)
    assert len(calls) == 3 * 2 * 2  # three windows, twice each, plain and trimmed
    assert p.bytes_per_px == pytest.approx((1000.0 * 524288 + 5e6 - 1000.0 * 147456) / (524288 - 147456))
    for area, bump in bumps.items():
        assert base + p.window_bytes(area) >= base + 20e6 + 1000.0 * area + bump - 1.0


def test_a_window_planned_at_the_budget_edge_keeps_room_for_the_peak_measured_above_the_line():
    # Measured (dsm-fast, openvino-int8 and -fp32): windows up to 31x the profile's larger window peaked up to 4.5 %
    # above its line. The largest window the planner allows must still fit when its run does that.
    p = MemoryProfile(bytes_per_px=1071.0, fixed_bytes=167_424_000.0)  # the shipped export's openvino-int8 line
    baseline, image_px = 193 * 2**20, 1504 * 1024
    area = window_budget_px(p, 2048, baseline, image_px)
    assert baseline + IMAGE_BYTES_PER_PX * image_px + 1.045 * p.window_bytes(area) <= 2048 * 2**20
    assert area < 1504 * 1024  # so Motorcycle enlarged 2x no longer runs as one plain window at this budget


@pytest.mark.parametrize("label", ["openvino-bf16", "openvino-int8", "cpu-fp32"])
def test_the_default_budget_leaves_a_process_room_beside_an_enlarged_small_pair(label):
    # Motorcycle (741x500) under --scale auto runs enlarged 2x, padded 1504x1024. With the default budget that
    # window must stay one plain window when the process holds 150 MB more than the loaded engine (193 MB measured):
    # at the earlier 2,048 MB default, 150 MB more put it in the strip mode, 1.27 s instead of 0.97 s (openvino-bf16,
    # docs/backends.md#memory; bf16 now keeps it whole up to ~400 MB more, int8 ~200 MB).
    profile = StereoEngine(EngineConfig(provider="cpu")).info.memory[label]  # the shipped model's measured lines
    baseline, image_px = (193 + 150) * 2**20, 1504 * 1024
    assert window_budget_px(profile, EngineConfig().max_memory, baseline, image_px) >= image_px


def test_export_stores_memory_profile(onnx_model_dir):
    eng = _engine(onnx_model_dir, "cpu")
    assert "cpu-fp32" in eng.info.memory
    prof = eng.memory_profile()
    assert prof.source == "metadata" and prof.bytes_per_px > 0


def test_graphs_without_metadata_are_measured_at_load(onnx_model_dir, tmp_path):
    import shutil

    import onnx

    d = tmp_path / "m"
    shutil.copytree(onnx_model_dir, d)
    model = onnx.load(str(d / C.INITIAL.filename))
    keep = [(p.key, p.value) for p in model.metadata_props if p.key != C.META_MEMORY]
    del model.metadata_props[:]
    for k, v in keep:
        e = model.metadata_props.add()
        e.key, e.value = k, v
    onnx.save(model, str(d / C.INITIAL.filename))
    eng = _engine(d, "cpu")
    assert eng.info.memory == {}
    prof = eng.memory_profile()
    assert prof is not None and prof.source == "measured at load" and prof.bytes_per_px > 0


def test_smaller_budget_gives_smaller_tiles(onnx_model_dir):
    hw = (2160, 3840)
    big = _engine(onnx_model_dir, "cpu", max_memory=100_000).tile_plan(hw)
    small = _engine(onnx_model_dir, "cpu", max_memory=3_000).tile_plan(hw)
    assert len(big) == 1 and len(small) > 1 and len({t.shape for t in small}) == 1


def test_smallest_tile_that_cannot_fit_is_a_clear_error(onnx_model_dir):
    eng = _engine(onnx_model_dir, "cpu", max_memory=256)
    left = np.zeros((4320, 7680, 3), np.uint8)
    with pytest.raises(MemoryBudgetError, match=r"raise --max-memory") as info:
        eng.predict(left, left)
    assert "smallest tile" in str(info.value) and "\n" not in str(info.value)


# ---- command line ----------------------------------------------------------------------------------


@pytest.mark.parametrize("command", ["infer", "eval", "kitti"])
def test_every_engine_command_has_the_backend_options(command):
    from click.testing import CliRunner

    from cli import main

    out = CliRunner().invoke(main, [command, "--help"]).output
    for flag in ("--provider [auto|cpu|openvino]", "--precision [auto|fp32|bf16|int8]", "--max-memory"):
        assert flag in out, (command, flag)


def test_cli_backend_errors_and_verbose_line(onnx_model_dir, tmp_path, caplog):
    import cv2
    from click.testing import CliRunner

    from cli import main

    left, right = textured(64, 160)
    cv2.imwrite(str(tmp_path / "l.png"), left)
    cv2.imwrite(str(tmp_path / "r.png"), right)
    args = ["infer", str(tmp_path / "l.png"), str(tmp_path / "r.png"), "-o", str(tmp_path / "out"),
            "--model", str(onnx_model_dir)]
    bad = CliRunner().invoke(main, [*args, "--provider", "cpu", "--precision", "bf16"])
    assert bad.exit_code == 1 and "bf16 needs provider openvino" in bad.output and "Traceback" not in bad.output
    big = np.zeros((4320, 7680, 3), np.uint8)
    cv2.imwrite(str(tmp_path / "L.png"), big)
    small = CliRunner().invoke(main, ["infer", str(tmp_path / "L.png"), str(tmp_path / "L.png"), "-o",
                                      str(tmp_path / "out8k"), "--model", str(onnx_model_dir), "--max-memory", "256"])
    assert small.exit_code == 1 and "raise --max-memory" in small.output and "Traceback" not in small.output
    with caplog.at_level(logging.INFO, logger="dsm_infer"):
        ok = CliRunner().invoke(main, ["-v", *args, "--provider", "cpu"])
    assert ok.exit_code == 0, ok.output
    assert any(r.getMessage().startswith("backend: cpu-fp32") for r in caplog.records)
