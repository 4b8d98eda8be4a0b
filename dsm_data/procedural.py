"""Procedural rectified stereo pairs with exact ground truth, deterministic from a seed.

Training data for DSM (Zhang et al., "Learning Stereo Matchability in Disparity Regression Networks",
ICPR 2020) without downloading SceneFlow. The paper's point is that a network should learn *where* it
can match (matchability), so besides ordinary textured surfaces every scene may contain deliberately
weakly matchable regions: textureless patches, fine periodic stripes along x, view-dependent specular
highlights, and the occlusions and left-border band that are visible in one view only.

Scene model. A slanted background plane ``d = c + gx*(x - x0) + gy*(y - y0)`` plus several foreground
layers (ellipses, convex polygons, stars, blobs), each with a planar or gently curved (quadratic)
disparity surface defined in *left-view* coordinates. Each layer owns a texture, also in left-view
coordinates, so a surface point has one colour in both views.

Rendering is inverse mapping per layer, exact by construction:

* left view: at pixel (x, y) every layer whose mask contains (x, y) offers its disparity d(x, y); the
  largest (front-most) wins, and the pixel shows that layer's texture at (x, y);
* right view: at pixel (x_r, y) a layer offers the left coordinate x_l solving ``x_l - d(x_l, y) = x_r``
  (closed form for planes, fixed-point iterations ``x_l <- x_r + d(x_l, y)`` for curved surfaces, which
  converge because |dd/dx| <= ``max_slope`` < 1); where x_l is inside its mask the largest disparity
  wins, and the pixel shows the texture bilinearly sampled at (x_l, y) (``cv2.remap``).

Ground truth is the winning layer's left-view disparity. ``noc`` marks left pixels whose surface point
is also the visible one in the right view (both right columns around x - d belong to the same layer, and
x - d >= 0). Disparities lie in ``[min_disparity, disparity_fraction * max_disparity]``; the background
level is drawn log-uniformly so most pixels have small disparities, as in real scenes.

Seeds: validation uses ``VAL_SEED_OFFSET + i`` (1_000_000 + i) and must never be trained on; training
may use any seed below ``VAL_SEED_OFFSET``.
"""

from __future__ import annotations

import functools
import importlib
import json
import logging
import math
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, Protocol, Sequence

import cv2
import numpy as np

from dsm_infer.atomic import atomic_path, write_bytes
from dsm_infer.errors import OutputError
from dsm_infer.pfm import write_pfm
from .augment import AugmentConfig, augment_pair, to_uint8
from .sample import StereoSample

logger = logging.getLogger(__name__)

#: Validation seeds are ``VAL_SEED_OFFSET + i``; training seeds must stay below it.
VAL_SEED_OFFSET = 1_000_000
#: Name of the metadata file written next to a procedural split.
META_FILE = "procedural.json"
#: Format tag in ``procedural.json``, used by the dataset readers to recognise the folder.
FORMAT_TAG = "dsm-procedural"

TEXTURE_KINDS = ("noise", "stripes", "periodic", "checkers", "shapes", "gradient", "flat", "photo")
#: Kinds that are weakly matchable everywhere (no x-structure, or ambiguous period).
WEAK_KINDS = frozenset({"periodic", "gradient", "flat"})
#: scikit-image's bundled colour/grey photographs used as textures. Its Middlebury "motorcycle" stereo pair
#: is deliberately absent: it is our held-out real-image check.
_SKIMAGE_IMAGES = ("astronaut", "chelsea", "coffee", "rocket", "immunohistochemistry", "hubble_deep_field",
                   "brick", "grass", "gravel", "camera", "retina", "colorwheel")


@dataclass(frozen=True)
class ProceduralConfig:
    """Everything that shapes a procedural pair. Frozen, so it can be recorded and compared.

    Attributes:
        height: image height in px.
        width: image width in px.
        max_disparity: the network's disparity range; generated disparities stay below
            ``disparity_fraction * max_disparity``.
        min_disparity: smallest generated disparity (px).
        disparity_fraction: fraction of ``max_disparity`` used as the largest generated disparity.
        background_min: the background level (disparity at the image centre, before the slant) is
            log-uniform in [background_min, background_fraction * largest disparity]; the slant and
            the objects still reach down to ``min_disparity``.
        background_fraction: see ``background_min``.
        objects: inclusive range of the number of foreground layers.
        object_size: range of an object's radius as a fraction of min(height, width), log-uniform.
        max_slope: bound on |dd/dx| of every surface (< 1 keeps the right-view mapping one-to-one).
        curved_prob: probability that an object's surface is quadratic rather than planar.
        texture_mix: relative weights of the texture kinds (see ``TEXTURE_KINDS``).
        background_weak_scale: multiplies the weights of weak kinds for the background layer.
        weak_patch_prob: probability, per textured layer, of painting 1-3 weak patches (flat colour or
            fine periodic stripes) onto its texture.
        highlight_prob: probability, per scene, of 1-3 specular highlights (same image position in
            both views, so they are not attached to the surface).
        texture_blur: Gaussian sigma (px) band-limiting every texture, like camera optics; it keeps
            bilinear resampling in the right view accurate.
        fixed_point_iters: iterations of the right-view solver for curved surfaces.
        augment: apply the photometric augmentation of ``augment.py`` (off: views are exact copies of
            the surface colours up to rounding).
        augmentation: ranges of that augmentation.
    """

    height: int = 256
    width: int = 512
    max_disparity: float = 192.0
    min_disparity: float = 0.5
    disparity_fraction: float = 0.75
    background_min: float = 1.5
    background_fraction: float = 0.6
    objects: tuple[int, int] = (3, 10)
    object_size: tuple[float, float] = (0.06, 0.4)
    max_slope: float = 0.3
    curved_prob: float = 0.35
    texture_mix: tuple[tuple[str, float], ...] = (
        ("noise", 4.0), ("shapes", 2.5), ("stripes", 1.0), ("checkers", 1.0),
        ("periodic", 0.4), ("gradient", 0.5), ("flat", 0.6), ("photo", 1.5))
    background_weak_scale: float = 0.3
    weak_patch_prob: float = 0.3
    highlight_prob: float = 0.3
    texture_blur: float = 0.6
    fixed_point_iters: int = 10
    augment: bool = True
    augmentation: AugmentConfig = field(default_factory=AugmentConfig)

    def __post_init__(self) -> None:
        if self.height < 8 or self.width < 8:
            raise ValueError(f"ProceduralConfig: image {self.height}x{self.width} is too small (min 8x8)")
        if not 0 < self.min_disparity < self.disparity_fraction * self.max_disparity:
            raise ValueError("ProceduralConfig: need 0 < min_disparity < disparity_fraction * max_disparity")
        if not 0 < self.background_fraction <= 1:
            raise ValueError("ProceduralConfig.background_fraction must lie in (0, 1]")
        if not 0 <= self.objects[0] <= self.objects[1]:
            raise ValueError(f"ProceduralConfig.objects must be (low, high) with 0 <= low <= high, got {self.objects}")
        if not 0 < self.object_size[0] <= self.object_size[1]:
            raise ValueError(f"ProceduralConfig.object_size must be 0 < low <= high, got {self.object_size}")
        if not 0 <= self.max_slope < 0.9:
            raise ValueError(f"ProceduralConfig.max_slope must lie in [0, 0.9), got {self.max_slope}")
        for name in ("curved_prob", "weak_patch_prob", "highlight_prob"):
            p = getattr(self, name)
            if not 0 <= p <= 1:
                raise ValueError(f"ProceduralConfig.{name} must be a probability, got {p}")
        kinds = [k for k, _ in self.texture_mix]
        bad = set(kinds) - set(TEXTURE_KINDS)
        if bad:
            raise ValueError(f"ProceduralConfig.texture_mix: unknown kinds {sorted(bad)}; known: {TEXTURE_KINDS}")
        if any(w < 0 for _, w in self.texture_mix) or sum(w for _, w in self.texture_mix) <= 0:
            raise ValueError("ProceduralConfig.texture_mix needs non-negative weights with a positive sum")
        if self.fixed_point_iters < 1:
            raise ValueError("ProceduralConfig.fixed_point_iters must be >= 1")

    @property
    def disparity_range(self) -> tuple[float, float]:
        """(lowest, highest) disparity a generated pair can contain."""
        return self.min_disparity, self.disparity_fraction * self.max_disparity

    def to_dict(self) -> dict[str, Any]:
        """Return a JSON-serialisable dict (tuples become lists)."""
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> ProceduralConfig:
        """Build a config from :meth:`to_dict` output.

        Raises:
            ValueError: unknown keys or invalid values.
        """
        unknown = set(data) - set(cls.__dataclass_fields__)
        if unknown:
            raise ValueError(f"unknown ProceduralConfig keys: {sorted(unknown)}")
        kw: dict[str, Any] = {}
        for k, v in data.items():
            if k == "augmentation":
                kw[k] = AugmentConfig.from_dict(v)
            elif k == "texture_mix":
                kw[k] = tuple((str(name), float(w)) for name, w in v)
            elif isinstance(v, list):
                kw[k] = tuple(v)
            else:
                kw[k] = v
        return cls(**kw)


