"""The DSM stereo engine: three onnxruntime graphs, padding and tiling, in numpy (no torch).

Implements inference for "Learning Stereo Matchability in Disparity Regression Networks" (Zhang et al.,
ICPR 2020) from the exported graph trio described in :mod:`dsm_infer.contract`:
initial (features, cost volume, 3D regularisation) -> matchability (soft-argmin, M = sum P log P,
uncertainty) -> refine (matchability-aware CSPN). The engine keeps only its sessions and config; every
result is returned as a :class:`~dsm_infer.types.StereoResult`.
"""

from __future__ import annotations

import dataclasses
import logging
import time
from collections import OrderedDict
from typing import Callable

import numpy as np

from . import contract as C
from .config import EngineConfig, parse_scale
from .errors import ContractError, ImageError, InferenceError, InputMismatchError, MemoryBudgetError
from .runtime.memory import (FIT_MARGIN, IMAGE_BYTES_PER_PX, MB, MemoryProfile, free_bytes, measure, peak_since_reset,
                     release_free_memory, rss_bytes, strip_rows, window_budget_px)
from .classical.feeds import window_maps
from .classical.occlusion import check_fill_occlusions
from .io.imageio import to_bgr8
from .runtime.padding import Padder
from .runtime.scaling import (DISPARITY_PERCENTILE, MIN_SCALE, choose_scale, coarse_scale, resize_views,
                              restore_blocks, restore_map, saturated, score_disparity, too_close)
from .runtime.openvino import int8_graphs
from .runtime.providers import CPU_FP32, Backend, resolve_backend, say_once
from .runtime.session import ModelInfo, load_model, load_static, ort_errors
from .runtime.tiling import Blender, Tile, choose_tile_shape, plan_tiles, smallest_tile
from .types import StereoResult

logger = logging.getLogger(__name__)

#: Smallest accepted image side (one stride: the feature net's coarsest level must have one cell).
MIN_SIDE = C.STRIDE

_MAPS = ("disparity", "initial", "matchability", "uncertainty")


@dataclasses.dataclass
class _RangeRead:
    """What ``auto``'s coarse pass read: the disparities (input px, at the pass's resolution or coarser), its
    seconds, and the score volume of its one window (or the whole result, where it needed the full pass)."""

    disparity: np.ndarray
    seconds: float
    score: np.ndarray | None = None
    result: StereoResult | None = None


#: Key of the initial graph ``auto``'s coarse pass runs on the int8 backend: the fp32 one, whose compile from
#: OpenVINO's cache took 0.26 s at Motorcycle's coarse shape (256x384) against 0.68-0.71 s for the int8 one (fresh
#: processes, AMD EPYC); the pass only reads the scene's range. Kept apart from the shape's int8 initial graph.
COARSE_INITIAL = "initial (coarse, fp32)"
#: Tile area where peak memory cannot be measured (not Linux) and ``tile_pixels`` is 0.
FALLBACK_TILE_PIXELS = 1_048_576
#: OpenVINO sessions compiled for fixed window shapes kept at once (least recently used dropped first;
#: fewer where their working memory would not fit ``max_memory``: each keeps about its window's
#: ``MemoryProfile.window_bytes``). Static shapes because OpenVINO runs the dynamic-shape graphs several
#: times slower (refine at 384x1248: 1.9 s dynamic, 0.39 s static, bf16; onnxruntime's CPU provider 0.9 s,
#: on the loaded 2-core machine). With 3 kept, a folder cycling through 4 sizes recompiled at every pair.
MAX_SHAPE_SESSIONS = 8
#: The strip mode is used only where its windows are at least this much larger than the plain mode's (it pays
#: for handing memory back with page faults on the next allocations).
STRIP_MIN_GAIN = 1.1


def check_pair(left: np.ndarray, right: np.ndarray) -> tuple[int, int]:
    """Validate a stereo pair before inference.

    Args:
        left: (H, W, 3) uint8 BGR left image.
        right: (H, W, 3) uint8 BGR right image.

    Returns:
        (H, W).

    Raises:
        ImageError: an image is not (H, W, 3) uint8, or smaller than 32 px in a dimension.
        InputMismatchError: the two images differ in size.
    """
    for name, img in (("left", left), ("right", right)):
        if not isinstance(img, np.ndarray) or img.ndim != 3 or img.shape[2] != 3 or img.dtype != np.uint8:
            desc = f"{img.dtype} {img.shape}" if isinstance(img, np.ndarray) else type(img).__name__
            raise ImageError(f"{name} image must be (H, W, 3) uint8 BGR, got {desc}")
    if left.shape != right.shape:
        raise InputMismatchError(f"left image is {left.shape[1]}x{left.shape[0]} but right image is "
                                 f"{right.shape[1]}x{right.shape[0]} (width x height); a rectified pair "
                                 "has one size")
    h, w = left.shape[:2]
    if h < MIN_SIDE or w < MIN_SIDE:
        raise ImageError(f"images are {w}x{h}; the model needs at least {MIN_SIDE} px in each dimension")
    return h, w


def _nchw(img: np.ndarray) -> np.ndarray:
    """(H, W, 3) uint8 -> (1, 3, H, W) float32 0..255."""
    return np.ascontiguousarray(img.transpose(2, 0, 1)[None], dtype=np.float32)


