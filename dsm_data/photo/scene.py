"""A piecewise-planar disparity over a photograph's own segments (the left view's ground truth).

Watson et al. ("Learning Stereo from Single Images", ECCV 2020) turn single photographs into stereo pairs
with a monocular depth estimate; without one, the disparity here is a set of slanted planes whose
boundaries are the photograph's own segments (Felzenszwalb's graph segmentation), so depth edges fall on
image edges as they do in real scenes. A share of the segments lies on one shared slanted background
plane (a wall or the ground), so not every texture edge is a depth edge.

Disparities are drawn per pair from a range ``[d_min, d_max]`` whose top is log-uniform: small and medium
disparities are covered densely at the crop scale, and large ones up to the model's range still occur
(the disparity distribution is the single most sensitive setting of synthetic training data; see
``shared/GENERALIZATION.md``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


#: Share of the pairs whose background plane is a ground plane (disparity growing downwards).
GROUND_PLANE_PROB = 0.6


@dataclass(frozen=True)
class SceneConfig:
    """How the disparity of a photo-based pair is drawn.

    Attributes:
        max_disparity: the largest disparity of the pair is log-uniform in this (low, high) range, px.
        min_ratio: the smallest disparity is ``U(low, high) * d_max``.
        slope: largest plane slope, px of disparity per px, in x and in y (kept within the pair's range).
        background_share: share of the segments drawn onto the shared background plane, U(low, high).
        seg_scale: Felzenszwalb ``scale`` range (larger: fewer, bigger segments).
        seg_min_size: Felzenszwalb ``min_size`` range, as a share of the image area.
        seg_sigma: Felzenszwalb pre-smoothing.
        max_segments: segments beyond this many (smallest first) join the neighbour they touch most.
    """

    max_disparity: tuple[float, float] = (8.0, 176.0)
    min_ratio: tuple[float, float] = (0.0, 0.45)
    slope: float = 0.12
    background_share: tuple[float, float] = (0.15, 0.5)
    seg_scale: tuple[float, float] = (40.0, 600.0)
    seg_min_size: tuple[float, float] = (0.0004, 0.008)
    seg_sigma: float = 0.8
    max_segments: int = 160


@dataclass(frozen=True)
class PlanarScene:
    """Segment labels and one plane per label: ``d(x, y) = a + bx * x + by * y`` in pixels of the pair.

    Attributes:
        labels: (H, W) int32 segment index per left pixel, 0..n-1.
        planes: (n, 3) float64 rows ``(a, bx, by)``.
    """

    labels: np.ndarray
    planes: np.ndarray

    def disparity(self) -> np.ndarray:
        """The left-view disparity (H, W) float32."""
        h, w = self.labels.shape
        ys, xs = np.mgrid[0:h, 0:w]
        p = self.planes[self.labels]
        return (p[..., 0] + p[..., 1] * xs + p[..., 2] * ys).astype(np.float32)


def segment(image: np.ndarray, rng: np.random.Generator, cfg: SceneConfig) -> np.ndarray:
    """Felzenszwalb segmentation of a BGR image with parameters drawn from ``cfg``; labels 0..n-1."""
    from skimage.segmentation import felzenszwalb  # noqa: PLC0415 (scikit-image: training extra)

    h, w = image.shape[:2]
    scale = float(np.exp(rng.uniform(*np.log(cfg.seg_scale))))
    min_size = int(rng.uniform(*cfg.seg_min_size) * h * w)
    labels = felzenszwalb(image[..., ::-1], scale=scale, sigma=cfg.seg_sigma, min_size=max(min_size, 16))
    labels = _merge_small(labels.astype(np.int32), cfg.max_segments)
    return labels


def _merge_small(labels: np.ndarray, max_segments: int) -> np.ndarray:
    """Relabel to 0..n-1 and merge the smallest segments into a touching neighbour until n <= max."""
    shape = labels.shape
    labels = np.unique(labels, return_inverse=True)[1].reshape(shape).astype(np.int32)
    n = int(labels.max()) + 1
    if n <= max_segments:
        return labels.astype(np.int32)
    sizes = np.bincount(labels.ravel(), minlength=n)
    # Horizontal and vertical neighbour pairs, counted once per boundary pixel.
    a = np.concatenate([labels[:, :-1].ravel(), labels[:-1, :].ravel()])
    b = np.concatenate([labels[:, 1:].ravel(), labels[1:, :].ravel()])
    edge = a != b
    a, b = a[edge], b[edge]
    parent = np.arange(n)
    order = np.argsort(sizes)
    for small in order[: n - max_segments]:
        touching = np.concatenate([b[a == small], a[b == small]])
        if touching.size == 0:
            continue
        target = int(np.bincount(touching).argmax())
        parent[parent == small] = target
        a[a == small] = target
        b[b == small] = target
        keep = a != b
        a, b = a[keep], b[keep]
    _, merged = np.unique(parent[labels], return_inverse=True)
    return merged.reshape(labels.shape).astype(np.int32)


def draw_planes(labels: np.ndarray, rng: np.random.Generator, cfg: SceneConfig) -> np.ndarray:
    """One plane per segment, every disparity of the pair inside ``[d_min, d_max]`` drawn from ``cfg``.

    Returns:
        (n, 3) float64 ``(a, bx, by)`` per segment.
    """
    h, w = labels.shape
    n = int(labels.max()) + 1
    lo, hi = cfg.max_disparity
    d_max = float(np.exp(rng.uniform(np.log(lo), np.log(hi))))
    d_min = d_max * rng.uniform(*cfg.min_ratio)
    span = d_max - d_min
    ys, xs = np.mgrid[0:h, 0:w]
    # Bounding boxes per segment (for keeping each plane inside the range over its own pixels).
    flat = labels.ravel()
    x_lo = np.full(n, w, np.int64); x_hi = np.zeros(n, np.int64)
    y_lo = np.full(n, h, np.int64); y_hi = np.zeros(n, np.int64)
    np.minimum.at(x_lo, flat, xs.ravel()); np.maximum.at(x_hi, flat, xs.ravel())
    np.minimum.at(y_lo, flat, ys.ravel()); np.maximum.at(y_hi, flat, ys.ravel())

    def plane_in_range(x0, x1, y0, y1, lo_d, hi_d, slope, ground=False):
        bx, by = rng.uniform(-slope, slope, size=2)
        if ground:  # a ground plane: disparity grows towards the bottom of the image
            by = abs(by)
        # Shrink the slopes until the plane's spread over the box fits the range.
        spread = abs(bx) * (x1 - x0) + abs(by) * (y1 - y0)
        room = max(hi_d - lo_d, 0.0)
        if spread > room:
            f = room / spread
            bx, by, spread = bx * f, by * f, room
        # The plane's smallest value over the box is drawn in what is left of the range.
        v_min = min(bx * x0, bx * x1) + min(by * y0, by * y1)
        base = rng.uniform(lo_d, hi_d - spread) if hi_d - spread > lo_d else lo_d
        return np.array([base - v_min, bx, by])

    # The background plane covers the whole image, in the lower part of the range (far away).
    bg = plane_in_range(0, w - 1, 0, h - 1, d_min, d_min + span * rng.uniform(0.2, 0.7), cfg.slope,
                        ground=rng.uniform() < GROUND_PLANE_PROB)
    on_background = rng.uniform(size=n) < rng.uniform(*cfg.background_share)
    planes = np.empty((n, 3))
    for i in range(n):
        if on_background[i]:
            planes[i] = bg
        else:
            planes[i] = plane_in_range(x_lo[i], x_hi[i], y_lo[i], y_hi[i], d_min, d_max, cfg.slope)
    return planes


def random_scene(image: np.ndarray, rng: np.random.Generator, cfg: SceneConfig = SceneConfig()) -> PlanarScene:
    """Segment ``image`` and draw one plane per segment."""
    labels = segment(image, rng, cfg)
    return PlanarScene(labels=labels, planes=draw_planes(labels, rng, cfg))
