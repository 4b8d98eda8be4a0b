"""The photo-based pair generator (dsm_data.photo): exact ground truth, occlusions, determinism, and a
loud failure without the photograph cache."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from conftest import photo_like
from dsm_data.photo.collections import COLLECTIONS
from dsm_data.photo.fetch import cache_name
from dsm_data.photo.generator import PhotoPairConfig, generate_photo_pair, random_crop
from dsm_data.photo.library import PhotoLibrary, PhotoLibraryError
from dsm_data.photo.render import render_right, render_right_layered
from dsm_data.photo.scene import PlanarScene, SceneConfig, random_scene
from dsm_data.photo.thin import ThinConfig, ThinLayer, draw_thin_layer

pytest.importorskip("skimage")


def _sample_right(right: np.ndarray, disparity: np.ndarray) -> np.ndarray:
    h, w = disparity.shape
    xs = np.arange(w, dtype=np.float32)[None, :] - disparity
    ys = np.repeat(np.arange(h, dtype=np.float32)[:, None], w, axis=1)
    return cv2.remap(right, xs.astype(np.float32), ys, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)


def test_missing_cache_fails_loudly_with_the_fetch_command(tmp_path):
    with pytest.raises(PhotoLibraryError, match="dsm_data.photo.fetch"):
        PhotoLibrary(tmp_path / "nothing")


def test_split_is_disjoint_and_covers_everything(photo_cache):
    train, val, every = (PhotoLibrary(photo_cache, s) for s in ("train", "val", "all"))
    assert set(train.names).isdisjoint(val.names)
    assert sorted(train.names + val.names) == sorted(every.names)
    assert len(val) >= 1


def test_integer_fronto_parallel_plane_is_an_exact_shift():
    left = photo_like(64, 96, 1)
    k = 7
    scene = PlanarScene(labels=np.zeros((64, 96), np.int32), planes=np.array([[float(k), 0.0, 0.0]]))
    r = render_right(left, scene, np.zeros_like(left))
    np.testing.assert_array_equal(r.right[:, : 96 - k], left[:, k:])
    assert r.filled[:, 96 - k:].all() and not r.filled[:, : 96 - k].any()
    # Left pixels whose match falls off the right view's left edge are not visible there.
    assert not r.noc[:, :k].any() and r.noc[:, k:].all()


def test_near_object_occludes_the_background():
    h, w = 40, 80
    labels = np.zeros((h, w), np.int32)
    labels[10:30, 40:60] = 1  # a near square at disparity 12 in front of a background at 2
    scene = PlanarScene(labels=labels, planes=np.array([[2.0, 0, 0], [12.0, 0, 0]]))
    left = photo_like(h, w, 2)
    r = render_right(left, scene, np.zeros_like(left))
    # The square appears 12 px to the left in the right view, covering the background there.
    np.testing.assert_array_equal(r.right[10:30, 28:48], left[10:30, 40:60])
    # Background pixels just left of the square map under it in the right view: hidden (occluded).
    assert not r.noc[15, 32:38].any()
    assert r.noc[15, 20:26].all() and r.noc[15, 45:55].all()
    # Right pixels uncovered when the square moved left see no left surface: filled from elsewhere.
    assert r.filled[15, 48:58].all()


@pytest.mark.parametrize("enlarge_prob,thin_prob", [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)])
def test_generated_pair_warps_back_to_the_left_view(photo_cache, enlarge_prob, thin_prob):
    lib = PhotoLibrary(photo_cache)
    cfg = PhotoPairConfig(height=128, width=256, augment=None, enlarge_prob=enlarge_prob,
                          thin=ThinConfig(prob=thin_prob))
    for seed in range(3):
        s = generate_photo_pair(seed, cfg, lib)
        assert s.left.shape == s.right.shape == (128, 256, 3) and s.disparity.shape == (128, 256)
        back = _sample_right(s.right, s.disparity)
        # Visible pixels away from depth edges (bilinear sampling mixes colours across an edge).
        edges = cv2.dilate((cv2.Laplacian(s.disparity, cv2.CV_32F, ksize=3) ** 2 > 1e-2).astype(np.uint8),
                           np.ones((5, 5), np.uint8)) > 0
        check = s.noc & ~edges
        assert check.mean() > (0.08 if thin_prob else 0.15)  # thin structures are mostly edge
        err = np.abs(back.astype(np.float32) - s.left.astype(np.float32)).max(axis=2)[check]
        assert np.median(err) <= 3.0 and np.percentile(err, 95) < 12.0
        # Shifted by one pixel the views no longer agree: the ground truth is the match, not any match.
        off = np.abs(_sample_right(s.right, s.disparity + 1.0).astype(np.float32)
                     - s.left.astype(np.float32)).max(axis=2)[check]
        assert np.median(off) > 3 * max(np.median(err), 0.5)
        # Geometrically: the surface the right view shows at each visible pixel's match is that pixel's.
        xr = np.rint(np.arange(256)[None, :] - s.disparity).astype(int)
        rows = np.arange(128)[:, None]
        shown = lib_free_zbuffer(s)[rows, np.clip(xr, 0, 255)]
        assert np.abs(shown - s.disparity)[s.noc].max() < 0.5 + 0.2
        if thin_prob:  # the structures are in the ground truth: nearer than the scene around them
            assert s.extra["thin"].any()


def test_background_is_seen_through_a_thin_bar():
    """A 2-px bar at disparity 12 before a wall at 2: the left view shows the bar, the right view shows the
    bar 12 px to the left and, where the bar hid the wall in the left view, the photograph's own wall."""
    h, w = 40, 80
    photo = photo_like(h, w, 3)
    wall = PlanarScene(labels=np.zeros((h, w), np.int32), planes=np.array([[2.0, 0.0, 0.0]]))
    labels = np.full((h, w), -1, np.int32)
    labels[:, 40:42] = 0
    bar_look = np.full((h, w, 3), 7, np.uint8)
    layer = ThinLayer(labels=labels, planes=np.array([[12.0, 0.0, 0.0]]), texture=bar_look)
    left, r = render_right_layered(photo, wall, np.zeros_like(photo), layer)
    assert (left[:, 40:42] == 7).all() and np.array_equal(left[:, :40], photo[:, :40])
    assert (r.disparity[:, 40:42] == 12).all() and (r.disparity[:, :40] == 2).all()
    assert (r.right[:, 28:30] == 7).all()  # the bar, 12 px to the left
    # the wall behind the bar (left columns 40-41) appears at 38-39 in the right view: the photograph's own
    np.testing.assert_array_equal(r.right[:, 38:40], photo[:, 40:42])
    assert not r.filled[:, 20:70].any()
    # wall pixels whose match the bar covers are occluded; the bar itself is visible
    assert not r.noc[:, 30:32].any() and r.noc[:, 40:42].all() and r.noc[:, 45:60].all()


