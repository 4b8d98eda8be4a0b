"""Photometric, left/right-asymmetric augmentation of a rectified stereo pair (numpy + OpenCV only).

Real stereo rigs have two sensors with slightly different gain, offset, response curve, colour balance,
noise and focus; lossy compression adds block artefacts. Training only on photometrically identical views
teaches a network that exact colour equality means a match, which fails on real data, so every transform
here has a shared part (both views) and a per-view part (asymmetric). Geometry is never changed, so the
ground truth of the pair stays exact.

All randomness comes from the ``numpy.random.Generator`` passed in, so a pair is deterministic from its
seed; the procedural generator hands this module its own child generator (see ``procedural.py``).
"""

from __future__ import annotations

import logging
from dataclasses import asdict, dataclass
from typing import Any

import cv2
import numpy as np

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class AugmentConfig:
    """Ranges of the photometric augmentation. Ranges are (low, high), drawn uniformly.

    Attributes:
        gain: multiplicative gain shared by both views.
        gain_asym: per-view relative gain difference, each view gets ``1 + U(-a, a)`` on top.
        bias: additive offset (grey levels) shared by both views.
        bias_asym: per-view additive offset on top, ``U(-a, a)``.
        gamma: response-curve exponent shared by both views (applied to values in [0, 1]).
        gamma_asym: per-view relative gamma difference.
        color_shift: per-view, per-channel gain ``1 + U(-a, a)`` (white-balance difference).
        noise_sigma: per-view sensor-noise level (grey levels), drawn per view: Gaussian luminance
            noise of this standard deviation plus per-channel uniform noise of half of it.
        blur_prob: probability, per view, of a slight Gaussian blur (defocus).
        blur_sigma: blur standard deviation in px.
        jpeg_prob: probability, per view, of a JPEG round trip (quantisation artefacts).
        jpeg_quality: JPEG quality range (integers).
    """

    gain: tuple[float, float] = (0.75, 1.25)
    gain_asym: float = 0.1
    bias: tuple[float, float] = (-20.0, 20.0)
    bias_asym: float = 8.0
    gamma: tuple[float, float] = (0.8, 1.25)
    gamma_asym: float = 0.08
    color_shift: float = 0.06
    noise_sigma: tuple[float, float] = (0.0, 4.0)
    blur_prob: float = 0.3
    blur_sigma: tuple[float, float] = (0.3, 1.0)
    jpeg_prob: float = 0.15
    jpeg_quality: tuple[int, int] = (60, 95)

    def __post_init__(self) -> None:
        for name in ("gain", "bias", "gamma", "noise_sigma", "blur_sigma", "jpeg_quality"):
            lo, hi = getattr(self, name)
            if lo > hi:
                raise ValueError(f"AugmentConfig.{name}: low {lo} > high {hi}")
        if self.gain[0] <= 0 or self.gamma[0] <= 0:
            raise ValueError("AugmentConfig: gain and gamma must be positive")
        for name in ("blur_prob", "jpeg_prob"):
            p = getattr(self, name)
            if not 0.0 <= p <= 1.0:
                raise ValueError(f"AugmentConfig.{name} must be a probability, got {p}")
        if not 1 <= self.jpeg_quality[0] <= self.jpeg_quality[1] <= 100:
            raise ValueError(f"AugmentConfig.jpeg_quality must lie in [1, 100], got {self.jpeg_quality}")

    def to_dict(self) -> dict[str, Any]:
        """Return a JSON-serialisable dict (tuples become lists)."""
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> AugmentConfig:
        """Build a config from :meth:`to_dict` output (lists become tuples).

        Raises:
            ValueError: unknown keys or invalid values.
        """
        check_keys(cls, data)
        return cls(**{k: tuple(v) if isinstance(v, list) else v for k, v in data.items()})


def check_keys(cls: type, data: dict[str, Any]) -> None:
    """Refuse keys of ``data`` that are not fields of the dataclass ``cls`` (a config read back from JSON).

    Raises:
        ValueError: unknown keys.
    """
    unknown = set(data) - set(cls.__dataclass_fields__)
    if unknown:
        raise ValueError(f"unknown {cls.__name__} keys: {sorted(unknown)}")


def to_uint8(img: np.ndarray) -> np.ndarray:
    """Round a float image to uint8, saturating at 0 and 255 (OpenCV's saturate_cast, one pass)."""
    return cv2.multiply(np.asarray(img, dtype=np.float32), 1.0, dtype=cv2.CV_8U)


