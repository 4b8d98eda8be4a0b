"""The DSM network, its variants, losses and the official checkpoint mapping."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

torch = pytest.importorskip("torch")

from click.testing import CliRunner  # noqa: E402

from cli import main  # noqa: E402
from models.checkpoint import load_model  # noqa: E402
from models.config import LossConfig  # noqa: E402
from models.cost_volume import absdiff_volume, concat_volume  # noqa: E402
from models.init import randomize  # noqa: E402
from models.losses import dsm_loss, laplacian_nll  # noqa: E402
from models.net import DSMOutput  # noqa: E402
from models.official import CheckpointError, load_official_state_dict, official_key_map  # noqa: E402
from models.refine import NEIGHBOURS, propagate  # noqa: E402
from models.registry import build_model, get_config  # noqa: E402
from models.volume_ops import softargmin_and_matchability  # noqa: E402

pytestmark = pytest.mark.torch
DOC_TABLE = Path(__file__).parent / "data" / "official_unet_keys.tsv"


def documented_keys() -> list[tuple[str, tuple[int, ...]]]:
    rows = []
    for line in DOC_TABLE.read_text().splitlines():
        if line.startswith("#"):
            continue
        key, shape, _ = line.split("\t")
        rows.append((key, tuple(int(v) for v in shape.strip("()").split(",") if v)))
    return rows


@pytest.mark.parametrize("name,params,keys", [("dsm", 6_850_488, 744), ("dsm-light", 4_220_776, 648)])
def test_official_variant_sizes(name, params, keys):
    m = build_model(name)
    assert sum(p.numel() for p in m.parameters()) == params
    assert len(m.state_dict()) == keys


def test_key_map_is_the_documented_table_in_order():
    m = build_model("dsm")
    mapping = official_key_map(m)
    doc = documented_keys()
    assert list(mapping.values()) == [k for k, _ in doc]
    sd = m.state_dict()
    shapes = dict(doc)
    for ours, theirs in mapping.items():
        assert tuple(sd[ours].shape) == shapes[theirs], theirs


def _synthetic_official(seed: int = 0) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    sd = {}
    for key, shape in documented_keys():
        if key.endswith("num_batches_tracked"):
            sd[key] = torch.tensor(7, dtype=torch.int64)
        elif key.endswith("running_var"):
            sd[key] = 0.5 + torch.rand(shape, generator=g)
        else:
            sd[key] = 0.1 * torch.randn(shape, generator=g)
    return sd


def test_convert_official_equals_direct_load(tmp_path):
    official = _synthetic_official()
    ckpt = tmp_path / "35040.tar"
    torch.save({"global_step": 35040, "state_dict": official}, ckpt)
    (tmp_path / "record").write_text("[35040]")
    out = tmp_path / "converted.pt"
    res = CliRunner().invoke(main, ["convert-official", str(tmp_path), "-o", str(out)])
    assert res.exit_code == 0, res.output
    converted = load_model(out)
    # Same random weights loaded directly under our names, by position in the documented order.
    direct = build_model("dsm").eval()
    ours = list(direct.state_dict())
    direct.load_state_dict({k: official[v] for k, v in zip(ours, official_key_map(direct).values())})
    left, right = torch.rand(1, 3, 64, 256) * 255, torch.rand(1, 3, 64, 256) * 255
    with torch.no_grad():
        a, b = converted(left, right), direct(left, right)
    for field in ("initial", "log_scale", "refined", "matchability"):
        assert torch.equal(getattr(a, field), getattr(b, field)), field


def test_convert_official_names_first_mismatch(tmp_path):
    official = _synthetic_official()
    key = "module.reg_net.unet.enc_blocks.3d8_1.0.conv1.weight"
    official[key] = torch.zeros(1, 2, 3)
    m = build_model("dsm")
    with pytest.raises(CheckpointError, match="3d8_1.0.conv1.weight"):
        load_official_state_dict(m, official)
    del official[key]
    with pytest.raises(CheckpointError, match="lacks 'module.reg_net.unet.enc_blocks.3d8_1.0.conv1"):
        load_official_state_dict(m, official)
    bad = tmp_path / "bad.tar"
    bad.write_bytes(b"not a checkpoint")
    res = CliRunner().invoke(main, ["convert-official", str(bad), "-o", str(tmp_path / "x.pt")])
    assert res.exit_code != 0 and "not a readable PyTorch checkpoint" in res.output
    assert "Traceback" not in res.output and not (tmp_path / "x.pt").exists()


def test_cost_volumes_shift_and_zero_fill():
    left, right = torch.randn(1, 3, 2, 10), torch.randn(1, 3, 2, 10)
    cv, ad = concat_volume(left, right, 12), absdiff_volume(left, right, 12)  # more shifts than columns
    assert cv.shape == (1, 6, 12, 2, 10) and ad.shape == (1, 3, 12, 2, 10)
    assert torch.equal(cv[:, 3:, 4, :, 6], right[..., 2]) and torch.equal(cv[:, :3, 4, :, 6], left[..., 6])
    assert torch.allclose(ad[:, :, 4, :, 6], (right[..., 2] - left[..., 6]).abs())
    assert (cv[:, :, 4, :, :4] == 0).all() and (ad[:, :, 11] == 0).all()


def test_softargmin_and_matchability():
    score = torch.full((1, 64, 1, 1), -1e4)
    score[0, 17] = 0.0
    d, m = softargmin_and_matchability(score)
    assert d.item() == pytest.approx(17.0, abs=1e-4) and m.item() == pytest.approx(0.0, abs=1e-4)
    d, m = softargmin_and_matchability(torch.zeros(1, 64, 1, 1))
    assert d.item() == pytest.approx(31.5) and m.item() == pytest.approx(-math.log(64), rel=1e-5)


def test_cspn_identity_and_neighbour_order():
    d = torch.arange(20.0).view(1, 1, 4, 5)
    ident = torch.zeros(1, 9, 4, 5)
    ident[:, 0] = 1
    assert torch.equal(propagate(ident, d, 24), d)
    for k, (dy, dx) in enumerate(NEIGHBOURS, start=1):
        kern = torch.zeros(1, 9, 4, 5)
        kern[:, k] = 1
        out = propagate(kern, d, 1)
        assert out[0, 0, 2, 2] == d[0, 0, 2 - dy, 2 - dx], (k, dy, dx)
    up = torch.zeros(1, 9, 4, 5)
    up[:, 2] = 1  # channel 2 reads (y - 1, x): row 0 reads outside the image, which is zero
    assert (propagate(up, d, 1)[0, 0, 0] == 0).all()


def test_cspn_training_and_export_paths_agree():
    from models.refine import _propagate_slices, _propagate_unfold

    g = torch.Generator().manual_seed(0)
    k = torch.randn(2, 9, 7, 11, generator=g)
    k = k / k.abs().sum(dim=1, keepdim=True)
    d = 40 * torch.rand(2, 1, 7, 11, generator=g)
    assert torch.allclose(_propagate_unfold(k, d, 6), _propagate_slices(k, d, 6), atol=1e-4)


def test_laplacian_nll_minimum_at_log_error():
    e = torch.tensor(2.5)
    s = torch.linspace(-2, 3, 501)
    assert s[laplacian_nll(e, s).argmin()].item() == pytest.approx(math.log(2.5), abs=0.01)
    assert laplacian_nll(torch.tensor(0.0), torch.tensor(0.0)).item() == 0.0


def test_loss_mask_and_switches():
    gt = torch.tensor([[[[0.0, 10.0, 70.0, 20.0]]]])  # 0 invalid, 70 >= D=64 masked out
    out = DSMOutput(initial=torch.tensor([[[[5.0, 12.0, 0.0, 20.0]]]]), log_scale=torch.zeros(1, 1, 1, 4),
                    refined=torch.tensor([[[[9.0, 11.0, 0.0, 21.0]]]]), matchability=torch.zeros(1, 1, 1, 4))
    t = dsm_loss(out, gt, None, 64)
    assert t["initial"].item() == pytest.approx(1.0)  # (2 + 0) / 2
    assert t["refined"].item() == pytest.approx(1.0)  # (1 + 1) / 2
    assert t["joint"].item() == pytest.approx(1.0)    # s = 0: mean |e|
    assert t["total"].item() == pytest.approx(3.0)
    t = dsm_loss(out, gt, None, 64, LossConfig(initial=0.0, joint=0.0))
    assert t["total"].item() == pytest.approx(1.0)
    valid = torch.tensor([[[[True, False, True, True]]]])
    assert dsm_loss(out, gt, valid, 64)["refined"].item() == pytest.approx(1.0)


def test_ablation_switches():
    torch.manual_seed(0)
    left, right = torch.rand(1, 3, 64, 128) * 255, torch.rand(1, 3, 64, 128) * 255
    no_ref = randomize(build_model("dsm-test", refine=False)).eval()
    with torch.no_grad():
        o = no_ref(left, right)
    assert torch.equal(o.refined, o.initial)
    no_m = build_model("dsm-test", refine_matchability=False)
    assert no_m.refinement.kernel.stem.conv.in_channels == 4
    assert get_config("dsm-test").refine_matchability


def test_refinement_starts_as_identity():
    m = build_model("dsm-test").eval()  # the authors' init zeroes the CSPN kernel head
    with torch.no_grad():
        o = m(torch.rand(1, 3, 64, 128) * 255, torch.rand(1, 3, 64, 128) * 255)
    assert torch.allclose(o.refined, o.initial.clamp(0, 256))


@pytest.mark.parametrize("width", [40, 7])  # 7 < 12 shifts: every row of the far shifts reads left itself
def test_absdiff_export_form_equals_training_form(width):
    from models.cost_volume import _absdiff_slices

    g = torch.Generator().manual_seed(0)
    left, right = torch.randn(2, 3, 5, width, generator=g), torch.randn(2, 3, 5, width, generator=g)
    assert torch.equal(_absdiff_slices(left, right, 12), absdiff_volume(left, right, 12))


def test_disparity_axis_upsampling_is_linear_interpolation():
    import torch.nn.functional as F

    from models.volume_ops import disparity_upsampling_matrix, upsample_disparity_axis

    score = torch.randn(2, 12, 3, 5, generator=torch.Generator().manual_seed(1))
    ref = F.interpolate(score.unsqueeze(1), scale_factor=(4.0, 1.0, 1.0), mode="trilinear",
                        align_corners=False).squeeze(1)
    assert torch.allclose(upsample_disparity_axis(score), ref, atol=1e-6)
    u = disparity_upsampling_matrix(12)
    assert u.shape == (48, 12) and torch.allclose(u.sum(dim=1), torch.ones(48))
    # output j samples level (j + 0.5) / 4 - 0.5, clamped at the ends
    assert u[0, 0] == u[1, 0] == 1 and u[5, 1] == pytest.approx(0.875) and u[5, 0] == pytest.approx(0.125)


def test_volume_upsampling_is_trilinear_interpolation():
    """The separable form (disparity axis, then height and width) is F.interpolate's trilinear x4, borders too."""
    import torch.nn.functional as F

    from models.volume_ops import upsample_score

    score = torch.randn(2, 12, 3, 5, generator=torch.Generator().manual_seed(2))
    ref = F.interpolate(score.unsqueeze(1), scale_factor=4.0, mode="trilinear", align_corners=False).squeeze(1)
    assert upsample_score(score).shape == (2, 48, 12, 20)
    assert torch.allclose(upsample_score(score), ref, atol=1e-5)


