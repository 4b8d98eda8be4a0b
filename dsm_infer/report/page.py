"""``OUT/index.html``: one sortable row per pair of an output folder, with thumbnails and statistics.

Self-contained and offline: no CDN, no network; the script and style are inline, every image is a relative
file (thumbnails in ``OUT/thumbs/``, links to the full-size outputs next to ``index.html``), so the page
works from ``file://`` and keeps working when OUT is copied elsewhere. Sorting: click a column head; the
order is kept in the address (``index.html#sort=trusted-desc``), so a sorted view can be bookmarked.

Statistics come from the files of each pair (``S_disparity.pfm``, ``S_valid.png``, ``S_depth.pfm``) and
its ``S_info.json`` (input paths, inference time, calibration), so ``dsm report OUT`` rebuilds the page of
any output folder. Thumbnails are rebuilt only when their source is newer.
"""

from __future__ import annotations

import json
import logging
import time
from dataclasses import dataclass
from html import escape
from pathlib import Path
from urllib.parse import quote

import cv2
import numpy as np

from ..io.atomic import write_bytes
from ..errors import DsmError, OutputError
from ..batch.failures import read_failures
from ..io.outputs import SUFFIXES, output_paths
from ..io.disparity_png import read_disparity_png
from ..io.pfm import read_pfm
from ..geometry.rowcheck import WARN_PX as ROW_WARN_PX
from .histogram import DEPTH_EDGES, DISPARITY_EDGES, Histogram, histogram_svg
from .wording import plural

logger = logging.getLogger(__name__)

#: Width in px of the thumbnails.
THUMB_WIDTH = 180
THUMB_DIR = "thumbs"
REPORT_FILE = "index.html"


class ReportError(DsmError):
    """An output folder with nothing to report on."""


@dataclass(frozen=True)
class PairRow:
    """One row of the report.

    Attributes:
        stem: the left image's name without suffix.
        name: the left image's file name (from ``S_info.json``; else the stem).
        thumbs: thumbnail path relative to OUT per kind (``left``, ``disparity``, ``matchability``, ``confidence``
            (a model with a confidence stage), ``valid``),
            None where the source is missing.
        links: full-size file relative to OUT per kind, None where missing.
        median_disparity: px, over the trusted pixels (all finite ones without ``S_valid.png``).
        median_depth: m, over the trusted pixels with a depth; None without ``S_depth.pfm``.
        trusted: share of trusted pixels in %, None without ``S_valid.png``.
        seconds: inference time, None when unknown.
        size: (width, height).
        row_dy: the row check's median |dy| in px (``S_info.json``), None when not measured.
    """

    stem: str
    name: str
    thumbs: dict[str, str | None]
    links: dict[str, str | None]
    median_disparity: float | None
    median_depth: float | None
    trusted: float | None
    seconds: float | None
    size: tuple[int, int]
    row_dy: float | None = None


def _files(out: Path, stem: str) -> dict[str, Path]:
    return output_paths(out, stem, depth=True, confidence=True)


def find_stems(out: Path) -> list[str]:
    """Stems of the pairs in ``out`` (one per ``S_disparity.pfm``, or per ``S_disparity.png`` beside an
    ``S_info.json`` for outputs written with ``--no-pfm``), sorted."""
    stems = set()
    for kind in ("disparity_pfm", "info"):
        suffix = SUFFIXES[kind]
        stems |= {p.name[: -len(suffix)] for p in Path(out).glob("*" + suffix) if not p.name.startswith(".")}
    return sorted(s for s in stems
                  if (Path(out) / f"{s}{SUFFIXES['disparity_pfm']}").is_file()
                  or (Path(out) / f"{s}{SUFFIXES['disparity_png']}").is_file())


def _read_disparity(files: dict[str, Path]) -> np.ndarray:
    """The pair's disparity: the PFM, else (``--no-pfm``) the 16-bit PNG, NaN where it holds no value."""
    if files["disparity_pfm"].is_file():
        return read_pfm(files["disparity_pfm"])
    disparity, valid = read_disparity_png(files["disparity_png"])
    return np.where(valid, disparity, np.nan).astype(np.float32)


