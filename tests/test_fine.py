"""The fine stage (models/fine.py): its local correlation, its identity start, that it learns to give a shifted
pair's shift back, the occlusion-weighted and ranking losses, and its export (the refine graph then takes the right view)."""

from __future__ import annotations

import math

import numpy as np
import pytest

torch = pytest.importorskip("torch")
onnx = pytest.importorskip("onnx")

import torch.nn.functional as F  # noqa: E402

from dsm_infer import contract as C  # noqa: E402
from models.config import LossConfig  # noqa: E402
from models.fine import FineStage, offsets, sample_along_x  # noqa: E402
from models.losses import dsm_loss  # noqa: E402
from models.net import DSMOutput  # noqa: E402
from models.registry import build_model  # noqa: E402

pytestmark = pytest.mark.torch


def test_offsets_are_symmetric_and_bad_ranges_refused():
    assert offsets(4.0, 1.0) == (-4.0, -3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0, 4.0)
    assert offsets(1.5, 0.5) == (-1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5)
    with pytest.raises(ValueError, match="multiple"):
        offsets(1.0, 0.3)
    with pytest.raises(ValueError):
        build_model("dsm-test", fine_width=8, fine_step=5.0, fine_radius=4.0)


def test_sample_along_x_reads_x_minus_d_linearly_with_edge_values():
    x = torch.arange(8, dtype=torch.float32).view(1, 1, 1, 8).repeat(1, 2, 3, 1)
    d = torch.full((1, 1, 3, 8), 1.25)
    out = sample_along_x(x, d)
    np.testing.assert_allclose(out[0, 0, 0].numpy(), np.clip(np.arange(8) - 1.25, 0, 7), atol=1e-6)


@pytest.mark.parametrize("radius,step", [(4.0, 1.0), (1.5, 0.5), (3.0, 1.0)])
def test_correlations_equal_the_direct_per_offset_sampling(radius, step):
    """The fast form (dot products at whole columns, interpolated) is the direct form, borders included."""
    torch.manual_seed(0)
    stage = FineStage(8, radius, step)
    fl = F.normalize(torch.randn(2, 8, 12, 40), dim=1)
    fr = F.normalize(torch.randn(2, 8, 12, 40), dim=1)
    d2 = torch.rand(2, 1, 12, 40) * 50 - 5  # beyond both borders too
    np.testing.assert_allclose(stage.correlations(fl, fr, d2).numpy(), stage.correlations_direct(fl, fr, d2).numpy(),
                               atol=1e-5)


@pytest.mark.parametrize("stage,prefix", [({"fine_width": 8}, "fine."), ({"rematch_width": 8}, "rematch.")],
                         ids=["fine", "rematch"])
def test_a_network_without_the_stage_loads_into_one_with_it_unchanged(stage, prefix):
    """The fine stage and the re-match stage (models/rematch.py) both start as the identity and need the right view."""
    torch.manual_seed(0)
    base = build_model("dsm-test").eval()
    fine = build_model("dsm-test", **stage).eval()
    result = fine.load_state_dict(base.state_dict(), strict=False)
    assert result.unexpected_keys == [] and all(k.startswith(prefix) for k in result.missing_keys)
    left = torch.rand(1, 3, 64, 128) * 255
    right = torch.roll(left, -3, dims=3)
    with torch.no_grad():
        assert torch.equal(base(left, right).refined, fine(left, right).refined)
    assert fine.refine_needs_right
    with pytest.raises(ValueError, match="right image"):
        fine.refine(left, torch.zeros(1, 1, 64, 128), torch.zeros(1, 1, 64, 128))


