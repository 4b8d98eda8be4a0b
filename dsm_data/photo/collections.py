"""Openly licensed photograph collections used as left views of the photo-based training pairs.

Every photograph is an ordinary single photo (no stereo dataset, no views of Middlebury, KITTI or ETH3D).
They come from Debian packages (desktop backgrounds; the package's ``copyright`` file is the licence
record) and from scikit-image's bundled sample photos. Nothing here is committed to the repository:
``python -m dsm_data.photo.fetch`` downloads the packages with ``apt-get download`` at set-up time and
copies the listed files into the cache (see :mod:`dsm_data.photo.fetch`).

Only photographs are listed: the packages also hold illustrations, logos and flat graphics, which were
left out by looking at each file once (the lists below are that choice, fixed so every machine trains on
the same set). scikit-image's stereo pair (``motorcycle_*``) is never used: it is a check, not training
data.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Collection:
    """One source of photographs.

    Attributes:
        name: folder name in the cache.
        source: ``debian:<package>`` or ``skimage``.
        licence: the licence(s) of the listed files, as the source's copyright record states them.
        files: paths inside the package (``debian:``) or scikit-image data file names (``skimage``).
    """

    name: str
    source: str
    licence: str
    files: tuple[str, ...]

    @property
    def package(self) -> str | None:
        return self.source.split(":", 1)[1] if self.source.startswith("debian:") else None


_PLASMA = "usr/share/wallpapers/{}/contents/images/{}"
_MATE = "usr/share/backgrounds/mate/nature/{}.jpg"

COLLECTIONS: tuple[Collection, ...] = (
    Collection(
        "plasma-workspace-wallpapers", "debian:plasma-workspace-wallpapers",
        "GPL-2+ (KDE Visual Design Group; /usr/share/doc/plasma-workspace-wallpapers/copyright)",
        tuple(_PLASMA.format(n, f) for n, f in (
            ("BytheWater", "1920x1080.jpg"), ("ColdRipple", "1920x1080.jpg"), ("ColorfulCups", "2560x1600.jpg"),
            ("EveningGlow", "1920x1080.jpg"), ("FallenLeaf", "1920x1080.jpg"), ("Grey", "1920x1080.jpg"),
            ("Kite", "1920x1080.jpg"), ("OneStandsOut", "1920x1080.jpg"), ("Path", "1920x1080.jpg"),
            ("Volna", "5120x2880.jpg"), ("summer_1am", "1920x1080.jpg")))),
    Collection(
        "mate-backgrounds", "debian:mate-backgrounds",
        "GPL-2+ (per-file authors in /usr/share/doc/mate-backgrounds/copyright)",
        tuple(_MATE.format(n) for n in (
            "Aqua", "Blinds", "Dune", "FreshFlower", "Garden", "GreenMeadow", "LadyBird", "RainDrops", "Storm",
            "TwoWings", "Wood", "YellowFlower"))),
    Collection(
        "lomiri-wallpapers-16.04", "debian:lomiri-wallpapers-16.04",
        "CC-BY-4.0, CC-BY-SA-4.0 or CC0-1.0 per file (/usr/share/doc/lomiri-wallpapers-16.04/copyright)",
        tuple(f"usr/share/backgrounds/{n}.jpg" for n in (
            "Bridge_by_Sander_Klootwijk", "Dragonfly_by_Bolly", "Picture_0B_by_freespace",
            "Picture_1A_by_freespace", "Wine_by_Jakkub_Mede", "aitzgorri_by_Aitzol_Berasategi",
            "free_by_Peter_Nerlich", "friends_by_Aitzol_Berasategi", "greentock_by_Peter_Nerlich",
            "life_by_Aitzol_Berasategi", "picosdeeuropa_by_Aitzol_Berasategi", "seeding_by_Clements_Engelhardt",
            "sunset_by_Aitzol_Berasategi", "umang_by_Abhishek_Mudgal"))),
    Collection(
        "lomiri-wallpapers-20.04", "debian:lomiri-wallpapers-20.04",
        "CC-BY-SA-4.0 (/usr/share/doc/lomiri-wallpapers-20.04/copyright)",
        ("usr/share/backgrounds/Kleiber_by_Lukas_Baubkus.jpg",)),
    Collection(
        "skimage", "skimage",
        "public domain or CC0 (each function's docstring in skimage.data)",
        ("astronaut.png", "chelsea.png", "coffee.png", "rocket.jpg", "camera.png", "coins.png", "brick.png",
         "grass.png", "gravel.png")),
)

#: Files that must never be used as training data, whatever a collection lists (real stereo views).
FORBIDDEN_NAMES = ("motorcycle_left.png", "motorcycle_right.png", "motorcycle_disp.npz")


def collection_names() -> tuple[str, ...]:
    return tuple(c.name for c in COLLECTIONS)
