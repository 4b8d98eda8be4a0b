"""The ``dsm`` command line. Thin: it parses options, builds config dataclasses, calls the library and
turns the library's typed errors into one-line click errors. The torch side (``models``, ``export``) is
imported inside the commands that need it, so ``dsm infer`` works without torch installed.
"""

from __future__ import annotations

import functools
import logging
from pathlib import Path

import click

from dsm_infer.errors import DsmError

logger = logging.getLogger("dsm")


def _domain_errors(fn):
    """Convert the library's typed errors (and a missing torch) into click errors: one line, exit 1."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except DsmError as exc:
            raise click.ClickException(str(exc)) from exc
        except ModuleNotFoundError as exc:
            if exc.name in ("torch", "onnx"):
                raise click.ClickException(
                    f"this command needs the training extra ({exc.name} is not installed): "
                    "pip install 'dsm[train]'") from exc
            raise

    return wrapper


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.option("-v", "--verbose", count=True, help="More log output (-vv for debug).")
@click.option("-q", "--quiet", is_flag=True, help="Only errors.")
def main(verbose: int, quiet: bool) -> None:
    """DSM stereo: disparity and matchability from rectified stereo pairs."""
    level = logging.ERROR if quiet else (logging.WARNING, logging.INFO, logging.DEBUG)[min(verbose, 2)]
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s")


# ---- model side: export, convert-official (torch) -------------------------------------------------


def _variant_names() -> list[str]:
    """Variant names without importing torch (the registry is torch-side)."""
    from models.registry import VARIANTS

    return list(VARIANTS)


@main.command("export")
@click.option("--checkpoint", type=click.Path(exists=True, dir_okay=False, path_type=Path),
              help="One of our checkpoints (from 'dsm train' or 'dsm convert-official').")
@click.option("--random-init", is_flag=True, help="Seeded random weights (for tests and benchmarks).")
@click.option("--variant", default=None, help="Variant for --random-init (dsm, dsm-light, dsm-small, dsm-fast, dsm-test).")
@click.option("--seed", default=0, show_default=True, help="Seed for --random-init.")
@click.option("-o", "--out", "out_dir", required=True, type=click.Path(file_okay=False, path_type=Path),
              help="Folder for initial.onnx, matchability.onnx, refine.onnx.")
@click.option("--check/--no-check", default=False, show_default=True,
              help="Fail when onnxruntime and PyTorch disagree beyond the parity tolerance.")
@click.option("--parity-size", "parity_sizes", multiple=True, default=None,
              help="HxW of a parity run (repeatable; multiples of 32). Default: 128x320 and 384x1248.")
@_domain_errors
def export_cmd(checkpoint, random_init, variant, seed, out_dir, check, parity_sizes):
    """Export a model to the three ONNX graphs and check them against PyTorch."""
    from export.export import PARITY_SIZES, export_checkpoint, export_random_init

    if bool(checkpoint) == bool(random_init):
        raise click.UsageError("give exactly one of --checkpoint and --random-init")
    sizes = PARITY_SIZES
    if parity_sizes:
        try:
            sizes = tuple(tuple(int(v) for v in s.lower().split("x")) for s in parity_sizes)
        except ValueError:
            raise click.BadParameter("use HxW, e.g. 384x1248", param_hint="--parity-size") from None
    if random_init:
        names = _variant_names()
        if variant not in names:
            raise click.BadParameter(f"choose one of {', '.join(names)}", param_hint="--variant")
        report = export_random_init(variant, out_dir, seed=seed, check=check, parity_sizes=sizes)
    else:
        report = export_checkpoint(checkpoint, out_dir, check=check, parity_sizes=sizes)
    for line in report.lines():
        click.echo(line)
    click.echo(f"parity {'ok' if report.ok else 'MISMATCH'}; graphs in {out_dir}")


@main.command("convert-official")
@click.argument("checkpoint", type=click.Path(exists=True, path_type=Path))
@click.option("-o", "--out", "out_path", required=True, type=click.Path(dir_okay=False, path_type=Path),
              help="Our checkpoint (.pt) to write.")
@_domain_errors
def convert_official_cmd(checkpoint, out_path):
    """Load the authors' SceneFlow checkpoint (file or save folder) into the 'dsm' variant."""
    from models.checkpoint import save_checkpoint
    from models.official import load_official_state_dict, read_official_checkpoint
    from models.registry import get_config
    from models.net import DSMNet

    model = DSMNet(get_config("dsm"))
    load_official_state_dict(model, read_official_checkpoint(checkpoint))
    save_checkpoint(out_path, model, source=str(checkpoint))
    click.echo(f"converted {len(model.state_dict())} tensors into {out_path}")


