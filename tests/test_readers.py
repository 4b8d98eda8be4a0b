"""Dataset readers on tiny trees written in each dataset's exact native layout (numpy + OpenCV only)."""

from __future__ import annotations

import zlib
from pathlib import Path

import cv2
import numpy as np
import pytest

from dsm_data.procedural import ProceduralConfig, generate_pair, split_seeds, write_procedural_split
from dsm_data.readers import detect_kind, open_dataset, open_sceneflow, parse_middlebury_calib
from dsm_infer.errors import DatasetError, InputMismatchError

H, W = 12, 20

CALIB = """cam0=[3997.684 0 1176.728; 0 3997.684 1011.728; 0 0 1]
cam1=[3997.684 0 1307.839; 0 3997.684 1011.728; 0 0 1]
doffs=131.111
baseline=193.001
width=20
height=12
ndisp=280
isint=0
vmin=31
vmax=257
dyavg=0.918
dymax=1.516
"""


def _image(seed: int, h: int = H, w: int = W) -> np.ndarray:
    return np.random.default_rng(seed).integers(0, 256, (h, w, 3), dtype=np.uint8)


def _gt(seed: int, h: int = H, w: int = W) -> np.ndarray:
    """A disparity map that differs row to row, so a missing or double flip is caught."""
    rows = np.arange(h, dtype=np.float32)[:, None] * 3.0
    return rows + np.random.default_rng(seed).uniform(1, 60, (h, w)).astype(np.float32)


def _png(path: Path, img: np.ndarray) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    assert cv2.imwrite(str(path), img)


def _pfm_bottom_up(path: Path, d: np.ndarray) -> None:
    """Write a PFM by hand, the way the dataset tools do: rows bottom to top, little-endian."""
    path.parent.mkdir(parents=True, exist_ok=True)
    header = f"Pf\n{d.shape[1]} {d.shape[0]}\n-1.0\n".encode()
    path.write_bytes(header + np.flipud(d).astype("<f4").tobytes())


def _kitti_png(path: Path, d: np.ndarray, valid: np.ndarray) -> None:
    """KITTI disparity PNG: uint16 round(d * 256), 0 where there is no ground truth."""
    _png(path, np.where(valid, np.round(d * 256), 0).astype(np.uint16))


# ---- SceneFlow ------------------------------------------------------------------------------------


def _sceneflow_sequence(root: Path, rel: str, frames: list[str], render_pass: str = "cleanpass") -> dict:
    gts = {}
    for i, frame in enumerate(frames):
        seed = zlib.crc32(f"{rel}/{frame}".encode()) % 1000
        _png(root / f"frames_{render_pass}" / rel / "left" / f"{frame}.png", _image(seed))
        _png(root / f"frames_{render_pass}" / rel / "right" / f"{frame}.png", _image(seed + 1))
        gts[frame] = _gt(seed)
        _pfm_bottom_up(root / "disparity" / rel / "left" / f"{frame}.pfm", gts[frame])
        _pfm_bottom_up(root / "disparity" / rel / "right" / f"{frame}.pfm", gts[frame] + 1)  # never used
    return gts


def test_flyingthings3d_train_test_layout(tmp_path):
    gts = _sceneflow_sequence(tmp_path, "TRAIN/A/0000", ["0006", "0007"])
    _sceneflow_sequence(tmp_path, "TRAIN/B/0003", ["0006"])
    _sceneflow_sequence(tmp_path, "TEST/C/0134", ["0008"])
    assert detect_kind(tmp_path) == "sceneflow"
    ds = open_dataset(tmp_path)
    assert ds.kind == "sceneflow" and len(ds) == 3
    assert ds.names == ["TRAIN/A/0000/0006", "TRAIN/A/0000/0007", "TRAIN/B/0003/0006"]
    s = ds[1]
    np.testing.assert_array_equal(s.disparity, gts["0007"])  # PFM rows come back top row first
    assert s.valid.all() and s.noc is None
    np.testing.assert_array_equal(s.left, cv2.imread(str(ds.files[1].left)))
    test = open_dataset(tmp_path, split="testing")
    assert test.names == ["TEST/C/0134/0008"]


def test_sceneflow_prefers_finalpass_and_can_choose(tmp_path):
    _sceneflow_sequence(tmp_path, "TRAIN/A/0000", ["0006"], "cleanpass")
    _sceneflow_sequence(tmp_path, "TRAIN/A/0000", ["0006"], "finalpass")
    assert "frames_finalpass" in str(open_dataset(tmp_path).files[0].left)
    assert "frames_cleanpass" in str(open_sceneflow(tmp_path, render_pass="cleanpass").files[0].left)