def test_thin_structures_are_nearer_than_what_they_cover_and_within_range():
    rng = np.random.default_rng(4)
    behind = np.tile(np.linspace(5, 40, 160, dtype=np.float32), (96, 1))
    look = photo_like(96, 160, 5)
    for seed in range(5):
        layer = draw_thin_layer(behind, 90.0, look, np.random.default_rng(seed), ThinConfig(prob=1.0, count=(3, 4)))
        d, m = layer.disparity(), layer.mask
        assert m.any() and len(layer.planes) >= 1
        assert (d[m] >= behind[m] + 2.0 - 1e-4).all() and (d[m] <= 90.0 + 1e-4).all()
    # no room in front: nothing is drawn, and the pair is the base scene's
    full = draw_thin_layer(np.full((32, 64), 89.0, np.float32), 90.0, look[:32, :64], rng, ThinConfig(prob=1.0))
    assert not full.mask.any()
    wall = PlanarScene(labels=np.zeros((32, 64), np.int32), planes=np.array([[89.0 - 80.0, 0.0, 0.0]]))
    left, r = render_right_layered(look[:32, :64], wall, np.zeros_like(look[:32, :64]), full)
    base = render_right(look[:32, :64], wall, np.zeros_like(look[:32, :64]))
    assert np.array_equal(left, look[:32, :64]) and np.array_equal(r.right, base.right)


def lib_free_zbuffer(sample) -> np.ndarray:
    """The z-buffer the generator rendered with, recovered from the sample's extra maps."""
    return sample.extra["zbuffer"]


