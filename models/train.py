"""Training loop for DSM (Zhang et al., ICPR 2020), sized for CPUs.

The recipe follows the authors' train.py (OFFICIAL_ARCH §5, §8): Adam, piecewise-constant learning rate
at fractions of the run, random crops only, the three-term loss. Additions for a fixed CPU budget: bf16
autocast (AMX makes bf16 convs 2-5x faster here; the loss is computed in fp32), gradient accumulation, a
NaN guard that skips the step (the authors zeroed the gradients but still stepped), a wall-clock budget
that stops with a checkpoint, and an exact resume.

Run folder (``TrainConfig.out_dir``):
    ``last.pt``       full state after the latest finished step (resume reads it).
    ``step_N.pt``     periodic full states; only the newest ``keep_checkpoints`` are kept.
    ``best.pt``       weights of the best validation EPE (model + configs, no optimiser).
    ``log.csv``       one row per log/validation step.
    ``curves.png``    loss and EPE curves, redrawn at each log row.
    ``config.json``   the run's TrainConfig.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import logging
import math
import os
import random
import signal
import sys
import threading
import time
from collections import defaultdict
from pathlib import Path
from typing import Any, Iterable

import cv2
import numpy as np
import torch
from torch.utils.data import DataLoader, Dataset

from dsm_infer.atomic import atomic_path
from dsm_data.procedural import ProceduralConfig

from .config import DSMConfig, LossConfig
from .dataset import (MixedTrainSet, PhotoTrainSet, ProceduralTrainSet, RealTrainSet, photo_val_batch,
                      procedural_val_batch)
from .losses import dsm_loss, gt_mask
from .checkpoint import clean_state_dict
from .registry import build_model, get_config
from .train_config import RUN_CONTROL_FIELDS, TrainConfig, TrainConfigError

__all__ = ["TrainConfig", "TrainResult", "train", "evaluate", "load_weights", "clean_state_dict",
           "save_checkpoint", "CSV_FIELDS"]

logger = logging.getLogger(__name__)

CHECKPOINT_FORMAT = "dsm-train-1"
LOSS_KEYS = ("total", "initial", "joint", "refined", "epe")
CSV_FIELDS = ("step", "epoch", "lr", *LOSS_KEYS, "grad_norm", "skipped", "val_epe", "val_bad3", "val_d1",
              "photo_epe", "photo_bad2", "photo_bad3", "step_s", "train_s", "seconds")


@dataclasses.dataclass
class TrainResult:
    """What a call to ``train`` did.

    Attributes:
        step: optimiser steps done so far in the run (including earlier processes).
        total_steps: steps of the whole run.
        stopped: why it returned: "done" (all steps, or ``budget_minutes`` spent), "time budget"
            (``max_minutes``), "signal" (SIGINT/SIGTERM) or "max_new_steps".
        checkpoint: the ``last.pt`` written at the end.
        val: the latest validation metrics (``epe``, ``bad3``, ``d1``), empty without validation.
        rows: the log rows written by this process.
    """

    step: int
    total_steps: int
    stopped: str
    checkpoint: Path
    val: dict[str, float]
    rows: list[dict[str, Any]]


# ---- weights and checkpoints ----------------------------------------------------------------------

def load_weights(model: torch.nn.Module, path: str | os.PathLike, *, partial: bool = False) -> tuple[int, int]:
    """Load weights from a bare state dict, one of our checkpoints, or a ``{'state_dict': ..}``.

    Args:
        partial: load only the entries whose name and shape match the model (warm start of another
            variant); the rest keep their initialisation. Otherwise every key and shape must match.

    Returns:
        (entries loaded, model entries left as initialised).

    Raises:
        FileNotFoundError: no such file.
        RuntimeError: the keys or shapes do not match the model (``load_state_dict(strict=True)``), or,
            with ``partial``, no entry matches at all.
    """
    obj = torch.load(Path(path), map_location="cpu", weights_only=True)
    if isinstance(obj, dict) and isinstance(obj.get("model"), dict):
        obj = obj["model"]
    elif isinstance(obj, dict) and isinstance(obj.get("state_dict"), dict):
        obj = obj["state_dict"]
    state = clean_state_dict(obj)
    if not partial:
        model.load_state_dict(state, strict=True)
        return len(state), 0
    own = model.state_dict()
    match = {k: v for k, v in state.items() if k in own and own[k].shape == v.shape}
    if not match:
        raise RuntimeError(f"no entry of {path} matches the model by name and shape")
    model.load_state_dict(match, strict=False)
    return len(match), len(own) - len(match)


def _rng_state() -> dict[str, Any]:
    name, keys, pos, has_gauss, gauss = np.random.get_state()
    return {"torch": torch.get_rng_state(), "python": random.getstate(),
            "numpy": (name, keys.tolist(), pos, has_gauss, gauss)}


def _set_rng_state(state: dict[str, Any]) -> None:
    torch.set_rng_state(state["torch"])
    py = state["python"]
    random.setstate((py[0], tuple(py[1]), py[2]))
    name, keys, pos, has_gauss, gauss = state["numpy"]
    np.random.set_state((name, np.asarray(keys, dtype=np.uint32), pos, has_gauss, gauss))


def save_checkpoint(path: Path, obj: dict[str, Any]) -> None:
    """``torch.save`` to a temporary file in the same folder, then rename: never a torn checkpoint."""
    with atomic_path(path) as tmp:
        torch.save(obj, tmp)


# ---- validation -----------------------------------------------------------------------------------

@torch.no_grad()
def evaluate(model: torch.nn.Module, batches: Iterable[dict[str, torch.Tensor]], max_disparity: int,
             bf16: bool) -> dict[str, float]:
    """Mean over images of the refined disparity's EPE, >3 px rate (%) and KITTI D1 (%).

    Pixels count where 0 < gt < max_disparity and valid; images with none are skipped.
    """
    was_training = model.training
    model.eval()
    per_image = defaultdict(list)
    try:
        for b in batches:
            with torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16):
                out = model(b["left"], b["right"])
            gt = b["disparity"]
            for i in range(gt.shape[0]):
                mask = gt_mask(gt[i], max_disparity, b["valid"][i] > 0.5)
                if not mask.any():
                    continue
                err = (out.refined[i].float() - gt[i])[mask].abs()
                per_image["epe"].append(err.mean().item())
                per_image["bad2"].append(100.0 * (err > 2).float().mean().item())
                per_image["bad3"].append(100.0 * (err > 3).float().mean().item())
                per_image["d1"].append(100.0 * ((err > 3) & (err > 0.05 * gt[i][mask])).float().mean().item())
    finally:
        model.train(was_training)
    return {k: float(np.mean(v)) for k, v in per_image.items()}


# ---- log and plot ---------------------------------------------------------------------------------

class _RunLog:
    """``log.csv`` rows kept in memory; on resume, rows past the resumed step are dropped."""

    def __init__(self, path: Path, resume_step: int | None):
        self.path, self.rows = path, []
        if resume_step is not None and path.exists():
            with path.open(newline="") as f:
                self.rows = [r for r in csv.DictReader(f) if int(r["step"]) <= resume_step]
        self._rewrite()

    def _rewrite(self) -> None:
        with atomic_path(self.path) as tmp, tmp.open("w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=CSV_FIELDS)
            w.writeheader()
            w.writerows(self.rows)

    def append(self, row: dict[str, Any]) -> None:
        row = {k: _fmt(row.get(k)) for k in CSV_FIELDS}
        self.rows.append(row)
        with self.path.open("a", newline="") as f:
            csv.DictWriter(f, fieldnames=CSV_FIELDS).writerow(row)


def _fmt(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def _series(rows: list[dict[str, Any]], key: str) -> tuple[np.ndarray, np.ndarray]:
    pts = [(float(r["step"]), float(r[key])) for r in rows if r.get(key) not in ("", None)]
    pts = [(s, v) for s, v in pts if math.isfinite(v) and v > 0]
    arr = np.array(pts, dtype=np.float64).reshape(-1, 2)
    return arr[:, 0], arr[:, 1]


def draw_curves(rows: list[dict[str, Any]], path: Path, title: str = "") -> None:
    """Two log-scale panels, training losses and train/val EPE against the step, written atomically."""
    # The joint (Laplacian NLL) term goes negative once errors are small, so it has no log-scale curve.
    panels = [("loss", [("total", (40, 40, 200)), ("initial", (200, 120, 40)), ("refined", (160, 60, 160))]),
              ("EPE (px)", [("epe", (200, 120, 40)), ("val_epe", (40, 40, 200)), ("val_bad3", (60, 160, 60))])]
    pw, ph, m = 560, 360, 56
    img = np.full((ph + 30, pw * len(panels), 3), 255, np.uint8)
    font = cv2.FONT_HERSHEY_SIMPLEX
    cv2.putText(img, title, (8, 20), font, 0.5, (0, 0, 0), 1, cv2.LINE_AA)
    for pi, (name, series) in enumerate(panels):
        x0, y0, x1, y1 = pi * pw + m, 30 + 10, (pi + 1) * pw - 12, 30 + ph - m // 2 - 4
        data = {k: _series(rows, k) for k, _ in series}
        data = {k: v for k, v in data.items() if v[0].size}
        cv2.rectangle(img, (x0, y0), (x1, y1), (0, 0, 0), 1)
        cv2.putText(img, name + ("  (val_bad3 in %)" if pi else ""), (x0 + 4, y0 + 16), font, 0.45,
                    (0, 0, 0), 1, cv2.LINE_AA)
        if not data:
            continue
        smax = max(float(s.max()) for s, _ in data.values()) or 1.0
        lo = math.log10(min(float(v.min()) for _, v in data.values()))
        hi = math.log10(max(float(v.max()) for _, v in data.values()))
        lo, hi = math.floor(lo), max(math.ceil(hi), math.floor(lo) + 1)
        for e in range(lo, hi + 1):  # decade grid lines
            y = int(y1 - (e - lo) / (hi - lo) * (y1 - y0))
            cv2.line(img, (x0, y), (x1, y), (220, 220, 220), 1)
            cv2.putText(img, f"1e{e}", (x0 - 44, y + 4), font, 0.4, (0, 0, 0), 1, cv2.LINE_AA)
        cv2.putText(img, f"step 0..{int(smax)}", (x1 - 130, y1 + 18), font, 0.4, (0, 0, 0), 1, cv2.LINE_AA)
        for li, (key, colour) in enumerate(series):
            if key not in data:
                continue
            s, v = data[key]
            xs = x0 + s / smax * (x1 - x0)
            ys = y1 - (np.log10(v) - lo) / (hi - lo) * (y1 - y0)
            pts = np.stack([xs, ys], 1).round().astype(np.int32)
            if len(pts) == 1:
                cv2.circle(img, tuple(int(c) for c in pts[0]), 3, colour, -1)
            cv2.polylines(img, [pts], False, colour, 1, cv2.LINE_AA)
            cv2.putText(img, f"{key} {v[-1]:.3g}", (x1 - 150, y0 + 34 + 16 * li), font, 0.42, colour, 1,
                        cv2.LINE_AA)
    with atomic_path(path) as tmp:
        if not cv2.imwrite(str(tmp), img):
            raise OSError(f"cannot write {path}")


class _Progress:
    """One self-overwriting status line on stderr, only when stderr is a terminal."""

    def __init__(self, enabled: bool):
        self.enabled = enabled and sys.stderr.isatty()
        self._last = 0.0

    def update(self, text: str, force: bool = False) -> None:
        now = time.monotonic()
        if self.enabled and (force or now - self._last > 0.5):
            self._last = now
            sys.stderr.write("\r" + text[:150].ljust(150))
            sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")


class _StopFlag:
    """Set by SIGINT/SIGTERM, so the loop finishes its step and checkpoints instead of dying mid-write."""

    def __init__(self):
        self.reason: str | None = None
        self._old: dict[int, Any] = {}

    def __enter__(self):
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                self._old[sig] = signal.signal(sig, self._handle)
        return self

    def _handle(self, signum, frame):
        if self.reason is not None:  # second signal: give up at once
            raise KeyboardInterrupt
        self.reason = "signal"
        logger.warning("signal %d: stopping after this step (send again to abort)", signum)

    def __exit__(self, *exc):
        for sig, old in self._old.items():
            signal.signal(sig, old)


# ---- the loop -------------------------------------------------------------------------------------

def procedural_config(cfg: TrainConfig) -> ProceduralConfig:
    """Generator settings of a run: pairs of exactly the crop size, disparities within the model's range."""
    return ProceduralConfig(height=cfg.crop_height, width=cfg.crop_width,
                            max_disparity=float(get_config(cfg.variant).max_disparity))