def _textured(h: int, w: int, rng: np.random.Generator) -> torch.Tensor:
    img = rng.random((3, h // 4, w // 4)).astype(np.float32)
    t = torch.from_numpy(img)[None]
    return F.interpolate(t, size=(h, w), mode="bicubic", align_corners=False).clamp(0, 1) * 255


def test_trained_stage_gives_a_shifted_pair_its_shift_back():
    """A shifted pair (right = left moved by s px) with a disparity off by up to +-3 px: after a short training
    the stage returns s far more closely than its input, on pairs it has not seen; untrained it is the identity."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)  # small tensors: one thread is as fast, and immune to a busy machine's other load
    try:
        _train_on_shifted_pairs()
    finally:
        torch.set_num_threads(threads)


def _train_on_shifted_pairs():
    torch.manual_seed(0)
    rng = np.random.default_rng(0)
    stage = FineStage(12, 4.0, 1.0)
    opt = torch.optim.Adam(stage.parameters(), lr=3e-3)

    def batch(n: int):
        left, right, gt, d0 = [], [], [], []
        for _ in range(n):
            s = float(rng.uniform(4, 20))
            wide = _textured(48, 160, rng)
            shifted = sample_along_x(wide, torch.full((1, 1, 48, 160), -s))  # right(x) = left(x + s)
            left.append(wide[..., :128])
            right.append(shifted[..., :128])
            gt.append(torch.full((1, 1, 48, 128), s))
            d0.append(torch.full((1, 1, 48, 128), s + float(rng.uniform(-3, 3))))
        return (torch.cat(left), torch.cat(right), torch.cat(gt), torch.cat(d0))

    def norm(x):
        return (x / 255.0 - 0.45) / 0.225

    left, right, gt, d0 = batch(4)
    with torch.no_grad():
        assert torch.allclose(stage(norm(left), norm(right), d0, torch.zeros_like(d0)), d0)
    for _ in range(120):
        left, right, gt, d0 = batch(4)
        loss = (stage(norm(left), norm(right), d0, torch.zeros_like(d0)) - gt)[..., 8:-8].abs().mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
    left, right, gt, d0 = batch(6)
    with torch.no_grad():
        out = stage(norm(left), norm(right), d0, torch.zeros_like(d0))
    before = (d0 - gt)[..., 8:-8].abs().mean().item()
    after = (out - gt)[..., 8:-8].abs().mean().item()
    assert after < 0.4 * before, (before, after)


def test_occluded_pixels_count_more_in_the_loss_only_when_asked():
    gt = torch.full((1, 1, 4, 4), 10.0)
    refined = gt.clone()
    refined[..., 0] += 2.0  # the left column is off by 2 px, and it is left-only
    noc = torch.ones(1, 1, 4, 4, dtype=torch.bool)
    noc[..., 0] = False
    out = DSMOutput(initial=gt, log_scale=torch.zeros_like(gt), refined=refined, matchability=torch.zeros_like(gt))
    plain = dsm_loss(out, gt, None, 192, LossConfig(initial=0, joint=0), noc=noc)["total"].item()
    weighted = dsm_loss(out, gt, None, 192, LossConfig(initial=0, joint=0, occluded=1.0), noc=noc)["total"].item()
    assert plain == pytest.approx(0.5) and weighted == pytest.approx(1.0)
    assert dsm_loss(out, gt, None, 192, LossConfig(initial=0, joint=0, occluded=1.0))["total"].item() == \
        pytest.approx(0.5)  # without a mask, no extra weight


@pytest.mark.parametrize("stage", [{"fine_width": 8}, {"rematch_width": 8}], ids=["fine", "rematch"])
def test_stage_exports_with_parity_and_the_engine_feeds_the_right_view(tmp_path, stage):
    """The fine stage and the re-match stage (models/rematch.py) export within the parity tolerance, the refine graph
    takes the right view, and the engine feeds it."""
    from dsm_infer.config import EngineConfig
    from dsm_infer.engine import StereoEngine
    from export.export import export_random_init

    report = export_random_init("dsm-test", tmp_path, parity_sizes=((64, 128), (96, 160)), measure_memory=False,
                                **stage)
    assert report.ok, report.max_abs
    names = [i.name for i in onnx.load(str(tmp_path / C.REFINE.filename)).graph.input]
    assert names == [C.LEFT, C.DISPARITY, C.MATCHABILITY, C.RIGHT]
    rng = np.random.default_rng(0)
    base = rng.integers(0, 256, (96, 200, 3), dtype=np.uint8)
    res = StereoEngine(EngineConfig(model_dir=tmp_path, provider="cpu", scale="1")).predict(base[:, 8:], base[:, :-8])
    assert res.disparity.shape == (96, 192) and np.isfinite(res.disparity).all()


def test_the_ranking_loss_rewards_low_matchability_exactly_where_pixels_are_unmatchable():
    gt = torch.full((1, 1, 8, 8), 10.0)
    refined = gt.clone()
    refined[..., :2] += 5.0  # two columns off by 5 px: unmatchable at the 2 px threshold
    noc = torch.ones(1, 1, 8, 8, dtype=torch.bool)
    noc[..., 7] = False  # a left-only column, right where its disparity is: unmatchable all the same
    unmatchable = torch.zeros(1, 1, 8, 8, dtype=torch.bool)
    unmatchable[..., :2] = unmatchable[..., 7] = True

    def loss(m, rank=1.0, **kw):
        out = DSMOutput(initial=refined, log_scale=torch.zeros_like(gt), refined=refined, matchability=m)
        return dsm_loss(out, gt, None, 192, LossConfig(initial=0, joint=0, refined=0, rank=rank, **kw), noc=noc)

    right = torch.where(unmatchable, -3.0, -0.5)  # low matchability on the unmatchable pixels
    wrong = torch.where(unmatchable, -0.5, -3.0)
    flat = torch.full_like(gt, -1.0)
    assert loss(flat)["rank"].item() == pytest.approx(math.log(2))
    assert loss(right)["rank"].item() < 0.01 and loss(wrong)["rank"].item() > 4.0
    assert loss(right + 7.0)["rank"].item() == pytest.approx(loss(right)["rank"].item())  # only the order counts
    assert loss(wrong, rank=0.0)["total"].item() == 0.0 and loss(wrong, rank=0.0)["rank"].item() == 0.0
    m = flat.clone().requires_grad_()
    loss(m)["total"].backward()
    assert (m.grad[unmatchable] > 0).all() and (m.grad[~unmatchable] < 0).all()  # lowers M_u, raises M_g