def _read_depth(files: dict[str, Path]) -> np.ndarray | None:
    """The pair's depth in metres (0: none): the PFM, else the millimetre PNG; None without either."""
    if files["depth_pfm"].is_file():
        return read_pfm(files["depth_pfm"])
    mm = cv2.imread(str(files["depth_png"]), cv2.IMREAD_UNCHANGED) if files["depth_png"].is_file() else None
    return None if mm is None or mm.dtype != np.uint16 else mm.astype(np.float32) / 1000.0


def _read_info(path: Path) -> dict:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return {}


def _write_image(path: Path, img: np.ndarray) -> None:
    ok, buf = cv2.imencode(path.suffix, img, [cv2.IMWRITE_JPEG_QUALITY, 85] if path.suffix == ".jpg" else [])
    if not ok:
        raise OutputError(f"cannot encode {path}")
    write_bytes(path, buf.tobytes())


def _thumbnail(src: Path | None, dst: Path, overlay: Path | None = None) -> bool:
    """Write a THUMB_WIDTH-wide copy of ``src`` to ``dst`` unless it is up to date; False if ``src`` is missing
    or unreadable. With ``overlay`` (the left image), ``src`` is a mask: the thumbnail shows the left image
    where the mask is set, and where it is not the image darkened to gray under light diagonal hatching
    (:func:`untrusted_overlay`), which no colour of the scene can hide (a red tint vanished on red objects)."""
    if src is None or not src.is_file():
        return False
    if dst.is_file() and dst.stat().st_mtime >= src.stat().st_mtime:
        return True
    img = cv2.imread(str(src), cv2.IMREAD_COLOR)
    if img is None:
        logger.warning("report: cannot read %s", src)
        return False
    h, w = img.shape[:2]
    tw = min(THUMB_WIDTH, w)
    size = (tw, max(1, round(h * tw / w)))
    thumb = cv2.resize(img, size, interpolation=cv2.INTER_AREA)
    base = cv2.imread(str(overlay), cv2.IMREAD_COLOR) if overlay is not None and overlay.is_file() else None
    if base is not None and base.shape[:2] == (h, w):
        base = cv2.resize(base, size, interpolation=cv2.INTER_AREA).astype(np.float32)
        thumb = untrusted_overlay(base, thumb[..., 0].astype(np.float32) / 255.0)
    _write_image(dst, thumb)
    return True


#: Untrusted pixels in the trusted-pixels thumbnail: gray at this share of their brightness, and every
#: HATCH_PERIOD-th diagonal (HATCH_WIDTH px wide) drawn at HATCH_LEVEL.
UNTRUSTED_DIM, HATCH_PERIOD, HATCH_WIDTH, HATCH_LEVEL = 0.35, 6, 2, 210.0


def untrusted_overlay(image: np.ndarray, trusted: np.ndarray) -> np.ndarray:
    """The image with its untrusted pixels marked independently of colour: desaturated, darkened, hatched.

    Args:
        image: (H, W, 3) BGR, any numeric dtype in 0..255.
        trusted: (H, W) in 0..1 (1 trusted; fractions blend, e.g. at a resized mask's edges).

    Returns:
        (H, W, 3) uint8: ``image`` where trusted, else its gray at ``UNTRUSTED_DIM`` of the brightness with
        light diagonal stripes.
    """
    base = image.astype(np.float32)
    h, w = trusted.shape
    yy, xx = np.mgrid[0:h, 0:w]
    hatch = ((xx + yy) % HATCH_PERIOD) < HATCH_WIDTH
    gray = np.where(hatch, HATCH_LEVEL, UNTRUSTED_DIM * base.mean(axis=2))[..., None]
    a = np.asarray(trusted, np.float32)[..., None]
    return (a * base + (1 - a) * gray).clip(0, 255).astype(np.uint8)


