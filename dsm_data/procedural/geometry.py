"""Disparity surfaces (planar or quadratic, in left-view coordinates) and the shapes that mask them."""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np

logger = logging.getLogger(__name__)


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
