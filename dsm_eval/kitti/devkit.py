"""KITTI stereo evaluation exactly as the official devkits compute it.

Ported from the KITTI 2015 devkit (``devkit_scene_flow``: ``io_disp.h``, ``evaluate_scene_flow.cpp``;
A. Geiger) and the 2012 devkit (``devkit_stereo_flow``: ``evaluate_stereo.cpp``); see FORMATS §1.4-1.5 and
§2.3. The steps, per image:

1. the result is what the PNG holds (``D_orig``: value / 256, 0 = invalid), so callers evaluate the
   *encoded* prediction (:func:`as_submitted`);
2. invalid result pixels are filled by :func:`interpolate_background` (``D_ipol``);
3. errors are measured on ``D_ipol`` over every GT pixel (and, for the "est" variants, over the GT pixels
   where ``D_orig`` was valid).

2015 counts D1 outliers for background (``obj_map == 0``), foreground and all pixels, against
``disp_noc_0`` and ``disp_occ_0``, and sums the *counts* over the set (pixel-weighted). 2012 computes, per
image, the outlier fractions at 1..5 px and the mean error against ``disp_noc`` and ``disp_occ``, then
takes the *mean over images*.

Floating point: errors are float32 as in the devkit. The devkit accumulates the 2012 average error in a
float32 sum; we sum in float64, which can differ in the 5th significant digit.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field

import numpy as np

# The devkit's invalid marker and background interpolation live in the engine, which fills SGBM's holes the same
# way before the refine graph reads them; re-exported here.
from dsm_infer.classical.fill import INVALID, interpolate_background  # noqa: F401
from dsm_infer.io.disparity_png import decode_disparity, encode_disparity
from dsm_infer.errors import KittiError
from ..metrics import abs_error, d1_outliers

logger = logging.getLogger(__name__)

#: 2012 outlier thresholds (px, strict, absolute only).
THRESHOLDS_2012 = (1, 2, 3, 4, 5)
#: Thresholds shown in the 2012 table (the website shows 2-5 px; 3 px is its default).
TABLE_THRESHOLDS_2012 = (2, 3, 4, 5)


def as_submitted(disparity: np.ndarray, valid: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """What the evaluator reads back from a result PNG: round(d * 256) clipped to [1, 65535], / 256.

    Args:
        disparity: (H, W) predicted disparity in px.
        valid: (H, W) bool, pixels with an estimate (default: every finite, non-negative pixel).

    Returns:
        (disparity float32, valid bool) as decoded from the PNG values.
    """
    return decode_disparity(encode_disparity(disparity, valid))


def _check_size(gt: np.ndarray, est: np.ndarray, name: str) -> None:
    if gt.shape != est.shape:
        # The devkit prints "ERROR: Wrong file size!" and stops.
        raise KittiError(f"{name}: result is {est.shape[1]} x {est.shape[0]} px, ground truth is "
                         f"{gt.shape[1]} x {gt.shape[0]} px")


# ---- KITTI 2015 ------------------------------------------------------------------------------------


_D1_FIELDS = ("errors_bg", "pixels_bg", "errors_bg_est", "pixels_bg_est",
              "errors_fg", "pixels_fg", "errors_fg_est", "pixels_fg_est",
              "errors_all", "pixels_all", "errors_all_est", "pixels_all_est")


@dataclass(frozen=True)
class D1Counts:
    """The 12 counts of ``disparityErrorsOutlier`` (2015) for one GT map, summable over images.

    ``*_est`` counts only pixels where the submitted map itself was valid (``D_orig.isValid``).
    """

    errors_bg: int = 0
    pixels_bg: int = 0
    errors_bg_est: int = 0
    pixels_bg_est: int = 0
    errors_fg: int = 0
    pixels_fg: int = 0
    errors_fg_est: int = 0
    pixels_fg_est: int = 0
    errors_all: int = 0
    pixels_all: int = 0
    errors_all_est: int = 0
    pixels_all_est: int = 0

    def __add__(self, other: D1Counts) -> D1Counts:
        return D1Counts(*(getattr(self, f) + getattr(other, f) for f in _D1_FIELDS))

    def rates(self) -> dict[str, float]:
        """The devkit's stats line, in %: D1-bg, D1-bg-est, D1-fg, D1-fg-est, D1-all, D1-all-est, density.

        Each is ``errors / max(pixels, 1)``; density is ``pixels_all_est / max(pixels_all, 1)``.
        """
        def r(e: int, p: int) -> float:
            return 100.0 * e / max(p, 1)

        return {"D1-bg": r(self.errors_bg, self.pixels_bg), "D1-bg-est": r(self.errors_bg_est, self.pixels_bg_est),
                "D1-fg": r(self.errors_fg, self.pixels_fg), "D1-fg-est": r(self.errors_fg_est, self.pixels_fg_est),
                "D1-all": r(self.errors_all, self.pixels_all),
                "D1-all-est": r(self.errors_all_est, self.pixels_all_est),
                "density": r(self.pixels_all_est, self.pixels_all)}


def d1_counts_2015(gt: np.ndarray, gt_valid: np.ndarray, est_valid: np.ndarray, est_ipol: np.ndarray,
                   foreground: np.ndarray) -> D1Counts:
    """``disparityErrorsOutlier`` of the 2015 devkit for one image and one GT map.

    Args:
        gt: (H, W) GT disparity in px.
        gt_valid: (H, W) bool GT mask.
        est_valid: (H, W) bool, where the submitted map was valid (``D_orig``).
        est_ipol: (H, W) float32 interpolated result (:func:`interpolate_background`).
        foreground: (H, W) bool, ``obj_map > 0``.

    Returns:
        The counts.
    """
    err = d1_outliers(abs_error(est_ipol, gt), gt) & gt_valid
    fg = foreground & gt_valid
    bg = ~foreground & gt_valid
    est = est_valid & gt_valid

    def n(mask: np.ndarray) -> int:
        return int(np.count_nonzero(mask))

    return D1Counts(errors_bg=n(err & bg), pixels_bg=n(bg), errors_bg_est=n(err & bg & est), pixels_bg_est=n(bg & est),
                    errors_fg=n(err & fg), pixels_fg=n(fg), errors_fg_est=n(err & fg & est), pixels_fg_est=n(fg & est),
                    errors_all=n(err), pixels_all=n(gt_valid), errors_all_est=n(err & est), pixels_all_est=n(est))


@dataclass(frozen=True)
class Kitti2015ImageErrors:
    """One image's 2015 counts against the non-occluded and the all-pixel GT."""

    name: str
    noc: D1Counts
    occ: D1Counts