def test_monkaa_and_driving_under_one_root(tmp_path):
    _sceneflow_sequence(tmp_path / "Monkaa", "a_rain_of_stones_x2", ["0000", "0001"])
    gts = _sceneflow_sequence(tmp_path / "Driving", "35mm_focallength/scene_forwards/fast", ["0001"])
    ds = open_dataset(tmp_path, kind="sceneflow")
    assert ds.names == ["Driving/35mm_focallength/scene_forwards/fast/0001",
                        "Monkaa/a_rain_of_stones_x2/0000", "Monkaa/a_rain_of_stones_x2/0001"]
    np.testing.assert_array_equal(ds[0].disparity, gts["0001"])
    assert len(open_dataset(tmp_path, split="testing")) == 0  # Monkaa and Driving are training data only


def test_sceneflow_archives_unpacked_side_by_side(tmp_path):
    # PSMNet's layout: <x>_frames_cleanpass/frames_cleanpass/..., <x>_disparity/disparity/...
    gts = _sceneflow_sequence(tmp_path / "scratch", "TRAIN/A/0000", ["0006"])
    (tmp_path / "flyingthings3d_frames_cleanpass").mkdir()
    (tmp_path / "flyingthings3d_disparity").mkdir()
    (tmp_path / "scratch/frames_cleanpass").rename(tmp_path / "flyingthings3d_frames_cleanpass/frames_cleanpass")
    (tmp_path / "scratch/disparity").rename(tmp_path / "flyingthings3d_disparity/disparity")
    (tmp_path / "scratch").rmdir()
    assert detect_kind(tmp_path) == "sceneflow"
    ds = open_dataset(tmp_path)
    assert ds.names == ["flyingthings3d/TRAIN/A/0000/0006"]
    np.testing.assert_array_equal(ds[0].disparity, gts["0006"])


def test_sceneflow_missing_right_or_gt_is_named(tmp_path):
    _sceneflow_sequence(tmp_path, "TRAIN/A/0000", ["0006", "0007"])
    (tmp_path / "frames_cleanpass/TRAIN/A/0000/right/0007.png").unlink()
    with pytest.raises(DatasetError, match=r"right images missing: .*0000/right/0007\.png"):
        open_dataset(tmp_path)
    _png(tmp_path / "frames_cleanpass/TRAIN/A/0000/right/0007.png", _image(0))
    (tmp_path / "disparity/TRAIN/A/0000/left/0006.pfm").unlink()
    with pytest.raises(DatasetError, match=r"disparity files .* missing: .*left/0006\.pfm"):
        open_dataset(tmp_path)


# ---- KITTI ----------------------------------------------------------------------------------------


def _kitti2015_tree(root: Path) -> dict:
    truth = {}
    for i in range(2):
        name = f"{i:06d}_10.png"
        d = _gt(i)
        valid = np.random.default_rng(i).uniform(size=d.shape) > 0.3
        noc = valid & (np.arange(W)[None, :] > 4)
        obj = np.where(np.arange(W)[None, :].repeat(H, 0) > 10, 1 + i, 0).astype(np.uint8)
        _png(root / "training/image_2" / name, _image(i))
        _png(root / "training/image_3" / name, _image(i + 10))
        _png(root / "training/image_2" / f"{i:06d}_11.png", _image(i))  # next frame: no GT, ignored
        _kitti_png(root / "training/disp_occ_0" / name, d, valid)
        _kitti_png(root / "training/disp_noc_0" / name, d, noc)
        _png(root / "training/obj_map" / name, obj)
        _png(root / "testing/image_2" / name, _image(i + 20))
        _png(root / "testing/image_3" / name, _image(i + 30))
        truth[name[:-4]] = (d, valid, noc, obj)
    return truth


def test_kitti2015_training_round_trip(tmp_path):
    truth = _kitti2015_tree(tmp_path)
    assert detect_kind(tmp_path) == "kitti2015"
    ds = open_dataset(tmp_path)
    assert ds.kind == "kitti2015" and ds.names == ["000000_10", "000001_10"]
    s = ds[1]
    d, valid, noc, obj = truth["000001_10"]
    np.testing.assert_array_equal(s.valid, valid)
    np.testing.assert_allclose(s.disparity[valid], np.round(d[valid] * 256) / 256, atol=1e-6)
    np.testing.assert_array_equal(s.noc, noc)
    np.testing.assert_array_equal(s.extra["obj_map"], obj)
    np.testing.assert_array_equal(s.left, _image(1))
    np.testing.assert_array_equal(s.right, _image(11))
    test = open_dataset(tmp_path, split="testing")
    assert len(test) == 2 and test[0].disparity is None and test[0].valid is None
    np.testing.assert_array_equal(test[0].left, _image(20))
    assert open_dataset(tmp_path, kind="kitti").kind == "kitti2015"
    # The split folder itself can be the root too.
    assert open_dataset(tmp_path / "training").names == ds.names


