"""Stage 33: an enlarged run's maps brought back to the input size by blocks (``runtime.scaling.restore_blocks``)
against the bilinear resize of both (what shipped before), through the engine.

On ``auto``'s backend with ``--scale auto``, held-out generated photo pairs (sharp and default rendering, 256x512;
``--first``..``--last``, only the pairs ``auto`` enlarges) and Motorcycle (a check), with ``--fill-occlusions`` off
and on: bad-2 / EPE pooled, the confidence's bad-2 sparsification AUC over the optimal (mean curve over a set's
pairs) and its absolute AUC; and the restore's own time on Motorcycle's maps.

    PYTHONPATH=. python bench/analysis/stage33/block_restore_probe.py --first 32 --last 64 \
        --json bench/results/default_model/analysis_stage33/block_restore_probe.json
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[3]
for p in (ROOT, ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from anisotropic_scale_probe import probe_sets  # noqa: E402
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from dsm_eval.confidence import mean_sparsification, sparsify  # noqa: E402
from dsm_infer import engine as E  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.runtime.scaling import restore_blocks, restore_map  # noqa: E402


def linear(disparity, confidence, hw, factor):
    """What shipped before stage 33: both maps resized bilinearly."""
    return restore_map(disparity, hw, factor), restore_map(confidence, hw, 1.0)


class Pooled:
    """One candidate's scores over a set's pairs: bad-2 and EPE pooled over the pixels, the confidence's bad-2
    sparsification curve averaged over the pairs."""

    def __init__(self):
        self.bad = self.n = 0
        self.err = 0.0
        self.curves: list = []

    def add(self, disparity, gt, valid, confidence) -> None:
        e = np.abs(disparity - gt)[valid]
        self.bad, self.n, self.err = self.bad + int((e > 2).sum()), self.n + e.size, self.err + float(e.sum())
        self.curves.append(sparsify(disparity, np.where(valid, gt, np.nan), valid, confidence))

    def result(self) -> dict:
        m = mean_sparsification(self.curves)
        return {"pairs": len(self.curves), "bad2": round(100 * self.bad / self.n, 3),
                "epe": round(self.err / self.n, 4), "auc_ratio": round(m.auc / m.optimal, 3), "auc": round(m.auc, 5)}


def score(engine, pairs, enlarged_only: bool = True) -> dict:
    """:class:`Pooled` scores of ``pairs`` through ``engine``; ``enlarged_only``: only the pairs it runs enlarged
    (elsewhere the block restore does not apply)."""
    pooled = Pooled()
    for left, right, gt, valid in pairs:
        r = engine.predict(left, right)
        if not (enlarged_only and r.scale >= 1.0):
            pooled.add(r.disparity, gt, valid, r.confidence)
    return pooled.result()


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--first", type=int, default=32)
    ap.add_argument("--last", type=int, default=64)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    sets = probe_sets(args.last, 1e9)
    out: dict = {"first": args.first, "last": args.last, "rows": {}}
    for fill in (False, True):
        engine = E.StereoEngine(EngineConfig(scale="auto", fill_occlusions=fill))
        out["backend"] = engine.backend.label
        parts = {"motorcycle": sets["motorcycle"],
                 **{name: sets[name][args.first:args.last] for name in ("photo_sharp", "photo")}}
        for part, pairs in parts.items():
            row = out["rows"].setdefault(f"{part}/{'fill' if fill else 'off'}", {})
            for name, fn in (("linear", linear), ("blocks", restore_blocks)):
                E.restore_blocks = fn
                row[name] = score(engine, pairs)
            E.restore_blocks = restore_blocks
            print(f"{part:12s} fill {'on ' if fill else 'off'}", json.dumps(row), flush=True)
    from bench.real_pairs import load_motorcycle  # noqa: PLC0415

    left, right, _ = load_motorcycle()
    engine = E.StereoEngine(EngineConfig(scale="auto"))
    captured = {}
    at_scale = E.StereoEngine._predict

    def keep(self, lv, rv, **kw):
        captured["net"] = at_scale(self, lv, rv, **kw)
        return captured["net"]

    E.StereoEngine._predict = keep
    engine.predict(left, right)
    E.StereoEngine._predict = at_scale
    net = captured["net"]
    times = {}
    for name, fn in (("linear", linear), ("blocks", restore_blocks)):
        ts = []
        for _ in range(20):
            t0 = time.perf_counter()
            fn(net.disparity, net.confidence, left.shape[:2], 0.5)
            ts.append(time.perf_counter() - t0)
        times[name] = round(float(np.median(ts)), 5)
    out["restore_seconds_motorcycle"] = times
    print("restore on Motorcycle's maps, s:", times)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
