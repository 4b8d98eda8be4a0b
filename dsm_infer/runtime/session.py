"""The three DSM graphs loaded and checked against the graph contract: onnxruntime sessions, or OpenVINO's.

``make_session`` follows rembg's session factory (provider order, ``OMP_NUM_THREADS`` only when the caller
left the thread count at its default); ``load_model`` follows insightface/timm in reading names, ranks and
static dims from the graph and refusing one that does not match :mod:`dsm_infer.contract`. On OpenVINO the
check reads the same facts from OpenVINO's own reading of the files (:func:`.openvino.describe`), so that path
neither imports onnxruntime nor builds its sessions (0.25 s and ~0.6 s of a one-pair command's start, measured
on the AMD EPYC); onnxruntime is imported where its sessions are first needed, a fallback included.
"""

from __future__ import annotations

import json
import logging
import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Mapping, Sequence

from .. import contract as C
from ..config import DEFAULT_MODEL_DIR
from ..errors import ContractError, ModelNotFoundError
from .graph_info import FLOAT32, GraphInfo, TensorInfo
from .memory import MemoryProfile
from .providers import CPU_FP32, Backend

if TYPE_CHECKING:
    import onnxruntime as ort

logger = logging.getLogger(__name__)

#: Providers tried in this order when the caller names none; only the available ones are used.
PREFERRED_PROVIDERS = ("TensorrtExecutionProvider", "CUDAExecutionProvider", "ROCMExecutionProvider",
                       "CoreMLExecutionProvider", "DmlExecutionProvider", "CPUExecutionProvider")

_ORT_TYPES = {"tensor(float)": FLOAT32}


def ort_errors() -> tuple[type[BaseException], ...]:
    """The exception classes onnxruntime raises on a bad model file or a failed run."""
    from onnxruntime.capi import onnxruntime_pybind11_state as state

    names = ("Fail", "InvalidProtobuf", "InvalidGraph", "NoSuchFile", "InvalidArgument", "NotImplemented",
             "RuntimeException", "ModelLoaded", "NoModel", "EngineError", "EPFail")
    return tuple(getattr(state, n) for n in names if hasattr(state, n)) + (RuntimeError, OSError)


def default_providers() -> list[str]:
    """Available providers, best first (see ``PREFERRED_PROVIDERS``)."""
    import onnxruntime as ort  # noqa: PLC0415 (imported where its sessions are needed)

    available = ort.get_available_providers()
    chosen = [p for p in PREFERRED_PROVIDERS if p in available]
    return chosen or list(available)


def make_session(path: str | os.PathLike, *, providers: Sequence[str] | None = None, intra_op_threads: int = 0,
                 opt_level: ort.GraphOptimizationLevel | None = None,
                 optimized_model_filepath: str | os.PathLike | None = None,
                 cpu_mem_arena: bool = False) -> ort.InferenceSession:
    """Create an onnxruntime session for one graph file.

    Args:
        path: the ``.onnx`` file.
        providers: execution providers in order of preference; None picks ``default_providers()``.
        intra_op_threads: 0 leaves the choice to onnxruntime, or to ``OMP_NUM_THREADS`` when that is set.
        opt_level: graph optimisation level (None: ``ORT_ENABLE_ALL``).
        optimized_model_filepath: if given, onnxruntime writes the optimised graph there (for debugging).
        cpu_mem_arena: use onnxruntime's CPU memory arena. Off by default: the arena keeps the largest
            tensors ever allocated and grows over repeated calls (dsm-light at 384x1248: peak RSS 2.7 GB
            after one pair, 4.8 GB after two with the arena; 1.7 GB stable without).

    Returns:
        The session.

    Raises:
        ContractError: onnxruntime cannot load the file (corrupt, truncated, not ONNX).
    """
    import onnxruntime as ort  # noqa: PLC0415

    opts = ort.SessionOptions()
    opts.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL if opt_level is None else opt_level
    opts.enable_cpu_mem_arena = cpu_mem_arena
    threads = intra_op_threads
    if threads == 0 and os.environ.get("OMP_NUM_THREADS", "").strip().isdigit():
        threads = int(os.environ["OMP_NUM_THREADS"])
    if threads > 0:
        opts.intra_op_num_threads = threads
    opts.inter_op_num_threads = 1
    if optimized_model_filepath is not None:
        opts.optimized_model_filepath = str(optimized_model_filepath)
    providers = list(providers) if providers is not None else default_providers()
    try:
        session = ort.InferenceSession(str(path), sess_options=opts, providers=providers)
    except ort_errors() as exc:
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise ContractError(f"cannot load graph {path}: {first}") from exc
    logger.debug("%s: providers %s, intra-op threads %s", path, session.get_providers(), threads or "default")
    return session


