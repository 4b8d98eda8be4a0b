"""Real-photograph check: Middlebury 2014 Motorcycle (scikit-image's copy) against StereoSGBM.

The pair is a *check*, never training data. SGBM is set to the scene's disparity range (the smallest
multiple of 16 above the largest ground-truth disparity: 64 for Motorcycle, as a user would set it), with
the usual tuning of ``sgbm_ref.SGBMConfig``, and its holes are filled as the KITTI devkit does, so both
methods are scored densely on every pixel with ground truth.

The engine runs at one or more input scales (``EngineConfig.scale``: input px per network px, so 0.5
runs the pair enlarged 2x; ``auto`` is the engine's default, see ``dsm_infer/runtime/scaling.py``), which shows how
far sub-pixel precision limits a model, and on one or more backends (``--provider`` x ``--precision``,
e.g. ``--provider cpu openvino --precision fp32 bf16``: the CPU provider, OpenVINO fp32 and bf16 side by
side in one process), which shows what bf16 costs: every row after the first backend's also reports its
difference to that backend's disparity at the same scale. Times are medians of ``--repeats`` runs after one
warm-up run (OpenVINO compiles at the first run of a shape).

Confidence is scored too (``dsm_eval.confidence``, Poggi et al. TPAMI 2021): each row's bad-2 sparsification curve
and its area against the optimal area, for dsm ranked by matchability and by uncertainty, and for SGBM ranked by
its left-right check (``sgbm_ref.sgbm_lr_confidence``); for a model with a confidence stage also by its confidence
(the refine graph's ``confidence`` output); ``--pictures`` also draws the curves.

    python bench/real_pairs.py [--model-dir DIR] [--scales auto 1 0.5] [--json bench/results/real_pairs.json]
                               [--pictures DIR] [--provider cpu openvino] [--precision fp32 bf16] [--repeats 3]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import sys
import time
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bench.sgbm_ref import SGBMConfig, make_sgbm, sgbm_dense, sgbm_lr_confidence  # noqa: E402
from dsm_eval.confidence import sparsify  # noqa: E402
from dsm_eval.confidence_plot import plot_sparsification  # noqa: E402
from dsm_infer.io.atomic import atomic_path  # noqa: E402
from dsm_infer.io.colormap import confidence_gray, disparity_color, matchability_gray  # noqa: E402
from dsm_infer.config import PRECISIONS, PROVIDERS, EngineConfig  # noqa: E402
from dsm_infer.engine import StereoEngine  # noqa: E402
from dsm_infer.io.outputs import write_png  # noqa: E402

THRESHOLDS = (1.0, 2.0, 3.0)


def load_motorcycle() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Left, right (uint8 BGR) and ground truth (float32, NaN where unknown) of scikit-image's copy."""
    from skimage import data  # noqa: PLC0415

    left, right, gt = data.stereo_motorcycle()
    gt = np.where(np.isfinite(gt), gt, np.nan).astype(np.float32)
    return left[..., ::-1].copy(), right[..., ::-1].copy(), gt


def score(pred: np.ndarray, gt: np.ndarray) -> dict[str, float]:
    """EPE and bad-k (% of ground-truth pixels with |error| > k px), over every pixel with ground truth."""
    mask = np.isfinite(gt)
    err = np.abs(pred[mask].astype(np.float64) - gt[mask])
    out = {f"bad{int(t)}": float(100.0 * (err > t).mean()) for t in THRESHOLDS}
    out["epe"] = float(err.mean())
    return out


def scene_range(gt: np.ndarray) -> int:
    return int(16 * math.ceil((np.nanmax(gt) + 1) / 16))


