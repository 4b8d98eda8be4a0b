"""Input scale (dsm_infer.runtime.scaling): the rule ``auto`` follows, and the engine giving back disparities in
input pixels at any scale, including a shift beyond the model's range."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from dsm_infer import contract as C
from dsm_infer.config import DEFAULT_MODEL_DIR, EngineConfig, ScaleError, parse_scale
from dsm_infer.engine import StereoEngine
from dsm_infer.runtime.scaling import (BLOCK_SPREAD_PX, MIN_SCALE, choose_scale, coarse_scale, restore_blocks,
                                      restore_map, saturated, score_disparity)


def test_parse_scale():
    assert parse_scale("auto") is None and parse_scale(" AUTO ") is None
    assert parse_scale("0.5") == 0.5 and parse_scale(2) == 2.0
    for bad in ("0", "-1", "nan", "inf", "big", None):
        with pytest.raises(ScaleError):
            parse_scale(bad)
    with pytest.raises(ScaleError):
        EngineConfig(scale="fast")


def test_auto_enlarges_small_pairs_with_small_disparities():
    d = np.full((500, 741), 60.0, np.float32)  # Motorcycle-like: 741x500, disparities up to ~60
    assert choose_scale(d, 192, d.shape, 2_000_000) == MIN_SCALE


def test_auto_keeps_or_shrinks_when_the_range_or_the_pixels_demand_it():
    d = np.full((375, 1242), 150.0, np.float32)  # KITTI-like: near disparities use most of the range
    assert choose_scale(d, 192, d.shape, 2_000_000) == 1.0
    d4k = np.full((2160, 3840), 300.0, np.float32)  # 4K, disparities beyond the range
    s = choose_scale(d4k, 192, d4k.shape, 2_000_000)
    assert 300.0 / s <= 0.8 * 192 and 2160 * 3840 / s ** 2 <= 2_000_000
    assert coarse_scale((2160, 3840), 2_000_000) >= 4.0 and coarse_scale((500, 741), 2_000_000) == 2.0
    assert coarse_scale((48, 64), 2_000_000) == 1.0  # half size would be under one stride


def test_saturation_and_restore():
    d = np.zeros((10, 10), np.float32)
    assert not saturated(d, 192)
    d[:2] = 190.0
    assert saturated(d, 192)
    up = restore_map(np.full((20, 30), 4.0, np.float32), (40, 60), 0.5)
    assert up.shape == (40, 60) and np.allclose(up, 2.0)


def test_an_enlarged_map_comes_back_by_blocks_without_a_value_between_two_depths():
    # network size 2x the input: each input pixel reads its 2x2 block; disparities in network px, times 0.5
    rng = np.random.default_rng(0)
    d = 40.0 + rng.random((40, 60), dtype=np.float32)  # smooth: blocks spread < 1 network px
    c = rng.random((40, 60), dtype=np.float32)
    out, conf = restore_blocks(d, c, (20, 30), 0.5)
    assert np.array_equal(out, restore_map(d, (20, 30), 0.5))  # smooth blocks: the average, as before
    blocks = np.stack([c[0::2, 0::2], c[0::2, 1::2], c[1::2, 0::2], c[1::2, 1::2]])
    assert np.array_equal(conf, blocks.min(axis=0))  # as sure as the least sure part
    d[:, 31:] += 40.0  # a depth edge through the blocks of input column 15 (network columns 30 | 31)
    c[:, 31] = 0.99  # its right half the surer one
    c[:, 30] = 0.01
    out, _ = restore_blocks(d, c, (20, 30), 0.5)
    mean = restore_map(d, (20, 30), 0.5)
    assert np.all(np.abs(mean[:, 15] - 30.0) < 1.0)  # bilinear: halfway, a depth neither side has
    assert np.allclose(out[:, 15], 0.5 * d[::2, 31], atol=0.5) and np.all(out[:, 15] > 40.0)  # the surer side's
    assert np.array_equal(out[:, :15], mean[:, :15]) and np.array_equal(out[:, 16:], mean[:, 16:])
    assert 2.0 * BLOCK_SPREAD_PX < 40.0  # the edge is one the rule sees


def test_a_shrunk_map_comes_back_by_blocks_too():
    # network size half the input: each input pixel interpolates between 2x2 network pixels; at an edge it takes one
    d = np.full((10, 20), 30.0, np.float32)
    d[:, 10:] = 60.0  # in network px: 60 -> 120 input px against 30 -> 60
    c = np.full((10, 20), 0.5, np.float32)
    c[:, 9] = 0.9  # the pixel left of the edge the surer
    out, conf = restore_blocks(d, c, (20, 40), 2.0)
    mean = restore_map(d, (20, 40), 2.0)
    between = (mean > 61.0) & (mean < 119.0)  # what the bilinear resize gives across the edge
    assert between.any() and not ((out > 61.0) & (out < 119.0)).any()
    assert np.all(out[:, 19] == 60.0)  # the support of input column 19 is network columns 9 | 10: the surer one, 9
    assert np.all(out[:, :17] == mean[:, :17]) and np.all(out[:, 23:] == mean[:, 23:])  # away from it: unchanged
    assert np.all(conf == 0.5)  # every support holding the surer column holds a 0.5 one too: the lowest


def _shifted(h: int, w: int, shift: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(3)
    base = cv2.GaussianBlur(rng.integers(0, 256, (h, w + shift, 3), dtype=np.uint8), (7, 7), 0)
    return np.ascontiguousarray(base[:, :w]), np.ascontiguousarray(base[:, shift:])


needs_default = pytest.mark.skipif(not (DEFAULT_MODEL_DIR / C.INITIAL.filename).is_file(),
                                   reason="no default model shipped in dsm_infer/weights/")


@needs_default
@pytest.mark.parametrize("scale", ["0.5", "2"])
def test_fixed_scale_gives_the_shift_in_input_pixels(scale):
    left, right = _shifted(256, 512, 16)
    res = StereoEngine(EngineConfig(scale=scale)).predict(left, right)
    assert res.scale == float(scale) and res.disparity.shape == (256, 512)
    assert np.median(res.disparity[32:-32, 48:-32]) == pytest.approx(16, abs=1.0)


@needs_default
def test_auto_recovers_a_shift_beyond_the_model_range(caplog):
    """A uniform shift of 240 px with a model whose range is 192: at scale 1 the model returns a wrong,
    smaller match (~67 px); auto reads the shift from its half-size coarse pass and runs the pair shrunk."""
    shift = 240
    left, right = _shifted(192, 768, shift)
    res = StereoEngine(EngineConfig(scale="auto")).predict(left, right)
    assert res.scale >= 2.0
    interior = res.disparity[24:-24, shift + 32:-24]
    assert np.median(interior) == pytest.approx(shift, abs=4.0)


def test_cli_scale_option_is_checked(tmp_path):
    from click.testing import CliRunner

    from cli import main

    left, right = _shifted(64, 128, 4)
    for name, img in (("l.png", left), ("r.png", right)):
        cv2.imwrite(str(tmp_path / name), img)
    res = CliRunner().invoke(main, ["infer", str(tmp_path / "l.png"), str(tmp_path / "r.png"), "-o",
                                    str(tmp_path / "out"), "--scale", "fast"])
    # a bad option value is a usage error, as for every option (issue 36: --scale exited 1 without the usage)
    assert res.exit_code == 2 and "Usage:" in res.output and "scale must be 'auto', an enlargement" in res.output
    assert "Invalid value for '--scale'" in res.output and "Traceback" not in res.output
    assert not (tmp_path / "out").exists()
    res = CliRunner().invoke(main, ["infer", str(tmp_path / "l.png"), str(tmp_path / "r.png"), "-o",
                                    str(tmp_path / "out"), "--color-range", "wide"])
    assert res.exit_code == 2 and "Usage:" in res.output and "Invalid value for '--color-range'" in res.output


def test_scale_as_an_enlargement_and_how_it_reads():
    """Issue 36: "scale 0.5" read as half size but meant enlarged 2x. ``Nx`` is the enlargement; a plain number
    keeps its old meaning (input px per network px); what is printed is the enlargement."""
    from dsm_infer.config import describe_scale

    assert parse_scale("2x") == 0.5 and parse_scale("0.5X") == 2.0 and parse_scale("1x") == 1.0
    assert parse_scale("0.5") == 0.5  # the older form, still accepted (bench scripts pass it)
    for bad in ("x", "0x", "-2x", "2xx"):
        with pytest.raises(ScaleError):
            parse_scale(bad)
    assert describe_scale(0.5) == "enlarged 2x" and describe_scale(1.0) == "as given"
    assert describe_scale(2.0) == "shrunk to 0.5x" and describe_scale(0.625) == "enlarged 1.6x"
    assert EngineConfig(scale="2x").scale == "2x"


def test_score_disparity_reads_the_stronger_mode_in_network_pixels():
    """auto's coarse pass reads the range from the score volume: level j is 4 j + 1.5 px (the matchability graph's
    linear x4 upsampling along disparity), and of two modes the stronger one counts, not a value between them."""
    score = np.full((1, 48, 2, 3), -10.0, np.float32)
    score[0, 10, 0] = 5.0
    score[0, 5, 1], score[0, 30, 1] = 4.0, 5.0
    d = score_disparity(score)
    assert d.shape == (2, 3) and d.dtype == np.float32
    np.testing.assert_allclose(d[0], 4 * 10 + 1.5, atol=1e-3)
    np.testing.assert_allclose(d[1], 4 * 30 + 1.5, atol=1e-3)


def test_score_disparity_agrees_with_the_matchability_graph(onnx_model_dir):
    """The same peaked score volume through the exported matchability graph gives the disparity the coarse pass
    reads (onnxruntime, the graph's own upsampling)."""
    from dsm_infer.runtime.session import load_model

    sessions, info = load_model(onnx_model_dir)
    levels = info.max_disparity // C.FEATURE_STRIDE
    for j in (2, 5, levels - 3):
        score = np.zeros((1, levels, 8, 16), np.float32)
        score[0, j] = 30.0
        feeds = {C.SCORE: score, C.LEFT: np.zeros((1, 3, 32, 64), np.float32)}
        disp = sessions[C.MATCH.name].run([C.DISPARITY], {n: feeds[n] for n in info.inputs(C.MATCH)})[0]
        assert np.median(disp) == pytest.approx(float(score_disparity(score).mean()), abs=0.05)


@needs_default
def test_auto_runs_the_initial_graph_once_where_the_pair_runs_at_its_coarse_scale():
    """A 240 px shift: the coarse pass (half size) reads it and the pair runs at that same scale, so the coarse
    pass's score volume is the full pass's, and the result is a fixed scale-2 run's."""
    left, right = _shifted(192, 768, 240)
    eng = StereoEngine(EngineConfig(scale="auto", provider="cpu", precision="fp32"))
    calls = []

    class Counting:
        def __init__(self, session):
            self.session = session

        def run(self, *a, **k):
            calls.append(1)
            return self.session.run(*a, **k)

    eng._sessions[C.INITIAL.name] = Counting(eng._sessions[C.INITIAL.name])
    res = eng.predict(left, right)
    assert res.scale == 2.0 and len(calls) == 1
    fixed = StereoEngine(EngineConfig(scale="2", provider="cpu", precision="fp32")).predict(left, right)
    np.testing.assert_array_equal(res.disparity, fixed.disparity)


@needs_default
def test_auto_keeps_a_small_near_object_inside_the_range():
    """examples/: a near triangle (~112 px) on under 1 % of the pixels. The scale auto picks must keep it
    inside the model's range, so its disparity agrees with the scale-1 result."""
    from pathlib import Path

    root = Path(__file__).resolve().parents[1] / "examples"
    left, right = cv2.imread(str(root / "left.png")), cv2.imread(str(root / "right.png"))
    ref = StereoEngine(EngineConfig(scale="1", provider="cpu", precision="fp32")).predict(left, right)
    auto = StereoEngine(EngineConfig(scale="auto", provider="cpu", precision="fp32")).predict(left, right)
    near = ref.disparity > 100
    assert near.mean() > 0.003
    assert np.median(auto.disparity[near]) == pytest.approx(np.median(ref.disparity[near]), abs=3.0)


def test_a_model_that_needs_no_enlargement_says_so_and_auto_follows(tmp_path):
    """``auto_min_scale`` (a model whose fine stage gives sub-pixel precision itself records 1): the graphs carry it
    (``contract.META_AUTO_MIN_SCALE``), and ``--scale auto`` then runs a small pair as given instead of enlarged;
    a model without the record keeps ``MIN_SCALE``."""
    pytest.importorskip("torch")
    import onnx

    from export.export import export_random_init

    report = export_random_init("dsm-test", tmp_path, parity_sizes=((64, 128),), auto_min_scale=1.0,
                                measure_memory=False)
    assert report.ok
    meta = {p.key: p.value for p in onnx.load(str(tmp_path / C.INITIAL.filename)).metadata_props}
    assert meta[C.META_AUTO_MIN_SCALE] == "1"
    rng = np.random.default_rng(0)
    base = cv2.resize(rng.integers(0, 256, (24, 44, 3), dtype=np.uint8), (176, 96), interpolation=cv2.INTER_CUBIC)
    left, right = base[:, 8:168], base[:, :160]
    engine = StereoEngine(EngineConfig(model_dir=tmp_path, provider="cpu"))
    assert engine._info.auto_min_scale == 1.0
    assert engine.predict(left, right).scale >= 1.0  # never enlarged (random weights may read a range that shrinks)
    d = np.full((500, 741), 60.0, np.float32)  # Motorcycle-like, as above: the default rule enlarges 2x
    assert choose_scale(d, 192, d.shape, 2_000_000) == MIN_SCALE
    assert choose_scale(d, 192, d.shape, 2_000_000, min_scale=1.0) == 1.0
    with pytest.raises(ValueError, match="auto_min_scale"):
        export_random_init("dsm-test", tmp_path / "bad", auto_min_scale=0.3)
