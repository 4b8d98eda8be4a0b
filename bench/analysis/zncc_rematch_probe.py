"""Probe for the fine stage's next design: does a weight-free local re-match help on the held-out photo pairs?

Around the shipped model's disparity d0 at the input's own scale, each pixel tries d0 + k/2 for |k/2| <= 3 px, scores
each by zero-mean normalised cross-correlation (ZNCC) of grey 7x7 windows (left against the right view sampled at
x - d), takes the best with a parabola through its neighbours, and keeps d0 where the best ZNCC is under 0.5: the
hand-made re-match of shared/MEASURED.md (Motorcycle at scale 1: bad-2 16.2 -> 13.1 %). Stage 14's learned fine stage
did not learn (bench/results/default_model/ship_rule_stage14.txt); this says whether the rule is worth feeding it as a
fixed input. Scored on the held-out photo validation pairs (seeds 1,000,000 + i, 256x512) and, as a check only,
Motorcycle.

The photo pairs come from named generator settings (``--generators``): ``default`` (the training default: per-view
noise up to 4 grey levels, blur, JPEG; the right view resampled bilinearly from the sharp left one), ``no_aug`` (no
photometric augmentation), ``sharp`` (both views on a 2x finer grid shrunk by area, noise up to 2:
models.dataset.photo_sharp_val_batch's settings), and the single changes between them. The same seed draws the same
scene under every setting except that supersampled ones segment the shrunk view, so their scenes differ slightly.

    python bench/analysis/zncc_rematch_probe.py [--model-dir DIR] [--photo 16] [--generators default sharp ...] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.real_pairs import load_motorcycle  # noqa: E402
from dsm_data.augment import AugmentConfig  # noqa: E402
from dsm_data.photo.generator import PhotoPairConfig, generate_photo_pair  # noqa: E402
from dsm_data.photo.library import PhotoLibrary  # noqa: E402
from dsm_data.procedural import VAL_SEED_OFFSET  # noqa: E402
from dsm_infer import EngineConfig, StereoEngine  # noqa: E402
from dsm_infer.io.atomic import atomic_path  # noqa: E402
from models.dataset import sharp_photo_config  # noqa: E402

OFFSETS = np.arange(-6, 7) / 2.0
_A = AugmentConfig()
GENERATORS = {
    "default": PhotoPairConfig(height=256, width=512),
    "no_aug": PhotoPairConfig(height=256, width=512, augment=None),
    "supersampled": PhotoPairConfig(height=256, width=512, supersample=2),
    "supersampled_no_aug": PhotoPairConfig(height=256, width=512, augment=None, supersample=2),
    "supersampled_no_noise": PhotoPairConfig(height=256, width=512, supersample=2,
                                             augment=replace(_A, noise_sigma=(0.0, 0.0))),
    "supersampled_no_blur": PhotoPairConfig(height=256, width=512, supersample=2, augment=replace(_A, blur_prob=0.0)),
    "supersampled_no_jpeg": PhotoPairConfig(height=256, width=512, supersample=2, augment=replace(_A, jpeg_prob=0.0)),
    "sharp": sharp_photo_config(height=256, width=512),
}
WINDOW = 7
MIN_ZNCC = 0.5


def rematch(left: np.ndarray, right: np.ndarray, d0: np.ndarray) -> np.ndarray:
    """The re-matched disparity (see the module docstring)."""
    gl = cv2.cvtColor(left, cv2.COLOR_BGR2GRAY).astype(np.float32)
    gr = cv2.cvtColor(right, cv2.COLOR_BGR2GRAY).astype(np.float32)
    h, w = gl.shape
    box = (WINDOW, WINDOW)
    ml = cv2.blur(gl, box)
    vl = np.maximum(cv2.blur(gl * gl, box) - ml * ml, 1e-3)
    xs = np.arange(w, dtype=np.float32)[None, :]
    ys = np.repeat(np.arange(h, dtype=np.float32)[:, None], w, axis=1)
    scores = []
    for o in OFFSETS:
        r = cv2.remap(gr, (xs - d0 - o).astype(np.float32), ys, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
        mr = cv2.blur(r, box)
        vr = np.maximum(cv2.blur(r * r, box) - mr * mr, 1e-3)
        scores.append((cv2.blur(gl * r, box) - ml * mr) / np.sqrt(vl * vr))
    s = np.stack(scores)  # (K, H, W)
    k = np.clip(s.argmax(0), 1, len(OFFSETS) - 2)
    rows, cols = np.indices((h, w))
    c0, cm, cp = s[k, rows, cols], s[k - 1, rows, cols], s[k + 1, rows, cols]
    denom = cm - 2 * c0 + cp
    frac = np.where(denom < -1e-6, 0.5 * (cm - cp) / np.where(denom < -1e-6, denom, -1.0), 0.0)
    step = OFFSETS[1] - OFFSETS[0]
    d = d0 + OFFSETS[k] + np.clip(frac, -0.5, 0.5) * step
    return np.where(s.max(0) >= MIN_ZNCC, d, d0).astype(np.float32)


def score(pred: np.ndarray, gt: np.ndarray, mask: np.ndarray) -> dict[str, float]:
    e = np.abs(pred[mask].astype(np.float64) - gt[mask])
    return {"epe": float(e.mean()), "bad1": float(100 * (e > 1).mean()), "bad2": float(100 * (e > 2).mean()),
            "bad3": float(100 * (e > 3).mean())}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--photo", type=int, default=16)
    ap.add_argument("--model-dir", type=Path, default=None,
                    help="folder of the three graphs (default: the packaged model; the probe's results are stage 13's)")
    ap.add_argument("--generators", nargs="+", choices=sorted(GENERATORS), default=["default"])
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args(argv)
    engine = StereoEngine(EngineConfig(model_dir=args.model_dir, provider="cpu", precision="fp32", scale="1"))
    lib = PhotoLibrary(None, "val")
    sets = {}
    for g in args.generators:
        key = "photo" if g == "default" else f"photo_{g}"
        sets[key] = []
        for i in range(args.photo):
            s = generate_photo_pair(VAL_SEED_OFFSET + i, GENERATORS[g], lib)
            sets[key].append((s.left, s.right, s.disparity.astype(np.float32), s.valid.astype(bool)))
    sets["motorcycle"] = []
    ml, mr, mg = load_motorcycle()
    sets["motorcycle"].append((ml, mr, mg, np.isfinite(mg)))
    out = {}
    for name, pairs in sets.items():
        before, after = [], []
        for left, right, gt, valid in pairs:
            d0 = engine.predict(left, right).disparity
            m = valid & np.isfinite(gt)
            before.append((d0, gt, m))
            after.append((rematch(left, right, d0), gt, m))

        def pooled(items):
            return score(np.concatenate([p[m] for p, g, m in items]), np.concatenate([g[m] for p, g, m in items]),
                         np.ones(sum(int(m.sum()) for _, _, m in items), bool))

        out[name] = {"pairs": len(pairs), "model_scale1": pooled(before), "rematched": pooled(after)}
        b, a = out[name]["model_scale1"], out[name]["rematched"]
        print(f"{name:<28} model at scale 1: bad-1 {b['bad1']:5.2f} bad-2 {b['bad2']:5.2f} % EPE {b['epe']:.3f} | "
              f"re-matched: bad-1 {a['bad1']:5.2f} bad-2 {a['bad2']:5.2f} % EPE {a['epe']:.3f}", flush=True)
    if args.json:
        with atomic_path(args.json) as tmp:
            tmp.write_text(json.dumps({"offsets_px": OFFSETS.tolist(), "window": WINDOW, "min_zncc": MIN_ZNCC,
                                       "generators": args.generators, **out}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
