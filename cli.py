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


# ---- engine side: infer ---------------------------------------------------------------------------


# ---- training and evaluation ----------------------------------------------------------------------


# ---- KITTI ----------------------------------------------------------------------------------------


if __name__ == "__main__":
    main()
