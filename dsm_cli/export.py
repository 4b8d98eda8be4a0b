"""``dsm export``: a checkpoint (or random weights) to the three ONNX graphs, checked against PyTorch.

Also run on its own by ``python -m export``. Torch is imported only when the command runs, so ``cli.py``
can register it without torch installed.
"""

from __future__ import annotations

from pathlib import Path

import click

from export import PARITY_SIZES
from models.variants import VARIANTS

from .errors import click_errors

#: The int8 gate's default (restated from ``export.int8.MAX_DROP_POINTS``, which imports numpy and the engine).
INT8_MAX_DROP = 0.3

_PARITY_HELP = ("HxW of a parity run (repeatable; multiples of 32). Default: "
                + " and ".join(f"{h}x{w}" for h, w in PARITY_SIZES) + ".")


def _parse_sizes(ctx, param, values: tuple[str, ...]):
    """``("64x128", ...)`` -> ``((64, 128), ...)``; None when the option is not given."""
    if not values:
        return None
    try:
        return tuple(tuple(int(v) for v in s.lower().split("x")) for s in values)
    except ValueError:
        raise click.BadParameter("use HxW, e.g. 384x1248", param_hint="--parity-size") from None


@click.command("export")
@click.option("--checkpoint", type=click.Path(exists=True, dir_okay=False, path_type=Path),
              help="One of our checkpoints (from 'dsm train' or 'dsm convert-official').")
@click.option("--random-init", is_flag=True, help="Seeded random weights (for tests and benchmarks).")
@click.option("--variant", type=click.Choice(list(VARIANTS)), default=None, help="Variant for --random-init.")
@click.option("--seed", default=0, show_default=True, help="Seed for --random-init.")
@click.option("-o", "--out", "out_dir", required=True, type=click.Path(file_okay=False, path_type=Path),
              help="Folder for initial.onnx, matchability.onnx, refine.onnx.")
@click.option("--check/--no-check", default=False, show_default=True,
              help="Fail when onnxruntime and PyTorch disagree beyond the parity tolerance.")
@click.option("--parity-size", "parity_sizes", multiple=True, callback=_parse_sizes, help=_PARITY_HELP)
@click.option("--softargmin-window", type=click.IntRange(min=0), default=None,
              help="Soft-argmin over the candidates within K px of the most likely one (0: all, the paper); "
                   "changes no weight.  [default: the checkpoint's]")
@click.option("--refine-iterations", type=click.IntRange(min=1), default=None,
              help="CSPN propagation steps of the refine graph (fewer: faster, the refine graph's time is about "
                   "linear in them); changes no weight.  [default: the checkpoint's, 24 for every variant]")
@click.option("--matchability-lowpass/--no-matchability-lowpass", default=None,
              help="Low-pass the 1/4 matchability map by [1, 2, 1] in space before its x4 (removes the 8-px grid "
                   "of the stride-2 regulariser from matchability; the uncertainty and the refinement read the "
                   "low-passed map); changes no weight.  [default: the checkpoint's]")
@click.option("--auto-min-scale", type=click.Choice(["0.5", "0.625", "0.75", "1"]), default=None,
              help="The finest input scale 'dsm infer --scale auto' picks for this model (0.5: enlarged up to 2x, "
                   "what a 1/4-resolution volume needs; 1: never enlarged); recorded in the graphs, changes no "
                   "weight.  [default: the checkpoint's, 0.5]")
@click.option("--measure-memory/--no-measure-memory", default=True, show_default=True,
              help="Measure the graphs' memory per pixel on every backend here (a process each, ~10-30 s) and "
                   "store it in the graphs, so the engine sizes its tiles without measuring at load; skip it for "
                   "a throwaway export (a parity check, a candidate to score).")
@click.option("--int8", is_flag=True,
              help="Also write int8 graphs for OpenVINO (NNCF post-training quantization on our generators' pairs of "
                   "the initial graph and, where it has a CSPN kernel net or re-match stage, the refine graph, "
                   "each outside its measured float scope; needs the [int8] extra), only if they pass the "
                   "accuracy gate together.")
@click.option("--int8-max-drop", type=float, default=INT8_MAX_DROP, show_default=True,
              help="The gate: int8's bad-2 at most this many points above fp32's on procedural and photo "
                   "validation and on Motorcycle.")
@click_errors
def export_command(checkpoint: Path | None, random_init: bool, variant: str | None, seed: int, out_dir: Path,
                   check: bool, parity_sizes: tuple[tuple[int, int], ...] | None,
                   softargmin_window: int | None, refine_iterations: int | None,
                   matchability_lowpass: bool | None, auto_min_scale: str | None, measure_memory: bool,
                   int8: bool, int8_max_drop: float) -> None:
    """Export a model to the three ONNX graphs and check them against PyTorch."""
    from export.export import export_checkpoint, export_random_init  # noqa: PLC0415 (torch)

    if bool(checkpoint) == bool(random_init):
        raise click.UsageError("give exactly one of --checkpoint and --random-init")
    sizes = PARITY_SIZES if parity_sizes is None else parity_sizes
    overrides = {k: v for k, v in (("softargmin_window", softargmin_window),
                                   ("refine_iterations", refine_iterations),
                                   ("matchability_lowpass", matchability_lowpass),
                                   ("auto_min_scale", None if auto_min_scale is None else float(auto_min_scale)))
                 if v is not None}
    if random_init:
        if variant is None:
            raise click.BadParameter(f"choose one of {', '.join(VARIANTS)}", param_hint="--variant")
        report = export_random_init(variant, out_dir, seed=seed, check=check, parity_sizes=sizes,
                                    measure_memory=measure_memory, **overrides)
    else:
        report = export_checkpoint(checkpoint, out_dir, check=check, parity_sizes=sizes,
                                   measure_memory=measure_memory, **overrides)
    for line in report.lines():
        click.echo(line)
    click.echo(f"parity {'ok' if report.ok else 'MISMATCH'}; graphs in {out_dir}")
    if int8:
        from export.int8 import quantize_model  # noqa: PLC0415 (nncf, openvino)
        from dsm_infer.runtime.openvino import INT8_READERS  # noqa: PLC0415
        from export.export import store_memory_profile  # noqa: PLC0415

        q = quantize_model(out_dir, max_drop=int8_max_drop)  # Int8GateError: one line, nothing written
        if measure_memory:  # the backends that now read the int8 graphs (bf16 where this CPU has it)
            store_memory_profile(out_dir, labels=tuple(f"openvino-{p}" for p in INT8_READERS))
        for line in q.lines():
            click.echo(line)
        click.echo(f"int8 graphs in {out_dir}")
