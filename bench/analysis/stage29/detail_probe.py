"""Stage 29's open question, a probe only: does a measure of the views' detail say, per pair, whether ``auto``'s 2x
enlargement pays?

On the noisier, softer default photo rendering the pair at scale 1 scored better than enlarged 2x, on the sharp
rendering and on Motorcycle worse (stage 29). For each held-out generated pair (sharp and default rendering,
256x512, largest disparity <= 90 px so 2x stays in range) and Motorcycle, this runs the engine at scale 1 and at 2x
and relates the bad-2 gain of 2x to two weight-free measures of the left view: ``detail``, the share of the grey
image's energy above half its Nyquist frequency (what a 2x area-down, cubic-up cycle removes, over the image's
variance), and ``noise``, the median absolute Laplacian over the median absolute gradient (high on sensor noise).
Prints each set's mean measures and the rank correlation of each measure with the gain; writes ``--json``.

    PYTHONPATH=. python bench/analysis/stage29/detail_probe.py --pairs 48 \
        --json bench/results/default_model/analysis_stage29/detail_probe.json
"""

from __future__ import annotations

import sys
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[3]
for p in (ROOT, ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from anisotropic_scale_probe import probe_arguments, probe_sets  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.engine import StereoEngine  # noqa: E402


def measures(left: np.ndarray) -> dict[str, float]:
    g = cv2.cvtColor(left, cv2.COLOR_BGR2GRAY).astype(np.float32)
    h, w = g.shape
    half = cv2.resize(g, (w // 2, h // 2), interpolation=cv2.INTER_AREA)
    low = cv2.resize(half, (w, h), interpolation=cv2.INTER_CUBIC)
    detail = float(((g - low) ** 2).mean() / max(g.var(), 1e-6))
    lap = np.abs(cv2.Laplacian(g, cv2.CV_32F))
    grad = np.hypot(cv2.Sobel(g, cv2.CV_32F, 1, 0), cv2.Sobel(g, cv2.CV_32F, 0, 1))
    return {"detail": detail, "noise": float(np.median(lap) / max(np.median(grad), 1e-6))}


def spearman(a, b) -> float:
    ra, rb = np.argsort(np.argsort(a)), np.argsort(np.argsort(b))
    return float(np.corrcoef(ra, rb)[0, 1]) if len(a) > 2 else float("nan")


def main(argv: list[str] | None = None) -> int:
    args = probe_arguments(__doc__).parse_args(argv)
    sets = probe_sets(args.pairs, args.max_disparity)
    engines = {s: StereoEngine(EngineConfig(scale=s)) for s in ("1", "0.5")}
    out = {"backend": engines["1"].backend.label, "sets": {}}
    rows_all = []
    for name, pairs in sets.items():
        rows = []
        for left, right, gt, valid in pairs:
            bad = {s: 100.0 * float((np.abs(e.predict(left, right).disparity - gt)[valid] > 2).mean())
                   for s, e in engines.items()}
            rows.append({**measures(left), "bad2_1x": bad["1"], "bad2_2x": bad["0.5"], "gain": bad["1"] - bad["0.5"]})
        rows_all += rows
        summary = {k: float(np.mean([r[k] for r in rows])) for k in rows[0]}
        summary["share_2x_pays"] = float(np.mean([r["gain"] > 0 for r in rows]))
        out["sets"][name] = {"pairs": rows, "mean": summary}
        print(name, len(rows), {k: round(v, 3) for k, v in summary.items()}, flush=True)
    gains = [r["gain"] for r in rows_all]
    out["rank_correlation_with_gain"] = {m: spearman([r[m] for r in rows_all], gains) for m in ("detail", "noise")}
    print("rank correlation with the 2x gain (all pairs):", out["rank_correlation_with_gain"])
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
