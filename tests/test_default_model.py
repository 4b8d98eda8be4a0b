"""The shipped default model (dsm_infer/weights/): it loads, and it sees depth with the right sign and scale.

Torch-free: these run on the engine only. Skipped (with the reason) where no default model is shipped.
"""

from __future__ import annotations

import numpy as np
import pytest

from dsm_infer import contract as C
from dsm_infer.config import DEFAULT_MODEL_DIR, EngineConfig
from dsm_infer.engine import StereoEngine

from conftest import textured_pair

pytestmark = pytest.mark.skipif(not (DEFAULT_MODEL_DIR / C.INITIAL.filename).is_file(),
                                reason="no default model shipped in dsm_infer/weights/")


@pytest.fixture(scope="module")
def engine() -> StereoEngine:
    return StereoEngine(EngineConfig())


def test_default_model_metadata(engine):
    assert engine.variant == "dsm-fast" and engine.max_disparity == 192


@pytest.mark.parametrize("shift", [5, 17, 40])
def test_shifted_pair_gives_the_shift_back(engine, shift):
    left, right = textured_pair(160, 320, shift)
    res = engine.predict(left, right)
    interior = res.disparity[16:-16, shift + 16:-16]  # away from the left band with no match
    assert np.median(interior) == pytest.approx(shift, abs=1.0)
    assert np.mean(np.abs(interior - shift) < 3) > 0.8


def test_matchability_lower_where_nothing_matches(engine):
    """A flat grey pair has no texture to match: its matchability is below that of a textured pair."""
    left, right = textured_pair(160, 320, 10)
    flat = np.full_like(left, 128)
    textured = engine.predict(left, right).matchability[16:-16, 40:-16]
    untextured = engine.predict(flat, flat).matchability[16:-16, 40:-16]
    assert np.median(textured) > np.median(untextured)


def test_identical_views_give_small_disparity(engine):
    """Zero disparity: the same image twice. Soft-argmin over [0, D-1] cannot spread below 0, so the
    network's estimate is biased upwards near 0 (stage-1 default: median 0.75 px on examples/left.png at
    scale auto, 1.14 px at scale 1); the re-match stage of stage 15 finds the exact match (median 0.0 px on
    examples/left.png at both scales). Issue 33's bound: below 0.5 px."""
    left, _ = textured_pair(160, 320)
    res = engine.predict(left, left)
    assert np.median(res.disparity[16:-16, 16:-16]) < 0.5


def test_confidence_is_high_where_the_shift_is_found_and_low_in_the_band_without_a_match(engine):
    """The default's confidence (models/confidence.py): a probability, high on a textured shifted pair where the
    disparity is right, lower in the left band the right camera does not see and on a flat pair."""
    assert engine.gives_confidence
    left, right = textured_pair(160, 320, 17)
    res = engine.predict(left, right)
    c = res.confidence
    assert c.dtype == np.float32 and 0.0 <= c.min() and c.max() <= 1.0
    interior = (slice(16, -16), slice(17 + 16, -16))
    right_px = np.abs(res.disparity[interior] - 17) < 2
    assert right_px.mean() > 0.8 and np.median(c[interior][right_px]) > 0.8
    assert np.median(c[16:-16, :12]) < np.median(c[interior])  # x - d < 0: no match anywhere
    flat = np.full_like(left, 128)
    assert np.median(engine.predict(flat, flat).confidence[16:-16, 40:-16]) < np.median(c[interior])


def test_refine_graph_runs_in_bf16_where_bf16_rounds_the_last_column_up():
    """OpenVINO's bf16 (``auto`` on an AMX or AVX-512-BF16 CPU) computes float clamps in bf16, which rounds 639 up
    to 640: the refine graph's look-ups at x - d (models/fine.py ``sample_along_x``) clamp their indices again as
    integers, so a 640-px-wide window with disparities near 0 at the right edge runs instead of failing on an
    out-of-range gather (it did, with the confidence stage's, before)."""
    from dsm_infer.runtime import openvino as ov_runtime
    from dsm_infer.runtime.providers import cpu_has_bf16, openvino_capabilities

    if not ov_runtime.status()[0] or not cpu_has_bf16() or "BF16" not in openvino_capabilities():
        pytest.skip("needs OpenVINO with native bf16 (AMX or AVX-512-BF16)")
    graph = ov_runtime.OpenVINOGraph(DEFAULT_MODEL_DIR / C.REFINE.filename, "bf16", threads=2)
    rng = np.random.default_rng(0)
    h, w = 64, 640
    feeds = {C.LEFT: rng.uniform(0, 255, (1, 3, h, w)), C.RIGHT: rng.uniform(0, 255, (1, 3, h, w)),
             C.DISPARITY: rng.uniform(0, 64, (1, 1, h, w)), C.MATCHABILITY: rng.uniform(-2, 0, (1, 1, h, w)),
             C.SGBM: rng.uniform(0, 64, (1, 1, h, w)), C.SGBM_VALID: (rng.uniform(size=(1, 1, h, w)) > 0.2),
             C.SGBM_RIGHT: rng.uniform(0, 64, (1, 1, h, w)), C.SGBM_RIGHT_VALID: (rng.uniform(size=(1, 1, h, w)) > 0.2)}
    feeds = {k: v.astype(np.float32) for k, v in feeds.items() if k in graph.input_names()}
    feeds[C.DISPARITY][..., -8:] = 0.1  # matches at x - d just left of the last column
    outs = graph.run(None, feeds)
    assert all(np.isfinite(o).all() for o in outs)
