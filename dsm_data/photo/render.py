"""The right view of a planar scene: exact inverse mapping per plane, nearest surface wins.

For a plane ``d = a + bx * x + by * y`` a right pixel ``(xr, y)`` shows the left point with
``x - d(x, y) = xr``, i.e. ``x = (xr + a + by * y) / (1 - bx)``. Each segment's plane is inverted over the
right image, kept where the source point falls inside the segment, and a z-buffer keeps the largest
disparity (the nearest surface), so occlusions are exact. Right pixels that no segment reaches are seen
only by the right camera (disocclusions and the band entering from the right edge); they are filled from
another photograph, colour-matched to the scene, as Watson et al. do.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import cv2
import numpy as np

from .scene import PlanarScene

if TYPE_CHECKING:
    from .thin import ThinLayer

#: Slopes bx are kept below this so the mapping x -> x - d stays monotonic (bx < 1 always holds for
#: the scene generator's slopes, |bx| <= 0.12).
MAX_BX = 0.9
#: A left pixel counts as visible in the right view when the surface shown at its match differs from its
#: own disparity by at most this much (px).
OCCLUSION_TOLERANCE = 0.5


@dataclass(frozen=True)
class RenderedRight:
    """The right view and what is known about it.

    Attributes:
        right: (H, W, 3) uint8 right view.
        zbuffer: (H, W) float32 disparity of the surface seen at each right pixel, -1 where none.
        filled: (H, W) bool, right pixels filled from the other photograph.
        noc: (H, W) bool, left pixels visible in the right view (inside it and not occluded).
        disparity: (H, W) float32 left-view disparity of the scene (its ground truth).
    """

    right: np.ndarray
    zbuffer: np.ndarray
    filled: np.ndarray
    noc: np.ndarray
    disparity: np.ndarray


def render_right(left: np.ndarray, scene: PlanarScene, fill: np.ndarray,
                 fine: tuple[np.ndarray, np.ndarray] | None = None) -> RenderedRight:
    """Render the right view of ``scene`` whose left view is ``left``.

    Args:
        left: (H, W, 3) uint8 left view.
        scene: labels and planes of the left view.
        fill: (H, W, 3) uint8 image for right-only pixels.
        fine: optional ``(left, fill)`` at k times the pair's size (k an integer >= 2), the same crops sampled
            finer. The right view is then rendered at that size and both views are shrunk by pixel area, as a
            sensor integrates light over its pixels. Without it the right view is a bilinear resampling of the
            sharp left view: softer than the left by an amount that depends on each pixel's sub-pixel
            disparity, a cue real pairs do not have (see ``supersampled``).

    Returns:
        the rendered right view; with ``fine``, its ``right`` is the shrunk fine rendering (the left view to
        pair with it is ``shrink(fine[0], k)``).

    Raises:
        ValueError: shapes differ, or a plane's x slope is too steep to invert.
    """
    h, w = scene.labels.shape
    if left.shape[:2] != (h, w) or fill.shape[:2] != (h, w):
        raise ValueError(f"left {left.shape}, fill {fill.shape} and labels {scene.labels.shape} differ")
    if np.any(scene.planes[:, 1] >= MAX_BX):
        raise ValueError(f"plane x slopes must stay below {MAX_BX}")
    zbuf, src_x = inverse_map(scene.labels, scene.planes)
    covered = zbuf >= 0
    if fine is None:
        right = _resampled(left, src_x, covered, fill)
    else:
        k = _fine_factor(fine, (h, w))
        fine_scene = supersampled(scene, k)
        zbuf_f, src_f = inverse_map(fine_scene.labels, fine_scene.planes)
        right = shrink(_resampled(fine[0], src_f, zbuf_f >= 0, fine[1]), k)
    disparity = scene.disparity()
    return RenderedRight(right=right, zbuffer=zbuf, filled=~covered, noc=visible_in_right(disparity, zbuf),
                         disparity=disparity)


def _resampled(left: np.ndarray, src_x: np.ndarray, covered: np.ndarray, fill: np.ndarray) -> np.ndarray:
    h, w = src_x.shape
    map_y = np.repeat(np.arange(h, dtype=np.float32)[:, None], w, axis=1)
    right = cv2.remap(left, src_x, map_y, interpolation=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    right[~covered] = fill[~covered]
    return right


def _fine_factor(fine: tuple[np.ndarray, np.ndarray], hw: tuple[int, int]) -> int:
    h, w = hw
    k = fine[0].shape[0] // h
    if k < 2 or any(img.shape[:2] != (k * h, k * w) for img in fine):
        raise ValueError(f"fine views {[img.shape for img in fine]} are not an integer multiple >= 2 of {hw}")
    return k


def supersampled(scene: PlanarScene, k: int) -> PlanarScene:
    """``scene`` on a grid k times finer: fine pixel X covers pair pixel x = (X - (k - 1) / 2) / k, so the plane
    ``d = a + bx x + by y`` (pair px) becomes ``D = k a - (k - 1) / 2 (bx + by) + bx X + by Y`` (fine px)."""
    labels = np.repeat(np.repeat(scene.labels, k, axis=0), k, axis=1)
    a, bx, by = scene.planes[:, 0], scene.planes[:, 1], scene.planes[:, 2]
    planes = np.stack([k * a - 0.5 * (k - 1) * (bx + by), bx, by], axis=1)
    return PlanarScene(labels=labels, planes=planes)


def shrink(image: np.ndarray, k: int) -> np.ndarray:
    """``image`` shrunk k times by pixel area (each output pixel the mean of a k x k block)."""
    h, w = image.shape[0] // k, image.shape[1] // k
    return cv2.resize(image, (w, h), interpolation=cv2.INTER_AREA)


def inverse_map(labels: np.ndarray, planes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For each right pixel, the disparity of the nearest labelled plane it sees (-1: none) and that point's
    left column (see the module docstring). Labels below 0 belong to no plane."""
    h, w = labels.shape
    zbuf = np.full((h, w), -1.0, np.float32)
    src_x = np.zeros((h, w), np.float32)
    ys_full = np.arange(h, dtype=np.float64)[:, None]
    xr_full = np.arange(w, dtype=np.float64)[None, :]
    n = len(planes)
    # Rows each segment spans, so a plane is inverted only over its own band of rows.
    rows, cols = np.nonzero(labels >= 0)
    y_lo = np.full(n, h, np.int64)
    y_hi = np.full(n, -1, np.int64)
    lab = labels[rows, cols]
    np.minimum.at(y_lo, lab, rows)
    np.maximum.at(y_hi, lab, rows)
    for i, (a, bx, by) in enumerate(planes):
        if y_hi[i] < 0:
            continue
        y0, y1 = int(y_lo[i]), int(y_hi[i]) + 1
        ys = ys_full[y0:y1]
        x = (xr_full + a + by * ys) / (1.0 - bx)  # source column in the left view, (y1-y0, W)
        xi = np.rint(x).astype(np.int64)
        inside = (xi >= 0) & (xi < w)
        xi_c = np.clip(xi, 0, w - 1)
        hit = inside & (labels[np.arange(y0, y1)[:, None], xi_c] == i)
        d = (a + bx * x + by * ys).astype(np.float32)
        win = hit & (d > zbuf[y0:y1])
        zbuf[y0:y1][win] = d[win]
        src_x[y0:y1][win] = x[win].astype(np.float32)
    return zbuf, src_x


