"""The generator's configuration and the seed ranges and file names of its splits."""

from __future__ import annotations

import logging
from dataclasses import asdict, dataclass, field
from typing import Any

from ..augment import AugmentConfig, check_keys

logger = logging.getLogger(__name__)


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
        check_keys(cls, data)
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