def _positive_float(text: str | None) -> float | None:
    """A positive finite number from a metadata string, None where it is missing or not one."""
    try:
        v = float(text) if text is not None else None
    except ValueError:
        return None
    return v if v is not None and 0 < v < float("inf") else None


@dataclass(frozen=True)
class ModelInfo:
    """What the metadata of a checked model folder says.

    Attributes:
        variant: the model variant name (e.g. ``dsm-light``).
        max_disparity: number of disparity bins D at full resolution.
        refine_iterations: CSPN steps in the refine graph (None if the metadata does not say).
        model_dir: the folder the graphs came from.
        memory: the export's measured memory per backend label (``cpu-fp32``, ...), one window's run as a
            :class:`~dsm_infer.runtime.memory.MemoryProfile`; empty when the graphs do not say (then the engine
            measures at load, see :mod:`dsm_infer.runtime.memory`).
        graph_inputs: the input names each loaded graph declares, optional ones included.
        graph_outputs: the output names each loaded graph declares, optional ones included.
        matchability_reach: the matchability graph's vertical reach in rows (``contract.META_MATCH_REACH``);
            None where the export did not record it (then the engine never splits that graph into strips).
        auto_min_scale: the finest scale ``--scale auto`` picks for this model (``contract.META_AUTO_MIN_SCALE``);
            None where the graphs do not say (then ``scaling.MIN_SCALE``).
    """

    variant: str
    max_disparity: int
    refine_iterations: int | None
    model_dir: Path
    memory: dict[str, MemoryProfile] = field(default_factory=dict)
    graph_inputs: dict[str, tuple[str, ...]] = field(default_factory=dict)
    graph_outputs: dict[str, tuple[str, ...]] = field(default_factory=dict)
    matchability_reach: int | None = None
    auto_min_scale: float | None = None

    def inputs(self, spec: C.GraphSpec) -> tuple[str, ...]:
        """The inputs graph ``spec`` declares: its required ones and whichever optional ones it has."""
        return self.graph_inputs.get(spec.name, spec.inputs)

    def outputs(self, spec: C.GraphSpec) -> tuple[str, ...]:
        """The outputs graph ``spec`` declares that the contract knows: its required ones and whichever optional
        ones it has, in the contract's order."""
        have = self.graph_outputs.get(spec.name, spec.outputs)
        return tuple(n for n in spec.outputs + spec.optional_outputs if n in have)


def _check_dim(graph: str, kind: str, name: str, axis: str, dim, expected: int | None, multiple: int | None):
    """Check one dimension of one tensor; symbolic (None/str) dims pass unless a fixed value is required."""
    if isinstance(dim, int):
        if expected is not None and dim != expected:
            raise ContractError(f"graph '{graph}' {kind} '{name}' has {axis} {dim}, engine expects {expected}")
        if multiple is not None and dim % multiple:
            raise ContractError(f"graph '{graph}' {kind} '{name}' has {axis} {dim}, "
                                f"engine expects a multiple of {multiple}")
    elif expected is not None and axis == "channels":
        raise ContractError(f"graph '{graph}' {kind} '{name}' has a dynamic channel count, "
                            f"engine expects {expected}")