def test_shuffle_up3d_places_each_child():
    from models.regularizer import shuffle_up3d

    x = torch.zeros(1, 8, 2, 3, 4)
    x[0, 4 * 1 + 2 * 0 + 1, 1, 2, 3] = 7.0  # child (1, 0, 1) of coarse voxel (1, 2, 3)
    y = shuffle_up3d(x)
    assert y.shape == (1, 4, 6, 8)
    assert y[0, 3, 4, 7] == 7.0 and y.abs().sum() == 7.0


def test_stride_two_regularizer_variant():
    from models.config import DSMConfig, UNetConfig

    cfg = get_config("dsm-fast")
    assert cfg.reg_stride == 2
    net = randomize(build_model("dsm-fast")).eval()
    with torch.no_grad():
        score = net.score(torch.rand(1, 3, 64, 96) * 255, torch.rand(1, 3, 64, 96) * 255)
    assert score.shape == (1, 48, 16, 24) and torch.isfinite(score).all()
    with pytest.raises(ValueError, match="reg_stride"):
        DSMConfig(reg_stride=3)
    with pytest.raises(ValueError, match="below 1/32"):  # stride 2 + three more halvings = 1/64
        get_config("dsm-test", reg_stride=2)
    assert get_config("dsm-test", reg_stride=2,
                      reg_unet=UNetConfig(1, 1, (), (4, 8, 8), 4, "3d")).reg_stride == 2