# ---- engine side: infer ---------------------------------------------------------------------------
# dsm_infer.config is cheap (no onnxruntime); the engine itself is imported inside the command.
from dsm_infer.config import EngineConfig as _EngineConfig  # noqa: E402


def _engine_default(name: str):
    """Default of an EngineConfig field, so options never restate the engine's defaults."""
    return _EngineConfig.default(name)


def _engine_options(*, tile_pixels: bool = False):
    """The engine options ``--model``, ``--refine/--no-refine``, ``--threads`` (and, with ``tile_pixels``,
    ``--tile-pixels``), defaulting to EngineConfig's; one decorator for every command that runs the engine."""
    options = [
        click.option("--model", "model_dir", type=click.Path(path_type=Path), default=_engine_default("model_dir"),
                     help="Model folder with initial/matchability/refine.onnx  [default: the packaged model]"),
        click.option("--refine/--no-refine", default=_engine_default("refine"), show_default=True,
                     help="Run the CSPN refinement (off: the initial soft-argmin disparity)."),
        click.option("--threads", type=click.IntRange(min=0), default=_engine_default("threads"),
                     show_default=True, help="onnxruntime threads (0: onnxruntime's choice, or OMP_NUM_THREADS)."),
    ]
    if tile_pixels:
        options.append(click.option("--tile-pixels", type=click.IntRange(min=1),
                                    default=_engine_default("tile_pixels"), show_default=True,
                                    help="Tile images larger than this many pixels (bounds memory)."))

    def decorate(fn):
        for option in reversed(options):  # as stacked decorators: the first option ends up first in --help
            fn = option(fn)
        return fn

    return decorate


@main.command("infer")
@click.argument("left", type=click.Path(path_type=Path))
@click.argument("right", type=click.Path(path_type=Path))
@click.option("-o", "--output", "out", required=True, type=click.Path(path_type=Path),
              help="Output folder (created if needed).")
@_engine_options(tile_pixels=True)
@click.option("--panel", is_flag=True, help="Also write S_panel.png: left | disparity | matchability.")
@click.option("--skip-existing", is_flag=True, help="Folder mode: skip pairs whose outputs all exist.")
@_domain_errors
def infer(left: Path, right: Path, out: Path, model_dir: Path | None, refine: bool, threads: int,
          tile_pixels: int, panel: bool, skip_existing: bool) -> None:
    """Disparity, matchability and uncertainty of a rectified stereo pair, or of two folders of pairs.

    LEFT and RIGHT are two image files, or two folders whose images are paired by identical file name.
    For a left image S.png it writes, into OUT: S_disparity.png (16-bit, KITTI x256), S_disparity.pfm,
    S_disparity_color.png, S_matchability.pfm, S_matchability.png (fixed scale), S_uncertainty.pfm.
    """
    config = _EngineConfig(model_dir=model_dir, refine=refine, threads=threads, tile_pixels=tile_pixels)
    if left.is_dir() and right.is_dir():
        _infer_folders(config, left, right, out, panel=panel, skip_existing=skip_existing)
    else:
        _infer_pair(config, left, right, out, panel=panel)