def make_train_set(cfg: TrainConfig) -> Dataset:
    """The training stream: a real dataset when ``data_root`` is set, else procedural pairs mixed with
    photo-based ones (``photo_fraction``), the right view augmented (``eraser_prob``, ``jitter_prob``)."""
    if cfg.data_root:
        return RealTrainSet(cfg.data_root, cfg.data_kind, cfg.crop_hw, seed=cfg.seed)
    procedural = ProceduralTrainSet(cfg.procedural_length, cfg.crop_hw, seed_offset=cfg.seed_offset,
                                    procedural_cfg=procedural_config(cfg))
    if cfg.photo_fraction == 0.0 and cfg.eraser_prob == 0.0 and cfg.jitter_prob == 0.0:
        return procedural
    from dsm_data.photo.generator import PhotoPairConfig  # noqa: PLC0415
    from dsm_data.photo.scene import SceneConfig  # noqa: PLC0415
    from dsm_data.stereo_augment import RightViewAugmentConfig  # noqa: PLC0415

    sources, weights = [procedural], [1.0 - cfg.photo_fraction]
    if cfg.photo_fraction > 0:
        top = min(cfg.photo_max_disparity, float(get_config(cfg.variant).max_disparity) - 1.0)
        scene = SceneConfig(max_disparity=(min(SceneConfig.max_disparity[0], top), top))
        sources.append(PhotoTrainSet(cfg.photo_length, cfg.crop_hw, seed_offset=cfg.seed_offset,
                                     photo_cfg=PhotoPairConfig(scene=scene), cache=cfg.photo_cache))
        weights.append(cfg.photo_fraction)
    right_aug = RightViewAugmentConfig(eraser_prob=cfg.eraser_prob, jitter_prob=cfg.jitter_prob,
                                       jitter_max=cfg.jitter_max)
    return MixedTrainSet(sources, weights, seed=cfg.seed, right_aug=right_aug)


