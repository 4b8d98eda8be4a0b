"""The training run's configuration. Torch-free, so ``cli.py`` can read its defaults without torch.

Paper / authors' recipe (OFFICIAL_ARCH §8): Adam (0.9, 0.999), weight decay 0, lr 1e-3 halved at 62.5 %,
75 % and 87.5 % of the steps (epochs 10/12/14 of 16), 256x512 crops, batch 16, no warm-up, no clipping.
The defaults here keep that recipe but size the run for two CPU cores (a smaller crop and batch, bf16
autocast, a procedural data stream) and clip the gradient norm (see ``grad_clip``).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, fields
from typing import Any

from dsm_infer.contract import STRIDE
from dsm_infer.runtime.cpu import has_native_bf16
from dsm_infer.errors import DsmError

from dsm_data.procedural.config import VAL_SEED_OFFSET
from dsm_data.readers import KINDS as DATA_KINDS

from .variants import VARIANTS


class TrainConfigError(DsmError, ValueError):
    """A training configuration or run folder that cannot be used (the CLI shows it as one line)."""

#: Fields that only steer the process (budget, threads, precision, logging); they may change on ``--resume``.
#: Every other field changes the optimisation and is taken from the checkpoint when resuming. ``bf16`` is here
#: because its speed is the machine's (a run resumed on a CPU without native bf16 would run ~35x slower under
#: bf16); it changes rounding, not the recipe, and each process's choice is in the run's ``segments.jsonl``.
RUN_CONTROL_FIELDS = ("max_minutes", "num_threads", "num_workers", "bf16", "device", "log_every", "val_every",
                      "checkpoint_every", "keep_checkpoints", "out_dir", "progress")


@dataclass(frozen=True)
class TrainConfig:
    """Everything a training run needs; stored in every checkpoint.

    Every field's meaning is its ``help`` metadata, which ``dsm train --help`` shows.
    """

    variant: str = field(default="dsm-fast", metadata={"choices": tuple(VARIANTS),
        "help": "model variant (README: Variants)."})
    data_root: str | None = field(default=None, metadata={"path": {"file_okay": False},
        "help": "folder of a real dataset (layout: data_kind); without it, training uses procedural pairs."})
    data_kind: str = field(default="auto", metadata={"choices": ("auto", *DATA_KINDS),
        "help": "layout of data_root (auto: detected from its files)."})
    procedural_length: int = field(default=200_000, metadata={
        "help": "distinct procedural training pairs (seeds seed_offset ..); one epoch."})
    seed_offset: int = field(default=0, metadata={"help": "first procedural training seed."})
    crop_height: int = field(default=192, metadata={
        "help": "training crop height (multiple of 32; the paper uses 256)."})
    crop_width: int = field(default=384, metadata={"help": "training crop width (multiple of 32; the paper uses 512)."})
    batch_size: int = field(default=4, metadata={"help": "pairs per forward pass."})
    accum_steps: int = field(default=1, metadata={
        "help": "forward passes accumulated into one optimiser step (effective batch batch_size * accum_steps)."})
    steps: int = field(default=3000, metadata={
        "help": "optimiser steps of the whole run (ignored when epochs is set); with budget_minutes an upper bound."})
    epochs: int | None = field(default=None, metadata={
        "help": "if set, the run is epochs passes over the data, dropping the last partial step."})
    lr: float = field(default=1e-3, metadata={"help": "initial learning rate."})
    lr_decay: float = field(default=0.5, metadata={
        "help": "factor applied at each boundary (0.5 for the Scene Flow recipe, 0.1 for KITTI)."})
    lr_boundaries: tuple[float, ...] = field(default=(0.625, 0.75, 0.875), metadata={
        "help": "boundaries as fractions of the run (the authors' --boundaries): of the total steps, or of "
                "budget_minutes of training time, whichever is reached first."})
    warmup_steps: int = field(default=0, metadata={
        "help": "linear lr warm-up over this many first steps (0: none, the authors'). For warm starts with a "
                "fresh Adam: stages 4 and 4b began with gradient norms of 190-500."})
    lr_boundary_epochs: tuple[int, ...] | None = field(default=None, metadata={
        "help": "boundaries in epochs instead (e.g. 10, 12, 14); overrides lr_boundaries."})
    beta1: float = field(default=0.9, metadata={"help": "Adam beta 1."})
    beta2: float = field(default=0.999, metadata={"help": "Adam beta 2."})
    weight_decay: float = field(default=0.0, metadata={"help": "Adam weight decay (L2, as torch.optim.Adam)."})
    grad_clip: float | None = field(default=1000.0, metadata={
        "help": "clip the global gradient norm to this (the authors do not clip). On by default: "
                "the zero-initialised CSPN kernel head sits where the kernel normaliser a / (sum|a| + 1e-9) has a "
                "~1e12 gradient, so an unclipped first step leaves Adam's second moment of that layer ~1e20 and "
                "freezes it for tens of thousands of steps. Typical norms after the first step are 1e2-1e3."})
    refine: bool = field(default=True, metadata={
        "help": "build the variant with the CSPN refinement (Table 2 ablation switch)."})
    refine_matchability: bool = field(default=True, metadata={
        "help": "feed matchability to the refinement's kernel net (Table 2 ablation switch)."})
    feature_norm: str = field(default="batch", metadata={"choices": ("batch", "instance", "pixel"),
        "help": "normalisation of the feature net (see models/blocks.py): batch (the paper), instance or pixel; "
                "with finetune_from a BatchNorm checkpoint, its weights warm-start the others."})
    feature_upscale: int = field(default=1, metadata={
        "help": "compute the 2D features on the pair enlarged this many times (1 or 2; bicubic) and area-pool them "
                "back onto the 1/4 grid (models/config.py); 2 is an experiment (stage 23), 1 the paper."})
    reg_upsample: str = field(default="shuffle", metadata={"choices": ("shuffle", "smooth", "trilinear"),
        "help": "way of the stride-2 regulariser to the 1/4 score (models/config.py): shuffle (sub-voxel "
                "children), smooth (shuffle and a low-pass in space: no 8-px grid, the same weights, so a "
                "shuffle checkpoint starts it as it is) or trilinear (no 8-px grid; with finetune_from a "
                "shuffle checkpoint and finetune_partial, its weights warm-start trilinear)."})
    upsample: str = field(default="variant", metadata={"choices": ("variant", "volume", "maps", "convex"),
        "help": "x4 upsampling (models/config.py): the variant's own, volume, maps (bilinear disparity and "
                "matchability) or convex (learned from the left image and the score; starts as bilinear, so a "
                "maps checkpoint warm-starts it with finetune_partial)."})
    select_windows: tuple[int, ...] = field(default=(), metadata={
        "help": "hypothesis selection after the CSPN (models/hypotheses.py): odd window sizes whose local max and "
                "min of the disparity are candidates beside it, checked against the right image at full "
                "resolution (e.g. 5,17). It starts as the identity, so a checkpoint without it warm-starts it with "
                "finetune_partial. Empty: off."})
    fine_width: int = field(default=0, metadata={
        "help": "the fine stage after the CSPN (models/fine.py): local re-matching at 1/2 resolution around the "
                "refined disparity, this many channels (e.g. 24). It starts as the identity, so a checkpoint "
                "without it warm-starts it with finetune_partial. 0: off."})
    fine_radius: float = field(default=4.0, metadata={
        "help": "the fine stage's offsets reach +-this many px (full resolution) around the disparity."})
    fine_step: float = field(default=1.0, metadata={"help": "spacing of the fine stage's offsets, px."})
    rematch_width: int = field(default=0, metadata={
        "help": "the re-match stage after the CSPN (models/rematch.py): a learned read-out of a fixed "
                "full-resolution ZNCC cost around the refined disparity, this many channels (e.g. 16). It starts "
                "as the identity, so a checkpoint without it warm-starts it with finetune_partial. 0: off."})
    train_modules: tuple[str, ...] = field(default=(), metadata={
        "help": "train only these top-level modules of the network (e.g. select); the rest is frozen: no "
                "gradients, its BatchNorm statistics kept. Empty: the whole network."})
    loss_initial: float = field(default=1.0, metadata={"help": "weight of the initial-disparity L1 (0 disables it)."})
    loss_joint: float = field(default=1.0, metadata={"help": "weight of the Laplacian NLL uncertainty loss."})
    loss_refined: float = field(default=1.0, metadata={"help": "weight of the refined-disparity L1."})
    loss_occluded: float = field(default=0.0, metadata={
        "help": "extra weight of the refined-disparity L1 on the left-only pixels (valid, not seen by the right "
                "camera: the generators' exact occlusion masks), where the disparity should extend the "
                "background; 0: every pixel the same weight."})
    loss_rank: float = field(default=0.0, metadata={
        "help": "weight of the matchability ranking loss (models.losses.ranking_loss): a pairwise logistic loss "
                "that asks the matchability of each unmatchable pixel (refined error above loss_rank_threshold, "
                "or left-only) to be below that of a matchable one of the same image; 0: off."})
    loss_rank_threshold: float = field(default=2.0, metadata={
        "help": "refined error (px) above which a pixel is unmatchable for loss_rank."})
    loss_rank_temperature: float = field(default=0.5, metadata={
        "help": "temperature of loss_rank's logistic, nats of matchability."})
    loss_confidence: float = field(default=1.0, metadata={
        "min": 0.0, "help": "weight of the confidence stage's cross-entropy towards |refined error| <= 2 px, for a "
                            "model with the stage (models/confidence.py; its inputs detached, so it trains the stage "
                            "alone)."})
    loss_rank_hold_windows: tuple[int, ...] = field(default=(), metadata={
        "help": "soft-argmin windows (0: all candidates) whose means loss_rank's gradient must not move: the "
                "ranking term then reads the matchability through models.hold_mean, which projects its gradient "
                "off those means' directions per pixel of the score volume. Empty: the plain matchability."})
    ema_decay: float = field(default=0.0, metadata={
        "help": "keep an exponential moving average of the weights with this decay (models/ema.py; a horizon of "
                "about 1 / (1 - decay) steps), saved in the checkpoints as a second candidate of the run: "
                "python -m models.ema OUT.pt CKPT.pt extracts it. 0: none."})
    bf16: bool | None = field(default=None, metadata={
        "default_text": "on where the CPU has native bf16 (AMX or AVX-512-BF16), else fp32",
        "help": "run forward and backward under bf16 autocast (the loss stays fp32). Unset: on only where the CPU "
                "has native bf16 (dsm_infer.runtime.cpu.has_native_bf16); emulated bf16 can be far slower than fp32 (a default "
                "step: ~180 s against ~5 s on an AVX2 CPU)."})
    device: str = field(default="cpu", metadata={"choices": ("cpu", "cuda"),
        "help": "where the network trains: cpu, or cuda (a GPU where one is lent; the data is still made on the CPU "
                "by num_workers processes, bf16 autocast unless bf16 is set false). A run may resume on the other."})
    seed: int = field(default=0, metadata={"help": "seed of the weight initialisation and of the real-data shuffle."})
    finetune_from: str | None = field(default=None, metadata={"path": {"exists": True, "dir_okay": False},
        "help": "initialise the weights (strictly) from this state dict or checkpoint."})
    finetune_partial: bool = field(default=False, metadata={
        "help": "with finetune_from, load only the entries whose name and shape match (warm start of another "
                "variant, e.g. dsm-fast from dsm-small's features and refinement)."})
    head_fit_steps: int = field(default=0, metadata={
        "help": "before a fresh run from finetune_from trains the whole network, this many steps fit only the "
                "regulariser's head and fine branch to the finetune_from network's disparity distributions "
                "(models/head_fit.py; for a warm start that changed the head, e.g. reg_upsample trilinear from a "
                "shuffle checkpoint). 0: none."})
    head_fit_lr: float = field(default=1.0e-3, metadata={"help": "Adam learning rate of the head fit."})
    photo_fraction: float = field(default=0.0, metadata={
        "help": "share of the training stream made from single photographs (dsm_data.photo; the rest is "
                "procedural). 0 trains on procedural pairs only; > 0 needs the photograph cache (python -m "
                "dsm_data.photo.fetch) and fails without it."})
    photo_length: int = field(default=200_000, metadata={
        "help": "distinct photo-based training pairs (seeds seed_offset ..)."})
    photo_cache: str | None = field(default=None, metadata={
        "help": "photograph cache folder (default: $DSM_PHOTO_CACHE, else ~/.cache/dsm/photos)."})
    photo_max_disparity: float = field(default=176.0, metadata={
        "help": "largest disparity drawn for photo-based pairs (at most the model's range)."})
    photo_enlarge_prob: float = field(default=0.0, metadata={
        "help": "probability that a photo-based training pair is cut from an enlarged photograph (0.5-1 photo "
                "px per pair px, bicubic), like the soft views --scale auto gives the network for small pairs."})
    photo_supersample: int = field(default=1, metadata={
        "help": "render photo-based training pairs on a grid this many times finer and shrink both views by "
                "pixel area (dsm_data/photo/generator.py), so both are equally sharp at sub-pixel disparities; "
                "1: the pair's own grid (the right view softer where the disparity is fractional)."})
    photo_noise_max: float = field(default=4.0, metadata={
        "help": "largest per-view sensor-noise level of photo-based training pairs (grey levels; "
                "dsm_data/augment.py's noise_sigma is drawn in [0, this])."})
    photo_thin_prob: float = field(default=0.0, metadata={
        "help": "probability that a photo-based training pair gets thin see-through structures in front (bars, "
                "fences, rings, spoked wheels; dsm_data/photo/thin.py), with the photograph's own background "
                "seen between them."})
    eraser_prob: float = field(default=0.0, metadata={
        "help": "probability of erased rectangles on the right view (RAFT-Stereo's eraser)."})
    jitter_prob: float = field(default=0.0, metadata={
        "help": "probability of a vertical shift of the right view by up to jitter_max px."})
    jitter_max: float = field(default=1.5, metadata={"help": "largest vertical shift in px."})
    photo_val_pairs: int = field(default=0, metadata={
        "help": "fixed photo-based validation pairs on held-out photographs; 0 disables them. With them, best.pt "
                "follows the photo validation EPE (procedural validation alone picked the wrong run in the photo "
                "probe of shared/MEASURED.md)."})
    photo_thin_val_pairs: int = field(default=0, metadata={
        "help": "fixed photo-based validation pairs with thin see-through structures in every pair (held-out "
                "photographs, dsm_data/photo/thin.py), logged as thin_epe / thin_bad2; 0 disables them. They "
                "do not choose best.pt."})
    val_pairs: int = field(default=8, metadata={
        "help": "fixed procedural validation pairs (seeds 1_000_000 + i); 0 disables validation."})
    val_height: int = field(default=0, metadata={
        "help": "procedural validation pair height (multiple of 32; 0: the crop height). bench/ablation.py scores "
                "384x768 pairs, and on the trilinear runs validation at the crop size moved the other way."})
    val_width: int = field(default=0, metadata={
        "help": "procedural validation pair width (multiple of 32; 0: the crop width)."})
    val_every: int = field(default=250, metadata={"help": "validate every this many steps (and at the end)."})
    log_every: int = field(default=20, metadata={
        "help": "write a CSV row, redraw the plot, log a line every this many steps."})
    checkpoint_every: int = field(default=250, metadata={
        "help": "write step_N.pt (and last.pt) every this many steps."})
    keep_checkpoints: int = field(default=3, metadata={
        "help": "how many step_N.pt files to keep (last.pt is always kept)."})
    budget_minutes: float | None = field(default=None, metadata={
        "help": "the run's training-time budget, summed over resumes (time inside optimiser steps, so start-up and "
                "validation do not count). The run ends when it is spent, and the lr boundaries fall at their "
                "fractions of it: a fixed-CPU-time recipe that still decays the rate when the machine is slower "
                "than planned. Without it, the run is steps long."})
    max_minutes: float | None = field(default=None, metadata={
        "help": "stop cleanly, with a checkpoint, before this process has run this long (wall clock); a later "
                "--resume continues the run."})
    num_threads: int = field(default=2, metadata={"help": "torch intra-op threads."})
    num_workers: int = field(default=1, metadata={
        "help": "DataLoader worker processes (0 loads in the training process)."})
    out_dir: str = field(default="runs/train", metadata={"path": {"file_okay": False},
        "help": "run folder: checkpoints, log.csv, curves.png, config.json."})
    progress: bool = field(default=True, metadata={"help": "progress line on stderr when it is a terminal."})

    def __post_init__(self) -> None:
        if self.device not in ("cpu", "cuda"):
            raise TrainConfigError(f"device must be cpu or cuda, got {self.device!r}")
        if self.bf16 is None:  # resolved once, so the checkpoint and segments.jsonl say what ran
            object.__setattr__(self, "bf16", self.device == "cuda" or has_native_bf16())
        for name in ("batch_size", "accum_steps", "steps", "log_every", "val_every", "checkpoint_every",
                     "num_threads", "procedural_length"):
            if getattr(self, name) < 1:
                raise TrainConfigError(f"{name} must be >= 1, got {getattr(self, name)}")
        if self.data_kind not in ("auto", *DATA_KINDS):
            raise TrainConfigError(f"data_kind must be one of auto, {', '.join(DATA_KINDS)}; got {self.data_kind!r}")
        if not 0.0 <= self.ema_decay < 1.0:
            raise TrainConfigError(f"ema_decay must lie in [0, 1), got {self.ema_decay}")
        for name in ("photo_fraction", "photo_enlarge_prob", "photo_thin_prob"):
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise TrainConfigError(f"{name} must lie in [0, 1], got {getattr(self, name)}")
        if self.photo_supersample < 1 or self.photo_noise_max < 0:
            raise TrainConfigError(f"photo_supersample must be >= 1 and photo_noise_max >= 0, got "
                                   f"{self.photo_supersample} and {self.photo_noise_max}")
        for name in ("head_fit_steps", "val_pairs", "photo_val_pairs", "photo_thin_val_pairs"):
            if getattr(self, name) < 0:
                raise TrainConfigError(f"{name} must be >= 0, got {getattr(self, name)}")
        if self.head_fit_steps and self.device != "cpu":
            raise TrainConfigError("head_fit_steps runs on the CPU only: give device cpu, or fit the head first")
        if self.head_fit_steps and not self.finetune_from:
            raise TrainConfigError("head_fit_steps needs finetune_from (the network the head is fitted to)")
        if self.epochs is not None and self.epochs < 1:
            raise TrainConfigError(f"epochs must be >= 1, got {self.epochs}")
        if any(not 0.0 < b < 1.0 for b in self.lr_boundaries):
            raise TrainConfigError(f"lr_boundaries are fractions of the run in (0, 1), got {self.lr_boundaries}")
        for name in ("max_minutes", "budget_minutes"):
            if getattr(self, name) is not None and getattr(self, name) <= 0:
                raise TrainConfigError(f"{name} must be > 0, got {getattr(self, name)}")
        if self.loss_rank_hold_windows and (not self.loss_rank or min(self.loss_rank_hold_windows) < 0):
            raise TrainConfigError("loss_rank_hold_windows are soft-argmin windows >= 0 and need loss_rank > 0, got "
                                   f"{self.loss_rank_hold_windows} with loss_rank {self.loss_rank}")
        if any(w < 3 or w % 2 == 0 for w in self.select_windows):
            raise TrainConfigError(f"select_windows must be odd sizes >= 3, got {self.select_windows}")
        if self.budget_minutes and self.lr_boundary_epochs:
            raise TrainConfigError("lr_boundary_epochs cannot be combined with budget_minutes")
        if self.crop_height <= 0 or self.crop_width <= 0 or self.crop_height % STRIDE or self.crop_width % STRIDE:
            raise TrainConfigError(f"crop {self.crop_height}x{self.crop_width} must be positive multiples "
                                   f"of {STRIDE}")

        for name in ("procedural_length", "photo_length"):
            end = self.seed_offset + getattr(self, name)
            if self.seed_offset < 0 or end > VAL_SEED_OFFSET:
                raise TrainConfigError(f"training seeds seed_offset..seed_offset + {name} - 1 = {self.seed_offset}.."
                                       f"{end - 1} must lie below {VAL_SEED_OFFSET} (the validation seeds); "
                                       f"lower seed_offset or {name}")
        if self.warmup_steps < 0:
            raise TrainConfigError(f"warmup_steps must be >= 0, got {self.warmup_steps}")
        if any(v < 0 or v % STRIDE for v in (self.val_height, self.val_width)):
            raise TrainConfigError(f"validation size {self.val_height}x{self.val_width} must be multiples of "
                                   f"{STRIDE} (0: the crop size)")

    @property
    def crop_hw(self) -> tuple[int, int]:
        return self.crop_height, self.crop_width

    @property
    def val_hw(self) -> tuple[int, int]:
        """The procedural validation pairs' size: ``val_height`` x ``val_width``, the crop's where 0."""
        return self.val_height or self.crop_height, self.val_width or self.crop_width

    @property
    def samples_per_step(self) -> int:
        return self.batch_size * self.accum_steps

    def steps_per_epoch(self, dataset_len: int) -> int:
        """Optimiser steps in one pass over ``dataset_len`` pairs (the last partial step is dropped)."""
        return max(1, dataset_len // self.samples_per_step)

    def total_steps(self, dataset_len: int) -> int:
        return self.epochs * self.steps_per_epoch(dataset_len) if self.epochs else self.steps

    @property
    def budget_s(self) -> float:
        return self.budget_minutes * 60.0 if self.budget_minutes else math.inf

    def lr_milestones(self, dataset_len: int) -> list[int]:
        """Steps at which the learning rate is multiplied by ``lr_decay`` (authors: int(total * f))."""
        if self.lr_boundary_epochs:
            return [e * self.steps_per_epoch(dataset_len) for e in self.lr_boundary_epochs]
        # The authors place the boundaries on the nominal length ceil(N / batch) * epochs, although their
        # loader drops the last partial batch and runs fewer steps (OFFICIAL_ARCH §8); kept for parity.
        nominal = self.epochs * -(-dataset_len // self.samples_per_step) if self.epochs else self.steps
        return [int(nominal * f) for f in self.lr_boundaries]

    def lr_at(self, step: int, dataset_len: int, train_s: float = 0.0) -> float:
        """Piecewise-constant rate ``lr * lr_decay ** k``; k counts the boundaries passed, in steps or, with
        ``budget_minutes``, in training seconds ``train_s``, whichever comes first. Over the first
        ``warmup_steps`` steps (0-based ``step``) it is scaled by ``(step + 1) / warmup_steps``."""
        steps = self.lr_milestones(dataset_len)
        seconds = [f * self.budget_s for f in self.lr_boundaries] if self.budget_minutes else []
        passed = sum(step >= m for m in steps) if not seconds else \
            sum(step >= m or train_s >= t for m, t in zip(steps, seconds))
        warm = min(1.0, (step + 1) / self.warmup_steps) if self.warmup_steps else 1.0
        return self.lr * self.lr_decay ** passed * warm

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "TrainConfig":
        """Inverse of ``to_dict``, tolerant of JSON lists for tuples; unknown keys are an error."""
        kw = dict(d)
        for f in fields(cls):
            if isinstance(kw.get(f.name), list):
                kw[f.name] = tuple(kw[f.name])
        return cls(**kw)