def print_table(rows: list[dict], left: np.ndarray, gt: np.ndarray) -> None:
    """The rows as a plain-text table on stdout."""
    print(f"Motorcycle {left.shape[1]}x{left.shape[0]}, every pixel with ground truth "
          f"({100 * np.isfinite(gt).mean():.1f} %)")
    print(f"{'method':<34} {'scale':>9} {'bad-1':>7} {'bad-2':>7} {'bad-3':>7} {'EPE':>6} {'s':>6} "
          f"{'AUC/opt':>8} {'conf.':>7} {'vs first backend':>16}")
    for r in rows:
        scale = str(r["scale"]) + (f" ({r['scale_used']:g})" if str(r["scale"]) == "auto" else "")
        vs = (f"{r['vs_first_backend_mean_abs_px']:.3f} px, {r['vs_first_backend_over_1px_pct']:.2f}% >1"
              if "vs_first_backend_mean_abs_px" in r else "")
        sp = r.get("sparsification", {})
        ratio = next(iter(sp.values()))["ratio"] if sp else float("nan")  # matchability, or SGBM's LR check
        conf = f"{sp['confidence']['ratio']:>6.2f}x" if "confidence" in sp else f"{'':>7}"
        print(f"{r['method']:<34} {scale:>9} {r['bad1']:>6.1f}% {r['bad2']:>6.1f}% {r['bad3']:>6.1f}% "
              f"{r['epe']:>6.3f} {r['seconds']:>6.2f} {ratio:>7.2f}x {conf} {vs:>16}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model-dir", type=Path, default=None, help="folder of the three graphs (default: packaged)")
    ap.add_argument("--scales", nargs="+", default=["auto", "1", "0.5"],
                    help="engine scales: 'auto' or input px per network px (0.5 = enlarged 2x)")
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--pictures", type=Path, default=None, help="write disparity/matchability/error pictures here")
    ap.add_argument("--provider", nargs="+", choices=PROVIDERS, default=[EngineConfig.default("provider")],
                    help="execution providers (EngineConfig.provider); every provider x precision is run")
    ap.add_argument("--precision", nargs="+", choices=PRECISIONS, default=[EngineConfig.default("precision")],
                    help="arithmetic (EngineConfig.precision); cpu x bf16 is skipped")
    ap.add_argument("--repeats", type=int, default=1, help="timed runs per row after one warm-up (median)")
    ap.add_argument("--fill-occlusions", nargs="+", choices=("off", "on"), default=["off"],
                    help="EngineConfig.fill_occlusions: each given setting is run (on: a model with the refill)")
    args = ap.parse_args(argv)
    backends = [(pv, pc) for pv in args.provider for pc in args.precision if not (pv == "cpu" and pc == "bf16")]

    left, right, gt = load_motorcycle()
    load_start = os.getloadavg()
    rows = []
    nd = scene_range(gt)
    sgbm_cfg = SGBMConfig(num_disparities=nd)
    sgbm_s = []
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        sgbm, density = sgbm_dense(make_sgbm(sgbm_cfg), left, right)
        sgbm_s.append(time.perf_counter() - t0)
    known = np.isfinite(gt)
    sgbm_sparse = {"lr_check": sparsify(sgbm, gt, known, sgbm_lr_confidence(make_sgbm(sgbm_cfg), left, right, sgbm))}
    rows.append({"method": f"SGBM {nd} disparities, holes filled", "scale": "1", "scale_used": 1.0,
                 "backend": "opencv", "seconds": statistics.median(sgbm_s), "density": density,
                 **score(sgbm, gt), "sparsification": {k: v.to_dict() for k, v in sgbm_sparse.items()}})
    vis_max = float(np.nanmax(gt)) * 1.1
    engine = None
    first: dict[str, np.ndarray] = {}
    for (provider, precision), s, fill in ((b, s, f == "on") for b in backends for s in args.scales
                                           for f in args.fill_occlusions):
        engine = StereoEngine(EngineConfig(model_dir=args.model_dir, threads=args.threads, scale=s,
                                           provider=provider, precision=precision, fill_occlusions=fill))
        times = []
        for k in range(args.repeats + (args.repeats > 1)):
            t0 = time.perf_counter()
            res = engine.predict(left, right)
            times.append(time.perf_counter() - t0)
        dt = statistics.median(times[1:] if len(times) > 1 else times)
        disp, match = res.disparity, res.matchability
        sparse = {"matchability": sparsify(disp, gt, known, match),
                  "uncertainty": sparsify(disp, gt, known, -res.uncertainty)}
        if res.confidence is not None:
            sparse["confidence"] = sparsify(disp, gt, known, res.confidence)
        row = {"method": f"dsm {engine.variant} {engine.backend.label}" + (" --fill-occlusions" if fill else ""),
               "scale": s, "scale_used": res.scale, "fill_occlusions": fill,
               "backend": engine.backend.label, "provider": provider, "precision": precision,
               "seconds": dt, "first_run_s": times[0], **score(disp, gt),
               "sparsification": {k: v.to_dict() for k, v in sparse.items()}}
        if (s, fill) in first:  # the same scale on the first backend: what this backend changes
            diff = np.abs(disp.astype(np.float64) - first[(s, fill)])
            row.update(vs_first_backend_mean_abs_px=float(diff.mean()),
                       vs_first_backend_over_1px_pct=float(100.0 * (diff > 1.0).mean()))
        else:
            first[(s, fill)] = disp.astype(np.float64)
        rows.append(row)
        if args.pictures:
            args.pictures.mkdir(parents=True, exist_ok=True)
            tag = (f"scale{s}" + (f"_{engine.backend.label}" if len(backends) > 1 else "")
                   + ("_fill" if fill else ""))
            write_png(args.pictures / f"motorcycle_disparity_{tag}.png", disparity_color(disp, vis_max))
            write_png(args.pictures / f"motorcycle_matchability_{tag}.png",
                      matchability_gray(match, engine.max_disparity))
            if res.confidence is not None:
                write_png(args.pictures / f"motorcycle_confidence_{tag}.png", confidence_gray(res.confidence))
            write_png(args.pictures / f"motorcycle_sparsification_{tag}.png", plot_sparsification(
                {f"dsm {k}": v for k, v in sparse.items()} | {"SGBM left-right check": sgbm_sparse["lr_check"]},
                f"Motorcycle bad-2 sparsification, dsm at scale {s}"))
            err = np.where(np.isfinite(gt), np.abs(disp - gt), 0)
            write_png(args.pictures / f"motorcycle_error_{tag}.png",
                      cv2.applyColorMap(np.clip(err * 40, 0, 255).astype(np.uint8), cv2.COLORMAP_INFERNO))
    if args.pictures:
        write_png(args.pictures / "motorcycle_sgbm.png", disparity_color(sgbm, vis_max))

    print_table(rows, left, gt)
    if args.json:
        report = {"pair": "Middlebury 2014 Motorcycle (scikit-image copy)", "model_dir": str(args.model_dir or
                  "packaged"), "variant": engine.variant, "sgbm": sgbm_cfg.to_dict(), "repeats": args.repeats,
                  "loadavg_start": load_start, "loadavg_end": os.getloadavg(), "rows": rows}
        args.json.parent.mkdir(parents=True, exist_ok=True)
        with atomic_path(args.json) as tmp:
            tmp.write_text(json.dumps(report, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
