"""Build the named variants of :mod:`models.variants` as networks with the authors' initialisation."""

from __future__ import annotations

import dataclasses

from .config import DSMConfig
from .init import init_weights
from .net import DSMNet
from .variants import DEFAULT_VARIANT, VARIANTS, get_config, variant_of

__all__ = ["DEFAULT_VARIANT", "VARIANTS", "build_model", "get_config", "variant_of"]


def build_model(name_or_cfg: str | DSMConfig, **overrides) -> DSMNet:
    """Build a variant with the authors' initialisation."""
    cfg = get_config(name_or_cfg, **overrides) if isinstance(name_or_cfg, str) else \
        dataclasses.replace(name_or_cfg, **overrides)
    model = DSMNet(cfg)
    init_weights(model)
    return model
