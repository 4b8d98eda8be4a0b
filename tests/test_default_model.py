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
