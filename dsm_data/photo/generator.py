"""Stereo pairs from single photographs: the photo is the left view, the disparity a planar scene over
its own segments, the right view rendered with exact occlusions (see ``scene.py`` and ``render.py``).

Everything random about a pair comes from its seed: which photograph, the crop's place and scale, the
flip, the scene, the fill photograph and the per-view photometric augmentation. The same seed, cache and
config give the same pair on every machine.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from dsm_data.augment import AugmentConfig, augment_pair
from dsm_data.sample import StereoSample

from .library import PhotoLibrary
from .render import colour_matched, render_right
from .scene import SceneConfig, random_scene


@dataclass(frozen=True)
class PhotoPairConfig:
    """Attributes:
        height: pair height in px.
        width: pair width in px.
        zoom: the crop covers the photograph's shorter fitting side divided by a log-uniform factor in
            this range (1: the whole width or height of the photograph; 4: a quarter of it).
        flip_prob: probability of mirroring the photograph left-right before use.
        scene: how the disparity is drawn.
        augment: per-view photometric augmentation (None: identical photometry).
    """

    height: int = 256
    width: int = 512
    zoom: tuple[float, float] = (1.0, 4.0)
    flip_prob: float = 0.5
    scene: SceneConfig = field(default_factory=SceneConfig)
    augment: AugmentConfig | None = field(default_factory=AugmentConfig)


def random_crop(photo: np.ndarray, hw: tuple[int, int], rng: np.random.Generator,
                zoom: tuple[float, float], flip: bool) -> np.ndarray:
    """A (h, w, 3) uint8 crop of ``photo`` at a random place and scale (area-resampled)."""
    h, w = hw
    ph, pw = photo.shape[:2]
    fit = min(ph / h, pw / w)  # the largest crop of the pair's aspect ratio, in photo pixels per pair px
    z = float(np.exp(rng.uniform(np.log(zoom[0]), np.log(zoom[1]))))
    s = max(fit / z, 1e-6)  # photo px per pair px
    ch, cw = min(ph, h * s), min(pw, w * s)
    y0, x0 = rng.uniform(0, ph - ch), rng.uniform(0, pw - cw)
    # An affine map from pair pixels to photo pixels; INTER_AREA is not available for warps, so blur first
    # when shrinking by more than 2x to avoid aliasing.
    src = photo
    if s > 2.0:
        k = s / 2.0
        src = cv2.GaussianBlur(photo, (0, 0), sigmaX=0.5 * k)
    m = np.float64([[s, 0, x0 + 0.5 * s - 0.5], [0, s, y0 + 0.5 * s - 0.5]])
    crop = cv2.warpAffine(src, m, (w, h), flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP,
                          borderMode=cv2.BORDER_REFLECT)
    return crop[:, ::-1].copy() if flip else crop


def generate_photo_pair(seed: int, cfg: PhotoPairConfig, library: PhotoLibrary) -> StereoSample:
    """One photo-based pair with exact ground truth.

    Returns:
        StereoSample with ``disparity`` (every pixel valid), ``noc`` (visible in the right view) and
        ``extra["filled"]`` (right pixels filled from the second photograph), ``extra["zbuffer"]`` (the
        disparity of the surface each right pixel shows, -1 where filled).
    """
    rng = np.random.default_rng([int(seed), 0x9407])
    hw = (cfg.height, cfg.width)
    i = int(rng.integers(len(library)))
    left = random_crop(library.image(i), hw, rng, cfg.zoom, rng.uniform() < cfg.flip_prob)
    j = (i + 1 + int(rng.integers(max(1, len(library) - 1)))) % len(library)
    fill = colour_matched(random_crop(library.image(j), hw, rng, cfg.zoom, rng.uniform() < 0.5), left)
    scene = random_scene(left, rng, cfg.scene)
    rendered = render_right(left, scene, fill)
    right = rendered.right
    if cfg.augment is not None:
        left, right = augment_pair(left, right, rng, cfg.augment)
    return StereoSample(name=f"photo_{seed}", left=left, right=right, disparity=rendered.disparity,
                        valid=np.ones(hw, bool), noc=rendered.noc,
                        extra={"filled": rendered.filled, "zbuffer": rendered.zbuffer, "photo": library.names[i]})
