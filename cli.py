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
@click.option("--variant", default=None, help="Variant for --random-init (dsm, dsm-light, dsm-small, dsm-test).")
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


@main.command("infer")
@click.argument("left", type=click.Path(path_type=Path))
@click.argument("right", type=click.Path(path_type=Path))
@click.option("-o", "--output", "out", required=True, type=click.Path(path_type=Path),
              help="Output folder (created if needed).")
@click.option("--model", "model_dir", type=click.Path(path_type=Path), default=_engine_default("model_dir"),
              help="Model folder with initial/matchability/refine.onnx  [default: the packaged model]")
@click.option("--refine/--no-refine", default=_engine_default("refine"), show_default=True,
              help="Run the CSPN refinement (off: the initial soft-argmin disparity).")
@click.option("--threads", type=click.IntRange(min=0), default=_engine_default("threads"), show_default=True,
              help="onnxruntime threads (0: onnxruntime's choice, or OMP_NUM_THREADS).")
@click.option("--tile-pixels", type=click.IntRange(min=1), default=_engine_default("tile_pixels"),
              show_default=True, help="Tile images larger than this many pixels (bounds memory).")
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
    import sys

    from dsm_infer.engine import StereoEngine, check_pair
    from dsm_infer.errors import ImageError
    from dsm_infer.imageio import read_image
    from dsm_infer.outputs import prepare_output_dir
    from dsm_infer.pipeline import FolderSummary, pair_folders, run_pairs, run_single

    config = _EngineConfig(model_dir=model_dir, refine=refine, threads=threads, tile_pixels=tile_pixels)
    report = logger.isEnabledFor(logging.WARNING)
    if left.is_dir() and right.is_dir():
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
        with click.progressbar(length=len(pairs), label="infer", file=sys.stderr,
                               hidden=not sys.stderr.isatty()) as bar:
            def on_outcome(outcome):
                if outcome.status == "failed":
                    click.echo(f"\nfailed: {outcome.name}: {outcome.error}", err=True)
                bar.update(1)

            run_pairs(engine, pairs, out, panel=panel, skip_existing=skip_existing, on_outcome=on_outcome,
                      summary=summary)
        if report:
            per_pair = summary.inference_seconds / max(summary.done + len(summary.failed), 1)
            click.echo(f"{len(pairs)} pairs: {summary.done} written, {summary.skipped} skipped, "
                       f"{len(summary.failed)} failed, {summary.seconds:.1f} s "
                       f"({per_pair:.2f} s inference per pair) -> {out}", err=True)
        if summary.failed:
            raise click.ClickException(f"{len(summary.failed)} of {len(pairs)} pairs failed "
                                       f"(first: {summary.failed[0][0]}: {summary.failed[0][1]})")
        return
    for p in (left, right):
        if p.is_dir():
            raise ImageError(f"{p} is a folder but the other input is not: give two files or two folders")
    left_img, right_img = read_image(left), read_image(right)
    check_pair(left_img, right_img)
    engine = StereoEngine(config)
    prepare_output_dir(out)
    written = run_single(engine, left_img, right_img, out, left.stem, panel=panel)
    if report:
        click.echo(f"wrote {len(written)} files for {left.name} to {out}", err=True)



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
        kw = dict(default=f.default, show_default=True, help=doc.get(f.name, ""))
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



# ---- KITTI ----------------------------------------------------------------------------------------


if __name__ == "__main__":
    main()