def render_right_layered(photo: np.ndarray, scene: PlanarScene, fill: np.ndarray, layer: "ThinLayer",
                         fine: tuple[np.ndarray, np.ndarray] | None = None) -> tuple[np.ndarray, RenderedRight]:
    """The pair of ``scene`` over ``photo`` with a thin layer in front (``thin.py``).

    The base scene is rendered from the unpainted photograph, so the right view sees the photograph's own
    background between the structures; the structures are rendered over it where they are nearer (nearest
    neighbour: a 1-px bar stays 1 px wide and takes no colour from beside it). ``fine`` is as in
    ``render_right``, for the base scene only.

    Returns:
        the left view (the photograph with the structures painted on) and the rendered right view, whose
        ``disparity`` is the structures' where they are and the scene's elsewhere.
    """
    base = render_right(photo, scene, fill, fine)
    if len(layer.planes) and np.any(layer.planes[:, 1] >= MAX_BX):
        raise ValueError(f"plane x slopes must stay below {MAX_BX}")
    z_t, src_t = inverse_map(layer.labels, layer.planes)
    mask = layer.mask
    left = np.where(mask[..., None], layer.texture, photo)
    h, w = mask.shape
    map_y = np.repeat(np.arange(h, dtype=np.float32)[:, None], w, axis=1)
    seen = cv2.remap(layer.texture, src_t, map_y, interpolation=cv2.INTER_NEAREST, borderMode=cv2.BORDER_REPLICATE)
    win = z_t > base.zbuffer
    right = base.right.copy()
    right[win] = seen[win]
    zbuf = np.maximum(base.zbuffer, z_t)
    disparity = np.where(mask, layer.disparity(), base.disparity).astype(np.float32)
    return left, RenderedRight(right=right, zbuffer=zbuf, filled=base.filled & ~win,
                               noc=visible_in_right(disparity, zbuf), disparity=disparity)


def visible_in_right(disparity: np.ndarray, zbuffer: np.ndarray) -> np.ndarray:
    """Left pixels whose match ``x - d`` lies inside the right view and shows their own surface (not a
    nearer one, which occludes them, nor a farther one, which happens at a few segment-edge pixels where
    the rounding of the inverse mapping misses their segment)."""
    h, w = disparity.shape
    xr = np.arange(w, dtype=np.float32)[None, :] - disparity
    xi = np.rint(xr).astype(np.int64)
    inside = (xi >= 0) & (xi < w)
    seen = zbuffer[np.arange(h)[:, None], np.clip(xi, 0, w - 1)]
    return inside & (np.abs(seen - disparity) <= OCCLUSION_TOLERANCE)


def colour_matched(fill: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """``fill`` with each channel's mean and standard deviation moved to those of ``reference``."""
    f = fill.astype(np.float32)
    r = reference.astype(np.float32)
    fm, fs = f.mean(axis=(0, 1)), f.std(axis=(0, 1)) + 1e-3
    rm, rs = r.mean(axis=(0, 1)), r.std(axis=(0, 1))
    return np.clip((f - fm) / fs * rs + rm, 0, 255).astype(np.uint8)
