"""The classical candidate (dsm_infer/classical/) and the fusion stage that reads it (models/fusion.py): SGBM gives a
shifted pair its shift back, its range follows the network's disparity, the stage's hard choice takes exactly one of
its two inputs, and the refine graph takes SGBM's maps, which the engine computes and feeds (PyTorch computing them
itself gives the engine's answer)."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from conftest import textured_pair
from dsm_infer import contract as C
from dsm_infer.classical.candidate import candidate, candidate_batch, search_range


def test_search_range_follows_the_hint_and_the_image_width():
    hint = np.linspace(0, 50, 1000, dtype=np.float32)
    # 99.5th percentile 49.75 + 8 px -> 64
    assert search_range(hint, 400) == 64
    assert search_range(np.zeros(10), 400) == 16
    assert search_range(np.full(10, 500.0), 2000) == 256
    assert search_range(np.full(10, 100.0), 70) == 64  # below the width: SGBM needs a wider image than its range
    assert search_range(np.array([np.nan, np.inf]), 400) == 16


def test_candidate_gives_a_shifted_pair_its_shift_back_and_is_dense():
    left, right = textured_pair(96, 256, shift=11, seed=3)
    d, valid = candidate(left, right, np.full((96, 256), 10.0, np.float32))
    assert d.dtype == np.float32 and valid.dtype == np.float32 and set(np.unique(valid)) <= {0.0, 1.0}
    kept = valid > 0
    assert kept[:, 40:].mean() > 0.9  # the band x < range has no match in SGBM's search
    err = np.abs(d[kept] - 11)
    assert np.median(err) < 0.1 and err.max() < 1.0
    assert (d >= 0).all()  # filled everywhere
    before = cv2.getNumThreads()
    d1, v1 = candidate(left, right, np.full((96, 256), 10.0, np.float32), threads=1)
    assert cv2.getNumThreads() == before  # OpenCV's process-wide setting restored
    np.testing.assert_array_equal(d1, d)
    np.testing.assert_array_equal(v1, valid)
    ds, vs = candidate_batch(np.stack([left.transpose(2, 0, 1)] * 2).astype(np.float32),
                             np.stack([right.transpose(2, 0, 1)] * 2).astype(np.float32),
                             np.full((2, 1, 96, 256), 10.0, np.float32))
    assert ds.shape == vs.shape == (2, 1, 96, 256)
    np.testing.assert_array_equal(ds[1, 0], d)


torch = pytest.importorskip("torch")


@pytest.mark.torch
def test_hard_choice_takes_one_input_and_training_blends():
    from models.fusion import FusionStage

    stage = FusionStage(4)
    g = torch.Generator().manual_seed(0)
    left = torch.rand(1, 3, 16, 32, generator=g)
    d, ds = torch.full((1, 1, 16, 32), 5.0), torch.full((1, 1, 16, 32), 9.0)
    sv, m = torch.ones_like(d), -torch.ones_like(d)
    with torch.no_grad():
        stage.eval()
        assert torch.equal(stage(left, d, ds, sv, m), d)  # the start: the network's disparity
        stage.head.bias.fill_(3.0)
        assert torch.equal(stage(left, d, ds, sv, m), ds)
        stage.train()
        np.testing.assert_allclose(stage(left, d, ds, sv, m).numpy(), 5 + 4 * torch.sigmoid(torch.tensor(3.0)).item(),
                                   rtol=1e-6)
    with pytest.raises(ValueError, match="fusion"):
        FusionStage(2)
    with pytest.raises(ValueError, match="right image"):
        FusionStage(4, zncc=True)(left, d, ds, sv, m)
    from models.registry import build_model
    with pytest.raises(ValueError, match="fusion"):
        build_model("dsm-test", fusion_width=3)
    with pytest.raises(ValueError, match="fusion_zncc"):
        build_model("dsm-test", fusion_zncc=True)


@pytest.mark.torch
@pytest.mark.parametrize("bias, zncc", [(6.0, False), (-6.0, False), (6.0, True)], ids=["sgbm", "network", "zncc"])
def test_fusion_exports_with_parity_and_the_engine_feeds_sgbm(tmp_path, bias, zncc):
    """With the stage forced to one side, the engine returns SGBM's disparity (the shift) or the network's own
    (the same weights without the stage); the refine graph declares SGBM's two maps; PyTorch, computing them itself,
    agrees with the engine."""
    import onnx

    from dsm_infer.config import EngineConfig
    from dsm_infer.engine import StereoEngine
    from export.export import export_graphs
    from models.init import randomize
    from models.registry import build_model

    torch.manual_seed(0)
    net = randomize(build_model("dsm-test", fusion_width=4, fusion_zncc=zncc), seed=0)
    with torch.no_grad():
        net.fusion.head.bias.fill_(bias)
    report = export_graphs(net, tmp_path / "fused", parity_sizes=((64, 128),), measure_memory=False)
    assert report.ok, report.max_abs
    names = [i.name for i in onnx.load(str(tmp_path / "fused" / C.REFINE.filename)).graph.input]
    assert names == [C.LEFT, C.DISPARITY, C.MATCHABILITY, C.RIGHT, C.SGBM, C.SGBM_VALID]

    left, right = textured_pair(96, 224, shift=9, seed=1)
    engine = StereoEngine(EngineConfig(model_dir=tmp_path / "fused", provider="cpu", scale="1"))
    res = engine.predict(left, right)
    assert res.timings["sgbm"] > 0
    to_t = lambda a: torch.from_numpy(a.transpose(2, 0, 1).astype(np.float32))[None]  # noqa: E731
    with torch.no_grad():
        torch_out = net.eval()(to_t(left), to_t(right)).refined[0, 0].numpy()
    assert np.median(np.abs(res.disparity - torch_out)) < 1e-3
    if bias > 0:
        err = np.abs(res.disparity[:, 40:] - 9)
        assert np.median(err) < 0.1 and err.max() < 1.0
        # In tiles, each window gets its cut of the whole pair's SGBM (SGBM is not local), so the answer is the same.
        wide_l, wide_r = textured_pair(96, 640, shift=9, seed=2)
        whole = engine.predict(wide_l, wide_r)
        tiled_engine = StereoEngine(EngineConfig(model_dir=tmp_path / "fused", provider="cpu", scale="1",
                                                 tile_pixels=30_000))
        assert len(tiled_engine.tile_plan(wide_l.shape[:2])) >= 2
        np.testing.assert_allclose(tiled_engine.predict(wide_l, wide_r).disparity, whole.disparity, atol=1e-4)
    else:
        plain = build_model("dsm-test")
        plain.load_state_dict({k: v for k, v in net.state_dict().items() if not k.startswith("fusion.")})
        export_graphs(plain, tmp_path / "plain", parity_sizes=(), measure_memory=False)
        ref = StereoEngine(EngineConfig(model_dir=tmp_path / "plain", provider="cpu", scale="1")).predict(left, right)
        np.testing.assert_allclose(res.disparity, ref.disparity, atol=1e-4)
