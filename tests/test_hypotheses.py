"""Hypothesis selection after the CSPN (models/hypotheses.py): its candidates, its right-image check, its
identity start, that it can learn to fix a blurred depth step, and the refine graph that carries it."""

from __future__ import annotations

import numpy as np
import onnx
import pytest
import torch

from conftest import textured_pair
from dsm_infer import contract as C
from models.hypotheses import HypothesisSelect, candidates, sample_right
from models.normalize import Normalize
from models.registry import build_model


def _tensor(img: np.ndarray) -> torch.Tensor:
    return torch.from_numpy(img).permute(2, 0, 1)[None].float()


def test_candidates_are_the_local_extremes():
    d = torch.zeros(1, 1, 1, 20)
    d[..., 10:] = 30.0  # a step: background 0 left of column 10, foreground 30 from it on
    c = candidates(d, (5,))
    assert c.shape == (1, 3, 1, 20)
    assert torch.equal(c[:, 0], d[:, 0])
    # max over 5 px: the foreground reaches 2 px left of the step; min: the background 2 px right of it
    assert c[0, 1, 0].tolist() == [0.0] * 8 + [30.0] * 12
    assert c[0, 2, 0].tolist() == [0.0] * 12 + [30.0] * 8


def test_separable_window_max_is_the_square_max():
    import torch.nn.functional as F

    from models.hypotheses import _max_square

    x = torch.randn(2, 1, 23, 41)
    for w in (3, 5, 17):
        assert torch.equal(_max_square(x, w), F.max_pool2d(x, w, stride=1, padding=w // 2))


def test_sampling_the_right_view_at_the_shift_gives_the_left_view_back():
    left, right = textured_pair(16, 48, shift=5, seed=3)
    lt, rt = _tensor(left), _tensor(right)
    warped = sample_right(rt, torch.tensor([5.0, 4.5]).view(1, 2, 1, 1).expand(1, 2, 16, 48).contiguous())
    assert warped.shape == (1, 2, 3, 16, 48)
    assert torch.allclose(warped[0, 0, :, :, 5:], lt[0, :, :, 5:])  # exact shift: equal where in view
    halfway = 0.5 * (rt[0, :, :, 0:42] + rt[0, :, :, 1:43])  # x - 4.5 lies between two right columns
    assert torch.allclose(warped[0, 1, :, :, 5:47], halfway[:, :, 0:42], atol=1e-4)


def test_starts_as_the_identity():
    torch.manual_seed(0)
    sel = HypothesisSelect((5, 17))
    left, right = torch.rand(1, 3, 32, 64), torch.rand(1, 3, 32, 64)
    d = torch.zeros(1, 1, 32, 64)
    d[..., 30:] = 25.0
    out = sel(left, right, d)
    assert torch.equal(out, d)


def test_rejects_even_or_tiny_windows():
    with pytest.raises(ValueError, match="odd"):
        HypothesisSelect((4,))
    with pytest.raises(ValueError, match="odd"):
        build_model("dsm-test", select_windows=(1,))


def _step_scene(seed: int, h: int = 16, w: int = 96):
    """A fronto-parallel foreground square at disparity 14 over a background at 4 (different textures), the
    right view made by warping with occlusion, and the ground truth blurred across the steps (what a
    coarse network gives): returns normalised left, right, blurred disparity, ground truth."""
    rng = np.random.default_rng(seed)
    bg = rng.uniform(0, 255, (h, w + 32, 3))
    fg = rng.uniform(0, 255, (h, w + 32, 3))
    x0, x1 = int(rng.integers(24, 40)), int(rng.integers(60, 80))
    gt = np.full((h, w), 4.0)
    gt[:, x0:x1] = 14.0
    left = np.where((gt == 14.0)[..., None], fg[:, :w], bg[:, :w])  # textures in left coordinates
    right = np.empty((h, w, 3))
    xs = np.arange(w)
    for x in xs:  # right(x) shows the foreground point at left x + 14 where it lies on it, else bg at x + 4
        right[:, x] = fg[:, x + 14] if x0 <= x + 14 < x1 else bg[:, x + 4]
    kernel = np.ones(9) / 9.0
    blurred = np.stack([np.convolve(np.pad(r, 4, mode="edge"), kernel, mode="valid") for r in gt])
    norm = Normalize()
    t = lambda a: torch.from_numpy(a.astype(np.float32)).permute(2, 0, 1)[None]  # noqa: E731
    return norm(t(left)), norm(t(right)), torch.from_numpy(blurred.astype(np.float32))[None, None], \
        torch.from_numpy(gt.astype(np.float32))[None, None]


def test_learns_to_sharpen_a_blurred_depth_step():
    torch.manual_seed(0)
    sel = HypothesisSelect((5, 9), width=16)
    opt = torch.optim.Adam(sel.parameters(), lr=3e-4)
    scenes = [_step_scene(s) for s in range(8)]
    test = [_step_scene(100 + s) for s in range(4)]

    def error(batch):
        with torch.no_grad():
            return float(np.mean([(sel(l, r, d) - g).abs().mean().item() for l, r, d, g in batch]))

    before = error(test)
    blurred = float(np.mean([(d - g).abs().mean().item() for _, _, d, g in test]))
    assert abs(before - blurred) < 0.01
    for step in range(300):
        l, r, d, g = scenes[step % len(scenes)]
        loss = (sel(l, r, d) - g).abs().mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
    after = error(test)
    assert after < 0.3 * before, (before, after)


@pytest.fixture(scope="module")
def selection_model_dir(tmp_path_factory):
    """The test variant with a selection stage, random weights everywhere (its head too, so the stage is not
    the identity), exported and checked against PyTorch once for this module."""
    from export.export import export_random_init

    out = tmp_path_factory.mktemp("select_model")
    report = export_random_init("dsm-test", out, select_windows=(5, 9), parity_sizes=((64, 128),), measure_memory=False)
    assert report.ok
    return out


def test_refine_graph_takes_the_right_view_and_matches_pytorch(selection_model_dir):
    names = [i.name for i in onnx.load(str(selection_model_dir / C.REFINE.filename)).graph.input]
    assert names == [C.LEFT, C.DISPARITY, C.MATCHABILITY, C.RIGHT]

    from dsm_infer import EngineConfig, StereoEngine

    left, right = textured_pair(64, 128, shift=6, seed=1)
    result = StereoEngine(EngineConfig(model_dir=selection_model_dir, provider="cpu", scale="1")).predict(left, right)
    assert result.disparity.shape == (64, 128)
    assert np.isfinite(result.disparity).all()


def test_selection_model_tiles_match_untiled(selection_model_dir):
    # The stage reads the right view at x - c and the local extremes over 9 px: every tile must hand it the
    # same right-image columns and neighbourhood as the whole image does, or seams appear in the refined output.
    from dsm_infer import EngineConfig, StereoEngine

    left, right = textured_pair(200, 960, shift=40, seed=4)
    whole = StereoEngine(EngineConfig(model_dir=selection_model_dir, provider="cpu", scale="1"))
    tiled = StereoEngine(EngineConfig(model_dir=selection_model_dir, provider="cpu", scale="1",
                                      tile_pixels=224 * 448))
    assert len(tiled.tile_plan(left.shape[:2])) >= 3
    a, b = whole.predict(left, right), tiled.predict(left, right)
    moved = np.abs(a.disparity - a.initial)
    assert np.mean(moved > 0.05) > 0.05, "the random refinement should change the output somewhere"
    err = np.abs(a.disparity - b.disparity)
    assert np.mean(err <= 0.5) >= 0.99, f"{np.mean(err <= 0.5):.4f} within 0.5 px"