def test_same_seed_same_pair_other_seed_other_pair(photo_cache):
    lib = PhotoLibrary(photo_cache)
    cfg = PhotoPairConfig(height=64, width=128)
    a, b, c = (generate_photo_pair(s, cfg, lib) for s in (5, 5, 6))
    for k in ("left", "right", "disparity"):
        np.testing.assert_array_equal(getattr(a, k), getattr(b, k))
    assert not np.array_equal(a.disparity, c.disparity)


def test_disparities_stay_in_the_configured_range():
    rng = np.random.default_rng(0)
    cfg = SceneConfig(max_disparity=(10.0, 40.0))
    for seed in range(5):
        scene = random_scene(photo_like(96, 160, seed), np.random.default_rng(seed), cfg)
        d = scene.disparity()
        assert d.min() >= -1e-3 and d.max() <= 40.0 + 1e-3
        assert scene.labels.max() + 1 <= cfg.max_segments
    assert rng is not None


def test_random_crop_has_the_pair_size_and_flip_mirrors():
    photo = photo_like(300, 500, 3)
    a = random_crop(photo, (64, 128), np.random.default_rng(1), (1.0, 3.0), flip=False)
    b = random_crop(photo, (64, 128), np.random.default_rng(1), (1.0, 3.0), flip=True)
    assert a.shape == (64, 128, 3)
    np.testing.assert_array_equal(a[:, ::-1], b)


def test_cache_names_are_unique_per_collection():
    for c in COLLECTIONS:
        names = [cache_name(f, c.files) for f in c.files]
        assert len(set(names)) == len(names), c.name


def test_training_stream_mixes_photo_and_procedural_pairs_deterministically(photo_cache):
    pytest.importorskip("torch")
    import dataclasses

    from models.train_config import TrainConfig
    from models.train_data import make_train_set

    cfg = TrainConfig(variant="dsm-test", crop_height=64, crop_width=128, photo_fraction=0.75,
                      photo_cache=str(photo_cache), eraser_prob=0.5, jitter_prob=0.5, procedural_length=50,
                      photo_length=50)
    stream = make_train_set(cfg)
    picks = [stream.source_of(p) for p in range(400)]
    assert 0.65 < np.mean(picks) < 0.85  # share of photo pairs (source 1) ~ photo_fraction
    a, b = stream[7], make_train_set(cfg)[7]
    for k in ("left", "right", "disparity", "valid"):
        assert a[k].shape[-2:] == (64, 128)
        assert (a[k] == b[k]).all()
    with pytest.raises(Exception, match="dsm_data.photo.fetch"):
        make_train_set(dataclasses.replace(cfg, photo_cache=str(photo_cache / "missing")))


def test_enlarged_crop_is_soft():
    """An enlarged crop (below 1 photo px per pair px) is bicubic, softer than the photograph's own pixels."""
    rng = np.random.default_rng(3)
    photo = rng.integers(0, 256, (400, 600, 3), dtype=np.uint8)
    soft = random_crop(photo, (64, 128), np.random.default_rng(1), (1.0, 4.0), flip=False, enlarge=(0.5, 0.5001))
    assert soft.shape == (64, 128, 3)
    grad = lambda a: float(np.abs(np.diff(a.astype(np.float32), axis=1)).mean())  # noqa: E731
    assert grad(soft) < 0.6 * grad(photo)
    # 0.5 photo px per pair px: the crop spans about 64 x 32 photo pixels (neighbours repeat roughly twice).
    assert np.corrcoef(soft[:, :-1, 0].ravel(), soft[:, 1:, 0].ravel())[0, 1] > 0.5


def _splat_visible(disparity: np.ndarray, tol: float = 0.5) -> np.ndarray:
    """Left pixels the right camera sees, from the left disparity alone (not the generator's renderer): each
    left pixel lands at column x - d of the right view (both neighbouring columns), a right column shows the
    nearest (largest-disparity) pixel landing there, and a left pixel is seen where nothing nearer by more
    than ``tol`` px lands on its column and its column lies inside the right view."""
    h, w = disparity.shape
    xr = np.arange(w)[None, :] - disparity
    zbuf = np.full((h, w), -np.inf)
    rows = np.repeat(np.arange(h)[:, None], w, axis=1)
    for col in (np.floor(xr), np.ceil(xr)):
        c = col.astype(int)
        ok = (c >= 0) & (c < w)
        np.maximum.at(zbuf, (rows[ok], c[ok]), disparity[ok])
    c = np.clip(np.rint(xr).astype(int), 0, w - 1)
    return (xr >= -0.5) & (zbuf[rows, c] <= disparity + tol)


