"""int8 graphs for OpenVINO: NNCF post-training quantization of an exported model folder, behind an accuracy gate.

``dsm export --int8`` (after the export) or ``python -m export.int8 MODEL_DIR`` reads the folder's ONNX
graphs into OpenVINO, quantizes the graphs named in ``graphs`` (default the ``initial`` graph: feature net,
cost volume and 3D regularisation, three quarters of the run's time) with ``nncf.quantize`` on calibration
pairs from our own generators (procedural and photo-based training seeds; never a real stereo data set),
and then runs the **gate**: bad-2 (% of valid pixels more than 2 px off) of the int8 graphs against the fp32
ones, both on OpenVINO through :class:`~dsm_infer.engine.StereoEngine`, on procedural validation pairs, on
photo-based validation pairs (held-out photographs) and on Motorcycle (scikit-image's copy of the Middlebury
pair; a check only, never calibration). Only where every set's bad-2 is within ``max_drop`` points of fp32
are the int8 graphs written (OpenVINO IR, ``initial.int8.xml`` + ``initial.int8.bin``, and ``int8.json`` with
the gate's numbers); otherwise nothing is written and :class:`Int8GateError` says which set failed.

Why OpenVINO IR and not an int8 ONNX (QDQ) file: measured on the AVX2 AMD EPYC, the QDQ initial graph ran
*slower* than fp32 on onnxruntime's CPU provider (0.534 vs 0.435 s) and slower than the IR on OpenVINO
(0.140 vs 0.117 s), so int8 is an OpenVINO path, and the IR is what OpenVINO runs best.

NNCF is an export-side dependency (the ``int8`` extra); the engine only needs ``openvino``.
"""

from __future__ import annotations

import json
import logging
import math
import re
import shutil
import tempfile
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Sequence

import numpy as np

from dsm_infer import contract as C
from dsm_infer.classical.feeds import batch_maps
from dsm_infer.io.atomic import atomic_path
from dsm_infer.errors import ConfigError, DsmError
from dsm_infer.runtime import openvino as ovr
from dsm_infer.runtime.openvino import int8_path

logger = logging.getLogger(__name__)

#: bad-2 of int8 may be at most this many points above fp32's on every gate set (issue 34).
MAX_DROP_POINTS = 0.3
#: Calibration and validation pair size (h, w); a multiple of the stride.
PAIR_HW = (256, 512)
#: Memory budget of the gate's engines, MB. The gate measures accuracy, and its process holds NNCF, the calibration
#: data and four engines' compiled graphs, which a user's budget (measured against the whole process) does not
#: allow for: with the default budget (2,048 MB then) the enlarged Motorcycle pass found no tile small enough.
GATE_MAX_MEMORY_MB = 16384
#: The gate's report beside the int8 graphs.
REPORT_FILE = "int8.json"
QUANTIZABLE = (C.INITIAL.name, C.REFINE.name, C.REFINE_ENLARGED.name)
#: Nodes of the initial graph kept in float (``nncf.IgnoredScope`` patterns): the feature network, whose
#: outputs the cost volume compares by absolute differences, and the regulariser's output layers. Measured
#: on the shipped dsm-fast (12 + 12 validation pairs of 256x512, 48 calibration pairs): everything quantized
#: cost +0.28 / +0.67 points of bad-2 (procedural / photo), the output layers kept float +0.27 / +0.38, the
#: feature net too +0.02 / +0.02; the initial graph then ran 1.24x faster than fp32 instead of 1.74x
#: (384x1248, 2 threads, loaded machine).
FLOAT_SCOPE = (r".*/features/.*", r".*/regularizer/head/.*", r".*/regularizer/fine/.*")
#: Nodes of the refine graph kept in float: all but the bodies of the CSPN kernel net, of the fusion and confidence
#: stages' CNNs and of the re-match CNN (their output layers float, as the initial graph's; the fusion's head decides by
#: its sign).
#: Measured on stage 15's dsm-fast with the gate above: the refine graph quantized whole cost +36 / +47 points of bad-2
#: (procedural / photo; the ZNCC statistics and the CSPN products do not survive 8 bits), every convolution of the two
#: nets +1.49 / +0.69, their bodies only +0.00 / -0.01, for 5 % of the whole pair's time at 375x1242
#: (docs/backends.md); stage 26 with the fusion's body quantized too: +0.02 / -0.07 (Motorcycle -0.04).
REFINE_FLOAT_SCOPE = (r"^(?!/refinement/kernel/unet/|/rematch/body/|/fusion(_enlarged)?/body/"
                      r"|/confidence(_enlarged)?/body/).*",)
