"""What a new user trips over (issue 15): messages, help texts and small CLI behaviours."""

from __future__ import annotations

import logging
import re

import pytest
from click.testing import CliRunner

from cli import main
from dsm_infer.config import EngineConfig
from dsm_infer.engine import StereoEngine
from dsm_infer.errors import ModelNotFoundError


def _invoke(*args, **kw):
    return CliRunner().invoke(main, [str(a) for a in args], **kw)


def test_model_that_is_a_file_says_so(onnx_model_dir, tmp_path):
    (tmp_path / "x.txt").write_text("")
    with pytest.raises(ModelNotFoundError, match="is a file; --model takes the model folder"):
        StereoEngine(EngineConfig(model_dir=tmp_path / "x.txt"))
    with pytest.raises(ModelNotFoundError, match=f"pass its folder, --model {onnx_model_dir}"):
        StereoEngine(EngineConfig(model_dir=onnx_model_dir / "initial.onnx"))


# ---- dsm train ------------------------------------------------------------------------------------


def test_train_help_speaks_options_not_python():
    out = _invoke("train", "--help").output
    for internal in ("None ", "None:", "models.variants", "open_dataset", "budget_minutes", "OUT_DIR", "data_root"):
        assert internal not in out, internal
    assert "--data-kind [auto|procedural|sceneflow|kitti2015|kitti2012|middlebury]" in out
    assert "with --budget-minutes" in out


def test_train_bad_data_kind_leaves_nothing(tmp_path):
    result = _invoke("train", "--data-kind", "foo", "--out-dir", tmp_path / "rk")
    assert result.exit_code == 2 and "'foo' is not one of" in result.output
    assert not (tmp_path / "rk").exists()


def test_train_unopenable_data_leaves_no_config(tmp_path):
    pytest.importorskip("torch")
    (tmp_path / "empty").mkdir()
    result = _invoke("train", "--data-root", tmp_path / "empty", "--data-kind", "sceneflow",
                     "--out-dir", tmp_path / "rk", "--val-pairs", "0")
    assert result.exit_code == 1, result.output
    assert not (tmp_path / "rk" / "config.json").exists()


def test_rerun_into_a_run_folder_names_the_options(tmp_path):
    pytest.importorskip("torch")
    from models.train_config import TrainConfig, TrainConfigError
    from models.trainer import Trainer

    (tmp_path / "rk").mkdir()
    (tmp_path / "rk" / "last.pt").write_bytes(b"")
    with pytest.raises(TrainConfigError, match="add --resume to continue it, or give another --out-dir"):
        Trainer(TrainConfig(out_dir=str(tmp_path / "rk")))


def test_progress_line_when_the_time_budget_caps_the_run():
    from models.run_log import progress_text

    capped = progress_text(56, 3000, 1.0, 64.0, 0.5, 2.0)
    assert capped.startswith("step 56/~120 of 3000 (time)") and capped.endswith("eta 1 min")
    assert progress_text(56, 3000, 1.0, float("inf"), 0.5, 2.0).startswith("step 56/3000 loss")
    assert progress_text(2999, 3000, 1.0, -0.4, 0.5, 2.0).endswith("eta 0 min")  # never "-0"


# ---- the dsm command ------------------------------------------------------------------------------


def test_bare_dsm_shows_the_help_and_succeeds():
    result = _invoke()
    assert result.exit_code == 0 and "Commands:" in result.output and "infer" in result.output


def test_version():
    from importlib.metadata import version

    result = _invoke("--version")
    assert result.exit_code == 0 and result.output.strip() == f"dsm {version('dsm')}"


def test_help_does_not_cut_command_descriptions():
    out = _invoke("--help").output
    assert "..." not in out.split("Commands:")[1]
    assert "stereo pair, or of two folders of pairs." in " ".join(out.split())


def test_single_pair_prints_its_time_and_v_adds_details(tmp_path, onnx_model_dir, caplog):
    from conftest import textured_pair, write_pair

    lp, rp = write_pair(tmp_path / "in", *textured_pair(48, 96))
    with caplog.at_level(logging.INFO):
        result = _invoke("-v", "infer", lp, rp, "-o", tmp_path / "out", "--model", onnx_model_dir,
                         catch_exceptions=False)
    assert result.exit_code == 0, result.output
    assert re.search(r"wrote \d+ files for pair\.png to .* \(\d+\.\d\d s inference, network input "
                     r"(as given|enlarged [\d.]+x|shrunk to [\d.]+x)\)", result.output)
    logged = "\n".join(r.getMessage() for r in caplog.records if r.name == "dsm")
    for fragment in ("model dsm-test (64 disparities)", "initial", "total", "trusted pixels:"):
        assert fragment in logged, logged


# ---- dsm procedural, dsm eval ---------------------------------------------------------------------


def test_procedural_split_for_eval(tmp_path, onnx_model_dir):
    out = tmp_path / "val"
    result = _invoke("procedural", out, "--pairs", "2", "--size", "64x128", catch_exceptions=False)
    assert result.exit_code == 0, result.output
    assert "seeds 1000000..1000001" in result.output and f"dsm eval {out}" in result.output
    assert sorted(p.name for p in (out / "left").iterdir()) == ["000000.png", "000001.png"]
    result = _invoke("eval", out, "--model", onnx_model_dir, catch_exceptions=False)
    assert result.exit_code == 0, result.output
    assert result.output.splitlines()[0] == f"2 samples from {out} (procedural (detected), val split)"


def test_procedural_bad_size(tmp_path):
    result = _invoke("procedural", tmp_path / "v", "--size", "64by128")
    assert result.exit_code == 2 and "expected HxW" in result.output


def test_train_warm_start_that_does_not_fit_is_one_line_and_leaves_no_run(tmp_path):
    torch = pytest.importorskip("torch")
    from models.registry import build_model

    path = tmp_path / "test.pt"
    torch.save(build_model("dsm-test").state_dict(), path)
    result = _invoke("train", "--variant", "dsm-small", "--finetune-from", path, "--steps", "1", "--val-pairs", "0",
                     "--procedural-length", "4", "--out-dir", tmp_path / "rk")
    assert result.exit_code == 1, result.output
    line = result.output.strip()
    assert "\n" not in line and "Traceback" not in line, result.output
    assert "do not fit this model" in line and "--finetune-partial" in line, line
    assert not (tmp_path / "rk").exists()


def test_train_warm_start_from_a_file_that_is_no_checkpoint_is_one_line(tmp_path):
    pytest.importorskip("torch")
    (tmp_path / "junk.pt").write_bytes(b"garbage")
    result = _invoke("train", "--finetune-from", tmp_path / "junk.pt", "--steps", "1", "--val-pairs", "0",
                     "--procedural-length", "4", "--out-dir", tmp_path / "rk")
    assert result.exit_code == 1, result.output
    junk = tmp_path / "junk.pt"
    assert result.output.strip() == f"Error: {junk}: not a readable PyTorch checkpoint (UnpicklingError)"
    assert not (tmp_path / "rk").exists()
