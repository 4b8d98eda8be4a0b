"""``dsm eval`` (a dataset's scores, split by matchability) and ``dsm procedural`` (pairs with exact GT)."""

from __future__ import annotations

from pathlib import Path

import click

from dsm_eval.metrics import DEFAULT_MATCHABLE_FRACTION
from dsm_infer.config import EngineConfig

from . import options as opts
from .errors import click_errors
from .options import ENGINE_OPTIONS, check_json_target, dataclass_options, parse_size, progressbar, write_json


@click.command("eval")
@click.argument("root", type=click.Path(exists=True, file_okay=False, path_type=Path))
@click.option("--kind", type=click.Choice(["auto", "procedural", "sceneflow", "kitti2015", "kitti2012",
                                           "middlebury"]), default="auto", show_default=True,
              help="Dataset layout of ROOT.")
@click.option("--split", default="training", show_default=True, help="Dataset split to read.")
@dataclass_options(EngineConfig, (*ENGINE_OPTIONS, "fill_occlusions"))
@click.option("--limit", type=click.IntRange(min=1), default=None, help="Evaluate the first N samples only.")
@click.option("--matchable-fraction", type=click.FloatRange(0.0, 1.0), default=DEFAULT_MATCHABLE_FRACTION,
              show_default=True,
              help="Quantile split: this share of each image's GT pixels, ranked by matchability, is "
                   "'most matchable'.")
@click.option("--json", "json_path", type=click.Path(dir_okay=False, path_type=Path),
              help="Also write every group's pixel-weighted and per-image-mean metrics as JSON.")
@click_errors
def eval_cmd(root: Path, kind: str, split: str, model_dir: Path | None, refine: bool, threads: int,
             provider: str, precision: str, max_memory: int, scale: str, auto_max_pixels: int, fill_occlusions: bool,
             limit: int | None, matchable_fraction: float, json_path: Path | None) -> None:
    """EPE, >1px, >3px and D1 over a dataset, split into matchable/unmatchable pixels (paper Table 3).

    Matchable, as in the paper: attenuation weight 1/B > 1, i.e. predicted uncertainty B < 1 px. Also
    reported: the most matchable share of pixels by matchability M vs the rest. The table is
    pixel-weighted; the JSON also has the mean over images. The paper's Table 3 scores a network without
    refinement; --no-refine reproduces that (B always describes the initial disparity). Confidence is scored
    as the bad-2 sparsification curve's area against the optimal area (Poggi et al. 2021), per pair and averaged,
    ranked by matchability and by uncertainty.
    """
    from dsm_data.readers import open_dataset  # noqa: PLC0415
    from dsm_eval.confidence import SparsificationScorer  # noqa: PLC0415
    from dsm_eval.evaluate import KITTI_REFERENCE_NOTE, evaluate  # noqa: PLC0415
    from dsm_infer.errors import DatasetError  # noqa: PLC0415

    check_json_target(json_path)
    dataset = open_dataset(root, kind=kind, split=split)
    n = len(dataset) if limit is None else min(limit, len(dataset))
    if n == 0:  # before the (slow) model load
        raise DatasetError(f"{root}: no samples in the {split} split")
    predictor = opts.make_predictor(EngineConfig(model_dir=model_dir, refine=refine, threads=threads,
                                                 provider=provider, precision=precision, max_memory=max_memory,
                                                 scale=scale, auto_max_pixels=auto_max_pixels,
                                                 fill_occlusions=fill_occlusions))
    sparsification = SparsificationScorer()
    with progressbar(n, "eval") as bar:
        report = evaluate(predictor, dataset, limit=limit, matchable_fraction=matchable_fraction,
                          scorers=[sparsification], progress=lambda _sample: bar.update(1))
    detected = " (detected)" if kind == "auto" else ""
    click.echo(f"{n} samples from {root} ({getattr(dataset, 'kind', kind)}{detected}, "
               f"{getattr(dataset, 'split', split)} split)")
    click.echo(report.table())
    click.echo(sparsification.table())
    if str(getattr(dataset, "kind", "")).startswith("kitti"):
        click.echo(KITTI_REFERENCE_NOTE)
    if json_path is not None:
        write_json(json_path, {"root": str(root), "kind": kind, "split": split, **report.summary(),
                               "sparsification": sparsification.summary()})


@click.command("procedural")
@click.argument("out", type=click.Path(file_okay=False, path_type=Path))
@click.option("--pairs", type=click.IntRange(min=1), default=20, show_default=True, help="Number of pairs.")
@click.option("--size", default="256x512", show_default=True, callback=parse_size, help="Image size HxW in px.")
@click.option("--split", type=click.Choice(["val", "train"]), default="val", show_default=True,
              help="val: the validation seeds (1,000,000 + i, never trained on); train: training seeds.")
@click.option("--start", type=click.IntRange(min=0), default=0, show_default=True, help="Index of the first seed.")
@click_errors
def procedural_cmd(out: Path, pairs: int, size: tuple[int, int], split: str, start: int) -> None:
    """Write procedural stereo pairs with exact ground truth to a folder (for dsm eval, or to look at).

    OUT gets left/, right/ (PNG), disparity/ (PFM), noc/ and weak/ masks and procedural.json; `dsm eval OUT`
    then scores a model on them (the validation split is the one training reports as val EPE).
    """
    from dsm_data.procedural import ProceduralConfig, split_seeds, write_procedural_split  # noqa: PLC0415

    seeds = split_seeds(split, pairs, start)
    write_procedural_split(out, pairs, split, ProceduralConfig(height=size[0], width=size[1]), start=start)
    click.echo(f"wrote {pairs} procedural {split} pairs at {size[0]}x{size[1]} (seeds {seeds[0]}..{seeds[-1]}) "
               f"to {out}; score a model with: dsm eval {out}", err=True)

