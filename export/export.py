"""Export a DSM network to the three ONNX graphs, then check them: ONNX checker (full) and an
onnxruntime-vs-PyTorch parity run on a seeded random pair at several sizes.

``onnx`` and ``onnxruntime`` are imported lazily so ``models`` stays usable without them.
"""

from __future__ import annotations

import io
import logging
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from dsm_infer import contract as C
from dsm_infer.classical.feeds import batch_maps
from dsm_infer.io.atomic import atomic_path
from dsm_infer.errors import ConfigError, DsmError
from models.net import DSMNet
from models.registry import variant_of

from . import PARITY_SIZES
from .graphs import InitialGraph, MatchabilityGraph, RefineGraph
from .int8 import remove_int8
from .reach import matchability_reach

logger = logging.getLogger(__name__)

#: Tolerance on the refined disparity, px. fp32 with different conv kernels in PyTorch and onnxruntime.
PARITY_ATOL_PX = 1e-3
#: The same for the refine graph's confidence (a probability; on the graph's own inputs).
PARITY_ATOL_CONFIDENCE = 1e-3


class ParityError(DsmError):
    """onnxruntime and PyTorch disagree beyond the stated tolerance."""


@dataclass
class ParityReport:
    """Largest absolute difference per output and size, and the export time."""

    max_abs: dict[str, dict[str, float]] = field(default_factory=dict)
    export_seconds: float = 0.0
    ok: bool = True
    #: int8 graphs of an earlier export that the new graphs replaced (removed: they belonged to the old weights).
    int8_removed: tuple[str, ...] = ()

    def lines(self) -> list[str]:
        out = [f"export {self.export_seconds:.1f} s"]
        if self.int8_removed:
            out.append(f"removed the earlier export's int8 graphs ({', '.join(self.int8_removed)}): they were "
                       "quantized from the graphs now replaced; add --int8 for new ones")
        for size, d in self.max_abs.items():
            out.append(f"{size}: " + ", ".join(f"{k} {v:.2e}" for k, v in d.items()))
        return out


def _dynamic(names: tuple[str, ...]) -> dict[str, dict[int, str]]:
    """Symbolic batch, height and width per tensor; a 1/4-resolution tensor's are named as such."""
    def suffix(n: str) -> str:
        return f"/{C.SPATIAL_STRIDE[n]}" if C.SPATIAL_STRIDE[n] > 1 else ""
    return {n: {0: "batch", 2: "height" + suffix(n), 3: "width" + suffix(n)} for n in names}


def _to_onnx(module: torch.nn.Module, args: tuple, spec: C.GraphSpec):
    import onnx

    inputs = tuple(getattr(module, "inputs", spec.inputs))
    outputs = tuple(getattr(module, "outputs", spec.outputs))
    buf = io.BytesIO()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        torch.onnx.export(module, args, buf, input_names=list(inputs), output_names=list(outputs),
                          dynamic_axes=_dynamic(inputs + outputs), opset_version=C.OPSET,
                          do_constant_folding=True, dynamo=False)
    return onnx.load_from_string(buf.getvalue())


def _metadata(net: DSMNet, spec: C.GraphSpec, variant: str, reach: int | None = None) -> dict[str, str]:
    """The metadata of one graph; ``reach``: the matchability graph's vertical reach (only on that graph)."""
    extra = {C.META_MATCH_REACH: str(reach)} if spec is C.MATCH and reach is not None else {}
    return extra | {
        C.META_FORMAT_VERSION: str(C.FORMAT_VERSION),
        C.META_GRAPH: spec.name,
        C.META_VARIANT: variant,
        C.META_MAX_DISPARITY: str(net.cfg.max_disparity),
        C.META_STRIDE: str(C.STRIDE),
        C.META_COLOR_ORDER: C.COLOR_ORDER,
        C.META_INPUT_RANGE: f"{C.INPUT_RANGE[0]:g}..{C.INPUT_RANGE[1]:g}",
        C.META_NORMALISATION: C.normalisation_string(),
        C.META_REFINE_ITERATIONS: str(net.cfg.refine_iterations if net.cfg.refine else 0),
        C.META_SOFTARGMIN_WINDOW: str(net.cfg.softargmin_window),
        C.META_AUTO_MIN_SCALE: f"{net.cfg.auto_min_scale:g}",
        C.META_MATCHABILITY_LOWPASS: str(int(net.cfg.matchability_lowpass)),
        C.META_SUBBIN_TABLE: ",".join(f"{v:g}" for v in net.cfg.subbin_table),
    }


