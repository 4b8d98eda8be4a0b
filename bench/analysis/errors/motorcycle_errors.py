"""Where Motorcycle's error is, at each input scale, beside scene-range SGBM: left-only pixels, depth edges, the rest.

A diagnosis on the real check pair, never a basis for choosing a model. Left-only (occluded) pixels come from the
ground truth by the warp rule: a left pixel at x with disparity d is hidden from the right camera when a pixel to
its right lands at or left of x - d (within 0.5 px). Edge pixels: within 4 px of a ground-truth depth step
(Sobel magnitude over 8 px) and not left-only. For each method: bad-2 within each part and the points of the whole
image's bad-2 each part carries, the share of bad pixels predicted nearer than the truth (foreground fattening),
the error histogram, and what two fills would give: the left-only pixels (ground truth's mask) filled from the
prediction as the KITTI devkit fills holes, and the pixels failing the engine's left-right check
(``EngineConfig.lr_check``: a second pass on the mirrored pair) filled the same way.

    python bench/analysis/errors/motorcycle_errors.py [--scales 1 auto] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.real_pairs import load_motorcycle, scene_range  # noqa: E402
from bench.sgbm_ref import SGBMConfig, make_sgbm, sgbm_dense  # noqa: E402
from dsm_eval.kitti.devkit import interpolate_background  # noqa: E402
from dsm_infer import EngineConfig, StereoEngine  # noqa: E402
from dsm_infer.geometry.validity import lr_consistent  # noqa: E402
from dsm_infer.io.atomic import atomic_path  # noqa: E402

BINS = (0, 1, 2, 3, 4, 6, 10, 20, float("inf"))
LR_THRESHOLD = 1.0


def left_only(gt: np.ndarray) -> np.ndarray:
    """(H, W) bool: pixels with ground truth that the right camera does not see (the warp rule above)."""
    known = np.isfinite(gt)
    d = np.where(known, gt, 0.0)
    h, w = gt.shape
    out = np.zeros((h, w), bool)
    xs = np.arange(w, dtype=np.float64)
    for y in range(h):
        target = np.where(known[y], xs - d[y], np.inf)
        # smallest landing position of the known pixels strictly to the right of each x
        right_min = np.minimum.accumulate(target[::-1])[::-1]
        right_min = np.append(right_min[1:], np.inf)
        out[y] = known[y] & (target >= right_min - 0.5)
    return out


def edge_band(gt: np.ndarray, occluded: np.ndarray) -> np.ndarray:
    d = np.nan_to_num(gt).astype(np.float32)
    grad = np.abs(cv2.Sobel(d, cv2.CV_32F, 1, 0, ksize=3)) + np.abs(cv2.Sobel(d, cv2.CV_32F, 0, 1, ksize=3))
    band = cv2.dilate((grad > 8).astype(np.uint8), np.ones((9, 9), np.uint8)).astype(bool)
    return band & np.isfinite(gt) & ~occluded


def bad2(pred: np.ndarray, gt: np.ndarray, mask: np.ndarray) -> float:
    return float(100.0 * (np.abs(pred[mask] - gt[mask]) > 2).mean())


def breakdown(pred: np.ndarray, gt: np.ndarray, parts: dict[str, np.ndarray]) -> dict:
    known = np.isfinite(gt)
    err = np.abs(pred - gt)
    bad = known & (err > 2)
    out = {"bad2": bad2(pred, gt, known), "parts": {}}
    for name, m in parts.items():
        out["parts"][name] = {"pixels_pct": float(100 * m.sum() / known.sum()), "bad2": bad2(pred, gt, m),
                              "points": float(100 * (bad & m).sum() / known.sum())}
    out["bad_nearer_pct"] = float(100 * ((pred - gt) > 2)[known].sum() / max(1, bad.sum()))
    hist = np.histogram(err[known], BINS)[0] / known.sum() * 100
    out["error_histogram_pct"] = {f"{BINS[i]:g}-{BINS[i + 1]:g}": float(hist[i]) for i in range(len(hist))}
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scales", nargs="+", default=["1", "auto"])
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    left, right, gt = load_motorcycle()
    known = np.isfinite(gt)
    occ = left_only(gt)
    edge = edge_band(gt, occ)
    parts = {"left_only": occ, "edges": edge, "rest": known & ~occ & ~edge, "visible": known & ~occ}
    out = {"pair": "Motorcycle (scikit-image)", "lr_threshold_px": LR_THRESHOLD, "methods": {}}
    nd = scene_range(gt)
    sgbm, _ = sgbm_dense(make_sgbm(SGBMConfig(num_disparities=nd)), left, right)
    out["methods"][f"SGBM {nd} disparities, holes filled"] = breakdown(sgbm, gt, parts)
    for s in args.scales:
        engine = StereoEngine(EngineConfig(scale=s, lr_check=True))
        res = engine.predict(left, right)
        d = res.disparity
        row = breakdown(d, gt, parts)
        row["left_only_filled_bad2"] = bad2(interpolate_background(d, ~occ), gt, known)
        ok = lr_consistent(d, res.right_disparity, LR_THRESHOLD)
        row["lr_check_failing_pct"] = float(100 * (~ok).mean())
        row["lr_filled_bad2"] = bad2(interpolate_background(d, ok), gt, known)
        out["methods"][f"dsm scale {s} ({engine.backend.label})"] = row
    for name, row in out["methods"].items():
        p = row["parts"]
        extra = (f" | left-only filled {row['left_only_filled_bad2']:.2f}, LR-filled {row['lr_filled_bad2']:.2f}"
                 if "lr_filled_bad2" in row else "")
        print(f"{name:<40} bad-2 {row['bad2']:5.2f} = left-only {p['left_only']['points']:.2f} "
              f"({p['left_only']['bad2']:.1f} % of them) + edges {p['edges']['points']:.2f} + rest "
              f"{p['rest']['points']:.2f}; visible {p['visible']['bad2']:.2f} %; nearer {row['bad_nearer_pct']:.0f} %"
              f"{extra}")
    if args.json:
        with atomic_path(args.json) as tmp:
            tmp.write_text(json.dumps(out, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
