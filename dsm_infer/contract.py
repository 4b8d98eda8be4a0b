"""The graph contract: the single source of truth shared by ``export/`` (writer) and ``dsm_infer/`` (reader).

The DSM network (Zhang et al., "Learning Stereo Matchability in Disparity Regression Networks", ICPR 2020)
is exported as three ONNX graphs. No full-resolution D x H x W volume ever crosses a graph boundary:

``initial``       left, right (B, 3, H, W) raw BGR 0..255  ->  score (B, D/4, H/4, W/4)
                  features, cost volume and 3D regularisation; the score volume is 1/64 of the
                  full-resolution probability volume.
``matchability``  score [, left]  ->  disparity, matchability, uncertainty (each (B, 1, H, W))
                  trilinear x4 upsampling, softmax, soft-argmin, entropy and the uncertainty head,
                  computed in one pass so the full-resolution volume lives only inside this graph.
                  A model with learned (convex) upsampling also takes the left image, to place edges.
``refine``        left, disparity, matchability [, right] [, sgbm, sgbm_valid] [, sgbm_right, sgbm_right_valid]
                  ->  refined [, confidence]
                  (each (B, 1, H, W)) matchability-aware CSPN (kernel UNet + 24 propagation steps). A model with
                  hypothesis selection, a fine or a re-match stage also takes the right image. A model with a fusion
                  stage (models/fusion.py) also takes SGBM's disparity, its holes filled, and SGBM's own
                  validity (1 kept, 0 not), which the engine computes with ``dsm_infer.classical.candidate``
                  (range from the initial disparity) and the graph chooses from per pixel. A model with the
                  occlusion refill (models/occlusion.py) also takes SGBM's right-view disparity and its validity
                  (``dsm_infer.classical.occlusion``), against which it checks its disparity and refills the pixels
                  it contradicts. A model with a confidence stage (models/confidence.py) also outputs the
                  confidence of the refined disparity.

Disparity is in pixels of the input resolution, for the left view, positive: a left pixel at column x
matches the right pixel at column x - d. Matchability is the paper's M = sum_d P_d log P_d (<= 0, higher
is more matchable; the negative Shannon entropy in nats). Uncertainty is the Laplacian scale b = exp(s) of
the uncertainty head, i.e. the expected absolute error of the initial disparity in pixels. Confidence (optional)
is the probability, in [0, 1], that the refined disparity is within ``CONFIDENCE_TAU_PX`` of the truth, as the
confidence stage learned it (higher is more confident).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

FORMAT_VERSION = 1
OPSET = 17

#: Input height and width must be multiples of this (five stride-2 stages in the feature UNet).
STRIDE = 32
#: Resolution of the feature maps and the cost volume relative to the input.
FEATURE_STRIDE = 4

#: Colour order of the images fed to the graphs, and their value range. Normalisation happens inside the
#: graphs (as the authors' data loader did it: BGR, x/256, ImageNet mean/std in BGR order, std + 1e-8).
COLOR_ORDER = "BGR"
INPUT_RANGE = (0.0, 255.0)
NORM_DIVISOR = 256.0
NORM_MEAN_BGR = (0.406, 0.456, 0.485)
NORM_STD_BGR = (0.225, 0.224, 0.229)
NORM_EPS = 1e-8

#: Rows of context the engine gives the matchability graph above and below each horizontal strip it runs
#: the graph on (onnxruntime's CPU provider, where the graph's full-resolution volume would otherwise set a
#: window's memory): a multiple of STRIDE, so strips keep the feature grid's phase. The strips' outputs equal
#: the whole window's where the graph's vertical reach (``META_MATCH_REACH``) is at most this.
MATCH_HALO = 32

#: Refined disparity is clamped to this range (the authors' code clamps to [0, 256]).
REFINED_CLAMP = (0.0, 256.0)

# Tensor names.
LEFT = "left"
RIGHT = "right"
SCORE = "score"
DISPARITY = "disparity"
MATCHABILITY = "matchability"
UNCERTAINTY = "uncertainty"
REFINED = "refined"
SGBM = "sgbm"
SGBM_VALID = "sgbm_valid"
SGBM_RIGHT = "sgbm_right"
SGBM_RIGHT_VALID = "sgbm_right_valid"
CONFIDENCE = "confidence"
#: The error bound (px) the refine graph's ``confidence`` is the probability of staying within.
CONFIDENCE_TAU_PX = 2.0


@dataclass(frozen=True)
class GraphSpec:
    """Names of one graph's inputs and outputs; ``optional_inputs`` are inputs a graph may declare (the
    engine feeds them where it does), ``optional_outputs`` outputs it may declare (the engine reads them where it
    does)."""

    name: str
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    optional_inputs: tuple[str, ...] = ()
    optional_outputs: tuple[str, ...] = ()

    @property
    def filename(self) -> str:
        return f"{self.name}.onnx"


INITIAL = GraphSpec("initial", (LEFT, RIGHT), (SCORE,))
MATCH = GraphSpec("matchability", (SCORE,), (DISPARITY, MATCHABILITY, UNCERTAINTY), optional_inputs=(LEFT,))
REFINE = GraphSpec("refine", (LEFT, DISPARITY, MATCHABILITY), (REFINED,),
                   optional_inputs=(RIGHT, SGBM, SGBM_VALID, SGBM_RIGHT, SGBM_RIGHT_VALID), optional_outputs=(CONFIDENCE,))
GRAPHS: tuple[GraphSpec, ...] = (INITIAL, MATCH, REFINE)
#: Optional: the refine graph the engine runs on a pass over an enlarged pair (scale < 1) where the model folder has
#: it, the same tensors as ``refine``: the default model's without its re-match stage, which at 2x reads no more than
#: the CSPN and the fusion already give and costs a third of the graph (docs/experiments/stages.md, stage 36).
REFINE_ENLARGED = GraphSpec("refine_enlarged", REFINE.inputs, REFINE.outputs, REFINE.optional_inputs,
                            REFINE.optional_outputs)
OPTIONAL_GRAPHS: tuple[GraphSpec, ...] = (REFINE_ENLARGED,)

#: Rank of every tensor; all are float32 with dims (batch, channels, [depth,] height, width).
RANKS = {LEFT: 4, RIGHT: 4, SCORE: 4, DISPARITY: 4, MATCHABILITY: 4, UNCERTAINTY: 4, REFINED: 4, SGBM: 4,
         SGBM_VALID: 4, SGBM_RIGHT: 4, SGBM_RIGHT_VALID: 4, CONFIDENCE: 4}
#: Static channel counts (the score volume's channel dim is max_disparity / FEATURE_STRIDE).
CHANNELS = {LEFT: 3, RIGHT: 3, DISPARITY: 1, MATCHABILITY: 1, UNCERTAINTY: 1, REFINED: 1, SGBM: 1, SGBM_VALID: 1,
            SGBM_RIGHT: 1, SGBM_RIGHT_VALID: 1, CONFIDENCE: 1}
#: Spatial stride of each tensor relative to the input image.
SPATIAL_STRIDE = {LEFT: 1, RIGHT: 1, SCORE: FEATURE_STRIDE, DISPARITY: 1, MATCHABILITY: 1,
                  UNCERTAINTY: 1, REFINED: 1, SGBM: 1, SGBM_VALID: 1, SGBM_RIGHT: 1, SGBM_RIGHT_VALID: 1, CONFIDENCE: 1}

# Metadata keys stored in every graph's ``metadata_props``.
META_FORMAT_VERSION = "dsm.format_version"
META_GRAPH = "dsm.graph"
META_VARIANT = "dsm.variant"
META_MAX_DISPARITY = "dsm.max_disparity"
META_STRIDE = "dsm.stride"
META_COLOR_ORDER = "dsm.color_order"
META_INPUT_RANGE = "dsm.input_range"
META_NORMALISATION = "dsm.normalisation"
META_REFINE_ITERATIONS = "dsm.refine_iterations"
#: Optional: the soft-argmin window the matchability graph was built with (0: all candidates).
META_SOFTARGMIN_WINDOW = "dsm.softargmin_window"
#: Optional: the finest input scale ``--scale auto`` picks for this model (``dsm_infer.runtime.scaling``; input px
#: per network px, 0.5 = enlarged 2x): a model whose precision does not need an enlarged input records 1. Absent:
#: ``scaling.MIN_SCALE``.
META_AUTO_MIN_SCALE = "dsm.auto_min_scale"
#: Optional: "1" where the matchability graph low-passes its 1/4 matchability map (no 8-px grid), else "0".
META_MATCHABILITY_LOWPASS = "dsm.matchability_lowpass"
#: Optional: the sub-bin (pixel-locking) table the matchability graph adds to its disparity, comma-separated px
#: (``models.subbin``), "" where there is none.
META_SUBBIN_TABLE = "dsm.subbin_table"
#: Optional (written by ``export/`` on the initial graph): JSON ``{backend label: {"bytes_per_px", "fixed_bytes",
#: "phases"}}``, the peak memory of one run of the three graphs on a window of h x w padded pixels is about
#: ``fixed_bytes + bytes_per_px * h * w`` (measured at export, see ``dsm_infer.runtime.memory``); ``phases`` (optional)
#: holds the same two numbers for ``other``, ``held`` and ``match``, the strip mode's phases.
META_MEMORY = "dsm.memory"
#: Optional (written by ``export/`` on the matchability graph): rows, either side, over which one input row
#: (of the score volume, at full resolution, or of the left image) can change the graph's outputs, measured
#: with random weights (``export.reach``). The engine splits the graph into strips only where it is known and
#: at most ``MATCH_HALO``.
META_MATCH_REACH = "dsm.matchability_reach"
REQUIRED_META = (META_FORMAT_VERSION, META_GRAPH, META_VARIANT, META_MAX_DISPARITY, META_STRIDE,
                 META_COLOR_ORDER)


def normalisation_string() -> str:
    """Human-readable record of the in-graph normalisation, stored as metadata."""
    return (f"(x/{NORM_DIVISOR:g} - mean_bgr{NORM_MEAN_BGR}) / (std_bgr{NORM_STD_BGR} + {NORM_EPS:g})")


def max_entropy(max_disparity: int) -> float:
    """Largest possible entropy (uniform distribution over ``max_disparity`` bins), in nats."""
    return math.log(max_disparity)
