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

Modules: :mod:`.config` (``ProceduralConfig``, seed ranges, file names), :mod:`.geometry` (surfaces and
shapes), :mod:`.render` (the two views and their ground truth), :mod:`.textures`, :mod:`.scene` (random
scenes, highlights) and :mod:`.generator` (``generate_pair``, fixed splits, splits on disk).

Seeds: validation uses ``VAL_SEED_OFFSET + i`` (1_000_000 + i) and must never be trained on; training
may use any seed below ``VAL_SEED_OFFSET``.
"""

from .config import FORMAT_TAG, META_FILE, TEXTURE_KINDS, VAL_SEED_OFFSET, WEAK_KINDS, ProceduralConfig
from .generator import ProceduralSplit, generate_pair, is_validation_seed, split_seeds, write_procedural_split
from .geometry import ConvexPolygon, Ellipse, FullFrame, RadialShape, Shape, Surface
from .render import Layer, RenderedPair, render_layers
from .scene import sample_highlights, sample_scene
from .textures import fractal_noise, make_texture

__all__ = ["FORMAT_TAG", "META_FILE", "TEXTURE_KINDS", "VAL_SEED_OFFSET", "WEAK_KINDS", "ConvexPolygon", "Ellipse",
           "FullFrame", "Layer", "ProceduralConfig", "ProceduralSplit", "RadialShape", "RenderedPair", "Shape",
           "Surface", "fractal_noise", "generate_pair", "is_validation_seed", "make_texture", "render_layers",
           "sample_highlights", "sample_scene", "split_seeds", "write_procedural_split"]
