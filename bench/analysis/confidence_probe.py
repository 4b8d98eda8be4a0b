"""Which per-pixel signal ranks the refined disparity's errors best? A weight-free probe of confidence maps.

The shipped matchability is the entropy of the 1/4-resolution cost volume (the paper's), low-passed and upsampled;
the refined disparity then moves by the re-match stage (``models/rematch.py``), whose own distribution over its K
offsets at full resolution is a second, finer disparity distribution. This scores, with the shipped weights and
the export's settings, the bad-2 sparsification AUC over the optimal one (``dsm_eval.confidence``; summed over a
set's pairs: ``bench/ablation.py``'s ranking) of: the matchability; the negative entropy of the re-match
distribution; the ZNCC it expects (sum_k p_k ZNCC_k); the best ZNCC; and the sum of the two entropies. Held-out
generated photo pairs (sharp and default rendering, 256x512) at scale 1, and Motorcycle (a check) at scale 1 and
enlarged 2x (PyTorch, the pair resized cubic, the maps brought back linearly).

    PYTHONPATH=. python bench/analysis/confidence_probe.py --pairs 32 \
        --json bench/results/default_model/confidence_probe.json
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[2]
for p in (ROOT, ROOT / "bench", ROOT / "bench" / "analysis"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from ablation import _ranking  # noqa: E402
from anisotropic_scale_probe import EXPORT_SETTINGS, SHIPPED_CHECKPOINT, _pair  # noqa: E402
from dsm_infer.runtime.padding import Padder  # noqa: E402
from real_pairs import load_motorcycle  # noqa: E402

SIGNALS = ("matchability", "rematch_entropy", "zncc_expected", "zncc_best", "entropy_sum")


def maps(model, left: np.ndarray, right: np.ndarray) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Refined disparity and every signal (higher: more confident) of one (H, W, 3) uint8 pair."""
    import torch  # noqa: PLC0415

    pad = Padder(left.shape[:2])
    lt, rt = (torch.from_numpy(a).permute(2, 0, 1)[None].float() for a in pad.pad(left, right))
    seen = {}

    def keep_inputs(_module, inputs, _output) -> None:
        seen["args"] = inputs

    hook = model.rematch.register_forward_hook(keep_inputs)
    with torch.no_grad():
        out = model(lt, rt)
        zncc, prob = model.rematch.distribution(*seen["args"])
    hook.remove()
    neg_entropy = (prob * torch.log(prob.clamp(min=1e-12))).sum(1)[0]
    m = out.matchability[0, 0]
    signals = {"matchability": m, "rematch_entropy": neg_entropy, "zncc_expected": (prob * zncc).sum(1)[0],
               "zncc_best": zncc.max(1).values[0], "entropy_sum": m + neg_entropy}
    return pad.unpad(out.refined[0, 0].numpy()), {k: pad.unpad(v.numpy()) for k, v in signals.items()}


def ratios(items) -> dict[str, float]:
    """Each signal's summed sparsification AUC over the summed optimal one, and the set's bad-2 %."""
    out = _ranking([d for d, *_ in items], [(g, v) for _, g, v, _ in items],
                   {name: [c[name] for *_, c in items] for name in SIGNALS})
    bad = n = 0
    for d, g, v, _ in items:
        bad += int((np.abs(d - g)[v] > 2.0).sum())
        n += int(v.sum())
    out["bad2"] = 100.0 * bad / max(n, 1)
    return out


def main(argv: list[str] | None = None) -> int:
    from models.checkpoint import load_model  # noqa: PLC0415
    from models.dataset import photo_sharp_val_batch, photo_val_batch  # noqa: PLC0415

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pairs", type=int, default=32)
    ap.add_argument("--checkpoint", type=Path, default=SHIPPED_CHECKPOINT)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    model = load_model(args.checkpoint, **EXPORT_SETTINGS).eval()
    results = {}
    for name, batch in (("photo_sharp", photo_sharp_val_batch), ("photo", photo_val_batch)):
        items = []
        for left, right, gt, valid in (_pair(b) for b in batch(args.pairs, (256, 512))):
            d, sig = maps(model, left, right)
            items.append((d, gt, valid, sig))
        results[name] = ratios(items)
        print(name, {k: round(v, 3) for k, v in results[name].items()}, flush=True)
    left, right, gt = load_motorcycle()
    valid, gt = np.isfinite(gt), np.nan_to_num(gt, nan=0.0)
    h, w = left.shape[:2]
    for enlarge in (1, 2):
        if enlarge == 1:
            d, sig = maps(model, left, right)
        else:
            big = [cv2.resize(a, (w * enlarge, h * enlarge), interpolation=cv2.INTER_CUBIC) for a in (left, right)]
            d, sig = maps(model, *big)
            d = cv2.resize(d, (w, h), interpolation=cv2.INTER_LINEAR) / enlarge
            sig = {k: cv2.resize(v, (w, h), interpolation=cv2.INTER_LINEAR) for k, v in sig.items()}
        results[f"motorcycle_x{enlarge}"] = ratios([(d, gt, valid, sig)])
        print(f"motorcycle x{enlarge}", {k: round(v, 3) for k, v in results[f'motorcycle_x{enlarge}'].items()},
              flush=True)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"pairs": args.pairs, "checkpoint": str(args.checkpoint.relative_to(ROOT)),
                                         "signals": SIGNALS, "sets": results}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
