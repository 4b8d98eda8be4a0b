"""One benchmark configuration, measured in a fresh process so that its peak memory is its own.

``run.py`` writes a JSON spec and runs ``python bench/bench_worker.py SPEC``; the worker measures one
backend on one input pair and writes its findings to ``spec["result"]``. Kinds:

``engine``  the onnxruntime :class:`~dsm_infer.engine.StereoEngine` (torch is never imported here, so the
            memory is what a deployed engine uses);
``torch``   PyTorch eager on the same weights (a checkpoint), the same padding, in ``inference_mode``;
``sgbm``    OpenCV StereoSGBM (see ``sgbm_ref.py``);
``folder``  ``dsm_infer.batch.pipeline`` over a folder of PNG pairs, decode and encode included.

Every kind runs ``warmup`` untimed calls, then ``repeats`` timed ones, and reports all timings (the
caller takes medians), the memory after imports, after loading, and the process's peak (``VmHWM``).
"""

from __future__ import annotations

import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout, not an installed copy
from machine import rss_mb  # noqa: E402


def _config_dict(cfg) -> dict:
    """JSON-able EngineConfig (every field, whatever this checkout's EngineConfig has)."""
    import dataclasses

    return {f.name: (str(v) if isinstance(v, Path) else list(v) if isinstance(v, tuple) else v)
            for f in dataclasses.fields(cfg) for v in [getattr(cfg, f.name)]}


def _engine_config(spec: dict):
    """The EngineConfig of an ``engine`` or ``folder`` spec (backend, scale and tiling as the spec says)."""
    from dsm_infer.config import EngineConfig

    extra = {k: spec[k] for k in ("provider", "precision", "scale", "max_memory") if spec.get(k) is not None}
    if spec.get("tile_pixels") is not None:
        extra["tile_pixels"] = spec["tile_pixels"]
    return EngineConfig(model_dir=Path(spec["model_dir"]), refine=True, threads=spec["threads"],
                        cpu_mem_arena=spec.get("cpu_mem_arena", False), **extra)


def _load_pair(path: str) -> tuple[np.ndarray, np.ndarray]:
    with np.load(path) as z:
        return np.ascontiguousarray(z["left"]), np.ascontiguousarray(z["right"])


def run_engine(spec: dict) -> dict:
    """Time ``StereoEngine.predict``; optionally save its maps for the parity check."""
    from dsm_infer.engine import StereoEngine

    rss_import = rss_mb()["rss_mb"]
    left, right = _load_pair(spec["pair"])
    engine = StereoEngine(_engine_config(spec))
    rss_model = rss_mb()["rss_mb"]
    tiles = engine.tile_plan(left.shape[:2])  # (measures the model's memory first where the graphs lack it)
    strip = engine.strip_plan(left.shape[:2])
    first_s = None
    for k in range(spec["warmup"]):
        t0 = time.perf_counter()
        engine.predict(left, right)
        if k == 0:
            first_s = time.perf_counter() - t0
    times, stages, res = [], {}, None
    for _ in range(spec["repeats"]):
        t0 = time.perf_counter()
        res = engine.predict(left, right)
        times.append(time.perf_counter() - t0)
        for k, v in res.timings.items():
            stages.setdefault(k, []).append(v)
    if spec.get("save") and res is not None:
        np.savez(spec["save"], disparity=res.disparity, initial=res.initial)
    return {"times": times, "stages": stages, "tiles": len(tiles), "tile_hw": list(tiles[0].shape),
            "strip_mode": strip is not None, "strip_rows": strip,
            "backend": engine.backend.label, "first_run_s": first_s,
            "variant": engine.variant, "max_disparity": engine.max_disparity,
            "engine_config": _config_dict(engine.config),
            "rss_import_mb": rss_import, "rss_model_mb": rss_model, **rss_mb()}


