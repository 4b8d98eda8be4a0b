"""The training loop as a :class:`Trainer`: one run's model, optimiser, data stream and run folder, with
``step`` (one optimiser step), ``validate`` and ``checkpoint``; ``run`` drives them until the run ends,
its budget is spent or a signal arrives. ``models.train.train`` is the entry point.

The recipe follows the authors' train.py (OFFICIAL_ARCH §5, §8); see :mod:`models.train` for what this
adds for CPU training and for the run folder's files.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import math
import random
import signal
import statistics
import threading
import time
from collections import defaultdict
from datetime import datetime, timezone
from pathlib import Path
from typing import Any, Iterable

import cv2
import numpy as np
import torch
from torch.utils.data import DataLoader, Dataset

from dsm_eval.metrics import BAD_THRESHOLDS, D1_ABS_THRESH, D1_REL_THRESH
from dsm_infer.io.atomic import atomic_path

from .checkpoint import TRAIN_FORMAT, CheckpointError, load_model, load_weights, read_checkpoint, save_state
from .config import DSMConfig, LossConfig
from .ema import EMA_ENTRY, WeightEMA
from .head_fit import HeadFitError, fit_head
from .losses import dsm_loss, gt_mask
from .registry import build_model
from .run_log import LOSS_KEYS, Progress, RunLog, append_segment, draw_curves, machine_record, progress_text
from .train_data import make_train_set, photo_validation, procedural_validation, thin_validation
from .train_config import RUN_CONTROL_FIELDS, TrainConfig, TrainConfigError

logger = logging.getLogger(__name__)

#: Smoothing of the step-time estimate (exponential moving average weight of the newest step).
_STEP_EMA = 0.1
#: Seconds kept free before ``max_minutes`` besides two steps, a validation and a checkpoint.
_DEADLINE_SLACK_S = 2.0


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


def freeze_except(model: torch.nn.Module, names: tuple[str, ...]) -> list[torch.nn.Module]:
    """Freeze every top-level module of ``model`` but those named (none: nothing is frozen).

    Returns:
        The frozen modules (to keep in eval mode while training).

    Raises:
        TrainConfigError: a name is not a top-level module with parameters.
    """
    if not names:
        return []
    children = {n: m for n, m in model.named_children() if any(True for _ in m.parameters())}
    unknown = [n for n in names if n not in children]
    if unknown:
        raise TrainConfigError(f"train_modules: the network has no module '{unknown[0]}' with weights "
                               f"(it has: {', '.join(children)})")
    frozen = [m for n, m in children.items() if n not in names]
    for m in frozen:
        m.requires_grad_(False)
    return frozen


def to_device(batch: dict[str, torch.Tensor], device: torch.device) -> dict[str, torch.Tensor]:
    """A batch's tensors on ``device`` (the same dict on the CPU)."""
    if device.type == "cpu":
        return batch
    return {k: v.to(device, non_blocking=True) if isinstance(v, torch.Tensor) else v for k, v in batch.items()}


@torch.no_grad()
def evaluate(model: torch.nn.Module, batches: Iterable[dict[str, torch.Tensor]], max_disparity: int,
             bf16: bool) -> dict[str, float]:
    """Mean over images of the refined disparity's EPE, > 2 px and > 3 px rates (%) and KITTI D1 (%), with
    the thresholds of :mod:`dsm_eval.metrics`; ``epe_med`` is the median over images of the per-image EPE
    (a few pairs with many gross pixels move the mean, and this says whether they did).

    Pixels count where 0 < gt < max_disparity and valid; images with none are skipped.
    """
    was_training = model.training
    model.eval()
    device = next(model.parameters(), torch.empty(0)).device  # a parameter-free model: the CPU
    per_image = defaultdict(list)
    try:
        for b in batches:
            b = to_device(b, device)
            with torch.autocast(device.type, dtype=torch.bfloat16, enabled=bf16):
                out = model(b["left"], b["right"])
            gt = b["disparity"]
            for i in range(gt.shape[0]):
                mask = gt_mask(gt[i], max_disparity, b["valid"][i] > 0.5)
                if not mask.any():
                    continue
                err = (out.refined[i].float() - gt[i])[mask].abs()
                per_image["epe"].append(err.mean().item())
                per_image["bad2"].append(100.0 * (err > BAD_THRESHOLDS[1]).float().mean().item())
                per_image["bad3"].append(100.0 * (err > BAD_THRESHOLDS[2]).float().mean().item())
                d1 = (err > D1_ABS_THRESH) & (err > D1_REL_THRESH * gt[i][mask])
                per_image["d1"].append(100.0 * d1.float().mean().item())
    finally:
        model.train(was_training)
    out = {k: float(np.mean(v)) for k, v in per_image.items()}
    if per_image["epe"]:
        out["epe_med"] = float(np.median(per_image["epe"]))
    return out


