"""Training recipes: a TOML file (Python's ``tomllib``) whose keys are :class:`~models.train_config.TrainConfig`
field names, e.g. ``models/recipes/stage1_photo.toml``. ``dsm train --recipe FILE`` reads one; options
given explicitly on the command line override it. Torch-free.
"""

from __future__ import annotations

import dataclasses
import os
import tomllib
import types
import typing
from pathlib import Path
from typing import Any

from .train_config import TrainConfig, TrainConfigError

#: A TOML value's Python types accepted for a field's type (an int is a valid float).
_ACCEPTS: dict[type, tuple[type, ...]] = {float: (int, float), int: (int,), str: (str,), bool: (bool,),
                                          tuple: (list,)}


def _field_type(hint) -> tuple[type, bool]:
    """(base type, whether None is allowed) of a field's type hint."""
    optional = False
    if isinstance(hint, types.UnionType) or typing.get_origin(hint) is typing.Union:
        args = typing.get_args(hint)
        optional = type(None) in args
        hint = next(a for a in args if a is not type(None))
    return typing.get_origin(hint) or hint, optional


def read_recipe(path: str | os.PathLike) -> dict[str, Any]:
    """The settings of a recipe file, checked against the TrainConfig fields and their types.

    Returns:
        Field name -> value (TOML arrays as tuples).

    Raises:
        TrainConfigError: unreadable TOML, an unknown key, or a value of the wrong type (one line each).
    """
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise TrainConfigError(f"{path}: cannot read recipe ({exc.strerror or exc})") from exc
    except tomllib.TOMLDecodeError as exc:
        raise TrainConfigError(f"{path}: not valid TOML ({exc})") from exc
    hints = typing.get_type_hints(TrainConfig)
    unknown = sorted(set(data) - set(hints))
    if unknown:
        raise TrainConfigError(f"{path}: unknown recipe key{'s' if len(unknown) > 1 else ''} "
                               f"{', '.join(unknown)} (keys are TrainConfig fields, as in 'dsm train --help')")
    out: dict[str, Any] = {}
    for key, value in data.items():
        base, _ = _field_type(hints[key])
        ok = _ACCEPTS.get(base, (base,))
        if not isinstance(value, ok) or (base is not bool and isinstance(value, bool)):
            raise TrainConfigError(f"{path}: {key} = {value!r}: expected {base.__name__}")
        out[key] = tuple(value) if isinstance(value, list) else float(value) if base is float else value
    return out


def train_config(recipe: str | os.PathLike | None = None, **overrides: Any) -> TrainConfig:
    """The TrainConfig of a recipe file (or the defaults), with ``overrides`` on top.

    Raises:
        TrainConfigError: a bad recipe, or a resulting configuration that is not valid.
    """
    settings = read_recipe(recipe) if recipe is not None else {}
    settings.update(overrides)
    return dataclasses.replace(TrainConfig(), **settings) if settings else TrainConfig()