#: The float scope of each quantizable graph.
FLOAT_SCOPES = {C.INITIAL.name: FLOAT_SCOPE, C.REFINE.name: REFINE_FLOAT_SCOPE,
                C.REFINE_ENLARGED.name: REFINE_FLOAT_SCOPE}
#: The graph specs by name (the optional ones included).
SPECS = {s.name: s for s in C.GRAPHS + C.OPTIONAL_GRAPHS}
#: Operations int8 speeds up; a graph with none of them outside its float scope is not quantized.
WEIGHTED_OPS = ("Convolution", "GroupConvolution", "MatMul")


class Int8GateError(DsmError):
    """The int8 graphs lose more accuracy than the gate allows (nothing was written)."""


@dataclass
class GateSet:
    """bad-2 (%) of fp32 and int8 on one validation set."""

    name: str
    pairs: int
    fp32_bad2: float
    int8_bad2: float

    @property
    def drop(self) -> float:
        return self.int8_bad2 - self.fp32_bad2


@dataclass
class Int8Report:
    """What the quantization did and what the gate measured."""

    graphs: tuple[str, ...]
    calibration_pairs: int
    max_drop: float
    sets: list[GateSet] = field(default_factory=list)
    seconds: float = 0.0
    written: bool = False

    @property
    def passed(self) -> bool:
        return bool(self.sets) and all(s.drop <= self.max_drop for s in self.sets)

    def lines(self) -> list[str]:
        out = [f"int8 ({', '.join(self.graphs)}; {self.calibration_pairs} calibration pairs, {self.seconds:.0f} s):"]
        for s in self.sets:
            verdict = "ok" if s.drop <= self.max_drop else f"over the {self.max_drop:g}-point limit"
            out.append(f"  {s.name} ({s.pairs} pairs): bad-2 fp32 {s.fp32_bad2:.2f} %, int8 {s.int8_bad2:.2f} % "
                       f"({s.drop:+.2f} points, {verdict})")
        return out

    def to_dict(self) -> dict:
        return {"graphs": list(self.graphs), "calibration_pairs": self.calibration_pairs, "max_drop": self.max_drop,
                "passed": self.passed, "seconds": round(self.seconds, 1),
                "sets": [asdict(s) | {"drop": round(s.drop, 4)} for s in self.sets]}


# ---- pairs from our generators --------------------------------------------------------------------


def procedural_pairs(split: str, n: int, hw: tuple[int, int], max_disparity: int) -> list:
    """``n`` procedural pairs (StereoSample) of ``split`` at ``hw``."""
    from dsm_data.procedural import ProceduralConfig, generate_pair, split_seeds  # noqa: PLC0415

    cfg = ProceduralConfig(height=hw[0], width=hw[1], max_disparity=max_disparity)
    return [generate_pair(s, cfg) for s in split_seeds(split, n)]


def photo_pairs(split: str, n: int, hw: tuple[int, int]) -> list:
    """``n`` photo-based pairs of ``split`` (the photograph library's split: held-out photographs for val)."""
    from dsm_data.photo.generator import PhotoPairConfig, generate_photo_pair  # noqa: PLC0415
    from dsm_data.photo.library import PhotoLibrary  # noqa: PLC0415

    library = PhotoLibrary(split=split)
    cfg = PhotoPairConfig(height=hw[0], width=hw[1])
    offset = 7_000_000 if split == "val" else 0
    return [generate_photo_pair(offset + i, cfg, library) for i in range(n)]


def motorcycle():
    """Motorcycle as (left BGR, right BGR, ground truth with NaN where unknown), or None without scikit-image."""
    try:
        from skimage import data  # noqa: PLC0415

        left, right, gt = data.stereo_motorcycle()
    except Exception as exc:  # noqa: BLE001 (missing package or data file)
        logger.warning("Motorcycle is not available (%s): the gate runs without it", exc)
        return None
    gt = np.where(np.isfinite(gt) & (gt > 0), gt, np.nan).astype(np.float32)
    return np.ascontiguousarray(left[..., ::-1]), np.ascontiguousarray(right[..., ::-1]), gt


