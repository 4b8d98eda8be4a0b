"""Does the input's enlargement help along x (where disparity is measured) or along y? A weight-free probe.

The shipped model gains much on Motorcycle when ``--scale auto`` runs it enlarged 2x (bad-2 12.1 -> 8.5 %) at four
times the pixels. This enlarges the pair by (sx, sy) with cubic interpolation, runs the packaged engine at scale 1,
divides the disparity by sx and shrinks it back (linear), on held-out generated photo pairs (sharp and default
rendering, 256x512; only pairs whose largest disparity is at most ``--max-disparity`` px, so a 2x enlargement stays
within the network's 192 candidates) and on Motorcycle (a check). bad-2 % pooled over each set's pixels.

    PYTHONPATH=. python bench/analysis/anisotropic_scale_probe.py --pairs 32 \
        --json bench/results/default_model/anisotropic_scale_probe.json
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[2]
for p in (ROOT, ROOT / "bench"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from dsm_infer.config import EngineConfig  # noqa: E402
from dsm_infer.engine import StereoEngine  # noqa: E402
from real_pairs import load_motorcycle  # noqa: E402

STRETCHES = ((1.0, 1.0), (2.0, 1.0), (1.0, 2.0), (1.5, 1.5), (2.0, 2.0))


#: The shipped weights and their export's weight-free settings (docs/model-card.md), for the probes that run the
#: model in PyTorch.
SHIPPED_CHECKPOINT = ROOT / "models" / "checkpoints" / "dsm-fast-default.pt"
EXPORT_SETTINGS = {"softargmin_window": 12, "refine_iterations": 24, "matchability_lowpass": True}


def _pair(batch) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    def img(t):
        return t[0].permute(1, 2, 0).numpy().astype(np.uint8)

    return img(batch["left"]), img(batch["right"]), batch["disparity"][0, 0].numpy(), batch["valid"][0, 0].numpy() > 0.5


def bad2_stretched(engine: StereoEngine, pairs, sx: float, sy: float) -> tuple[float, float]:
    """Pooled bad-2 (%) of ``pairs`` run enlarged by (sx, sy), and the engine's seconds for them all."""
    bad = total = 0
    seconds = 0.0
    for left, right, gt, valid in pairs:
        h, w = left.shape[:2]
        size = (int(round(w * sx)), int(round(h * sy)))
        ls, rs = (cv2.resize(x, size, interpolation=cv2.INTER_CUBIC) for x in (left, right))
        t0 = time.perf_counter()
        d = engine.predict(ls, rs).disparity
        seconds += time.perf_counter() - t0
        d = cv2.resize(d / (size[0] / w), (w, h), interpolation=cv2.INTER_LINEAR)
        err = np.abs(d - gt)[valid]
        bad += int((err > 2.0).sum())
        total += err.size
    return 100.0 * bad / max(total, 1), seconds


def probe_arguments(doc: str) -> argparse.ArgumentParser:
    """The enlargement probes' shared options: ``--pairs``, ``--max-disparity``, ``--json``."""
    ap = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    ap.add_argument("--pairs", type=int, default=32, help="held-out pairs drawn per photo set (before the filter)")
    ap.add_argument("--max-disparity", type=float, default=90.0)
    ap.add_argument("--json", type=Path)
    return ap


def probe_sets(pairs: int, max_disparity: float) -> dict[str, list]:
    """Held-out photo pairs (sharp and default rendering, 256x512) whose largest disparity is at most
    ``max_disparity``, and Motorcycle: name -> [(left, right, gt, valid)]."""
    from models.dataset import photo_sharp_val_batch, photo_val_batch  # noqa: PLC0415

    sets = {"photo_sharp": [_pair(b) for b in photo_sharp_val_batch(pairs, (256, 512))],
            "photo": [_pair(b) for b in photo_val_batch(pairs, (256, 512))]}
    sets = {k: [p for p in v if p[2][p[3]].max() <= max_disparity] for k, v in sets.items()}
    ml, mr, mgt = load_motorcycle()
    sets["motorcycle"] = [(ml, mr, np.nan_to_num(mgt, nan=0.0), np.isfinite(mgt))]
    return sets


def write_report(args: argparse.Namespace, pair_sets: dict[str, list], **results) -> None:
    """The probe's JSON (where ``--json`` is given): pairs per set, the disparity filter, and ``results``."""
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"pairs": {k: len(v) for k, v in pair_sets.items()},
                                         "max_disparity": args.max_disparity, **results}, indent=1) + "\n")


def main(argv: list[str] | None = None) -> int:
    args = probe_arguments(__doc__).parse_args(argv)
    sets = probe_sets(args.pairs, args.max_disparity)
    engine = StereoEngine(EngineConfig(scale="1x", provider="cpu", precision="fp32"))
    rows = []
    print({k: len(v) for k, v in sets.items()}, f"pairs (photo sets: largest disparity <= {args.max_disparity:g} px)")
    for sx, sy in STRETCHES:
        row = {"sx": sx, "sy": sy}
        for name, pairs in sets.items():
            row[name], row[f"{name}_s"] = bad2_stretched(engine, pairs, sx, sy)
        rows.append(row)
        print(f"x{sx:g} y{sy:g}: " + "  ".join(f"{k} bad-2 {row[k]:6.2f} %" for k in sets), flush=True)
    write_report(args, sets, rows=rows)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
