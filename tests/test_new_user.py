"""What a new user trips over (issue 15): messages, help texts and small CLI behaviours."""

from __future__ import annotations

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
