"""Random scenes: a slanted background plane, 3-10 foreground objects, and view-dependent highlights."""

from __future__ import annotations

import logging
import math
from dataclasses import replace

import cv2
import numpy as np

from .config import ProceduralConfig, WEAK_KINDS
from .geometry import ConvexPolygon, Ellipse, FullFrame, RadialShape, Shape, Surface
from .render import Layer
from .textures import make_texture

logger = logging.getLogger(__name__)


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


def sample_highlights(rng: np.random.Generator, cfg: ProceduralConfig) -> tuple[np.ndarray, np.ndarray] | None:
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
