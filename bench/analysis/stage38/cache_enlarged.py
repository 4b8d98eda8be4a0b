"""Stage 38: a cache of what the refine graph of enlarged runs sees, for refitting its stages.

An enlarged run (``--scale auto`` on a small pair) feeds the network the pair enlarged 2x, bicubic
(``dsm_infer.runtime.scaling.resize_views``), and its refine graph (``contract.REFINE_ENLARGED``: the CSPN, the
fusion with SGBM's candidate, no re-match; the confidence) reads SGBM run on the enlarged pair with its range from
the initial disparity, as the engine runs it. Stage 25's cache (``stage16/cache_frozen.py``) holds crops as
rendered, which the scale-1 graph sees. Here each crop of stage 15's mix (fresh seeds from ``--seed``) gives a
random window of half its size whose 99.9th-percentile disparity lets ``auto`` enlarge it 2x (at most ``RANGE_USE``
of the range), enlarged 2x as the engine does, with its truth doubled and repeated over each 2x2 block (nearest).
For each, the frozen shipped model's CSPN disparity, initial disparity and matchability, and SGBM's filled candidate
and validity. Held-out sets built the same way from the held-out photo pairs (24 sharp, 16 default, 256x512,
windows of 128x256): ``c_eval.pt``.

    PYTHONPATH=. python bench/analysis/stage38/cache_enlarged.py --train 1600 --out /tmp/probe_enl
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import torch

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.analysis.stage16.cache_frozen import CHECKPOINT, RECIPE  # noqa: E402
from bench.analysis.stage25.sgbm_fusion_probe import with_sgbm  # noqa: E402
from dsm_infer.runtime.scaling import DISPARITY_PERCENTILE, RANGE_USE  # noqa: E402
from models.checkpoint import load_model  # noqa: E402
from models.dataset import photo_sharp_val_batch, photo_val_batch  # noqa: E402
from models.recipe import train_config  # noqa: E402
from models.train_data import make_train_set  # noqa: E402

#: Keys of a cached item, and of the training cache's stacked tensors.
KEYS = ("left", "right", "dcspn", "dinit", "m", "ds", "sv", "gt", "valid", "noc")


def enlarge_window(left, right, gt, valid, noc, g: torch.Generator, max_disparity: int, tries: int = 8):
    """A random half-size window of a (3, H, W) pair that ``auto`` would enlarge 2x, enlarged 2x as the engine does
    (bicubic on the 8-bit images), its truth doubled over 2x2 blocks; ``None`` where ``tries`` windows all reach
    beyond the range."""
    h, w = left.shape[-2] // 2, left.shape[-1] // 2
    for _ in range(tries):
        y = int(torch.randint(0, left.shape[-2] - h + 1, (1,), generator=g))
        x = int(torch.randint(0, left.shape[-1] - w + 1, (1,), generator=g))
        d = gt[0, y:y + h, x:x + w]
        if float(np.percentile(d.numpy(), DISPARITY_PERCENTILE)) * 2 > RANGE_USE * max_disparity:
            continue

        def image(t):
            u8 = t[:, y:y + h, x:x + w].round().clamp(0, 255).byte().permute(1, 2, 0).numpy()
            big = cv2.resize(u8, (2 * w, 2 * h), interpolation=cv2.INTER_CUBIC)
            return torch.from_numpy(big.astype(np.float32)).permute(2, 0, 1).contiguous()

        def block(t):
            return t[..., y:y + h, x:x + w].repeat_interleave(2, -2).repeat_interleave(2, -1)

        return image(left), image(right), 2 * block(gt), block(valid).bool(), block(noc).bool()
    return None


def frozen_enlarged(model, left, right) -> dict[str, torch.Tensor]:
    """The shipped model's maps on enlarged (B, 3, H, W) pairs, what the refine graph of enlarged runs reads."""
    with torch.no_grad():
        d, m, _ = model.matchability(model.score(left, right), left)
        dc = model.refinement(model.normalize(left), d, -m)
    sg = [with_sgbm(left[i:i + 1], right[i:i + 1], d[i:i + 1]) for i in range(left.shape[0])]
    return dict(dcspn=dc, dinit=d, m=m, ds=torch.cat([s[0] for s in sg]), sv=torch.cat([s[1] for s in sg]))


def build(model, samples, n: int, g: torch.Generator) -> list[dict]:
    """Up to ``n`` cached items from ``samples`` (an iterable of dicts with left/right/disparity/valid/noc)."""
    out, t0 = [], time.time()
    for s in samples:
        if len(out) >= n:
            break
        e = enlarge_window(s["left"], s["right"], s["disparity"], s["valid"], s.get("noc", s["valid"]), g,
                           model.cfg.max_disparity)
        if e is None:
            continue
        left, right, gt, valid, noc = (t[None] for t in e)
        out.append(dict(left=left, right=right, gt=gt, valid=valid, noc=noc, **frozen_enlarged(model, left, right)))
        if len(out) % 200 == 0:
            print(f"{len(out)} items, {time.time() - t0:.0f} s", flush=True)
    return out


def squeeze(b: dict) -> dict:
    return {k: (v[0] if torch.is_tensor(v) and v.dim() == 4 else v) for k, v in b.items()}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--train", type=int, default=1600)
    ap.add_argument("--seed", type=int, default=930000)
    args = ap.parse_args(argv)
    torch.set_num_threads(2)
    model = load_model(CHECKPOINT).eval()
    args.out.mkdir(parents=True, exist_ok=True)
    g = torch.Generator().manual_seed(38)
    held = {name: build(model, (squeeze(b) for b in batch), len(batch), g)
            for name, batch in (("sharp", photo_sharp_val_batch(24, (256, 512))),
                                ("photo", photo_val_batch(16, (256, 512))))}
    print({k: len(v) for k, v in held.items()}, "held-out items", flush=True)
    torch.save(held, args.out / "c_eval.pt")
    ds = make_train_set(train_config(RECIPE, seed_offset=args.seed))
    items = build(model, (ds[i] for i in range(len(ds))), args.train, g)
    cache = {k: torch.cat([it[k] for it in items]) for k in KEYS}
    cache["left"], cache["right"] = cache["left"].half(), cache["right"].half()
    torch.save(cache, args.out / "c_train.pt")
    print(f"wrote {args.out}: {len(items)} training items", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