def test_trilinear_regularizer_has_no_grid_and_warm_starts_from_shuffle(tmp_path):
    """A volume that is the same at every pixel gets a score with an 8-px (period-2) grid from the shuffle
    head, whose children have their own filters, and (away from the borders) none from the trilinear head.
    A shuffle checkpoint warm-starts the trilinear net: its coarse score is the mean child score, upsampled."""
    import torch.nn.functional as F

    from models.checkpoint import load_weights, save_checkpoint

    shuffle = randomize(build_model("dsm-fast"), seed=3).eval()
    save_checkpoint(tmp_path / "shuffle.pt", shuffle)
    tri = build_model("dsm-fast", reg_upsample="trilinear").eval()
    loaded, left = load_weights(tri, tmp_path / "shuffle.pt", partial=True)
    assert left == 0 and loaded == len(tri.state_dict())
    rs, rt = shuffle.regularizer, tri.regularizer
    torch.testing.assert_close(rt.head.weight, rs.head.weight.mean(dim=0, keepdim=True))

    volume = torch.randn(1, shuffle.cfg.volume_channels, 48, 1, 1).expand(-1, -1, -1, 48, 48).contiguous()
    with torch.no_grad():
        s_shuffle, s_tri = rs(volume), rt(volume)
        features = rs.unet(rs.stem(volume))
        children_mean = rs.head(features).mean(dim=1, keepdim=True)
        fine = rs.fine(volume)
    inner = (0, slice(None), slice(16, 32), slice(16, 32))  # outside the UNet's zero-padding reach
    grid = s_shuffle[inner].std(dim=(-1, -2)).mean()
    assert grid > 0.05 and s_tri[inner].std(dim=(-1, -2)).mean() < 0.05 * grid
    up = F.interpolate(children_mean, scale_factor=2.0, mode="trilinear", align_corners=False)[:, 0]
    torch.testing.assert_close(s_tri, up + fine, atol=1e-4, rtol=1e-4)
    with pytest.raises(ValueError, match="reg_upsample"):
        get_config("dsm-fast", reg_upsample="nearest")