def export_graphs(net: DSMNet, out_dir: str | Path, *, variant: str | None = None,
                  check: bool = True, parity_sizes=PARITY_SIZES, seed: int = 0,
                  measure_memory: bool = True) -> ParityReport:
    """Write ``initial.onnx``, ``matchability.onnx`` and ``refine.onnx`` to ``out_dir`` and check them, and for a
    model with a re-match stage or enlarged-run stages ``refine_enlarged.onnx`` (the refine graph of enlarged runs,
    ``contract.REFINE_ENLARGED``).

    Args:
        net: the network (put in eval mode here).
        out_dir: created if missing.
        variant: name stored in the metadata (default: the registered variant equal to ``net.cfg``).
        check: raise ParityError when onnxruntime and PyTorch disagree beyond ``PARITY_ATOL_PX``.
        parity_sizes: (H, W) sizes of the parity run (multiples of 32); empty to skip it.
        measure_memory: measure the graphs' memory per padded pixel on every available backend (in a
            subprocess, :mod:`export.measure_memory`) and store it in ``initial.onnx``'s metadata, so the engine
            sizes its tiles without measuring at load.
        seed: seed of the random parity pair.

    Returns:
        The parity report (max |difference| per output and size).
    """
    import onnx

    net = net.eval().float()
    variant = variant or variant_of(net.cfg)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    # int8 graphs beside the graphs being replaced were quantized from the old ones: the engine's `auto` would run
    # them with the new matchability and refine graphs. They go first, so an export that fails halfway leaves none.
    int8_removed = tuple(p.name for p in remove_int8(out_dir))
    h, w = 64, 128
    # Distinct example tensors: the tracer would merge two graph inputs fed the same tensor.
    left, right = torch.rand(1, 3, h, w) * 255, torch.rand(1, 3, h, w) * 255
    with torch.no_grad():
        score = net.score(left, right)
        disp, m, _ = net.matchability(score, left)
    match, refine = MatchabilityGraph(net), RefineGraph(net)
    pool = {C.LEFT: left, C.RIGHT: right, C.DISPARITY: disp, C.MATCHABILITY: m,
            C.SGBM: disp.clone() + 1.0, C.SGBM_VALID: torch.ones_like(disp),
            C.SGBM_RIGHT: disp.clone() + 2.0, C.SGBM_RIGHT_VALID: torch.ones_like(disp) * 0.5}
    examples = {C.INITIAL.name: (InitialGraph(net), (left, right)),
                C.MATCH.name: (match, (score, left) if C.LEFT in match.inputs else (score,)),
                C.REFINE.name: (refine, tuple(pool[n] for n in refine.inputs))}
    specs = C.GRAPHS
    enlarged = out_dir / C.REFINE_ENLARGED.filename
    if net.rematch is not None or net.fusion_enlarged is not None:  # enlarged runs' own refine stages
        examples[C.REFINE_ENLARGED.name] = (RefineGraph(net, enlarged=True), examples[C.REFINE.name][1])
        specs += (C.REFINE_ENLARGED,)
    elif enlarged.exists():  # an old model's: it would run with this model's other graphs
        enlarged.unlink()
    reach = matchability_reach(net, seed=seed)
    for spec in specs:
        module, args = examples[spec.name]
        # A fresh wrapper starts in training mode, and the exporter restores that mode on the whole
        # tree afterwards: put it in eval mode first so BatchNorm keeps using running statistics.
        model = _to_onnx(module.eval(), args, spec)
        for k, v in _metadata(net, spec, variant, reach).items():
            entry = model.metadata_props.add()
            entry.key, entry.value = k, v
        onnx.checker.check_model(model, full_check=True)
        with atomic_path(out_dir / spec.filename) as tmp:
            onnx.save(model, str(tmp))
    if measure_memory:
        store_memory_profile(out_dir)
    report = ParityReport(export_seconds=time.perf_counter() - t0, int8_removed=int8_removed)
    for hw in parity_sizes:
        diffs = parity(net, out_dir, hw, seed=seed)
        report.max_abs[f"{hw[0]}x{hw[1]}"] = diffs
        if (diffs[C.REFINED] > PARITY_ATOL_PX or diffs[C.DISPARITY] > PARITY_ATOL_PX
                or diffs.get("refine_enlarged_graph_only", 0.0) > PARITY_ATOL_PX
                or max(diffs.get(C.CONFIDENCE, 0.0), diffs.get("confidence_enlarged", 0.0)) > PARITY_ATOL_CONFIDENCE):
            report.ok = False
    for line in report.lines():
        logger.info(line)
    if check and not report.ok:
        raise ParityError(f"onnxruntime vs PyTorch differ by more than {PARITY_ATOL_PX} px (confidence: "
                          f"{PARITY_ATOL_CONFIDENCE}): " + "; ".join(report.lines()[1:]))
    return report


