"""OpenVINO's own runtime (the ``openvino`` package) on the model folder's graphs, compiled per input shape.

OpenVINO reads the shipped ``.onnx`` files directly (``Core.read_model``), and where the export wrote them,
the int8 graphs beside them as OpenVINO IR (``initial.int8.xml`` + ``.bin``, :func:`int8_path`; written by
``dsm export --int8``, :mod:`export.int8`). It runs on Intel and AMD x86-64 and on ARM, where the earlier
onnxruntime plugin (``onnxruntime-ep-openvino``) listed Intel CPUs only.

Every graph is compiled for static input shapes: OpenVINO ran our graphs with dynamic height/width several
times slower (refine at 384x1248, bf16: 1.9 s dynamic, 0.39 s static). :class:`OpenVINOGraph` compiles one
model per distinct feed shape on first use and keeps it, so a window shape compiles once, and in the strip
mode each strip shape of the matchability graph compiles once too (a window has at most three: first,
middle, last strip). Compiled models keep their intermediate buffers between calls; :meth:`release` hands
them back (``CompiledModel.release_memory``), which the strip mode does between graphs.

Precision: ``fp32`` asks for f32 explicitly (OpenVINO's CPU plugin defaults to bf16 on AMX machines),
``bf16`` for bf16, and ``int8`` runs the quantized graphs, where a graph has one, with f32 for everything
that is not quantized. Threads: ``INFERENCE_NUM_THREADS`` where the caller gives a count, one stream
(latency), and compiled blobs cached in ``$DSM_CACHE_DIR`` (default ``~/.cache/dsm/openvino``; empty: off), kept
within ``$DSM_CACHE_MAX_MB`` (:mod:`.blob_cache`).
"""

from __future__ import annotations

import contextlib
import functools
import locale
import logging
import os
import time
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from .. import contract as C
from . import blob_cache
from .graph_info import FLOAT32, GraphInfo, TensorInfo

logger = logging.getLogger(__name__)

#: Suffix of a graph's int8 OpenVINO IR beside its ``.onnx`` (``initial.onnx`` -> ``initial.int8.xml``).
INT8_SUFFIX = ".int8.xml"
_HINT = {"fp32": "f32", "bf16": "bf16", "int8": "f32"}


@functools.lru_cache(maxsize=1)
def status() -> tuple[bool, str | None]:
    """Whether OpenVINO's runtime can run here: (True, None), or (False, why not)."""
    try:
        import openvino as ov  # noqa: PLC0415 (optional dependency)
    except ImportError:
        return False, "the openvino package is not installed (pip install openvino)"
    try:
        devices = ov.Core().available_devices
    except Exception as exc:  # noqa: BLE001 (a foreign library: any failure means "not available")
        return False, f"OpenVINO failed to start: {(str(exc).strip().splitlines() or [type(exc).__name__])[0]}"
    if "CPU" not in devices:
        return False, f"OpenVINO offers no CPU device here (devices: {', '.join(devices) or 'none'})"
    return True, None


@functools.lru_cache(maxsize=1)
def core():
    """The process's one ``openvino.Core`` (compiled models share its CPU plugin and its thread pool)."""
    import openvino as ov  # noqa: PLC0415

    c = ov.Core()
    cache = cache_dir()
    if cache is not None:
        c.set_property({"CACHE_DIR": str(cache)})
    return c


@contextlib.contextmanager
def locale_kept():
    """Put the process's locale back as it was when the block ends, for OpenVINO compiles run side by side.

    ``Core.compile_model`` sets the C locale and then puts back the locale it found (``setlocale(LC_ALL, "C")``
    and back, seen with a ``setlocale`` interposer, OpenVINO 2026.5). Two compiles in two threads can interleave
    so that the second saves the first's "C" and puts that back last: the process is left in the C locale, and
    Python's default file encoding becomes ASCII (one run in six of a two-graph compile on a test model). The
    threads' compiles are only safe with this around them (nothing else of ours runs while they do).
    """
    saved = locale.setlocale(locale.LC_ALL)
    try:
        yield
    finally:
        if locale.setlocale(locale.LC_ALL) != saved:
            locale.setlocale(locale.LC_ALL, saved)


@functools.lru_cache(maxsize=1)
def capabilities() -> frozenset[str]:
    """The CPU plugin's ``OPTIMIZATION_CAPABILITIES`` (e.g. FP32, INT8, BF16); empty without OpenVINO."""
    if not status()[0]:
        return frozenset()
    try:
        return frozenset(str(c) for c in core().get_property("CPU", "OPTIMIZATION_CAPABILITIES"))
    except Exception:  # noqa: BLE001
        return frozenset()


def version() -> str | None:
    """The installed OpenVINO version, or None."""
    try:
        import openvino as ov  # noqa: PLC0415
    except ImportError:
        return None
    return ov.__version__


def cache_dir() -> Path | None:
    """Where OpenVINO caches compiled graphs (``$DSM_CACHE_DIR``, else ``$XDG_CACHE_HOME/dsm/openvino``);
    None when the variable is set empty or the folder cannot be created."""
    env = os.environ.get("DSM_CACHE_DIR")
    if env is not None and not env.strip():
        return None
    root = Path(env) if env else Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "dsm" / "openvino"
    try:
        root.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None
    return root


