"""Hold the disparity: a gradient path into the score volume that cannot move the soft-argmin means.

The matchability is the entropy of the distribution the disparity is the mean of (the paper), so a loss on the
matchability alone (the ranking loss, ``models.losses.ranking_loss``) also moves the disparity: stages 18-20 bought
ranking and paid disparity. :func:`hold_means` is the identity in the forward pass; in the backward pass it removes,
per pixel of the (B, D/4, h, w) score volume, the gradient's components along the directions in which the
soft-argmin means change (``dmu_k / dscore`` for each window k, made orthonormal), so a loss that reaches the score
only through it changes no pixel's disparity to first order (by its own gradient; the network's shared weights can
still carry an update elsewhere). Where the means' directions are degenerate (a one-hot distribution: dmu ~ 0) the
gradient passes unchanged, as nothing it does moves the mean there.
"""

from __future__ import annotations

import torch

from .volume_ops import softargmin_and_matchability, upsample_disparity_axis


def mean_directions(score: torch.Tensor, windows: tuple[int, ...]) -> torch.Tensor:
    """Per pixel, orthonormal directions spanning ``d mu_k / d score`` for each soft-argmin window k.

    Args:
        score: (B, L, h, w) score volume at 1/4 resolution (L = D/4 levels), the input of the matchability stage.
        windows: soft-argmin windows (``softargmin_and_matchability``; 0: the mean over all candidates).

    Returns:
        (len(windows), B, L, h, w), no gradient; a direction is zero where it adds nothing to the others.
    """
    with torch.enable_grad():
        s = score.detach().float().requires_grad_(True)
        full = upsample_disparity_axis(s)
        grads = []
        for k in windows:
            mu, _ = softargmin_and_matchability(full, k)
            grads.append(torch.autograd.grad(mu.sum(), s, retain_graph=True)[0])
    basis: list[torch.Tensor] = []
    for g in grads:  # Gram-Schmidt per pixel, over the level axis
        for q in basis:
            g = g - (g * q).sum(1, keepdim=True) * q
        norm = g.norm(dim=1, keepdim=True)
        scale = torch.where(norm > 1e-6 * (1 + norm.amax()), 1.0 / norm.clamp_min(1e-30), torch.zeros_like(norm))
        basis.append(g * scale)
    return torch.stack(basis)


class _Project(torch.autograd.Function):
    @staticmethod
    def forward(ctx, score: torch.Tensor, basis: torch.Tensor) -> torch.Tensor:
        ctx.save_for_backward(basis)
        return score.view_as(score)

    @staticmethod
    def backward(ctx, grad: torch.Tensor):
        (basis,) = ctx.saved_tensors
        for q in basis:
            grad = grad - (grad * q).sum(1, keepdim=True) * q
        return grad, None


def hold_means(score: torch.Tensor, windows: tuple[int, ...]) -> torch.Tensor:
    """``score`` unchanged, with its gradient projected off the soft-argmin means of ``windows`` (see the module)."""
    return _Project.apply(score, mean_directions(score, windows).to(score.dtype))