def store_memory_profile(model_dir: Path, labels: tuple[str, ...] | None = None) -> dict:
    """Measure the exported graphs' memory (:func:`export.measure_memory.measure_model`: each backend in a fresh
    process without torch) and write it into ``initial.onnx`` as ``contract.META_MEMORY``; a failed measurement
    only logs a warning (the engine then measures at load). ``labels``: measure only these backends and keep the
    others' entries."""
    import json

    import onnx

    from export.measure_memory import measure_model

    profile = measure_model(model_dir, labels)
    if not profile:
        logger.warning("memory per pixel not measured on any backend; the engine will measure it at load")
        return {}
    path = model_dir / C.INITIAL.filename
    model = onnx.load(str(path))
    for entry in list(model.metadata_props):
        if entry.key == C.META_MEMORY:
            if labels:
                profile = {**json.loads(entry.value), **profile}
            model.metadata_props.remove(entry)
    entry = model.metadata_props.add()
    entry.key, entry.value = C.META_MEMORY, json.dumps(profile, sort_keys=True)
    with atomic_path(path) as tmp:
        onnx.save(model, str(tmp))
    logger.info("memory per padded pixel: %s", ", ".join(f"{k} {v['bytes_per_px']:.0f} B" for k, v in
                                                         profile.items()))
    return profile