def _hand_back(*sessions) -> None:
    """Hand back the working buffers the sessions keep (OpenVINO keeps each compiled graph's until told;
    onnxruntime's have none), then the heap's free pages."""
    for session in sessions:
        getattr(session, "release", lambda: None)()
    release_free_memory()


class StereoEngine:
    """Disparity, matchability and uncertainty for rectified stereo pairs.

    Args:
        config: engine settings; None uses ``EngineConfig()`` (the packaged model).

    The backend (``EngineConfig.provider`` / ``precision``, :mod:`dsm_infer.runtime.providers`) is chosen once and
    logged once; if OpenVINO cannot load a graph, or fails or returns non-finite values while running one,
    the engine says so in one warning line and continues on onnxruntime's CPU provider.

    Raises:
        ModelNotFoundError: the model folder or one of its graphs is missing.
        ContractError: a graph is corrupt or does not match the contract.
    """

    def __init__(self, config: EngineConfig | None = None) -> None:
        self.config = config or EngineConfig()
        self._enlarged = False  # a pass over an enlarged pair runs now (predict_at_scale; kept across a fallback)
        backend = resolve_backend(self.config.provider, self.config.precision,
                                  int8_graphs=bool(int8_graphs(self.config.resolved_model_dir)))
        try:
            self._load(backend)
        except ContractError as exc:
            if backend == CPU_FP32:
                raise
            self._load(CPU_FP32)  # a graph that is bad for onnxruntime too raises here
            self._warn_fallback(backend, f"it cannot load the model: {exc}")
        check_fill_occlusions(self.config.fill_occlusions and self.config.refine, self._info.inputs(C.REFINE))
        say_once(logging.INFO, f"backend: {self._backend.label} (provider {self.config.provider}, precision "
                               f"{self.config.precision})")

    def _load(self, backend: Backend) -> None:
        """(Re)create the sessions on ``backend``; the memory profile then belongs to it.

        OpenVINO runs sessions compiled for one window shape each, created on first use of a shape
        (:meth:`_graphs`); the graphs are checked against the contract through OpenVINO's reading of them, and
        onnxruntime's sessions are made only where it runs the graphs (a fallback reloads onto it). A graph that
        OpenVINO reads but cannot compile falls back at its first compile, in :meth:`_run` (a compile only to find
        out at load cost a one-pair command 0.22-0.25 s of its 0.6 s engine start, measured on the AMD EPYC).
        """
        self._sessions, self._by_shape = {}, OrderedDict()  # release the old sessions first
        self._released: set[tuple[int, int]] = set()  # kept shapes whose working buffers were handed back
        self._sessions, self._info = load_model(
            self.config.resolved_model_dir, providers=self.config.providers,
            intra_op_threads=self.config.threads, need_refine=self.config.refine,
            cpu_mem_arena=self.config.cpu_mem_arena, backend=backend)
        self._backend = backend
        self._coarse_fp32 = backend == Backend("openvino", "int8")  # see COARSE_INITIAL
        self._baseline_rss: int | None = None  # read at first use (:attr:`_baseline`)
        self._memory: MemoryProfile | None = self._info.memory.get(backend.label)

    @property
    def _baseline(self) -> int:
        """The process's resident memory before this engine's first run (bytes), which the budget is measured on
        top of. Read at first use, not at construction: in ``engine = StereoEngine(...)`` the engine being replaced
        is still alive while the new one is built, and its compiled graphs would count against the new budget
        (measured: an enlarged Motorcycle run's engine made the next, scale-1 engine leave OpenVINO)."""
        if self._baseline_rss is None:
            self._baseline_rss = rss_bytes() or 0
        return self._baseline_rss

    def _warn_fallback(self, failed: Backend, why: str) -> None:
        say_once(logging.WARNING, f"OpenVINO ({failed.label}) is not used: {why}; running on onnxruntime's CPU "
                                  "provider (fp32)")

    @property
    def backend(self) -> Backend:
        """What runs the graphs (after any fallback); ``backend.label`` is e.g. ``openvino-bf16``."""
        return self._backend

    def measure_memory(self, repeats: int = 1) -> MemoryProfile | None:
        """Measure this model's memory on this backend (``memory.MEASURE_SHAPES``, each run ``repeats`` times; see
        :mod:`dsm_infer.runtime.memory`)."""
        rng = np.random.default_rng(0)
        profile = measure(lambda h, w, trim: self.window_peaks(h, w, trim, rng), self._baseline, repeats=repeats)
        logger.debug("%s on %s: %s", self.variant, self._backend.label, profile)
        return profile

    def window_peaks(self, h: int, w: int, trim: bool = False,
                     rng: np.random.Generator | None = None) -> dict[str, int] | None:
        """Run the three graphs once on a random (h, w) window, as the first run at its shape, and return the
        process's resident memory per phase (bytes: ``initial``, ``held``, ``matchability``, ``refine``); None
        where peak memory cannot be read. ``trim``: as the strip mode runs (freed heap handed back between graphs)."""
        # One shape's sessions at a time, so each peak is that shape's alone; the freed heap handed back, or
        # OpenVINO's last shape stays resident and inflates the next one's peak (dsm-light on openvino-fp32
        # measured 16.8 kB per padded pixel so, against 2.0 kB for its initial graph alone).
        self._by_shape.clear()
        self._released.clear()
        release_free_memory()
        img = (rng or np.random.default_rng(0)).integers(0, 256, (h, w, 3), dtype=np.uint8)
        phases: dict[str, int] = {}
        self._run(img, img, {}, trim=trim, probe=phases)
        self._by_shape.clear()
        self._released.clear()
        release_free_memory()
        return phases if None not in phases.values() else None

    def memory_profile(self) -> MemoryProfile | None:
        """The model's memory on the current backend: from the graphs' metadata, else measured once now."""
        if self._memory is None:
            self._memory = self.measure_memory()
        return self._memory

    @property
    def info(self) -> ModelInfo:
        """Metadata of the loaded model."""
        return self._info

    @property
    def max_disparity(self) -> int:
        """Largest disparity the model can output, in px (from the graphs' metadata)."""
        return self._info.max_disparity

    @property
    def variant(self) -> str:
        """Model variant name (from the graphs' metadata)."""
        return self._info.variant

    def tile_budget_px(self, hw: tuple[int, int]) -> int:
        """Largest window area for an (H, W) image: what fits ``max_memory``, capped by ``tile_pixels``."""
        fits = self._memory_budget_px(hw)
        if fits is None:  # peak memory unreadable here (not Linux)
            return self.config.tile_pixels or FALLBACK_TILE_PIXELS
        return min(self.config.tile_pixels, fits) if self.config.tile_pixels else fits

    def _memory_budget_px(self, hw: tuple[int, int]) -> int | None:
        """Largest window area that fits ``max_memory``; None where peak memory cannot be measured."""
        profile = self.memory_profile()
        if profile is None:
            return None
        padded = Padder(hw).padded_hw
        return window_budget_px(profile, self.config.max_memory, self._baseline, padded[0] * padded[1],
                                strips=self._strip_mode(hw))

    def _strips_allowed(self) -> bool:
        """Whether the matchability graph may run in strips: a memory profile with phases, and a graph whose
        recorded vertical reach is within ``contract.MATCH_HALO`` (on OpenVINO each strip shape compiles once,
        :class:`~dsm_infer.runtime.openvino.OpenVINOGraph`)."""
        reach = self._info.matchability_reach
        return (self._memory is not None and bool(self._memory.phases)
                and reach is not None and reach <= C.MATCH_HALO)

    def _strip_mode(self, hw: tuple[int, int]) -> bool:
        """Whether an (H, W) image runs in the strip mode: where allowed, where the memory budget, not
        ``tile_pixels``, would split it into windows in the plain mode, and where the strip mode's windows are
        at least ``STRIP_MIN_GAIN`` times larger. The strip mode hands freed memory back between graphs and runs
        the matchability graph in strips; an image that fits one plain window keeps the plain mode's speed, and
        so does a model whose matchability graph is not what bounds its windows (the shipped dsm-fast)."""
        profile = self.memory_profile()
        if profile is None or not self._strips_allowed():
            return False
        padded = Padder(hw).padded_hw
        area = padded[0] * padded[1]
        plain = window_budget_px(profile, self.config.max_memory, self._baseline, area)
        if plain >= min(area, self.config.tile_pixels or area):
            return False
        stripped = window_budget_px(profile, self.config.max_memory, self._baseline, area, strips=True)
        return stripped >= STRIP_MIN_GAIN * plain

    def _strip_rows(self, window_hw: tuple[int, int], padded_hw: tuple[int, int]) -> int | None:
        """Rows each matchability strip keeps on windows of ``window_hw`` (None: the whole window at once)."""
        if not self._strips_allowed():
            return None
        free = free_bytes(self.config.max_memory, self._baseline, padded_hw[0] * padded_hw[1])
        return strip_rows(self._memory, free, window_hw, C.MATCH_HALO, C.STRIDE)

    def tile_plan(self, hw: tuple[int, int]) -> list[Tile]:
        """The tiles :meth:`predict` uses for an (H, W) image (one tile when it fits the tile budget).

        Raises:
            MemoryBudgetError: not even the smallest tile fits ``max_memory``.
        """
        padded = Padder(hw).padded_hw
        cfg = self.config
        context_left = self.max_disparity + cfg.tile_margin
        budget = self.tile_budget_px(hw)
        smallest = smallest_tile(padded, context_left=context_left, margin=cfg.tile_margin, ramp=cfg.tile_ramp)
        fits = self._memory_budget_px(hw)
        if (budget < smallest[0] * smallest[1] and cfg.tile_pixels == budget
                and (fits is None or fits >= smallest[0] * smallest[1])):
            # --tile-pixels, not the memory budget, is what is too small: the tile context wins.
            say_once(logging.WARNING, f"--tile-pixels {cfg.tile_pixels} is below the smallest tile that holds "
                                      f"the tile context ({smallest[1]}x{smallest[0]}); using that")
            budget = smallest[0] * smallest[1]
        if budget < smallest[0] * smallest[1]:
            profile = self.memory_profile()
            need = (self._baseline + IMAGE_BYTES_PER_PX * padded[0] * padded[1]
                    + FIT_MARGIN * profile.window_bytes(smallest[0] * smallest[1], strips=self._strip_mode(hw))) / MB \
                if profile else float("nan")
            if self._backend.provider == "openvino":
                # OpenVINO keeps more working memory than onnxruntime for the 3D-heavy variants (dsm-light on
                # openvino-fp32: 16.8 kB per padded pixel against 5.0 kB): where not even its smallest tile fits,
                # the image runs on onnxruntime's CPU provider rather than failing.
                failed = self._backend
                self._load(CPU_FP32)
                self._warn_fallback(failed, f"a {hw[1]}x{hw[0]} image needs about {need:,.0f} MB with its smallest "
                                            f"tile there, more than the memory budget of {cfg.max_memory:,} MB")
                return self.tile_plan(hw)
            raise MemoryBudgetError(
                f"a {hw[1]}x{hw[0]} image needs about {need:,.0f} MB with its smallest tile "
                f"({smallest[1]}x{smallest[0]}, {self.variant} on {self._backend.label}), more than the "
                f"memory budget of {cfg.max_memory:,} MB: raise --max-memory")
        shape = choose_tile_shape(padded, budget, context_left=context_left, margin=cfg.tile_margin,
                                  ramp=cfg.tile_ramp)
        return plan_tiles(padded, shape, context_left=context_left, margin=cfg.tile_margin, ramp=cfg.tile_ramp)

    def strip_plan(self, hw: tuple[int, int]) -> int | None:
        """Rows each matchability strip keeps for an (H, W) image; None: the plain mode (one matchability run
        per window, no memory handed back between graphs)."""
        if not self._strip_mode(hw):
            return None
        return self._strip_rows(self.tile_plan(hw)[0].shape, Padder(hw).padded_hw)

    def _run(self, left: np.ndarray, right: np.ndarray, timings: dict[str, float], *,
             strip: int | None = None, trim: bool = False, probe: dict[str, int | None] | None = None,
             score: np.ndarray | None = None, score_only: bool = False, refine: bool = True,
             first: dict[str, np.ndarray] | None = None,
             classical: dict[str, np.ndarray] | None = None) -> dict[str, np.ndarray]:
        """Run the graphs on one window, turning onnxruntime failures into one-line InferenceErrors.

        On OpenVINO, a failure or a non-finite output switches the engine to onnxruntime's CPU provider
        (one warning line) and reruns the window there (its score too). ``strip``, ``trim``, ``probe``, ``score``,
        ``score_only``, ``refine``, ``first``, ``classical``: see :meth:`_run_graphs`.
        """
        try:
            maps = self._run_graphs(left, right, timings, strip=strip, trim=trim, probe=probe, score=score,
                                    score_only=score_only, refine=refine, first=first,
                                    classical=classical)
            if self._backend.provider == "cpu" or all(np.isfinite(m).all() for m in maps.values()):
                return maps
            why = f"it returned non-finite values on a {left.shape[1]}x{left.shape[0]} window"
        except ContractError as exc:  # OpenVINO could not compile a graph for this window shape
            if self._backend.provider == "cpu":
                raise
            why = f"it cannot load the model: {exc}"
        except ort_errors() as exc:
            msg = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
            if self._backend.provider != "cpu":
                why = f"it failed on a {left.shape[1]}x{left.shape[0]} window: {msg}"
            else:
                hint = "; lower --max-memory" if "alloc" in msg.lower() else ""
                raise InferenceError(f"inference failed on a {left.shape[1]}x{left.shape[0]} window: "
                                     f"{msg}{hint}") from exc
        failed = self._backend
        self._load(CPU_FP32)
        self._warn_fallback(failed, why)
        return self._run(left, right, timings, trim=trim, probe=probe, score_only=score_only, refine=refine,
                         first=first, classical=classical)

    def _graphs(self, hw: tuple[int, int], initial_only: bool = False,
                wanted: tuple[C.GraphSpec, ...] | None = None) -> dict:
        """The sessions that run an (h, w) window: onnxruntime's dynamic ones, or OpenVINO's for this shape (only the
        initial graph's with ``initial_only``: ``auto``'s coarse pass, on int8 the fp32 one, ``COARSE_INITIAL``; the
        others are compiled when a full run of the shape first needs them). ``wanted``: the graphs to compile now
        (default: as ``initial_only`` says)."""
        if self._backend.provider != "openvino":
            return self._sessions
        if initial_only and self._coarse_fp32:
            graphs = self._graphs(hw, wanted=())  # the shape kept (and its memory planned) as any other
            if COARSE_INITIAL not in graphs:
                graphs[COARSE_INITIAL] = load_static(
                    self.config.resolved_model_dir, hw, self.max_disparity, backend=Backend("openvino", "fp32"),
                    intra_op_threads=self.config.threads, graphs=(C.INITIAL,),
                    inputs=self._info.graph_inputs)[C.INITIAL.name]
            return {C.INITIAL.name: graphs[COARSE_INITIAL]}
        if wanted is None:
            wanted = (C.INITIAL,) if initial_only else (C.INITIAL, C.MATCH) + (
                (self._refine_spec,) if self.config.refine else ())
        if hw in self._by_shape:
            self._by_shape.move_to_end(hw)
            self._released.discard(hw)  # its next run allocates its buffers again
            graphs = self._by_shape[hw]
            missing = tuple(g for g in wanted if g.name not in graphs)
            if missing:
                graphs.update(load_static(self.config.resolved_model_dir, hw, self.max_disparity,
                                          backend=self._backend, intra_op_threads=self.config.threads,
                                          graphs=missing, inputs=self._info.graph_inputs))
            return graphs
        profile = self._memory
        # what the new window needs besides the shapes kept: its own run and its image's buffers
        free = (free_bytes(self.config.max_memory, self._baseline, hw[0] * hw[1]) - profile.window_bytes(hw[0] * hw[1])
                if profile else self.config.max_memory * MB - self._baseline)

        def held() -> float:
            return sum(profile.window_bytes(h * w) for h, w in self._by_shape if (h, w) not in self._released) \
                if profile else 0.0

        while len(self._by_shape) >= MAX_SHAPE_SESSIONS:
            self._released.discard(self._by_shape.popitem(last=False)[0])
        if held() > free:
            # Hand back the kept shapes' working buffers rather than their compiled models: a pair at two shapes
            # (auto's coarse pass, then the enlarged pass) recompiled both at every pair when the older shape was
            # dropped (Motorcycle, openvino-int8: 1.8 s of compiling a pair); reallocating costs a fraction of that.
            for shape, graphs in self._by_shape.items():
                for graph in graphs.values():
                    graph.release()
                self._released.add(shape)
        self._by_shape[hw] = load_static(self.config.resolved_model_dir, hw, self.max_disparity,
                                         backend=self._backend, intra_op_threads=self.config.threads,
                                         graphs=wanted, inputs=self._info.graph_inputs) if wanted else {}
        logger.debug("OpenVINO %s sessions for %dx%d windows", self._backend.label, hw[1], hw[0])
        return self._by_shape[hw]

    def _run_graphs(self, left: np.ndarray, right: np.ndarray, timings: dict[str, float], *,
                    strip: int | None = None, trim: bool = False, probe: dict[str, int | None] | None = None,
                    score: np.ndarray | None = None, score_only: bool = False, refine: bool = True,
                    first: dict[str, np.ndarray] | None = None,
                    classical: dict[str, np.ndarray] | None = None) -> dict[str, np.ndarray]:
        """Run the graphs on one window: (h, w, 3) uint8 pair -> (h, w) float32 maps.

        Args:
            strip: run the matchability graph on horizontal strips keeping this many rows each (with
                ``contract.MATCH_HALO`` rows of context either side); None: on the whole window.
            trim: hand freed heap memory back before each graph (:func:`.memory.release_free_memory`), as
                the strip mode does, so each graph's peak is its own need above the live tensors.
            probe: if given, receives the process's resident memory per phase (bytes): each graph's peak
                (``initial``, ``matchability``, ``refine``) and ``held`` before the matchability graph.
            score: the initial graph's output for this very window, computed before (``auto``'s coarse pass at
                the scale the pair then runs at): the initial graph is not run again.
            score_only: run the initial graph alone and return ``{"score": (1, L, h/4, w/4)}``.
            refine: False: stop before the refine graph (the first pass of a tiled pair whose refine graph reads
                SGBM, :meth:`_tiled_with_candidate`).
            first: this window's maps from such a first pass: run the refine graph alone on them.
            classical: SGBM's maps the refine graph reads (:func:`dsm_infer.classical.feeds.window_maps`: name ->
                (h, w)) for this window, cut from the whole pair's; None: computed on the window where the graph
                reads them.
        """
        lt, rt = _nchw(left), _nchw(right)
        sessions = self._graphs(left.shape[:2], initial_only=score_only)

        def call(phase: str, fn: Callable[[], list]) -> list:
            if trim:
                _hand_back(*sessions.values())
            if probe is None:
                return fn()
            if phase == "matchability":
                probe["held"] = rss_bytes()
            out: list = []
            probe[phase] = peak_since_reset(lambda: out.append(fn()))
            return out[0]

        if first is not None:
            disp, match, unc = (np.ascontiguousarray(first[k])[None, None]
                                for k in ("initial", "matchability", "uncertainty"))
            t2 = time.perf_counter()
        else:
            t0 = time.perf_counter()
            if score is None:
                (score,) = call("initial", lambda: sessions[C.INITIAL.name].run([C.SCORE],
                                                                                {C.LEFT: lt, C.RIGHT: rt}))
            t1 = time.perf_counter()
            if score_only:
                timings["initial"] = timings.get("initial", 0.0) + (t1 - t0)
                return {"score": score}
            disp, match, unc = call("matchability",
                                    lambda: self._matchability(sessions[C.MATCH.name], score, lt, strip))
            del score
            t2 = time.perf_counter()
            timings["initial"] = timings.get("initial", 0.0) + (t1 - t0)
            timings["matchability"] = timings.get("matchability", 0.0) + (t2 - t1)
        final, outs = disp, {}
        if self.config.refine and refine:
            feeds = {C.LEFT: lt, C.RIGHT: rt, C.DISPARITY: disp, C.MATCHABILITY: match}
            names = self._info.inputs(C.REFINE)
            if classical is None:
                classical = window_maps(names, left, right, disp[0, 0], self.config.threads,
                                        right_view=self.config.fill_occlusions)
            if classical:  # SGBM's maps (fusion stage, occlusion refill), their range from our disparity
                feeds |= {n: np.ascontiguousarray(v, dtype=np.float32)[None, None] for n, v in classical.items()}
                t_sgbm = time.perf_counter()
                timings["sgbm"] = timings.get("sgbm", 0.0) + (t_sgbm - t2)
                t2 = t_sgbm
            wanted = self._info.outputs(C.REFINE)
            outs = dict(zip(wanted, call("refine", lambda: sessions[self._refine_spec.name].run(
                list(wanted), {n: feeds[n] for n in names}))))
            timings["refine"] = timings.get("refine", 0.0) + (time.perf_counter() - t2)
            final = outs[C.REFINED]
        maps = {"disparity": final[0, 0], "initial": disp[0, 0], "matchability": match[0, 0],
                "uncertainty": unc[0, 0]}
        if C.CONFIDENCE in outs:
            maps["confidence"] = outs[C.CONFIDENCE][0, 0]
        return maps

    def _matchability(self, session, score: np.ndarray, lt: np.ndarray, strip: int | None) -> list[np.ndarray]:
        """The matchability graph's three (1, 1, h, w) outputs, from one run or from horizontal strips.

        Each strip keeps ``strip`` rows and reads ``contract.MATCH_HALO`` more above and below (fewer at the
        window's edges); all boundaries are multiples of the stride, so every strip sees the feature grid's
        phase, and a graph whose reach is within the halo gives what one run on the whole window gives.
        """
        names = [C.DISPARITY, C.MATCHABILITY, C.UNCERTAINTY]
        inputs = self._info.inputs(C.MATCH)
        h = lt.shape[2]
        if strip is None or strip >= h:
            return session.run(names, {n: {C.SCORE: score, C.LEFT: lt}[n] for n in inputs})
        outs = [np.empty((1, 1, h, lt.shape[3]), dtype=np.float32) for _ in names]
        fs = C.FEATURE_STRIDE
        rows = None
        for k0 in range(0, h, strip):
            k1 = min(k0 + strip, h)
            a, b = max(k0 - C.MATCH_HALO, 0), min(k1 + C.MATCH_HALO, h)
            if rows is not None and b - a != rows:
                # A new strip shape is a compiled graph of its own on OpenVINO, which keeps the last shape's
                # working buffers until told: without this, a window's first, middle and last strips held
                # theirs all at once (dsm-light at 1080x1920: 1.3 GB against one strip's 0.5 GB).
                _hand_back(session)
            rows = b - a
            feeds = {C.SCORE: np.ascontiguousarray(score[:, :, a // fs:b // fs]),
                     C.LEFT: np.ascontiguousarray(lt[:, :, a:b])}
            for out, part in zip(outs, session.run(names, {n: feeds[n] for n in inputs})):
                out[:, :, k0:k1] = part[:, :, k0 - a:k1 - a]
        return outs

    def predict(self, left: np.ndarray, right: np.ndarray, *,
                on_tile: Callable[[int, int], None] | None = None) -> StereoResult:
        """Disparity and matchability of one rectified pair.

        The pair runs at the configured input scale (``EngineConfig.scale``, see :mod:`dsm_infer.runtime.scaling`):
        with ``auto`` a coarse pass reads the scene's disparities first and the pair then runs at the
        finest scale that keeps them inside the model's range (enlarged up to 2x for small pairs).

        Args:
            left: (H, W, 3) uint8 BGR left image; also (H, W) or (H, W, 1) grayscale, (H, W, 4) BGRA,
                uint16 (value / 257) or float (0..1, or 0..255) arrays, converted as ``read_image`` does
                (:func:`dsm_infer.io.imageio.to_bgr8`). Three channels are taken as BGR (OpenCV's order:
                pass an RGB array as ``rgb[..., ::-1]``).
            right: the right image, same size and layout.
            on_tile: called as ``on_tile(done, total)`` after each tile (e.g. for a progress bar).

        Returns:
            The maps at (H, W), the scale used, and seconds per stage in ``timings``.

        Raises:
            ImageError: an image of the wrong layout or smaller than 32 px.
            InputMismatchError: the images differ in size.
            InferenceError: onnxruntime failed while running a graph (e.g. out of memory).
        """
        t_start = time.perf_counter()
        left, right = (to_bgr8(img, name) if isinstance(img, np.ndarray) else img
                       for img, name in ((left, "left image"), (right, "right image")))
        hw = check_pair(left, right)
        fixed = parse_scale(self.config.scale)
        if fixed is not None:
            result = self.predict_at_scale(left, right, fixed, on_tile=on_tile)
        else:
            s0 = coarse_scale(hw, self.config.auto_max_pixels, MIN_SIDE)
            coarse = self._scene_range(left, right, s0)
            # Disparities near the top of the coarse range may hide larger ones: go coarser until they fit.
            while too_close(coarse.disparity, s0, self.max_disparity) and min(hw) / (2 * s0) >= MIN_SIDE:
                s0 *= 2.0
                coarse = self._scene_range(left, right, s0)
            s = choose_scale(coarse.disparity, self.max_disparity, hw, self.config.auto_max_pixels,
                             self._info.auto_min_scale or MIN_SCALE)
            logger.debug("auto scale: coarse pass at %g, %gth percentile disparity %.1f px -> scale %g", s0,
                         DISPARITY_PERCENTILE, float(np.percentile(coarse.disparity, DISPARITY_PERCENTILE)), s)
            if s == s0 and coarse.result is not None:
                result = coarse.result
                if on_tile is not None:
                    on_tile(1, 1)
            else:
                # the coarse pass's score is the final pass's where both ran the same initial graph (not on int8)
                reuse = s == s0 and not self._coarse_fp32
                result = self.predict_at_scale(left, right, s, on_tile=on_tile,
                                               score=coarse.score if reuse else None)
                result.timings["coarse"] = coarse.seconds
        if self.config.lr_check:
            result = self._with_right_view(left, right, result)
        result.timings["total"] = time.perf_counter() - t_start
        if saturated(result.disparity / result.scale, self.max_disparity):
            logger.warning("%.1f %% of the pixels are at the top of the model's disparity range (%d px at "
                           "scale %g): their disparity is too small; run with a larger --scale",
                           100.0 * float((result.disparity / result.scale >= 0.95 * (self.max_disparity - 1))
                                         .mean()), self.max_disparity, result.scale)
        return result

    def _with_right_view(self, left: np.ndarray, right: np.ndarray, result: StereoResult) -> StereoResult:
        """``result`` with the right view's disparity: the mirrored pair (right view flipped as the left
        one, left flipped as the right) at the same scale, flipped back."""
        mirrored = self.predict_at_scale(np.ascontiguousarray(right[:, ::-1]),
                                         np.ascontiguousarray(left[:, ::-1]), result.scale)
        result.timings["lr_check"] = mirrored.timings["total"]
        return dataclasses.replace(result, right_disparity=np.ascontiguousarray(mirrored.disparity[:, ::-1]))

    def _scene_range(self, left: np.ndarray, right: np.ndarray, scale: float) -> _RangeRead:
        """``auto``'s coarse pass at ``scale``: the scene's disparities from the initial graph alone
        (:func:`~dsm_infer.runtime.scaling.score_disparity`), so the coarse shape compiles one graph, not three
        (OpenVINO); its score is kept for the full run should the pair run at this scale. A pair that needs
        several windows at this scale gets the full pass instead."""
        t0 = time.perf_counter()
        lv, rv = resize_views(left, right, scale)
        hw = lv.shape[:2]
        if len(self.tile_plan(hw)) > 1:
            full = self.predict_at_scale(left, right, scale)
            return _RangeRead(full.disparity, time.perf_counter() - t0, result=full)
        lp, rp = Padder(hw, multiple=C.STRIDE, mode="edge").pad(lv, rv)
        score = self._run(lp, rp, {}, score_only=True)["score"]
        fs = C.FEATURE_STRIDE
        disparity = score_disparity(score)[:-(-hw[0] // fs), :-(-hw[1] // fs)] * np.float32(scale)
        return _RangeRead(disparity, time.perf_counter() - t0, score=score)

    def predict_at_scale(self, left: np.ndarray, right: np.ndarray, scale: float, *,
                         on_tile: Callable[[int, int], None] | None = None,
                         score: np.ndarray | None = None) -> StereoResult:
        """:meth:`predict` at a fixed input scale ``scale`` (input px per network px; 1 = as given); ``score``: the
        initial graph's output on the padded pair at this scale, where known (one window only)."""
        hw = check_pair(left, right)
        if scale == 1.0:
            return self._predict(left, right, on_tile=on_tile, score=score)
        lv, rv = resize_views(left, right, scale)
        self._enlarged = scale < 1.0
        try:
            net = self._predict(lv, rv, on_tile=on_tile, score=score)
        finally:
            self._enlarged = False
        if net.confidence is not None:  # by blocks, not interpolated across depth edges (scaling.restore_blocks)
            disparity, confidence = restore_blocks(net.disparity, net.confidence, hw, scale)
        else:
            disparity = restore_map(net.disparity, hw, scale)
            confidence = None if net.confidence is None else restore_map(net.confidence, hw, 1.0)
        return StereoResult(disparity=disparity, initial=restore_map(net.initial, hw, scale),
                            matchability=restore_map(net.matchability, hw, 1.0),
                            uncertainty=restore_map(net.uncertainty, hw, scale),
                            refined=net.refined, timings=net.timings, scale=scale, confidence=confidence,
                            occlusions_filled=net.occlusions_filled)

    def _predict(self, left: np.ndarray, right: np.ndarray, *, on_tile: Callable[[int, int], None] | None = None,
                 score: np.ndarray | None = None) -> StereoResult:
        """The three graphs on the pair as given (padded to the stride, tiled when large); ``score``: see
        :meth:`predict_at_scale` (ignored where the pair runs in several tiles)."""
        t_start = time.perf_counter()
        hw = check_pair(left, right)
        padder = Padder(hw, multiple=C.STRIDE, mode="edge")
        lp, rp = padder.pad(left, right)
        timings: dict[str, float] = {}
        tiles = self.tile_plan(hw)
        trim = self._strip_mode(hw)  # the windows were sized for the strip mode: run it
        strip = self._strip_rows(tiles[0].shape, padder.padded_hw) if trim else None
        if strip is not None:
            logger.debug("matchability graph in strips of %d rows (+%d either side)", strip, C.MATCH_HALO)
        if len(tiles) == 1:
            maps = self._run(lp, rp, timings, strip=strip, trim=trim, score=score)
        elif self._reads_sgbm:
            maps = self._tiled_with_candidate(lp, rp, tiles, timings, strip=strip, trim=trim, on_tile=on_tile)
        else:
            logger.debug("%dx%d image in %d tiles of %dx%d", hw[1], hw[0], len(tiles), tiles[0].shape[1],
                         tiles[0].shape[0])
            blender = Blender(padder.padded_hw, self._maps)
            for i, tile in enumerate(tiles):
                win = tile.window
                blender.add(tile, self._run(np.ascontiguousarray(lp[win]), np.ascontiguousarray(rp[win]),
                                            timings, strip=strip, trim=trim))
                if on_tile is not None:
                    on_tile(i + 1, len(tiles))
            maps = blender.result()
        if len(tiles) == 1 and on_tile is not None:
            on_tile(1, 1)
        out = {k: np.ascontiguousarray(padder.unpad(v), dtype=np.float32) for k, v in maps.items()}
        timings["total"] = time.perf_counter() - t_start
        return StereoResult(disparity=out["disparity"], initial=out["initial"],
                            matchability=out["matchability"], uncertainty=out["uncertainty"],
                            refined=self.config.refine, timings=timings, confidence=out.get("confidence"),
                            occlusions_filled=self.config.fill_occlusions and self.fills_occlusions)

    @property
    def _refine_spec(self) -> C.GraphSpec:
        """The refine graph of the pass running now: ``contract.REFINE_ENLARGED`` on an enlarged pair where the model
        has it (without the re-match stage, stage 36), else ``contract.REFINE``."""
        if self._enlarged and C.REFINE_ENLARGED.name in self._info.graph_inputs:
            return C.REFINE_ENLARGED
        return C.REFINE

    @property
    def gives_confidence(self) -> bool:
        """Results carry a confidence (``StereoResult.confidence``): the model has a confidence stage and the refine
        graph runs."""
        return self.config.refine and C.CONFIDENCE in self._info.outputs(C.REFINE)

    @property
    def _maps(self) -> tuple[str, ...]:
        """The maps a window's run gives (and tiles blend)."""
        return _MAPS + (("confidence",) if self.gives_confidence else ())

    @property
    def fills_occlusions(self) -> bool:
        """The model's refine graph can refill occlusions (``EngineConfig.fill_occlusions`` turns it on)."""
        return self.config.refine and C.SGBM_RIGHT in self._info.inputs(C.REFINE)

    @property
    def _reads_sgbm(self) -> bool:
        """The refine graph runs and reads SGBM's maps (a model with the fusion stage)."""
        return self.config.refine and C.SGBM in self._info.inputs(C.REFINE)

    def _tiled_with_candidate(self, lp: np.ndarray, rp: np.ndarray, tiles: list[Tile], timings: dict[str, float], *,
                              strip: int | None, trim: bool,
                              on_tile: Callable[[int, int], None] | None) -> dict[str, np.ndarray]:
        """A padded pair in several tiles whose refine graph reads SGBM: SGBM is not local (its paths and the hole
        fill run along whole rows, its range follows the disparity), so the tiles' first pass (initial and
        matchability graphs) comes first, then SGBM once on the whole pair with its range from their blended
        disparity, then the refine graph per tile on its cut of SGBM's maps: the candidate a window sees is the
        whole pair's, as when it runs in one window."""
        firsts = []
        hint = Blender(lp.shape[:2], ("initial",))
        for tile in tiles:
            win = tile.window
            firsts.append(self._run(np.ascontiguousarray(lp[win]), np.ascontiguousarray(rp[win]), timings,
                                    strip=strip, trim=trim, refine=False))
            hint.add(tile, firsts[-1])
        t0 = time.perf_counter()
        classical = window_maps(self._info.inputs(C.REFINE), lp, rp, hint.result()["initial"], self.config.threads,
                                right_view=self.config.fill_occlusions)
        timings["sgbm"] = timings.get("sgbm", 0.0) + (time.perf_counter() - t0)
        blender = Blender(lp.shape[:2], self._maps)
        for i, (tile, first) in enumerate(zip(tiles, firsts)):
            win = tile.window
            blender.add(tile, self._run(np.ascontiguousarray(lp[win]), np.ascontiguousarray(rp[win]), timings,
                                        trim=trim, first=first, classical={n: v[win] for n, v in classical.items()}))
            if on_tile is not None:
                on_tile(i + 1, len(tiles))
        return blender.result()

    __call__ = predict
