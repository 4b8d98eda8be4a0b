"""Textures in left-view coordinates: fractal noise, stripes, x-periodic patterns, checkers, shapes, gradients,
flat colour and scikit-image's photographs, with weakly matchable patches."""

from __future__ import annotations

import functools
import importlib
import logging
import math

import cv2
import numpy as np

from .config import TEXTURE_KINDS

logger = logging.getLogger(__name__)

#: scikit-image's bundled colour/grey photographs used as textures. Its Middlebury "motorcycle" stereo pair
#: is deliberately absent: it is our held-out real-image check.
_SKIMAGE_IMAGES = ("astronaut", "chelsea", "coffee", "rocket", "immunohistochemistry", "hubble_deep_field",
                   "brick", "grass", "gravel", "camera", "retina", "colorwheel")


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