def test_kitti2015_missing_gt_is_named(tmp_path):
    _kitti2015_tree(tmp_path)
    (tmp_path / "training/disp_occ_0/000001_10.png").unlink()
    with pytest.raises(DatasetError, match=r"ground-truth files \(disp_occ_0/\) missing: .*000001_10\.png"):
        open_dataset(tmp_path, kind="kitti2015")


def test_kitti2015_16bit_left_image_is_converted(tmp_path):
    _kitti2015_tree(tmp_path)
    img16 = (np.arange(H * W * 3, dtype=np.uint16).reshape(H, W, 3) * 97)
    _png(tmp_path / "training/image_2/000000_10.png", img16)
    left = open_dataset(tmp_path)[0].left
    assert left.dtype == np.uint8 and left.shape == (H, W, 3)
    np.testing.assert_allclose(left.astype(float), img16 / 257.0, atol=0.51)


@pytest.mark.parametrize("colour", [True, False])
def test_kitti2012_colour_or_grayscale(tmp_path, colour):
    d = _gt(3)
    valid = d > 20
    gray = _image(3)[:, :, 0]
    left_dir, right_dir = ("colored_0", "colored_1") if colour else ("image_0", "image_1")
    _png(tmp_path / "training" / left_dir / "000000_10.png", _image(3) if colour else gray)
    _png(tmp_path / "training" / right_dir / "000000_10.png", _image(4) if colour else gray)
    _kitti_png(tmp_path / "training/disp_occ/000000_10.png", d, valid)
    _kitti_png(tmp_path / "training/disp_noc/000000_10.png", d, valid & (d > 30))
    assert detect_kind(tmp_path) == "kitti2012"
    s = open_dataset(tmp_path)[0]
    assert s.name == "000000_10" and s.left.shape == (H, W, 3) and s.left.dtype == np.uint8
    if colour:
        np.testing.assert_array_equal(s.left, _image(3))
    else:  # grayscale becomes 3 equal channels
        np.testing.assert_array_equal(s.left, np.repeat(gray[:, :, None], 3, axis=2))
    np.testing.assert_array_equal(s.valid, valid)
    np.testing.assert_array_equal(s.noc, valid & (d > 30))


def test_kitti2012_missing_right_is_named(tmp_path):
    _png(tmp_path / "training/colored_0/000000_10.png", _image(0))
    _png(tmp_path / "training/colored_1/000001_10.png", _image(0))
    _png(tmp_path / "training/colored_0/000001_10.png", _image(0))
    _kitti_png(tmp_path / "training/disp_occ/000000_10.png", _gt(0), np.ones((H, W), bool))
    with pytest.raises(DatasetError, match=r"right images \(colored_1/\) missing: .*000000_10\.png"):
        open_dataset(tmp_path)


# ---- Middlebury -----------------------------------------------------------------------------------


def _middlebury_scene(scene: Path, gt_name: str, mask: bool) -> tuple[np.ndarray, np.ndarray]:
    d = _gt(7)
    d[0, 0] = np.inf  # unknown
    d[1, 1] = -1.0  # some 2014 files hold values <= 0: also unknown
    _png(scene / "im0.png", _image(7))
    _png(scene / "im1.png", _image(8))
    _pfm_bottom_up(scene / gt_name, d)
    (scene / "calib.txt").write_text(CALIB)
    occ = np.full((H, W), 255, np.uint8)
    occ[:, :3] = 128  # occluded
    occ[2, 2] = 0  # invalid
    if mask:
        _png(scene / "mask0nocc.png", occ)
    return d, occ


def test_middlebury2014_scene_folders(tmp_path):
    d, _ = _middlebury_scene(tmp_path / "Adirondack-perfect", "disp0.pfm", mask=False)
    _middlebury_scene(tmp_path / "Motorcycle-perfect", "disp0.pfm", mask=False)
    assert detect_kind(tmp_path) == "middlebury"
    ds = open_dataset(tmp_path)
    assert ds.names == ["Adirondack-perfect", "Motorcycle-perfect"]
    s = ds[0]
    assert not s.valid[0, 0] and not s.valid[1, 1] and s.valid.sum() == H * W - 2
    np.testing.assert_array_equal(s.disparity[s.valid], d[s.valid])
    assert s.noc is None
    calib = s.extra["calib"]
    assert calib["ndisp"] == 280 and isinstance(calib["ndisp"], int)
    assert calib["baseline"] == pytest.approx(193.001) and calib["doffs"] == pytest.approx(131.111)
    assert calib["cam0"].shape == (3, 3) and calib["cam1"][0, 2] == pytest.approx(1307.839)
    # One scene folder on its own works too.
    assert open_dataset(tmp_path / "Motorcycle-perfect").names == ["Motorcycle-perfect"]


