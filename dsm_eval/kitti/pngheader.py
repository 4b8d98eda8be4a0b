"""Read a PNG's IHDR (size, bit depth, colour type) without decoding it.

The KITTI evaluators accept a result only if libpng reports colour type gray and bit depth 16
(``imageFormat(file, png::color_type_gray, 16, w, h)``). Decoders such as OpenCV convert on the fly
(palette to BGR, gray+alpha to 2 channels), so the header is the exact way to check what the server sees.
"""

from __future__ import annotations

import os
import struct
from dataclasses import dataclass

from dsm_infer.errors import ImageError

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
#: PNG colour types (IHDR byte 9) by name.
COLOR_TYPES = {0: "gray", 2: "rgb", 3: "palette", 4: "gray+alpha", 6: "rgba"}
GRAY = 0


@dataclass(frozen=True)
class PngInfo:
    """The IHDR fields of a PNG.

    Attributes:
        width: in px.
        height: in px.
        bit_depth: bits per sample (1, 2, 4, 8 or 16).
        color_type: 0 gray, 2 rgb, 3 palette, 4 gray+alpha, 6 rgba.
    """

    width: int
    height: int
    bit_depth: int
    color_type: int

    @property
    def color_name(self) -> str:
        """Readable colour type, e.g. ``"gray"``."""
        return COLOR_TYPES.get(self.color_type, f"type {self.color_type}")

    @property
    def is_kitti_disparity(self) -> bool:
        """1-channel gray, 16 bit: what the KITTI evaluators accept."""
        return self.color_type == GRAY and self.bit_depth == 16


def parse_png_header(data: bytes, name: str = "<bytes>") -> PngInfo:
    """Parse the first 29 bytes of a PNG (signature and IHDR chunk).

    Args:
        data: at least the first 29 bytes of the file.
        name: used in error messages.

    Raises:
        ImageError: not a PNG, or a truncated/invalid header.
    """
    if len(data) < 8 or data[:8] != PNG_SIGNATURE:
        raise ImageError(f"{name}: not a PNG file")
    if len(data) < 29 or data[12:16] != b"IHDR":
        raise ImageError(f"{name}: truncated or invalid PNG header")
    width, height, bit_depth, color_type = struct.unpack(">IIBB", data[16:26])
    return PngInfo(width=width, height=height, bit_depth=bit_depth, color_type=color_type)


def read_png_header(path: str | os.PathLike) -> PngInfo:
    """Read the header of the PNG at ``path``.

    Raises:
        ImageError: missing, unreadable, or not a PNG.
    """
    try:
        with open(path, "rb") as f:
            data = f.read(29)
    except OSError as exc:
        raise ImageError(f"{path}: {exc.strerror or exc}") from exc
    return parse_png_header(data, str(path))


def png_size(path: str | os.PathLike) -> tuple[int, int]:
    """(height, width) of a PNG file, from its header (no decoding).

    Raises:
        ImageError: missing, or not a PNG.
    """
    info = read_png_header(path)
    return info.height, info.width
