"""Command-line helpers shared by the benchmark scripts (``accuracy.py``, ``run.py``)."""

from __future__ import annotations

import argparse
import logging
import sys
from typing import Callable

#: The model's smallest input side, px.
MIN_SIDE_PX = 32


def size_type(example: str) -> Callable[[str], tuple[int, int]]:
    """An argparse ``type`` reading ``HEIGHTxWIDTH``; ``example`` (e.g. ``"384x768"``) is quoted in errors."""

    def parse_size(text: str) -> tuple[int, int]:
        try:
            h, w = (int(v) for v in text.lower().split("x"))
        except ValueError as exc:
            raise argparse.ArgumentTypeError(f"size must be HEIGHTxWIDTH, e.g. {example}, got {text!r}") from exc
        if h < MIN_SIDE_PX or w < MIN_SIDE_PX:
            raise argparse.ArgumentTypeError(f"size {text} is below the model's {MIN_SIDE_PX} px minimum")
        return h, w

    parse_size.__doc__ = f"``\"{example}\"`` -> ({', '.join(example.split('x'))}), i.e. HEIGHTxWIDTH."
    return parse_size


def setup_logging(verbose: bool) -> None:
    """Log bare messages to stderr: progress (INFO) with ``-v``, else warnings only."""
    logging.basicConfig(level=logging.INFO if verbose else logging.WARNING, format="%(message)s",
                        stream=sys.stderr)
