"""Thin see-through structures in front of a photo-based scene: bars, fences, rings and spoked wheels.

The planar scene over a photograph's segments (``scene.py``) has blob-like surfaces: Felzenszwalb segments are
rarely thinner than a few pixels, so the network meets almost no thin foreground with background visible on
both sides, and on Motorcycle it fills the background between the spokes and inside the wheels with the
wheel's disparity. This layer adds such structures: 1-6 px wide bars, fences of parallel bars, rings and
wheels with spokes, each a nearly fronto-parallel plane nearer than everything behind it, drawn on the left
view with a texture of their own (a second crop of another photograph, or a flat colour with noise).

The background behind a structure is the photograph itself, so the right view is exact there too: the base
scene is rendered from the unpainted photograph, then the layer is rendered over it with a z-buffer
(``render.render_right_layered``). The right view therefore shows the photograph's true background through
the gaps, shifted by its own disparity, as a real camera would.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

#: Kinds of structure, drawn with equal probability.
KINDS = ("bar", "fence", "ring", "wheel")


@dataclass(frozen=True)
class ThinConfig:
    """Attributes:
        prob: share of the pairs that get a thin layer (0: none, and no random draw is made, so pairs of
            configs without it stay as they were).
        count: structures per layer, uniform in [low, high].
        width: line width range, px (integers, drawn uniformly).
        margin: a structure is at least this much nearer (px of disparity) than what lies behind it.
        solid_prob: share of the structures with a flat colour (+ noise) instead of a photograph's texture.
        slope: largest plane slope, px of disparity per px (nearly fronto-parallel: poles, rims, bars).
    """

    prob: float = 0.0
    count: tuple[int, int] = (1, 4)
    width: tuple[int, int] = (1, 6)
    margin: float = 2.0
    solid_prob: float = 0.5
    slope: float = 0.02


@dataclass(frozen=True)
class ThinLayer:
    """Attributes:
        labels: (H, W) int32 structure index per left pixel, -1 where there is none.
        planes: (k, 3) float64 ``(a, bx, by)`` per structure, ``d = a + bx * x + by * y``.
        texture: (H, W, 3) uint8, what the structures look like (defined everywhere, used where labelled).
    """

    labels: np.ndarray
    planes: np.ndarray
    texture: np.ndarray

    @property
    def mask(self) -> np.ndarray:
        return self.labels >= 0

    def disparity(self) -> np.ndarray:
        """(H, W) float32 disparity of the structures (meaningful where ``mask``)."""
        h, w = self.labels.shape
        if not len(self.planes):
            return np.zeros((h, w), np.float32)
        ys, xs = np.mgrid[0:h, 0:w]
        p = self.planes[np.maximum(self.labels, 0)]
        return (p[..., 0] + p[..., 1] * xs + p[..., 2] * ys).astype(np.float32)


def _shape_mask(hw: tuple[int, int], kind: str, width: int, rng: np.random.Generator) -> np.ndarray:
    """One structure's pixels: 8-connected lines and circles without anti-aliasing (exact labels)."""
    h, w = hw
    m = np.zeros(hw, np.uint8)
    diag = float(np.hypot(h, w))

    def line(p, q, t):
        cv2.line(m, (int(p[0]), int(p[1])), (int(q[0]), int(q[1])), 1, thickness=max(1, int(t)), lineType=cv2.LINE_8)

    if kind in ("bar", "fence"):
        angle = rng.uniform(0, np.pi)
        length = rng.uniform(0.2, 1.0) * diag
        cx, cy = rng.uniform(0, w), rng.uniform(0, h)
        d = np.array([np.cos(angle), np.sin(angle)]) * length / 2
        n = 1 if kind == "bar" else int(rng.integers(3, 9))
        gap = rng.uniform(max(6.0, 3 * width), 40.0)
        normal = np.array([-np.sin(angle), np.cos(angle)])
        for i in range(n):
            c = np.array([cx, cy]) + normal * gap * (i - (n - 1) / 2)
            line(c - d, c + d, width)
    else:
        r = rng.uniform(0.06, 0.4) * min(h, w)
        cx, cy = rng.uniform(0, w), rng.uniform(0, h)
        cv2.circle(m, (int(cx), int(cy)), int(r), 1, thickness=max(1, width), lineType=cv2.LINE_8)
        if kind == "wheel":
            spokes = int(rng.integers(6, 25))
            phase = rng.uniform(0, 2 * np.pi)
            hub = rng.uniform(0.05, 0.2) * r
            for k in range(spokes):
                a = phase + 2 * np.pi * k / spokes
                u = np.array([np.cos(a), np.sin(a)])
                line(np.array([cx, cy]) + hub * u, np.array([cx, cy]) + r * u, max(1, width // 2))
            cv2.circle(m, (int(cx), int(cy)), max(1, int(hub)), 1, thickness=-1, lineType=cv2.LINE_8)
    return m.astype(bool)


def _texture(hw: tuple[int, int], photo_crop: np.ndarray, rng: np.random.Generator, solid: bool) -> np.ndarray:
    if not solid:
        return photo_crop
    colour = rng.uniform(0, 255, size=3)
    noise = rng.normal(0, rng.uniform(2, 12), size=(*hw, 3))
    return np.clip(colour + noise, 0, 255).astype(np.uint8)


def draw_thin_layer(behind: np.ndarray, d_max: float, photo_crop: np.ndarray, rng: np.random.Generator,
                    cfg: ThinConfig) -> ThinLayer:
    """Draw the structures over a scene whose disparity is ``behind`` (H, W), all within ``d_max``.

    Structures come one after the other; each is a plane at least ``cfg.margin`` nearer than everything it
    covers (the scene and earlier structures), kept within ``d_max``; one that cannot fit is left out.
    ``photo_crop`` (H, W, 3) uint8 is the textured structures' look.
    """
    hw = behind.shape
    h, w = hw
    labels = np.full(hw, -1, np.int32)
    current = behind.astype(np.float64).copy()
    texture = np.zeros((*hw, 3), np.uint8)
    planes = []
    ys, xs = np.mgrid[0:h, 0:w]
    for _ in range(int(rng.integers(cfg.count[0], cfg.count[1] + 1))):
        kind = KINDS[int(rng.integers(len(KINDS)))]
        width = int(rng.integers(cfg.width[0], cfg.width[1] + 1))
        m = _shape_mask(hw, kind, width, rng)
        solid = rng.uniform() < cfg.solid_prob
        look = _texture(hw, photo_crop, rng, solid)
        if not m.any():
            continue
        floor = float(current[m].max()) + cfg.margin
        if floor > d_max:
            continue
        bx, by = rng.uniform(-cfg.slope, cfg.slope, size=2)
        x0, x1, y0, y1 = xs[m].min(), xs[m].max(), ys[m].min(), ys[m].max()
        spread = abs(bx) * (x1 - x0) + abs(by) * (y1 - y0)
        room = d_max - floor
        if spread > room:
            f = room / spread if spread > 0 else 0.0
            bx, by, spread = bx * f, by * f, room
        base = rng.uniform(floor, d_max - spread) if d_max - spread > floor else floor
        v_min = min(bx * x0, bx * x1) + min(by * y0, by * y1)
        plane = np.array([base - v_min, bx, by])
        labels[m] = len(planes)
        planes.append(plane)
        texture[m] = look[m]
        current[m] = plane[0] + plane[1] * xs[m] + plane[2] * ys[m]
    # Where no structure is, the texture is the photograph's crop (the right view samples the texture only where
    # a structure is seen; this keeps it a whole image).
    texture[labels < 0] = photo_crop[labels < 0]
    return ThinLayer(labels=labels, planes=np.array(planes, np.float64).reshape(-1, 3), texture=texture)
