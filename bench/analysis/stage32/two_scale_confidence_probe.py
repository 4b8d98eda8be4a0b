"""Stage 32 probe: the agreement of the two scales as a confidence cue under ``--scale auto``.

For the pairs ``auto`` enlarges, the engine's confidence at that scale ``c2`` against combinations with a second,
scale-1 pass (``d1``, ``c1``): ``min(c2, c1)``, their mean, and ``c2 * exp(-|d2 - d1| / s)``; the bad-2 sparsification
AUC over the optimal (mean curve over a set's pairs) on held-out generated photo pairs (sharp and default rendering,
256x512) and Motorcycle (a check), openvino on ``auto``'s backend. The second pass costs a scale-1 run.

    PYTHONPATH=. python bench/analysis/stage32/two_scale_confidence_probe.py --pairs 32 \
        --json bench/results/default_model/analysis_stage32/two_scale_confidence_probe.json
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[3]
for p in (ROOT, ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from anisotropic_scale_probe import probe_sets  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from dsm_eval.confidence import mean_sparsification, sparsify  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.engine import StereoEngine  # noqa: E402

SCALES_PX = (0.5, 1.0, 2.0, 4.0)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pairs", type=int, default=32)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    sets = probe_sets(args.pairs, 1e9)
    enlarged, plain = StereoEngine(EngineConfig(scale="auto")), StereoEngine(EngineConfig(scale="1"))
    out: dict = {"backend": enlarged.backend.label, "sets": {}}
    for name in ("motorcycle", "photo_sharp", "photo"):
        curves: dict[str, list] = {}
        for left, right, gt, valid in sets[name]:
            a = enlarged.predict(left, right)
            if a.scale == 1.0:
                continue
            b = plain.predict(left, right)
            diff = np.abs(a.disparity - b.disparity)
            cues = {"auto": a.confidence, "min": np.minimum(a.confidence, b.confidence),
                    "mean": (a.confidence + b.confidence) / 2,
                    **{f"exp_{s:g}px": a.confidence * np.exp(-diff / s) for s in SCALES_PX}}
            truth = np.where(valid, gt, np.nan)
            for k, c in cues.items():
                curves.setdefault(k, []).append(sparsify(a.disparity, truth, valid, c))
        row = {"pairs_enlarged": len(curves.get("auto", []))}
        for k, v in curves.items():
            m = mean_sparsification(v)
            row[k] = round(m.auc / m.optimal, 3)
        out["sets"][name] = row
        print(name, json.dumps(row), flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