def _worker_init(_: int) -> None:
    # Workers share two cores with the training process: keep each single-threaded. Ctrl-C reaches the
    # whole process group; only the training process should react (it finishes the step, checkpoints).
    torch.set_num_threads(1)
    cv2.setNumThreads(1)
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _resolve_resume(cfg: TrainConfig, ckpt: dict[str, Any]) -> TrainConfig:
    """The stored config, with this invocation's run-control fields (budget, threads, logging)."""
    stored = TrainConfig.from_dict(ckpt["config"])
    changed = [f.name for f in dataclasses.fields(TrainConfig)
               if f.name not in RUN_CONTROL_FIELDS and getattr(stored, f.name) != getattr(cfg, f.name)]
    if changed:
        logger.warning("resume: keeping the checkpoint's %s (the run's recipe cannot change midway)",
                       ", ".join(f"{n}={getattr(stored, n)!r}" for n in changed))
    return dataclasses.replace(stored, **{n: getattr(cfg, n) for n in RUN_CONTROL_FIELDS})


def train(cfg: TrainConfig, *, resume: bool = False, train_set: Dataset | None = None,
          val_batches: list[dict[str, torch.Tensor]] | None = None,
          max_new_steps: int | None = None) -> TrainResult:
    """Train (or continue training) a DSM variant.

    Args:
        cfg: the run. With ``resume`` and an existing ``out_dir/last.pt``, only its run-control fields
            (``RUN_CONTROL_FIELDS``) are used; the recipe comes from the checkpoint.
        resume: continue from ``out_dir/last.pt`` if it exists (else start fresh), so the same command
            both starts and restarts a run.
        train_set: a stream-position-indexed dataset (see ``models.dataset``) instead of the one
            ``cfg`` describes (tests).
        val_batches: validation batches instead of the procedural validation pairs (tests).
        max_new_steps: stop (with a checkpoint, resumable) after this many steps of this call.

    Returns:
        TrainResult.

    Raises:
        TrainConfigError: a bad configuration, an unusable checkpoint, or ``out_dir`` already holds a run
            and ``resume`` is off.
        FileNotFoundError: ``finetune_from`` does not exist.
    """
    t_process = time.monotonic()
    out = Path(cfg.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    last_path = out / "last.pt"
    ckpt = None
    if resume and last_path.exists():
        ckpt = torch.load(last_path, map_location="cpu", weights_only=True)
        if ckpt.get("format") != CHECKPOINT_FORMAT:
            raise TrainConfigError(f"{last_path} is not a dsm training checkpoint")
        cfg = _resolve_resume(cfg, ckpt)
    elif last_path.exists():
        raise TrainConfigError(f"{out} already holds a run ({last_path.name}): resume it or pick another out_dir")
    torch.set_num_threads(cfg.num_threads)
    with atomic_path(out / "config.json") as tmp:
        tmp.write_text(json.dumps(cfg.to_dict(), indent=2) + "\n")

    dataset = train_set if train_set is not None else make_train_set(cfg)
    total = cfg.total_steps(len(dataset))
    torch.manual_seed(cfg.seed)
    model = build_model(cfg.variant, refine=cfg.refine, refine_matchability=cfg.refine_matchability)
    model_cfg: DSMConfig = model.cfg
    loss_cfg = LossConfig(initial=cfg.loss_initial, joint=cfg.loss_joint, refined=cfg.loss_refined)
    params = [p for p in model.parameters() if p.requires_grad]
    opt = torch.optim.Adam(params, lr=cfg.lr, betas=(cfg.beta1, cfg.beta2), weight_decay=cfg.weight_decay)

    step, train_s, elapsed_before, best_epe = 0, 0.0, 0.0, math.inf
    if ckpt is not None:
        model.load_state_dict(ckpt["model"])
        opt.load_state_dict(ckpt["optimizer"])
        step, train_s, elapsed_before = ckpt["step"], ckpt["train_s"], ckpt["elapsed_s"]
        best_epe = ckpt["best_val_epe"]
        _set_rng_state(ckpt["rng"])
        logger.info("resumed %s at step %d/%d", last_path, step, total)
    elif cfg.finetune_from:
        loaded, left = load_weights(model, cfg.finetune_from, partial=cfg.finetune_partial)
        logger.info("initialised from %s (%d entries loaded, %d left as initialised)",
                    cfg.finetune_from, loaded, left)
    model.train()

    if val_batches is None and cfg.val_pairs > 0:
        val_batches = procedural_val_batch(cfg.val_pairs, cfg.crop_hw, procedural_config(cfg))
    photo_val = photo_val_batch(cfg.photo_val_pairs, cfg.crop_hw, cfg.photo_cache) if cfg.photo_val_pairs else []
    log = _RunLog(out / "log.csv", step if ckpt is not None else None)
    sps = cfg.samples_per_step
    # "spawn": a forked worker inherits the locks of the parent's OpenCV/OpenMP thread pools and can
    # deadlock on its first cv2 call (seen here after the validation pairs were generated).
    workers = dict(num_workers=cfg.num_workers, worker_init_fn=_worker_init, multiprocessing_context="spawn",
                   persistent_workers=True) if cfg.num_workers else {}
    loader = DataLoader(dataset, batch_size=cfg.batch_size, sampler=range(step * sps, total * sps),
                        drop_last=True, **workers)
    finished = step >= total or train_s >= cfg.budget_s
    batches = iter(()) if finished else iter(loader)  # a finished run starts no worker

    def state(with_optimizer: bool = True) -> dict[str, Any]:
        s = {"format": CHECKPOINT_FORMAT, "step": step, "variant": cfg.variant, "model": model.state_dict(),
             "model_config": model_cfg.to_dict(), "config": cfg.to_dict(), "best_val_epe": best_epe,
             "train_s": train_s, "elapsed_s": elapsed_before + time.monotonic() - t_process}
        if with_optimizer:
            s |= {"optimizer": opt.state_dict(), "rng": _rng_state()}
        return s

    def checkpoint(periodic: bool) -> None:
        save_checkpoint(last_path, state())
        if periodic:
            save_checkpoint(out / f"step_{step}.pt", state())
            olds = sorted(out.glob("step_*.pt"), key=lambda p: int(p.stem.split("_")[1]))
            for p in olds[:max(0, len(olds) - cfg.keep_checkpoints)]:
                p.unlink(missing_ok=True)

    wall_limit_s = cfg.max_minutes * 60.0 if cfg.max_minutes else math.inf
    sums: dict[str, float] = defaultdict(float)
    n_sum, skipped, step_ema, t_interval = 0, 0, None, time.monotonic()
    val: dict[str, float] = {}
    val_s = ckpt_s = 0.0  # durations of the last validation and checkpoint, reserved before a deadline
    rows_before = len(log.rows)
    progress = _Progress(cfg.progress)
    stopped, first_step = "done", step
    with _StopFlag() as stop:
        while step < total and train_s < cfg.budget_s:
            t0 = time.monotonic()
            lr = cfg.lr_at(step, len(dataset), train_s)
            for g in opt.param_groups:
                g["lr"] = lr
            opt.zero_grad(set_to_none=True)
            finite, terms = True, defaultdict(float)
            for _ in range(cfg.accum_steps):
                b = next(batches)
                with torch.autocast("cpu", dtype=torch.bfloat16, enabled=cfg.bf16):
                    pred = model(b["left"], b["right"])
                # dsm_loss casts the outputs to fp32: the loss and its reductions never run in bf16.
                losses = dsm_loss(pred, b["disparity"], b["valid"] > 0.5, model_cfg.max_disparity, loss_cfg)
                if not torch.isfinite(losses["total"]):
                    finite = False
                if finite:  # keep drawing the remaining micro-batches so the data stream stays aligned
                    (losses["total"] / cfg.accum_steps).backward()
                    for k in LOSS_KEYS:
                        terms[k] += losses[k].item() / cfg.accum_steps
            grad_norm = math.nan
            if finite:
                grad_norm = torch.nn.utils.clip_grad_norm_(params, cfg.grad_clip or math.inf).item()
                finite = math.isfinite(grad_norm)
            if finite:
                opt.step()
                for k, v in terms.items():
                    sums[k] += v
                sums["grad_norm"] += grad_norm
                n_sum += 1
            else:
                skipped += 1
                opt.zero_grad(set_to_none=True)
                logger.warning("step %d: non-finite loss or gradient, step skipped", step)
            step += 1
            dt = time.monotonic() - t0
            train_s += dt
            step_ema = dt if step_ema is None else 0.9 * step_ema + 0.1 * dt
            run_s = time.monotonic() - t_process
            eta = min((total - step) * step_ema, cfg.budget_s - train_s)
            progress.update(f"step {step}/{total} loss {terms.get('total', math.nan):.3f} "
                            f"epe {terms.get('epe', math.nan):.3f} {step_ema:.2f} s/step eta {eta / 60:.0f} min")

            # Stop before the wall-clock limit, leaving room for one more step, validation and checkpoint.
            if stop.reason is None and run_s + 2.0 * step_ema + val_s + ckpt_s + 2.0 > wall_limit_s:
                stop.reason = "time budget"
            if stop.reason is None and max_new_steps is not None and step - first_step >= max_new_steps:
                stop.reason = "max_new_steps"
            last = step == total or train_s >= cfg.budget_s or stop.reason is not None
            do_val = bool(val_batches) and (step % cfg.val_every == 0 or last)
            if step % cfg.log_every == 0 or do_val or last:
                row: dict[str, Any] = {"step": step, "epoch": step * sps / len(dataset), "lr": lr,
                                       "skipped": skipped, "step_s": (time.monotonic() - t_interval) / max(
                                           1, n_sum + skipped),
                                       "train_s": train_s, "seconds": elapsed_before + run_s}
                if n_sum:
                    row |= {k: sums[k] / n_sum for k in (*LOSS_KEYS, "grad_norm")}
                if do_val:
                    t_val = time.monotonic()
                    val = evaluate(model, val_batches, model_cfg.max_disparity, cfg.bf16)
                    row |= {f"val_{k}": v for k, v in val.items()}
                    score = val.get("epe", math.inf)
                    if photo_val:
                        pv = evaluate(model, photo_val, model_cfg.max_disparity, cfg.bf16)
                        row |= {f"photo_{k}": v for k, v in pv.items()}
                        val |= {f"photo_{k}": v for k, v in pv.items()}
                        score = pv.get("epe", math.inf)
                    if score < best_epe:
                        best_epe = score
                        save_checkpoint(out / "best.pt", state(with_optimizer=False))
                    val_s = time.monotonic() - t_val
                log.append(row)
                draw_curves(log.rows, out / "curves.png", title=f"{cfg.variant}  {out}")
                logger.info("step %d/%d lr %.3g loss %s epe %s val_epe %s (%.2f s/step)", step, total, lr,
                            log.rows[-1]["total"], log.rows[-1]["epe"], log.rows[-1]["val_epe"], step_ema)
                sums.clear()
                n_sum, skipped, t_interval = 0, 0, time.monotonic()
            if step % cfg.checkpoint_every == 0 or last:
                t_ckpt = time.monotonic()
                checkpoint(periodic=step % cfg.checkpoint_every == 0)
                ckpt_s = time.monotonic() - t_ckpt
            if stop.reason is not None:
                stopped = stop.reason
                break
    progress.close()
    logger.info("stopped (%s) at step %d/%d; checkpoint %s", stopped, step, total, last_path)
    return TrainResult(step=step, total_steps=total, stopped=stopped, checkpoint=last_path, val=val,
                       rows=log.rows[rows_before:])
