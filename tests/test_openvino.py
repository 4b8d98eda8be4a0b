"""OpenVINO's own runtime: the auto rule (faked capabilities), parity with onnxruntime, strips compiled once per
shape, the int8 export's gate (refusing and passing, nothing partial left), and the --precision errors."""

from __future__ import annotations

import logging
import sys
from pathlib import Path

import numpy as np
import pytest

from dsm_infer import contract as C
from dsm_infer.runtime import openvino as openvino_runtime
from dsm_infer.runtime import providers
from dsm_infer.config import EngineConfig
from dsm_infer.engine import StereoEngine
from dsm_infer.errors import ConfigError
from dsm_infer.runtime.providers import CPU_FP32, Backend, resolve_backend

HAVE_OPENVINO = openvino_runtime.status()[0]
needs_openvino = pytest.mark.skipif(not HAVE_OPENVINO, reason=f"OpenVINO unusable here: {openvino_runtime.status()[1]}")
PARITY_ATOL_PX = 1e-3

from test_providers import fresh_messages, textured  # noqa: E402,F401 (the same pair and message reset)


# ---- the auto rule -----------------------------------------------------------------------------------


@pytest.mark.parametrize("caps,native_bf16,int8,expected", [
    ({"FP32", "INT8", "BIN", "EXPORT_IMPORT"}, False, True, "openvino-int8"),     # AVX2 AMD EPYC, int8 shipped
    ({"FP32", "INT8", "BIN", "EXPORT_IMPORT"}, False, False, "openvino-fp32"),    # ... a model without int8
    ({"FP32", "BF16", "INT8", "FP16"}, True, True, "openvino-bf16"),              # AMX Xeon
    ({"FP32", "INT8"}, True, True, "openvino-int8"),                               # bf16 flags, OpenVINO without BF16
    ({"FP32", "BF16"}, False, True, "openvino-fp32"),                              # BF16 listed, no native bf16; no INT8
    ({"FP32"}, False, False, "openvino-fp32"),                                     # ARM without int8 kernels
])
def test_auto_rule(monkeypatch, caps, native_bf16, int8, expected):
    monkeypatch.setattr(providers, "openvino_devices", lambda: (("CPU",), None))
    monkeypatch.setattr(providers, "openvino_capabilities", lambda: frozenset(caps))
    monkeypatch.setattr(providers, "cpu_has_bf16", lambda: native_bf16)
    assert resolve_backend("auto", "auto", int8_graphs=int8).label == expected
    assert resolve_backend("openvino", "fp32", int8_graphs=int8).label == "openvino-fp32"


def test_auto_without_openvino_is_cpu_and_says_why(monkeypatch, caplog):
    monkeypatch.setattr(providers, "openvino_devices", lambda: ((), "the openvino package is not installed"))
    with caplog.at_level(logging.INFO, logger="dsm_infer"):
        assert resolve_backend("auto", "auto", int8_graphs=True) == CPU_FP32
    msgs = [r.getMessage() for r in caplog.records]
    assert any("onnxruntime's CPU provider" in m and "not installed" in m for m in msgs)
    assert not [r for r in caplog.records if r.levelno >= logging.WARNING]


def test_int8_requests(monkeypatch, caplog):
    monkeypatch.setattr(providers, "openvino_devices", lambda: (("CPU",), None))
    monkeypatch.setattr(providers, "openvino_capabilities", lambda: frozenset({"FP32", "INT8"}))
    assert resolve_backend("openvino", "int8", int8_graphs=True) == Backend("openvino", "int8")
    with pytest.raises(ConfigError, match="no int8 graphs"):
        resolve_backend("auto", "int8", int8_graphs=False)
    with pytest.raises(ConfigError, match="int8 needs provider openvino"):
        resolve_backend("cpu", "int8", int8_graphs=True)
    with pytest.raises(ConfigError, match="int8 needs provider openvino"):
        EngineConfig(provider="cpu", precision="int8")
    monkeypatch.setattr(providers, "openvino_devices", lambda: ((), "not installed"))
    with caplog.at_level(logging.WARNING, logger="dsm_infer"):
        assert resolve_backend("auto", "int8", int8_graphs=True) == CPU_FP32
    assert len(caplog.records) == 1 and "not installed" in caplog.records[0].getMessage()