def parity(net: DSMNet, model_dir: Path, hw: tuple[int, int], seed: int = 0) -> dict[str, float]:
    """Run PyTorch and onnxruntime on one seeded random pair; max |difference| per output.

    The pair is a random texture and its copy shifted by a few pixels, so the disparity is meaningful.
    """
    import onnxruntime as ort

    net = net.eval()
    rng = np.random.default_rng(seed)
    h, w = hw
    base = rng.uniform(0, 255, (1, 3, h, w + 8)).astype(np.float32)
    left = np.ascontiguousarray(base[..., :-8])  # right(x) = left(x + 8): disparity +8
    right = np.ascontiguousarray(base[..., 8:])
    sess = {s.name: ort.InferenceSession(str(model_dir / s.filename), providers=["CPUExecutionProvider"])
            for s in C.GRAPHS + C.OPTIONAL_GRAPHS if (model_dir / s.filename).is_file()}
    (score,) = sess[C.INITIAL.name].run(None, {C.LEFT: left, C.RIGHT: right})
    match_inputs = [a.name for a in sess[C.MATCH.name].get_inputs()]
    disp, m, unc = sess[C.MATCH.name].run(None, {n: {C.SCORE: score, C.LEFT: left}[n] for n in match_inputs})
    refine_feeds = {C.LEFT: left, C.RIGHT: right, C.DISPARITY: disp, C.MATCHABILITY: m}
    # the engine's classical maps, on the range onnxruntime's disparity sets; PyTorch gets them too
    refine_names = [a.name for a in sess[C.REFINE.name].get_inputs()]
    refine_feeds |= batch_maps(refine_names, left, right, disp)
    ref, *conf = sess[C.REFINE.name].run(None, {a.name: refine_feeds[a.name]
                                                for a in sess[C.REFINE.name].get_inputs()})
    with torch.no_grad():
        tl, tr = torch.from_numpy(left), torch.from_numpy(right)
        t_score = net.score(tl, tr)
        t_disp, t_m, t_s = net.matchability(t_score, tl)
        sgbm = tuple(torch.from_numpy(refine_feeds[n]) if n in refine_feeds else None
                     for n in (C.SGBM, C.SGBM_VALID, C.SGBM_RIGHT, C.SGBM_RIGHT_VALID))
        t_ref, t_conf = net.refine_with_confidence(tl, t_disp, t_m, tr, *sgbm)
        # Stage-wise too: the refine graph fed PyTorch's own inputs isolates its own error.
        t_ref_ort_in, t_conf_ort_in = net.refine_with_confidence(tl, torch.from_numpy(disp), torch.from_numpy(m), tr,
                                                                 *sgbm)
    extra = {}
    if C.REFINE_ENLARGED.name in sess:  # the refine graph of enlarged runs on the same inputs, against PyTorch's
        sess_e = sess[C.REFINE_ENLARGED.name]  # enlarged-run stages
        names = [o.name for o in sess_e.get_outputs()]
        outs_e = sess_e.run(names, {a.name: refine_feeds[a.name] for a in sess_e.get_inputs()})
        with torch.no_grad():
            t_ref_e, t_conf_e = net.refine_with_confidence(tl, torch.from_numpy(disp), torch.from_numpy(m), tr, *sgbm,
                                                           enlarged=True)
        extra["refine_enlarged_graph_only"] = float(np.abs(outs_e[0] - t_ref_e.numpy()).max())
        if t_conf_e is not None:
            extra["confidence_enlarged"] = float(np.abs(outs_e[1] - t_conf_e.sigmoid().numpy()).max())
    if conf:  # the confidence stage (0..1); on the graph's own inputs: a moved disparity moves its input maps
        extra[C.CONFIDENCE] = float(np.abs(conf[0] - t_conf_ort_in.sigmoid().numpy()).max())
    return extra | {
        C.SCORE: float(np.abs(score - t_score.numpy()).max()),
        C.DISPARITY: float(np.abs(disp - t_disp.numpy()).max()),
        C.MATCHABILITY: float(np.abs(m - t_m.numpy()).max()),
        # Relative for the uncertainty: exp() of an untrained head spans orders of magnitude.
        C.UNCERTAINTY: float((np.abs(unc - t_s.exp().numpy()) / (1.0 + t_s.exp().numpy())).max()),
        C.REFINED: float(np.abs(ref - t_ref.numpy()).max()),
        "refine_graph_only": float(np.abs(ref - t_ref_ort_in.numpy()).max()),
    }


def export_random_init(variant: str, out_dir: str | Path, *, seed: int = 0, check: bool = True,
                       parity_sizes=((64, 128),), measure_memory: bool = True, **overrides) -> ParityReport:
    """Export a variant with seeded random weights (for tests and benchmarks); ``measure_memory`` as in
    :func:`export_graphs`."""
    from models.init import randomize
    from models.registry import build_model

    torch.manual_seed(seed)
    try:
        net = build_model(variant, **overrides)
    except ValueError as exc:  # an override the variant cannot take, e.g. matchability_lowpass with 'volume'
        raise ConfigError(f"{variant}: {exc}") from None
    net = randomize(net, seed=seed)
    return export_graphs(net, out_dir, variant=variant, check=check, parity_sizes=parity_sizes, seed=seed,
                         measure_memory=measure_memory)


def export_checkpoint(checkpoint: str | Path, out_dir: str | Path, *, check: bool = True,
                      parity_sizes=PARITY_SIZES, measure_memory: bool = True, **overrides) -> ParityReport:
    """Export the network stored in one of our checkpoints (``overrides``: weight-free config fields such
    as ``softargmin_window``, ``refine_iterations`` or ``matchability_lowpass``; ``measure_memory`` as in
    :func:`export_graphs`)."""
    from models.checkpoint import load_model

    return export_graphs(load_model(checkpoint, **overrides), out_dir, check=check, parity_sizes=parity_sizes,
                         measure_memory=measure_memory)
