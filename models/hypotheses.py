"""Hypothesis selection at full resolution: a stage of ours after the CSPN (not in the paper).

The network matches at 1/4 resolution and regularises at 1/8, and the CSPN only diffuses what it is given, so
near a depth step the output blends foreground and background over several pixels, and a gap narrower than a
few pixels (the background between spokes) keeps the foreground's disparity. The right value is often close
by: on the other side of the step. So each pixel gets candidates, the disparity ``d`` itself and its local
maximum and minimum over a few windows (the nearest foreground and background values), and each candidate is
checked at full resolution: the right image sampled at ``x - c`` against the left image. A small CNN reads the
left image, the checks and the candidates' offsets from ``d`` and returns a weight ``a_k`` in (-1, 1) (a tanh) per
candidate besides ``d``; the output is ``d + sum_k a_k (c_k - d)``, clamped to the candidates' range (so it stays within the local
range of ``d``).

It starts as the identity: the last conv is zero, so every ``a_k`` = 0. A network without the stage, loaded into
one with it, gives its own output, and a run that trains only this stage (``train_modules``) starts from that
network's scores. The weights are tanh of the conv, whose slope is 1 at 0: each gets the gradient ``(c_k - d) dL/dout``
from the first step (unbounded linear weights grew to hundreds within 100 steps and stuck at the clamp). Two starts that looked natural learned nothing (measured on the test's step scenes, 150-600 steps): a
softmax over the candidates with the keep logit at +8 (the others' gradients fall under Adam's epsilon), and a
uniform softmax behind a [0, 1] gate at 0 (the gate's gradient, the uniform mixture's offset, is zero by
symmetry on a blurred step, so the gate only ever went below 0, where the clamp stops it).
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

#: Candidate offsets enter the CNN divided by this (px).
OFFSET_SCALE = 16.0


def candidates(disparity: torch.Tensor, windows: tuple[int, ...]) -> torch.Tensor:
    """(B, 1, H, W) -> (B, 1 + 2 len(windows), H, W): d, then max and min of d over each odd square window."""
    out = [disparity]
    for w in windows:
        out.append(_max_square(disparity, w))
        out.append(-_max_square(-disparity, w))
    return torch.cat(out, dim=1)


def _max_square(x: torch.Tensor, w: int) -> torch.Tensor:
    """Max over the w x w window around each pixel (edges: over the part inside the image), as a row max then
    a column max: 2w comparisons per pixel instead of w^2 (windows 5, 17 and 33 on a 4 x 256 x 512 batch:
    8.6 s -> 1.6 s here, both while a training run shared the 2 cores)."""
    x = F.max_pool2d(x, (1, w), stride=1, padding=(0, w // 2))
    return F.max_pool2d(x, (w, 1), stride=1, padding=(w // 2, 0))


def sample_right(right: torch.Tensor, disparity: torch.Tensor) -> torch.Tensor:
    """The right image at (y, x - d): linear along x, edge values beyond the image.

    Args:
        right: (B, C, H, W).
        disparity: (B, K, H, W) px, one map per candidate.

    Returns:
        (B, K, C, H, W).
    """
    b, c, h, w = right.shape
    k = disparity.shape[1]
    x = torch.arange(w, dtype=disparity.dtype, device=disparity.device).view(1, 1, 1, w)
    src = (x - disparity).clamp(0, w - 1)
    x0 = src.floor()
    frac = (src - x0).unsqueeze(2)
    i0 = x0.long()
    i1 = (i0 + 1).clamp(max=w - 1)
    r = right.unsqueeze(1).expand(b, k, c, h, w)
    v0 = torch.gather(r, 4, i0.unsqueeze(2).expand(b, k, c, h, w))
    v1 = torch.gather(r, 4, i1.unsqueeze(2).expand(b, k, c, h, w))
    return v0 + frac * (v1 - v0)


class HypothesisSelect(nn.Module):
    """Args: windows: odd window sizes of the max / min candidates; width: the CNN's channels."""

    def __init__(self, windows: tuple[int, ...], width: int = 16):
        super().__init__()
        if not windows or any(w < 3 or w % 2 == 0 for w in windows):
            raise ValueError(f"select windows must be odd sizes >= 3, got {windows!r}")
        self.windows = tuple(windows)
        k = 1 + 2 * len(self.windows)
        layers: list[nn.Module] = []
        cin = 3 + 2 * k  # left image, one check and one offset per candidate
        for dilation in (1, 2, 4, 1):
            layers += [nn.Conv2d(cin, width, 3, padding=dilation, dilation=dilation), nn.LeakyReLU(0.2)]
            cin = width
        self.body = nn.Sequential(*layers)
        self.head = nn.Conv2d(width, k - 1, 3, padding=1)  # one weight per candidate besides d
        nn.init.zeros_(self.head.weight)
        nn.init.zeros_(self.head.bias)

    def weights(self, left_norm, right_norm, disparity) -> tuple[torch.Tensor, torch.Tensor]:
        """The candidates (B, K, H, W), d first, and the weights of the others (B, K - 1, H, W)."""
        cand = candidates(disparity, self.windows)
        check = (sample_right(right_norm, cand) - left_norm.unsqueeze(1)).abs().mean(dim=2)
        x = torch.cat([left_norm, check, (cand - disparity) / OFFSET_SCALE], dim=1)
        return cand, torch.tanh(self.head(self.body(x)))

    def forward(self, left_norm, right_norm, disparity):
        """Args: left_norm, right_norm (B, 3, H, W) normalised images; disparity (B, 1, H, W) px.
        Returns the selected disparity (B, 1, H, W), fp32."""
        # fp32 even under bf16 autocast: the weighted sum of candidates tens of px apart needs the mantissa.
        with torch.autocast(device_type=disparity.device.type, enabled=False):
            d = disparity.float()
            cand, a = self.weights(left_norm.float(), right_norm.float(), d)
            out = d + (a * (cand[:, 1:] - d)).sum(dim=1, keepdim=True)
            lo, hi = cand.min(dim=1, keepdim=True)[0], cand.max(dim=1, keepdim=True)[0]
            return torch.minimum(torch.maximum(out, lo), hi)
