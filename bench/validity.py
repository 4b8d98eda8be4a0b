"""Choose the validity defaults (``dsm_infer.geometry.validity.ValidityConfig``) by measurement.

Runs the engine (default model and configuration) on procedural validation pairs (seeds
``VAL_SEED_OFFSET + i``, never trained on), then scores every combination of a grid of
``min_matchability`` and ``max_uncertainty`` thresholds (and, for a model with a confidence stage, of
``min_confidence``): coverage (share of the pixels that are trusted) and EPE / >3 px of the trusted pixels,
pixel-weighted over the set. The criterion x - d >= 0 is always on.

The rule: among the combinations whose trusted pixels have at most ``--target-bad3`` % of >3 px errors,
the one with the largest coverage.

Usage:
    python bench/validity.py                      # 30 pairs at 384x768 -> bench/results/validity.json
    python bench/validity.py --start 30 --out bench/results/validity_heldout.json   # check on other pairs
    python bench/validity.py --n 5 --size 128x256 --out /tmp/v.json
"""

from __future__ import annotations

import argparse
import itertools
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from dsm_data.procedural import ProceduralConfig, VAL_SEED_OFFSET, generate_pair  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.engine import StereoEngine  # noqa: E402
from dsm_infer.geometry.validity import ValidityConfig, in_right_view, validity_mask  # noqa: E402

MATCHABILITY_GRID = (None, -4.0, -3.5, -3.0, -2.5, -2.25, -2.0, -1.75, -1.5, -1.25, -1.0, -0.75, -0.5)
UNCERTAINTY_GRID = (None, 8.0, 6.0, 4.0, 3.0, 2.5, 2.0, 1.5, 1.0)
CONFIDENCE_GRID = (None, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9)
MAPS = ("gt", "valid", "disparity", "matchability", "uncertainty", "confidence")


def _size(text: str) -> tuple[int, int]:
    h, w = text.lower().split("x")
    return int(h), int(w)


def predict_all(engine: StereoEngine, n: int, hw: tuple[int, int], start: int = 0) -> list[dict[str, np.ndarray]]:
    """The engine's maps and the ground truth of validation pairs start..start+n-1 (with the right view's
    disparity when the engine runs the left-right check)."""
    cfg = ProceduralConfig(height=hw[0], width=hw[1], max_disparity=float(engine.max_disparity))
    rows = []
    for i in range(n):
        s = generate_pair(VAL_SEED_OFFSET + start + i, cfg)
        r = engine.predict(s.left, s.right)
        rows.append({"gt": s.disparity, "valid": s.valid, "disparity": r.disparity,
                     "matchability": r.matchability, "uncertainty": r.uncertainty,
                     **({} if r.confidence is None else {"confidence": r.confidence}),
                     **({} if r.right_disparity is None else {"right_disparity": r.right_disparity})})
        print(f"pair {i + 1}/{n}: {r.timings.get('total', 0):.2f} s", file=sys.stderr)
    return rows


def score(rows: list[dict[str, np.ndarray]], config: ValidityConfig) -> dict[str, float]:
    """Coverage, EPE and >3 px share of the trusted pixels, pixel-weighted over ``rows``."""
    n_all = n_trusted = 0
    err_sum = bad3 = 0.0
    for r in rows:
        trusted = validity_mask(r["disparity"], r["matchability"], r["uncertainty"], config,
                                right_disparity=r.get("right_disparity"), confidence=r.get("confidence")) & r["valid"]
        err = np.abs(r["disparity"] - r["gt"])[trusted]
        n_all += int(r["valid"].sum())
        n_trusted += int(trusted.sum())
        err_sum += float(err.sum())
        bad3 += float((err > 3).sum())
    return {"coverage": 100.0 * n_trusted / max(n_all, 1),
            "epe": err_sum / n_trusted if n_trusted else float("nan"),
            "bad3": 100.0 * bad3 / n_trusted if n_trusted else float("nan")}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--n", type=int, default=30, help="number of validation pairs")
    p.add_argument("--start", type=int, default=0, help="first validation pair (a held-out check: --start 30)")
    p.add_argument("--size", type=_size, default=(384, 768), metavar="HxW")
    p.add_argument("--target-bad3", type=float, default=10.0,
                   help="largest >3 px share (%%) of the trusted pixels")
    p.add_argument("--out", type=Path, default=Path(__file__).parent / "results" / "validity.json")
    p.add_argument("--cache", type=Path, default=None,
                   help="npz of the predictions: written on the first run, read (no inference) when it exists")
    args = p.parse_args()

    engine = StereoEngine(EngineConfig())
    t0 = time.perf_counter()
    if args.cache is not None and args.cache.is_file():
        data = np.load(args.cache)
        rows = [{k: data[f"{i}_{k}"] for k in MAPS if f"{i}_{k}" in data} for i in range(args.n)]
    else:
        rows = predict_all(engine, args.n, args.size, args.start)
        if args.cache is not None:
            np.savez_compressed(args.cache, **{f"{i}_{k}": v for i, r in enumerate(rows) for k, v in r.items()})
    all_px = score(rows, ValidityConfig(min_matchability=None, max_uncertainty=None))
    all_gt = {"coverage": 100.0,
              "epe": float(np.mean(np.concatenate([np.abs(r["disparity"] - r["gt"]).ravel() for r in rows]))),
              "bad3": float(np.mean(np.concatenate([(np.abs(r["disparity"] - r["gt"]) > 3).ravel()
                                                    for r in rows]))) * 100}
    invisible = 100.0 - 100.0 * sum(int(in_right_view(r["disparity"]).sum()) for r in rows) / sum(
        r["gt"].size for r in rows)
    grid = []
    confidences = CONFIDENCE_GRID if "confidence" in rows[0] else (None,)
    for m, u, c in itertools.product(MATCHABILITY_GRID, UNCERTAINTY_GRID, confidences):
        grid.append({"min_matchability": m, "max_uncertainty": u, "min_confidence": c,
                     **score(rows, ValidityConfig(min_matchability=m, max_uncertainty=u, min_confidence=c))})
    ok = [g for g in grid if g["bad3"] <= args.target_bad3]
    chosen = max(ok, key=lambda g: g["coverage"]) if ok else None
    defaults = ValidityConfig()
    at_defaults = score(rows, defaults)
    result = {
        "command": "python bench/validity.py " + " ".join(sys.argv[1:]),
        "pairs": args.n, "size": list(args.size), "seeds": f"{VAL_SEED_OFFSET + args.start}..{VAL_SEED_OFFSET + args.start + args.n - 1}",
        "variant": engine.variant, "max_disparity": engine.max_disparity, "seconds": time.perf_counter() - t0,
        "target_bad3": args.target_bad3,
        "all_pixels": all_gt, "in_right_view_only": all_px, "invisible_percent": invisible,
        "chosen": chosen,
        "defaults": {"min_matchability": defaults.min_matchability,
                     "max_uncertainty": defaults.max_uncertainty, "min_confidence": defaults.min_confidence,
                     **at_defaults},
        "grid": grid,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=1) + "\n")
    for key in ("all_pixels", "in_right_view_only", "chosen", "defaults"):
        print(key, json.dumps(result[key]))


if __name__ == "__main__":
    main()