def test_occlusion_mask_agrees_with_a_forward_warp_of_the_disparity(photo_cache):
    """The generator's exact occlusion mask (``noc``, what the occlusion-weighted loss reads) against an
    independent forward warp of the ground truth: they agree away from depth edges, and the generator's left-only
    pixels are mostly hidden behind something nearer (or left of the right view), not visible."""
    lib = PhotoLibrary(photo_cache)
    cfg = PhotoPairConfig(height=128, width=256, augment=None, thin=ThinConfig(prob=0.0))
    occluded = 0
    for seed in range(4):
        s = generate_photo_pair(seed, cfg, lib)
        warp = _splat_visible(s.disparity)
        edges = cv2.dilate((cv2.Laplacian(s.disparity, cv2.CV_32F, ksize=3) ** 2 > 1e-2).astype(np.uint8),
                           np.ones((3, 3), np.uint8)) > 0
        agree = (warp == s.noc)[~edges]
        assert agree.mean() > 0.98, (seed, agree.mean())
        hidden = ~s.noc & ~edges
        occluded += int(hidden.sum())
        if hidden.any():
            assert (~warp[hidden]).mean() > 0.9
    assert occluded > 0  # the check saw left-only pixels


def _detail(img: np.ndarray) -> float:
    """Mean squared horizontal gradient of the grey image: how much fine detail survives."""
    g = cv2.cvtColor(img, cv2.COLOR_BGR2GRAY).astype(np.float64)
    return float(np.mean(np.diff(g, axis=1) ** 2))


def test_supersampled_views_are_equally_sharp_at_a_fractional_disparity():
    """At disparity 6.5 the pair-grid right view is a half-pixel bilinear resampling of the sharp left view: it
    keeps much less detail (a cue real pairs lack). Rendered on a 2x finer grid and shrunk by area, both views keep
    the same detail, and the right view is still the left moved by 6.5 px."""
    rng = np.random.default_rng(5)
    fine = np.clip(rng.normal(128, 60, (96, 256, 3)), 0, 255).astype(np.uint8)  # detail at the finest scale
    fine = cv2.GaussianBlur(fine, (0, 0), 0.7)
    scene = PlanarScene(labels=np.zeros((48, 128), np.int32), planes=np.array([[6.5, 0.0, 0.0]]))
    coarse_left = cv2.resize(fine, (128, 48), interpolation=cv2.INTER_AREA)
    plain = render_right(coarse_left, scene, np.zeros_like(coarse_left)).right
    r = render_right(coarse_left, scene, np.zeros_like(coarse_left), fine=(fine, np.zeros_like(fine)))
    inner = np.s_[:, 16:-16]
    assert _detail(plain[inner]) < 0.75 * _detail(coarse_left[inner])
    assert _detail(r.right[inner]) == pytest.approx(_detail(coarse_left[inner]), rel=0.1)
    back = _sample_right(r.right, np.full((48, 128), 6.5, np.float32))
    assert np.abs(back[inner].astype(float) - coarse_left[inner]).mean() < 0.25 * np.abs(
        np.diff(coarse_left[inner].astype(float), axis=1)).mean() + 4.0
    with pytest.raises(ValueError, match="integer multiple"):
        render_right(coarse_left, scene, coarse_left, fine=(fine[:95], fine[:95]))


def test_supersampled_pair_warps_back_to_its_left_view(photo_cache):
    """A supersampled pair's right view, moved by its ground truth, lands on its left view where both see it (the
    scene is drawn from the shrunk left view, so it is not the pair-grid config's scene)."""
    lib = PhotoLibrary(photo_cache)
    b = generate_photo_pair(3, PhotoPairConfig(height=64, width=128, augment=None, supersample=2), lib)
    assert b.left.shape == b.right.shape == (64, 128, 3) and b.noc.mean() > 0.5
    back = _sample_right(b.right, b.disparity)
    err = np.abs(back.astype(float) - b.left)[b.noc]
    assert np.median(err) < 6.0
    with pytest.raises(ValueError, match="supersample"):
        PhotoPairConfig(supersample=0)