def _view_params(rng: np.random.Generator, cfg: AugmentConfig, shared: dict[str, float]) -> dict[str, Any]:
    """Draw one view's parameters: the shared values perturbed by the per-view asymmetry."""
    blur = rng.uniform(*cfg.blur_sigma) if rng.uniform() < cfg.blur_prob else 0.0
    jpeg = int(rng.integers(cfg.jpeg_quality[0], cfg.jpeg_quality[1] + 1)) if rng.uniform() < cfg.jpeg_prob else 0
    return {
        "gain": shared["gain"] * (1.0 + rng.uniform(-cfg.gain_asym, cfg.gain_asym)),
        "bias": shared["bias"] + rng.uniform(-cfg.bias_asym, cfg.bias_asym),
        "gamma": shared["gamma"] * (1.0 + rng.uniform(-cfg.gamma_asym, cfg.gamma_asym)),
        "color": 1.0 + rng.uniform(-cfg.color_shift, cfg.color_shift, size=3),
        "noise": rng.uniform(*cfg.noise_sigma),
        "blur": blur,
        "jpeg": jpeg,
    }


def _apply_view(img: np.ndarray, p: dict[str, Any], rng: np.random.Generator) -> np.ndarray:
    """Apply one view's transforms to an image with values 0..255 and return uint8 (H, W, 3)."""
    img8 = img if img.dtype == np.uint8 else to_uint8(img)
    # Gamma, gain, white balance and bias act per value and channel: one 256-entry table per channel
    # (cv2.LUT) is several times faster than evaluating the power function per pixel.
    levels = np.arange(256, dtype=np.float64) / 255.0
    lut = (levels[:, None] ** p["gamma"]) * (255.0 * p["gain"]) * p["color"][None, :] + p["bias"]
    x = cv2.LUT(img8, lut.astype(np.float32).reshape(1, 256, 3))
    if p["blur"] > 0:
        x = cv2.GaussianBlur(x, (0, 0), sigmaX=p["blur"], borderType=cv2.BORDER_REFLECT)
    if p["noise"] > 0:
        # Luminance noise shared by the channels (as after demosaicing) plus weaker per-channel noise;
        # uniform draws are ~4x cheaper than normal ones and the network cannot tell the shape apart.
        h, w = x.shape[:2]
        sigma = np.float32(p["noise"])
        x += (rng.standard_normal((h, w, 1), dtype=np.float32) * sigma)
        x += (rng.random(x.shape, dtype=np.float32) - np.float32(0.5)) * (sigma * np.float32(0.5 * 12 ** 0.5))
    out = to_uint8(x)
    if p["jpeg"]:
        ok, buf = cv2.imencode(".jpg", out, [cv2.IMWRITE_JPEG_QUALITY, p["jpeg"]])
        if ok:  # the encoder is always present in opencv-python; a failure just skips the step
            out = cv2.imdecode(buf, cv2.IMREAD_COLOR)
        else:
            logger.debug("JPEG encode failed; skipping quantisation")
    return out


def augment_pair(left: np.ndarray, right: np.ndarray, rng: np.random.Generator,
                 cfg: AugmentConfig = AugmentConfig()) -> tuple[np.ndarray, np.ndarray]:
    """Augment a stereo pair photometrically, differently in each view.

    Args:
        left: (H, W, 3) float or uint8 image, values 0..255.
        right: (H, W, 3) float or uint8 image, values 0..255.
        rng: source of all randomness (the same generator state gives the same result).
        cfg: augmentation ranges.

    Returns:
        (left, right) as (H, W, 3) uint8.
    """
    if left.shape != right.shape or left.ndim != 3 or left.shape[2] != 3:
        raise ValueError(f"augment_pair needs two (H, W, 3) images of one shape, got {left.shape}, {right.shape}")
    shared = {"gain": rng.uniform(*cfg.gain), "bias": rng.uniform(*cfg.bias), "gamma": rng.uniform(*cfg.gamma)}
    p_left = _view_params(rng, cfg, shared)
    p_right = _view_params(rng, cfg, shared)
    logger.debug("augment left=%s right=%s", p_left, p_right)
    return _apply_view(left, p_left, rng), _apply_view(right, p_right, rng)