def _pair_row(out: Path, stem: str, disparity_hist: Histogram, depth_hist: Histogram | None) -> tuple[PairRow, bool]:
    """The row of one pair; also adds its trusted values to the histograms. Returns (row, has depth)."""
    files = _files(out, stem)
    info = _read_info(files["info"])
    disparity = _read_disparity(files)
    trusted = None
    if files["valid"].is_file():
        mask = cv2.imread(str(files["valid"]), cv2.IMREAD_GRAYSCALE)
        valid = (mask > 127) if mask is not None and mask.shape == disparity.shape else np.isfinite(disparity)
        trusted = 100.0 * float(valid.mean())
    else:
        valid = np.isfinite(disparity)
    valid &= np.isfinite(disparity)
    d = disparity[valid]
    disparity_hist.add(d)
    depth = _read_depth(files)
    median_depth, has_depth = None, depth is not None
    if has_depth:
        z = depth[valid & (depth > 0)] if depth.shape == disparity.shape else depth[depth > 0]
        median_depth = float(np.median(z)) if z.size else None
        if depth_hist is not None:
            depth_hist.add(z)
    thumb_dir = out / THUMB_DIR
    left = Path(info["left"]) if info.get("left") else None
    rectified = out / f"{stem}_left_rectified.png"  # with --rectify the maps lie on the rectified view
    if rectified.is_file():
        left = rectified
    sources = {"left": left, "disparity": files["disparity_color"], "matchability": files["matchability_png"],
               "confidence": files["confidence_png"], "valid": files["valid"]}
    thumbs: dict[str, str | None] = {}
    for kind, src in sources.items():
        dst = thumb_dir / f"{stem}_{kind}.jpg"
        ok = _thumbnail(src, dst, overlay=left if kind == "valid" else None)
        thumbs[kind] = f"{THUMB_DIR}/{dst.name}" if ok else None
    links = {kind: (src.name if kind != "left" and src is not None and src.is_file() else None)
             for kind, src in sources.items()}
    seconds = info.get("seconds")
    row = PairRow(stem=stem, name=str(info.get("name", stem)), thumbs=thumbs, links=links,
                  median_disparity=float(np.median(d)) if d.size else None, median_depth=median_depth,
                  trusted=trusted, seconds=float(seconds) if isinstance(seconds, (int, float)) else None,
                  size=(disparity.shape[1], disparity.shape[0]), row_dy=_row_dy(info))
    return row, has_depth


def _row_dy(info: dict) -> float | None:
    v = (info.get("row_check") or {}).get("median_abs_dy_px")
    return float(v) if isinstance(v, (int, float)) else None


def build_report(out: str | Path) -> Path:
    """Write ``OUT/index.html`` (and ``OUT/thumbs/``) for the pairs in the output folder ``out``.

    Returns:
        The path of ``index.html``.

    Raises:
        ReportError: ``out`` is not a folder or holds no ``S_disparity.pfm``.
        OutputError: a file cannot be written.
    """
    out = Path(out)
    if not out.is_dir():
        raise ReportError(f"{out}: no such output folder")
    stems = find_stems(out)
    if not stems:
        raise ReportError(f"{out}: no dsm outputs (*_disparity.pfm) to report on")
    (out / THUMB_DIR).mkdir(exist_ok=True)
    disparity_hist = Histogram(DISPARITY_EDGES, "disparity (px)")
    depth_hist = Histogram(DEPTH_EDGES, "depth (m)", log_x=True)
    rows, all_depth = [], True
    for stem in stems:
        try:
            row, has_depth = _pair_row(out, stem, disparity_hist, depth_hist)
        except DsmError as exc:
            logger.warning("report: %s left out: %s", stem, exc)
            continue
        rows.append(row)
        all_depth &= has_depth
    figures = [("histogram_disparity.svg", disparity_hist, "Disparity of the trusted pixels, all pairs")]
    if all_depth and depth_hist.total:
        figures.append(("histogram_depth.svg", depth_hist, "Depth of the trusted pixels, all pairs"))
    for name, hist, title in figures:
        write_bytes(out / THUMB_DIR / name, histogram_svg(hist, title).encode())
    info = _read_info(_files(out, stems[0])["info"])
    page = render_page(rows, [f"{THUMB_DIR}/{name}" for name, _, _ in figures], info, out.name,
                       read_failures(out))
    target = out / REPORT_FILE
    write_bytes(target, page.encode("utf-8"))
    logger.info("report: %s -> %s", plural(len(rows), "pair"), target)
    return target