def _utc_now() -> str:
    return datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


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


class Trainer:
    """One training run (a new one, or the continuation of ``out_dir/last.pt``).

    Args:
        cfg: the run. With ``resume`` and an existing ``out_dir/last.pt``, only its run-control fields
            (``RUN_CONTROL_FIELDS``) are used; the recipe comes from the checkpoint.
        resume: continue from ``out_dir/last.pt`` if it exists (else start fresh).
        train_set: a stream-position-indexed dataset (see ``models.dataset``) instead of the one ``cfg``
            describes (tests).
        val_batches: validation batches instead of the procedural validation pairs (tests).

    Raises:
        TrainConfigError: a bad configuration, an unusable checkpoint, or ``out_dir`` already holds a run
            and ``resume`` is off.
        FileNotFoundError: ``finetune_from`` does not exist.
    """

    def __init__(self, cfg: TrainConfig, *, resume: bool = False, train_set: Dataset | None = None,
                 val_batches: list[dict[str, torch.Tensor]] | None = None) -> None:
        self.t_process = time.monotonic()
        self.out = Path(cfg.out_dir)
        self.last_path = self.out / "last.pt"
        ckpt = self._previous_run(cfg, resume)
        if ckpt is not None:
            cfg = _resolve_resume(cfg, ckpt)
        self.cfg = cfg
        if cfg.device == "cuda" and not torch.cuda.is_available():
            raise TrainConfigError("device cuda: this machine's PyTorch sees no CUDA GPU (train with device cpu)")
        self.device = torch.device(cfg.device)
        torch.set_num_threads(cfg.num_threads)
        # The data first: a dataset that cannot be opened leaves no run folder behind.
        self.dataset = train_set if train_set is not None else make_train_set(cfg)
        self.total = cfg.total_steps(len(self.dataset))
        torch.manual_seed(cfg.seed)
        upsample = {} if cfg.upsample == "variant" else {"upsample": cfg.upsample}
        self.model = build_model(cfg.variant, refine=cfg.refine, refine_matchability=cfg.refine_matchability,
                                 feature_norm=cfg.feature_norm, feature_upscale=cfg.feature_upscale,
                                 reg_upsample=cfg.reg_upsample,
                                 select_windows=cfg.select_windows, fine_width=cfg.fine_width,
                                 fine_radius=cfg.fine_radius, fine_step=cfg.fine_step,
                                 rematch_width=cfg.rematch_width, **upsample).to(self.device)
        self.model_cfg: DSMConfig = self.model.cfg
        self.frozen = freeze_except(self.model, cfg.train_modules)
        self.loss_cfg = LossConfig(initial=cfg.loss_initial, joint=cfg.loss_joint, refined=cfg.loss_refined,
                                   occluded=cfg.loss_occluded, rank=cfg.loss_rank,
                                   rank_threshold=cfg.loss_rank_threshold,
                                   rank_temperature=cfg.loss_rank_temperature, confidence=cfg.loss_confidence)
        self.params = [p for p in self.model.parameters() if p.requires_grad]
        self.opt = torch.optim.Adam(self.params, lr=cfg.lr, betas=(cfg.beta1, cfg.beta2),
                                    weight_decay=cfg.weight_decay)
        self.step_count, self.train_s, self.elapsed_before, self.best_epe = 0, 0.0, 0.0, math.inf
        self.ema: WeightEMA | None = None
        self.val_batches = val_batches if val_batches is not None else procedural_validation(cfg)
        self.photo_val = photo_validation(cfg)
        self.thin_val = thin_validation(cfg)
        self._restore(ckpt)
        if cfg.ema_decay:  # after the warm start's weights are in: the average starts from them
            self.ema = WeightEMA(self.model, cfg.ema_decay)
            if ckpt is not None:
                if EMA_ENTRY not in ckpt:
                    raise TrainConfigError(f"{self.last_path} lacks the weight average its run keeps (ema_decay)")
                self.ema.load_state_dict(ckpt[EMA_ENTRY])
        self.train_mode()
        # the run folder once the weights are in: a warm start that does not fit leaves none behind either
        self.out.mkdir(parents=True, exist_ok=True)
        with atomic_path(self.out / "config.json") as tmp:
            tmp.write_text(json.dumps(cfg.to_dict(), indent=2) + "\n")

        self.log = RunLog(self.out / "log.csv", self.step_count if ckpt is not None else None)
        self.batches = self._stream()

    def train_mode(self) -> None:
        """Training mode, except for the frozen modules (their BatchNorm keeps its statistics)."""
        self.model.train()
        for module in self.frozen:
            module.eval()

    def _previous_run(self, cfg: TrainConfig, resume: bool) -> dict[str, Any] | None:
        """The checkpoint to resume, or None for a fresh run (refused if the folder holds a run)."""
        if resume and self.last_path.exists():
            try:
                return read_checkpoint(self.last_path, (TRAIN_FORMAT,))
            except CheckpointError as exc:
                raise TrainConfigError(f"{self.last_path} is not a dsm training checkpoint") from exc
        if self.last_path.exists():
            raise TrainConfigError(f"{self.out} already holds a run ({self.last_path.name}): add --resume to "
                                   "continue it, or give another --out-dir")
        return None

    def _restore(self, ckpt: dict[str, Any] | None) -> None:
        """Load the resumed state, or the fine-tuning weights."""
        cfg = self.cfg
        if ckpt is not None:
            self.model.load_state_dict(ckpt["model"])
            self.opt.load_state_dict(ckpt["optimizer"])
            self.step_count, self.train_s, self.elapsed_before = ckpt["step"], ckpt["train_s"], ckpt["elapsed_s"]
            self.best_epe = ckpt["best_val_epe"]
            _set_rng_state(ckpt["rng"])
            logger.info("resumed %s at step %d/%d", self.last_path, self.step_count, self.total)
        elif cfg.finetune_from:
            loaded, left = load_weights(self.model, cfg.finetune_from, partial=cfg.finetune_partial)
            logger.info("initialised from %s (%d entries loaded, %d left as initialised)",
                        cfg.finetune_from, loaded, left)
            if cfg.head_fit_steps:
                self._fit_head()

    def _fit_head(self) -> None:
        """The head fit of a fresh warm-started run (``models.head_fit``), on the run's first training
        batches; its KL and time go to ``head_fit.json``."""
        cfg = self.cfg
        try:
            teacher = load_model(cfg.finetune_from)
        except CheckpointError as exc:
            raise TrainConfigError(f"head fit: {exc}") from exc
        workers = dict(num_workers=cfg.num_workers, worker_init_fn=_worker_init,
                       multiprocessing_context="spawn") if cfg.num_workers else {}
        loader = DataLoader(self.dataset, batch_size=cfg.batch_size,
                            sampler=range(0, cfg.head_fit_steps * cfg.batch_size), drop_last=True, **workers)
        record: dict[str, Any] = {"teacher": self._val_metrics(teacher), "before": self._val_metrics(self.model)}
        try:
            result = fit_head(self.model, teacher, iter(loader), cfg.head_fit_steps, lr=cfg.head_fit_lr,
                              bf16=cfg.bf16)
        except HeadFitError as exc:
            raise TrainConfigError(str(exc)) from exc
        record |= {"fit": result.to_dict(), "after": self._val_metrics(self.model)}
        logger.info("head fit: validation %s", json.dumps({k: record[k] for k in ("teacher", "before", "after")}))
        self.out.mkdir(parents=True, exist_ok=True)
        with atomic_path(self.out / "head_fit.json") as tmp:
            tmp.write_text(json.dumps(record, indent=2) + "\n")

    def _val_metrics(self, model: torch.nn.Module) -> dict[str, float]:
        """Validation metrics of ``model``: procedural (``epe``, ``bad3``, ...) and, with photo validation,
        ``photo_*``; no side effects."""
        max_disp = self.model_cfg.max_disparity
        out = evaluate(model, self.val_batches, max_disp, self.cfg.bf16) if self.val_batches else {}
        if self.photo_val:
            out |= {f"photo_{k}": v for k, v in evaluate(model, self.photo_val, max_disp, self.cfg.bf16).items()}
        if self.thin_val:
            out |= {f"thin_{k}": v for k, v in evaluate(model, self.thin_val, max_disp, self.cfg.bf16).items()}
        return out

    def _stream(self):
        """Batches from the current stream position to the end of the run (no worker for a finished run)."""
        cfg, sps = self.cfg, self.cfg.samples_per_step
        # "spawn": a forked worker inherits the locks of the parent's OpenCV/OpenMP thread pools and can
        # deadlock on its first cv2 call (seen here after the validation pairs were generated).
        workers = dict(num_workers=cfg.num_workers, worker_init_fn=_worker_init, multiprocessing_context="spawn",
                       persistent_workers=True) if cfg.num_workers else {}
        loader = DataLoader(self.dataset, batch_size=cfg.batch_size,
                            sampler=range(self.step_count * sps, self.total * sps), drop_last=True,
                            pin_memory=self.device.type == "cuda", **workers)
        return iter(()) if self.finished else iter(loader)

    @property
    def finished(self) -> bool:
        """All steps done, or the training-time budget spent."""
        return self.step_count >= self.total or self.train_s >= self.cfg.budget_s

    # ---- step / validate / checkpoint ----------------------------------------------------------------

    def step(self) -> tuple[dict[str, float], float, float]:
        """One optimiser step over ``accum_steps`` micro-batches; a non-finite loss or gradient skips it.

        Returns:
            (mean loss terms of the micro-batches, empty if skipped; gradient norm, NaN if skipped;
            learning rate used).
        """
        cfg = self.cfg
        lr = cfg.lr_at(self.step_count, len(self.dataset), self.train_s)
        for g in self.opt.param_groups:
            g["lr"] = lr
        self.opt.zero_grad(set_to_none=True)
        finite, terms = True, defaultdict(float)
        for _ in range(cfg.accum_steps):
            b = to_device(next(self.batches), self.device)
            with torch.autocast(self.device.type, dtype=torch.bfloat16, enabled=cfg.bf16):
                pred = self.model(b["left"], b["right"], hold_windows=cfg.loss_rank_hold_windows)
            # dsm_loss casts the outputs to fp32: the loss and its reductions never run in bf16.
            losses = dsm_loss(pred, b["disparity"], b["valid"] > 0.5, self.model_cfg.max_disparity, self.loss_cfg,
                              noc=b["noc"] > 0.5 if "noc" in b else None)
            if not torch.isfinite(losses["total"]):
                finite = False
            if finite:  # keep drawing the remaining micro-batches so the data stream stays aligned
                (losses["total"] / cfg.accum_steps).backward()
                for k in LOSS_KEYS:
                    terms[k] += losses[k].item() / cfg.accum_steps
        grad_norm = math.nan
        if finite:
            grad_norm = torch.nn.utils.clip_grad_norm_(self.params, cfg.grad_clip or math.inf).item()
            finite = math.isfinite(grad_norm)
        if finite:
            self.opt.step()
            if self.ema is not None:
                self.ema.update(self.model)
        else:
            self.opt.zero_grad(set_to_none=True)
            logger.warning("step %d: non-finite loss or gradient, step skipped", self.step_count)
            terms, grad_norm = defaultdict(float), math.nan
        self.step_count += 1
        return dict(terms), grad_norm, lr

    def validate(self) -> tuple[dict[str, float], dict[str, float]]:
        """Validation metrics (``epe``, ``bad3``, ... and, with photo validation, ``photo_*``, with thin-structure
        validation ``thin_*``) and the log row's ``val_*``/``photo_*``/``thin_*`` entries; writes ``best.pt`` on
        a new best EPE (of the photo set when there is one)."""
        val = self._val_metrics(self.model)
        self.train_mode()  # evaluate() restores train mode on the whole tree, the frozen part included
        row = {(k if k.startswith(("photo_", "thin_")) else f"val_{k}"): v for k, v in val.items()}
        score = val.get("photo_epe" if self.photo_val else "epe", math.inf)
        if score < self.best_epe:
            self.best_epe = score
            save_state(self.out / "best.pt", self.state(with_optimizer=False))
        return val, row

    def state(self, with_optimizer: bool = True) -> dict[str, Any]:
        """The run's state in ``TRAIN_FORMAT`` (the weights-only form for ``best.pt``)."""
        s = {"format": TRAIN_FORMAT, "step": self.step_count, "variant": self.cfg.variant,
             "model": self.model.state_dict(), "model_config": self.model_cfg.to_dict(),
             "config": self.cfg.to_dict(), "best_val_epe": self.best_epe, "train_s": self.train_s,
             "elapsed_s": self.elapsed_before + time.monotonic() - self.t_process}
        if with_optimizer:
            s |= {"optimizer": self.opt.state_dict(), "rng": _rng_state()}
            if self.ema is not None:
                s[EMA_ENTRY] = self.ema.state_dict()
        return s

    def checkpoint(self, periodic: bool) -> None:
        """Write ``last.pt`` (and, if ``periodic``, ``step_N.pt``, keeping the newest ``keep_checkpoints``)."""
        save_state(self.last_path, self.state())
        if periodic:
            save_state(self.out / f"step_{self.step_count}.pt", self.state())
            olds = sorted(self.out.glob("step_*.pt"), key=lambda p: int(p.stem.split("_")[1]))
            for p in olds[:max(0, len(olds) - self.cfg.keep_checkpoints)]:
                p.unlink(missing_ok=True)

    # ---- the loop ------------------------------------------------------------------------------------

    def run(self, max_new_steps: int | None = None) -> TrainResult:
        """Train until the run is done, its budget is spent, ``max_minutes`` is near, a signal arrives, or
        ``max_new_steps`` steps of this call are done; always ends with a checkpoint.

        Returns:
            TrainResult.
        """
        cfg, total = self.cfg, self.total
        wall_limit_s = cfg.max_minutes * 60.0 if cfg.max_minutes else math.inf
        interval = _Interval()
        step_ema: float | None = None
        val: dict[str, float] = {}
        val_s = ckpt_s = 0.0  # durations of the last validation and checkpoint, reserved before a deadline
        rows_before = len(self.log.rows)
        progress = Progress(cfg.progress)
        stopped, first_step, train_s_before = "done", self.step_count, self.train_s
        utc_start, step_times = _utc_now(), []
        with _StopFlag() as stop:
            while not self.finished:
                t0 = time.monotonic()
                terms, grad_norm, lr = self.step()
                interval.add(terms, grad_norm)
                dt = time.monotonic() - t0
                self.train_s += dt
                step_times.append(dt)
                step_ema = dt if step_ema is None else (1 - _STEP_EMA) * step_ema + _STEP_EMA * dt
                run_s = time.monotonic() - self.t_process
                left_s = min(cfg.budget_s - self.train_s, wall_limit_s - run_s)
                progress.update(progress_text(self.step_count, total, step_ema, left_s,
                                              terms.get("total", math.nan), terms.get("epe", math.nan)))

                # Stop before the wall-clock limit, leaving room for one more step, validation and checkpoint.
                reserve_s = 2.0 * step_ema + val_s + ckpt_s + _DEADLINE_SLACK_S
                if stop.reason is None and run_s + reserve_s > wall_limit_s:
                    stop.reason = "time budget"
                if (stop.reason is None and max_new_steps is not None
                        and self.step_count - first_step >= max_new_steps):
                    stop.reason = "max_new_steps"
                last = self.finished or stop.reason is not None
                do_val = bool(self.val_batches) and (self.step_count % cfg.val_every == 0 or last)
                if self.step_count % cfg.log_every == 0 or do_val or last:
                    row = interval.row(self.step_count, self.step_count * cfg.samples_per_step / len(self.dataset),
                                       lr, self.train_s, self.elapsed_before + run_s)
                    if do_val:
                        t_val = time.monotonic()
                        val, val_row = self.validate()
                        row |= val_row
                        val_s = time.monotonic() - t_val
                    self._log(row, lr, step_ema)
                    interval = _Interval()
                if self.step_count % cfg.checkpoint_every == 0 or last:
                    t_ckpt = time.monotonic()
                    self.checkpoint(periodic=self.step_count % cfg.checkpoint_every == 0)
                    ckpt_s = time.monotonic() - t_ckpt
                if stop.reason is not None:
                    stopped = stop.reason
                    break
        progress.close()
        if step_times:
            append_segment(self.out / "segments.jsonl", {
                "utc_start": utc_start, "utc_end": _utc_now(), "steps": [first_step, self.step_count],
                "train_s": round(self.train_s - train_s_before, 1),
                "step_s_median": round(statistics.median(step_times), 3), "stopped": stopped,
                "bf16": cfg.bf16, "machine": machine_record(cfg.num_threads),
                "device": torch.cuda.get_device_name(self.device) if self.device.type == "cuda" else "cpu"})
        logger.info("stopped (%s) at step %d/%d; checkpoint %s", stopped, self.step_count, total,
                    self.last_path)
        return TrainResult(step=self.step_count, total_steps=total, stopped=stopped, checkpoint=self.last_path,
                           val=val, rows=self.log.rows[rows_before:])

    def _log(self, row: dict[str, Any], lr: float, step_ema: float) -> None:
        """Append a ``log.csv`` row, redraw ``curves.png`` and log a line."""
        self.log.append(row)
        draw_curves(self.log.rows, self.out / "curves.png", title=f"{self.cfg.variant}  {self.out}")
        last = self.log.rows[-1]
        logger.info("step %d/%d lr %.3g loss %s epe %s val_epe %s (%.2f s/step)", self.step_count, self.total,
                    lr, last["total"], last["epe"], last["val_epe"], step_ema)


class _Interval:
    """Loss terms and gradient norms summed since the last log row, and the steps skipped."""

    def __init__(self) -> None:
        self.sums: dict[str, float] = defaultdict(float)
        self.n, self.skipped, self.t0 = 0, 0, time.monotonic()

    def add(self, terms: dict[str, float], grad_norm: float) -> None:
        if not terms:
            self.skipped += 1
            return
        for k, v in terms.items():
            self.sums[k] += v
        self.sums["grad_norm"] += grad_norm
        self.n += 1

    def row(self, step: int, epoch: float, lr: float, train_s: float, seconds: float) -> dict[str, Any]:
        row: dict[str, Any] = {"step": step, "epoch": epoch, "lr": lr, "skipped": self.skipped,
                               "step_s": (time.monotonic() - self.t0) / max(1, self.n + self.skipped),
                               "train_s": train_s, "seconds": seconds}
        if self.n:
            row |= {k: self.sums[k] / self.n for k in (*LOSS_KEYS, "grad_norm")}
        return row