def evaluate_2015_image(name: str, est: np.ndarray, est_valid: np.ndarray, gt_noc: tuple[np.ndarray, np.ndarray],
                        gt_occ: tuple[np.ndarray, np.ndarray], obj_map: np.ndarray) -> Kitti2015ImageErrors:
    """Evaluate one 2015 result as the devkit does (interpolate, then count on noc and occ GT).

    Args:
        name: frame name, for messages.
        est: (H, W) result disparity in px as submitted (see :func:`as_submitted`).
        est_valid: (H, W) bool, the result's valid pixels.
        gt_noc: (disparity, valid) of ``disp_noc_0``.
        gt_occ: (disparity, valid) of ``disp_occ_0``.
        obj_map: (H, W) bool or integer object map (> 0 = foreground).

    Raises:
        KittiError: the result and the GT differ in size.
    """
    for gt, _ in (gt_noc, gt_occ):
        _check_size(gt, est, name)
    fg = np.asarray(obj_map) > 0
    _check_size(gt_occ[0], fg, name + " (obj_map)")
    ipol = interpolate_background(est, est_valid)
    return Kitti2015ImageErrors(name=name, noc=d1_counts_2015(gt_noc[0], gt_noc[1], est_valid, ipol, fg),
                                occ=d1_counts_2015(gt_occ[0], gt_occ[1], est_valid, ipol, fg))


# ---- KITTI 2012 ------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Kitti2012ImageErrors:
    """One image's 2012 errors, as the devkit's per-image vectors.

    Attributes:
        name: frame name.
        noc_out: 11 values: for t = 1..5, [2(t-1)] outlier fraction over all GT pixels, [2(t-1)+1] over
            the estimated GT pixels; [10] density. Fractions in [0, 1], as the devkit.
        occ_out: the same against ``disp_occ``.
        noc_avg: [mean error over all GT pixels, mean error over estimated GT pixels] in px.
        occ_avg: the same against ``disp_occ``.
    """

    name: str
    noc_out: tuple[float, ...]
    occ_out: tuple[float, ...]
    noc_avg: tuple[float, float]
    occ_avg: tuple[float, float]