def test_smooth_regularizer_removes_only_the_grid_and_loads_shuffle_weights(tmp_path):
    """'smooth' is the shuffle net with the [1, 2, 1] low-pass in space on its coarse score: a shuffle
    checkpoint loads into it strictly, the score is exactly the low-passed shuffle score plus the fine cost,
    the 8-px grid of a uniform volume is gone, and a smooth signal passes (nearly) unchanged."""
    from models.checkpoint import load_model, save_checkpoint
    from models.regularizer import lowpass_hw, shuffle_up3d

    shuffle = randomize(build_model("dsm-fast"), seed=3).eval()
    save_checkpoint(tmp_path / "shuffle.pt", shuffle)
    smooth = load_model(tmp_path / "shuffle.pt", reg_upsample="smooth")
    rs, rm = shuffle.regularizer, smooth.regularizer
    volume = torch.randn(1, shuffle.cfg.volume_channels, 48, 1, 1).expand(-1, -1, -1, 48, 48).contiguous()
    with torch.no_grad():
        s_shuffle, s_smooth = rs(volume), rm(volume)
        coarse = shuffle_up3d(rs.head(rs.unet(rs.stem(volume))))
        fine = rs.fine(volume)
    torch.testing.assert_close(s_smooth, lowpass_hw(coarse) + fine, atol=1e-5, rtol=1e-5)
    inner = (0, slice(None), slice(16, 32), slice(16, 32))  # outside the UNet's zero-padding reach
    grid = s_shuffle[inner].std(dim=(-1, -2)).mean()
    assert grid > 0.05 and s_smooth[inner].std(dim=(-1, -2)).mean() < 0.05 * grid

    checker = torch.tensor([[1.0, -1.0], [-1.0, 1.0]]).repeat(8, 8)[None, None]  # the period-2 pattern
    assert lowpass_hw(checker)[..., 1:-1, 1:-1].abs().max() < 1e-6
    y, x = torch.meshgrid(torch.arange(16.0), torch.arange(16.0), indexing="ij")
    ramp = (0.3 * y - 0.2 * x)[None, None]  # linear: the filter keeps it exactly away from the borders
    torch.testing.assert_close(lowpass_hw(ramp)[..., 1:-1, 1:-1], ramp[..., 1:-1, 1:-1])


