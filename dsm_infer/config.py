"""Engine configuration: one frozen dataclass, the single place where the engine's defaults live.

``cli.py`` builds its engine options from :class:`EngineConfig`: type from the type hint, default from the
field, help (and the option's name where it differs) from the field's ``metadata``, so a default is
changed here and nowhere else. Fields without ``help`` metadata are not command-line options.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path

from .errors import ConfigError, DistributedError, DsmError

#: Where a packaged model lives when ``model_dir`` is left at None.
DEFAULT_MODEL_DIR = Path(__file__).resolve().parent / "weights"
#: Values of ``EngineConfig.provider`` and ``EngineConfig.precision`` (see :mod:`dsm_infer.runtime.providers`).
PROVIDERS = ("auto", "cpu", "openvino")
PRECISIONS = ("auto", "fp32", "bf16", "int8")


class ScaleError(DsmError, ValueError):
    """A scale that is not ``auto``, an enlargement ``Nx`` or a positive number."""


_SCALE_FORMS = "'auto', an enlargement such as '2x' or '0.5x', or a positive number of input px per network px"


def parse_scale(value: str | float) -> float | None:
    """The input scale ``S`` (input px per network px): ``"auto"`` -> None; ``"2x"`` (the network sees the pair
    enlarged 2 times) -> 0.5; ``"0.5x"`` (half size) -> 2.0; a plain number is ``S`` itself (``"0.5"`` -> 0.5,
    enlarged 2x; kept for scripts that pass it).

    Raises:
        ScaleError: anything else.
    """
    text = value.strip().lower() if isinstance(value, str) else value
    if text == "auto":
        return None
    enlarge = isinstance(text, str) and text.endswith("x")
    try:
        s = float(text[:-1] if enlarge else text)
    except (TypeError, ValueError):
        raise ScaleError(f"scale must be {_SCALE_FORMS}, got {value!r}") from None
    if not math.isfinite(s) or s <= 0:
        raise ScaleError(f"scale must be {_SCALE_FORMS}, got {value!r}")
    return 1.0 / s if enlarge else s


def describe_scale(scale: float) -> str:
    """How a scale reads to a user, as the enlargement the network saw: 0.5 -> ``"enlarged 2x"``, 1 ->
    ``"as given"``, 2 -> ``"shrunk to 0.5x"``."""
    if math.isclose(scale, 1.0):
        return "as given"
    return f"enlarged {1 / scale:.3g}x" if scale < 1 else f"shrunk to {1 / scale:.3g}x"


@dataclass(frozen=True)
class EngineConfig:
    """How the engine loads and runs the three graphs.

    Attributes:
        model_dir: folder with ``initial.onnx``, ``matchability.onnx`` and ``refine.onnx``; None means the
            packaged ``dsm_infer/weights/``.
        refine: run the CSPN refinement graph; off, the final disparity is the initial soft-argmin one.
        threads: onnxruntime intra-op threads, and OpenCV's for the SGBM candidate of a model with the fusion
            stage (set around that call only); 0 lets onnxruntime choose, and then ``OMP_NUM_THREADS`` is honoured
            when it is set (OpenCV keeps its own setting).
        providers: onnxruntime execution providers in order of preference; None picks the available ones
            in the order of ``session.PREFERRED_PROVIDERS``.
        tile_pixels: a cap on the tile area in pixels on top of ``max_memory`` (0: no cap; tiles are as large
            as the memory budget allows). Images whose padded area exceeds the tile area are processed in
            equal-shape tiles, which bounds peak memory (the matchability graph holds a D x H x W
            volume). Measured with dsm-light (D = 192): peak RSS 1.7 GB for an untiled 384x1248 window
            (KITTI), 3.8 GB with 1 MPix tiles (a 3840x2160 pair in 12 tiles of 672x1536); with the
            default dsm-fast 0.5 GB and 1.1 GB (``bench/results/speed_default.json``); lower it to
            bound memory further, at the cost of more overlap work (1.5x the pixels at 4K with 1 MPix,
            2x with 0.5 MPix).
        scale: "auto", an enlargement "Nx" ("2x": the network sees the pair at twice its size, "0.5x": at
            half size) or a plain number of input pixels per network pixel, S = 1 / N ("0.5" = "2x"; see
            :mod:`dsm_infer.runtime.scaling` and :func:`parse_scale`).
        auto_max_pixels: with ``scale="auto"``, the largest network input in pixels (bounds the time of
            the enlarged pass; a 741x500 pair enlarged 2x is 1.5 MPix).
        tile_margin: context in px kept on every side of the output a tile contributes, on top of the
            max disparity on the left: the receptive field of the 3D UNet and of the refinement. Measured on a procedural pair with disparities up to 164 px
            (``tests/test_tiling_seams.py``): 64 px leaves seams of up to 3 px (17 px on the example pair
            at 80 kPix tiles), 128 px stays within 0.05 px of the untiled result.
        tile_ramp: width in px of the linear blending ramps where neighbouring tiles overlap.
        provider: ``auto``, ``cpu`` or ``openvino`` (:mod:`dsm_infer.runtime.providers`; a missing provider falls
            back to ``cpu`` with one warning line).
        precision: ``auto``, ``fp32``, ``bf16`` or ``int8`` (bf16 and int8 need ``openvino``; int8 a model
            folder with int8 graphs, ``dsm export --int8``).
        max_memory: peak memory budget of a prediction in MB (the process's resident memory included):
            tiles are as large as fit it, from the model's memory per padded pixel (graph metadata, or
            measured at load); an image whose smallest tile cannot fit raises ``MemoryBudgetError``.
        fill_occlusions: feed the refine graph SGBM's right-view disparity, against which a model with the
            occlusion refill (``models/occlusion.py``) checks its disparity and refills the pixels it contradicts;
            off, the graph is fed "nothing known" there (validity 0) and gives what it gave before the refill
            existed, without the SGBM pass (stage 30b: the refill is better disparity, a worse ranking).
        lr_check: also run the mirrored pair (right view as the left one) for the right view's disparity,
            ``StereoResult.right_disparity``; the trusted-pixel mask then applies the left-right check
            (:mod:`dsm_infer.geometry.validity`). Twice the inference time.
        cpu_mem_arena: onnxruntime's CPU memory arena; off because it grows over repeated calls
            (see ``session.make_session``), at a cost of a few % to ~20 % of the initial graph's time
            (dsm-fast at 375x1242: 1.18 s and 1.1 GB peak with it, 1.38 s and 0.5 GB without).
    """

    model_dir: Path | None = field(default=None, metadata={
        "flag": "--model", "default_text": "the packaged model",
        "help": "Model folder with initial/matchability/refine.onnx."})
    refine: bool = field(default=True, metadata={
        "help": "Run the CSPN refinement (off: the initial soft-argmin disparity)."})
    threads: int = field(default=0, metadata={
        "min": 0, "help": "onnxruntime threads, and OpenCV's for the SGBM candidate (0: their own choice, or "
                          "OMP_NUM_THREADS for onnxruntime)."})
    providers: tuple[str, ...] | None = None
    provider: str = field(default="auto", metadata={
        "choices": PROVIDERS,
        "help": "Runtime: openvino (OpenVINO's own runtime), cpu (onnxruntime's CPU provider), or auto "
                "(openvino where installed, else cpu)."})
    precision: str = field(default="auto", metadata={
        "choices": PRECISIONS,
        "help": "Arithmetic (bf16 and int8 need openvino): auto (bf16 on AMX / AVX-512-BF16 CPUs, else int8 "
                "where the model has int8 graphs, else fp32), fp32, bf16, int8."})
    max_memory: int = field(default=2_560, metadata={
        "min": 256, "help": "Memory budget in MB: the tile size is derived from it and the model's measured "
                            "memory per pixel."})
    tile_pixels: int = field(default=0, metadata={
        "min": 0, "help": "Largest tile in pixels (0: as large as --max-memory allows)."})
    scale: str = field(default="auto", metadata={
        "parse": parse_scale, "metavar": "auto|Nx",
        "help": "Size the network sees the pair at: 'auto' (a coarse pass picks it from the scene's "
                "disparities: small pairs run enlarged up to 2x, wide-disparity ones shrunk), or an enlargement: "
                "2x (twice the size), 1x (as given), 0.5x (half size). A plain number is the older form, input "
                "px per network px (0.5 = 2x, 2 = 0.5x)."})
    auto_max_pixels: int = field(default=2_000_000, metadata={
        "min": 1, "help": "With --scale auto, the network sees at most this many pixels."})
    lr_check: bool = field(default=False, metadata={
        "help": "Left-right check: a second pass on the mirrored pair; pixels whose right-view disparity "
                "disagrees (occlusions, mismatches) are not trusted (S_valid.png, depth; see "
                "--max-lr-difference, --invalid-zero). Twice the time."})
    fill_occlusions: bool = field(default=False, metadata={
        "help": "Check the disparity against SGBM's right-view disparity and refill the pixels it contradicts "
                "(the left-only pixels beside foreground edges, which take the occluder's depth), inside the "
                "refine graph, so the confidence describes the refilled value. Motorcycle: bad-2 9.4 -> 8.7 % "
                "as given, 7.6 -> 7.1 % with --scale auto; one more SGBM pass; the confidence then ranks the "
                "errors left less well against the optimal (docs/engine.md). Needs a model with the refill "
                "(the default has it)."})
    tile_margin: int = 128
    tile_ramp: int = 32
    cpu_mem_arena: bool = False

    def __post_init__(self) -> None:
        if self.threads < 0:
            raise ValueError(f"threads must be >= 0, got {self.threads}")
        if self.tile_pixels < 0:
            raise ValueError(f"tile_pixels must be >= 0 (0: from max_memory), got {self.tile_pixels}")
        parse_scale(self.scale)
        if self.auto_max_pixels <= 0:
            raise ValueError(f"auto_max_pixels must be positive, got {self.auto_max_pixels}")
        if self.provider not in PROVIDERS:
            raise ConfigError(f"provider must be one of {', '.join(PROVIDERS)}, got {self.provider!r}")
        if self.precision not in PRECISIONS:
            raise ConfigError(f"precision must be one of {', '.join(PRECISIONS)}, got {self.precision!r}")
        if self.provider == "cpu" and self.precision in ("bf16", "int8"):
            raise ConfigError(f"precision {self.precision} needs provider openvino (onnxruntime's CPU provider "
                              "is fp32)")
        if self.max_memory <= 0:
            raise ConfigError(f"max_memory must be positive (MB), got {self.max_memory}")
        if self.tile_margin < 0 or self.tile_ramp < 1:
            raise ValueError("tile_margin must be >= 0 and tile_ramp >= 1")
        if self.model_dir is not None and not isinstance(self.model_dir, Path):
            object.__setattr__(self, "model_dir", Path(self.model_dir))

    @property
    def resolved_model_dir(self) -> Path:
        """The model folder actually used (the packaged one when ``model_dir`` is None)."""
        return DEFAULT_MODEL_DIR if self.model_dir is None else self.model_dir

    def fingerprint(self) -> str:
        """What makes two runs' outputs interchangeable (e.g. for resuming a KITTI submission)."""
        return (f"model={self.resolved_model_dir.resolve()} refine={self.refine} scale={self.scale} "
                f"auto_max_pixels={self.auto_max_pixels} tile_pixels={self.tile_pixels} "
                f"provider={self.provider} precision={self.precision} max_memory={self.max_memory} "
                f"tile_margin={self.tile_margin} tile_ramp={self.tile_ramp}"
                + (" lr_check" if self.lr_check else "") + (" fill_occlusions" if self.fill_occlusions else ""))

    @classmethod
    def default(cls, name: str):
        """Default value of field ``name`` (what the CLI shows and uses when an option is left out)."""
        for f in dataclasses.fields(cls):
            if f.name == name:
                return f.default
        raise KeyError(name)


