"""What a training run writes besides checkpoints: ``log.csv`` rows, the ``curves.png`` plot, the
``segments.jsonl`` record of each process that trained it (machine, steps, step time), and one
self-overwriting progress line on stderr."""

from __future__ import annotations

import csv
import json
import math
import os
import sys
import time
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from dsm_infer.io.atomic import atomic_path
from dsm_infer.runtime.cpu import cpu_model, simd_flags

#: Loss terms averaged into each log row (``models.losses.dsm_loss`` keys, plus the training EPE).
LOSS_KEYS = ("total", "initial", "joint", "refined", "rank", "epe")
#: Columns of ``log.csv``.
#: ``*_epe_med`` is the median over validation images of the per-image EPE (the others are means over images).
CSV_FIELDS = ("step", "epoch", "lr", *LOSS_KEYS, "grad_norm", "skipped", "val_epe", "val_bad3", "val_d1",
              "photo_epe", "photo_bad2", "photo_bad3", "thin_epe", "thin_bad2", "step_s", "train_s", "seconds",
              "val_epe_med", "photo_epe_med", "thin_epe_med")
#: Progress line: at most one redraw per this many seconds, and its width in characters.
_PROGRESS_EVERY_S = 0.5
_PROGRESS_WIDTH = 150


class RunLog:
    """``log.csv`` rows kept in memory; on resume, rows past the resumed step are dropped."""

    def __init__(self, path: Path, resume_step: int | None):
        self.path, self.rows = path, []
        if resume_step is not None and path.exists():
            with path.open(newline="") as f:
                self.rows = [r for r in csv.DictReader(f) if int(r["step"]) <= resume_step]
        self._rewrite()

    def _rewrite(self) -> None:
        with atomic_path(self.path) as tmp, tmp.open("w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=CSV_FIELDS)
            w.writeheader()
            w.writerows(self.rows)

    def append(self, row: dict[str, Any]) -> None:
        row = {k: _fmt(row.get(k)) for k in CSV_FIELDS}
        self.rows.append(row)
        with self.path.open("a", newline="") as f:
            csv.DictWriter(f, fieldnames=CSV_FIELDS).writerow(row)


def machine_record(threads: int) -> dict[str, Any]:
    """The machine a training segment ran on: a "training-minute" buys about 4x fewer steps on a CPU without
    AMX, so budgets and learning curves are read together with this."""
    import torch  # noqa: PLC0415 (the training side only)

    return {"cpu_model": cpu_model(), "cpu_flags": simd_flags(), "cores": os.cpu_count(), "threads": threads,
            "torch": torch.__version__}


def append_segment(path: Path, record: dict[str, Any]) -> None:
    """Add one JSON line to ``path`` (rewritten whole through a temporary name, so never half-written)."""
    old = path.read_text() if path.exists() else ""
    with atomic_path(path) as tmp:
        tmp.write_text(old + json.dumps(record) + "\n")


def _fmt(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def _series(rows: list[dict[str, Any]], key: str) -> tuple[np.ndarray, np.ndarray]:
    pts = [(float(r["step"]), float(r[key])) for r in rows if r.get(key) not in ("", None)]
    pts = [(s, v) for s, v in pts if math.isfinite(v) and v > 0]
    arr = np.array(pts, dtype=np.float64).reshape(-1, 2)
    return arr[:, 0], arr[:, 1]


#: The panels of ``curves.png``: (title, [(CSV column, BGR colour), ...]). The joint (Laplacian NLL) term
#: goes negative once errors are small, so it has no log-scale curve.
DEFAULT_PANELS = (
    ("loss", (("total", (40, 40, 200)), ("initial", (200, 120, 40)), ("refined", (160, 60, 160)))),
    ("EPE (px), val_bad3 (%)", (("epe", (200, 120, 40)), ("val_epe", (40, 40, 200)), ("photo_epe", (40, 160, 220)),
                  ("photo_epe_med", (120, 200, 240)), ("thin_epe", (160, 60, 160)), ("val_bad3", (60, 160, 60)))),
)


def draw_curves(rows: list[dict[str, Any]], path: Path, title: str = "",
                panels: tuple = DEFAULT_PANELS) -> None:
    """Log-scale panels of CSV columns against the step (default: training losses; train, procedural-val
    and photo-val EPE), written atomically."""
    pw, ph, m = 560, 360, 56
    img = np.full((ph + 30, pw * len(panels), 3), 255, np.uint8)
    font = cv2.FONT_HERSHEY_SIMPLEX
    cv2.putText(img, title, (8, 20), font, 0.5, (0, 0, 0), 1, cv2.LINE_AA)
    for pi, (name, series) in enumerate(panels):
        x0, y0, x1, y1 = pi * pw + m, 30 + 10, (pi + 1) * pw - 12, 30 + ph - m // 2 - 4
        data = {k: _series(rows, k) for k, _ in series}
        data = {k: v for k, v in data.items() if v[0].size}
        cv2.rectangle(img, (x0, y0), (x1, y1), (0, 0, 0), 1)
        cv2.putText(img, name, (x0 + 4, y0 + 16), font, 0.45,
                    (0, 0, 0), 1, cv2.LINE_AA)
        if not data:
            continue
        smax = max(float(s.max()) for s, _ in data.values()) or 1.0
        lo = math.log10(min(float(v.min()) for _, v in data.values()))
        hi = math.log10(max(float(v.max()) for _, v in data.values()))
        lo, hi = math.floor(lo), max(math.ceil(hi), math.floor(lo) + 1)
        for e in range(lo, hi + 1):  # decade grid lines
            y = int(y1 - (e - lo) / (hi - lo) * (y1 - y0))
            cv2.line(img, (x0, y), (x1, y), (220, 220, 220), 1)
            cv2.putText(img, f"1e{e}", (x0 - 44, y + 4), font, 0.4, (0, 0, 0), 1, cv2.LINE_AA)
        cv2.putText(img, f"step 0..{int(smax)}", (x1 - 130, y1 + 18), font, 0.4, (0, 0, 0), 1, cv2.LINE_AA)
        for li, (key, colour) in enumerate(series):
            if key not in data:
                continue
            s, v = data[key]
            xs = x0 + s / smax * (x1 - x0)
            ys = y1 - (np.log10(v) - lo) / (hi - lo) * (y1 - y0)
            pts = np.stack([xs, ys], 1).round().astype(np.int32)
            if len(pts) == 1:
                cv2.circle(img, tuple(int(c) for c in pts[0]), 3, colour, -1)
            cv2.polylines(img, [pts], False, colour, 1, cv2.LINE_AA)
            cv2.putText(img, f"{key} {v[-1]:.3g}", (x1 - 150, y0 + 34 + 16 * li), font, 0.42, colour, 1,
                        cv2.LINE_AA)
    with atomic_path(path) as tmp:
        if not cv2.imwrite(str(tmp), img):
            raise OSError(f"cannot write {path}")


def progress_text(step: int, total: int, step_s: float, left_s: float, loss: float, epe: float) -> str:
    """The progress line. When the time left (``budget_minutes``, ``max_minutes``) ends the run before
    ``total``, the expected last step is shown instead ("step 56/~120 of 3000 (time)").

    Args:
        step: steps done.
        total: steps of the whole run.
        step_s: seconds per step (running average).
        left_s: training or wall-clock seconds left (inf: no time limit).
        loss: the last step's loss.
        epe: the last step's training EPE (px).
    """
    by_steps = (total - step) * step_s
    eta = max(0.0, min(by_steps, left_s))
    of = f"{total}"
    if left_s < by_steps:
        of = f"~{min(total, step + int(max(left_s, 0.0) / max(step_s, 1e-9)))} of {total} (time)"
    return (f"step {step}/{of} loss {loss:.3f} epe {epe:.3f} {step_s:.2f} s/step "
            f"eta {eta / 60:.0f} min")


class Progress:
    """One self-overwriting status line on stderr, only when stderr is a terminal."""

    def __init__(self, enabled: bool):
        self.enabled = enabled and sys.stderr.isatty()
        self._last = 0.0

    def update(self, text: str, force: bool = False) -> None:
        now = time.monotonic()
        if self.enabled and (force or now - self._last > _PROGRESS_EVERY_S):
            self._last = now
            sys.stderr.write("\r" + text[:_PROGRESS_WIDTH].ljust(_PROGRESS_WIDTH))
            sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")