def outlier_vector_2012(gt: np.ndarray, gt_valid: np.ndarray, est_valid: np.ndarray,
                        est_ipol: np.ndarray, name: str = "") -> tuple[float, ...]:
    """``disparityErrorsOutlier`` of the 2012 devkit (non-reflective variant): the 11-value vector.

    Raises:
        KittiError: the GT has no valid pixel (the devkit stops with "Ground truth defect").
    """
    err = abs_error(est_ipol, gt)[gt_valid]
    est = est_valid[gt_valid]
    n_pix, n_res = err.size, int(np.count_nonzero(est))
    if n_pix == 0:
        raise KittiError(f"{name}: ground truth has no valid pixel")
    out: list[float] = []
    for t in THRESHOLDS_2012:
        bad = err > np.float32(t)
        out.append(np.count_nonzero(bad) / max(n_pix, 1))
        # The devkit leaves the raw count (0 when nothing was estimated) if n_res == 0.
        out.append(np.count_nonzero(bad & est) / n_res if n_res > 0 else 0.0)
    out.append(n_res / max(n_pix, 1))
    return tuple(float(x) for x in out)


def average_vector_2012(gt: np.ndarray, gt_valid: np.ndarray, est_valid: np.ndarray,
                        est_ipol: np.ndarray) -> tuple[float, float]:
    """``disparityErrorsAverage`` of the 2012 devkit: (mean |error| on all GT px, on estimated GT px)."""
    err = abs_error(est_ipol, gt)[gt_valid].astype(np.float64)
    est = est_valid[gt_valid]
    return (float(err.sum() / max(err.size, 1)), float(err[est].sum() / max(int(np.count_nonzero(est)), 1)))


def evaluate_2012_image(name: str, est: np.ndarray, est_valid: np.ndarray, gt_noc: tuple[np.ndarray, np.ndarray],
                        gt_occ: tuple[np.ndarray, np.ndarray]) -> Kitti2012ImageErrors:
    """Evaluate one 2012 result as the devkit does (see :func:`evaluate_2015_image` for the arguments).

    Raises:
        KittiError: size mismatch, or a GT map without any valid pixel.
    """
    for gt, _ in (gt_noc, gt_occ):
        _check_size(gt, est, name)
    ipol = interpolate_background(est, est_valid)
    return Kitti2012ImageErrors(
        name=name,
        noc_out=outlier_vector_2012(gt_noc[0], gt_noc[1], est_valid, ipol, name + " (noc)"),
        occ_out=outlier_vector_2012(gt_occ[0], gt_occ[1], est_valid, ipol, name + " (occ)"),
        noc_avg=average_vector_2012(gt_noc[0], gt_noc[1], est_valid, ipol),
        occ_avg=average_vector_2012(gt_occ[0], gt_occ[1], est_valid, ipol))


# ---- set-level report ------------------------------------------------------------------------------