def _num(v: float | None, fmt: str) -> tuple[str, str]:
    """(cell text, sort value) of a number that may be missing (missing sorts last)."""
    return ("–", "") if v is None else (format(v, fmt), repr(float(v)))


def _img_cell(row: PairRow, kind: str) -> str:
    src = row.thumbs.get(kind)
    if src is None:
        return '<td class="img">–</td>'
    img = f'<img src="{quote(src)}" alt="{escape(kind)} of {escape(row.name)}" loading="eager">'
    link = row.links.get(kind)
    return f'<td class="img">{f"<a href={chr(34)}{quote(link)}{chr(34)}>{img}</a>" if link else img}</td>'


_COLUMNS = [("name", "pair", "text"), (None, "left", None), (None, "disparity", None),
            (None, "matchability", None), (None, "confidence", None), (None, "trusted pixels", None),
            ("disparity", "median disparity (px)", "num"), ("depth", "median depth (m)", "num"),
            ("trusted", "trusted (%)", "num"), ("rows", "row |dy| (px)", "num"), ("time", "time (s)", "num"),
            ("size", "size", "num")]

_STYLE = """
body { font-family: sans-serif; margin: 1.2em; color: #222; }
#failures { color: #a00; } #failures h2 { font-size: 1.1em; }
table { border-collapse: collapse; }
th, td { border-bottom: 1px solid #ddd; padding: 4px 8px; text-align: right; vertical-align: middle; }
td.img, th.img { text-align: center; }
td.text, th.text { text-align: left; }
th[data-key] { cursor: pointer; user-select: none; background: #f2f2f2; }
th[data-key]:hover { background: #e0e8f5; }
th.asc::after { content: " \\25B2"; } th.desc::after { content: " \\25BC"; }
td.warn { color: #b00; font-weight: bold; }
td.img img { max-width: 180px; display: block; border: 1px solid #ccc; }
.meta { color: #555; }
figure { display: inline-block; margin: 0 1em 1em 0; }
#image-status.bad { color: #b00; font-weight: bold; }
"""

_SCRIPT = """
(function () {
  const table = document.getElementById('pairs');
  const body = table.tBodies[0];
  function sortBy(key, dir) {
    const th = table.querySelector('th[data-key="' + key + '"]');
    if (!th) return;
    const num = th.dataset.type === 'num';
    const col = th.cellIndex;
    const rows = Array.from(body.rows);
    rows.sort(function (a, b) {
      const va = a.cells[col].dataset.v, vb = b.cells[col].dataset.v;
      if (va === '' || vb === '') return (va === '') - (vb === '');  // missing values last
      const c = num ? parseFloat(va) - parseFloat(vb) : va.localeCompare(vb);
      return dir === 'desc' ? -c : c;
    });
    rows.forEach(function (r) { body.appendChild(r); });
    table.querySelectorAll('th').forEach(function (h) { h.classList.remove('asc', 'desc'); });
    th.classList.add(dir);
  }
  table.querySelectorAll('th[data-key]').forEach(function (th) {
    th.addEventListener('click', function () {
      const dir = th.classList.contains('asc') ? 'desc' : 'asc';
      history.replaceState(null, '', '#sort=' + th.dataset.key + '-' + dir);
      sortBy(th.dataset.key, dir);
    });
  });
  const m = /#sort=([a-z]+)-(asc|desc)/.exec(location.hash);
  if (m) sortBy(m[1], m[2]);
  window.addEventListener('load', function () {
    const imgs = Array.from(document.images);
    const broken = imgs.filter(function (i) { return !(i.complete && i.naturalWidth > 0); });
    const status = document.getElementById('image-status');
    document.body.dataset.imagesTotal = imgs.length;
    document.body.dataset.imagesLoaded = imgs.length - broken.length;
    status.textContent = broken.length ? broken.length + ' of ' + imgs.length + ' images did not load: ' +
      broken.map(function (i) { return i.getAttribute('src'); }).join(', ') : 'all ' + imgs.length + ' images loaded';
    if (broken.length) status.classList.add('bad');
  });
})();
"""


