"""Tiled inference equals untiled inference, also where disparities are near the model's range D.

A tile must see, left of the output it keeps, the largest disparity plus the network's receptive field
(``EngineConfig.tile_margin``); with too little context the 3D UNet and the refinement see a different
cost volume near the tile's edges, which shows as seams on near objects (issue 15).
"""

from __future__ import annotations

import logging

import numpy as np
import pytest

from dsm_infer import contract as C
from dsm_infer.config import DEFAULT_MODEL_DIR, EngineConfig
from dsm_infer.engine import StereoEngine

from conftest import textured_pair

dsm_data = pytest.importorskip("dsm_data.procedural")


@pytest.mark.skipif(not (DEFAULT_MODEL_DIR / C.INITIAL.filename).is_file(), reason="no default model shipped")
def test_default_model_tiles_have_no_seams_near_max_disparity():
    cfg = dsm_data.ProceduralConfig(height=320, width=768, disparity_fraction=0.95, background_fraction=0.9)
    sample = dsm_data.generate_pair(dsm_data.VAL_SEED_OFFSET, cfg)
    assert np.nanmax(sample.disparity) > 0.8 * 192  # disparities near D
    kw = dict(scale="1", provider="cpu")
    whole = StereoEngine(EngineConfig(**kw)).predict(sample.left, sample.right)
    tiled_engine = StereoEngine(EngineConfig(tile_pixels=210_000, **kw))
    assert len(tiled_engine.tile_plan(sample.left.shape[:2])) >= 2
    tiled = tiled_engine.predict(sample.left, sample.right)
    err = np.abs(whole.initial - tiled.initial)
    assert err.max() < 0.5, f"seams: max {err.max():.2f} px, {np.mean(err > 1):.4%} over 1 px"
    # The refined disparity: the fusion stage's hard choice (network or SGBM, models/fusion.py) may flip at a pixel
    # whose two candidates score alike when its inputs move by the tiles' rounding; a seam would be a band.
    err = np.abs(whole.disparity - tiled.disparity)
    assert np.mean(err > 0.5) < 1e-4, f"seams: max {err.max():.2f} px, {np.mean(err > 0.5):.4%} over 0.5 px"


def test_tile_pixels_below_the_smallest_tile_uses_it(onnx_model_dir, caplog):
    """A --tile-pixels too small for the tile context is raised to the smallest tile, with a warning
    (not a memory error: the memory budget is not what is short)."""
    eng = StereoEngine(EngineConfig(model_dir=onnx_model_dir, tile_pixels=10_000, scale="1"))
    left, right = textured_pair(64, 700, shift=20)
    with caplog.at_level(logging.WARNING):
        plan = eng.tile_plan(left.shape[:2])
    assert len(plan) >= 2
    res = eng.predict(left, right)
    assert res.disparity.shape == (64, 700)