def _infer_pair(config, left: Path, right: Path, out: Path, *, panel: bool) -> None:
    """File mode: every input is checked before the model loads and before OUT is created."""
    import sys

    from dsm_infer.engine import StereoEngine, check_pair
    from dsm_infer.errors import ImageError
    from dsm_infer.imageio import read_image
    from dsm_infer.outputs import prepare_output_dir
    from dsm_infer.pipeline import run_single

    for p in (left, right):
        if p.is_dir():
            raise ImageError(f"{p} is a folder but the other input is not: give two files or two folders")
    left_img, right_img = read_image(left), read_image(right)
    check_pair(left_img, right_img)
    engine = StereoEngine(config)
    prepare_output_dir(out)
    n_tiles = len(engine.tile_plan(left_img.shape[:2]))
    if n_tiles > 1 and sys.stderr.isatty():
        with click.progressbar(length=n_tiles, label=f"{left.name}: {n_tiles} tiles", file=sys.stderr) as bar:
            written = run_single(engine, left_img, right_img, out, left.stem, panel=panel,
                                 on_tile=lambda done, total: bar.update(1))
    else:
        written = run_single(engine, left_img, right_img, out, left.stem, panel=panel)
    if logger.isEnabledFor(logging.WARNING):
        click.echo(f"wrote {len(written)} files for {left.name} to {out}", err=True)


def _infer_folders(config, left: Path, right: Path, out: Path, *, panel: bool, skip_existing: bool) -> None:
    """Folder mode: progress on stderr (a tty only), failed pairs reported, exit 1 if any failed."""
    import contextlib
    import sys

    from dsm_infer.engine import StereoEngine
    from dsm_infer.errors import ImageError
    from dsm_infer.outputs import prepare_output_dir
    from dsm_infer.pipeline import FolderSummary, pair_folders, run_pairs

    pairs, only_left, only_right = pair_folders(left, right)
    for name in only_left:
        click.echo(f"warning: {name} has no right image in {right}", err=True)
    for name in only_right:
        click.echo(f"warning: {name} has no left image in {left}", err=True)
    if not pairs:
        raise ImageError(f"no image pairs with the same file name in {left} and {right}")
    engine = StereoEngine(config)
    prepare_output_dir(out)
    summary = FolderSummary(unpaired_left=only_left, unpaired_right=only_right)
    tty = sys.stderr.isatty()
    bar_cm = (click.progressbar(length=len(pairs), label="infer", file=sys.stderr) if tty
              else contextlib.nullcontext(None))
    with bar_cm as bar:
        def on_outcome(outcome):
            if outcome.status == "failed":
                click.echo(f"{chr(10) if tty else ''}failed: {outcome.name}: {outcome.error}", err=True)
            if bar is not None:
                bar.update(1)

        run_pairs(engine, pairs, out, panel=panel, skip_existing=skip_existing, on_outcome=on_outcome,
                  summary=summary)
    if logger.isEnabledFor(logging.WARNING):
        per_pair = summary.inference_seconds / max(summary.inferred, 1)
        click.echo(f"{len(pairs)} pairs: {summary.done} written, {summary.skipped} skipped, "
                   f"{len(summary.failed)} failed, {summary.seconds:.1f} s "
                   f"({per_pair:.2f} s inference per pair) -> {out}", err=True)
    if summary.failed:
        raise click.ClickException(f"{len(summary.failed)} of {len(pairs)} pairs failed "
                                   f"(first: {summary.failed[0][0]}: {summary.failed[0][1]})")


# ---- training and evaluation ----------------------------------------------------------------------

class _VariantChoice(click.Choice):
    """``click.Choice`` over ``models.registry.VARIANTS``, read only when an option is parsed or shown,
    because the registry imports torch and ``cli`` must import without it. Without torch it accepts any
    name, so the command itself can fail with the "needs the training extra" message."""

    def __init__(self) -> None:
        super().__init__([])

    @property
    def choices(self):
        try:
            from models.registry import VARIANTS  # noqa: PLC0415 (torch side)
        except ModuleNotFoundError:
            return ()
        return tuple(VARIANTS)

    @choices.setter
    def choices(self, _value) -> None:
        pass

    def convert(self, value, param, ctx):
        return super().convert(value, param, ctx) if self.choices else value


