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
from .render import colour_matched, render_right, render_right_layered, shrink
from .scene import SceneConfig, random_scene
from .thin import ThinConfig, draw_thin_layer


@dataclass(frozen=True)
class PhotoPairConfig:
    """Attributes:
        height: pair height in px.
        width: pair width in px.
        zoom: the crop covers the photograph's shorter fitting side divided by a log-uniform factor in
            this range (1: the whole width or height of the photograph; 4: a quarter of it).
        flip_prob: probability of mirroring the photograph left-right before use.
        enlarge_prob: probability that the crop is instead *enlarged*: photo pixels per pair pixel drawn
            log-uniformly in ``enlarge`` (bicubic, as ``--scale auto`` enlarges small pairs before the
            network sees them, so it meets soft, upsampled views; without this, crops of the large
            photographs are always shrunk and sharp).
        enlarge: range of photo pixels per pair pixel of an enlarged crop (below 1).
        scene: how the disparity is drawn.
        thin: thin see-through structures in front of the scene (``thin.py``; off by default).
        augment: per-view photometric augmentation (None: identical photometry).
        supersample: render both views on a grid this many times finer and shrink them by pixel area
            (``render.render_right``'s ``fine``), so both views are equally sharp at every sub-pixel
            disparity, as a camera's are; 1 renders at the pair's size (the right view then softer than the
            left where the disparity is fractional). Thin layers are drawn at the pair's size either way.
    """

    height: int = 256
    width: int = 512
    zoom: tuple[float, float] = (1.0, 4.0)
    flip_prob: float = 0.5
    enlarge_prob: float = 0.0
    enlarge: tuple[float, float] = (0.5, 1.0)
    scene: SceneConfig = field(default_factory=SceneConfig)
    thin: ThinConfig = field(default_factory=ThinConfig)
    augment: AugmentConfig | None = field(default_factory=AugmentConfig)
    supersample: int = 1

    def __post_init__(self) -> None:
        if int(self.supersample) != self.supersample or self.supersample < 1:
            raise ValueError(f"supersample must be an integer >= 1, got {self.supersample}")


def _log_uniform(rng: np.random.Generator, lo_hi: tuple[float, float]) -> float:
    return float(np.exp(rng.uniform(np.log(lo_hi[0]), np.log(lo_hi[1]))))


def random_crop(photo: np.ndarray, hw: tuple[int, int], rng: np.random.Generator,
                zoom: tuple[float, float], flip: bool, enlarge: tuple[float, float] | None = None,
                fine: int = 1) -> np.ndarray:
    """A (h, w, 3) uint8 crop of ``photo`` at a random place and scale: ``zoom`` relative to the largest
    fitting crop, or, with ``enlarge``, that many photo pixels per pair pixel (bicubic, below 1). With ``fine``
    = k the same crop (the same random draws) is sampled on a grid k times finer: (k h, k w, 3)."""
    h, w = hw
    ph, pw = photo.shape[:2]
    fit = min(ph / h, pw / w)  # the largest crop of the pair's aspect ratio, in photo pixels per pair px
    if enlarge is not None:
        s = min(fit, _log_uniform(rng, enlarge))
    else:
        s = max(fit / _log_uniform(rng, zoom), 1e-6)  # photo px per pair px
    ch, cw = min(ph, h * s), min(pw, w * s)
    y0, x0 = rng.uniform(0, ph - ch), rng.uniform(0, pw - cw)
    # An affine map from output pixels to photo pixels; INTER_AREA is not available for warps, so blur first
    # when shrinking by more than 2x to avoid aliasing.
    s = s / fine
    src = photo
    if s > 2.0:
        k = s / 2.0
        src = cv2.GaussianBlur(photo, (0, 0), sigmaX=0.5 * k)
    m = np.float64([[s, 0, x0 + 0.5 * s - 0.5], [0, s, y0 + 0.5 * s - 0.5]])
    interp = cv2.INTER_CUBIC if s < 1.0 else cv2.INTER_LINEAR
    crop = cv2.warpAffine(src, m, (w * fine, h * fine), flags=interp | cv2.WARP_INVERSE_MAP,
                          borderMode=cv2.BORDER_REFLECT)
    return crop[:, ::-1].copy() if flip else crop


def generate_photo_pair(seed: int, cfg: PhotoPairConfig, library: PhotoLibrary) -> StereoSample:
    """One photo-based pair with exact ground truth.

    Returns:
        StereoSample with ``disparity`` (every pixel valid), ``noc`` (visible in the right view) and
        ``extra["filled"]`` (right pixels filled from the second photograph), ``extra["zbuffer"]`` (the
        disparity of the surface each right pixel shows, -1 where filled), ``extra["thin"]`` (left pixels of
        thin structures, ``thin.py``).
    """
    rng = np.random.default_rng([int(seed), 0x9407])
    hw = (cfg.height, cfg.width)
    i = int(rng.integers(len(library)))
    # The extra draw only when enlarging is on, so pairs of configs without it stay as they were.
    enlarge = cfg.enlarge if cfg.enlarge_prob > 0 and rng.uniform() < cfg.enlarge_prob else None
    k = int(cfg.supersample)
    left = random_crop(library.image(i), hw, rng, cfg.zoom, rng.uniform() < cfg.flip_prob, enlarge, fine=k)
    j = (i + 1 + int(rng.integers(max(1, len(library) - 1)))) % len(library)
    fill = colour_matched(random_crop(library.image(j), hw, rng, cfg.zoom, rng.uniform() < 0.5, enlarge, fine=k),
                          left)
    fine = None
    if k > 1:
        fine = (left, fill)
        left, fill = shrink(left, k), shrink(fill, k)
    scene = random_scene(left, rng, cfg.scene)
    # The extra draws only with thin structures on, so pairs of configs without them stay as they were.
    if cfg.thin.prob > 0 and rng.uniform() < cfg.thin.prob:
        k = (i + 1 + int(rng.integers(max(1, len(library) - 1)))) % len(library)
        look = random_crop(library.image(k), hw, rng, cfg.zoom, rng.uniform() < 0.5, enlarge)
        # nearer than the scene, up to about twice its largest disparity, within the configured range
        behind = scene.disparity()
        top = min(cfg.scene.max_disparity[1], float(behind.max()) * rng.uniform(1.2, 2.5) + 4.0)
        layer = draw_thin_layer(behind, top, look, rng, cfg.thin)
        left, rendered = render_right_layered(left, scene, fill, layer, fine)
        thin = layer.mask
    else:
        rendered = render_right(left, scene, fill, fine)
        thin = np.zeros(hw, bool)
    right = rendered.right
    if cfg.augment is not None:
        left, right = augment_pair(left, right, rng, cfg.augment)
    return StereoSample(name=f"photo_{seed}", left=left, right=right, disparity=rendered.disparity,
                        valid=np.ones(hw, bool), noc=rendered.noc,
                        extra={"filled": rendered.filled, "zbuffer": rendered.zbuffer, "thin": thin,
                               "photo": library.names[i]})
