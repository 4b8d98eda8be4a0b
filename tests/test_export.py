"""Export: three graphs that follow the contract and match PyTorch at a size other than the traced one."""

from __future__ import annotations

import json

import numpy as np
import pytest

torch = pytest.importorskip("torch")
onnx = pytest.importorskip("onnx")

from click.testing import CliRunner  # noqa: E402

from cli import main  # noqa: E402
from dsm_infer import contract as C  # noqa: E402
from export.export import PARITY_ATOL_PX, export_random_init, parity  # noqa: E402
from models.init import randomize  # noqa: E402
from models.registry import build_model  # noqa: E402

pytestmark = pytest.mark.torch


def _export(variant, out_dir, **kw):
    """A parity test's export: without the memory measurement (test_providers pins that it is stored)."""
    return export_random_init(variant, out_dir, measure_memory=False, **kw)


def test_graphs_follow_contract(onnx_model_dir):
    for spec in C.GRAPHS:
        model = onnx.load(str(onnx_model_dir / spec.filename))
        assert [i.name for i in model.graph.input] == list(spec.inputs)
        assert [o.name for o in model.graph.output] == list(spec.outputs)
        meta = {p.key: p.value for p in model.metadata_props}
        assert meta[C.META_GRAPH] == spec.name and meta[C.META_VARIANT] == "dsm-test"
        assert meta[C.META_MAX_DISPARITY] == "64" and meta[C.META_STRIDE] == str(C.STRIDE)
        assert meta[C.META_COLOR_ORDER] == "BGR"
        for inp in list(model.graph.input) + list(model.graph.output):
            dims = inp.type.tensor_type.shape.dim
            suffix = "/4" if inp.name == C.SCORE else ""  # a 1/4-resolution tensor's dims say so
            assert dims[2].dim_param == "height" + suffix and dims[3].dim_param == "width" + suffix


@pytest.mark.parametrize("hw", [(96, 160), (32, 32)])
def test_parity_at_untraced_sizes(onnx_model_dir, hw):
    net = randomize(build_model("dsm-test"), seed=0)
    diffs = parity(net, onnx_model_dir, hw)
    assert diffs[C.REFINED] < PARITY_ATOL_PX and diffs[C.DISPARITY] < PARITY_ATOL_PX


def test_parity_detects_a_wrong_model(onnx_model_dir):
    other = randomize(build_model("dsm-test"), seed=1)
    assert parity(other, onnx_model_dir, (64, 128))[C.DISPARITY] > PARITY_ATOL_PX


def test_export_cli_random_init(tmp_path):
    res = CliRunner().invoke(main, ["export", "--random-init", "--variant", "dsm-test", "-o", str(tmp_path),
                                    "--check", "--parity-size", "64x128"])
    assert res.exit_code == 0, res.output
    assert "parity ok" in res.output
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(s.filename for s in C.GRAPHS)
    # the memory the engine plans tiles with, measured on every backend here and stored in the initial graph
    meta = {p.key: p.value for p in onnx.load(str(tmp_path / C.INITIAL.filename)).metadata_props}
    from dsm_infer.runtime import openvino as openvino_runtime

    labels = {"cpu-fp32"} | ({"openvino-fp32"} if openvino_runtime.status()[0] else set())
    assert labels <= set(json.loads(meta[C.META_MEMORY]))


def test_export_cli_bad_variant(tmp_path):
    res = CliRunner().invoke(main, ["export", "--random-init", "--variant", "nope", "-o", str(tmp_path)])
    assert res.exit_code != 0 and "is not one of" in res.output


def test_export_cli_override_the_model_cannot_take_is_one_error_line(tmp_path):
    out = tmp_path / "m"
    res = CliRunner().invoke(main, ["export", "--random-init", "--variant", "dsm-test", "--matchability-lowpass",
                                    "-o", str(out)])  # dsm-test makes matchability at full resolution
    lines = [ln for ln in res.output.splitlines() if ln.strip()]
    assert res.exit_code == 1 and len(lines) == 1 and "matchability_lowpass needs upsample" in lines[0], res.output
    assert not out.exists()


def test_no_refine_export_passes_disparity_through(tmp_path):
    _export("dsm-test", tmp_path, refine=False, parity_sizes=())
    import onnxruntime as ort

    sess = ort.InferenceSession(str(tmp_path / C.REFINE.filename))
    d = np.random.rand(1, 1, 32, 64).astype(np.float32)
    out = sess.run(None, {C.LEFT: np.zeros((1, 3, 32, 64), np.float32), C.DISPARITY: d,
                          C.MATCHABILITY: np.zeros_like(d)})[0]
    assert np.array_equal(out, d)


