"""models.hold_mean: the held matchability equals the matchability, and a loss on it cannot move the disparity."""

from __future__ import annotations

import pytest

torch = pytest.importorskip("torch")

from models.hold_mean import hold_means, mean_directions  # noqa: E402
from models.registry import build_model  # noqa: E402
from models.train_config import TrainConfig, TrainConfigError  # noqa: E402
from models.volume_ops import softargmin_and_matchability, upsample_disparity_axis  # noqa: E402


def _means_and_entropy(score, windows):
    full = upsample_disparity_axis(score)
    means = [softargmin_and_matchability(full, k)[0] for k in windows]
    return means, softargmin_and_matchability(full, 0)[1]


def _directional(f, score, v):
    """d f(score + t v) / dt at t = 0."""
    return torch.autograd.functional.jvp(f, score, v)[1]


@pytest.mark.parametrize("windows", [(0,), (12,), (0, 12)])
def test_the_held_gradient_moves_no_mean_to_first_order_and_the_plain_one_does(windows):
    g = torch.Generator().manual_seed(0)
    score = (torch.randn(1, 12, 3, 5, generator=g) * 2).requires_grad_(True)
    target = torch.randn(1, 1, 3, 5, generator=g)

    def ranking_like(s):  # any loss of the matchability alone
        return (_means_and_entropy(s, windows)[1] * target).sum()

    plain = torch.autograd.grad(ranking_like(score), score)[0]
    held = torch.autograd.grad(ranking_like(hold_means(score, windows)), score)[0]
    assert torch.equal(hold_means(score, windows), score)  # the identity forward
    for i, k in enumerate(windows):
        def mean_k(s, i=i):
            return _means_and_entropy(s, windows)[0][i]
        assert _directional(mean_k, score.detach(), plain).abs().max() > 1e-2  # the plain gradient moves it
        assert _directional(mean_k, score.detach(), held).abs().max() < 1e-5 * (1 + plain.abs().max())
    # the entropy is still reached: the held gradient still lowers the loss
    assert (held * plain).sum() > 0.1 * (plain * plain).sum()


def test_mean_directions_are_orthonormal_per_pixel():
    score = torch.randn(2, 12, 4, 4, generator=torch.Generator().manual_seed(1)) * 3
    q = mean_directions(score, (0, 12))
    gram = torch.einsum("ibchw,jbchw->ijbhw", q, q)
    nonzero = gram[1, 1] > 0.5
    assert torch.allclose(gram[0, 0], torch.ones_like(gram[0, 0]), atol=1e-5)
    assert gram[0, 1].abs().max() < 1e-5
    assert torch.allclose(gram[1, 1][nonzero], torch.ones_like(gram[1, 1][nonzero]), atol=1e-5)


def test_the_network_gives_the_held_matchability_equal_to_its_matchability():
    torch.manual_seed(0)
    net = build_model("dsm-fast", upsample="convex", rematch_width=4).eval()
    left = torch.rand(1, 3, 64, 128) * 255
    right = torch.roll(left, -3, dims=3)
    with torch.no_grad():
        out = net(left, right, hold_windows=(0, 12))
        plain = net(left, right)
    assert plain.held_matchability is None
    assert torch.allclose(out.held_matchability, out.matchability, atol=1e-6)
    assert torch.equal(out.refined, plain.refined)


def test_hold_windows_need_the_ranking_term():
    with pytest.raises(TrainConfigError, match="loss_rank"):
        TrainConfig(loss_rank_hold_windows=(0,))
    with pytest.raises(TrainConfigError, match=">= 0"):
        TrainConfig(loss_rank=1.0, loss_rank_hold_windows=(-1,))
    assert TrainConfig(loss_rank=1.0, loss_rank_hold_windows=(0, 12)).loss_rank_hold_windows == (0, 12)