def _train_options(fn):
    """One ``dsm train`` option per ``TrainConfig`` field: default and help come from the dataclass."""
    from dataclasses import fields  # noqa: PLC0415

    from models.train_config import TrainConfig  # torch-free (see its module docstring)

    doc, name = {}, None
    for line in TrainConfig.__doc__.split("Attributes:")[1].splitlines():
        head, sep, text = line.strip().partition(": ")
        if sep and head.isidentifier():
            name, doc[head] = head, text
        elif name and line.strip():
            doc[name] += " " + line.strip()
    types = {"variant": _VariantChoice(), "data_kind": str, "data_root": click.Path(file_okay=False),
             "finetune_from": click.Path(exists=True, dir_okay=False), "out_dir": click.Path(file_okay=False)}
    for f in reversed(fields(TrainConfig)):
        flag = "--" + f.name.replace("_", "-")
        kw = dict(default=f.default, show_default=True, help=doc.get(f.name, "").replace("``", ""))
        if f.default is True or f.default is False:
            decl = [f"{flag}/--no-{flag[2:]}"]
        elif "tuple" in str(f.type):  # comma-separated on the command line
            decl, kw["type"] = [flag], str
            kw["default"] = None if f.default is None else ",".join(str(v) for v in f.default)
        else:
            decl = [flag]
            kw["type"] = types.get(f.name) or {"int": int, "float": float}.get(str(f.type).split(" ")[0], str)
        fn = click.option(*decl, f.name, **kw)(fn)
    return fn


@main.command()
@_train_options
@click.option("--resume", is_flag=True,
              help="Continue OUT_DIR/last.pt if it exists (else start): the same command starts and restarts "
                   "a run. The recipe comes from the checkpoint; budget, threads and logging from the options.")
@_domain_errors
def train(resume: bool, **options) -> None:
    """Train a DSM variant (procedural pairs by default, or a real dataset with --data-root)."""
    from dataclasses import fields  # noqa: PLC0415

    from models.train import TrainConfig, train as run_training  # noqa: PLC0415 (torch side)

    for f in fields(TrainConfig):
        if "tuple" in str(f.type) and options[f.name] is not None:
            kind = int if "int" in str(f.type) else float
            try:
                options[f.name] = tuple(kind(v) for v in options[f.name].split(",") if v.strip())
            except ValueError as exc:
                raise click.BadParameter(f"expected comma-separated numbers, got {options[f.name]!r}",
                                         param_hint="--" + f.name.replace("_", "-")) from exc
    result = run_training(TrainConfig(**options), resume=resume)
    click.echo(f"{result.stopped} at step {result.step}/{result.total_steps}; checkpoint {result.checkpoint}"
               + (f"; val EPE {result.val['epe']:.3f} px" if result.val else ""), err=True)


from dsm_infer.metrics import DEFAULT_MATCHABLE_FRACTION as _DEFAULT_MATCHABLE_FRACTION  # noqa: E402


def _make_predictor(config):
    """The engine behind ``dsm eval`` and ``dsm kitti`` (a seam: tests substitute a fake predictor)."""
    from dsm_infer.engine import StereoEngine  # noqa: PLC0415

    return StereoEngine(config)


def _fingerprint(config) -> str:
    """What makes two runs' outputs interchangeable (for resuming a KITTI submission)."""
    return (f"model={config.resolved_model_dir.resolve()} refine={config.refine} tile_pixels={config.tile_pixels} "
            f"tile_margin={config.tile_margin} tile_ramp={config.tile_ramp}")


@main.command("eval")
@click.argument("root", type=click.Path(exists=True, file_okay=False, path_type=Path))
@click.option("--kind", type=click.Choice(["auto", "procedural", "sceneflow", "kitti2015", "kitti2012",
                                           "middlebury"]), default="auto", show_default=True,
              help="Dataset layout of ROOT.")
@click.option("--split", default="training", show_default=True, help="Dataset split to read.")
@_engine_options()
@click.option("--limit", type=click.IntRange(min=1), default=None, help="Evaluate the first N samples only.")
@click.option("--matchable-fraction", type=click.FloatRange(0.0, 1.0), default=_DEFAULT_MATCHABLE_FRACTION,
              show_default=True,
              help="Quantile split: this share of each image's GT pixels, ranked by matchability, is "
                   "'most matchable'.")
@click.option("--json", "json_path", type=click.Path(dir_okay=False, path_type=Path),
              help="Also write every group's pixel-weighted and per-image-mean metrics as JSON.")
