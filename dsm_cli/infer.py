"""``dsm infer``: one pair, or two folders of pairs (here or on Ray). Parses, runs the library, prints."""

from __future__ import annotations

import dataclasses
import functools
import logging
from pathlib import Path

import click

from dsm_infer.config import LOCAL, EngineConfig, RayConfig, describe_scale
from dsm_infer.geometry.depth import DepthConfig
from dsm_infer.geometry.validity import ValidityConfig, check_confidence
from dsm_infer.io.colormap import DEFAULT_COLOR_RANGE
from dsm_infer.report.wording import plural

from .errors import click_errors
from .options import ENGINE_OPTIONS, dataclass_options
from .report import write_report
from .rig import RigConfig, check_first_size, prepare_first, rig_preparer
from .video import infer_video, video_options, video_request

logger = logging.getLogger("dsm")


def _color_range(ctx, param, value):
    """Click callback: ``--color-range`` checked before any work (the library parses it again)."""
    from dsm_infer.io.colormap import ColorRangeError, parse_color_range  # noqa: PLC0415

    try:
        parse_color_range(value)
    except ColorRangeError as exc:
        raise click.BadParameter(str(exc).removeprefix("--color-range ")) from None
    return value


@click.command("infer")
@click.argument("left", type=click.Path(path_type=Path), required=False)
@click.argument("right", type=click.Path(path_type=Path), required=False)
@click.option("-o", "--output", "out", required=True, type=click.Path(path_type=Path),
              help="Output folder (created if needed).")
@dataclass_options(EngineConfig, (*ENGINE_OPTIONS, "tile_pixels", "lr_check", "fill_occlusions"))
@click.option("--panel", is_flag=True,
              help="Also write S_panel.png: left | disparity | matchability, labelled, with colour bars.")
@click.option("--color-range", default=DEFAULT_COLOR_RANGE, show_default=True, callback=_color_range,
              help="Disparity colour range: auto (2nd..98th percentiles of each image: every scene uses the whole "
                   "palette), fixed (0..max disparity, comparable across images) or LO:HI in px; written into "
                   "the PNG's text chunk.")
@click.option("--pfm/--no-pfm", default=True, show_default=True,
              help="Write the float PFMs (disparity, matchability, uncertainty, depth: 4.3 MB a 741x500 pair); "
                   "--no-pfm writes the PNGs only (S_disparity.png holds the disparity to 1/256 px).")
@click.option("--skip-existing", is_flag=True, help="Folder mode: skip pairs whose outputs all exist.")
@dataclass_options(DepthConfig)
@dataclass_options(ValidityConfig)
@dataclass_options(RigConfig)
@click.option("--report", is_flag=True, help="Also write OUT/index.html, the batch report (see dsm report).")
@click.option("--ray", "ray_address", is_flag=False, flag_value=LOCAL, default=None, metavar="[ADDRESS]",
              help="Folder mode on Ray (pip install 'dsm[ray]'; put it after the folders): alone, a local Ray "
                   "started for the run; auto, the cluster of this machine; ray://HOST:PORT or HOST:PORT. "
                   "OUT must be a path every node sees.")
