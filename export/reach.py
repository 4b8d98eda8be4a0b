"""How far, vertically, one input row of the matchability graph reaches into its outputs.

The engine may run the matchability graph on horizontal strips of a window, each with
``contract.MATCH_HALO`` rows of context above and below, and keep only the strips' inner rows; that equals
one run on the whole window exactly where no input row moves an output row more than the halo away. The
reach is a property of the architecture (convolution sizes, upsampling), not of trained values, so it is
measured on a copy of the network with random weights (every branch active): perturb one row of the score
volume, then one row of the left image, and see which output rows change.
"""

from __future__ import annotations

import copy

import torch

from dsm_infer import contract as C
from models.init import randomize
from models.net import DSMNet

from .graphs import MatchabilityGraph

#: Probe window (full-resolution rows x columns); the reach must stay well inside half its height.
PROBE_HW = (256, 64)


def _changed_rows(a: tuple[torch.Tensor, ...], b: tuple[torch.Tensor, ...]) -> torch.Tensor:
    diff = torch.stack([(x - y).abs().amax(dim=(0, 1, 3)) for x, y in zip(a, b)]).amax(dim=0)
    return torch.nonzero(diff > 1e-6).flatten()


@torch.no_grad()
def matchability_reach(net: DSMNet, seed: int = 0) -> int:
    """Rows, either side, over which one row of the matchability graph's inputs changes its outputs.

    Args:
        net: the network (not modified: a copy gets random weights).
        seed: seed of the random weights and probe inputs.

    Returns:
        The reach in full-resolution rows; ``PROBE_HW[0] // 2`` where it reaches the probe's border
        (treat as unbounded).
    """
    probe = copy.deepcopy(net).float().eval()
    randomize(probe, seed=seed)
    graph = MatchabilityGraph(probe).eval()
    g = torch.Generator().manual_seed(seed)
    h, w = PROBE_HW
    score = torch.randn(1, probe.cfg.max_disparity // C.FEATURE_STRIDE, h // C.FEATURE_STRIDE,
                        w // C.FEATURE_STRIDE, generator=g) * 3.0
    left = torch.rand(1, 3, h, w, generator=g) * 255.0
    uses_left = C.LEFT in graph.inputs

    def run(s: torch.Tensor, l: torch.Tensor) -> tuple[torch.Tensor, ...]:
        return graph(s, l) if uses_left else graph(s)

    base = run(score, left)
    row = h // 2  # a multiple of FEATURE_STRIDE: score row row // 4 covers full-resolution rows row..row+3
    bumped = score.clone()
    bumped[:, :, row // C.FEATURE_STRIDE] += torch.randn(bumped.shape[1], bumped.shape[3], generator=g) * 3.0
    rows = _changed_rows(run(bumped, left), base)
    reach = 0
    if len(rows):
        reach = max(row - int(rows.min()), int(rows.max()) - (row + C.FEATURE_STRIDE - 1))
    if uses_left:
        flipped = left.clone()
        flipped[:, :, row] = 255.0 - flipped[:, :, row]
        rows = _changed_rows(run(score, flipped), base)
        if len(rows):
            reach = max(reach, row - int(rows.min()), int(rows.max()) - row)
    return min(max(reach, 0), h // 2)
