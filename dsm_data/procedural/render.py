"""Exact rendering of a layered scene into both views by inverse mapping, with correct occlusion."""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from typing import Sequence

import cv2
import numpy as np

from .geometry import Shape, Surface

logger = logging.getLogger(__name__)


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