def render_page(rows: list[PairRow], figures: list[str], info: dict, title: str,
                failures: list[tuple[str, str]] = ()) -> str:
    """The HTML of the report (see the module docstring); ``failures``: (pair, reason) of the failed pairs."""
    # The confidence column only where a pair has one (a model with a confidence stage wrote S_confidence.png).
    confidence = any(r.thumbs.get("confidence") for r in rows)
    columns = [c for c in _COLUMNS if confidence or c[1] != "confidence"]
    images = [k for k in ("left", "disparity", "matchability", "confidence", "valid")
              if confidence or k != "confidence"]
    head = "".join(
        f'<th class="{kind or "img"}"' + (f' data-key="{key}" data-type="{kind}"' if key else "") +
        f">{escape(label)}</th>" for key, label, kind in columns)
    body = []
    for r in rows:
        cells = [f'<td class="text" data-v="{escape(r.name)}">{escape(r.name)}</td>']
        cells += [_img_cell(r, k) for k in images]
        for v, fmt, limit in ((r.median_disparity, ".2f", None), (r.median_depth, ".3f", None),
                              (r.trusted, ".1f", None), (r.row_dy, ".2f", ROW_WARN_PX), (r.seconds, ".2f", None)):
            text, key = _num(v, fmt)
            warn = limit is not None and v is not None and v > limit
            cells.append(f'<td data-v="{key}" class="warn" title="rows disagree: not rectified?">{text} !</td>'
                         if warn else f'<td data-v="{key}">{text}</td>')
        cells.append(f'<td data-v="{r.size[0] * r.size[1]}">{r.size[0]}×{r.size[1]}</td>')
        body.append(f'<tr data-pair="{escape(r.stem)}">{"".join(cells)}</tr>')
    times = [r.seconds for r in rows if r.seconds is not None]
    meta = [plural(len(rows), "pair"), f"generated {time.strftime('%Y-%m-%d %H:%M')}"]
    if times:
        meta.append(f"inference {sum(times):.1f} s in all, {np.mean(times):.2f} s per pair")
    for key, label in (("calibration", "calibration"), ("validity", "trusted pixels"), ("model", "model")):
        if info.get(key):
            meta.append(f"{label}: {info[key]}")
    figs = "".join(f'<figure><img src="{quote(f)}" alt="histogram"></figure>' for f in figures)
    failed = ""
    if failures:
        items = "".join(f"<li><b>{escape(n)}</b>: {escape(why)}</li>" for n, why in failures)
        failed = (f'<section id="failures"><h2>{plural(len(failures), "failed pair")} '
                  f'(failures.jsonl)</h2><ul>{items}</ul></section>')
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>dsm report: {escape(title)}</title>
<style>{_STYLE}</style></head>
<body>
<h1>dsm report: {escape(title)}</h1>
<p class="meta">{' · '.join(escape(m) for m in meta)}</p>
{failed}
{figs}
<table id="pairs"><thead><tr>{head}</tr></thead>
<tbody>
{chr(10).join(body)}
</tbody></table>
<p id="image-status" class="meta">checking images…</p>
<script>{_SCRIPT}</script>
</body></html>
"""