def _nchw(img: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(img.transpose(2, 0, 1)[None], dtype=np.float32)


# ---- quantization ----------------------------------------------------------------------------------


def _calibration_feeds(model_dir: Path, graph: str, samples: list) -> list[dict[str, np.ndarray]]:
    """The inputs graph ``graph`` sees on each calibration pair (later graphs: from the fp32 graphs before it)."""
    import onnxruntime as ort  # noqa: PLC0415

    feeds = [{C.LEFT: _nchw(s.left), C.RIGHT: _nchw(s.right)} for s in samples]
    if graph == C.INITIAL.name:
        return feeds
    sess = {spec.name: ort.InferenceSession(str(model_dir / spec.filename), providers=["CPUExecutionProvider"])
            for spec in C.GRAPHS}  # the refine graph of enlarged runs takes what the refine graph does
    names = {k: [a.name for a in v.get_inputs()] for k, v in sess.items()}
    out = []
    for f in feeds:
        (score,) = sess[C.INITIAL.name].run(None, f)
        pool = {**f, C.SCORE: score}
        disp, m, _ = sess[C.MATCH.name].run([C.DISPARITY, C.MATCHABILITY, C.UNCERTAINTY],
                                            {n: pool[n] for n in names[C.MATCH.name]})
        pool |= {C.DISPARITY: disp, C.MATCHABILITY: m}
        pool |= batch_maps(names[C.REFINE.name], pool[C.LEFT], pool[C.RIGHT], disp)  # the engine's classical maps
        out.append({n: pool[n] for n in names[C.REFINE.name]})
    return out


def quantize_graph(model_dir: Path, graph: str, feeds: list[dict[str, np.ndarray]], out_xml: Path, *,
                   ignored: Sequence[str] | None = None, fast_bias_correction: bool = True,
                   overflow_fix: str = "enable") -> None:
    """NNCF post-training quantization (mixed preset: symmetric weights, asymmetric activations) of one graph
    read from its ONNX file; the int8 model is saved as OpenVINO IR at ``out_xml`` (and its ``.bin``).

    Args:
        ignored: regular expressions of node names left in float (``nncf.IgnoredScope(patterns=...)``); None: the
            graph's own measured scope (:data:`FLOAT_SCOPES`), empty: nothing left in float.
        overflow_fix: NNCF's ``OverflowFix`` (``enable``: 7-bit weights in every layer). CPUs without VNNI
            (AVX2 only, e.g. the AMD EPYC here) multiply u8 x s8 pairs into saturating int16 sums
            (``vpmaddubsw``); NNCF's default fixes the first layer only.
    """
    import nncf  # noqa: PLC0415 (export-side dependency: the [int8] extra)
    import openvino as ov  # noqa: PLC0415

    spec = SPECS[graph]
    model = ovr.core().read_model(str(model_dir / spec.filename))
    ignored = FLOAT_SCOPES[graph] if ignored is None else ignored
    scope = nncf.IgnoredScope(patterns=list(ignored), validate=False) if ignored else None
    advanced = nncf.AdvancedQuantizationParameters(overflow_fix=nncf.OverflowFix(overflow_fix))
    quantized = nncf.quantize(model, nncf.Dataset(feeds), preset=nncf.QuantizationPreset.MIXED,
                              subset_size=len(feeds), fast_bias_correction=fast_bias_correction,
                              advanced_parameters=advanced, **({"ignored_scope": scope} if scope else {}))
    ov.save_model(quantized, str(out_xml), compress_to_fp16=False)


def quantizable_graphs(model_dir: Path) -> tuple[str, ...]:
    """The graphs of ``model_dir`` that int8 can speed up: those with a convolution or matrix product outside their
    float scope (the shipped dsm-fast: both; a model without a CSPN kernel net or re-match stage: the initial one)."""
    out = []
    for g in QUANTIZABLE:
        if not (Path(model_dir) / SPECS[g].filename).is_file():  # an optional graph the model does not have
            continue
        ops = ovr.core().read_model(str(Path(model_dir) / SPECS[g].filename)).get_ops()
        if any(op.get_type_name() in WEIGHTED_OPS and not any(re.fullmatch(p, op.get_friendly_name())
                                                               for p in FLOAT_SCOPES[g]) for op in ops):
            out.append(g)
    return tuple(out)


# ---- the gate --------------------------------------------------------------------------------------


def _bad2(pred: np.ndarray, gt: np.ndarray, valid: np.ndarray) -> tuple[int, int]:
    err = np.abs(pred[valid].astype(np.float64) - gt[valid])
    return int(np.count_nonzero(~(err <= 2.0))), int(err.size)


def gate_sets(model_dir: Path, n: int, hw: tuple[int, int], max_disparity: int,
              motorcycle_scale: str = "auto") -> list[tuple[str, list[tuple], str]]:
    """The gate's sets: (name, [(left, right, gt, valid)], engine scale)."""
    sets = [("procedural validation", [(s.left, s.right, s.disparity, s.valid) for s in
                                       procedural_pairs("val", n, hw, max_disparity)], "1")]
    try:
        photos = photo_pairs("val", n, hw)
    except DsmError as exc:  # no photograph cache here: say so, the gate then lacks that set
        raise ConfigError(f"int8 gate: the photo-based validation set needs the photograph cache ({exc})") from None
    sets.append(("photo validation", [(s.left, s.right, s.disparity, s.valid) for s in photos], "1"))
    moto = motorcycle()
    if moto is not None:
        left, right, gt = moto
        sets.append(("Motorcycle", [(left, right, np.nan_to_num(gt), np.isfinite(gt))], motorcycle_scale))
    return sets


def run_gate(fp32_dir: Path, int8_dir: Path, sets, threads: int = 0) -> list[GateSet]:
    """bad-2 of the fp32 graphs (``fp32_dir``) and the int8 ones (``int8_dir``) on OpenVINO, pixel-weighted
    over each set. One engine per precision runs every set at that set's scale (``auto``: as ``dsm infer``; else
    fixed), so each measures its memory at most once (the int8 candidate has no stored profile yet)."""
    from dsm_infer.config import EngineConfig, parse_scale  # noqa: PLC0415
    from dsm_infer.engine import StereoEngine  # noqa: PLC0415

    engines = {}
    for precision, folder in (("fp32", fp32_dir), ("int8", int8_dir)):
        engines[precision] = StereoEngine(EngineConfig(model_dir=folder, provider="openvino", precision=precision,
                                                       scale="auto", threads=threads, max_memory=GATE_MAX_MEMORY_MB))
        if engines[precision].backend.label != f"openvino-{precision}":
            raise ConfigError(f"int8 gate: OpenVINO {precision} is not available here "
                              f"(the engine runs {engines[precision].backend.label})")
    out = []
    for name, pairs, scale in sets:
        fixed = parse_scale(scale)
        counts = {}
        for precision, engine in engines.items():
            bad = total = 0
            for left, right, gt, valid in pairs:
                res = engine.predict(left, right) if fixed is None else engine.predict_at_scale(left, right, fixed)
                b, t = _bad2(res.disparity, gt, valid)
                bad, total = bad + b, total + t
            counts[precision] = 100.0 * bad / max(total, 1)
        out.append(GateSet(name, len(pairs), round(counts["fp32"], 4), round(counts["int8"], 4)))
        logger.info("int8 gate, %s: bad-2 fp32 %.2f %%, int8 %.2f %%", name, counts["fp32"], counts["int8"])
    return out


def quantize_model(model_dir: str | Path, *, graphs: Sequence[str] | None = None, calibration: int = 48,
                   validation: int = 12, hw: tuple[int, int] = PAIR_HW, max_drop: float = MAX_DROP_POINTS,
                   motorcycle_scale: str = "auto", threads: int = 0) -> Int8Report:
    """Quantize a model folder's graphs to int8 and write them only if they pass the gate.

    Args:
        model_dir: an exported model folder (``initial.onnx`` ...); the int8 files go there.
        graphs: which graphs to quantize (``initial`` and/or ``refine``); None: every graph int8 can speed up
            (:func:`quantizable_graphs`), quantized and gated together.
        calibration: calibration pairs, half procedural and half photo-based (training seeds, training
            photographs; all procedural where the photograph cache is missing).
        validation: pairs per synthetic gate set (procedural, photo).
        hw: size of the calibration and validation pairs.
        max_drop: the gate: int8's bad-2 at most this many points above fp32's on every set (``inf``: no gate,
            e.g. for timing random-weight models, whose bad-2 means nothing).
        motorcycle_scale: ``EngineConfig.scale`` for Motorcycle (``auto``: as ``dsm infer`` runs it).
        threads: OpenVINO threads (0: all cores).

    Returns:
        The report; ``written`` says whether the int8 files were written.

    Raises:
        Int8GateError: a set's bad-2 rose by more than ``max_drop`` points (nothing written).
        ConfigError: an unknown graph name, or OpenVINO / NNCF missing.
    """
    from dsm_infer.runtime.session import load_model  # noqa: PLC0415

    t0 = time.perf_counter()
    model_dir = Path(model_dir)
    if graphs is not None and (not graphs or any(g not in QUANTIZABLE for g in graphs)):
        raise ConfigError(f"int8: graphs must be among {', '.join(QUANTIZABLE)}, got {', '.join(graphs) or 'none'}")
    try:
        import nncf  # noqa: F401, PLC0415
        import openvino  # noqa: F401, PLC0415
    except ImportError as exc:
        raise ConfigError(f"int8 needs NNCF and OpenVINO (pip install 'dsm[int8]'): {exc}") from None
    if math.isnan(max_drop):
        raise ConfigError("int8: the gate's max drop must be a number")
    _, info = load_model(model_dir)  # checks the folder and the graphs (ModelNotFoundError, ContractError)
    graphs = quantizable_graphs(model_dir) if graphs is None else tuple(graphs)
    if not graphs:
        raise ConfigError(f"int8: no graph of {model_dir} has a convolution outside its float scope")
    n_photo = calibration // 2
    try:
        calib = photo_pairs("train", n_photo, hw)
    except DsmError as exc:
        logger.warning("no photograph cache (%s): calibrating on procedural pairs only", exc)
        calib, n_photo = [], 0
    calib = procedural_pairs("train", calibration - n_photo, hw, info.max_disparity) + calib
    report = Int8Report(graphs=tuple(graphs), calibration_pairs=len(calib), max_drop=max_drop)
    with tempfile.TemporaryDirectory(prefix=".int8-", dir=model_dir) as tmp:
        work = Path(tmp)
        for spec in C.GRAPHS + C.OPTIONAL_GRAPHS:  # the candidate folder: the fp32 graphs (linked), new int8 ones
            if (model_dir / spec.filename).is_file():
                (work / spec.filename).symlink_to((model_dir / spec.filename).resolve())
        for g in graphs:
            spec = SPECS[g]
            logger.info("int8: quantizing %s on %d calibration pairs", g, len(calib))
            quantize_graph(model_dir, g, _calibration_feeds(model_dir, g, calib), int8_path(work, spec))
        if math.isfinite(max_drop):
            report.sets = run_gate(model_dir, work, gate_sets(model_dir, validation, hw, info.max_disparity,
                                                               motorcycle_scale), threads)
        report.seconds = time.perf_counter() - t0
        if math.isfinite(max_drop) and not report.passed:
            worst = max(report.sets, key=lambda s: s.drop - max_drop)
            raise Int8GateError(f"int8 not written: bad-2 on {worst.name} rose {worst.drop:+.2f} points "
                                f"({worst.fp32_bad2:.2f} -> {worst.int8_bad2:.2f} %), more than the "
                                f"{max_drop:g} allowed")
        remove_int8(model_dir)
        for g in graphs:  # .bin before .xml: a graph counts as int8 only once both are in place
            spec = SPECS[g]
            src, dst = int8_path(work, spec), int8_path(model_dir, spec)
            for a, b in ((src.with_suffix(".bin"), dst.with_suffix(".bin")), (src, dst)):
                with atomic_path(b) as t:
                    shutil.copyfile(a, t)
        with atomic_path(model_dir / REPORT_FILE) as t:
            t.write_text(json.dumps(report.to_dict(), indent=1) + "\n")
    report.written = True
    for line in report.lines():
        logger.info(line)
    return report


def remove_int8(model_dir: Path) -> list[Path]:
    """Remove the int8 graphs of ``model_dir`` and their gate report (so a new set never mixes with an old one, and
    no int8 graph outlives the fp32 graphs it was quantized from); the files removed."""
    removed = []
    for spec in C.GRAPHS + C.OPTIONAL_GRAPHS:
        xml = int8_path(model_dir, spec)
        removed += [p for p in (xml, xml.with_suffix(".bin")) if p.is_file()]
    report = Path(model_dir) / REPORT_FILE
    removed += [report] if report.is_file() else []
    for p in removed:
        p.unlink(missing_ok=True)
    return removed


def main(argv: list[str] | None = None) -> int:
    """``python -m export.int8 MODEL_DIR [--graphs initial refine] [--max-drop 0.3]``."""
    import argparse  # noqa: PLC0415
    import sys  # noqa: PLC0415

    ap = argparse.ArgumentParser(prog="python -m export.int8", description=__doc__.split("\n\n")[0])
    ap.add_argument("model_dir", type=Path)
    ap.add_argument("--graphs", nargs="+", default=None, choices=list(QUANTIZABLE),
                    help="default: every graph int8 speeds up")
    ap.add_argument("--calibration", type=int, default=48)
    ap.add_argument("--validation", type=int, default=12)
    ap.add_argument("--max-drop", type=float, default=MAX_DROP_POINTS)
    ap.add_argument("--threads", type=int, default=0)
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    for name in ("nncf",):
        logging.getLogger(name).setLevel(logging.WARNING)
    try:
        report = quantize_model(args.model_dir, graphs=args.graphs, calibration=args.calibration,
                                validation=args.validation, max_drop=args.max_drop, threads=args.threads)
    except DsmError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    print("\n".join(report.lines()))
    print(f"int8 graphs written to {args.model_dir}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
