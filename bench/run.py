"""Speed benchmark of the DSM engine (issue "Performance"): onnxruntime vs PyTorch eager vs OpenCV SGBM.

DSM is "Learning Stereo Matchability in Disparity Regression Networks" (Zhang et al., ICPR 2020). For every
variant and size this measures, side by side in one run:

* the onnxruntime engine (``dsm_infer.engine.StereoEngine``, refinement on) on every backend
  (``--backends``: onnxruntime's CPU provider, OpenVINO fp32, OpenVINO bf16; each row's ``engine_s`` is the
  backend ``auto`` picks, named in ``backend``, and ``engine_s_by_backend`` has them all) and PyTorch eager on
  *identical* weights: the same randomised (or ``--checkpoint``-loaded) network is exported to a
  temporary folder, and the two outputs are compared (``parity_max_abs_px``, expected <= 1e-3 px);
* OpenCV StereoSGBM (192 disparities, 3-way, block 5, P1/P2 = 8/32 * 3 * 5^2; ``sgbm_ref.py``);
* per-graph times of the engine (``StereoResult.timings``), medians over ``--repeats`` runs after
  ``--warmup`` runs;
* conv GFLOPs per pair (2 x MACs of every Conv/ConvTranspose, counted with forward hooks in PyTorch) and the
  achieved GFLOP/s against this machine's fp32 matmul rate and its bf16 matmul rate (2048^3, numpy and
  torch, measured in the same run);
* peak RSS of every configuration, each measured in a fresh subprocess (``bench_worker.py``, ``VmHWM``)
  so the figures do not mix;
* folder-mode throughput (``dsm_infer.batch.pipeline`` over ``--folder-pairs`` PNG pairs, decode and encode
  included) against pure inference;
* with ``--big``, a 3840x2160 pair through the engine's tiling (time and peak RSS).

Usage::

    python bench/run.py                                   # dsm-fast and dsm at 375x1242 and 540x960
    python bench/run.py --variants dsm-fast --big --json bench.json
    python bench/run.py --quick --json /tmp/q.json        # seconds; what tests/test_bench.py runs

The machine must be quiet for figures worth quoting: every backend uses ``--threads`` threads (default: all
usable cores), and the load average at the start and end is recorded in the JSON.
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout, not an installed copy
from cli_args import setup_logging, size_type  # noqa: E402
from machine import cpu_ticks, loadavg, machine_info, matmul_gflops, steal_fraction, usable_cores  # noqa: E402
from sgbm_ref import SGBMConfig  # noqa: E402

logger = logging.getLogger("bench.run")

HERE = Path(__file__).resolve().parent
WORKER = HERE / "bench_worker.py"
DEFAULT_SIZES = ((375, 1242), (540, 960))
DEFAULT_VARIANTS = ("dsm-fast", "dsm")
BIG_SIZE = (2160, 3840)
QUICK_SIZE = (128, 256)
QUICK_VARIANT = "dsm-test"
BACKEND_LABELS = ("cpu-fp32", "openvino-fp32", "openvino-bf16", "openvino-int8")
#: The export's own parity tolerance (export.export.PARITY_ATOL_PX), restated for the report.
PARITY_TOL_PX = 1e-3
#: Size at which conv FLOPs per pixel are counted for the tiled run (FLOPs scale exactly with H*W for
#: sizes that are multiples of the stride).
FLOPS_REF_HW = (128, 256)


parse_size = size_type("375x1242")


def build_parser() -> argparse.ArgumentParser:
    """The command line (see the module docstring)."""
    from models.variants import VARIANTS  # torch-free: --help works without torch
    p = argparse.ArgumentParser(prog="bench/run.py", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("--sizes", nargs="+", type=parse_size, default=list(DEFAULT_SIZES), metavar="HxW",
                   help="image sizes, HEIGHTxWIDTH")
    p.add_argument("--cpu-mem-arena", action="store_true",
                   help="turn onnxruntime's CPU memory arena on in the engine (EngineConfig.cpu_mem_arena)")
    p.add_argument("--variants", nargs="+", choices=list(VARIANTS), default=list(DEFAULT_VARIANTS),
                   help="model variants")
    p.add_argument("--repeats", type=int, default=5, help="timed runs per configuration (medians reported)")
    p.add_argument("--warmup", type=int, default=1, help="untimed runs before the timed ones")
    p.add_argument("--threads", type=int, default=0,
                   help="threads for every backend (onnxruntime, torch, OpenCV); 0 = all usable cores")
    p.add_argument("--checkpoint", type=Path, default=None,
                   help="trained PyTorch checkpoint to benchmark (its variant replaces --variants); "
                        "default: seeded random weights of each variant")
    p.add_argument("--seed", type=int, default=0, help="seed of the random weights")
    p.add_argument("--softargmin-window", type=int, default=None,
                   help="weight-free override of the network's soft-argmin window (dsm export --softargmin-window), "
                        "for PyTorch and the engine alike (default: the checkpoint's)")
    p.add_argument("--refine-iterations", type=int, default=None,
                   help="weight-free override of the CSPN steps (dsm export --refine-iterations), for PyTorch and "
                        "the engine alike (default: the checkpoint's)")
    p.add_argument("--folder-pairs", type=int, default=4,
                   help="pairs in the folder-mode throughput run per configuration (0: skip)")
    p.add_argument("--big", action="store_true", help="also run one big pair (--big-size) through the tiling")
    p.add_argument("--big-size", type=parse_size, default=BIG_SIZE, metavar="HxW", help="size of the --big pair")
    p.add_argument("--big-repeats", type=int, default=1, help="timed runs of the big pair (no warm-up)")
    p.add_argument("--tile-pixels", type=int, default=None,
                   help="engine tile cap in pixels (default: EngineConfig's)")
    p.add_argument("--max-memory", type=int, default=None, help="engine memory budget, MB (default: EngineConfig's)")
    p.add_argument("--backends", nargs="+", choices=BACKEND_LABELS, default=None,
                   help="engine backends measured side by side (default: every one available here)")
    p.add_argument("--scale", default="1",
                   help="EngineConfig.scale of the engine (1: the pair as given, as PyTorch runs it)")
    p.add_argument("--no-torch", action="store_true", help="skip PyTorch eager (and so the parity check)")
    p.add_argument("--no-int8", action="store_true",
                   help="skip openvino-int8 (else the benchmarked model is quantized with NNCF, export/int8.py: "
                        "behind the accuracy gate for a --checkpoint, ungated for random weights, whose bad-2 "
                        "means nothing)")
    p.add_argument("--int8-from", type=Path, default=None, metavar="DIR",
                   help="take the int8 graphs from this model folder (e.g. dsm_infer/weights) where its fp32 initial "
                        "graph is the exported one, byte for byte, instead of quantizing again")
    p.add_argument("--timeout", type=float, default=3600.0, help="seconds allowed per measurement subprocess")
    p.add_argument("--json", type=Path, default=None, metavar="PATH", help="write the results as JSON")
    p.add_argument("--quick", action="store_true",
                   help=f"smoke run: {QUICK_VARIANT} at {QUICK_SIZE[0]}x{QUICK_SIZE[1]}, 1 repeat, 2 folder pairs")
    p.add_argument("-v", "--verbose", action="store_true", help="log progress to stderr")
    return p


# ---- helpers --------------------------------------------------------------------------------------


def median(values: list[float] | None) -> float | None:
    """Median, None for no values."""
    return float(statistics.median(values)) if values else None


def _r(v: float | None, nd: int = 4) -> float | None:
    return None if v is None or (isinstance(v, float) and math.isnan(v)) else round(float(v), nd)


def run_worker(kind: str, spec: dict, work: Path, timeout: float) -> dict:
    """Measure one configuration in a fresh Python process (see ``bench_worker.py``).

    Args:
        kind: ``engine``, ``torch``, ``sgbm`` or ``folder``.
        spec: the configuration (paths, threads, repeats, ...).
        work: scratch folder for the spec and result files.
        timeout: seconds before the subprocess is killed.

    Returns:
        The worker's findings.

    Raises:
        RuntimeError: the subprocess failed (its stderr tail is in the message).
    """
    tag = f"{kind}-{len(list(work.glob('spec-*.json')))}"
    spec = {**spec, "kind": kind, "result": str(work / f"result-{tag}.json")}
    spec_path = work / f"spec-{tag}.json"
    spec_path.write_text(json.dumps(spec))
    logger.info("measuring %s (%s)", kind, Path(spec.get("pair", spec.get("pairs_dir", ""))).name)
    proc = subprocess.run([sys.executable, str(WORKER), str(spec_path)], cwd=str(HERE), capture_output=True,
                          text=True, timeout=timeout, check=False)
    if proc.returncode != 0:
        tail = "\n".join(proc.stderr.strip().splitlines()[-15:])
        raise RuntimeError(f"{kind} measurement failed (exit {proc.returncode}):\n{tail}")
    return json.loads(Path(spec["result"]).read_text())


def choose_backends(args) -> None:
    """``args.default_backend`` (what ``auto`` picks here) and ``args.backends`` (every available one unless
    ``--backends`` says; the default one always included)."""
    from dsm_infer.runtime.providers import cpu_has_bf16, openvino_devices, resolve_backend

    args.default_backend = resolve_backend().label
    if args.backends is None:
        have_ov = bool(openvino_devices()[0])
        args.backends = [b for b in BACKEND_LABELS
                         if b == "cpu-fp32" or (have_ov and (b == "openvino-fp32" or (b == "openvino-int8"
                                                                                     and not args.no_int8)
                                                             or (b == "openvino-bf16" and cpu_has_bf16())))]
    if args.default_backend not in args.backends:
        args.backends = [*args.backends, args.default_backend]


#: The rule of ``--provider auto --precision auto`` (dsm_infer.runtime.providers), restated for the JSON.
AUTO_RULE = ("openvino where its runtime imports and offers a CPU device, else onnxruntime's CPU provider; on "
             "openvino: bf16 with native bf16 (AMX-BF16 / AVX-512-BF16) and BF16 in OPTIMIZATION_CAPABILITIES, "
             "else int8 where the model folder has int8 graphs and INT8 is listed, else fp32")


def openvino_version() -> str | None:
    from dsm_infer.runtime.openvino import version

    return version()


def openvino_capabilities() -> frozenset[str]:
    from dsm_infer.runtime.providers import openvino_capabilities as caps

    return caps()


def model_backends(args, model: dict) -> None:
    """``args.default_backend`` and ``args.backends`` for one prepared model: what ``auto`` picks for its
    folder (int8 where it has int8 graphs), and openvino-int8 only where it has them."""
    from dsm_infer.runtime.openvino import int8_graphs
    from dsm_infer.runtime.providers import resolve_backend

    has_int8 = bool(int8_graphs(Path(model["model_dir"])))
    args.default_backend = resolve_backend(int8_graphs=has_int8).label
    args.backends = [b for b in args.all_backends if b != "openvino-int8" or has_int8]
    if args.default_backend not in args.backends:
        args.backends.append(args.default_backend)


def make_pair(hw: tuple[int, int], path: Path, max_disparity: float = 192.0) -> Path:
    """Write one procedural validation pair of size ``hw`` (seed 1_000_000) to ``path`` (.npz)."""
    from dsm_data.procedural import ProceduralConfig, generate_pair, split_seeds

    s = generate_pair(split_seeds("val", 1)[0], ProceduralConfig(height=hw[0], width=hw[1],
                                                                  max_disparity=max_disparity))
    np.savez(path, left=s.left, right=s.right)
    return path


def make_folder(hw: tuple[int, int], n: int, root: Path, max_disparity: float = 192.0) -> Path:
    """Write ``n`` procedural validation pairs as PNG into ``root/left`` and ``root/right``."""
    from dsm_data.procedural import ProceduralConfig, generate_pair, split_seeds

    (root / "left").mkdir(parents=True, exist_ok=True)
    (root / "right").mkdir(parents=True, exist_ok=True)
    cfg = ProceduralConfig(height=hw[0], width=hw[1], max_disparity=max_disparity)
    for seed in split_seeds("val", n):
        s = generate_pair(seed, cfg)
        cv2.imwrite(str(root / "left" / f"{seed}.png"), s.left)
        cv2.imwrite(str(root / "right" / f"{seed}.png"), s.right)
    return root


def _same_graph(a: Path, b: Path) -> bool:
    """Whether two .onnx files hold the same graph (metadata aside)."""
    import onnx

    return onnx.load(str(a)).graph.SerializeToString() == onnx.load(str(b)).graph.SerializeToString()


def prepare_int8(model_dir: Path, gated: bool, source: Path | None = None) -> dict:
    """int8 graphs for the benchmarked model (export/int8.py): gated for trained weights, ungated (8
    calibration pairs) for random ones; copied from ``source`` where its initial graph is the same. Returns
    what happened (the gate's report, or why there is none)."""
    import shutil

    from dsm_infer import contract as C
    from dsm_infer.runtime.openvino import int8_graphs, int8_path

    if source is not None and int8_graphs(source) and _same_graph(source / C.INITIAL.filename,
                                                                  model_dir / C.INITIAL.filename):
        for spec in C.GRAPHS + C.OPTIONAL_GRAPHS:
            if spec.name in int8_graphs(source):
                for ext in (".bin", ".xml"):
                    shutil.copyfile(int8_path(source, spec).with_suffix(ext), int8_path(model_dir, spec).with_suffix(ext))
        report = source / "int8.json"
        return {"written": True, "gated": True, "from": str(source),
                "report": json.loads(report.read_text()) if report.is_file() else None}
    try:
        from export.int8 import Int8GateError, quantize_model
    except ImportError as exc:
        return {"written": False, "why": str(exc)}
    t0 = time.perf_counter()
    try:
        rep = quantize_model(model_dir, max_drop=0.3 if gated else math.inf, calibration=48 if gated else 8)
    except (Int8GateError, ImportError) as exc:
        return {"written": False, "why": str(exc)}
    except Exception as exc:  # noqa: BLE001 (a DsmError such as a missing photograph cache)
        return {"written": False, "why": f"{type(exc).__name__}: {exc}"}
    logger.info("int8 graphs in %.0f s (%s)", time.perf_counter() - t0, "gated" if gated else "ungated")
    return {"written": True, "gated": gated, "report": rep.to_dict()}


def prepare_model(variant: str, checkpoint: Path | None, seed: int, out: Path,
                  overrides: dict | None = None, int8: bool = False, int8_from: Path | None = None) -> dict:
    """The network to benchmark, stored both ways: a checkpoint (for PyTorch) and its ONNX export.

    Args:
        variant: registered variant (ignored when ``checkpoint`` is given).
        checkpoint: trained checkpoint, or None for seeded random weights.
        seed: seed of the random weights.
        out: folder to write ``model.pt`` and ``onnx/`` into.
        overrides: weight-free config fields (``softargmin_window``, ``refine_iterations``).

    Returns:
        ``{"variant", "weights", "checkpoint", "model_dir", "params", "flops_per_px", "max_disparity"}``.
    """
    import torch

    from conv_flops import count_conv_flops
    from export.export import export_graphs
    from models.checkpoint import load_model, save_checkpoint
    from models.init import randomize
    from models.registry import build_model, variant_of

    out.mkdir(parents=True, exist_ok=True)
    overrides = overrides or {}
    if checkpoint is not None:
        net = load_model(checkpoint)
        variant, weights, ckpt = variant_of(net.cfg), f"checkpoint {checkpoint}", checkpoint
        net = load_model(checkpoint, **overrides) if overrides else net
        if overrides:  # PyTorch must run the same overridden network
            ckpt = out / "model.pt"
            save_checkpoint(ckpt, net)
    else:
        torch.manual_seed(seed)
        net = randomize(build_model(variant, **overrides), seed=seed).eval()
        weights, ckpt = f"random-init (seed {seed})", out / "model.pt"
        save_checkpoint(ckpt, net)
    if overrides:
        weights += " with " + ", ".join(f"{k}={v}" for k, v in sorted(overrides.items()))
    t0 = time.perf_counter()
    export_graphs(net, out / "onnx", variant=variant, check=False, parity_sizes=())
    logger.info("%s: exported in %.1f s", variant, time.perf_counter() - t0)
    int8_info = prepare_int8(out / "onnx", gated=checkpoint is not None, source=int8_from) if int8 else None
    h, w = FLOPS_REF_HW
    with torch.inference_mode(), count_conv_flops(net) as counter:
        net(torch.rand(1, 3, h, w) * 255, torch.rand(1, 3, h, w) * 255)
    return {"variant": variant, "weights": weights, "checkpoint": str(ckpt), "model_dir": str(out / "onnx"),
            "params": int(sum(p.numel() for p in net.parameters())), "flops_per_px": counter["flops"] / (h * w),
            "max_disparity": int(net.cfg.max_disparity), "int8": int8_info}


def parity(engine_npz: Path, torch_npz: Path) -> tuple[float, float]:
    """Max |engine - torch| of the final and of the initial disparity, px."""
    with np.load(engine_npz) as e, np.load(torch_npz) as t:
        return (float(np.abs(e["disparity"] - t["disparity"]).max()),
                float(np.abs(e["initial"] - t["initial"]).max()))


# ---- one result row -------------------------------------------------------------------------------


def _run_workers(base: dict, tag: str, hw: tuple[int, int], args, work: Path, *,
                 big: bool) -> tuple[dict[str, dict], dict | None, dict | None]:
    """The engine, PyTorch and folder-mode workers of one (variant, size); ({backend: engine}, torch or None,
    folder or None) findings (the big run measures the engine only, on the default backend: minutes per 4K
    pair; folder mode runs the default backend)."""
    eng = {}
    for label in [args.default_backend] if big else args.backends:
        provider, precision = label.split("-")
        eng[label] = run_worker("engine", {**base, "provider": provider, "precision": precision,
                                           "save": None if big else str(work / f"eng-{tag}-{label}.npz")},
                                work, args.timeout)
    tor = None
    if not big and not args.no_torch:
        tor = run_worker("torch", {**base, "save": str(work / f"torch-{tag}.npz")}, work, args.timeout)
    folder = None
    if not big and args.folder_pairs > 0:
        root = work / f"pairs-{hw[0]}x{hw[1]}"
        if not root.exists():
            make_folder(hw, args.folder_pairs, root)
        folder = run_worker("folder", {**base, "pairs_dir": str(root), "out_dir": str(work / f"out-{tag}")},
                            work, args.timeout)
    return eng, tor, folder


def _parity_fields(work: Path, tag: str, eng_by: dict) -> dict:
    """The row's parity entries: every backend's outputs against PyTorch's."""
    by = {k: parity(work / f"eng-{tag}-{k}.npz", work / f"torch-{tag}.npz") for k in eng_by}
    ort = work / f"eng-{tag}-cpu-fp32.npz"
    vs_ort = {k: _r(parity(work / f"eng-{tag}-{k}.npz", ort)[0], 6) for k in eng_by if k != "cpu-fp32"} \
        if ort.exists() else {}
    # The parity claim is about the fp32 backends (the worst of them); bf16's difference is in the dict.
    fp32 = [v for k, v in by.items() if k.endswith("fp32")]
    d, d0 = max(v[0] for v in fp32), max(v[1] for v in fp32)
    return dict(parity_max_abs_px=d, parity_initial_max_abs_px=d0, parity_ok=bool(max(d, d0) <= PARITY_TOL_PX),
                parity_max_abs_px_by_backend={k: _r(v[0], 6) for k, v in by.items()},
                vs_cpu_fp32_max_abs_px_by_backend=vs_ort)


def _folder_fields(folder: dict) -> dict:
    """The row's folder-mode entries."""
    return dict(folder_pairs=folder["done"], folder_s_per_pair=_r(folder["s_per_pair"]),
                folder_pairs_per_s=_r(1.0 / folder["s_per_pair"]),
                folder_inference_s_per_pair=_r(folder["inference_s_per_pair"]),
                folder_pure_s_per_pair=_r(folder["pure_s_per_pair"]),
                folder_vs_pure=_r(folder["pure_s_per_pair"] / folder["s_per_pair"], 3),
                folder_rounds=folder["rounds"], folder_peak_rss_mb=folder["peak_rss_mb"])


def measure(model: dict, hw: tuple[int, int], pair: Path, sgbm: dict | None, args, work: Path, *,
            big: bool = False) -> dict:
    """All measurements of one (variant, size); returns the JSON result row.

    Args:
        model: from :func:`prepare_model`.
        hw: (H, W).
        pair: the .npz input pair.
        sgbm: the SGBM worker's findings for this size (shared by the variants); None when SGBM cannot run
            (images not wider than its disparity range).
        args: parsed command line.
        work: scratch folder.
        big: the tiled big-image run (engine and SGBM only, ``--big-repeats`` runs, no warm-up).
    """
    from dsm_infer.config import EngineConfig

    tile_pixels = args.tile_pixels if args.tile_pixels is not None else EngineConfig.default("tile_pixels")
    base = {"pair": str(pair), "model_dir": model["model_dir"], "checkpoint": model["checkpoint"],
            "threads": args.threads, "tile_pixels": tile_pixels, "cpu_mem_arena": args.cpu_mem_arena,
            "scale": args.scale, "max_memory": args.max_memory,
            "warmup": 0 if big else args.warmup, "repeats": args.big_repeats if big else args.repeats}
    tag = f"{model['variant']}-{hw[0]}x{hw[1]}"
    eng_by, tor, folder = _run_workers(base, tag, hw, args, work, big=big)
    eng = eng_by[args.default_backend]
    engine_s = median(eng["times"])
    torch_s = median(tor["times"]) if tor else None
    sgbm_s = median(sgbm["times"]) if sgbm else None
    tile_h, tile_w = eng["tile_hw"]
    if tor:
        gflops = tor["conv_flops"] / 1e9
    else:  # FLOPs per pixel x the pixels the tiles actually compute (overlaps recomputed)
        gflops = model["flops_per_px"] * tile_h * tile_w * eng["tiles"] / 1e9
    row = {
        "size": [hw[0], hw[1]], "variant": model["variant"], "weights": model["weights"],
        "int8": model.get("int8"),
        "params": model["params"], "max_disparity": model["max_disparity"],
        "threads": args.threads, "repeats": base["repeats"], "warmup": base["warmup"],
        "tiles": eng["tiles"], "tile_hw": [tile_h, tile_w], "tiled": eng["tiles"] > 1,
        "strip_mode": eng.get("strip_mode", False), "strip_rows": eng.get("strip_rows"),
        "engine_config": eng["engine_config"], "backend": eng["backend"],
        "engine_s_by_backend": {k: _r(median(v["times"])) for k, v in eng_by.items()},
        "engine_first_run_s_by_backend": {k: _r(v["first_run_s"]) for k, v in eng_by.items()},
        "peak_rss_mb_by_backend": {k: v["peak_rss_mb"] for k, v in eng_by.items()},
        "parity_max_abs_px_by_backend": None,
        "engine_s": _r(engine_s), "torch_s": _r(torch_s), "sgbm_s": _r(sgbm_s),
        "engine_vs_sgbm": _r(engine_s / sgbm_s, 2) if engine_s and sgbm_s else None,
        "torch_vs_engine": _r(torch_s / engine_s, 2) if engine_s and torch_s else None,
        "engine_runs_s": [_r(t) for t in eng["times"]],
        "torch_runs_s": [_r(t) for t in tor["times"]] if tor else None,
        "sgbm_runs_s": [_r(t) for t in sgbm["times"]] if sgbm else None,
        "sgbm_fill_s": _r(median(sgbm["fill_times"])) if sgbm else None,
        "sgbm_density": _r(sgbm["density"]) if sgbm else None,
        "per_graph_s": {k: _r(median(v)) for k, v in eng["stages"].items()},
        "torch_per_stage_s": {k: _r(median(v)) for k, v in tor["stages"].items()} if tor else None,
        "gflops": _r(gflops, 2),
        "gflops_source": "counted in PyTorch at the padded size" if tor else
                         "conv FLOPs per pixel x pixels of all tiles (overlap included)",
        "engine_gflops_per_s": _r(gflops / engine_s, 1) if engine_s else None,
        "torch_gflops_per_s": _r(gflops / torch_s, 1) if torch_s else None,
        "engine_fraction_of_matmul": _r(gflops / engine_s / args.matmul_ref, 3) if engine_s else None,
        "engine_fraction_of_bf16_matmul": _r(gflops / engine_s / args.matmul_bf16_ref, 3)
        if engine_s and args.matmul_bf16_ref else None,
        "parity_max_abs_px": None, "parity_initial_max_abs_px": None, "parity_ok": None,
        "peak_rss_mb": eng["peak_rss_mb"], "engine_rss_after_import_mb": eng["rss_import_mb"],
        "engine_rss_after_load_mb": eng["rss_model_mb"],
        "torch_peak_rss_mb": tor["peak_rss_mb"] if tor else None,
        "torch_rss_after_import_mb": tor["rss_import_mb"] if tor else None,
        "sgbm_peak_rss_mb": sgbm["peak_rss_mb"] if sgbm else None,
        "engine_pairs_per_s": _r(1.0 / engine_s, 4) if engine_s else None,
        "folder_pairs": None, "folder_s_per_pair": None, "folder_pairs_per_s": None,
        "folder_inference_s_per_pair": None, "folder_pure_s_per_pair": None, "folder_vs_pure": None,
        "folder_rounds": None, "folder_peak_rss_mb": None,
    }
    if tor:
        row.update(_parity_fields(work, tag, eng_by))
    if folder and folder["done"]:
        row.update(_folder_fields(folder))
    return row


# ---- report ---------------------------------------------------------------------------------------


def _size(r: dict) -> str:
    return f"{r['size'][0]}x{r['size'][1]}"


def _fmt(v, spec: str = ".3f", none: str = "-") -> str:
    return none if v is None else format(v, spec)


def format_tables(machine: dict, results: list[dict]) -> str:
    """Plain-text tables: speed and memory, per-graph times, folder throughput."""
    mm = machine["matmul_gflops_per_s"]
    lines = [f"{machine['cpu_model']}, {machine['usable_cores']} usable cores, {machine['threads']} threads; "
             f"onnxruntime {machine['onnxruntime']}, torch {machine['torch']}, OpenCV {machine['opencv']}",
             f"fp32 matmul {machine['matmul']['n']}^3: numpy {machine['matmul']['numpy_best']}, torch "
             f"{machine['matmul']['torch_best']} GFLOP/s (best run; reference {mm}); load average "
             f"{machine['loadavg_start']} -> {machine['loadavg_end']}, CPU steal {machine.get('cpu_steal')}", ""]
    head = (f"{'size':>10s} {'variant':10s} {'tiles':>5s} {'engine s':>9s} {'torch s':>8s} {'sgbm s':>7s} "
            f"{'GFLOPs':>8s} {'GFLOP/s':>8s} {'%mm':>5s} {'RSS eng':>8s} {'RSS pt':>7s} {'RSS sgbm':>8s} "
            f"{'parity px':>9s}")
    lines += ["speed (medians) and peak RSS (MiB, each in its own process)", head]
    for r in results:
        frac = r["engine_fraction_of_matmul"]
        lines.append(
            f"{_size(r):>10s} {r['variant']:10s} {r['tiles']:>5d} {_fmt(r['engine_s']):>9s} "
            f"{_fmt(r['torch_s']):>8s} {_fmt(r['sgbm_s']):>7s} {_fmt(r['gflops'], '.1f'):>8s} "
            f"{_fmt(r['engine_gflops_per_s'], '.1f'):>8s} {_fmt(None if frac is None else 100 * frac, '.1f'):>5s} "
            f"{_fmt(r['peak_rss_mb'], '.0f'):>8s} {_fmt(r['torch_peak_rss_mb'], '.0f'):>7s} "
            f"{_fmt(r['sgbm_peak_rss_mb'], '.0f'):>8s} {_fmt(r['parity_max_abs_px'], '.1e'):>9s}")
    labels = [b for b in BACKEND_LABELS if any(b in r["engine_s_by_backend"] for r in results)]
    lines += ["", f"engine by backend (s, medians; 'auto' picks {machine.get('auto_by_variant') or machine.get('default_backend')}; bf16 matmul "
                  f"{machine['matmul'].get('torch_bf16_best')} GFLOP/s), x = time / SGBM's",
              f"{'size':>10s} {'variant':10s} " + " ".join(f"{b:>15s}" for b in labels)
              + " " + " ".join(f"{'x ' + b:>17s}" for b in labels)]
    for r in results:
        by = r["engine_s_by_backend"]
        sg = r["sgbm_s"]
        lines.append(f"{_size(r):>10s} {r['variant']:10s} " + " ".join(f"{_fmt(by.get(b)):>15s}" for b in labels)
                     + " " + " ".join(f"{_fmt(by[b] / sg if sg and by.get(b) else None, '.1f'):>17s}"
                                      for b in labels) + f"  auto: {r['backend']}")
    if any(r["parity_max_abs_px_by_backend"] for r in results):
        lines += ["", "max |engine - PyTorch| of the refined disparity by backend (px; fp32 goal 1e-3), and "
                      "against onnxruntime fp32",
                  f"{'size':>10s} {'variant':10s} " + " ".join(f"{b:>15s}" for b in labels)
                  + " " + " ".join(f"{'vs ort ' + b:>22s}" for b in labels if b != "cpu-fp32")]
        for r in results:
            p = r["parity_max_abs_px_by_backend"] or {}
            q = r.get("vs_cpu_fp32_max_abs_px_by_backend") or {}
            lines.append(f"{_size(r):>10s} {r['variant']:10s} " + " ".join(f"{_fmt(p.get(b), '.1e'):>15s}"
                                                                           for b in labels)
                         + " " + " ".join(f"{_fmt(q.get(b), '.1e'):>22s}" for b in labels if b != "cpu-fp32"))
    stages = sorted({k for r in results for k in r["per_graph_s"]}, key=lambda k: (k == "total", k))
    lines += ["", "engine per graph (s, medians)   |   PyTorch eager per stage (s)",
              f"{'size':>10s} {'variant':10s} " + " ".join(f"{s:>12s}" for s in stages) + " | score  match  refine"]
    for r in results:
        ts = r["torch_per_stage_s"] or {}
        lines.append(f"{_size(r):>10s} {r['variant']:10s} "
                     + " ".join(f"{_fmt(r['per_graph_s'].get(s)):>12s}" for s in stages)
                     + " | " + " ".join(_fmt(ts.get(k)) for k in ("score", "matchability", "refine")))
    if any(r["folder_pairs"] for r in results):
        lines += ["", "folder mode (dsm_infer.batch.pipeline, PNG decode/encode included) vs pure inference on the same "
                      "pairs, alternating in one process (medians over rounds)",
                  f"{'size':>10s} {'variant':10s} {'pairs':>5s} {'folder s/pair':>13s} {'of which infer':>14s} "
                  f"{'pure infer s':>12s} {'folder/pure':>11s} {'folder pairs/s':>14s} {'RSS':>6s}"]
        for r in results:
            if r["folder_pairs"]:
                lines.append(f"{_size(r):>10s} {r['variant']:10s} {r['folder_pairs']:>5d} "
                             f"{_fmt(r['folder_s_per_pair']):>13s} {_fmt(r['folder_inference_s_per_pair']):>14s} "
                             f"{_fmt(r['folder_pure_s_per_pair']):>12s} {_fmt(r['folder_vs_pure']):>11s} "
                             f"{_fmt(r['folder_pairs_per_s']):>14s} {_fmt(r['folder_peak_rss_mb'], '.0f'):>6s}")
    weights = sorted({r["weights"] for r in results})
    lines += ["", "weights: " + "; ".join(weights)
              + ". GFLOPs count Conv/ConvTranspose only (2 x MACs); %mm = engine GFLOP/s / matmul reference."]
    return "\n".join(lines)


# ---- main -----------------------------------------------------------------------------------------


def main(argv: list[str] | None = None) -> int:
    """Run the benchmark; returns the exit status."""
    args = build_parser().parse_args(argv)
    if args.checkpoint:  # the measurement workers run in another folder
        args.checkpoint = str(Path(args.checkpoint).resolve())
    setup_logging(args.verbose)
    if args.quick:
        args.sizes, args.variants, args.repeats, args.warmup = [QUICK_SIZE], [QUICK_VARIANT], 1, 1
        args.folder_pairs = min(args.folder_pairs, 2)
        args.big = False
    if args.repeats < 1 or args.warmup < 0 or args.folder_pairs < 0 or args.big_repeats < 1:
        print("error: --repeats and --big-repeats must be >= 1, --warmup and --folder-pairs >= 0", file=sys.stderr)
        return 2
    args.threads = args.threads or usable_cores() or 1
    ticks = cpu_ticks()
    machine = machine_info(args.threads)
    mm = matmul_gflops(2048, repeats=2 if args.quick else 5, threads=args.threads)
    machine["matmul"] = mm
    machine["matmul_gflops_per_s"] = max(v for v in (mm["numpy_best"], mm["torch_best"]) if v is not None)
    args.matmul_ref = machine["matmul_gflops_per_s"]
    args.matmul_bf16_ref = mm.get("torch_bf16_best")
    choose_backends(args)
    args.all_backends = list(args.backends)
    machine["default_backend"] = args.default_backend
    machine["auto_rule"] = AUTO_RULE
    machine["openvino"] = openvino_version()
    machine["openvino_capabilities"] = sorted(openvino_capabilities())
    variants = [None] if args.checkpoint else args.variants
    results: list[dict] = []
    with tempfile.TemporaryDirectory(prefix="dsm-bench-") as tmp:
        work = Path(tmp)
        pairs: dict[tuple[int, int], Path] = {}
        sgbm: dict[tuple[int, int], dict | None] = {}
        sizes = list(args.sizes) + ([args.big_size] if args.big and args.big_size not in args.sizes else [])
        for i, variant in enumerate(variants):
            overrides = {k: v for k, v in (("softargmin_window", args.softargmin_window),
                                           ("refine_iterations", args.refine_iterations)) if v is not None}
            model = prepare_model(variant, args.checkpoint, args.seed, work / f"model-{i}", overrides,
                                  int8="openvino-int8" in args.all_backends, int8_from=args.int8_from)
            model_backends(args, model)
            machine.setdefault("auto_by_variant", {})[model["variant"]] = args.default_backend
            machine["default_backend"] = args.default_backend  # per model folder: int8 where it has int8 graphs
            for hw in sizes:
                if hw not in pairs:
                    pairs[hw] = make_pair(hw, work / f"pair-{hw[0]}x{hw[1]}.npz")
                big = args.big and hw == args.big_size
                if hw not in sgbm:
                    n = args.big_repeats if big else args.repeats
                    if hw[1] > SGBMConfig().num_disparities:
                        sgbm[hw] = run_worker("sgbm", {"pair": str(pairs[hw]), "threads": args.threads,
                                                       "warmup": 0 if big else args.warmup, "repeats": n},
                                              work, args.timeout)
                    else:
                        logger.warning("%dx%d: SGBM skipped (needs a width above its %d disparities)", hw[0],
                                       hw[1], SGBMConfig().num_disparities)
                        sgbm[hw] = None
                row = measure(model, hw, pairs[hw], sgbm[hw], args, work, big=big)
                results.append(row)
                logger.info("%s %dx%d: engine %.3f s, torch %s s, sgbm %s s", row["variant"], hw[0], hw[1],
                            row["engine_s"], row["torch_s"], row["sgbm_s"])
    machine["loadavg_end"] = loadavg()
    machine["cpu_steal"] = steal_fraction(ticks, cpu_ticks())
    print(format_tables(machine, results))
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"machine": machine, "results": results}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
