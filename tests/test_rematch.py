"""The re-match stage (models/rematch.py): its ZNCC cost, and that it learns to give a shifted pair's shift back
(its identity start and its export are tested with the fine stage's, tests/test_fine.py)."""

from __future__ import annotations

import numpy as np
import pytest

torch = pytest.importorskip("torch")

import torch.nn.functional as F  # noqa: E402

from models.fine import sample_along_x  # noqa: E402
from models.registry import build_model  # noqa: E402
from models.rematch import RematchStage, box_mean, zncc_scores  # noqa: E402

pytestmark = pytest.mark.torch


def _textured(h: int, w: int, rng: np.random.Generator, channels: int = 3) -> torch.Tensor:
    t = torch.from_numpy(rng.random((channels, h // 3, w // 3)).astype(np.float32))[None]
    return F.interpolate(t, size=(h, w), mode="bicubic", align_corners=False).clamp(0, 1) * 255


def _shifted(rng: np.random.Generator, s: float, h: int = 48, w: int = 128, channels: int = 3):
    """(left, right) with right(x) = left(x + s): disparity s everywhere."""
    wide = _textured(h, w + 32, rng, channels)
    return wide[..., :w], sample_along_x(wide, torch.full((1, 1, h, w + 32), -s))[..., :w]


def test_box_mean_is_the_window_mean_inside_and_bad_settings_refused():
    x = torch.arange(64, dtype=torch.float32).view(1, 1, 8, 8)
    np.testing.assert_allclose(box_mean(x, 3)[0, 0, 4, 4].item(), x[0, 0, 3:6, 3:6].mean().item(), rtol=1e-6)
    np.testing.assert_allclose(box_mean(x, 3)[0, 0, 0, 0].item(), x[0, 0, :2, :2].mean().item(), rtol=1e-6)
    with pytest.raises(ValueError, match="odd window"):
        RematchStage(8, window=6)
    with pytest.raises(ValueError, match="rematch"):
        build_model("dsm-test", rematch_width=8, rematch_window=4)


def test_zncc_peaks_at_the_offset_that_reaches_the_true_disparity_and_ignores_gain():
    """A pair shifted by 9.5 px seen through a disparity of 8: the score is ~1 at offset +1.5 and lower elsewhere,
    and an affine change of the right view's brightness does not change it."""
    rng = np.random.default_rng(0)
    left, right = _shifted(rng, 9.5, channels=1)
    offs = tuple(o / 2 for o in range(-6, 7))
    d = torch.full((1, 1, 48, 128), 8.0)
    s = zncc_scores(left, right, d, offs, 7)[0, :, 8:-8, 16:-8]
    best = s.mean(dim=(1, 2))
    assert offs[int(best.argmax())] == 1.5 and best.max() > 0.97 and best[offs.index(-1.5)] < 0.8
    s2 = zncc_scores(left, 0.6 * right + 40, d, offs, 7)[0, :, 8:-8, 16:-8]
    np.testing.assert_allclose(s2.numpy(), s.numpy(), atol=1e-3)


def test_zncc_equals_a_per_offset_reference():
    """The batched form (one box filter per K-channel map) is the plain per-offset formula, borders included."""
    rng = np.random.default_rng(2)
    left, right = _shifted(rng, 6.3, h=24, w=64, channels=1)
    d = torch.from_numpy(rng.uniform(0, 12, (1, 1, 24, 64)).astype(np.float32))
    offs = (-1.0, -0.5, 0.0, 0.5, 1.0)
    ref = []
    for o in offs:
        r = sample_along_x(right, d + o)
        ml, mr = box_mean(left, 5), box_mean(r, 5)
        vl = (box_mean(left * left, 5) - ml * ml).clamp(min=1e-4)
        vr = (box_mean(r * r, 5) - mr * mr).clamp(min=1e-4)
        ref.append((box_mean(left * r, 5) - ml * mr) / torch.sqrt(vl * vr))
    np.testing.assert_allclose(zncc_scores(left, right, d, offs, 5).numpy(), torch.cat(ref, dim=1).numpy(),
                               rtol=1e-4, atol=1e-4)


def test_trained_stage_gives_a_shifted_pair_its_shift_back():
    """Shifted pairs with a disparity off by up to +-2.5 px: after a short training the stage returns the shift far
    more closely than its input, on pairs it has not seen; untrained it is the identity."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)  # small tensors: one thread is as fast, and immune to a busy machine's other load
    try:
        torch.manual_seed(0)
        rng = np.random.default_rng(1)
        stage = RematchStage(8)
        opt = torch.optim.Adam(stage.parameters(), lr=1e-2)

        def batch(n: int):
            items = []
            for _ in range(n):
                s = float(rng.uniform(4, 20))
                left, right = _shifted(rng, s)
                items.append((left, right, torch.full((1, 1, 48, 128), s),
                              torch.full((1, 1, 48, 128), s + float(rng.uniform(-2.5, 2.5)))))
            return [torch.cat(t) for t in zip(*items)]

        left, right, gt, d0 = batch(2)
        with torch.no_grad():
            assert torch.equal(stage(left, right, d0, torch.zeros_like(d0)), d0)
        for _ in range(150):
            left, right, gt, d0 = batch(2)
            loss = (stage(left, right, d0, torch.zeros_like(d0)) - gt)[..., 8:-8].abs().mean()
            opt.zero_grad()
            loss.backward()
            opt.step()
        left, right, gt, d0 = batch(4)
        with torch.no_grad():
            out = stage(left, right, d0, torch.zeros_like(d0))
        before = (d0 - gt)[..., 8:-8].abs().mean().item()
        after = (out - gt)[..., 8:-8].abs().mean().item()
        assert after < 0.2 * before, (before, after)
    finally:
        torch.set_num_threads(threads)