def int8_path(model_dir: Path, spec: C.GraphSpec) -> Path:
    """Where graph ``spec``'s int8 IR lives in ``model_dir`` (its ``.bin`` beside it)."""
    return Path(model_dir) / (Path(spec.filename).stem + INT8_SUFFIX)


def int8_graphs(model_dir: Path) -> tuple[str, ...]:
    """Names of the graphs of ``model_dir`` that have an int8 IR (its ``.xml`` and ``.bin`` both present)."""
    out = []
    for spec in C.GRAPHS + C.OPTIONAL_GRAPHS:
        xml = int8_path(model_dir, spec)
        if xml.is_file() and xml.with_suffix(".bin").is_file():
            out.append(spec.name)
    return tuple(out)


def graph_file(model_dir: Path, spec: C.GraphSpec, precision: str) -> Path:
    """The file OpenVINO reads for ``spec`` at ``precision``: the int8 IR where asked for and present."""
    if precision == "int8" and spec.name in int8_graphs(model_dir):
        return int8_path(model_dir, spec)
    return Path(model_dir) / spec.filename


#: The backend precisions that read a model folder's int8 IR: int8, and bf16 for a refine graph with a confidence
#: (:func:`graph_precision`); their memory profiles are measured again once the int8 graphs are written.
INT8_READERS = ("int8", "bf16")


def graph_precision(model_dir: Path, spec: C.GraphSpec, precision: str) -> str:
    """The precision graph ``spec`` runs at on the backend ``precision``: the backend's own, except that on bf16 a
    refine graph with a confidence output runs its int8 IR where the folder has one (fp32 where not).

    Why: bf16 leaves the refined disparity as it is but worsens the confidence's ranking of its errors (bad-2
    sparsification AUC over the optimal, the default model on the Zen 5: Motorcycle 3.84x -> 4.74x at scale 1,
    held-out sharp photo pairs 2.19x -> 2.49x, default photo pairs 2.29x -> 2.40x; the bf16 initial and
    matchability graphs change nothing there), while the int8 refine graph ranks as fp32 does (3.81x, 2.20x,
    2.30x) and runs as fast as bf16 (0.144 against 0.143 s at 384x1248; docs/backends.md)."""
    if precision != "bf16" or spec not in (C.REFINE, C.REFINE_ENLARGED):
        return precision
    path = Path(model_dir) / spec.filename
    outputs = {name for port in _read(str(path), path.stat().st_mtime).outputs for name in port.get_names()}
    if C.CONFIDENCE not in outputs:
        return precision
    return "int8" if spec.name in int8_graphs(model_dir) else "fp32"


@functools.lru_cache(maxsize=16)
def _read(path: str, mtime: float):
    """The model read from ``path`` (cached per file version; callers reshape a clone)."""
    return core().read_model(path)


def describe(path: Path):
    """The contract's facts of a graph file as OpenVINO reads it (a :class:`.graph_info.GraphInfo`): its tensors
    and the ONNX file's metadata_props (OpenVINO keeps them in the model's ``framework`` runtime info).

    Raises:
        ContractError: OpenVINO cannot read the file (corrupt, truncated, not ONNX).
    """
    from ..errors import ContractError  # noqa: PLC0415

    try:
        model = _read(str(path), Path(path).stat().st_mtime)
    except _error_types() as exc:
        raise ContractError(f"cannot load graph {path}: {_reason(exc)}") from exc

    def tensors(ports) -> tuple:
        out = []
        for port in ports:
            kind = port.get_element_type().get_type_name()
            dims = port.get_partial_shape()
            shape = tuple(d.get_length() if d.is_static else None for d in dims) if dims.rank.is_static else ()
            out.append(TensorInfo(port.get_any_name(), FLOAT32 if kind == "f32" else kind, shape))
        return tuple(out)

    info = model.get_rt_info()
    framework = info["framework"] if "framework" in info else {}
    meta = {str(k): v.astype(str) for k, v in dict(framework).items()}
    return GraphInfo(tensors(model.inputs), tensors(model.outputs), meta)


def _error_types() -> tuple[type[BaseException], ...]:
    return (RuntimeError, OSError, ValueError, TypeError)


#: How OpenVINO's error lines that only say where begin (its messages put the reason after them).
_WHERE = ("Exception from ", "Check '", "FrontEnd API failed", "While validating", "Model wasn't fully converted",
          "-- ", "Summary")


def _reason(exc: BaseException) -> str:
    """The line of an OpenVINO error that says why (its first lines say where in OpenVINO's sources)."""
    lines = [ln.strip() for ln in str(exc).splitlines() if ln.strip()]
    return next((ln for ln in lines if not ln.startswith(_WHERE)), lines[0] if lines else type(exc).__name__)


def _outputs(compiled) -> dict:
    """Output name -> port; every name a port carries (OpenVINO may keep several per ONNX output)."""
    out = {}
    for port in compiled.outputs:
        for name in sorted(port.get_names()):
            out.setdefault(name, port)
    return out