def test_export_from_training_checkpoint(tmp_path):
    """A checkpoint written by the training loop exports, with the ablation switches it was built with."""
    from models.checkpoint import TRAIN_FORMAT

    net = randomize(build_model("dsm-test", refine_matchability=False), seed=3)
    ckpt = tmp_path / "last.pt"
    torch.save({"format": TRAIN_FORMAT, "step": 5, "variant": "dsm-test", "model": net.state_dict(),
                "model_config": net.cfg.to_dict(), "config": {"variant": "dsm-test"}}, ckpt)
    res = CliRunner().invoke(main, ["export", "--checkpoint", str(ckpt), "-o", str(tmp_path / "m"), "--check",
                                    "--parity-size", "64x128", "--no-measure-memory"])
    assert res.exit_code == 0, res.output
    meta = {p.key: p.value for p in onnx.load(str(tmp_path / "m" / C.REFINE.filename)).metadata_props}
    assert meta[C.META_VARIANT] == "dsm-test"  # the base variant; the ablation switch is in the weights
    initial = {p.key for p in onnx.load(str(tmp_path / "m" / C.INITIAL.filename)).metadata_props}
    assert C.META_MEMORY not in initial  # --no-measure-memory: the engine measures at load instead


def test_stride_two_regularizer_exports_with_parity(tmp_path):
    from models.config import UNetConfig

    report = _export("dsm-test", tmp_path, parity_sizes=((64, 128), (96, 160)), reg_stride=2,
                                reg_unet=UNetConfig(1, 1, (), (4, 8, 8), 4, "3d"))
    assert report.ok


def test_trilinear_regularizer_exports_with_parity(tmp_path):
    from models.config import UNetConfig

    report = _export("dsm-test", tmp_path, parity_sizes=((64, 128), (96, 160)), reg_stride=2,
                                reg_upsample="trilinear", reg_unet=UNetConfig(1, 1, (), (4, 8, 8), 4, "3d"))
    assert report.ok


def test_smooth_regularizer_exports_with_parity(tmp_path):
    from models.config import UNetConfig

    report = _export("dsm-test", tmp_path, parity_sizes=((64, 128), (96, 160)), reg_stride=2,
                                reg_upsample="smooth", reg_unet=UNetConfig(1, 1, (), (4, 8, 8), 4, "3d"))
    assert report.ok


def test_convex_upsampling_exports_with_parity_and_runs_in_the_engine(tmp_path):
    """The matchability graph of a convex-upsampling model also takes the left image; the engine feeds it
    (graphs without that input, e.g. the shipped ones, keep running: the other tests)."""
    import onnxruntime as ort

    from dsm_infer.config import EngineConfig
    from dsm_infer.engine import StereoEngine

    report = export_random_init("dsm-test", tmp_path, parity_sizes=((64, 128), (96, 160)), upsample="convex")
    assert report.ok
    sess = ort.InferenceSession(str(tmp_path / C.MATCH.filename), providers=["CPUExecutionProvider"])
    assert [a.name for a in sess.get_inputs()] == [C.SCORE, C.LEFT]
    rng = np.random.default_rng(0)
    base = rng.integers(0, 256, (96, 200, 3), dtype=np.uint8)
    res = StereoEngine(EngineConfig(model_dir=tmp_path, provider="cpu", scale="1")).predict(
        base[:, 8:], base[:, :-8])
    assert res.disparity.shape == (96, 192) and np.isfinite(res.disparity).all()
    from dsm_infer.runtime import providers

    if providers.openvino_devices()[0]:  # OpenVINO's static sessions get the left image's shape too
        eng = StereoEngine(EngineConfig(model_dir=tmp_path, provider="openvino", precision="fp32", scale="1"))
        ov = eng.predict(base[:, 8:], base[:, :-8])
        assert eng.backend.label == "openvino-fp32"  # no fallback
        assert np.abs(ov.disparity - res.disparity).max() < PARITY_ATOL_PX