@dataclass_options(RayConfig, ("workers",))
@video_options
@click_errors
def infer(left: Path, right: Path, out: Path, model_dir: Path | None, refine: bool, threads: int,
          provider: str, precision: str, max_memory: int, scale: str, auto_max_pixels: int, tile_pixels: int,
          lr_check: bool, fill_occlusions: bool, panel: bool, color_range: str, pfm: bool, skip_existing: bool,
          report: bool, ray_address: str | None, workers: int | None, **geometry) -> None:
    """Disparity, matchability and uncertainty of a rectified stereo pair, or of two folders of pairs.

    LEFT and RIGHT are two image files, or two folders whose images are paired by identical file name.
    For a left image S.png it writes, into OUT: S_disparity.png (16-bit, KITTI x256), S_disparity.pfm,
    S_disparity_color.png, S_matchability.pfm, S_matchability.png (fixed scale), S_uncertainty.pfm and .png,
    S_valid.png (trusted pixels) and S_info.json; with a calibration (--calib, or --focal and --baseline)
    S_depth.pfm (m) and S_depth.png (mm), with --ply S_points.ply. Folder mode also writes OUT/failures.jsonl
    (one {"pair", "error"} per failed pair) and exits 1 if any pair failed; --ray runs it on a Ray cluster.
    --no-pfm leaves out the .pfm files. A raw (unrectified) rig: --rectify CALIB rectifies each pair first
    (S_left_rectified.png, S_right_rectified.png; depth from the rectified calibration), --unrectify maps the
    results back. Every pair's rows are checked (S_info.json's row_check; a warning above 1 px).

    Video: LEFT.mp4 RIGHT.mp4, or --side-by-side / --top-bottom VIDEO. Every selected frame (--start, --end,
    --every) gets the files above as frame_NNNNNN_* (NNNNNN: its index in the video), and OUT gets
    disparity.mp4 (the colour view, one colour range for the whole video) and video.json.
    """
    video = video_request(left, right, geometry)  # a video is opened and checked before anything loads
    config = EngineConfig(model_dir=model_dir, refine=refine, threads=threads, provider=provider,
                          precision=precision, max_memory=max_memory, scale=scale, auto_max_pixels=auto_max_pixels,
                          tile_pixels=tile_pixels, lr_check=lr_check, fill_occlusions=fill_occlusions)
    depth = DepthConfig(**{f.name: geometry[f.name] for f in dataclasses.fields(DepthConfig) if f.name in geometry})
    validity = ValidityConfig(**{f.name: geometry[f.name] for f in dataclasses.fields(ValidityConfig)})
    preparer = rig_preparer(geometry, depth)  # a bad rig calibration fails before the model loads and OUT exists
    if preparer.rig is None:  # (with --rectify, depth's calibration is the rectified one)
        depth.check()  # so does a bad calibration
    if video is not None:
        if ray_address is not None or workers is not None or skip_existing:
            raise click.UsageError("--ray, --workers and --skip-existing are for folders, not videos")
        if preparer.rig is not None:
            raise click.UsageError("--rectify is for image pairs and folders, not videos yet: rectify the frames "
                                   "with 'dsm rectify' first")
        return infer_video(config, video, out, panel=panel, validity=validity, depth=depth,
                           color_range=color_range, report=report, pfm=pfm)
    ray_config = None
    if ray_address is not None or workers is not None:
        ray_config = RayConfig(address=ray_address or LOCAL, workers=workers)
        ray_config.check()
        if not (left.is_dir() and right.is_dir()):
            raise click.UsageError("--ray and --workers run folder mode: give two folders")
    if left.is_dir() and right.is_dir():
        _infer_folders(config, left, right, out, panel=panel, skip_existing=skip_existing, validity=validity,
                       depth=depth, report=report, color_range=color_range, pfm=pfm, ray_config=ray_config,
                       preparer=preparer)
    else:
        _infer_pair(config, left, right, out, panel=panel, validity=validity, depth=depth, report=report,
                    color_range=color_range, pfm=pfm, preparer=preparer)


def _infer_pair(config, left: Path, right: Path, out: Path, *, panel: bool, validity: ValidityConfig,
                depth: DepthConfig, report: bool, color_range: str, pfm: bool = True, preparer=None) -> None:
    """File mode: every input is checked before the model loads and before OUT is created."""
    import sys

    from dsm_infer.engine import StereoEngine, check_pair
    from dsm_infer.errors import ImageError
    from dsm_infer.io.imageio import read_image
    from dsm_infer.io.outputs import prepare_output_dir
    from dsm_infer.batch.pipeline import run_single

    for p in (left, right):
        if p.is_dir():
            raise ImageError(f"{p} is a folder but the other input is not: give two files or two folders")
    left_img, right_img = read_image(left), read_image(right)
    check_pair(left_img, right_img)
    prepared = None
    if preparer is not None:  # rectified (with --rectify) and row-checked, before the model loads
        prepared = prepare_first(preparer, left.name, left_img, right_img)
        left_img, right_img, depth = prepared.left, prepared.right, prepared.depth_config(depth)
    calibration = depth.calibration_for(left.stem)
    if calibration is not None:
        calibration.for_image(*left_img.shape[:2])  # a size mismatch fails here, before any work
    engine = StereoEngine(config)
    check_confidence(validity, engine.gives_confidence)
    prepare_output_dir(out)
    def show_tiles(done: int, total: int) -> None:
        # The tile count is known only once the input scale is (with --scale auto, after a coarse pass).
        if total > 1:
            click.echo(f"\r{left.name}: tile {done}/{total}", err=True, nl=done == total)

    results = []
    written = run_single(engine, left_img, right_img, out, left.stem, panel=panel,
                         on_tile=show_tiles if sys.stderr.isatty() else None, validity=validity, depth=depth,
                         paths=(left, right), on_result=results.append, color_range=color_range,
                         pfm=pfm, prepared=prepared)
    _log_result(engine, results[0], validity)
    if logger.isEnabledFor(logging.WARNING):
        click.echo(f"wrote {len(written)} files for {left.name} to {out} ({results[0].timings['total']:.2f} s "
                   f"inference, network input {describe_scale(results[0].scale)})", err=True)
    if report:
        write_report(out)


