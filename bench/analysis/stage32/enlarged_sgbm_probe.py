"""Stage 32 probe: under ``--scale auto``'s enlargement, SGBM's candidate computed on the pair at half the network's
size (about the input's own) and brought back, instead of on the enlarged pair (SGBM's work there: 4x the pixels at
2x the disparities, 0.17 of Motorcycle's 1.0 s).

Through the engine on ``auto``'s backend at ``--scale auto``, held-out generated photo pairs (sharp and default
rendering, 256x512) and Motorcycle (a check): bad-2 / EPE pooled, the confidence's AUC over the optimal; the
candidate halved only where the network runs enlarged 2x (its disparity doubled, bilinear; validity nearest).

    PYTHONPATH=. python bench/analysis/stage32/enlarged_sgbm_probe.py --pairs 32 \
        --json bench/results/default_model/analysis_stage32/enlarged_sgbm_probe.json
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[3]
for p in (ROOT, ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from anisotropic_scale_probe import probe_sets  # noqa: E402
from bench.analysis.stage30.refill_graph_ab import score  # noqa: E402
from dsm_infer import contract as C  # noqa: E402
from dsm_infer import engine as E  # noqa: E402
from dsm_infer.classical.candidate import candidate  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402


class HalvedCandidate:
    """The engine's classical maps, SGBM's candidate at half size while the network runs at scale 0.5 (``on``)."""

    def __init__(self):
        self.on, self.scale = False, 1.0
        self._orig = E.window_maps

    def __call__(self, names, left, right, hint, threads=0, right_view=True):
        if not (self.on and self.scale == 0.5 and C.SGBM in names):
            return self._orig(names, left, right, hint, threads, right_view)
        out = self._orig([n for n in names if n not in (C.SGBM, C.SGBM_VALID)], left, right, hint, threads,
                         right_view)
        h, w = left.shape[:2]
        small = (w // 2, h // 2)
        ls, rs = (cv2.resize(x, small, interpolation=cv2.INTER_AREA) for x in (left, right))
        d, v = candidate(ls, rs, cv2.resize(hint, small, interpolation=cv2.INTER_AREA) / 2, threads)
        out[C.SGBM] = 2 * cv2.resize(d, (w, h), interpolation=cv2.INTER_LINEAR)
        out[C.SGBM_VALID] = cv2.resize(v.astype(np.float32), (w, h), interpolation=cv2.INTER_NEAREST)
        return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pairs", type=int, default=32)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    sets = probe_sets(args.pairs, 1e9)
    parts = {k: sets[k] for k in ("motorcycle", "photo_sharp", "photo")}
    maps = HalvedCandidate()
    E.window_maps = maps
    at_scale = E.StereoEngine.predict_at_scale

    def predict_at_scale(self, left, right, scale, **kw):
        maps.scale = scale
        return at_scale(self, left, right, scale, **kw)

    E.StereoEngine.predict_at_scale = predict_at_scale
    engine = E.StereoEngine(EngineConfig(scale="auto"))
    out: dict = {"backend": engine.backend.label, "pairs": {k: len(v) for k, v in parts.items()}, "rows": {}}
    for on in (False, True):
        maps.on = on
        for part, pairs in parts.items():
            row = score(engine, pairs)
            out["rows"][f"{part}/{'halved' if on else 'enlarged'}"] = row
            print(part, "halved" if on else "enlarged", json.dumps({k: round(v, 4) for k, v in row.items()}),
                  flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