def test_status_without_the_package(monkeypatch):
    monkeypatch.setitem(sys.modules, "openvino", None)  # import openvino -> ImportError
    ok, why = openvino_runtime.status.__wrapped__()
    assert not ok and "not installed" in why


def test_engine_runs_without_openvino(onnx_model_dir, monkeypatch):
    monkeypatch.setattr(providers, "openvino_devices", lambda: ((), "the openvino package is not installed"))
    eng = StereoEngine(EngineConfig(model_dir=onnx_model_dir, scale="1"))
    assert eng.backend == CPU_FP32 and np.isfinite(eng.predict(*textured(64, 160)).disparity).all()


@needs_openvino
def test_the_openvino_path_neither_imports_onnxruntime_nor_builds_its_sessions(onnx_model_dir):
    """A one-pair command on OpenVINO paid onnxruntime's import and three sessions only to check the graphs
    (0.25 + ~0.6 s of its start); the check now reads OpenVINO's model, and a fallback still reaches onnxruntime."""
    import subprocess

    code = (
        "import sys, numpy as np\n"
        "from dsm_infer.config import EngineConfig\n"
        "from dsm_infer.engine import StereoEngine\n"
        f"eng = StereoEngine(EngineConfig(model_dir={str(onnx_model_dir)!r}, provider='openvino', precision='fp32'))\n"
        "rng = np.random.default_rng(0)\n"
        "img = rng.integers(0, 256, (64, 96, 3), dtype=np.uint8)\n"
        "assert np.isfinite(eng.predict(img, np.roll(img, -3, axis=1)).disparity).all()\n"
        "print(eng.backend.label, 'onnxruntime' in sys.modules, len(eng._sessions))\n"
        "eng._load(eng.backend.__class__('cpu', 'fp32'))\n"
        "print('onnxruntime' in sys.modules, len(eng._sessions))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, check=True)
    assert out.stdout.split() == ["openvino-fp32", "False", "0", "True", "3"], out.stderr[-2000:]


# ---- parity, compile cache, strips ------------------------------------------------------------------


def _engine(model_dir, provider="openvino", precision="fp32", **kw) -> StereoEngine:
    return StereoEngine(EngineConfig(model_dir=model_dir, provider=provider, precision=precision, scale="1", **kw))


@needs_openvino
@pytest.mark.parametrize("hw", [(96, 224), (65, 161)])
def test_openvino_fp32_parity_and_one_compile_per_shape(onnx_model_dir, hw):
    left, right = textured(*hw)
    ov, cpu = _engine(onnx_model_dir), _engine(onnx_model_dir, "cpu")
    a, b = ov.predict(left, right), ov.predict(left, right)
    ref = cpu.predict(left, right)
    assert ov.backend.label == "openvino-fp32"
    assert float(np.abs(a.disparity - ref.disparity).max()) <= PARITY_ATOL_PX
    assert float(np.abs(a.initial - ref.initial).max()) <= PARITY_ATOL_PX
    np.testing.assert_array_equal(a.disparity, b.disparity)
    padded = tuple(-(-s // C.STRIDE) * C.STRIDE for s in hw)
    graphs = ov._by_shape[padded]
    assert all(len(g.shapes) == 1 for g in graphs.values())  # compiled once, reused by the second call


@needs_openvino
def test_thread_count_and_precision_reach_the_compiled_graph(onnx_model_dir, monkeypatch):
    from dsm_infer.runtime.openvino import OpenVINOGraph

    def compiled(graph):
        graph.prepare({C.LEFT: (1, 3, 64, 128), C.RIGHT: (1, 3, 64, 128)})
        return next(iter(graph._compiled.values()))[0]

    g = compiled(OpenVINOGraph(onnx_model_dir / C.INITIAL.filename, "fp32", threads=1))
    assert int(g.get_property("INFERENCE_NUM_THREADS")) == 1
    assert str(g.get_property("INFERENCE_PRECISION_HINT")).lower() in ("f32", "<type: 'float32'>", "float32")
    monkeypatch.setenv("OMP_NUM_THREADS", "1")  # honoured where the caller left the count at 0, as onnxruntime's
    assert int(compiled(OpenVINOGraph(onnx_model_dir / C.INITIAL.filename)).get_property("INFERENCE_NUM_THREADS")) == 1


@needs_openvino
def test_openvino_strips_compile_each_strip_shape_once(onnx_model_dir, monkeypatch):
    left, right = textured(256, 192)
    eng = _engine(onnx_model_dir)
    plain = eng.predict(left, right)
    eng._by_shape.clear()
    monkeypatch.setattr(eng, "_strip_mode", lambda hw: True)
    monkeypatch.setattr(eng, "_strip_rows", lambda window, padded: 64)
    a, b = eng.predict(left, right), eng.predict(left, right)
    np.testing.assert_allclose(a.disparity, plain.disparity, atol=1e-4)
    np.testing.assert_array_equal(a.disparity, b.disparity)
    match = eng._by_shape[(256, 192)][C.MATCH.name]
    # the window's own shape (compiled at load) + first, middle and last strip: 4 rows of 64, halo 32
    heights = sorted({dict(s)[C.SCORE][2] * C.FEATURE_STRIDE for s in match.shapes})
    assert heights == [96, 128, 256], heights


@needs_openvino
def test_two_shapes_that_do_not_fit_together_keep_their_compiled_models(onnx_model_dir, monkeypatch):
    """A pair at two shapes (``auto``'s coarse pass, then the enlarged one) on a budget that cannot hold both
    shapes' working memory: the older shape's buffers are handed back, its compiled models kept, so alternating
    compiles each shape once (dropping them recompiled both at every Motorcycle pair: 5.0 -> 2.6 s)."""
    from dsm_infer.runtime.memory import MemoryProfile
    from dsm_infer.runtime.openvino import OpenVINOGraph

    eng = _engine(onnx_model_dir)
    compiled = []
    real = OpenVINOGraph._compile
    monkeypatch.setattr(OpenVINOGraph, "_compile", lambda self, shapes: compiled.append(shapes) or real(self, shapes))
    released = []
    monkeypatch.setattr(OpenVINOGraph, "release", lambda self: released.append(self))
    eng._by_shape.clear()
    free = eng.config.max_memory * 2 ** 20 - eng._baseline
    # each window alone fits (0.55 of the budget), two do not
    eng._memory = MemoryProfile(bytes_per_px=1.0, fixed_bytes=0.55 * free)
    small, big = textured(64, 96), textured(96, 160)
    for pair in (small, big, small, big):
        eng.predict(*pair)
    assert set(eng._by_shape) == {(64, 96), (96, 160)}
    assert len(compiled) == 2 * 3  # each shape's three graphs, once
    assert released  # the older shape's buffers were handed back instead


@needs_openvino
@pytest.mark.parametrize("chosen", [1.0, 2.0])
def test_auto_compiles_only_the_initial_graph_for_its_coarse_pass(onnx_model_dir, monkeypatch, chosen):
    """``auto``'s coarse pass (half size) needs only the scene's range: its shape compiles the initial graph alone
    (cold start of one small pair: one compile, not three), unless the pair then runs at that shape, whose other
    graphs are then compiled and fed the coarse pass's score."""
    monkeypatch.setattr("dsm_infer.engine.choose_scale", lambda *a, **k: chosen)
    left, right = textured(128, 256)
    eng = StereoEngine(EngineConfig(model_dir=onnx_model_dir, provider="openvino", precision="fp32", scale="auto"))
    res = eng.predict(left, right)
    full = {g.name for g in C.GRAPHS}
    assert res.scale == chosen
    assert set(eng._by_shape[(64, 128)]) == ({C.INITIAL.name} if chosen == 1.0 else full)
    if chosen == 1.0:
        assert set(eng._by_shape[(128, 256)]) == full
    fixed = StereoEngine(EngineConfig(
        model_dir=onnx_model_dir, provider="openvino", precision="fp32", scale=str(chosen)))
    np.testing.assert_array_equal(res.disparity, fixed.predict(left, right).disparity)


@needs_openvino
def test_a_shape_compiled_side_by_side_leaves_the_process_locale_as_it_was(onnx_model_dir, monkeypatch):
    """OpenVINO's compile sets the C locale and puts back what it found; two side-by-side compiles that interleave
    (the second saving the first's "C" and putting it back last) must not leave the process in the C locale."""
    import locale
    import threading

    try:
        before = locale.setlocale(locale.LC_ALL, "C.UTF-8")
    except locale.Error:
        pytest.skip("no C.UTF-8 locale here")
    first, second, done = threading.Event(), threading.Event(), threading.Event()
    order = []
    lock = threading.Lock()
    real = openvino_runtime.OpenVINOGraph._compile

    def interleaved(self, shapes):  # the race, forced: A saves and sets C, B saves C and sets C, A restores, B last
        if threading.current_thread() is threading.main_thread():  # the load's one-graph probe, not side by side
            return real(self, shapes)
        with lock:
            order.append(self.path.name)
            rank = len(order)
        if rank > 2:
            return real(self, shapes)
        # A (rank 1): save, set C, let B go, wait for B to have saved; B: wait, save A's C, set C, wait for A's end
        wait_before, announce, wait_after = (None, first, second) if rank == 1 else (first, second, done)
        if wait_before is not None:
            wait_before.wait(10)
        saved = locale.setlocale(locale.LC_ALL)
        locale.setlocale(locale.LC_ALL, "C")
        announce.set()
        wait_after.wait(10)
        out = real(self, shapes)
        locale.setlocale(locale.LC_ALL, saved)  # B's restore comes last and puts back A's C
        if rank == 1:
            done.set()
        return out

    monkeypatch.setattr(openvino_runtime.OpenVINOGraph, "_compile", interleaved)
    try:
        _engine(onnx_model_dir).predict(*textured(64, 128))
        after = locale.setlocale(locale.LC_ALL)
    finally:
        locale.setlocale(locale.LC_ALL, before)
    assert sorted(order) == sorted(f"{g.name}.onnx" for g in C.GRAPHS)  # the shape's graphs, a thread each
    assert second.is_set() and after == before


@needs_openvino
def test_openvino_that_cannot_fit_the_budget_falls_back_to_onnxruntime(onnx_model_dir, caplog):
    from dsm_infer.runtime.memory import MemoryProfile

    eng = _engine(onnx_model_dir, max_memory=3_000)
    eng._memory = MemoryProfile(bytes_per_px=1e6, fixed_bytes=0.0)  # OpenVINO far hungrier than onnxruntime
    with caplog.at_level(logging.WARNING, logger="dsm_infer"):
        tiles = eng.tile_plan((2160, 3840))
    assert eng.backend == CPU_FP32 and tiles
    warns = [r.getMessage() for r in caplog.records if r.levelno >= logging.WARNING]
    assert len(warns) == 1 and "smallest tile" in warns[0] and "onnxruntime" in warns[0]


# ---- int8 ---------------------------------------------------------------------------------------------


@pytest.fixture
def int8_inputs(int8_model, onnx_model_dir, tmp_path, photo_cache):
    """A fresh copy of the test model without int8 graphs, the photograph cache, and the session's quantization."""
    if int8_model is None:
        pytest.skip("NNCF or OpenVINO unusable here")
    import shutil

    d = tmp_path / "m"
    d.mkdir()
    for spec in C.GRAPHS:
        shutil.copy(onnx_model_dir / spec.filename, d / spec.filename)
    return d, photo_cache


def _quantize(model_dir, photo_cache, monkeypatch, max_drop):
    from export.int8 import quantize_model

    monkeypatch.setenv("DSM_PHOTO_CACHE", str(photo_cache))
    return quantize_model(model_dir, calibration=4, validation=2, hw=(64, 128), max_drop=max_drop,
                          motorcycle_scale="2")


def _reuse_quantization(monkeypatch, int8_model) -> None:
    """NNCF replaced by the session's quantization of the same graphs (``int8_model``): the subject of a test that
    uses this is what the export does with int8 graphs (its gate, its files), not NNCF, which ran once."""
    import shutil

    import onnx

    import export.int8 as q

    src = int8_model[0]

    def copied(model_dir, graph, feeds, out_xml, **kwargs):
        spec = next(s for s in C.GRAPHS if s.name == graph)
        same = (onnx.load(str(Path(model_dir) / spec.filename)).graph.SerializeToString()
                == onnx.load(str(src / spec.filename)).graph.SerializeToString())
        assert same, f"{model_dir} is not the network the session quantized"
        for ext in (".bin", ".xml"):
            shutil.copyfile(openvino_runtime.int8_path(src, spec).with_suffix(ext), Path(out_xml).with_suffix(ext))

    monkeypatch.setattr(q, "quantize_graph", copied)
    monkeypatch.setattr(q, "_calibration_feeds", lambda *args, **kwargs: [])


def _leftovers(model_dir) -> list[str]:
    return sorted(p.name for p in model_dir.iterdir() if p.name.startswith(".") or "int8" in p.name)


@needs_openvino
def test_int8_gate_refuses_and_writes_nothing(int8_inputs, int8_model, small_memory_probe, monkeypatch):
    from export.int8 import Int8GateError

    model_dir, photos = int8_inputs
    _reuse_quantization(monkeypatch, int8_model)
    with pytest.raises(Int8GateError, match=r"int8 not written: bad-2 on .* rose") as info:
        _quantize(model_dir, photos, monkeypatch, max_drop=-1.0)
    assert "\n" not in str(info.value)
    assert _leftovers(model_dir) == []


@needs_openvino
def test_int8_gate_passes_and_engine_runs_int8(int8_model, small_memory_probe, monkeypatch):
    if int8_model is None:
        pytest.skip("NNCF or OpenVINO unusable here")
    model_dir, report = int8_model  # quantize_model through a gate that passes anything, once per session
    assert report.written and report.passed and [s.name for s in report.sets] == [
        "procedural validation", "photo validation", "Motorcycle"]
    # the default quantizes every graph with a convolution outside its float scope: the tiny model has a CSPN
    # kernel net, so both
    assert report.graphs == (C.INITIAL.name, C.REFINE.name)
    assert _leftovers(model_dir) == ["initial.int8.bin", "initial.int8.xml", "int8.json", "refine.int8.bin",
                                     "refine.int8.xml"]
    assert openvino_runtime.int8_graphs(model_dir) == (C.INITIAL.name, C.REFINE.name)
    left, right = textured(96, 224)
    q = _engine(model_dir, precision="int8")
    assert q.backend.label == "openvino-int8"
    d8, d32 = q.predict(left, right).disparity, _engine(model_dir).predict(left, right).disparity
    assert np.isfinite(d8).all() and float(np.median(np.abs(d8 - d32))) < 2.0
    monkeypatch.setattr(providers, "cpu_has_bf16", lambda: False)
    assert _engine(model_dir, precision="auto").backend.label == "openvino-int8"


@needs_openvino
@pytest.mark.parametrize("chosen", [1.0, 2.0])
def test_on_int8_the_coarse_pass_runs_the_fp32_initial_graph_and_the_pair_its_int8_one(int8_model, monkeypatch,
                                                                                       small_memory_probe, chosen):
    """OpenVINO imports a cached int8 graph slower than an fp32 one (Motorcycle's coarse shape: 0.68 against 0.26 s):
    ``auto``'s coarse pass, which only reads the scene's range, runs the fp32 initial graph on int8; the pair itself
    runs int8 throughout, the coarse shape's included (its coarse score is then not reused)."""
    from dsm_infer.engine import COARSE_INITIAL

    if int8_model is None:
        pytest.skip("NNCF or OpenVINO unusable here")
    monkeypatch.setattr("dsm_infer.engine.choose_scale", lambda *a, **k: chosen)
    left, right = textured(128, 256)
    eng = StereoEngine(EngineConfig(model_dir=int8_model[0], provider="openvino", precision="int8", scale="auto"))
    res = eng.predict(left, right)
    coarse = eng._by_shape[(64, 128)]
    assert coarse[COARSE_INITIAL].path.name == C.INITIAL.filename  # fp32
    pair = coarse if chosen == 2.0 else eng._by_shape[(128, 256)]
    assert pair[C.INITIAL.name].path.name == "initial.int8.xml" and pair[C.REFINE.name].path.name == "refine.int8.xml"
    fixed = StereoEngine(EngineConfig(model_dir=int8_model[0], provider="openvino", precision="int8",
                                      scale=str(chosen))).predict(left, right)
    np.testing.assert_array_equal(res.disparity, fixed.disparity)


@needs_openvino
def test_int8_quantizes_only_the_graphs_with_convolutions_outside_their_float_scope(onnx_model_dir, tmp_path):
    """The tiny model's refine graph has a CSPN kernel net (int8 speeds it up); without the CSPN it has no
    convolution left to quantize, and the default then quantizes the initial graph alone."""
    pytest.importorskip("torch")
    from export.export import export_random_init
    from export.int8 import quantizable_graphs

    assert quantizable_graphs(onnx_model_dir) == (C.INITIAL.name, C.REFINE.name)
    export_random_init("dsm-test", tmp_path, check=False, parity_sizes=(), refine=False, measure_memory=False)
    assert quantizable_graphs(tmp_path) == (C.INITIAL.name,)


@needs_openvino
def test_a_new_export_removes_the_int8_graphs_of_the_old_one(int8_model, tmp_path, small_memory_probe, monkeypatch):
    """int8 graphs are quantized from one export's initial graph: exporting new weights into the folder must not
    leave them for ``auto`` to run beside the new graphs."""
    from conftest import copy_model
    from export.export import export_random_init

    if int8_model is None:
        pytest.skip("NNCF or OpenVINO unusable here")
    model_dir = copy_model(int8_model[0], tmp_path / "m")
    report = export_random_init("dsm-test", model_dir, seed=1, check=False, parity_sizes=(), measure_memory=False)
    assert _leftovers(model_dir) == []
    assert set(report.int8_removed) == {"initial.int8.bin", "initial.int8.xml", "int8.json", "refine.int8.bin",
                                        "refine.int8.xml"}
    assert any("removed the earlier export's int8 graphs" in line for line in report.lines())
    monkeypatch.setattr(providers, "cpu_has_bf16", lambda: False)
    assert _engine(model_dir, precision="auto").backend.label == "openvino-fp32"


# ---- command line -------------------------------------------------------------------------------------


def test_precision_cli_errors_are_one_line(onnx_model_dir, tmp_path):
    import cv2
    from click.testing import CliRunner

    from cli import main

    left, right = textured(64, 160)
    cv2.imwrite(str(tmp_path / "l.png"), left)
    cv2.imwrite(str(tmp_path / "r.png"), right)
    args = ["infer", str(tmp_path / "l.png"), str(tmp_path / "r.png"), "-o", str(tmp_path / "out"),
            "--model", str(onnx_model_dir)]
    for extra, text in ((["--provider", "cpu", "--precision", "int8"], "int8 needs provider openvino"),
                        (["--precision", "int8"], "no int8 graphs")):
        res = CliRunner().invoke(main, [*args, *extra])
        assert res.exit_code == 1 and text in res.output, res.output
        assert "Traceback" not in res.output and len(res.output.strip().splitlines()) == 1, res.output
    res = CliRunner().invoke(main, [*args, "--precision", "fp16"])
    assert res.exit_code == 2 and "fp16" in res.output and "Traceback" not in res.output
    assert not (tmp_path / "out").exists()


@needs_openvino
def test_export_int8_cli_refusal_is_one_line_and_leaves_no_int8_files(tmp_path, photo_cache, int8_model,
                                                                      small_memory_probe, monkeypatch):
    pytest.importorskip("torch")
    if int8_model is None:
        pytest.skip("NNCF or OpenVINO unusable here")
    from click.testing import CliRunner

    from cli import main

    monkeypatch.setenv("DSM_PHOTO_CACHE", str(photo_cache))
    import export.int8 as q

    _reuse_quantization(monkeypatch, int8_model)  # the same network: dsm-test, seed 0
    real = q.quantize_model
    monkeypatch.setattr(q, "quantize_model", lambda d, **kw: real(d, **{**kw, "calibration": 4, "validation": 2,
                                                                        "hw": (64, 128), "motorcycle_scale": "2"}))
    out = tmp_path / "m"
    res = CliRunner().invoke(main, ["export", "--random-init", "--variant", "dsm-test", "-o", str(out),
                                    "--parity-size", "64x128", "--no-measure-memory", "--int8",
                                    "--int8-max-drop", "-1"])
    assert res.exit_code == 1 and "int8 not written" in res.output and "Traceback" not in res.output, res.output
    assert res.output.strip().splitlines()[-1].startswith("Error: int8 not written")
    assert sorted(p.name for p in out.iterdir()) == sorted(s.filename for s in C.GRAPHS)


def test_refine_int8_scope_quantizes_only_the_two_cnn_bodies():
    """The refine graph's float scope (measured: quantizing more fails the gate) leaves the ZNCC statistics, the CSPN
    and both nets' output layers in float, and only the kernel net's UNet and the re-match CNN's body in int8."""
    import re

    from export.int8 import FLOAT_SCOPES

    def kept_float(name: str) -> bool:
        return any(re.fullmatch(p, name) for p in FLOAT_SCOPES[C.REFINE.name])

    for name in ("/refinement/kernel/unet/encoder.0/encoder.0.0/conv1/Conv/WithoutBiases",
                 "/rematch/body/body.0/Conv/WithoutBiases"):
        assert not kept_float(name), name
    for name in ("/rematch/head/Conv/WithoutBiases", "/refinement/kernel/head/Conv", "/rematch/Concat_27",
                 "/rematch/AveragePool_5", "/refinement/Mul_3", "Multiply_62549"):
        assert kept_float(name), name
    assert set(FLOAT_SCOPES) == {C.INITIAL.name, C.REFINE.name, C.REFINE_ENLARGED.name}
    assert FLOAT_SCOPES[C.REFINE_ENLARGED.name] == FLOAT_SCOPES[C.REFINE.name]


@needs_openvino
def test_bf16_runs_a_refine_graph_with_a_confidence_from_its_int8_file_else_in_fp32(onnx_model_dir, tmp_path):
    """bf16 worsens the confidence's ranking (docs/backends.md): on bf16 the default model's refine graph, which
    gives a confidence, runs its int8 IR, or fp32 where the folder has none; the other graphs, and a refine graph
    without a confidence, stay bf16; fp32 and int8 are what they say."""
    from dsm_infer.config import DEFAULT_MODEL_DIR

    precision = openvino_runtime.graph_precision
    if not (DEFAULT_MODEL_DIR / C.REFINE.filename).is_file():
        pytest.skip("no default model shipped")
    assert openvino_runtime.int8_graphs(DEFAULT_MODEL_DIR) == (C.INITIAL.name, C.REFINE.name, C.REFINE_ENLARGED.name)
    assert precision(DEFAULT_MODEL_DIR, C.REFINE, "bf16") == "int8"
    assert precision(DEFAULT_MODEL_DIR, C.INITIAL, "bf16") == precision(DEFAULT_MODEL_DIR, C.MATCH, "bf16") == "bf16"
    assert [precision(DEFAULT_MODEL_DIR, C.REFINE, p) for p in ("fp32", "int8")] == ["fp32", "int8"]
    fp32_only = tmp_path / "fp32_only"
    fp32_only.mkdir()
    for spec in C.GRAPHS:
        (fp32_only / spec.filename).write_bytes((DEFAULT_MODEL_DIR / spec.filename).read_bytes())
    assert precision(fp32_only, C.REFINE, "bf16") == "fp32"
    assert precision(onnx_model_dir, C.REFINE, "bf16") == "bf16"  # the test variant has no confidence stage
    graphs = openvino_runtime.load_graphs(DEFAULT_MODEL_DIR, "bf16", 1)
    assert graphs[C.REFINE.name].path == openvino_runtime.int8_path(DEFAULT_MODEL_DIR, C.REFINE)
    assert graphs[C.REFINE.name].config()["INFERENCE_PRECISION_HINT"] == "f32"
    assert graphs[C.INITIAL.name].config()["INFERENCE_PRECISION_HINT"] == "bf16"