def test_matchability_lowpass_changes_only_matchability_and_removes_its_grid(tmp_path):
    """The low-pass acts on the 1/4 matchability map alone: the initial disparity is bit-identical, the
    matchability is the upsampled low-passed map, the shuffle head's 8-px grid leaves it, and the switch is
    weight-free (a checkpoint loads with it); a full-resolution matchability ('volume') refuses it."""
    from dsm_eval.artefacts import grid_amplitude
    from models.checkpoint import CheckpointError, load_model, save_checkpoint
    from models.volume_ops import lowpass_hw, softargmin_and_matchability, upsample_disparity_axis, upsample_map

    net = randomize(build_model("dsm-fast"), seed=5).eval()
    save_checkpoint(tmp_path / "fast.pt", net)
    low = load_model(tmp_path / "fast.pt", matchability_lowpass=True)
    left = torch.rand(1, 3, 128, 256) * 255
    right = torch.roll(left, -6, dims=-1)
    with torch.no_grad():
        score = net.score(left, right)
        (d0, m0, _), (d1, m1, _) = net.matchability(score), low.matchability(score)
        _, m4 = softargmin_and_matchability(upsample_disparity_axis(score))
    assert torch.equal(d0, d1)
    torch.testing.assert_close(m1, upsample_map(lowpass_hw(m4)))
    g0, g1 = grid_amplitude(m0[0, 0].numpy()), grid_amplitude(m1[0, 0].numpy())
    assert g1 < 0.5 * g0, (g0, g1)
    with pytest.raises(ValueError, match="matchability_lowpass"):
        get_config("dsm-test", matchability_lowpass=True)  # 'volume' upsampling
    save_checkpoint(tmp_path / "test.pt", build_model("dsm-test"))
    with pytest.raises(CheckpointError, match="matchability_lowpass"):
        load_model(tmp_path / "test.pt", matchability_lowpass=True)


