"""Stage 33's choice: how an enlarged run's maps come back, among a handful, on stage 30's seen pairs.

Through the engine on ``auto``'s backend with ``--scale auto`` (which enlarges them 2x), held-out generated photo
pairs ``--first``..``--last`` (sharp and default rendering, 256x512; 0..31 are stage 30's, the pairs the choice was
made on) and Motorcycle (a check). From the network-size maps: ``shipped`` (bilinear, before stage 33), the 2x2
block's most confident value (``pick``), or the block's mean unless it spans more than ``t`` px, then the most
confident value (``hyb{t}``); the confidence the block's mean (``cmean``), lowest (``cmin``) or the picked pixel's
(``cpick``). bad-2 / EPE pooled, the confidence's AUC over the optimal (mean curve) and its absolute AUC.

    PYTHONPATH=. python bench/analysis/stage33/block_choice_probe.py \
        --json bench/results/default_model/analysis_stage33/block_choice_probe.json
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
from bench.analysis.stage30.occlusion_fill_probe import write_result  # noqa: E402
from bench.analysis.stage33.block_restore_probe import Pooled, linear  # noqa: E402
from dsm_infer import engine as E  # noqa: E402
from dsm_infer.config import EngineConfig  # noqa: E402

THRESHOLDS = (0.5, 1.0, 2.0)


def candidates(nd: np.ndarray, nc: np.ndarray, hw: tuple[int, int]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """name -> (disparity, confidence) at the input size from 2x network-size maps."""
    h, w = hw
    if nd.shape != (2 * h, 2 * w):
        nd, nc = cv2.resize(nd, (2 * w, 2 * h)), cv2.resize(nc, (2 * w, 2 * h))

    def blocks(a):
        return np.stack([a[0::2, 0::2], a[0::2, 1::2], a[1::2, 0::2], a[1::2, 1::2]], -1)

    bd, bc = blocks(nd) * 0.5, blocks(nc)
    pick = np.take_along_axis(bd, bc.argmax(-1)[..., None], -1)[..., 0]
    c_pick, c_mean, c_min = bc.max(-1), bc.mean(-1), bc.min(-1)
    shipped = linear(nd, nc, hw, 0.5)
    out = {"shipped": shipped, "shipped_cmin": (shipped[0], c_min), "pick_cpick": (pick, c_pick),
           "pick_cmin": (pick, c_min)}
    spread = bd.max(-1) - bd.min(-1)
    for t in THRESHOLDS:
        edge = spread > t
        d = np.where(edge, pick, bd.mean(-1))
        out[f"hyb{t:g}_cmean"] = (d, np.where(edge, c_pick, c_mean))
        out[f"hyb{t:g}_cmin"] = (d, c_min)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--first", type=int, default=0)
    ap.add_argument("--last", type=int, default=32)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    sets = probe_sets(args.last, 1e9)
    captured = {}
    run = E.StereoEngine._predict

    def keep(self, left, right, **kw):
        captured["net"] = run(self, left, right, **kw)
        return captured["net"]

    E.StereoEngine._predict = keep
    engine = E.StereoEngine(EngineConfig(scale="auto"))
    out: dict = {"backend": engine.backend.label, "first": args.first, "last": args.last, "sets": {}}
    for name in ("motorcycle", "photo_sharp", "photo"):
        pairs = sets[name] if name == "motorcycle" else sets[name][args.first:args.last]
        acc: dict[str, Pooled] = {}
        for left, right, gt, valid in pairs:
            if engine.predict(left, right).scale != 0.5:
                continue
            net = captured["net"]
            for k, (d, c) in candidates(net.disparity, net.confidence, gt.shape).items():
                acc.setdefault(k, Pooled()).add(d, gt, valid, c)
        rows = {k: a.result() for k, a in acc.items()}
        out["sets"][name] = rows
        print(name, json.dumps(rows), flush=True)
    write_result(args.json, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