def run_torch(spec: dict) -> dict:
    """Time PyTorch eager on the checkpoint, padded exactly as the engine pads; count conv FLOPs."""
    import torch

    from conv_flops import count_conv_flops
    from dsm_infer import contract as C
    from dsm_infer.runtime.padding import Padder
    from models.checkpoint import load_model

    torch.set_num_threads(spec["threads"])
    rss_import = rss_mb()["rss_mb"]
    left, right = _load_pair(spec["pair"])
    net = load_model(spec["checkpoint"]).eval()
    rss_model = rss_mb()["rss_mb"]
    padder = Padder(left.shape[:2], multiple=C.STRIDE, mode="edge")
    lp, rp = padder.pad(left, right)
    tl = torch.from_numpy(np.ascontiguousarray(lp.transpose(2, 0, 1)[None], dtype=np.float32))
    tr = torch.from_numpy(np.ascontiguousarray(rp.transpose(2, 0, 1)[None], dtype=np.float32))

    def forward() -> tuple[dict[str, float], torch.Tensor, torch.Tensor]:
        t0 = time.perf_counter()
        score = net.score(tl, tr)
        t1 = time.perf_counter()
        disp, m, _ = net.matchability(score, tl)
        del score
        t2 = time.perf_counter()
        ref = net.refine(tl, disp, m, tr if net.refine_needs_right else None)
        t3 = time.perf_counter()
        return {"score": t1 - t0, "matchability": t2 - t1, "refine": t3 - t2}, disp, ref

    with torch.inference_mode():
        with count_conv_flops(net) as counter:
            forward()  # the FLOP count doubles as the first warm-up
        for _ in range(max(spec["warmup"] - 1, 0)):
            forward()
        times, stages = [], {}
        disp = ref = None
        for _ in range(spec["repeats"]):
            t0 = time.perf_counter()
            st, disp, ref = forward()
            times.append(time.perf_counter() - t0)
            for k, v in st.items():
                stages.setdefault(k, []).append(v)
    if spec.get("save") and ref is not None:
        np.savez(spec["save"], disparity=np.ascontiguousarray(padder.unpad(ref.numpy()[0, 0])),
                 initial=np.ascontiguousarray(padder.unpad(disp.numpy()[0, 0])))
    return {"times": times, "stages": stages, "conv_flops": counter["flops"], "conv_calls": counter["calls"],
            "flops_by_type": counter["by_type"], "padded_hw": list(padder.padded_hw),
            "rss_import_mb": rss_import, "rss_model_mb": rss_model, **rss_mb()}


def run_sgbm(spec: dict) -> dict:
    """Time StereoSGBM (raw compute) and, separately, the devkit hole filling."""
    import cv2

    from dsm_eval.kitti.devkit import interpolate_background
    from sgbm_ref import SGBMConfig, make_sgbm, sgbm_disparity

    cv2.setNumThreads(spec["threads"])
    rss_import = rss_mb()["rss_mb"]
    left, right = _load_pair(spec["pair"])
    cfg = SGBMConfig()
    matcher = make_sgbm(cfg)
    for _ in range(spec["warmup"]):
        sgbm_disparity(matcher, left, right)
    times, fill, density = [], [], 0.0
    for _ in range(spec["repeats"]):
        t0 = time.perf_counter()
        disp, valid = sgbm_disparity(matcher, left, right)
        t1 = time.perf_counter()
        interpolate_background(disp, valid)
        fill.append(time.perf_counter() - t1)
        times.append(t1 - t0)
        density = float(valid.mean())
    return {"times": times, "fill_times": fill, "density": density, "settings": cfg.to_dict(),
            "rss_import_mb": rss_import, "rss_model_mb": rss_import, **rss_mb()}


def run_folder(spec: dict) -> dict:
    """Folder mode over ``pairs_dir/{left,right}``: wall time including decode/encode, and inference alone."""
    from dsm_infer.engine import StereoEngine
    from dsm_infer.io.imageio import read_image
    from dsm_infer.batch.pipeline import pair_folders, run_pairs

    rss_import = rss_mb()["rss_mb"]
    root = Path(spec["pairs_dir"])
    engine = StereoEngine(_engine_config(spec))
    rss_model = rss_mb()["rss_mb"]
    pairs, _, _ = pair_folders(root / "left", root / "right")
    images = [(read_image(p.left), read_image(p.right)) for p in pairs]
    # Warm the sessions up on the first pair (untimed), as the pure-inference runs are warmed up.
    engine.predict(*images[0])
    # Rounds alternate pure inference over the same pairs (decoded beforehand, nothing written) with the
    # folder run, so that both see the same machine: on a shared VM the load moves within minutes.
    folder_s, pure_s, infer_s, done = [], [], [], 0
    for k in range(spec.get("rounds", 2)):
        t0 = time.perf_counter()
        for left, right in images:
            engine.predict(left, right)
        pure_s.append((time.perf_counter() - t0) / len(images))
        out = Path(spec["out_dir"]) / f"round{k}"
        out.mkdir(parents=True, exist_ok=True)
        summary = run_pairs(engine, pairs, out)
        done = summary.done
        if done:
            folder_s.append(summary.seconds / done)
            infer_s.append(summary.inference_seconds / done)
    return {"pairs": len(pairs), "done": done, "failed": len(summary.failed),
            "s_per_pair": statistics.median(folder_s) if folder_s else None,
            "inference_s_per_pair": statistics.median(infer_s) if infer_s else None,
            "pure_s_per_pair": statistics.median(pure_s), "rounds": len(pure_s),
            "rss_import_mb": rss_import, "rss_model_mb": rss_model, **rss_mb()}


KINDS = {"engine": run_engine, "torch": run_torch, "sgbm": run_sgbm, "folder": run_folder}


def main(argv: list[str]) -> int:
    """Entry point: ``bench_worker.py SPEC_JSON``; writes the findings to the spec's ``result`` path."""
    if len(argv) != 1:
        print("usage: bench_worker.py SPEC_JSON (run by bench/run.py)", file=sys.stderr)
        return 2
    spec = json.loads(Path(argv[0]).read_text())
    result = KINDS[spec["kind"]](spec)
    Path(spec["result"]).write_text(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
