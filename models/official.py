"""Load the authors' published checkpoint (jzhangbs/DSM, SceneFlow "unet") into our ``dsm`` variant.

The checkpoint is ``{'global_step': int, 'state_dict': {...}}`` saved from ``nn.DataParallel`` (every key
starts with ``module.``), 744 entries (OFFICIAL_ARCH §7, Appendix A). Our module names are cleaner than the
authors'; :func:`official_key_map` maps every one of our keys to exactly one of theirs. The UNet stage
names follow the authors' naming counter (§2.3): ``prefix + scale + '_' + idx``, where idx counts stages
across bottom, encoder and decoder, and scale doubles after each bottom/encoder stage and halves after
each decoder stage, so e.g. the first 2D decoder stage is called ``2d64_6`` although it runs at 1/16.
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

import torch

from .checkpoint import CheckpointError, torch_load
from .config import DSMConfig, UNetConfig
from .net import DSMNet

__all__ = ["CheckpointError", "load_official_state_dict", "official_key", "official_key_map",
           "read_official_checkpoint", "torch_load"]


def stage_names(cfg: UNetConfig) -> tuple[list[str], list[str], list[str]]:
    """The authors' names of the bottom, encoder and decoder stages of a UNet."""
    idx, scale = 0, cfg.initial_scale
    out: tuple[list[str], list[str], list[str]] = ([], [], [])
    for group, count, grow in ((0, len(cfg.bottom), True), (1, len(cfg.filters), True),
                               (2, len(cfg.filters) - 1, False)):
        for _ in range(count):
            out[group].append(f"{cfg.prefix}{scale}_{idx}")
            idx += 1
            scale = scale * 2 if grow else scale // 2
    return out


_SUBNETS = {"features": "uni_net", "regularizer": "reg_net", "uncertainty": "uncert_net",
            "refinement.kernel": "refine_net"}
_LAYER = [  # (our pattern, their replacement), applied after the sub-net and stage prefixes
    (r"^stem\.conv\.", "init_conv.0."), (r"^stem\.bn\.", "init_conv.1."),
    (r"^head\.", "final_conv."),  # feature/3D head and the CSPN kernel head
    (r"^up\.conv\.", "final_deconv.0."), (r"^up\.bn\.", "final_deconv.1."),
    (r"^(conv[12])\.conv\.", r"\1.0."), (r"^(conv[12])\.bn\.", r"\1.1."),
]
_BLOCK = [(r"\.shortcut\.conv\.", ".downsample.0."), (r"\.shortcut\.bn\.", ".downsample.1.")]


def _unet_cfg(cfg: DSMConfig, subnet: str) -> UNetConfig:
    return {"uni_net": cfg.feature_unet, "reg_net": cfg.reg_unet, "refine_net": cfg.refine_unet}[subnet]


def official_key(cfg: DSMConfig, key: str) -> str:
    """The authors' checkpoint key (with ``module.``) for one of our state_dict keys."""
    for ours, theirs in _SUBNETS.items():
        if key.startswith(ours + "."):
            rest, subnet = key[len(ours) + 1:], theirs
            break
    else:
        raise KeyError(f"no official counterpart for {key!r}")
    m = re.match(r"^unet\.(bottom|encoder|decoder)\.(\d+)\.(.*)$", rest)
    if m:
        bottom, enc, dec = stage_names(_unet_cfg(cfg, subnet))
        group, i, tail = m.group(1), int(m.group(2)), m.group(3)
        name = {"bottom": bottom, "encoder": enc, "decoder": dec}[group][i]
        container = {"bottom": "bottom_blocks", "encoder": "enc_blocks", "decoder": "dec_blocks"}[group]
        if group == "decoder":
            tail = re.sub(r"^up\.", "0.", tail)
            tail = re.sub(r"^fuse\.", "1.", tail)
            tail = re.sub(r"^blocks\.", "2.", tail)
        rest = f"unet.{container}.{name}.{tail}"
    else:
        for pat, rep in _LAYER:
            rest, n = re.subn(pat, rep, rest)
            if n:
                break
    for pat, rep in _BLOCK:
        rest = re.sub(pat, rep, rest)
    return f"module.{subnet}.{rest}"


def official_key_map(model: DSMNet) -> dict[str, str]:
    """Our key -> the authors' key, for every entry of ``model.state_dict()``."""
    return {k: official_key(model.cfg, k) for k in model.state_dict()}


def read_official_checkpoint(path: str | os.PathLike) -> dict[str, torch.Tensor]:
    """Read the authors' checkpoint: a file, or their save directory (``record`` JSON + ``<step>.tar``).

    Raises:
        CheckpointError: missing, unreadable, or not a state dict.
    """
    path = Path(path)
    if path.is_dir():
        record = path / "record"
        if record.is_file():
            try:
                step = json.loads(record.read_text())[-1]
            except (ValueError, IndexError, TypeError) as exc:
                raise CheckpointError(f"{record}: not the authors' record file ({exc})") from exc
            path = path / f"{step}.tar"
        else:
            tars = sorted(path.glob("*.tar"))
            if len(tars) != 1:
                raise CheckpointError(f"{path}: expected a 'record' file or exactly one <step>.tar")
            path = tars[0]
    obj = torch_load(path)
    sd = obj.get("state_dict", obj) if isinstance(obj, dict) else None
    if not isinstance(sd, dict) or not all(isinstance(v, torch.Tensor) for v in sd.values()):
        raise CheckpointError(f"{path}: no state_dict of tensors in the checkpoint")
    return sd


def load_official_state_dict(model: DSMNet, official: dict[str, torch.Tensor]) -> None:
    """Copy the authors' tensors into ``model``, every key mapped explicitly and every shape checked.

    Raises:
        CheckpointError: naming the first missing key, unexpected key or shape mismatch.
    """
    official = {(k if k.startswith("module.") else "module." + k): v for k, v in official.items()}
    mapping = official_key_map(model)
    ours = model.state_dict()
    new = {}
    for key, theirs in mapping.items():
        if theirs not in official:
            raise CheckpointError(f"checkpoint lacks {theirs!r} (for {key}); is it the 'unet' base model?")
        t = official[theirs]
        if tuple(t.shape) != tuple(ours[key].shape):
            raise CheckpointError(f"shape mismatch at {theirs!r}: checkpoint {tuple(t.shape)}, "
                                  f"model {tuple(ours[key].shape)}")
        new[key] = t.to(ours[key].dtype)
    extra = sorted(set(official) - set(mapping.values()))
    if extra:
        raise CheckpointError(f"unexpected key in checkpoint: {extra[0]!r} ({len(extra)} in all)")
    model.load_state_dict(new, strict=True)