def test_middeval3_training_and_test(tmp_path):
    d, occ = _middlebury_scene(tmp_path / "trainingQ" / "Adirondack", "disp0GT.pfm", mask=True)
    _middlebury_scene(tmp_path / "trainingH" / "Adirondack", "disp0GT.pfm", mask=True)
    _png(tmp_path / "testQ/Australia/im0.png", _image(1))
    _png(tmp_path / "testQ/Australia/im1.png", _image(2))
    assert detect_kind(tmp_path) == "middlebury"
    ds = open_dataset(tmp_path, split="trainingQ")
    s = ds[0]
    assert s.name == "Adirondack" and ds.files[0].disparity.name == "disp0GT.pfm"
    np.testing.assert_array_equal(s.noc, (occ == 255) & s.valid)
    np.testing.assert_array_equal(s.disparity[s.valid], d[s.valid])
    assert "trainingH" in str(open_dataset(tmp_path).files[0].left)  # larger resolution first
    test = open_dataset(tmp_path, split="testing")
    assert test.names == ["Australia"] and test[0].disparity is None
    assert open_dataset(tmp_path / "trainingQ").names == ["Adirondack"]


def test_middeval3_missing_gt_is_named(tmp_path):
    _middlebury_scene(tmp_path / "trainingQ" / "Adirondack", "disp0GT.pfm", mask=True)
    (tmp_path / "trainingQ/Adirondack/disp0GT.pfm").unlink()
    with pytest.raises(DatasetError, match=r"ground-truth disparities .* missing: .*Adirondack/disp0GT\.pfm"):
        open_dataset(tmp_path / "trainingQ")


def test_middlebury_calib_rejects_garbage(tmp_path):
    (tmp_path / "calib.txt").write_text("ndisp=64\nthis is not a calibration\n")
    with pytest.raises(DatasetError, match=r"calib\.txt:2: expected key=value"):
        parse_middlebury_calib(tmp_path / "calib.txt")


# ---- procedural -----------------------------------------------------------------------------------


def test_procedural_folder_round_trip(tmp_path):
    cfg = ProceduralConfig(height=32, width=64, weak_patch_prob=1.0)
    write_procedural_split(tmp_path / "val", 2, cfg=cfg)
    assert detect_kind(tmp_path / "val") == "procedural"
    ds = open_dataset(tmp_path / "val")  # the CLI's default split "training" is fine for a val folder
    assert ds.kind == "procedural" and ds.names == ["000000", "000001"]
    s, ref = ds[-1], generate_pair(split_seeds("val", 2)[1], cfg)
    for field in ("left", "right", "disparity", "valid", "noc"):
        np.testing.assert_array_equal(getattr(s, field), getattr(ref, field))
    np.testing.assert_array_equal(s.extra["weak"], ref.extra["weak"])
    (tmp_path / "val/right/000001.png").unlink()
    with pytest.raises(DatasetError, match=r"procedural files missing: .*right/000001\.png"):
        open_dataset(tmp_path / "val")


# ---- common API -----------------------------------------------------------------------------------


def test_unknown_layouts_and_arguments(tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(DatasetError, match="unknown dataset layout.*KITTI 2015.*SceneFlow.*Middlebury"):
        open_dataset(tmp_path / "empty")
    with pytest.raises(DatasetError, match="no such folder"):
        open_dataset(tmp_path / "nope")
    with pytest.raises(DatasetError, match="unknown dataset kind"):
        open_dataset(tmp_path / "empty", kind="eth3d")
    with pytest.raises(DatasetError, match="not a SceneFlow folder"):
        open_dataset(tmp_path / "empty", kind="sceneflow")
    _kitti2015_tree(tmp_path / "k")
    with pytest.raises(DatasetError, match="split"):
        open_dataset(tmp_path / "k", split="validation")


def test_size_mismatch_and_index_errors(tmp_path):
    _kitti2015_tree(tmp_path)
    _png(tmp_path / "training/image_3/000001_10.png", _image(0, H, W + 2))
    ds = open_dataset(tmp_path)
    ds[0]
    with pytest.raises(InputMismatchError, match="000001_10"):
        ds[1]
    with pytest.raises(IndexError):
        ds[2]
    assert [s.name for s in open_dataset(tmp_path, split="testing")] == ["000000_10", "000001_10"]