def _log_result(engine, result, validity: ValidityConfig) -> None:
    """What -v adds for one pair: the model, the scale, the time of each stage and the trusted share."""
    if not logger.isEnabledFor(logging.INFO):
        return
    logger.info("model %s (%d disparities) from %s on %s", engine.variant, engine.max_disparity,
                engine.config.resolved_model_dir, engine.backend.label)
    stages = ", ".join(f"{k} {v:.2f} s" for k, v in result.timings.items() if k != "total")
    logger.info("network input %s (scale %g input px per network px); %s; total %.2f s",
                describe_scale(result.scale), result.scale, stages, result.timings["total"])
    logger.info("trusted pixels: %.1f %% (%s)", 100.0 * float(result.validity(validity).mean()),
                validity.describe(lr_check=result.right_disparity is not None,
                                  confidence=result.confidence is not None))


def _infer_folders(config, left: Path, right: Path, out: Path, *, panel: bool, skip_existing: bool,
                   validity: ValidityConfig, depth: DepthConfig, report: bool, color_range: str, pfm: bool = True,
                   ray_config: RayConfig | None = None, preparer=None) -> None:
    """Folder mode (here, or on Ray with ``ray_config``): progress on stderr (a tty only), failed pairs
    reported and listed in OUT/failures.jsonl, exit 1 if any failed. The model (here) or the cluster (Ray)
    is reached before OUT is created."""
    import contextlib

    from dsm_infer.errors import ImageError
    from dsm_infer.batch.pipeline import FolderSummary, pair_folders

    pairs, only_left, only_right = pair_folders(left, right)
    for name in only_left:
        click.echo(f"warning: {name} has no right image in {right}", err=True)
    for name in only_right:
        click.echo(f"warning: {name} has no left image in {left}", err=True)
    if not pairs:
        raise ImageError(f"no image pairs with the same file name in {left} and {right}")
    summary = FolderSummary(unpaired_left=only_left, unpaired_right=only_right)
    if preparer is not None:
        check_first_size(preparer, pairs[0].left)
    options = dict(panel=panel, skip_existing=skip_existing, summary=summary, validity=validity, depth=depth,
                   color_range=color_range, pfm=pfm, preparer=preparer)
    if ray_config is None:
        from dsm_infer.engine import StereoEngine
        from dsm_infer.batch.pipeline import run_pairs

        engine = StereoEngine(config)
        check_confidence(validity, engine.gives_confidence)
        run = functools.partial(run_pairs, engine, pairs, out, **options)
        session = contextlib.nullcontext()
    else:
        from dsm_infer import contract as C
        from dsm_infer.classical.occlusion import check_fill_occlusions
        from dsm_infer.runtime.session import check_model_dir, declared_names

        check_model_dir(config.resolved_model_dir)
        # refused here, before a cluster starts, from what the refine graph declares (read only where asked)
        asked = config.refine and (config.fill_occlusions or validity.min_confidence is not None)
        refine_inputs, refine_outputs = (declared_names(config.resolved_model_dir / C.REFINE.filename) if asked
                                         else ((), ()))
        check_fill_occlusions(config.fill_occlusions and config.refine, refine_inputs)
        check_confidence(validity, C.CONFIDENCE in refine_outputs)
        from dsm_infer.batch.ray_batch import ray_session, run_pairs_on_ray

        run = functools.partial(run_pairs_on_ray, config, pairs, out, ray_config, **options)
        session = ray_session(ray_config.address)
    with session:
        _run_folders(run, pairs, out, summary, report=report)


def _run_folders(run, pairs, out: Path, summary, *, report: bool) -> None:
    """Create OUT, ``run(on_outcome=...)`` the pairs with a progress bar, write failures.jsonl, report."""
    import contextlib
    import sys

    from dsm_infer.batch.failures import write_failures
    from dsm_infer.io.outputs import prepare_output_dir

    prepare_output_dir(out)
    tty = sys.stderr.isatty()
    bar_cm = (click.progressbar(length=len(pairs), label="infer", file=sys.stderr) if tty
              else contextlib.nullcontext(None))
    with bar_cm as bar:
        def on_outcome(outcome):
            if outcome.status == "failed":
                click.echo(f"{chr(10) if tty else ''}failed: {outcome.name}: {outcome.error}", err=True)
            if bar is not None:
                bar.update(1)

        try:
            run(on_outcome=on_outcome)
        finally:
            write_failures(out, summary.failed)  # also after an interruption: what failed so far
    if logger.isEnabledFor(logging.WARNING):
        per_pair = summary.inference_seconds / max(summary.inferred, 1)
        click.echo(f"{plural(len(pairs), 'pair')}: {summary.done} written, {summary.skipped} skipped, "
                   f"{len(summary.failed)} failed, {summary.seconds:.1f} s "
                   f"({per_pair:.2f} s inference per pair) -> {out}", err=True)
    if report and summary.done + summary.skipped:
        write_report(out)
    if summary.failed:
        raise click.ClickException(f"{len(summary.failed)} of {plural(len(pairs), 'pair')} failed "
                                   f"(first: {summary.failed[0][0]}: {summary.failed[0][1]})")