@_domain_errors
def eval_cmd(root: Path, kind: str, split: str, model_dir: Path | None, refine: bool, threads: int,
             limit: int | None, matchable_fraction: float, json_path: Path | None) -> None:
    """EPE, >1px, >3px and D1 over a dataset, split into matchable/unmatchable pixels (paper Table 3).

    Matchable, as in the paper: attenuation weight 1/B > 1, i.e. predicted uncertainty B < 1 px. Also
    reported: the most matchable share of pixels by matchability M vs the rest. The table is
    pixel-weighted; the JSON also has the mean over images. The paper's Table 3 scores a network without
    refinement; --no-refine reproduces that (B always describes the initial disparity).
    """
    from dsm_infer.errors import DatasetError  # noqa: PLC0415
    from dsm_infer.metrics import MetricAccumulator, format_metrics_table, group_counts  # noqa: PLC0415

    try:
        from dsm_data.readers import open_dataset  # noqa: PLC0415
    except ModuleNotFoundError as exc:
        if exc.name != "dsm_data.readers":
            raise
        raise DatasetError("this build has no dataset readers (dsm_data.readers)") from exc
    _check_json_target(json_path)
    dataset = open_dataset(root, kind=kind, split=split)
    n = len(dataset) if limit is None else min(limit, len(dataset))
    if n == 0:
        raise DatasetError(f"{root}: no samples in the {split} split")
    predictor = _make_predictor(_EngineConfig(model_dir=model_dir, refine=refine, threads=threads))
    acc = MetricAccumulator()
    with _progressbar(n, "eval") as bar:
        for i in range(n):
            sample = dataset[i]
            if sample.disparity is None or sample.valid is None:
                raise DatasetError(f"{sample.name}: no ground truth to evaluate against")
            result = predictor.predict(sample.left, sample.right)
            for group, counts in group_counts(result.disparity, sample.disparity, sample.valid, noc=sample.noc,
                                              uncertainty=result.uncertainty, matchability=result.matchability,
                                              fraction=matchable_fraction).items():
                acc.add(group, counts)
            bar.update(1)
    click.echo(f"{n} samples from {root} ({kind}, {split})")
    click.echo(format_metrics_table(acc, matchable_fraction))
    if json_path is not None:
        _write_json(json_path, {"root": str(root), "kind": kind, "split": split, "samples": n,
                                "matchable_rule": "uncertainty B < 1 px (paper Table 3: 1/B > 1)",
                                "matchable_fraction": matchable_fraction, "groups": acc.summary()})


# ---- KITTI ----------------------------------------------------------------------------------------


def _write_json(path: Path, data: dict) -> None:
    """Write ``data`` as indented JSON, atomically (no partial file on failure)."""
    import json  # noqa: PLC0415

    from dsm_infer.atomic import write_bytes  # noqa: PLC0415

    write_bytes(path, (json.dumps(data, indent=2) + "\n").encode())


def _check_json_target(path: Path | None) -> None:
    """Fail before a long run, not after it, when --json cannot be written."""
    from dsm_infer.errors import OutputError  # noqa: PLC0415

    if path is not None and not path.parent.is_dir():
        raise OutputError(f"{path.parent}: no such folder (for --json)")


def _progressbar(length: int, label: str):
    """A click progress bar on stderr, hidden when stderr is not a terminal."""
    import sys  # noqa: PLC0415

    return click.progressbar(length=length, label=label, file=sys.stderr, hidden=not sys.stderr.isatty())


_BENCHMARK = click.Choice(["2015", "2012"])


@main.command("kitti")
@click.argument("root", type=click.Path(exists=True, file_okay=False, path_type=Path))
@click.option("--benchmark", type=_BENCHMARK, required=True, help="KITTI Stereo 2015 or 2012.")
@click.option("--split", type=click.Choice(["testing", "training"]), default="testing", show_default=True,
              help="testing: write the submission zip; training: evaluate against the GT as the devkit does.")
@click.option("-o", "--out", "zip_path", type=click.Path(dir_okay=False, path_type=Path),
              help="Submission zip to write (needed for --split testing).")
@click.option("--allow-partial", is_flag=True,
              help="Go on when frames are missing (the server would reject such a zip).")
@_engine_options()
@click.option("--keep-outputs", "keep_dir", type=click.Path(file_okay=False, path_type=Path),
              help="Also keep disparity PNGs and matchability/uncertainty PFMs in this folder.")
