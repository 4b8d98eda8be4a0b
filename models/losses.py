"""DSM losses (paper Eq. 4): L = L1(initial) + L_joint + L1(refined), masked to 0 < d_gt < D.

L_joint is the Laplacian negative log-likelihood |d_hat - d_gt| * exp(-s) + s, s = log b (the paper's
Eq. 3 drops the minus sign; log 2 is dropped). The error inside it is not detached, as in the authors' code.
An optional ranking term (not in the paper) trains the matchability to order pixels as their errors do.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

from .confidence import ConfidenceStage
from .config import LossConfig
from .net import DSMOutput


def gt_mask(gt: torch.Tensor, max_disparity: int, valid: torch.Tensor | None = None) -> torch.Tensor:
    """Pixels that count: 0 < gt < max_disparity, and ``valid`` where given."""
    mask = (gt > 0) & (gt < max_disparity)
    return mask if valid is None else mask & valid.bool()


def laplacian_nll(error: torch.Tensor, log_scale: torch.Tensor) -> torch.Tensor:
    """Elementwise |e| * exp(-s) + s: minimal at s = log|e|."""
    return error.abs() * torch.exp(-log_scale) + log_scale


def ranking_loss(matchability: torch.Tensor, unmatchable: torch.Tensor, mask: torch.Tensor, temperature: float,
                 pairs: int = 4096) -> torch.Tensor:
    """Pairwise logistic ranking loss: the mean of softplus((M_u - M_g) / T) over ``pairs`` random pairs, per
    image, of an unmatchable pixel u and a matchable pixel g (both in ``mask``), averaged over the images that
    have both kinds.

    A smooth surrogate of the area under the ROC curve of "M separates the unmatchable pixels from the rest",
    which is what the bad-k sparsification AUC rewards: it depends only on the order of M, so it leaves the
    entropy's scale free. Zero (with a gradient path) when no image has both kinds.
    """
    losses = []
    for m, u, k in zip(matchability.flatten(1), unmatchable.flatten(1), mask.flatten(1), strict=True):
        bad, good = torch.nonzero(k & u).squeeze(1), torch.nonzero(k & ~u).squeeze(1)
        if len(bad) and len(good):
            i = bad[torch.randint(len(bad), (pairs,), device=m.device)]
            j = good[torch.randint(len(good), (pairs,), device=m.device)]
            losses.append(F.softplus((m[i] - m[j]) / temperature).mean())
    return torch.stack(losses).mean() if losses else matchability.sum() * 0.0


def dsm_loss(out: DSMOutput, gt: torch.Tensor, valid: torch.Tensor | None, max_disparity: int,
             cfg: LossConfig = LossConfig(), noc: torch.Tensor | None = None) -> dict[str, torch.Tensor]:
    """Loss terms, means over the masked pixels (zero when no pixel is masked in).

    Args:
        out: network output (each (B, 1, H, W)).
        gt: (B, 1, H, W) ground-truth disparity.
        valid: (B, 1, H, W) bool or None.
        max_disparity: D.
        cfg: term weights.
        noc: (B, 1, H, W) bool, the pixels the right camera sees too, or None; with ``cfg.occluded`` > 0 the
            refined L1 of the other masked pixels (left-only: occluded, or left of the right view) counts
            ``1 + cfg.occluded`` times; with ``cfg.rank`` > 0 the ranking loss counts those pixels unmatchable.

    Returns:
        ``total``, ``initial``, ``joint``, ``refined``, ``rank`` (:func:`ranking_loss` of the matchability with
        the pixels whose refined error exceeds ``cfg.rank_threshold``, or left-only ones, as unmatchable; 0 when
        ``cfg.rank`` is 0; of ``out.held_matchability`` where the network made one) and ``epe`` (refined, no
        gradient), ``confidence`` (the confidence stage's cross-entropy where the network has the stage, else 0).
    """
    mask = gt_mask(gt, max_disparity, valid)
    n = mask.sum().clamp(min=1)

    def masked_mean(x):
        return torch.where(mask, x, torch.zeros_like(x)).sum() / n

    gt0 = torch.where(mask, gt, torch.zeros_like(gt))
    e_init = (out.initial.float() - gt0).abs()
    e_ref = (out.refined.float() - gt0).abs()
    terms = {
        "initial": masked_mean(e_init),
        "joint": masked_mean(laplacian_nll(e_init, out.log_scale.float())),
        "refined": masked_mean(e_ref),
    }
    refined_weighted = terms["refined"]
    if cfg.occluded and noc is not None:
        refined_weighted = refined_weighted + cfg.occluded * masked_mean(torch.where(noc, 0.0, e_ref))
    terms["rank"] = torch.zeros(())
    if cfg.rank:
        unmatchable = e_ref.detach() > cfg.rank_threshold
        if noc is not None:
            unmatchable = unmatchable | ~noc
        ranked = out.matchability if out.held_matchability is None else out.held_matchability
        terms["rank"] = ranking_loss(ranked.float(), unmatchable, mask, cfg.rank_temperature)
    terms["confidence"] = torch.zeros(())
    if out.confidence_logit is not None:
        terms["confidence"] = ConfidenceStage.loss(out.confidence_logit.float(), out.refined.detach().float(), gt0,
                                                   mask)
    total = (cfg.initial * terms["initial"] + cfg.joint * terms["joint"] + cfg.refined * refined_weighted
             + cfg.rank * terms["rank"] + cfg.confidence * terms["confidence"])
    return {"total": total, **terms, "epe": terms["refined"].detach()}
