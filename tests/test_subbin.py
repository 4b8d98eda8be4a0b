"""The sub-bin (pixel-locking) correction: its interpolation, its fit, its place in the network and its fit tool."""

from __future__ import annotations

import json

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from models.checkpoint import load_model, read_checkpoint, save_checkpoint  # noqa: E402
from models.config import DSMConfig  # noqa: E402
from models.init import randomize  # noqa: E402
from models.registry import build_model, get_config  # noqa: E402
from models.subbin import NODE_OFFSET, PERIOD, correct, fit_table, phase_of  # noqa: E402

pytestmark = pytest.mark.torch


def _locked(true: np.ndarray) -> np.ndarray:
    """A known locking: offsets from the nearest node shrink as o |o| / 2 (±2 px stays ±2 px)."""
    node = np.round((true - NODE_OFFSET) / PERIOD) * PERIOD + NODE_OFFSET
    o = true - node
    return node + o * np.abs(o) / 2


def test_correct_interpolates_the_table_periodically_at_bin_centres():
    table = (0.4, -0.2, 0.1, -0.3, 0.0, 0.25, -0.1, 0.05)
    centres = NODE_OFFSET + (np.arange(8) + 0.5) * PERIOD / 8
    for shift in (0.0, 4.0, 40.0):  # every period alike
        d = torch.tensor(centres + shift, dtype=torch.float64)
        torch.testing.assert_close(correct(d, table) - d, torch.tensor(table, dtype=torch.float64))
    # between the last centre and the next period's first: the mean of the two values
    wrap = torch.tensor([NODE_OFFSET + PERIOD + 0.0], dtype=torch.float64)  # phase 0 = halfway 7.5/8 .. 8.5/8
    torch.testing.assert_close(correct(wrap, table) - wrap, torch.tensor([(table[-1] + table[0]) / 2],
                                                                          dtype=torch.float64))
    d = torch.linspace(0, 191, 1000)
    assert torch.equal(correct(d, (0.0,) * 8), d)
    assert float(phase_of(torch.tensor(NODE_OFFSET + 8.0))) == 0.0
    edges = torch.tensor([0.0, 0.05, 190.9, 191.0])  # the candidates' range holds
    out = correct(edges, (-0.5, 0.5) * 4, limit=191.0)
    assert float(out.min()) >= 0.0 and float(out.max()) <= 191.0


def test_fit_undoes_a_known_locking_out_of_sample_and_never_folds():
    rng = np.random.default_rng(0)
    true = rng.uniform(8, 120, 200_000)
    pred = _locked(true) + rng.normal(0, 0.05, true.size)
    table = fit_table(pred, true, bins=32)
    test_true = rng.uniform(8, 120, 50_000)
    test_pred = _locked(test_true)
    before = np.abs(test_pred - test_true).mean()
    after = np.abs(correct(torch.from_numpy(test_pred), table).numpy() - test_true).mean()
    assert after < 0.25 * before, (before, after)
    ramp = torch.linspace(10, 30, 20_001, dtype=torch.float64)  # a slanted surface stays ordered
    assert bool((torch.diff(correct(ramp, table)) >= -1e-12).all())
    # a folding median (one bin far above its neighbours) is pooled away
    spike = (phase_of(pred) >= 2.0) & (phase_of(pred) < 2.125)
    ramp_c = correct(ramp, fit_table(pred, np.where(spike, true + 1.5, true), bins=32))
    assert bool((torch.diff(ramp_c) >= -1e-12).all())
    with pytest.raises(ValueError, match="no pixels"):
        fit_table(np.full(100, 1.5), np.full(100, 1.5), bins=32)


def test_subbin_table_round_trips_through_json_and_is_validated():
    cfg = get_config("dsm-test", subbin_table=(0.1, -0.2, 0.3, 0.0))
    assert DSMConfig.from_dict(json.loads(json.dumps(cfg.to_dict()))) == cfg
    for bad in ((0.1, 0.2, 0.3), (0.0, float("nan"), 0.0, 0.0), (0.0, 4.5, 0.0, 0.0)):
        with pytest.raises(ValueError, match="subbin_table"):
            get_config("dsm-test", subbin_table=bad)


