"""Histograms accumulated over a batch in fixed fine bins, drawn as a standalone SVG figure (no plotting
library: the engine's dependencies stay numpy, onnxruntime, OpenCV and click)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from html import escape

import numpy as np

#: Fine bins: disparity 0..2048 px in 0.25 px steps; depth log-spaced over 1 cm .. 10 km.
DISPARITY_EDGES = np.linspace(0.0, 2048.0, 8193)
DEPTH_EDGES = np.geomspace(0.01, 10_000.0, 2401)
#: Most bars drawn (adjacent fine bins are merged).
MAX_BARS = 60
#: Share of the values left out at each end when the figure's range is chosen.
TRIM = 0.002


@dataclass
class Histogram:
    """Counts of values in fixed bins, accumulated pair by pair.

    Attributes:
        edges: (K + 1,) increasing bin edges.
        label: axis label (quantity and unit).
        log_x: draw the x axis logarithmically (the depth bins are log-spaced).
        counts: (K,) counts so far.
    """

    edges: np.ndarray
    label: str
    log_x: bool = False
    counts: np.ndarray = field(default=None)  # type: ignore[assignment]

    def __post_init__(self) -> None:
        if self.counts is None:
            self.counts = np.zeros(len(self.edges) - 1, np.int64)

    def add(self, values: np.ndarray) -> None:
        """Count the finite ``values`` (outside the edges: dropped)."""
        v = np.asarray(values, dtype=np.float64).ravel()
        self.counts += np.histogram(v[np.isfinite(v)], bins=self.edges)[0]

    @property
    def total(self) -> int:
        return int(self.counts.sum())

    def bars(self) -> tuple[np.ndarray, np.ndarray]:
        """(edges, counts) of at most ``MAX_BARS`` bars over the occupied range (trimmed by ``TRIM``)."""
        c = self.counts
        if c.sum() == 0:
            return self.edges[:2], np.zeros(1, np.int64)
        cum = np.cumsum(c) / c.sum()
        lo = int(np.searchsorted(cum, TRIM))
        hi = int(np.searchsorted(cum, 1.0 - TRIM)) + 1
        step = max(1, math.ceil((hi - lo) / MAX_BARS))
        starts = np.arange(lo, hi, step)
        return np.append(self.edges[starts], self.edges[hi]), np.add.reduceat(c[lo:hi], starts - lo)


def _ticks(lo: float, hi: float, log: bool) -> list[float]:
    if log:
        out = [m * 10.0 ** e for e in range(math.floor(math.log10(lo)), math.ceil(math.log10(hi)) + 1)
               for m in (1, 2, 5)]
        if sum(lo <= t <= hi for t in out) >= 3:
            return [t for t in out if lo <= t <= hi]
    raw = (hi - lo) / 6  # linear ticks (also for a log axis spanning less than about a decade)
    mag = 10 ** math.floor(math.log10(raw)) if raw > 0 else 1
    step = next(s * mag for s in (1, 2, 2.5, 5, 10) if s * mag >= raw)
    return [float(t) for t in np.arange(math.ceil(lo / step) * step, hi + 1e-9, step)]


def histogram_svg(hist: Histogram, title: str, width: int = 600, height: int = 230) -> str:
    """The histogram as an SVG document (bars, x ticks, the count of values in the title)."""
    edges, counts = hist.bars()
    ml, mr, mt, mb = 50, 15, 28, 42
    pw, ph = width - ml - mr, height - mt - mb
    f = (lambda v: math.log10(v)) if hist.log_x else (lambda v: float(v))
    x0, x1 = f(edges[0]), f(edges[-1])
    sx = (lambda v: ml + (f(v) - x0) / ((x1 - x0) or 1.0) * pw)
    top = max(int(counts.max()), 1)
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
             f'viewBox="0 0 {width} {height}" font-family="sans-serif" font-size="11">',
             '<rect width="100%" height="100%" fill="white"/>',
             f'<text x="{ml}" y="16" font-size="13">{escape(title)} ({hist.total:,} px)</text>']
    for a, b, n in zip(edges[:-1], edges[1:], counts):
        h = ph * n / top
        parts.append(f'<rect x="{sx(a):.1f}" y="{mt + ph - h:.1f}" width="{max(sx(b) - sx(a) - 0.5, 0.5):.1f}" '
                     f'height="{h:.1f}" fill="#3b6fb6"/>')
    parts.append(f'<line x1="{ml}" y1="{mt + ph}" x2="{ml + pw}" y2="{mt + ph}" stroke="black"/>')
    for t in _ticks(float(edges[0]), float(edges[-1]), hist.log_x):
        x = sx(t)
        parts.append(f'<line x1="{x:.1f}" y1="{mt + ph}" x2="{x:.1f}" y2="{mt + ph + 4}" stroke="black"/>')
        parts.append(f'<text x="{x:.1f}" y="{mt + ph + 16}" text-anchor="middle">{t:g}</text>')
    parts.append(f'<text x="{ml + pw / 2}" y="{height - 6}" text-anchor="middle">{escape(hist.label)}</text>')
    parts.append(f'<text x="12" y="{mt + ph / 2}" transform="rotate(-90 12 {mt + ph / 2})" '
                 'text-anchor="middle">pixels</text>')
    parts.append("</svg>")
    return "\n".join(parts) + "\n"