# ---- disparity surfaces ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Surface:
    """Left-view disparity of one layer, ``d = c + gx*u + gy*v + kxx*u^2 + kxy*u*v + kyy*v^2``.

    ``u = x - x0``, ``v = y - y0``; the result is clipped to [lo, hi].
    """

    c: float
    gx: float = 0.0
    gy: float = 0.0
    x0: float = 0.0
    y0: float = 0.0
    kxx: float = 0.0
    kxy: float = 0.0
    kyy: float = 0.0
    lo: float = 0.0
    hi: float = math.inf

    @property
    def curved(self) -> bool:
        """Whether the surface has quadratic terms."""
        return bool(self.kxx or self.kxy or self.kyy)

    def __call__(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Disparity at left-view coordinates (any broadcastable float arrays), float32."""
        u = np.asarray(x, dtype=np.float32) - np.float32(self.x0)
        v = np.asarray(y, dtype=np.float32) - np.float32(self.y0)
        d = np.float32(self.c) + np.float32(self.gx) * u + np.float32(self.gy) * v
        if self.curved:
            d = d + (np.float32(self.kxx) * u + np.float32(self.kxy) * v) * u + np.float32(self.kyy) * v * v
        return np.clip(d, np.float32(self.lo), np.float32(self.hi))

    def left_x(self, x_r: np.ndarray, y: np.ndarray, iters: int) -> np.ndarray:
        """Solve ``x_l - d(x_l, y) = x_r`` for the left-view column seen at right-view column ``x_r``.

        Planes are solved in closed form, clipping included: with x_a the solution for the unclipped
        plane, ``x_r + d(x_a)`` is the exact solution (x - d(x) is strictly increasing, so where the
        plane at x_a is clipped to lo or hi the solution is x_r + lo or x_r + hi). Curved surfaces
        start from the plane's solution and iterate ``x_l <- x_r + d(x_l, y)``, a contraction since
        |dd/dx| <= max_slope < 1 (clipping only lowers the Lipschitz constant).

        Args:
            x_r: right-view columns (float32 array).
            y: rows, broadcastable to ``x_r``.
            iters: fixed-point iterations for curved surfaces.

        Returns:
            float32 array of left-view columns, shape of ``x_r``.
        """
        v = np.asarray(y, dtype=np.float32) - np.float32(self.y0)
        # Linear part: x_a (1 - gx) = x_r + c - gx*x0 + gy*v.
        x_l = (x_r + np.float32(self.c - self.gx * self.x0) + np.float32(self.gy) * v) / np.float32(1.0 - self.gx)
        for _ in range(iters if self.curved else 1):
            x_l = x_r + self(x_l, y)
        return x_l.astype(np.float32, copy=False)


# ---- shapes (masks in left-view coordinates) ------------------------------------------------------


class Shape(Protocol):
    """A region of the left view, evaluated analytically so it can be sampled at any real coordinate."""

    def bbox(self) -> tuple[float, float, float, float]:
        """(x0, y0, x1, y1): the region lies inside this box."""

    def contains(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Bool array, True where (x, y) is inside the region."""


@dataclass(frozen=True)
class FullFrame:
    """The whole plane (the background layer)."""

    def bbox(self) -> tuple[float, float, float, float]:
        """An unbounded box."""
        return (-math.inf, -math.inf, math.inf, math.inf)

    def contains(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """All True."""
        return np.ones(np.broadcast_shapes(np.shape(x), np.shape(y)), dtype=bool)


@dataclass(frozen=True)
class Ellipse:
    """An ellipse with centre (cx, cy), semi-axes (ax, ay) and rotation ``angle`` (radians)."""

    cx: float
    cy: float
    ax: float
    ay: float
    angle: float = 0.0

    def bbox(self) -> tuple[float, float, float, float]:
        """Tight axis-aligned box."""
        c, s = math.cos(self.angle), math.sin(self.angle)
        hx = math.hypot(self.ax * c, self.ay * s)
        hy = math.hypot(self.ax * s, self.ay * c)
        return (self.cx - hx, self.cy - hy, self.cx + hx, self.cy + hy)

    def contains(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Inside test ``(u/ax)^2 + (v/ay)^2 <= 1`` in the rotated frame."""
        c, s = np.float32(math.cos(self.angle)), np.float32(math.sin(self.angle))
        dx, dy = x - np.float32(self.cx), y - np.float32(self.cy)
        u = (dx * c + dy * s) * np.float32(1.0 / self.ax)
        v = (dy * c - dx * s) * np.float32(1.0 / self.ay)
        return u * u + v * v <= 1.0


@dataclass(frozen=True)
class ConvexPolygon:
    """A convex polygon given by its vertices ((x, y), ...) in either winding order."""

    vertices: tuple[tuple[float, float], ...]

    def __post_init__(self) -> None:
        if len(self.vertices) < 3:
            raise ValueError("a polygon needs at least 3 vertices")

    def bbox(self) -> tuple[float, float, float, float]:
        """Tight axis-aligned box."""
        xs = [p[0] for p in self.vertices]
        ys = [p[1] for p in self.vertices]
        return (min(xs), min(ys), max(xs), max(ys))

    def contains(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Inside test: on the inner side of every edge (half-plane intersection)."""
        v = np.asarray(self.vertices, dtype=np.float64)
        area2 = float(np.sum(v[:, 0] * np.roll(v[:, 1], -1) - np.roll(v[:, 0], -1) * v[:, 1]))
        sign = 1.0 if area2 >= 0 else -1.0
        inside = np.ones(np.broadcast_shapes(np.shape(x), np.shape(y)), dtype=bool)
        for (x0, y0), (x1, y1) in zip(v, np.roll(v, -1, axis=0)):
            ex, ey = np.float32(sign * (x1 - x0)), np.float32(sign * (y1 - y0))
            inside &= ex * (y - np.float32(y0)) - ey * (x - np.float32(x0)) >= 0
        return inside


@dataclass(frozen=True)
class RadialShape:
    """A star-shaped region ``rho <= r0 * (1 + sum a_k cos(k*theta + phi_k))`` (stars and blobs).

    The polar coordinates are taken after rotating by ``angle`` and dividing the y offset by ``aspect``.
    """

    cx: float
    cy: float
    r0: float
    harmonics: tuple[tuple[float, int, float], ...] = ()  # (amplitude, frequency, phase)
    aspect: float = 1.0
    angle: float = 0.0

    def bbox(self) -> tuple[float, float, float, float]:
        """A conservative square box."""
        r = self.r0 * (1.0 + sum(abs(a) for a, _, _ in self.harmonics)) * max(1.0, self.aspect)
        return (self.cx - r, self.cy - r, self.cx + r, self.cy + r)

    def contains(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Inside test in polar coordinates."""
        c, s = np.float32(math.cos(self.angle)), np.float32(math.sin(self.angle))
        dx, dy = x - np.float32(self.cx), y - np.float32(self.cy)
        u = dx * c + dy * s
        v = (dy * c - dx * s) * np.float32(1.0 / self.aspect)
        theta = np.arctan2(v, u)
        radius = np.ones_like(theta)
        for a, k, phi in self.harmonics:
            radius += np.float32(a) * np.cos(np.float32(k) * theta + np.float32(phi))
        return u * u + v * v <= (np.float32(self.r0) * radius) ** 2


# ---- layers and rendering -------------------------------------------------------------------------


@dataclass
class Layer:
    """One surface of a scene: where it is, how far, and what it looks like.

    Attributes:
        shape: region of the left view the layer covers (where its disparity is defined).
        surface: its left-view disparity.
        texture: (h, w, 3) float32 colours (0..255) in left-view coordinates, origin ``origin``.
        weak: (h, w) bool, texture pixels that are deliberately weakly matchable.
        origin: (x, y) left-view coordinates of ``texture[0, 0]``.
        kind: texture kind, for logging and statistics.
    """

    shape: Shape
    surface: Surface
    texture: np.ndarray
    weak: np.ndarray
    origin: tuple[int, int] = (0, 0)
    kind: str = ""


@dataclass
class RenderedPair:
    """Float rendering of a scene before highlights, augmentation and quantisation.

    Attributes:
        left: (H, W, 3) float32 left view.
        right: (H, W, 3) float32 right view.
        disparity: (H, W) float32 left-view ground truth.
        noc: (H, W) bool, visible in both views.
        weak: (H, W) bool, the winning texture is weakly matchable there.
        layer_left: (H, W) int16 index of the winning layer in the left view.
        layer_right: (H, W) int16 index of the winning layer in the right view.
    """

    left: np.ndarray
    right: np.ndarray
    disparity: np.ndarray
    noc: np.ndarray
    weak: np.ndarray
    layer_left: np.ndarray
    layer_right: np.ndarray


def _span(lo: float, hi: float, limit: int) -> tuple[int, int]:
    """Integer half-open pixel range covering [lo, hi], clipped to [0, limit)."""
    a = 0 if lo == -math.inf else max(0, int(math.floor(lo)))
    b = limit if hi == math.inf else min(limit, int(math.ceil(hi)) + 1)
    return a, max(a, b)


def _surface_range(layer: Layer, x0: int, x1: int, y0: int, y1: int) -> tuple[float, float]:
    """(min, max) of the surface's disparity over the box.

    Planar surfaces take their extremes at the corners; curved ones are sampled on a grid (the caller
    adds a margin for what the grid misses).
    """
    s = layer.surface
    n = 2 if not s.curved else 9
    gx = np.linspace(x0, x1, n, dtype=np.float32)
    gy = np.linspace(y0, y1, n, dtype=np.float32)
    xx, yy = np.meshgrid(gx, gy)
    d = s(xx, yy)
    return float(d.min()), float(d.max())


def render_layers(layers: Sequence[Layer], height: int, width: int, *, iters: int = 10) -> RenderedPair:
    """Render left and right views of a layered scene with exact correspondence.

    Args:
        layers: the scene; the first layer should cover the frame (the background), otherwise uncovered
            pixels are black with disparity 0 and not noc. Textures must cover every left-view
            coordinate the layer is seen at, including x beyond the image width for right-view pixels
            near the right border (x_l = x_r + d).
        height: image height H.
        width: image width W.
        iters: fixed-point iterations for curved surfaces.

    Returns:
        The rendering; see :class:`RenderedPair`.
    """
    h, w = height, width
    left = np.zeros((h, w, 3), np.float32)
    right = np.zeros((h, w, 3), np.float32)
    best_l = np.full((h, w), -np.inf, np.float32)
    best_r = np.full((h, w), -np.inf, np.float32)
    id_l = np.full((h, w), -1, np.int16)
    id_r = np.full((h, w), -1, np.int16)
    weak = np.zeros((h, w), bool)

    for k, layer in enumerate(layers):
        bx0, by0, bx1, by1 = layer.shape.bbox()
        ox, oy = layer.origin
        th, tw = layer.texture.shape[:2]
        # The layer can only be seen where its texture is defined.
        bx0, by0 = max(bx0, ox), max(by0, oy)
        bx1, by1 = min(bx1, ox + tw - 1), min(by1, oy + th - 1)
        ya, yb = _span(by0, by1, h)
        if yb <= ya or bx1 < bx0:
            continue

        # Left view: the layer's texture at integer coordinates, where it is the front-most.
        xa, xb = _span(bx0, bx1, w)
        if xb > xa:
            xs = np.arange(xa, xb, dtype=np.float32)[None, :]
            ys = np.arange(ya, yb, dtype=np.float32)[:, None]
            d = layer.surface(xs, ys)
            win = layer.shape.contains(xs, ys) & (d > best_l[ya:yb, xa:xb])
            np.copyto(best_l[ya:yb, xa:xb], d, where=win)
            np.copyto(id_l[ya:yb, xa:xb], np.int16(k), where=win)
            np.copyto(left[ya:yb, xa:xb], layer.texture[ya - oy:yb - oy, xa - ox:xb - ox], where=win[..., None])
            np.copyto(weak[ya:yb, xa:xb], layer.weak[ya - oy:yb - oy, xa - ox:xb - ox], where=win)

        # Right view: x_r = x_l - d, so the layer's right-view columns span [bx0 - dmax, bx1 - dmin].
        dmin, dmax = _surface_range(layer, int(math.floor(bx0)), int(math.ceil(bx1)), ya, yb - 1)
        margin = 3.0 if not layer.surface.curved else 6.0
        ra, rb = _span(bx0 - dmax - margin, bx1 - dmin + margin, w)
        if rb <= ra:
            continue
        xr = np.broadcast_to(np.arange(ra, rb, dtype=np.float32)[None, :], (yb - ya, rb - ra))
        ys = np.broadcast_to(np.arange(ya, yb, dtype=np.float32)[:, None], (yb - ya, rb - ra))
        x_l = layer.surface.left_x(xr, ys, iters)
        d = layer.surface(x_l, ys)
        win = layer.shape.contains(x_l, ys) & (x_l >= bx0) & (x_l <= bx1) & (d > best_r[ya:yb, ra:rb])
        if layer.surface.curved:
            # Never render an unconverged correspondence (cannot happen while |dd/dx| <= max_slope).
            converged = np.abs(x_l - d - xr) <= np.float32(1e-2)
            if not converged[win].all():
                logger.debug("layer %d: %d right-view pixels did not converge", k, int((win & ~converged).sum()))
                win &= converged
        if not win.any():
            continue
        np.copyto(best_r[ya:yb, ra:rb], d, where=win)
        np.copyto(id_r[ya:yb, ra:rb], np.int16(k), where=win)
        sampled = cv2.remap(layer.texture, x_l - np.float32(ox), ys - np.float32(oy),
                            interpolation=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
        np.copyto(right[ya:yb, ra:rb], sampled, where=win[..., None])

    disparity = np.where(id_l >= 0, best_l, 0.0).astype(np.float32)
    noc = _non_occluded(disparity, id_l, id_r)
    return RenderedPair(left, right, disparity, noc, weak, id_l, id_r)


def _non_occluded(disparity: np.ndarray, id_l: np.ndarray, id_r: np.ndarray) -> np.ndarray:
    """Left pixels whose surface point is the one visible in the right view.

    A left pixel at x with layer k and disparity d is non-occluded when x - d >= 0 and both right-view
    columns around x - d (floor and ceil) show layer k, so a bilinear sample of the right view at x - d
    sees only that surface. Because every surface has |dd/dx| < 1, a layer maps one-to-one between the
    views, so the same layer means the same surface point. Layer identity, not a disparity tolerance,
    decides: two different surfaces at nearly the same depth still occlude each other.
    """
    h, w = disparity.shape
    xr = np.arange(w, dtype=np.float32)[None, :] - disparity
    inside = (xr >= 0) & (id_l >= 0)
    c0 = np.clip(np.floor(xr), 0, w - 1).astype(np.intp)
    c1 = np.clip(np.ceil(xr), 0, w - 1).astype(np.intp)
    rows = np.arange(h)[:, None]
    return inside & (id_r[rows, c0] == id_l) & (id_r[rows, c1] == id_l)


# ---- textures -------------------------------------------------------------------------------------


def _colors(rng: np.random.Generator, n: int) -> np.ndarray:
    """``n`` random BGR colours, (n, 3) float32 in 15..240, mostly muted like real surfaces."""
    grey = rng.uniform(25, 225, (n, 1))
    chroma = rng.uniform(0, 1, (n, 1)) ** 1.5 * 120
    return np.clip(grey + chroma * rng.uniform(-0.5, 0.5, (n, 3)), 15, 240).astype(np.float32)


def _color(rng: np.random.Generator) -> np.ndarray:
    """One random BGR colour, (3,) float32."""
    return _colors(rng, 1)[0]


def fractal_noise(h: int, w: int, rng: np.random.Generator, *, min_scale: float = 2.0,
                  max_scale: float | None = None, beta: float = 1.0) -> np.ndarray:
    """Multi-scale value noise, (h, w) float32 with zero mean and unit standard deviation.

    Built coarse to fine like a Laplacian pyramid: upsample the sum so far by 2, add the next octave's
    white noise; one final resize brings the finest grid (cell ``min_scale`` px) to full size. This
    costs about one full-size resize whatever the number of octaves.

    Args:
        h: height.
        w: width.
        rng: randomness.
        min_scale: finest octave's cell size in px.
        max_scale: coarsest octave's cell size (default: half the larger side).
        beta: amplitude of an octave grows as ``scale ** beta`` (larger = smoother, cloudier).
    """
    max_scale = max(min_scale, max_scale or max(h, w) / 2.0)
    levels = max(0, int(math.floor(math.log2(max_scale / min_scale))))
    # Finest grid: one sample per min_scale px plus a border for the cubic kernel and a random offset.
    fh, fw = int(math.ceil(h / min_scale)) + 4, int(math.ceil(w / min_scale)) + 4
    gh, gw = max(2, -(-fh // (1 << levels))), max(2, -(-fw // (1 << levels)))
    acc = rng.standard_normal((gh, gw)).astype(np.float32) * np.float32((min_scale * (1 << levels)) ** beta)
    for lev in range(levels - 1, -1, -1):
        gh, gw = gh * 2, gw * 2
        acc = cv2.resize(acc, (gw, gh), interpolation=cv2.INTER_CUBIC)
        acc += rng.standard_normal((gh, gw)).astype(np.float32) * np.float32((min_scale * (1 << lev)) ** beta)
    up = cv2.resize(acc, (int(math.ceil(gw * min_scale)), int(math.ceil(gh * min_scale))),
                    interpolation=cv2.INTER_CUBIC)
    oy = int(rng.integers(0, max(1, up.shape[0] - h - int(min_scale)) + 1))
    ox = int(rng.integers(0, max(1, up.shape[1] - w - int(min_scale)) + 1))
    out = np.ascontiguousarray(up[oy:oy + h, ox:ox + w])
    out -= out.mean()
    out /= max(float(out.std()), 1e-6)
    return out


def _two_tone(t: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Map a (h, w) field in [0, 1] to colours between two random colours."""
    c0, c1 = _color(rng), _color(rng)
    if np.abs(c1 - c0).max() < 40:  # keep some contrast; weak regions are made on purpose elsewhere
        c1 = np.clip(c0 + np.sign(rng.uniform(-1, 1)) * 80 + rng.uniform(-20, 20, 3), 10, 245).astype(np.float32)
    return c0 + t[..., None] * (c1 - c0)


def _tex_noise(h: int, w: int, rng: np.random.Generator) -> tuple[np.ndarray, bool]:
    n1 = fractal_noise(h, w, rng, min_scale=rng.choice([2.0, 3.0, 4.0]), beta=rng.uniform(0.3, 1.5))
    t = np.clip(0.5 + n1 * np.float32(rng.uniform(0.15, 0.35)), 0, 1)
    tex = _two_tone(t, rng)
    if rng.uniform() < 0.5:  # chroma variation on its own scale
        n2 = fractal_noise(h, w, rng, min_scale=4.0, beta=rng.uniform(0.5, 1.5))
        tex += n2[..., None] * (rng.uniform(-12, 12, 3).astype(np.float32))
    return tex, False


def _stripe_coord(h: int, w: int, theta: float) -> np.ndarray:
    """Coordinate along direction theta (radians from the x axis), (h, w) float32."""
    xs = np.arange(w, dtype=np.float32)[None, :] * np.float32(math.cos(theta))
    ys = np.arange(h, dtype=np.float32)[:, None] * np.float32(math.sin(theta))
    return xs + ys


def _tex_stripes(h: int, w: int, rng: np.random.Generator) -> tuple[np.ndarray, bool]:
    theta = rng.uniform(0, math.pi)
    period = math.exp(rng.uniform(math.log(5), math.log(40)))
    sharp = rng.uniform(0.5, 4.0)
    s = np.sin(_stripe_coord(h, w, theta) * np.float32(2 * math.pi / period) + np.float32(rng.uniform(0, 6.3)))
    t = 0.5 + 0.5 * np.tanh(sharp * s) / np.float32(math.tanh(sharp))
    tex = _two_tone(t.astype(np.float32), rng)
    # Stripes that vary (almost) only along y carry no horizontal structure: unmatchable along x.
    return tex, abs(math.cos(theta)) < 0.25


def _tex_periodic(h: int, w: int, rng: np.random.Generator) -> tuple[np.ndarray, bool]:
    theta = rng.uniform(-0.3, 0.3)  # variation mostly along x: ambiguous matches every period
    period = rng.uniform(3.0, 10.0)
    s = np.sin(_stripe_coord(h, w, theta) * np.float32(2 * math.pi / period) + np.float32(rng.uniform(0, 6.3)))
    sharp = rng.uniform(0.5, 2.0)
    t = 0.5 + 0.5 * np.tanh(sharp * s) / np.float32(math.tanh(sharp))
    return _two_tone(t.astype(np.float32), rng), True


def _tex_checkers(h: int, w: int, rng: np.random.Generator) -> tuple[np.ndarray, bool]:
    theta = rng.uniform(0, math.pi / 2)
    cell = math.exp(rng.uniform(math.log(4), math.log(40)))
    u = _stripe_coord(h, w, theta)
    v = _stripe_coord(h, w, theta + math.pi / 2)
    s = np.sin(u * np.float32(math.pi / cell)) * np.sin(v * np.float32(math.pi / cell))
    sharp = rng.uniform(2.0, 8.0)
    t = 0.5 + 0.5 * np.tanh(sharp * s) / np.float32(math.tanh(sharp))
    tex = _two_tone(t.astype(np.float32), rng)
    if rng.uniform() < 0.5:
        tex += fractal_noise(h, w, rng, min_scale=3.0)[..., None] * np.float32(rng.uniform(2, 10))
    return tex, False


def _tex_shapes(h: int, w: int, rng: np.random.Generator) -> tuple[np.ndarray, bool]:
    canvas = np.empty((h, w, 3), np.float32)
    canvas[:] = _color(rng)
    if rng.uniform() < 0.5:
        canvas += fractal_noise(h, w, rng, min_scale=4.0)[..., None] * np.float32(rng.uniform(5, 20))
    size = math.exp(rng.uniform(math.log(3), math.log(max(4.0, min(h, w) / 4))))
    count = int(min(200, max(4, 1.5 * h * w / (size * size))))
    shift = 4  # cv2 sub-pixel coordinates: 1/16 px
    f = float(1 << shift)
    for col in _colors(rng, count).tolist():
        cx, cy = rng.uniform(-size, w + size), rng.uniform(-size, h + size)
        r = size * rng.uniform(0.3, 1.2)
        kind = rng.integers(0, 4)
        if kind == 0:
            cv2.circle(canvas, (int(cx * f), int(cy * f)), int(r * f), col, -1, cv2.LINE_AA, shift)
        elif kind == 1:
            box = cv2.boxPoints(((cx, cy), (2 * r, 2 * r * rng.uniform(0.2, 1.0)), rng.uniform(0, 180)))
            cv2.fillConvexPoly(canvas, (box * f).astype(np.int32), col, cv2.LINE_AA, shift)
        elif kind == 2:
            ang = np.sort(rng.uniform(0, 2 * math.pi, 3))
            pts = np.stack([cx + r * np.cos(ang), cy + r * np.sin(ang)], axis=1)
            cv2.fillConvexPoly(canvas, (pts * f).astype(np.int32), col, cv2.LINE_AA, shift)
        else:
            a = rng.uniform(0, 2 * math.pi)
            p0 = (int((cx - r * math.cos(a)) * f), int((cy - r * math.sin(a)) * f))
            p1 = (int((cx + r * math.cos(a)) * f), int((cy + r * math.sin(a)) * f))
            cv2.line(canvas, p0, p1, col, int(rng.integers(1, 5)), cv2.LINE_AA, shift)
    return canvas, False


def _tex_gradient(h: int, w: int, rng: np.random.Generator) -> tuple[np.ndarray, bool]:
    u = _stripe_coord(h, w, rng.uniform(0, 2 * math.pi))
    u = (u - u.min()) / max(float(u.max() - u.min()), 1.0)
    c0 = _color(rng)
    c1 = np.clip(c0 + rng.uniform(-40, 40, 3), 10, 245).astype(np.float32)
    return c0 + u[..., None] * (c1 - c0), True


def _tex_flat(h: int, w: int, rng: np.random.Generator) -> tuple[np.ndarray, bool]:
    tex = np.empty((h, w, 3), np.float32)
    tex[:] = _color(rng)
    return tex, True


@functools.lru_cache(maxsize=None)
def _skimage_photo(name: str) -> np.ndarray | None:
    """One bundled photograph (decoded once per process), or None without scikit-image."""
    try:
        data = importlib.import_module("skimage.data")
        return np.asarray(getattr(data, name)())
    except (ImportError, AttributeError, OSError) as exc:
        logger.debug("no scikit-image photo %r (%s)", name, exc)
        return None


def photos_available() -> bool:
    """Whether scikit-image's photographs can be used as textures."""
    return _skimage_photo(_SKIMAGE_IMAGES[0]) is not None


def _tex_photo(h: int, w: int, rng: np.random.Generator) -> tuple[np.ndarray, bool]:
    """A crop of one of scikit-image's bundled photographs, if scikit-image is importable."""
    name = _SKIMAGE_IMAGES[int(rng.integers(0, len(_SKIMAGE_IMAGES)))]
    img = _skimage_photo(name)
    if img is None:
        # Optional dependency: fall back to noise so a config asking for photos still works.
        return _tex_noise(h, w, rng)
    if img.ndim == 2:
        img = np.repeat(img[..., None], 3, axis=2)
    img = img[..., :3][..., ::-1].astype(np.float32)  # RGB(A) -> BGR
    if img.max() <= 1.0:
        img *= 255.0
    zoom = max(h / img.shape[0], w / img.shape[1]) * rng.uniform(1.0, 2.0)
    img = cv2.resize(img, (max(w, int(round(img.shape[1] * zoom))), max(h, int(round(img.shape[0] * zoom)))),
                     interpolation=cv2.INTER_AREA if zoom < 1 else cv2.INTER_LINEAR)
    y0 = int(rng.integers(0, img.shape[0] - h + 1))
    x0 = int(rng.integers(0, img.shape[1] - w + 1))
    return np.ascontiguousarray(img[y0:y0 + h, x0:x0 + w]), False


_TEXTURES = {"noise": _tex_noise, "stripes": _tex_stripes, "periodic": _tex_periodic, "checkers": _tex_checkers,
             "shapes": _tex_shapes, "gradient": _tex_gradient, "flat": _tex_flat, "photo": _tex_photo}


def _weak_patches(tex: np.ndarray, weak: np.ndarray, rng: np.random.Generator) -> None:
    """Paint 1-3 weakly matchable patches (flat colour or fine x-periodic stripes) in place."""
    h, w = weak.shape
    for _ in range(int(rng.integers(1, 4))):
        mask = np.zeros((h, w), np.uint8)
        cx, cy = int(rng.uniform(0, w)), int(rng.uniform(0, h))
        ax = max(3, int(w * rng.uniform(0.1, 0.4)))
        ay = max(3, int(h * rng.uniform(0.1, 0.4)))
        if rng.uniform() < 0.5:
            cv2.ellipse(mask, (cx, cy), (ax, ay), rng.uniform(0, 180), 0, 360, 1, -1)
        else:
            cv2.rectangle(mask, (cx - ax, cy - ay), (cx + ax, cy + ay), 1, -1)
        m = mask.astype(bool)
        if not m.any():
            continue
        if rng.uniform() < 0.5:
            tex[m] = _color(rng)
        else:
            patch, _ = _tex_periodic(h, w, rng)
            tex[m] = patch[m]
        weak |= m


def make_texture(kind: str, h: int, w: int, rng: np.random.Generator, *, blur: float = 0.6,
                 weak_patch_prob: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Make a (h, w) texture of one kind.

    Args:
        kind: one of ``TEXTURE_KINDS``.
        h: height.
        w: width.
        rng: randomness.
        blur: Gaussian sigma applied last (band-limits the texture); 0 disables it.
        weak_patch_prob: probability of painting weak patches onto a texture that is not weak itself.

    Returns:
        (texture (h, w, 3) float32 in 0..255, weak (h, w) bool).

    Raises:
        ValueError: unknown kind.
    """
    if kind not in _TEXTURES:
        raise ValueError(f"unknown texture kind {kind!r}; known: {TEXTURE_KINDS}")
    tex, all_weak = _TEXTURES[kind](h, w, rng)
    tex = np.ascontiguousarray(tex, dtype=np.float32)
    weak = np.full((h, w), all_weak, bool)
    if not all_weak:
        if rng.uniform() < 0.3:  # slow shading across the surface
            shade = fractal_noise(h, w, rng, min_scale=max(8.0, min(h, w) / 8), beta=1.5)
            tex *= (1.0 + np.float32(rng.uniform(0.05, 0.2)) * shade)[..., None]
        if rng.uniform() < weak_patch_prob:
            _weak_patches(tex, weak, rng)
    if blur > 0 and kind != "flat":
        tex = cv2.GaussianBlur(tex, (0, 0), sigmaX=blur, borderType=cv2.BORDER_REFLECT)
    return np.clip(tex, 0, 255, out=tex), weak


# ---- scene sampling -------------------------------------------------------------------------------


def _loguniform(rng: np.random.Generator, lo: float, hi: float) -> float:
    return float(math.exp(rng.uniform(math.log(lo), math.log(max(hi, lo * 1.0001)))))


def _pick_kind(rng: np.random.Generator, cfg: ProceduralConfig, background: bool) -> str:
    names = [k for k, _ in cfg.texture_mix]
    weights = np.array([wt * (cfg.background_weak_scale if background and k in WEAK_KINDS else 1.0)
                        for k, wt in cfg.texture_mix], dtype=np.float64)
    if weights.sum() <= 0:
        weights = np.array([0.0 if k in WEAK_KINDS else wt for k, wt in cfg.texture_mix])
    return names[int(rng.choice(len(names), p=weights / weights.sum()))]


def _fit_plane(c: float, gx: float, gy: float, corners: np.ndarray, lo: float, hi: float
               ) -> tuple[float, float, float]:
    """Scale the slope and shift the offset so the plane stays within [lo, hi] at the given (u, v) corners."""
    vals = c + gx * corners[:, 0] + gy * corners[:, 1]
    span = float(vals.max() - vals.min())
    room = 0.95 * (hi - lo)
    if span > room:
        f = room / span
        gx, gy = gx * f, gy * f
        vals = c + gx * corners[:, 0] + gy * corners[:, 1]
    c += max(0.0, lo - float(vals.min())) - max(0.0, float(vals.max()) - hi)
    return c, gx, gy


def _background(rng: np.random.Generator, cfg: ProceduralConfig, pad: int) -> Layer:
    h, w = cfg.height, cfg.width
    lo, hi = cfg.disparity_range
    b_lo = min(max(lo, cfg.background_min), cfg.background_fraction * hi)
    base = _loguniform(rng, b_lo, max(b_lo * 1.01, cfg.background_fraction * hi))
    spread = base * rng.uniform(0.0, 1.5) ** 1.5
    if rng.uniform() < 0.5:  # ground-plane-like: nearer towards the bottom
        angle = rng.normal(math.pi / 2, 0.3)
    else:
        angle = rng.uniform(0, 2 * math.pi)
    diag = math.hypot(w, h)
    gx = float(np.clip(spread / diag * math.cos(angle), -cfg.max_slope, cfg.max_slope))
    gy = float(np.clip(spread / diag * math.sin(angle), -cfg.max_slope, cfg.max_slope))
    corners = np.array([[-w / 2, -h / 2], [w / 2, -h / 2], [-w / 2, h / 2], [w / 2, h / 2]])
    c, gx, gy = _fit_plane(base, gx, gy, corners, lo, hi)
    kind = _pick_kind(rng, cfg, background=True)
    tex, weak = make_texture(kind, h, w + pad, rng, blur=cfg.texture_blur, weak_patch_prob=cfg.weak_patch_prob)
    return Layer(FullFrame(), Surface(c, gx, gy, w / 2, h / 2, lo=lo, hi=hi), tex, weak, (0, 0), kind)


def _random_shape(rng: np.random.Generator, cx: float, cy: float, r: float) -> Shape:
    kind = rng.choice(4, p=[0.35, 0.35, 0.1, 0.2])
    angle = rng.uniform(0, math.pi)
    if kind == 0:
        return Ellipse(cx, cy, r, r * rng.uniform(0.3, 1.0), angle)
    if kind == 1:
        n = int(rng.integers(3, 9))
        ang = np.sort(rng.uniform(0, 2 * math.pi, n))
        rad = r * rng.uniform(0.6, 1.0, n)
        pts = np.stack([cx + rad * np.cos(ang), cy + rad * np.sin(ang)], axis=1).astype(np.float32)
        hull = cv2.convexHull(pts).reshape(-1, 2)
        if len(hull) < 3:
            return Ellipse(cx, cy, r, r * 0.6, angle)
        return ConvexPolygon(tuple((float(x), float(y)) for x, y in hull))
    if kind == 2:
        k = int(rng.integers(4, 8))
        a = rng.uniform(0.2, 0.45)
        return RadialShape(cx, cy, r / (1 + a), ((a, k, rng.uniform(0, 6.3)),), rng.uniform(0.6, 1.0), angle)
    amps = rng.uniform(0, 1, 3) * np.array([0.25, 0.15, 0.1])
    harm = tuple((float(a), j + 2, float(rng.uniform(0, 6.3))) for j, a in enumerate(amps))
    return RadialShape(cx, cy, r / (1 + amps.sum()), harm, rng.uniform(0.5, 1.0), angle)


def _object(rng: np.random.Generator, cfg: ProceduralConfig, bg: Surface, pad: int) -> Layer | None:
    h, w = cfg.height, cfg.width
    lo, hi = cfg.disparity_range
    r = min(h, w) * _loguniform(rng, *cfg.object_size)
    cx, cy = rng.uniform(-0.1, 1.1) * w, rng.uniform(-0.1, 1.1) * h
    shape = _random_shape(rng, cx, cy, r)
    bx0, by0, bx1, by1 = shape.bbox()
    # Texture domain: the bbox, clipped to where the layer can be seen (0 <= x_l < W + pad, 0 <= y < H).
    tx0, ty0 = max(0, int(math.floor(bx0)) - 2), max(0, int(math.floor(by0)) - 2)
    tx1, ty1 = min(w + pad, int(math.ceil(bx1)) + 3), min(h, int(math.ceil(by1)) + 3)
    if tx1 - tx0 < 2 or ty1 - ty0 < 2:
        return None

    d_bg = float(bg(np.float32(np.clip(cx, 0, w - 1)), np.float32(np.clip(cy, 0, h - 1))))
    d_c = d_bg + max(0.3, rng.uniform() ** 1.7 * (hi - d_bg))
    d_c = float(np.clip(d_c, lo, hi))
    # Largest offset from the surface origin (cx, cy) within the box, plus a margin: the slope bound
    # below holds on all of it (polygon boxes need not be centred on cx, cy).
    ext = max(abs(bx0 - cx), abs(bx1 - cx), abs(by0 - cy), abs(by1 - cy)) + 4
    budget = cfg.max_slope * rng.uniform(0.0, 1.0)
    quad = rng.uniform(0.3, 0.8) if rng.uniform() < cfg.curved_prob else 0.0
    lin = min(budget * (1 - quad), 0.5 * d_c / ext)  # relative variation stays plausible for far objects
    a = rng.uniform(0, 2 * math.pi)
    gx, gy = lin * math.cos(a), lin * math.sin(a)
    kxx = kxy = kyy = 0.0
    if quad:
        # |dd/dx| <= |gx| + 2|kxx| ext + |kxy| ext <= max_slope on the whole box.
        q = budget * quad
        kxx = rng.uniform(-1, 1) * 0.6 * q / (2 * ext)
        kxy = rng.uniform(-1, 1) * 0.4 * q / ext
        kyy = rng.uniform(-1, 1) * q / (2 * ext)
    surf = Surface(d_c, gx, gy, cx, cy, kxx, kxy, kyy, lo=lo, hi=hi)
    # Keep the surface inside the disparity range over the box: scale the variation, then shift.
    xs = np.linspace(bx0, bx1, 9, dtype=np.float32)[None, :]
    ys = np.linspace(by0, by1, 9, dtype=np.float32)[:, None]
    raw = replace(surf, lo=-math.inf, hi=math.inf)(xs, ys)
    span, room = float(raw.max() - raw.min()), 0.95 * (hi - lo)
    f = min(1.0, room / span) if span > 0 else 1.0
    surf = replace(surf, gx=gx * f, gy=gy * f, kxx=kxx * f, kxy=kxy * f, kyy=kyy * f)
    raw = d_c + (raw - d_c) * f
    shift = max(0.0, lo - float(raw.min())) - max(0.0, float(raw.max()) - hi)
    surf = replace(surf, c=d_c + shift)

    kind = _pick_kind(rng, cfg, background=False)
    tex, weak = make_texture(kind, ty1 - ty0, tx1 - tx0, rng, blur=cfg.texture_blur,
                             weak_patch_prob=cfg.weak_patch_prob)
    return Layer(shape, surf, tex, weak, (tx0, ty0), kind)


def sample_scene(rng: np.random.Generator, cfg: ProceduralConfig) -> list[Layer]:
    """Draw a random scene: the background layer first, then the foreground objects.

    Args:
        rng: randomness.
        cfg: generator configuration.

    Returns:
        Layers for :func:`render_layers`.
    """
    # x_l = x_r + d <= W - 1 + d_max: the right view sees this far to the right of the left image.
    pad = int(math.ceil(cfg.disparity_range[1])) + 4
    layers = [_background(rng, cfg, pad)]
    for _ in range(int(rng.integers(cfg.objects[0], cfg.objects[1] + 1))):
        obj = _object(rng, cfg, layers[0].surface, pad)
        if obj is not None:
            layers.append(obj)
    return layers


def _highlights(rng: np.random.Generator, cfg: ProceduralConfig) -> tuple[np.ndarray, np.ndarray] | None:
    """Specular-like highlights: one intensity map per view, at the SAME image position in both.

    A surface highlight moves with the viewpoint, not with the surface, so it breaks brightness
    constancy between the views; the intensity also differs a little per view.
    """
    if rng.uniform() >= cfg.highlight_prob:
        return None
    h, w = cfg.height, cfg.width
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float32)
    hl = np.zeros((h, w), np.float32)
    hr = np.zeros((h, w), np.float32)
    for _ in range(int(rng.integers(1, 4))):
        cx, cy = rng.uniform(0, w), rng.uniform(0, h)
        sx = rng.uniform(3, 0.08 * w)
        sy = sx * rng.uniform(0.4, 1.0)
        peak = rng.uniform(60, 200)
        blob = np.exp(-0.5 * (((xs - cx) / sx) ** 2 + ((ys - cy) / sy) ** 2)).astype(np.float32)
        hl += np.float32(peak * rng.uniform(0.8, 1.2)) * blob
        hr += np.float32(peak * rng.uniform(0.8, 1.2)) * blob
    return hl, hr


# ---- public generator API -------------------------------------------------------------------------


def generate_pair(seed: int, cfg: ProceduralConfig = ProceduralConfig()) -> StereoSample:
    """Generate one rectified stereo pair with exact ground truth, deterministic from ``seed``.

    Args:
        seed: non-negative integer; training must use seeds below ``VAL_SEED_OFFSET``.
        cfg: generator configuration.

    Returns:
        A :class:`StereoSample` named ``procedural_<seed>``: left/right (H, W, 3) uint8 BGR, disparity
        (H, W) float32, valid (all True: the ground truth is defined everywhere), noc (visible in both
        views), and ``extra`` with ``weak`` (H, W) bool (weakly matchable on purpose: textureless,
        periodic, or under a highlight), ``highlight`` (H, W) bool (brightness constancy broken by a
        highlight in either view), ``seed`` and ``kinds`` (texture kind of each layer).

    Raises:
        ValueError: negative seed.
    """
    if seed < 0:
        raise ValueError(f"seed must be non-negative, got {seed}")
    scene_ss, aug_ss, light_ss = np.random.SeedSequence(int(seed)).spawn(3)
    layers = sample_scene(np.random.default_rng(scene_ss), cfg)
    r = render_layers(layers, cfg.height, cfg.width, iters=cfg.fixed_point_iters)
    left, right = r.left, r.right

    highlight = np.zeros_like(r.weak)
    lights = _highlights(np.random.default_rng(light_ss), cfg)
    if lights is not None:
        hl, hr = lights
        tint = np.float32([1.0, 1.0, 1.0])
        left = left + hl[..., None] * tint
        right = right + hr[..., None] * tint
        # A left pixel is affected if its own highlight or the one at its match x - d is visible.
        map_x = np.arange(cfg.width, dtype=np.float32)[None, :] - r.disparity
        map_y = np.broadcast_to(np.arange(cfg.height, dtype=np.float32)[:, None], map_x.shape)
        hr_at_match = cv2.remap(hr, map_x, np.ascontiguousarray(map_y), cv2.INTER_LINEAR,
                                borderMode=cv2.BORDER_CONSTANT, borderValue=0)
        highlight = (hl > 2.0) | (hr_at_match > 2.0)

    if cfg.augment:
        left8, right8 = augment_pair(left, right, np.random.default_rng(aug_ss), cfg.augmentation)
    else:
        left8, right8 = to_uint8(left), to_uint8(right)
    return StereoSample(
        name=f"procedural_{seed}", left=left8, right=right8, disparity=r.disparity,
        valid=np.ones(r.disparity.shape, bool), noc=r.noc,
        extra={"weak": r.weak | highlight, "highlight": highlight, "seed": int(seed),
               "kinds": [layer.kind for layer in layers]})


# ---- fixed splits ---------------------------------------------------------------------------------


def split_seeds(split: str, n: int, start: int = 0) -> list[int]:
    """Seeds of a split.

    Args:
        split: ``"val"`` (seeds ``VAL_SEED_OFFSET + start + i``) or ``"train"`` (``start + i``, all below
            ``VAL_SEED_OFFSET``).
        n: number of seeds.
        start: index of the first seed.

    Raises:
        ValueError: unknown split, negative n/start, or training seeds reaching the validation range.
    """
    if n < 0 or start < 0:
        raise ValueError(f"n and start must be non-negative, got n={n}, start={start}")
    if split == "val":
        return [VAL_SEED_OFFSET + start + i for i in range(n)]
    if split == "train":
        if start + n > VAL_SEED_OFFSET:
            raise ValueError(f"training seeds must stay below {VAL_SEED_OFFSET} (validation seeds), "
                             f"got start={start}, n={n}")
        return [start + i for i in range(n)]
    raise ValueError(f"unknown split {split!r}; expected 'val' or 'train'")


def is_validation_seed(seed: int) -> bool:
    """Whether ``seed`` belongs to the fixed validation range (never train on it)."""
    return seed >= VAL_SEED_OFFSET


class ProceduralSplit:
    """A lazily generated dataset of procedural pairs (same interface as the real-data readers).

    Args:
        split: ``"val"`` or ``"train"``.
        n: number of pairs.
        cfg: generator configuration.
        start: index of the first seed (see :func:`split_seeds`).
    """

    kind = "procedural"

    def __init__(self, split: str = "val", n: int = 100, cfg: ProceduralConfig = ProceduralConfig(),
                 start: int = 0) -> None:
        self.split = split
        self.cfg = cfg
        self.seeds = split_seeds(split, n, start)
        self.names = [f"{i:06d}" for i in range(start, start + n)]
        self.root: Path | None = None

    def __len__(self) -> int:
        return len(self.seeds)

    def __getitem__(self, i: int) -> StereoSample:
        if not -len(self) <= i < len(self):
            raise IndexError(f"index {i} out of range for {len(self)} pairs")
        sample = generate_pair(self.seeds[i], self.cfg)
        sample.name = self.names[i]
        return sample


def _write_png(path: Path, img: np.ndarray) -> None:
    with atomic_path(path) as tmp:
        if not cv2.imwrite(str(tmp), img):
            raise OutputError(f"cannot write {path}")


def write_procedural_split(root: str | Path, n: int, split: str = "val",
                           cfg: ProceduralConfig = ProceduralConfig(), *, start: int = 0) -> Path:
    """Write a split to a folder that people can inspect and ``dsm eval`` can read.

    Layout: ``left/NNNNNN.png``, ``right/NNNNNN.png`` (8-bit BGR), ``disparity/NNNNNN.pfm`` (float32),
    ``noc/NNNNNN.png`` and ``weak/NNNNNN.png`` (uint8, 0 or 255), and ``procedural.json`` (format tag,
    config, split, names and seeds), which is written last so its presence marks a complete folder.
    ``NNNNNN`` is the index ``start + i``. Every file is written atomically.

    Args:
        root: output folder (created if needed).
        n: number of pairs.
        split: ``"val"`` or ``"train"``.
        cfg: generator configuration.
        start: index of the first seed.

    Returns:
        ``root`` as a Path.

    Raises:
        OutputError: a file cannot be written.
        ValueError: bad split or seed range.
    """
    root = Path(root)
    data = ProceduralSplit(split, n, cfg, start)
    try:
        for sub in ("left", "right", "disparity", "noc", "weak"):
            (root / sub).mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"cannot create {root}: {exc.strerror or exc}") from exc
    for i in range(len(data)):
        s = data[i]
        _write_png(root / "left" / f"{s.name}.png", s.left)
        _write_png(root / "right" / f"{s.name}.png", s.right)
        write_pfm(root / "disparity" / f"{s.name}.pfm", s.disparity)
        _write_png(root / "noc" / f"{s.name}.png", s.noc.astype(np.uint8) * 255)
        _write_png(root / "weak" / f"{s.name}.png", s.extra["weak"].astype(np.uint8) * 255)
        logger.debug("wrote %s (seed %d)", s.name, data.seeds[i])
    meta = {"format": FORMAT_TAG, "version": 1, "split": split, "config": cfg.to_dict(),
            "names": data.names, "seeds": data.seeds}
    write_bytes(root / META_FILE, (json.dumps(meta, indent=1) + "\n").encode())
    logger.info("wrote %d procedural %s pairs to %s", len(data), split, root)
    return root
