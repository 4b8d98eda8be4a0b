"""The occlusion refill (dsm_infer/classical/occlusion.py, models/occlusion.py): SGBM's right view of a scene with an
occluder, a left-only band that took the occluder's disparity found by the left-right check and given the
background's back, the same answer from numpy, PyTorch and the exported graph at a size other than the traced one,
and the engine feeding the right-view maps to a refine graph that declares them."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import textured_pair
from dsm_infer.classical.occlusion import inconsistent, refill_occluded, right_view_disparity


def occluder_scene(h: int = 96, w: int = 320, bg: int = 8, fg: int = 24, x0: int = 150, x1: int = 230, seed: int = 0):
    """A textured background at disparity ``bg`` and a textured square at ``fg`` over columns [x0, x1) of the left
    view: (left, right, true left disparity, the left-only band's mask)."""
    rng = np.random.default_rng(seed)
    back = rng.integers(0, 256, (h, w + 64, 3)).astype(np.uint8)
    front = rng.integers(0, 256, (h, x1 - x0, 3)).astype(np.uint8)
    left = back[:, 64 - bg:64 - bg + w].copy()  # left(x) = right(x - bg)
    right = back[:, 64:64 + w].copy()
    left[:, x0:x1] = front
    right[:, x0 - fg:x1 - fg] = front
    truth = np.full((h, w), float(bg), np.float32)
    truth[:, x0:x1] = fg
    band = np.zeros((h, w), bool)
    band[:, x0 - (fg - bg):x0] = True  # seen by the left camera only: the right view has the square there
    return left, right, truth, band


def test_right_view_of_a_shifted_pair_is_the_shift():
    left, right = textured_pair(96, 256, shift=11, seed=3)
    d, valid = right_view_disparity(left, right, np.full((96, 256), 10.0, np.float32))
    assert valid[:, :200].mean() > 0.9  # the right view's band without a match is on its right
    assert np.median(np.abs(d[valid] - 11)) < 0.1


def test_the_left_only_band_that_took_the_occluder_is_found_and_gets_the_background_back():
    left, right, truth, band = occluder_scene()
    fattened = truth.copy()
    fattened[band] = 24.0  # the occluder's disparity spread over the band, as the network does
    dr, vr = right_view_disparity(left, right, truth)
    bad = inconsistent(fattened, dr, vr)
    rows = slice(8, -8)
    assert bad[rows][band[rows]].mean() > 0.9
    assert bad[rows, 40:][~band[rows, 40:]].mean() < 0.02  # elsewhere the right view agrees
    out, refilled = refill_occluded(fattened, dr, vr)
    assert np.abs(out[rows][band[rows]] - 8.0).max() < 0.5  # the lower end of each run: the background's side
    assert np.array_equal(out[~refilled], fattened[~refilled])
    right_answer, _ = refill_occluded(truth, dr, vr)  # the truth passes where the right view knows better
    assert np.abs(right_answer - truth)[rows, 40:].max() < 1.0


torch = pytest.importorskip("torch")


def _t(a: np.ndarray):
    return torch.from_numpy(np.ascontiguousarray(a, dtype=np.float32))[None, None]


@pytest.mark.torch
@pytest.mark.parametrize("w", [300, 1000])
def test_pytorch_refill_equals_numpy(w):
    from models.occlusion import refill

    rng = np.random.default_rng(w)
    d = rng.uniform(5, 40, (64, w)).astype(np.float32)
    dr, vr = d.copy(), rng.uniform(size=(64, w)) > 0.1
    dr[rng.uniform(size=(64, w)) < 0.3] += 10  # contradicted at random: runs of every length up to ~10
    out_np, m_np = refill_occluded(d, dr, vr)
    out_t, m_t = refill(_t(d), _t(dr), _t(vr))
    assert np.array_equal(m_t[0, 0].numpy() > 0.5, m_np)
    np.testing.assert_allclose(out_t[0, 0].numpy(), out_np, atol=1e-5)


@pytest.mark.torch
def test_exported_refill_equals_pytorch_at_a_size_other_than_the_traced_one(tmp_path):
    """What the refine graph's parity check cannot see (its pair needs no refill): the exported refill at another
    width than the traced example's (a size frozen in by the exporter once gave wrong columns beyond it)."""
    ort = pytest.importorskip("onnxruntime")
    from models.occlusion import refill

    class Refill(torch.nn.Module):
        def forward(self, d, dr, vr):
            return refill(d, dr, vr)

    small = [torch.rand(1, 1, 16, 64) * 20 for _ in range(3)]
    path = tmp_path / "refill.onnx"
    dims = {0: "b", 2: "h", 3: "w"}
    torch.onnx.export(Refill(), tuple(small), str(path), input_names=["d", "dr", "vr"], output_names=["out", "mask"],
                      dynamic_axes={n: dims for n in ("d", "dr", "vr", "out", "mask")}, opset_version=17, dynamo=False)
    left, right, truth, band = occluder_scene()
    fattened = truth.copy()
    fattened[band] = 24.0
    dr, vr = right_view_disparity(left, right, truth)
    sess = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    got, mask = sess.run(None, {"d": _t(fattened).numpy(), "dr": _t(dr).numpy(), "vr": _t(vr).numpy()})
    want, want_mask = refill(_t(fattened), _t(dr), _t(vr))
    assert mask.sum() > 1000
    np.testing.assert_array_equal(mask, want_mask.numpy())
    np.testing.assert_allclose(got, want.numpy(), atol=1e-5)


@pytest.fixture(scope="module")
def default_engines():
    from dsm_infer import contract as C
    from dsm_infer.config import DEFAULT_MODEL_DIR, EngineConfig
    from dsm_infer.engine import StereoEngine

    if not (DEFAULT_MODEL_DIR / C.REFINE.filename).is_file():
        pytest.skip("no default model shipped")
    return {fill: StereoEngine(EngineConfig(scale="1", fill_occlusions=fill)) for fill in (False, True)}


def test_the_default_model_refills_the_left_only_band_when_asked(default_engines):
    """--fill-occlusions on the default model: the band beside the square's left edge, which the network partly gives
    the square's disparity, gets the background's; elsewhere the map stays as it is; off, nothing is refilled."""
    left, right, truth, band = occluder_scene(seed=1)
    rows = slice(8, -8)
    results = {fill: e.predict(left, right) for fill, e in default_engines.items()}
    assert default_engines[True].fills_occlusions and default_engines[False].fills_occlusions
    err = {fill: np.abs(r.disparity - truth)[rows] for fill, r in results.items()}
    in_band = {fill: float((e[band[rows]] > 2).mean()) for fill, e in err.items()}
    assert in_band[True] <= min(in_band[False], 0.05)
    elsewhere = ~band[rows] & (np.arange(truth.shape[1]) >= 40)[None, :]
    assert abs(float((err[True][elsewhere] > 2).mean()) - float((err[False][elsewhere] > 2).mean())) < 0.001
    assert results[True].timings["sgbm"] > 0 and 0.0 <= results[True].confidence.min() <= 1.0
    assert results[True].occlusions_filled and not results[False].occlusions_filled


def test_fill_occlusions_is_refused_for_a_model_without_the_refill(onnx_model_dir, tmp_path):
    from click.testing import CliRunner

    from cli import main
    from dsm_infer.config import EngineConfig
    from dsm_infer.engine import StereoEngine
    from dsm_infer.errors import ConfigError

    with pytest.raises(ConfigError, match="fill-occlusions needs a model with the occlusion refill"):
        StereoEngine(EngineConfig(model_dir=onnx_model_dir, fill_occlusions=True))
    left, right = textured_pair(64, 128)
    import cv2

    cv2.imwrite(str(tmp_path / "l.png"), left)
    cv2.imwrite(str(tmp_path / "r.png"), right)
    res = CliRunner().invoke(main, ["infer", str(tmp_path / "l.png"), str(tmp_path / "r.png"), "-o",
                                    str(tmp_path / "out"), "--model", str(onnx_model_dir), "--fill-occlusions"])
    assert res.exit_code != 0 and "needs a model with the occlusion refill" in res.output
    assert "Traceback" not in res.output and not (tmp_path / "out").exists()
    # folders on Ray: refused by the driver from the graph's declared inputs, before a cluster starts
    for side, img in (("L", left), ("R", right)):
        (tmp_path / side).mkdir()
        cv2.imwrite(str(tmp_path / side / "p.png"), img)
    res = CliRunner().invoke(main, ["infer", str(tmp_path / "L"), str(tmp_path / "R"), "-o", str(tmp_path / "out3"),
                                    "--model", str(onnx_model_dir), "--fill-occlusions", "--ray", "--workers", "1"])
    assert res.exit_code != 0 and "needs a model with the occlusion refill" in res.output
    assert "Traceback" not in res.output and not (tmp_path / "out3").exists()


def test_a_tiled_pair_refills_as_one_window_does(default_engines):
    """A pair in several tiles: SGBM's right view runs once on the whole pair and each tile's refine graph reads its
    cut, so the band is refilled as in one window."""
    from dsm_infer.config import EngineConfig
    from dsm_infer.engine import StereoEngine

    left, right, truth, band = occluder_scene(h=160, w=640, x0=300, x1=420, seed=1)
    tiled = StereoEngine(EngineConfig(scale="1", fill_occlusions=True, tile_pixels=160 * 384))
    assert len(tiled.tile_plan(left.shape[:2])) > 1
    whole = default_engines[True].predict(left, right).disparity
    parts = tiled.predict(left, right).disparity
    rows = slice(8, -8)
    assert float((np.abs(parts - truth)[rows][band[rows]] > 2).mean()) <= 0.05
    assert float(np.median(np.abs(parts - whole))) < 0.05
