"""Fusion stage: a per-pixel choice between the network's refined disparity and SGBM's (ours, not the paper's).

Why (docs/experiments/stages.md, stage 25): the network matches at 1/4 resolution, so at the input's own scale it
loses full-range matches at fine structures (spokes, bars; it is then off by > 6 px, beyond any local re-match),
while SGBM, matching at full resolution, is more precise on the pixels its own checks keep (Motorcycle 6.3 against
9.6 % bad-2; the generated sharp photo pairs 8.9 against 11.8 %). Four learned local stages after the CSPN gained
nothing; a classical candidate did, on the generated held-out pairs and the real check alike, because SGBM's errors
do not depend on the training domain.

A small full-resolution CNN (dilations 1, 2, 4, 8, 1) reads both disparities, SGBM's validity, their difference, the
matchability and the grey image (and, with ``zncc``, each candidate's matching evidence: the 7x7 grey ZNCC of the left
window with the right one at that disparity, and their difference; stage 26b) and gives a logit per pixel. Training blends ``d + sigmoid(logit) (d_sgbm - d)``
(and a cross-entropy of the logit towards the candidate within 1 px of the truth where exactly one is); evaluation
and the exported graph take SGBM's value where the logit is positive, the network's elsewhere (a hard choice,
better than the blend on every held-out set: no value between two surfaces). The re-match stage follows.

SGBM's maps come from :func:`dsm_infer.classical.candidate.candidate` (the engine's function), on the range the
network's initial disparity sets.
"""

from __future__ import annotations

import torch
from torch import nn

from .fine import MATCHABILITY_SCALE
from .rematch import zncc_scores

#: Disparities enter the CNN divided by this, their difference clipped to +-DIFF_CLIP px and divided by DIFF_SCALE.
DISPARITY_SCALE = 64.0
DIFF_CLIP = 16.0
DIFF_SCALE = 8.0
#: The head's initial bias: sigmoid(-2) = 0.12, so an untrained stage mostly keeps the network's disparity.
INITIAL_BIAS = -2.0
DILATIONS = (1, 2, 4, 8, 1)
#: Side of the ZNCC windows of the ``zncc`` evidence (px).
ZNCC_WINDOW = 7


def dilated_body(cin: int, width: int) -> nn.Sequential:
    """The full-resolution CNN of the fusion and confidence stages: a 3x3 convolution at each of :data:`DILATIONS`
    (``cin`` -> ``width`` -> ... ``width`` channels), each followed by LeakyReLU(0.1)."""
    layers: list[nn.Module] = []
    for dil in DILATIONS:
        layers += [nn.Conv2d(cin, width, 3, padding=dil, dilation=dil), nn.LeakyReLU(0.1)]
        cin = width
    return nn.Sequential(*layers)


def zero_head(width: int, bias: float) -> nn.Conv2d:
    """A 3x3 convolution ``width`` -> 1 channel with zero weights and a constant bias: the stage starts at one logit
    everywhere."""
    head = nn.Conv2d(width, 1, 3, padding=1)
    nn.init.zeros_(head.weight)
    nn.init.constant_(head.bias, bias)
    return head


def candidate_maps(grey, disparity, sgbm, sgbm_valid, matchability) -> list[torch.Tensor]:
    """The stage's first six input maps: both disparities, SGBM's validity, their clipped difference, the
    matchability and the grey image (each (B, 1, H, W), scaled as the CNN reads them)."""
    diff = (sgbm - disparity).clamp(-DIFF_CLIP, DIFF_CLIP) / DIFF_SCALE
    return [disparity / DISPARITY_SCALE, sgbm / DISPARITY_SCALE, sgbm_valid, diff, matchability / MATCHABILITY_SCALE,
            grey]


class FusionStage(nn.Module):
    """Args: width: the CNN's channels; zncc: also read each candidate's ZNCC (then ``right_norm`` is needed)."""

    def __init__(self, width: int = 8, zncc: bool = False):
        super().__init__()
        if width < 4:
            raise ValueError(f"fusion stage: width >= 4, got {width}")
        self.zncc = zncc
        self.body = dilated_body(9 if zncc else 6, width)
        self.head = zero_head(width, INITIAL_BIAS)

    def logit(self, left_norm, disparity, sgbm, sgbm_valid, matchability, right_norm=None) -> torch.Tensor:
        """(B, 1, H, W): positive where SGBM's value is the better one."""
        grey = left_norm.mean(dim=1, keepdim=True)
        maps = candidate_maps(grey, disparity, sgbm, sgbm_valid, matchability)
        if self.zncc:
            if right_norm is None:
                raise ValueError("fusion stage with zncc: the right image is needed")
            rg = right_norm.mean(dim=1, keepdim=True)
            z = torch.cat([zncc_scores(grey, rg, x, (0.0,), ZNCC_WINDOW) for x in (disparity, sgbm)], dim=1)
            maps += [z, z[:, 1:] - z[:, :1]]
        return self.head(self.body(torch.cat(maps, dim=1)))

    def forward(self, left_norm, disparity, sgbm, sgbm_valid, matchability, right_norm=None, with_logit=False):
        """Args: left_norm (B, 3, H, W) normalised image; disparity, sgbm (B, 1, H, W) px; sgbm_valid (B, 1, H, W) 0/1;
        matchability (B, 1, H, W) nats; right_norm (B, 3, H, W), needed with ``zncc``. Returns (B, 1, H, W) px: the
        blend in training mode, the hard choice else; with ``with_logit`` also the logit (the confidence stage's
        input)."""
        with torch.autocast(device_type=disparity.device.type, enabled=False):
            d, ds = disparity.float(), sgbm.float()
            z = self.logit(left_norm.float(), d, ds, sgbm_valid.float(), matchability.float(),
                           None if right_norm is None else right_norm.float())
            out = d + torch.sigmoid(z) * (ds - d) if self.training else torch.where(z > 0, ds, d)
            return (out, z) if with_logit else out
