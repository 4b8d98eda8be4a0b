"""A/B of two refine graphs on OpenVINO, alternating, at one static shape: the cost a refine-graph change adds.

Why: this machine's timings drift by more than the few tens of ms a stage adds, so the two graphs run in turns
(A, B, A, B, ...) on the same inputs, and the median of the per-round differences B - A is the figure. With
``--engine`` A and B are model folders and each round is one whole ``StereoEngine.predict`` at scale 1 on a
textured pair of the size (the engine's default backend: openvino-int8 where the folder has int8 graphs).

    PYTHONPATH=. python bench/analysis/stage27/ab_refine.py dsm_infer/weights/refine.int8.xml \
        /tmp/export27c/refine.int8.xml --rounds 8
    PYTHONPATH=. python bench/analysis/stage27/ab_refine.py dsm_infer/weights /tmp/export27c --engine \
        --height 375 --width 1242
    PYTHONPATH=. python bench/analysis/stage27/ab_refine.py dsm_infer/weights dsm_infer/weights --engine \
        --b-fills-occlusions --height 375 --width 1242
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np


def feeds(model, h: int, w: int, seed: int = 0) -> dict:
    """Plausible inputs by name: images 0..255, disparity 0..64 px, matchability -2..0 nats, SGBM valid 0/1."""
    rng = np.random.default_rng(seed)
    out = {}
    for port in model.inputs:
        name = port.get_any_name()
        c = 3 if name in ("left", "right") else 1
        if name in ("left", "right"):
            x = rng.uniform(0, 255, (1, c, h, w))
        elif name == "matchability":
            x = rng.uniform(-2, 0, (1, c, h, w))
        elif name == "sgbm_valid":
            x = (rng.uniform(0, 1, (1, c, h, w)) > 0.2)
        else:
            x = rng.uniform(0, 64, (1, c, h, w))
        out[name] = x.astype(np.float32)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("a", type=Path)
    ap.add_argument("b", type=Path)
    ap.add_argument("--height", type=int, default=384)
    ap.add_argument("--width", type=int, default=1248)
    ap.add_argument("--rounds", type=int, default=8)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--engine", action="store_true", help="A and B are model folders: time whole predictions")
    ap.add_argument("--b-fills-occlusions", action="store_true",
                    help="with --engine: B runs with EngineConfig.fill_occlusions (A as B's folder without it: the "
                         "option's cost)")
    args = ap.parse_args(argv)
    compiled, inputs = (engines if args.engine else graphs)(args)
    for c, x in zip(compiled, inputs):  # warm-up
        c(x)
    times = ([], [])
    for _ in range(args.rounds):
        for i, (c, x) in enumerate(zip(compiled, inputs)):
            t0 = time.perf_counter()
            c(x)
            times[i].append(time.perf_counter() - t0)
    diff = [b - a for a, b in zip(*times)]
    res = {"a": str(args.a), "b": str(args.b), "engine": args.engine, "b_fills_occlusions": args.b_fills_occlusions, "shape": [args.height, args.width],
           "threads": args.threads, "rounds": args.rounds, "a_median_s": statistics.median(times[0]),
           "b_median_s": statistics.median(times[1]), "b_minus_a_median_s": statistics.median(diff)}
    print(json.dumps(res, indent=1))
    if args.json:
        args.json.write_text(json.dumps(res, indent=2) + "\n")
    return 0


def engines(args):
    """Two engines (scale 1, the default backend) and, for each, the same textured pair shifted by 9 px."""
    from dsm_infer.config import EngineConfig
    from dsm_infer.engine import StereoEngine

    rng = np.random.default_rng(0)
    noise = rng.uniform(0, 255, (args.height, args.width + 9)).astype(np.float32)
    texture = np.clip(stretched_blur(noise), 0, 255).astype(np.uint8)
    left = np.repeat(texture[:, 9:, None], 3, axis=2)
    right = np.repeat(texture[:, :-9, None], 3, axis=2)
    calls = []
    for folder, fill in ((args.a, False), (args.b, args.b_fills_occlusions)):
        eng = StereoEngine(EngineConfig(model_dir=folder, scale="1x", threads=args.threads, fill_occlusions=fill))
        calls.append(lambda x, eng=eng: eng.predict(*x))
    return calls, [(left, right)] * 2


def stretched_blur(x):
    """Blurred noise with its contrast stretched back (a texture SGBM and the network both match)."""
    import cv2

    return cv2.GaussianBlur(x, (0, 0), 1.5) * 3 - 255


def graphs(args):
    """Two compiled refine graphs (static shape, f32 where not quantized) and their inputs."""
    import openvino as ov

    core = ov.Core()
    compiled, inputs = [], []
    for path in (args.a, args.b):
        model = core.read_model(str(path))
        x = feeds(model, args.height, args.width)
        model.reshape({k: v.shape for k, v in x.items()})
        compiled.append(core.compile_model(model, "CPU", {"INFERENCE_NUM_THREADS": args.threads,
                                                          "PERFORMANCE_HINT": "LATENCY",
                                                          "INFERENCE_PRECISION_HINT": "f32"}))
        inputs.append(x)
    return compiled, inputs


if __name__ == "__main__":
    sys.exit(main())
