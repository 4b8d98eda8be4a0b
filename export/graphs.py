"""One thin wrapper module per ONNX graph, each with a fixed, single-typed output (dsm_infer.contract)."""

from __future__ import annotations

from torch import nn

from dsm_infer.contract import (CONFIDENCE, DISPARITY, LEFT, MATCHABILITY, REFINED, RIGHT, SCORE, SGBM, SGBM_RIGHT,
                                 SGBM_RIGHT_VALID, SGBM_VALID)
from models.net import DSMNet


class InitialGraph(nn.Module):
    """left, right (B, 3, H, W) raw BGR -> score (B, D/4, H/4, W/4)."""

    def __init__(self, net: DSMNet):
        super().__init__()
        self.net = net

    def forward(self, left, right):
        return self.net.score(left, right)


class MatchabilityGraph(nn.Module):
    """score [, left] -> disparity, matchability, uncertainty (expected |error| px = exp(log_scale)); the
    left image is an input only where the network uses it (convex upsampling)."""

    def __init__(self, net: DSMNet):
        super().__init__()
        self.net = net

    @property
    def inputs(self) -> tuple[str, ...]:
        return (SCORE, LEFT) if self.net.upsampler is not None else (SCORE,)

    def forward(self, score, left=None):
        disparity, m, s = self.net.matchability(score, left)
        return disparity, m, s.exp()


class RefineGraph(nn.Module):
    """left, disparity, matchability [, right] [, sgbm, sgbm_valid] [, sgbm_right, sgbm_right_valid] -> refined
    disparity [, confidence]; the right image is an input only where the network uses it (hypothesis selection, fine,
    fusion and re-match stages), SGBM's two maps only with the fusion stage, its right-view maps only with the
    occlusion refill; the confidence (sigmoid of the stage's logit, 0..1) only with the confidence
    stage. ``enlarged``: the refine stages of enlarged runs (``contract.REFINE_ENLARGED``: no re-match stage, the
    model's enlarged-run fusion and confidence where it has them)."""

    def __init__(self, net: DSMNet, enlarged: bool = False):
        super().__init__()
        self.net = net
        self.enlarged = enlarged

    @property
    def inputs(self) -> tuple[str, ...]:
        names = (LEFT, DISPARITY, MATCHABILITY) + ((RIGHT,) if self.net.refine_needs_right else ())
        return (names + ((SGBM, SGBM_VALID) if self.net.refine_needs_sgbm else ())
                + ((SGBM_RIGHT, SGBM_RIGHT_VALID) if self.net.refine_needs_sgbm_right else ()))

    @property
    def outputs(self) -> tuple[str, ...]:
        return (REFINED, CONFIDENCE) if self.net.confidence is not None else (REFINED,)

    def forward(self, left, disparity, matchability, right=None, sgbm=None, sgbm_valid=None, sgbm_right=None,
                sgbm_right_valid=None):
        out, confidence = self.net.refine_with_confidence(left, disparity, matchability, right, sgbm, sgbm_valid,
                                                          sgbm_right, sgbm_right_valid, enlarged=self.enlarged)
        # Keep every contract input in the graph (the exporter drops unused ones) for the ablation
        # variants whose refinement ignores some of them.
        if self.net.refinement is None:
            out = out + 0.0 * left[:, :1]
        if self.net.refinement is None or not self.net.cfg.refine_matchability:
            out = out + 0.0 * matchability
        rematch = None if self.enlarged else self.net.rematch
        if right is not None and all(s is None for s in (self.net.select, self.net.fine, rematch)):
            out = out + 0.0 * right[:, :1]  # the fusion stage alone reads SGBM's maps, not the right image
        return out if confidence is None else (out, confidence.sigmoid())