#: ``--ray`` without an address: a local Ray instance started for the run (and stopped after it).
LOCAL = "local"


@dataclass(frozen=True)
class RayConfig:
    """Where and how wide a Ray run goes.

    Attributes:
        address: ``local`` (start a Ray instance on this machine for the run), ``auto`` (the cluster this
            machine belongs to, e.g. after ``ray start``), ``ray://HOST:PORT`` (Ray Client) or ``HOST:PORT``.
        workers: actors in the pool; None: the cluster's CPUs divided by the threads per actor.
    """

    address: str = field(default=LOCAL, metadata={
        "help": "local (a Ray started for the run), auto (the cluster of this machine), ray://HOST:PORT or "
                "HOST:PORT."})
    workers: int | None = field(default=None, metadata={
        "min": 1, "default_text": "cluster CPUs / threads",
        "help": "Ray actors, each with one model (--threads onnxruntime threads each)."})

    def check(self) -> None:
        """Raises:
            DistributedError: the address is none of the accepted forms."""
        a = self.address
        if a in (LOCAL, "auto") or a.startswith("ray://") or _host_port(a):
            return
        raise DistributedError(f"--ray {a!r}: give local, auto, ray://HOST:PORT or HOST:PORT "
                               "(put --ray after the two folders)")


def _host_port(address: str) -> bool:
    host, _, port = address.rpartition(":")
    return bool(host) and port.isdigit()