def describe_session(session: ort.InferenceSession) -> GraphInfo:
    """The contract's facts of an onnxruntime session."""
    def tensors(args) -> tuple[TensorInfo, ...]:
        return tuple(TensorInfo(a.name, _ORT_TYPES.get(a.type, a.type), tuple(a.shape)) for a in args)

    return GraphInfo(tensors(session.get_inputs()), tensors(session.get_outputs()),
                     dict(session.get_modelmeta().custom_metadata_map))


def _check_tensors(graph: GraphInfo, spec: C.GraphSpec, max_disparity: int) -> None:
    """Check names, dtypes, ranks and static dims of one graph against ``spec``."""
    for kind, args, expected_names in (("input", graph.inputs, spec.inputs),
                                       ("output", graph.outputs, spec.outputs)):
        names = [a.name for a in args]
        missing = [n for n in expected_names if n not in names]
        allowed = expected_names + (spec.optional_inputs if kind == "input" else spec.optional_outputs)
        extra = [n for n in names if n not in allowed]
        if missing:
            raise ContractError(f"graph '{spec.name}' has no {kind} '{missing[0]}' (its {kind}s: "
                                f"{', '.join(names) or 'none'}; engine expects {', '.join(expected_names)})")
        if extra and kind == "input":
            raise ContractError(f"graph '{spec.name}' has an unexpected input '{extra[0]}'")
        for a in args:
            if a.name not in allowed:
                continue
            if a.type != FLOAT32:
                raise ContractError(f"graph '{spec.name}' {kind} '{a.name}' has type {a.type}, "
                                    f"engine expects {FLOAT32}")
            rank = C.RANKS[a.name]
            if len(a.shape) != rank:
                raise ContractError(f"graph '{spec.name}' {kind} '{a.name}' has rank {len(a.shape)}, "
                                    f"engine expects {rank}")
            channels = (max_disparity // C.FEATURE_STRIDE) if a.name == C.SCORE else C.CHANNELS[a.name]
            _check_dim(spec.name, kind, a.name, "channels", a.shape[1], channels, None)
            mult = C.STRIDE // C.SPATIAL_STRIDE[a.name]
            _check_dim(spec.name, kind, a.name, "height", a.shape[2], None, mult)
            _check_dim(spec.name, kind, a.name, "width", a.shape[3], None, mult)


def _metadata(graph: GraphInfo, spec: C.GraphSpec) -> dict[str, str]:
    """The graph's metadata_props, with the contract's required keys and fixed values checked."""
    meta = graph.meta
    for key in C.REQUIRED_META:
        if key not in meta:
            raise ContractError(f"graph '{spec.name}' has no metadata '{key}' (not exported by dsm export?)")
    checks = ((C.META_FORMAT_VERSION, str(C.FORMAT_VERSION)), (C.META_GRAPH, spec.name),
              (C.META_STRIDE, str(C.STRIDE)), (C.META_COLOR_ORDER, C.COLOR_ORDER))
    for key, want in checks:
        if meta[key].strip() != want:
            raise ContractError(f"graph '{spec.name}' metadata '{key}' is '{meta[key]}', engine expects '{want}'")
    try:
        d = int(meta[C.META_MAX_DISPARITY])
    except ValueError:
        d = -1
    if d <= 0 or d % C.FEATURE_STRIDE:
        raise ContractError(f"graph '{spec.name}' metadata '{C.META_MAX_DISPARITY}' is "
                            f"'{meta[C.META_MAX_DISPARITY]}', engine expects a positive multiple of "
                            f"{C.FEATURE_STRIDE}")
    return meta


def _memory_meta(meta: dict[str, str]) -> dict[str, MemoryProfile]:
    """The export's memory measurement (``contract.META_MEMORY``); empty when absent or unreadable."""
    text = meta.get(C.META_MEMORY)
    if not text:
        return {}
    try:
        return {str(k): MemoryProfile.from_dict(v) for k, v in json.loads(text).items()}
    except (ValueError, TypeError, KeyError, AttributeError):
        logger.debug("ignoring unreadable %s metadata: %r", C.META_MEMORY, text[:80])
        return {}


def static_input_shapes(spec: C.GraphSpec, hw: tuple[int, int], max_disparity: int,
                        inputs: Sequence[str] | None = None) -> dict[str, tuple[int, ...]]:
    """The input shapes of graph ``spec`` for one (h, w) window (batch 1), from the contract; ``inputs``:
    the names the graph declares (default: its required ones)."""
    h, w = hw
    shapes = {}
    for name in inputs if inputs is not None else spec.inputs:
        s = C.SPATIAL_STRIDE[name]
        channels = max_disparity // C.FEATURE_STRIDE if name == C.SCORE else C.CHANNELS[name]
        shapes[name] = (1, channels, h // s, w // s)
    return shapes


def load_static(model_dir: Path, hw: tuple[int, int], max_disparity: int, *, backend: Backend,
                intra_op_threads: int = 0, graphs: Sequence[C.GraphSpec] = C.GRAPHS,
                inputs: Mapping[str, tuple[str, ...]] | None = None) -> dict:
    """OpenVINO graphs compiled for one (h, w) window shape, keyed by graph name (each compiles further
    shapes on first use, e.g. the strip mode's strips); the graphs are expected to be checked already
    (:func:`load_model`); ``inputs``: ``ModelInfo.graph_inputs``.

    Raises:
        ContractError: a graph cannot be compiled for this shape.
    """
    from .openvino import OpenVINOGraph, locale_kept, open_graph  # noqa: PLC0415 (optional dependency)

    def compiled(spec: C.GraphSpec) -> tuple[str, OpenVINOGraph]:
        graph = open_graph(model_dir, spec, backend.precision, intra_op_threads)
        graph.prepare(static_input_shapes(spec, hw, max_disparity, (inputs or {}).get(spec.name)))
        return spec.name, graph

    if len(graphs) == 1:
        return dict([compiled(graphs[0])])
    # One thread per graph: a compile (or a load from OpenVINO's cache) builds its kernels mostly on one core, so
    # the three graphs of a new shape compile side by side (Motorcycle enlarged, from the cache, on 2 cores: 1.1-1.4
    # -> 0.8 s), with the process's locale put back after them (``locale_kept``).
    with locale_kept(), ThreadPoolExecutor(len(graphs), thread_name_prefix="dsm-compile") as pool:
        return dict(pool.map(compiled, graphs))


def _missing_message(model_dir: Path, missing: list[str]) -> str:
    hint = "export one with `dsm export --checkpoint CKPT -o DIR` and pass `--model DIR`"
    if model_dir.resolve() == DEFAULT_MODEL_DIR.resolve():
        return f"no default model is installed (nothing in {model_dir}); {hint}"
    if model_dir.is_file():
        names = ", ".join(g.filename for g in C.GRAPHS)
        parent = f": pass its folder, --model {model_dir.parent}" if model_dir.name in names.split(", ") else ""
        return f"{model_dir} is a file; --model takes the model folder (with {names}){parent}"
    if not model_dir.is_dir():
        return f"model folder {model_dir} does not exist; {hint}"
    return f"model folder {model_dir} lacks {', '.join(missing)}; {hint}"


def check_model_dir(model_dir: str | Path) -> Path:
    """The model folder, checked to hold the three graph files (without loading them).

    Raises:
        ModelNotFoundError: the folder or one of the three files is missing.
    """
    model_dir = Path(model_dir)
    missing = [g.filename for g in C.GRAPHS if not (model_dir / g.filename).is_file()]
    if missing:
        raise ModelNotFoundError(_missing_message(model_dir, missing))
    return model_dir


def declared_names(path: str | Path) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """The (input, output) names a graph file declares, optional ones included, read by onnxruntime without running it
    (for a caller that checks a model folder without loading an engine, as the Ray driver does).

    Raises:
        ContractError: onnxruntime cannot load the file.
    """
    session = make_session(path, providers=["CPUExecutionProvider"], intra_op_threads=1)
    return tuple(i.name for i in session.get_inputs()), tuple(o.name for o in session.get_outputs())


def load_model(model_dir: Path, *, providers: Sequence[str] | None = None, intra_op_threads: int = 0,
               need_refine: bool = True, cpu_mem_arena: bool = False, backend: Backend = CPU_FP32,
               ) -> tuple[dict[str, ort.InferenceSession], ModelInfo]:
    """Load and check the three graphs of a model folder.

    Args:
        model_dir: folder holding ``initial.onnx``, ``matchability.onnx`` and ``refine.onnx``.
        providers: passed to :func:`make_session`.
        intra_op_threads: passed to :func:`make_session`.
        need_refine: load ``refine.onnx`` too (it must exist either way, so a model folder is always whole).
        cpu_mem_arena: passed to :func:`make_session`.
        backend: what will run the graphs. On OpenVINO the graphs are checked through OpenVINO's reading of the
            same ``.onnx`` files and no onnxruntime session is made (OpenVINO's compiled graphs come from
            :func:`load_static`): the sessions returned are then none.

    Returns:
        Sessions keyed by graph name (none on OpenVINO), and the model's metadata.

    Raises:
        ModelNotFoundError: the folder or one of the three files is missing.
        ContractError: a graph is corrupt or does not match the contract, or the graphs disagree.
    """
    model_dir = check_model_dir(model_dir)
    sessions: dict[str, ort.InferenceSession] = {}
    graphs: dict[str, GraphInfo] = {}
    metas: dict[str, dict[str, str]] = {}
    optional = tuple(s for s in C.OPTIONAL_GRAPHS if (model_dir / s.filename).is_file())
    for spec in C.GRAPHS + optional:
        if spec in (C.REFINE, C.REFINE_ENLARGED) and not need_refine:
            continue
        if backend.provider == "openvino":
            from .openvino import describe  # noqa: PLC0415 (optional dependency)

            graphs[spec.name] = describe(model_dir / spec.filename)
        else:
            sessions[spec.name] = make_session(model_dir / spec.filename, providers=providers,
                                               intra_op_threads=intra_op_threads, cpu_mem_arena=cpu_mem_arena)
            graphs[spec.name] = describe_session(sessions[spec.name])
        metas[spec.name] = _metadata(graphs[spec.name], spec)
    first = metas[C.INITIAL.name]
    for name, meta in metas.items():
        for key in (C.META_VARIANT, C.META_MAX_DISPARITY):
            if meta[key] != first[key]:
                raise ContractError(f"graph '{name}' metadata '{key}' is '{meta[key]}' but graph 'initial' "
                                    f"says '{first[key]}': the three graphs come from different models")
    max_disparity = int(first[C.META_MAX_DISPARITY])
    for spec in C.GRAPHS + optional:
        if spec.name in graphs:
            _check_tensors(graphs[spec.name], spec, max_disparity)
    def names(g: GraphInfo) -> tuple:
        return tuple(t.name for t in g.inputs), tuple(t.name for t in g.outputs)

    if C.REFINE_ENLARGED.name in graphs and names(graphs[C.REFINE_ENLARGED.name]) != names(graphs[C.REFINE.name]):
        raise ContractError(f"graph '{C.REFINE_ENLARGED.name}' must take and give what '{C.REFINE.name}' does")
    iters = metas.get(C.REFINE.name, {}).get(C.META_REFINE_ITERATIONS)
    reach = metas[C.MATCH.name].get(C.META_MATCH_REACH, "").strip()
    info = ModelInfo(variant=first[C.META_VARIANT], max_disparity=max_disparity,
                     refine_iterations=int(iters) if iters and iters.strip().isdigit() else None,
                     model_dir=model_dir, memory=_memory_meta(first),
                     graph_inputs={name: tuple(t.name for t in g.inputs) for name, g in graphs.items()},
                     graph_outputs={name: tuple(t.name for t in g.outputs) for name, g in graphs.items()},
                     matchability_reach=int(reach) if reach.isdigit() else None,
                     auto_min_scale=_positive_float(first.get(C.META_AUTO_MIN_SCALE)))
    logger.debug("loaded %s (max disparity %d) from %s on %s", info.variant, info.max_disparity, model_dir,
                 backend.label)
    return sessions, info
