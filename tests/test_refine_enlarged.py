"""The refine graph of enlarged runs (``contract.REFINE_ENLARGED``, stage 36): the export writes it for a model with a
re-match stage (the refine graph without that stage, checked against PyTorch) and only then, and the engine runs it
on the passes over an enlarged pair, the refine graph everywhere else, on both backends."""

from __future__ import annotations

import numpy as np
import pytest

from dsm_infer import contract as C
from dsm_infer.config import EngineConfig
from dsm_infer.engine import StereoEngine
from dsm_infer.runtime import openvino as openvino_runtime

from test_providers import textured

pytest.importorskip("torch")


@pytest.fixture(scope="module")
def rematch_model_dir(tmp_path_factory):
    """dsm-test with a (random) re-match stage, exported with its parity check."""
    from export.export import export_random_init

    out = tmp_path_factory.mktemp("dsm_test_rematch")
    report = export_random_init("dsm-test", out, seed=0, check=True, parity_sizes=((64, 128),), measure_memory=False,
                                rematch_width=4)
    assert report.ok and report.max_abs["64x128"]["refine_enlarged_graph_only"] < 1e-3
    return out


def test_the_export_writes_the_enlarged_refine_graph_only_for_a_model_with_a_rematch_stage(rematch_model_dir,
                                                                                          onnx_model_dir, tmp_path):
    import onnx

    from dsm_infer.runtime.session import load_model
    from export.export import export_random_init

    assert (rematch_model_dir / C.REFINE_ENLARGED.filename).is_file()
    assert not (onnx_model_dir / C.REFINE_ENLARGED.filename).exists()
    full = onnx.load(str(rematch_model_dir / C.REFINE.filename)).graph.node
    nodes = onnx.load(str(rematch_model_dir / C.REFINE_ENLARGED.filename)).graph.node
    assert len(nodes) < len(full)
    assert "GatherElements" in {n.op_type for n in full} and not any(n.name.startswith("/rematch/") for n in nodes)
    _, info = load_model(rematch_model_dir)
    assert info.graph_inputs[C.REFINE_ENLARGED.name] == info.graph_inputs[C.REFINE.name]
    # a model without the stage exported over a folder that had one: the old model's graph does not stay
    folder = tmp_path / "m"
    folder.mkdir()
    (folder / C.REFINE_ENLARGED.filename).write_bytes((rematch_model_dir / C.REFINE_ENLARGED.filename).read_bytes())
    export_random_init("dsm-test", folder, seed=0, check=False, parity_sizes=(), measure_memory=False)
    assert not (folder / C.REFINE_ENLARGED.filename).exists()


class _Named:
    """An onnxruntime session that appends its graph's name to ``ran`` at each run."""

    def __init__(self, session, name: str, ran: list):
        self._session, self._name, self._ran = session, name, ran

    def run(self, *args, **kwargs):
        self._ran.append(self._name)
        return self._session.run(*args, **kwargs)

    def __getattr__(self, attr):
        return getattr(self._session, attr)


@pytest.mark.parametrize("provider", ["cpu", "openvino"])
def test_the_engine_runs_the_enlarged_refine_graph_on_enlarged_passes_only(rematch_model_dir, provider, monkeypatch):
    if provider == "openvino" and not openvino_runtime.status()[0]:
        pytest.skip("OpenVINO unusable here")
    eng = StereoEngine(EngineConfig(model_dir=rematch_model_dir, provider=provider, precision="fp32", scale="1"))
    ran = []
    if provider == "cpu":  # onnxruntime: the engine's sessions, wrapped to say which graph ran
        for name, session in list(eng._sessions.items()):
            eng._sessions[name] = _Named(session, name, ran)
    else:
        real = openvino_runtime.OpenVINOGraph.run
        monkeypatch.setattr(openvino_runtime.OpenVINOGraph, "run",
                            lambda self, names, feeds: ran.append(self.path.stem) or real(self, names, feeds))
    left, right = textured(64, 128)
    at_1 = eng.predict_at_scale(left, right, 1.0)
    assert ran[-1] == C.REFINE.name
    ran.clear()
    enlarged = eng.predict_at_scale(left, right, 0.5)
    assert ran[-1] == C.REFINE_ENLARGED.name and C.REFINE.name not in ran
    ran.clear()
    eng.predict_at_scale(left, right, 1.0)  # and back: the flag is the pass's, not the engine's
    assert ran[-1] == C.REFINE.name
    assert enlarged.disparity.shape == at_1.disparity.shape and np.isfinite(enlarged.disparity).all()


def test_enlarged_stages_give_the_enlarged_graph_a_fusion_and_confidence_of_its_own(tmp_path):
    """``enlarged_stages`` (stage 37f): the refine graph of enlarged runs reads the model's enlarged-run fusion and
    confidence stages, the refine graph the scale-1 ones; both match PyTorch (the export's parity check covers the
    enlarged graph's confidence too), even without a re-match stage."""
    import onnx

    from export.export import export_random_init
    from models.config import DSMConfig

    report = export_random_init("dsm-test", tmp_path, seed=0, check=True, parity_sizes=((64, 128),),
                                measure_memory=False, fusion_width=4, confidence_width=4, enlarged_stages=True)
    diffs = report.max_abs["64x128"]
    assert report.ok and diffs["refine_enlarged_graph_only"] < 1e-3 and diffs["confidence_enlarged"] < 1e-3

    def scopes(spec):
        return {n.name.split("/")[1] for n in onnx.load(str(tmp_path / spec.filename)).graph.node
                if n.name.startswith("/")}

    assert {"fusion", "confidence"} <= scopes(C.REFINE) and not {"fusion_enlarged", "confidence_enlarged"} & scopes(
        C.REFINE)
    assert {"fusion_enlarged", "confidence_enlarged"} <= scopes(C.REFINE_ENLARGED)
    assert not {"fusion", "confidence"} & scopes(C.REFINE_ENLARGED)
    with pytest.raises(ValueError, match="enlarged_stages"):
        DSMConfig(fusion_width=4, enlarged_stages=True)