@click.option("--json", "json_path", type=click.Path(dir_okay=False, path_type=Path),
              help="Also write the result (evaluation numbers, or what was zipped) as JSON.")
@click.option("--limit", type=click.IntRange(min=1), default=None,
              help="Training only: evaluate the first N frames (a partial set).")
@_domain_errors
def kitti_cmd(root: Path, benchmark: str, split: str, zip_path: Path | None, allow_partial: bool,
              model_dir: Path | None, refine: bool, threads: int, keep_dir: Path | None, json_path: Path | None,
              limit: int | None) -> None:
    """Run the engine over a KITTI tree: a submission zip (testing) or the devkit's numbers (training).

    ROOT holds testing/ and training/ (data_scene_flow for 2015, data_stereo_flow for 2012). An interrupted
    testing run resumes from OUT.parts/ when started again with the same model.
    """
    from dsm_infer.kitti.layout import find_kitti  # noqa: PLC0415

    if split == "testing" and zip_path is None:
        raise click.UsageError("--split testing writes a submission: give -o/--out submission.zip")
    if split == "testing" and limit is not None:
        raise click.UsageError("--limit is for --split training; use --allow-partial on a smaller tree")
    if split == "training" and zip_path is not None:
        raise click.UsageError("-o/--out is for --split testing; training prints the evaluation (see --json)")
    _check_json_target(json_path)
    layout = find_kitti(root, benchmark, split)
    # Check completeness before the (slow) model load; the library warns about a partial set itself.
    if layout.missing and not (allow_partial or (split == "training" and limit is not None)):
        layout.require_complete(False)
    config = _EngineConfig(model_dir=model_dir, refine=refine, threads=threads)
    predictor = _make_predictor(config)
    n = len(layout.pairs) - len(layout.extra) if limit is None else min(limit, len(layout.pairs))
    with _progressbar(n, f"KITTI {benchmark} {split}") as bar:
        def progress(_name: str, _resumed: bool) -> None:
            bar.update(1)

        if split == "testing":
            from dsm_infer.kitti.submission import write_submission  # noqa: PLC0415

            report = write_submission(predictor, layout, zip_path, allow_partial=allow_partial,
                                      fingerprint=_fingerprint(config), keep_dir=keep_dir, progress=progress)
        else:
            from dsm_infer.kitti.evaluate import evaluate_training  # noqa: PLC0415

            evaluation = evaluate_training(predictor, layout, keep_dir=keep_dir, allow_partial=allow_partial,
                                           limit=limit, progress=progress)
    if split == "testing":
        click.echo(f"wrote {report.zip_path}: {report.count}/{report.expected} frames "
                   f"({report.written} predicted, {report.resumed} resumed) in {report.seconds:.1f} s")
        result = {"zip": str(report.zip_path), "benchmark": benchmark, "frames": report.count,
                  "expected": report.expected, "predicted": report.written, "resumed": report.resumed,
                  "missing": list(report.missing), "seconds": report.seconds}
    else:
        click.echo(evaluation.table())
        result = evaluation.summary()
    if json_path is not None:
        _write_json(json_path, result)


@main.command("kitti-check")
@click.argument("zip_path", type=click.Path(exists=True, dir_okay=False, path_type=Path))
@click.option("--benchmark", type=_BENCHMARK, required=True, help="KITTI Stereo 2015 or 2012.")
@click.option("--images", "images_root", type=click.Path(exists=True, file_okay=False, path_type=Path),
              help="KITTI tree whose testing images give each result's expected size.")
@_domain_errors
def kitti_check_cmd(zip_path: Path, benchmark: str, images_root: Path | None) -> None:
    """Check a submission zip as the KITTI server reads it; print every problem, exit 1 if any."""
    from dsm_infer.kitti.check import check_submission  # noqa: PLC0415

    problems = check_submission(zip_path, benchmark, images_root)
    for p in problems:
        click.echo(p)
    if problems:
        raise click.ClickException(f"{zip_path}: {len(problems)} problem{'s' if len(problems) > 1 else ''}")
    sized = "" if images_root is not None else " (sizes not checked: give --images)"
    click.echo(f"{zip_path}: ok for KITTI {benchmark}{sized}")


if __name__ == "__main__":
    main()