@pytest.mark.parametrize("variant", ["dsm-test", "dsm-fast"])  # full-resolution and 1/4 disparity
def test_table_moves_only_the_disparity_and_loads_without_weight_changes(tmp_path, variant):
    net = randomize(build_model(variant), seed=3).eval()
    save_checkpoint(tmp_path / "m.pt", net)
    flat = load_model(tmp_path / "m.pt", subbin_table=(0.5,) * 8)
    table = (0.3, -0.2, 0.1, 0.4, -0.1, 0.0, 0.2, -0.3)
    varied = load_model(tmp_path / "m.pt", subbin_table=table)
    left = torch.rand(1, 3, 64, 128) * 255
    right = torch.roll(left, -5, dims=-1)
    with torch.no_grad():
        score = net.score(left, right)
        d0, m0, s0 = net.matchability(score)
        d1, m1, s1 = flat.matchability(score)
        d2, _, _ = varied.matchability(score)
        raw, _ = net.soft_argmin(score)
    torch.testing.assert_close(d1, d0 + 0.5)  # a constant table is a shift, through any upsampling
    assert torch.equal(m1, m0) and torch.equal(s1, s0)
    if variant == "dsm-test":  # made at full resolution: exactly the correction of the raw disparity
        torch.testing.assert_close(d2, correct(raw, table))


def test_ground_truth_is_read_at_the_coarse_sample_centres():
    from models.subbin_fit import ground_truth_at

    gt = np.tile(np.arange(16, dtype=np.float64), (8, 1))  # d = column index
    valid = np.ones_like(gt, dtype=bool)
    valid[0, 5] = False
    centre, spread = ground_truth_at(gt, valid, 4)
    # cell j covers columns 4j .. 4j+3; align_corners=False puts its sample at 4j + 1.5
    np.testing.assert_allclose(centre, np.tile(4 * np.arange(4) + 1.5, (2, 1)))
    assert spread[0, 1] == np.inf and spread[1, 1] == 3.0


def test_fit_tool_reads_calibration_pairs_and_fails_in_one_line(tmp_path, capsys):
    from models import subbin_fit

    class Ramp:  # a stand-in network: a horizontal disparity ramp covers every phase bin
        cfg = get_config("dsm-fast")

        def score(self, left, right):
            return left

        def soft_argmin(self, score):
            h, w = score.shape[-2] // 4, score.shape[-1] // 4
            return torch.linspace(2, 60, w).expand(1, 1, h, w), torch.zeros(1, 1, h, w)

    cfg = subbin_fit.FitConfig(pairs=2, photo_fraction=0.0, crop=(64, 128), bins=4, max_error=1e3, flat=1e3)
    table, record = subbin_fit.fit_model(Ramp(), cfg)
    assert len(table) == 4 and record["pairs"] == {"procedural": 2} and record["pixels"] == 2 * 16 * 32
    assert record["seed_offset"] == subbin_fit.CALIBRATION_SEED_OFFSET
    assert subbin_fit.main([str(tmp_path / "missing.pt"), str(tmp_path / "out.pt")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error:") and not (tmp_path / "out.pt").exists()


def test_fitted_checkpoint_carries_the_table_and_the_weights(tmp_path, monkeypatch):
    from models import subbin_fit

    net = randomize(build_model("dsm-test"), seed=2).eval()
    save_checkpoint(tmp_path / "m.pt", net, step=7)
    monkeypatch.setattr(subbin_fit, "fit_model", lambda model, cfg, cache=None: ((0.1, 0.2, 0.3, 0.4), {"pairs": 0}))
    obj = subbin_fit.fitted_checkpoint(tmp_path / "m.pt", softargmin_window=3)
    assert obj["step"] == 7 and "optimizer" not in obj
    path = tmp_path / "fit.pt"
    torch.save(obj, path)
    fitted = load_model(path)
    assert fitted.cfg.subbin_table == (0.1, 0.2, 0.3, 0.4) and fitted.cfg.softargmin_window == 3
    for k, v in net.state_dict().items():
        assert torch.equal(fitted.state_dict()[k], v)
    assert read_checkpoint(path)["subbin_fit"] == {"pairs": 0}
