"""The matchability graph in horizontal strips: same outputs as one run, smaller windows' memory, and the
export's record of how far the graph reaches (contract.MATCH_HALO)."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import textured_pair
from dsm_infer import contract as C
from dsm_infer.config import EngineConfig
from dsm_infer.engine import StereoEngine, _nchw
from dsm_infer.runtime.memory import MemoryProfile, free_bytes, strip_rows, window_budget_px

MB = 2**20


def _engine(model_dir, **kw) -> StereoEngine:
    return StereoEngine(EngineConfig(model_dir=model_dir, provider="cpu", precision="fp32", **kw))


def _profile(other=2000.0, held=50.0, match=3000.0, whole=5000.0) -> MemoryProfile:
    ph = {"other": MemoryProfile(other, 0.0), "held": MemoryProfile(held, 0.0), "match": MemoryProfile(match, 0.0)}
    return MemoryProfile(whole, 0.0, phases=ph)


def test_every_variant_reaches_less_than_the_halo():
    pytest.importorskip("torch")
    from export.reach import matchability_reach
    from models.registry import VARIANTS, build_model

    for name in VARIANTS:
        reach = matchability_reach(build_model(name))
        assert 0 < reach <= C.MATCH_HALO, (name, reach)


def test_reach_grows_with_the_convex_upsampler_and_low_pass():
    pytest.importorskip("torch")
    from export.reach import matchability_reach
    from models.registry import build_model

    plain = matchability_reach(build_model("dsm-fast"))
    wide = matchability_reach(build_model("dsm-fast", upsample="convex", matchability_lowpass=True))
    assert wide > plain  # the probe sees the extra convolutions, so it is not a constant


def test_export_records_reach_and_phases(onnx_model_dir):
    eng = _engine(onnx_model_dir)
    assert eng.info.matchability_reach is not None and eng.info.matchability_reach <= C.MATCH_HALO
    prof = eng.memory_profile()
    assert set(prof.phases) == {"other", "held", "match"}
    # the strip mode's window peak is below the whole run's: what makes its windows larger
    assert prof.window_bytes(10**6, strips=True) < prof.window_bytes(10**6)


@pytest.mark.parametrize("strip", [32, 64, 96])
def test_strips_give_the_whole_window_output(onnx_model_dir, strip):
    eng = _engine(onnx_model_dir)
    left, right = textured_pair(256, 160, shift=5, seed=3)
    lt, rt = _nchw(left), _nchw(right)
    (score,) = eng._sessions[C.INITIAL.name].run([C.SCORE], {C.LEFT: lt, C.RIGHT: rt})
    session = eng._sessions[C.MATCH.name]
    whole = eng._matchability(session, score, lt, None)
    parts = eng._matchability(session, score, lt, strip)
    for a, b in zip(whole, parts):
        assert a.shape == b.shape == (1, 1, 256, 160)
        np.testing.assert_allclose(b, a, atol=1e-5, rtol=0)


def test_strips_hand_back_each_shapes_buffers_before_the_next_shape(onnx_model_dir):
    """On OpenVINO every strip shape is a compiled graph that keeps its working buffers until released: the
    strips of a window (first, middle, last: up to three shapes) must not hold theirs all at once. The session
    here records what it is asked; the outputs stay those of the plain session."""
    eng = _engine(onnx_model_dir)
    left, right = textured_pair(256, 160, shift=5, seed=3)
    lt, rt = _nchw(left), _nchw(right)
    (score,) = eng._sessions[C.INITIAL.name].run([C.SCORE], {C.LEFT: lt, C.RIGHT: rt})
    inner = eng._sessions[C.MATCH.name]
    calls: list = []

    class Recording:
        def run(self, names, feeds):
            calls.append(("run", feeds[C.SCORE].shape[2]))
            return inner.run(names, feeds)

        def release(self):
            calls.append(("release",))

    parts = eng._matchability(Recording(), score, lt, 64)  # rows 0-64 | 64-128 | 128-192 | 192-256, halo 32
    rows = [c[1] for c in calls if c[0] == "run"]
    assert rows == [24, 32, 32, 24]  # score rows (1/4): first, two middle strips of one shape, last
    assert calls == [("run", 24), ("release",), ("run", 32), ("run", 32), ("release",), ("run", 24)]
    for a, b in zip(eng._matchability(inner, score, lt, None), parts):
        np.testing.assert_allclose(b, a, atol=1e-5, rtol=0)


def test_predict_in_strip_mode_matches_plain_mode(onnx_model_dir, monkeypatch):
    left, right = textured_pair(192, 256, shift=7, seed=1)
    plain = _engine(onnx_model_dir, scale="1")
    monkeypatch.setattr(plain, "_strips_allowed", lambda: False)
    ref = plain.predict(left, right)
    eng = _engine(onnx_model_dir, scale="1")
    monkeypatch.setattr(eng, "_strip_mode", lambda hw: True)
    monkeypatch.setattr(eng, "_strip_rows", lambda window, padded: 64)
    calls = []
    real = eng._matchability
    monkeypatch.setattr(eng, "_matchability", lambda *a: calls.append(a[-1]) or real(*a))
    got = eng.predict(left, right)
    assert calls == [64]
    for name in ("disparity", "initial", "matchability", "uncertainty"):
        np.testing.assert_allclose(getattr(got, name), getattr(ref, name), atol=1e-4, rtol=0)


def test_no_strips_without_a_recorded_reach(onnx_model_dir):
    import dataclasses

    eng = _engine(onnx_model_dir)
    assert eng._strips_allowed()
    info = eng._info
    for reach in (None, C.MATCH_HALO + 1):
        eng._info = dataclasses.replace(info, matchability_reach=reach)
        assert not eng._strips_allowed()
        assert not eng._strip_mode((4096, 4096))
        assert eng._strip_rows((2048, 2048), (2048, 2048)) is None


def test_strip_mode_only_where_the_plain_mode_would_tile(onnx_model_dir):
    eng = _engine(onnx_model_dir, max_memory=3_000)
    assert not eng._strip_mode((256, 512))  # fits one plain window: plain mode, no trims
    assert eng._strip_mode((2160, 3840))
    plain = _engine(onnx_model_dir, max_memory=3_000)
    plain._info = __import__("dataclasses").replace(plain._info, matchability_reach=None)
    assert len(eng.tile_plan((2160, 3840))) <= len(plain.tile_plan((2160, 3840)))


def test_strip_budget_arithmetic():
    p = _profile()
    free = free_bytes(2000, 100 * MB, 8 * 2**20)  # 2000 MB budget, 100 MB resident, an 8 MPix image
    whole = window_budget_px(p, 2000, 100 * MB, 8 * 2**20)
    stripped = window_budget_px(p, 2000, 100 * MB, 8 * 2**20, strips=True)
    assert whole == int(free // 5000)
    # bounded by the other graphs (2000 B/px) and by strips of half a window (50 + 0.5 * 3000 B/px)
    assert stripped == int(free // 2000)
    h, w = 1024, stripped // 1024
    rows = strip_rows(p, free, (h, w), halo=32, multiple=32)
    assert rows is not None and rows % 32 == 0 and 32 <= rows < h
    # the strips' run fits beside what the window holds; one more stride of rows would not
    assert 50.0 * h * w + 3000.0 * (rows + 64) * w <= free
    assert 50.0 * h * w + 3000.0 * (rows + 32 + 64) * w > free
    assert strip_rows(p, free, (64, 64), halo=32, multiple=32) is None  # a small window runs whole
    assert strip_rows(MemoryProfile(5000.0, 0.0), free, (h, w), halo=32, multiple=32) is None


def test_profile_round_trips_through_metadata():
    p = _profile()
    q = MemoryProfile.from_dict(p.to_dict())
    assert q.window_bytes(12345, strips=True) == pytest.approx(p.window_bytes(12345, strips=True))
    assert MemoryProfile.from_dict({"bytes_per_px": 900, "fixed_bytes": 0}).phases is None