def test_default_variant_code_path_parity(tmp_path):
    """The shipped default's own export path: dsm-fast (``upsample='maps'``, ``reg_stride`` 2, absdiff volume,
    the sub-voxel head and the per-voxel fine branch), exported and checked against PyTorch."""
    from models.variants import DEFAULT_VARIANT, VARIANTS

    cfg = VARIANTS[DEFAULT_VARIANT]
    assert DEFAULT_VARIANT == "dsm-fast" and cfg.upsample == "maps" and cfg.reg_stride == 2
    report = _export(DEFAULT_VARIANT, tmp_path, seed=0, check=True, parity_sizes=((64, 128),))
    assert report.ok
    meta = {p.key: p.value for p in onnx.load(str(tmp_path / C.INITIAL.filename)).metadata_props}
    assert meta[C.META_VARIANT] == DEFAULT_VARIANT
    net = randomize(build_model(DEFAULT_VARIANT), seed=0)
    diffs = parity(net, tmp_path, (96, 160))  # a size the export did not trace
    assert diffs[C.REFINED] < PARITY_ATOL_PX and diffs[C.DISPARITY] < PARITY_ATOL_PX


@pytest.mark.parametrize("norm", ["pixel", "instance"])
def test_feature_norm_variants_export_with_parity(tmp_path, norm):
    report = _export("dsm-test", tmp_path, parity_sizes=((64, 128),), feature_norm=norm)
    assert report.ok


def test_features_of_the_enlarged_pair_export_with_parity(tmp_path):
    """feature_upscale 2: the volume is built from the features of the pair enlarged 2x (bicubic), area-pooled back
    onto the 1/4 grid; the graph contract is unchanged and onnxruntime agrees with PyTorch."""
    from models.cost_volume import build_volume

    net = build_model("dsm-test", feature_upscale=2).eval()
    left, right = (torch.rand(1, 3, 64, 128) * 255 for _ in range(2))
    with torch.no_grad():
        x = torch.nn.functional.interpolate(torch.cat([net.normalize(left), net.normalize(right)], dim=0),
                                            scale_factor=2.0, mode="bicubic", align_corners=False)
        fl, fr = torch.nn.functional.avg_pool2d(net.features(x), 2).chunk(2, dim=0)
        assert fl.shape[-2:] == (16, 32)
        torch.testing.assert_close(net.volume(left, right), build_volume(net.cfg.volume, fl, fr, net.cfg.volume_levels))
    report = _export("dsm-test", tmp_path, parity_sizes=((64, 128), (96, 160)), feature_upscale=2)
    assert report.ok, report.max_abs
    with pytest.raises(ValueError, match="feature_upscale"):
        build_model("dsm-test", feature_upscale=3)


def test_windowed_softargmin_exports_with_parity(tmp_path):
    import onnx

    report = _export("dsm-test", tmp_path, parity_sizes=((64, 128),), softargmin_window=6)
    assert report.ok
    meta = {p.key: p.value for p in onnx.load(str(tmp_path / "matchability.onnx")).metadata_props}
    assert meta["dsm.softargmin_window"] == "6"


def test_matchability_lowpass_exports_with_parity(tmp_path):
    import onnx

    from models.config import UNetConfig

    report = _export("dsm-test", tmp_path, parity_sizes=((64, 128), (96, 160)), reg_stride=2,
                                upsample="maps", matchability_lowpass=True,
                                reg_unet=UNetConfig(1, 1, (), (4, 8, 8), 4, "3d"))
    assert report.ok
    meta = {p.key: p.value for p in onnx.load(str(tmp_path / "matchability.onnx")).metadata_props}
    assert meta["dsm.matchability_lowpass"] == "1"


def test_fewer_refine_iterations_export_with_parity(tmp_path):
    import onnx

    report = _export("dsm-test", tmp_path, parity_sizes=((64, 128),), refine_iterations=5)
    assert report.ok
    graph = onnx.load(str(tmp_path / "refine.onnx"))
    assert {p.key: p.value for p in graph.metadata_props}["dsm.refine_iterations"] == "5"
    assert sum(n.op_type == "Pad" for n in graph.graph.node) == 5  # one zero-padded read per CSPN step


def test_subbin_table_exports_with_parity(tmp_path):
    import onnx

    from models.config import UNetConfig

    table = (0.3, -0.2, 0.1, 0.4, -0.1, 0.0, 0.2, -0.3)
    report = _export("dsm-test", tmp_path, parity_sizes=((64, 128), (96, 160)), reg_stride=2,
                                upsample="maps", subbin_table=table,
                                reg_unet=UNetConfig(1, 1, (), (4, 8, 8), 4, "3d"))
    assert report.ok
    meta = {p.key: p.value for p in onnx.load(str(tmp_path / "matchability.onnx")).metadata_props}
    assert tuple(float(v) for v in meta["dsm.subbin_table"].split(",")) == table
