"""Count the convolution FLOPs of one PyTorch forward pass with forward hooks.

FLOPs are 2 x multiply-accumulates of every ``Conv{1,2,3}d`` and ``ConvTranspose{1,2,3}d`` module (bias
adds, BatchNorm, activations, the cost volume, softmax/soft-argmin, upsampling and the CSPN propagation
are *not* counted: they are memory-bound and small in FLOPs, but not always in time). This is the usual
"GFLOPs" convention of stereo papers, which count MACs of the convolutions.
"""

from __future__ import annotations

import math
from contextlib import contextmanager
from typing import Iterator

import torch
from torch import nn

_CONV = (nn.Conv1d, nn.Conv2d, nn.Conv3d)
_DECONV = (nn.ConvTranspose1d, nn.ConvTranspose2d, nn.ConvTranspose3d)


def conv_macs(module: nn.Module, inp: torch.Tensor, out: torch.Tensor) -> int:
    """Multiply-accumulates of one convolution call.

    Args:
        module: a ``Conv*d`` or ``ConvTranspose*d`` module.
        inp: its input (B, C_in, *spatial).
        out: its output (B, C_out, *spatial').

    Returns:
        MACs: for a convolution every output element needs C_in / groups x prod(kernel) of them; for a
        transposed convolution every *input* element is scattered into C_out / groups x prod(kernel).
    """
    k = math.prod(module.kernel_size)
    if isinstance(module, _DECONV):
        return inp.numel() * (module.out_channels // module.groups) * k
    return out.numel() * (module.in_channels // module.groups) * k


@contextmanager
def count_conv_flops(model: nn.Module) -> Iterator[dict[str, int]]:
    """Context manager: while active, every conv call inside ``model`` adds its FLOPs to the yielded dict.

    Example::

        with count_conv_flops(net) as counter:
            net(left, right)
        gflops = counter["flops"] / 1e9

    Args:
        model: the network.

    Yields:
        ``{"flops": int, "calls": int, "by_type": {type name: flops}}``, filled in as the model runs.
    """
    counter: dict = {"flops": 0, "calls": 0, "by_type": {}}

    def hook(module: nn.Module, args: tuple, out: torch.Tensor) -> None:
        flops = 2 * conv_macs(module, args[0], out)
        counter["flops"] += flops
        counter["calls"] += 1
        name = type(module).__name__
        counter["by_type"][name] = counter["by_type"].get(name, 0) + flops

    handles = [m.register_forward_hook(hook) for m in model.modules() if isinstance(m, _CONV + _DECONV)]
    try:
        yield counter
    finally:
        for h in handles:
            h.remove()