class OpenVINOGraph:
    """One graph on OpenVINO, compiled for each distinct input shape it is fed (static shapes).

    Args:
        path: the ``.onnx`` or OpenVINO IR ``.xml`` file.
        precision: ``fp32``, ``bf16`` or ``int8`` (the file decides what is quantized; int8 runs the rest f32).
        threads: ``INFERENCE_NUM_THREADS``; 0 leaves OpenVINO's default (all cores), or ``OMP_NUM_THREADS``
            where that is set (as onnxruntime's sessions honour it).

    ``run(names, feeds)`` follows ``onnxruntime.InferenceSession.run``: a list of arrays in ``names`` order,
    each a copy the caller owns.

    Raises:
        ContractError: (from :meth:`run`) OpenVINO cannot read or compile the graph for these shapes.
    """

    def __init__(self, path: str | os.PathLike, precision: str = "fp32", threads: int = 0) -> None:
        self.path = Path(path)
        self.precision = precision
        if threads == 0 and os.environ.get("OMP_NUM_THREADS", "").strip().isdigit():
            threads = int(os.environ["OMP_NUM_THREADS"])
        self.threads = threads
        self._compiled: dict[tuple, tuple] = {}  # input shapes -> (compiled model, infer request)

    @property
    def shapes(self) -> list[tuple]:
        """The input shapes compiled so far."""
        return list(self._compiled)

    def config(self) -> dict[str, str]:
        """The CPU plugin properties this graph is compiled with."""
        cfg = {"INFERENCE_PRECISION_HINT": _HINT[self.precision], "PERFORMANCE_HINT": "LATENCY",
               "NUM_STREAMS": "1"}
        if self.threads > 0:
            cfg["INFERENCE_NUM_THREADS"] = str(self.threads)
        return cfg

    def _compile(self, shapes: Mapping[str, tuple[int, ...]]):
        from ..errors import ContractError  # noqa: PLC0415

        t0 = time.perf_counter()
        try:
            model = _read(str(self.path), self.path.stat().st_mtime).clone()
            model.reshape({name: list(dims) for name, dims in shapes.items()})
            compiled = core().compile_model(model, "CPU", self.config())
        except _error_types() as exc:
            raise ContractError(f"OpenVINO cannot compile {self.path.name} for "
                                f"{', '.join(f'{k} {v}' for k, v in shapes.items())}: {_reason(exc)}") from exc
        cache = str(core().get_property("CACHE_DIR"))  # the folder the core writes to (fixed at its creation)
        if cache:
            blob_cache.prune(Path(cache), blob_cache.max_bytes())
        logger.debug("OpenVINO compiled %s (%s) for %s in %.2f s", self.path.name, self.precision, dict(shapes),
                     time.perf_counter() - t0)
        return compiled, compiled.create_infer_request()

    def prepare(self, shapes: Mapping[str, tuple[int, ...]]) -> None:
        """Compile for these input shapes now (name -> dims), so a failure shows at load, not mid-run."""
        key = tuple(sorted((k, tuple(v)) for k, v in shapes.items()))
        if key not in self._compiled:
            self._compiled[key] = self._compile(dict(shapes))

    def run(self, names: Sequence[str] | None, feeds: Mapping[str, np.ndarray]) -> list[np.ndarray]:
        """Run on ``feeds`` (name -> float32 array); the outputs named ``names`` (None: all), copied."""
        key = tuple(sorted((k, tuple(v.shape)) for k, v in feeds.items()))
        if key not in self._compiled:
            self._compiled[key] = self._compile({k: tuple(v.shape) for k, v in feeds.items()})
        compiled, request = self._compiled[key]
        request.infer({k: np.ascontiguousarray(v, dtype=np.float32) for k, v in feeds.items()})
        by_name = _outputs(compiled)
        wanted = names if names is not None else list(by_name)
        return [np.array(request.get_tensor(by_name[n]).data, dtype=np.float32, copy=True) for n in wanted]

    def input_names(self) -> list[str]:
        """The graph's input names (as in the file)."""
        return [i.get_any_name() for i in _read(str(self.path), self.path.stat().st_mtime).inputs]

    def release(self) -> None:
        """Hand back the intermediate buffers of every compiled shape (they are reallocated on the next run)."""
        for compiled, _ in self._compiled.values():
            compiled.release_memory()


def load_graphs(model_dir: Path, precision: str, threads: int,
                graphs: Sequence[C.GraphSpec] = C.GRAPHS) -> dict[str, OpenVINOGraph]:
    """One :class:`OpenVINOGraph` per graph of ``model_dir``, keyed by graph name (nothing compiled yet)."""
    return {spec.name: open_graph(model_dir, spec, precision, threads) for spec in graphs}


def open_graph(model_dir: Path, spec: C.GraphSpec, precision: str, threads: int) -> OpenVINOGraph:
    """Graph ``spec`` of ``model_dir`` on the backend ``precision``: the file and the precision
    :func:`graph_precision` gives it (nothing compiled yet)."""
    p = graph_precision(model_dir, spec, precision)
    return OpenVINOGraph(graph_file(model_dir, spec, p), p, threads)