def test_convex_upsampling_starts_as_bilinear_and_stays_convex():
    """At initialisation the learned x4 is bilinear mixed with 2 % of the 3x3 average (a warm start from
    'maps' changes little); with any weights every output lies within its 3x3 coarse neighbourhood."""
    import torch.nn.functional as F

    from models.upsample import UNIFORM_SHARE, ConvexUpsampler

    up = ConvexUpsampler(levels=16, width=8).eval()
    x = torch.randn(1, 2, 10, 12)
    with torch.no_grad():
        y = up(x, up.mask(torch.randn(1, 3, 40, 48), torch.randn(1, 16, 10, 12)))
        box = F.avg_pool2d(F.pad(x, (1, 1, 1, 1), mode="replicate"), 3, stride=1)
        expected = ((1 - UNIFORM_SHARE) * F.interpolate(x, scale_factor=4.0, mode="bilinear", align_corners=False)
                    + UNIFORM_SHARE * F.interpolate(box, scale_factor=4.0, mode="nearest"))
    # the interior (bilinear clamps at the border, the convex taps repeat the edge: same values inside)
    torch.testing.assert_close(y[..., 4:-4, 4:-4], expected[..., 4:-4, 4:-4], atol=1e-5, rtol=0)

    torch.manual_seed(4)
    with torch.no_grad():
        for param in up.parameters():
            param.normal_(0.0, 0.5)
        y = up(x, up.mask(torch.randn(1, 3, 40, 48) * 3, torch.randn(1, 16, 10, 12) * 3))
        lo = -F.max_pool2d(F.pad(-x, (1, 1, 1, 1), mode="replicate"), 3, stride=1)
        hi = F.max_pool2d(F.pad(x, (1, 1, 1, 1), mode="replicate"), 3, stride=1)
    lo, hi = (F.interpolate(t, scale_factor=4.0, mode="nearest") for t in (lo, hi))
    assert (y >= lo - 1e-5).all() and (y <= hi + 1e-5).all() and not torch.allclose(y, expected, atol=1e-3)

    net = build_model("dsm-test", upsample="convex").eval()
    left = torch.rand(1, 3, 64, 128) * 255
    with torch.no_grad():
        out = net(left, left.roll(3, dims=-1))
        assert out.refined.shape == out.matchability.shape == (1, 1, 64, 128)
        with pytest.raises(ValueError, match="left image"):
            net.matchability(net.score(left, left))


def test_feature_norms_build_and_pixel_norm_is_per_pixel():
    from models.blocks import PixelNorm
    from models.registry import build_model

    left = torch.rand(2, 3, 64, 128) * 255
    for norm in ("batch", "instance", "pixel"):
        out = build_model("dsm-test", feature_norm=norm).eval()(left, left.roll(3, dims=-1))
        assert out.refined.shape == (2, 1, 64, 128) and torch.isfinite(out.refined).all()
    # Pixel norm sees no statistics beyond the pixel: a crop of the input gives the crop of the output.
    x = torch.randn(1, 8, 16, 20) * 3 + 1
    pn = PixelNorm(8)
    torch.testing.assert_close(pn(x)[..., 4:10, 5:12], pn(x[..., 4:10, 5:12]))
    y = pn(x)
    torch.testing.assert_close(y.mean(dim=1), torch.zeros(1, 16, 20), atol=1e-5, rtol=0)
    with pytest.raises(ValueError, match="feature_norm"):
        build_model("dsm-test", feature_norm="layer")


def test_batchnorm_checkpoint_warm_starts_pixel_norm(tmp_path):
    from models.checkpoint import load_weights, save_checkpoint
    from models.registry import build_model

    src = randomize(build_model("dsm-test"), seed=2)
    save_checkpoint(tmp_path / "bn.pt", src)
    dst = build_model("dsm-test", feature_norm="pixel")
    loaded, left = load_weights(dst, tmp_path / "bn.pt", partial=True)
    assert loaded > 0 and left == 0  # every parameter found its BatchNorm counterpart
    torch.testing.assert_close(dst.features.stem.bn.weight, src.features.stem.bn.weight)


def test_windowed_softargmin_takes_the_stronger_mode():
    """Two modes (foreground 40 px, background 10 px, as at a depth edge): the full soft-argmin lands between
    them, the windowed one on the stronger; matchability is the same entropy either way."""
    from models.volume_ops import softargmin_and_matchability

    d = torch.arange(64.0).view(1, -1, 1, 1)
    score = torch.logsumexp(torch.stack([-(d - 40.3) ** 2 / 2 + 1.0, -(d - 10.0) ** 2 / 2]), dim=0)
    full, m_full = softargmin_and_matchability(score)
    win, m_win = softargmin_and_matchability(score, window=4)
    assert 15 < full.item() < 35
    assert abs(win.item() - 40.3) < 0.05
    torch.testing.assert_close(m_full, m_win)
    # A single mode well inside the window: the same value as over all candidates.
    one = -(d - 21.6) ** 2 / 2
    torch.testing.assert_close(softargmin_and_matchability(one, 8)[0], softargmin_and_matchability(one)[0])
