"""Weight-free probes after the CSPN: candidate selection by ZNCC, and the re-match stage run several times.

Default: the engine's scale-1 disparity d on 12 sharp held-out photo pairs (256x512) and Motorcycle (a check);
candidates d and its local minimum / maximum over 9 and 25 px windows; each scored by the best 7x7 grey ZNCC at
offsets -1..1 px (0.5 px); the oracle takes the candidate nearest the truth, the rule the best-scoring candidate
where it beats d's score by a margin (0.02, 0.05, 0.1). Prints bad-2 (all, visible, left-only).

``--iterate``: the shipped re-match stage applied 0-3 times to the cached CSPN output (cache_frozen.py's
``c_eval.pt``), PyTorch.

    PYTHONPATH=. python bench/analysis/stage16/candidates_probe.py [--pairs 12] | --iterate --cache /tmp/probe
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import torch

ROOT = Path(__file__).resolve().parents[3]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.analysis.errors.motorcycle_errors import left_only  # noqa: E402
from bench.analysis.stage16.post_stage_probe import candidate, score_held_out  # noqa: E402
from bench.real_pairs import load_motorcycle  # noqa: E402
from dsm_data.photo.generator import generate_photo_pair  # noqa: E402
from dsm_data.photo.library import PhotoLibrary  # noqa: E402
from dsm_data.procedural import VAL_SEED_OFFSET  # noqa: E402
from dsm_infer import EngineConfig, StereoEngine  # noqa: E402
from models.dataset import sharp_photo_config  # noqa: E402
from models.rematch import zncc_scores  # noqa: E402

OFFSETS = (-1.0, -0.5, 0.0, 0.5, 1.0)
WINDOWS = (9, 25)
MARGINS = (0.02, 0.05, 0.1)


def grey(a: np.ndarray) -> torch.Tensor:
    return torch.from_numpy(a.astype(np.float32).mean(2) / 255.0)[None, None]


def bad2(items, k: int, part: str) -> float:
    errs = []
    for it in items:
        m = it["valid"] & (it["noc"] if part == "visible" else ~it["noc"] if part == "left-only" else True)
        errs.append(np.abs(it[k] - it["gt"])[m])
    return float(100 * (np.concatenate(errs) > 2).mean())


def selection(n_pairs: int) -> None:
    engine = StereoEngine(EngineConfig(scale="1"))
    lib = PhotoLibrary(None, "val")
    pairs = []
    for i in range(n_pairs):
        s = generate_photo_pair(VAL_SEED_OFFSET + i, sharp_photo_config(height=256, width=512), lib)
        pairs.append(("photo", s.left, s.right, s.disparity.astype(np.float32),
                      s.valid.astype(bool) & np.isfinite(s.disparity), s.noc.astype(bool)))
    ml, mr, mg = load_motorcycle()
    pairs.append(("motorcycle", ml, mr, mg, np.isfinite(mg), ~left_only(mg)))
    res: dict[tuple, list] = {}
    for name, left, right, gt, valid, noc in pairs:
        d = torch.from_numpy(engine.predict(left, right).disparity.astype(np.float32))[None, None]
        cands = [d]
        for w in WINDOWS:
            cands += [candidate(d, "min", w), candidate(d, "max", w)]
        scores, best = [], []
        for c in cands:
            mx, ix = zncc_scores(grey(left), grey(right), c, OFFSETS, 7)[0].max(0)
            scores.append(mx)
            best.append(c[0, 0] + torch.tensor(OFFSETS)[ix])
        scores, best = torch.stack(scores), torch.stack(best)
        c_all = torch.stack([c[0, 0] for c in cands]).numpy()
        g = np.nan_to_num(gt)
        oracle = np.take_along_axis(c_all, np.abs(c_all - g[None]).argmin(0)[None], 0)[0]
        for margin in MARGINS:
            take = scores.max(0).values > scores[0] + margin
            rule = torch.where(take, best.gather(0, scores.argmax(0)[None])[0], d[0, 0]).numpy()
            res.setdefault((name, margin), []).append(
                {"base": d[0, 0].numpy(), "rule": rule, "oracle": oracle, "gt": g, "valid": valid, "noc": noc})
    for (name, margin), items in res.items():
        print(f"{name} margin {margin}: " + " | ".join(
            f"{k} {bad2(items, k, 'all'):.2f} (visible {bad2(items, k, 'visible'):.2f}, left-only "
            f"{bad2(items, k, 'left-only'):.2f})" for k in ("base", "rule", "oracle")))


def iterate(cache: Path) -> None:
    from models.checkpoint import load_model  # noqa: PLC0415

    model = load_model(ROOT / "models/checkpoints/dsm-fast-default.pt").eval()
    held_out = torch.load(cache / "c_eval.pt")
    for n in range(4):
        def forward(left, right, d, m, n=n):
            ln, rn = model.normalize(left), model.normalize(right)
            for _ in range(n):
                d = model.rematch(ln, rn, d, m).clamp(0, 191)
            return d

        res = score_held_out(held_out, forward)
        print(f"{n} passes: " + " | ".join(f"{k}: EPE {v['epe']:.3f} bad-2 {v['bad2']:.2f}" for k, v in res.items()),
              flush=True)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pairs", type=int, default=12)
    ap.add_argument("--iterate", action="store_true")
    ap.add_argument("--cache", type=Path, default=None)
    args = ap.parse_args(argv)
    torch.set_num_threads(2)
    if args.iterate:
        if args.cache is None:
            ap.error("--iterate needs --cache (cache_frozen.py's folder)")
        iterate(args.cache)
    else:
        selection(args.pairs)
    return 0


if __name__ == "__main__":
    sys.exit(main())