@dataclass
class DevkitReport:
    """Accumulates per-image devkit errors for one benchmark and reports the set-level numbers.

    2015 sums counts over the images (pixel-weighted); 2012 averages the per-image values (``statMean``).

    Attributes:
        benchmark: ``"2015"`` or ``"2012"``.
        images_2015: per-image 2015 errors, in the order added.
        images_2012: per-image 2012 errors, in the order added.
    """

    benchmark: str
    images_2015: list[Kitti2015ImageErrors] = field(default_factory=list)
    images_2012: list[Kitti2012ImageErrors] = field(default_factory=list)

    def __post_init__(self) -> None:
        if self.benchmark not in ("2015", "2012"):
            raise KittiError(f"unknown KITTI benchmark {self.benchmark!r}")

    @property
    def num_images(self) -> int:
        """Images added so far."""
        return len(self.images_2015) if self.benchmark == "2015" else len(self.images_2012)

    def add(self, name: str, est: np.ndarray, est_valid: np.ndarray, gt_noc: tuple[np.ndarray, np.ndarray],
            gt_occ: tuple[np.ndarray, np.ndarray], obj_map: np.ndarray | None = None) -> None:
        """Evaluate one submitted map (already as decoded from its PNG) and keep its errors.

        Raises:
            KittiError: size mismatch, a 2015 image without ``obj_map``, or empty 2012 GT.
        """
        if self.benchmark == "2015":
            if obj_map is None:
                raise KittiError(f"{name}: KITTI 2015 evaluation needs the obj_map")
            self.images_2015.append(evaluate_2015_image(name, est, est_valid, gt_noc, gt_occ, obj_map))
        else:
            self.images_2012.append(evaluate_2012_image(name, est, est_valid, gt_noc, gt_occ))

    def summary(self) -> dict:
        """Set-level numbers as a JSON-able dict (percentages, except px errors and the image count).

        2015: ``{"noc": {"D1-bg", "D1-bg-est", "D1-fg", "D1-fg-est", "D1-all", "D1-all-est", "density"},
        "occ": {...}}``; "occ" is the ranked "All" column. 2012: ``{"noc": {"out-1".."out-5",
        "out-1-est".."out-5-est", "density", "avg", "avg-est"}, "occ": {...}}``.
        """
        if self.benchmark == "2015":
            noc, occ = D1Counts(), D1Counts()
            for e in self.images_2015:
                noc, occ = noc + e.noc, occ + e.occ
            return {"benchmark": "2015", "images": len(self.images_2015), "aggregation": "pixel-weighted",
                    "noc": noc.rates(), "occ": occ.rates(),
                    "counts": {"noc": _counts_dict(noc), "occ": _counts_dict(occ)}}
        out: dict = {"benchmark": "2012", "images": len(self.images_2012), "aggregation": "mean over images"}
        for region in ("noc", "occ"):
            outs = [getattr(e, f"{region}_out") for e in self.images_2012]
            avgs = [getattr(e, f"{region}_avg") for e in self.images_2012]
            r: dict[str, float | None] = {}
            for i, t in enumerate(THRESHOLDS_2012):
                r[f"out-{t}"] = _mean([100.0 * o[2 * i] for o in outs])
                r[f"out-{t}-est"] = _mean([100.0 * o[2 * i + 1] for o in outs])
            r["density"] = _mean([100.0 * o[10] for o in outs])
            r["avg"] = _mean([a[0] for a in avgs])
            r["avg-est"] = _mean([a[1] for a in avgs])
            out[region] = r
        return out

    def table(self) -> str:
        """A devkit/website-like plain-text table of :meth:`summary`."""
        return format_table(self.summary())


def _counts_dict(c: D1Counts) -> dict[str, int]:
    return {f: getattr(c, f) for f in _D1_FIELDS}


def _mean(values: list[float]) -> float | None:
    return float(np.mean(values)) if values else None


def _fmt(v: float | None, unit: str = "%") -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    return f"{v:.2f} {unit}"


def format_table(summary: dict) -> str:
    """Render a :meth:`DevkitReport.summary` dict as the KITTI website lays it out.

    2015: rows "All" (occ GT) and "Noc", columns D1-bg, D1-fg, D1-all, plus the "est" variants and density.
    2012: rows "Out-Noc"/"Out-All" over the 2-5 px thresholds, then "Avg-Noc"/"Avg-All".
    """
    lines: list[str] = []
    if summary["benchmark"] == "2015":
        lines.append(f"KITTI 2015 stereo, {summary['images']} images (pixel-weighted over the set)")
        lines.append(f"{'':14s}{'D1-bg':>10s}{'D1-fg':>10s}{'D1-all':>10s}{'density':>10s}")
        for label, key, suffix in (("All", "occ", ""), ("Noc", "noc", ""),
                                   ("All (est)", "occ", "-est"), ("Noc (est)", "noc", "-est")):
            r = summary[key]
            dens = _fmt(r["density"]) if not suffix else ""
            lines.append(f"{label:14s}{_fmt(r['D1-bg' + suffix]):>10s}{_fmt(r['D1-fg' + suffix]):>10s}"
                         f"{_fmt(r['D1-all' + suffix]):>10s}{dens:>10s}")
        return "\n".join(lines)
    lines.append(f"KITTI 2012 stereo, {summary['images']} images (mean over images)")
    lines.append(f"{'':12s}" + "".join(f"{f'{t} px':>10s}" for t in TABLE_THRESHOLDS_2012))
    for label, key in (("Out-Noc", "noc"), ("Out-All", "occ")):
        r = summary[key]
        lines.append(f"{label:12s}" + "".join(f"{_fmt(r[f'out-{t}']):>10s}" for t in TABLE_THRESHOLDS_2012))
    lines.append(f"{'Avg-Noc':12s}{_fmt(summary['noc']['avg'], 'px'):>10s}")
    lines.append(f"{'Avg-All':12s}{_fmt(summary['occ']['avg'], 'px'):>10s}")
    lines.append(f"{'Density':12s}{_fmt(summary['occ']['density']):>10s}")
    return "\n".join(lines)
