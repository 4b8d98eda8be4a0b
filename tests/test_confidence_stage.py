"""The confidence stage (models/confidence.py) and its way to the user: the refine graph's optional ``confidence``
output (a probability), exported with parity, read by the engine (one window and tiles alike), written as
``S_confidence.pfm/png``, shown by the report, scored by the sparsification metric and usable as a validity
criterion. Its loss trains the stage alone: the disparity it describes gets no gradient from it."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import textured_pair
from dsm_infer import contract as C
from dsm_infer.geometry.validity import ValidityConfig, ValidityError, check_confidence, validity_mask

torch = pytest.importorskip("torch")


def test_min_confidence_is_a_probability_and_applies_only_with_a_confidence():
    with pytest.raises(ValidityError, match="probability"):
        ValidityConfig(min_confidence=1.5)
    d = np.full((4, 8), 1.0, np.float32)
    m, u = np.zeros_like(d), np.zeros_like(d)
    conf = np.linspace(0, 1, d.size, dtype=np.float32).reshape(d.shape)
    cfg = ValidityConfig(min_confidence=0.5)
    base = validity_mask(d, m, u, ValidityConfig())
    mask = validity_mask(d, m, u, cfg, confidence=conf)
    np.testing.assert_array_equal(mask, base & (conf >= 0.5))
    np.testing.assert_array_equal(validity_mask(d, m, u, cfg), base)  # no confidence: left out (warned)
    assert "confidence >= 0.5" in cfg.describe(confidence=True) and "confidence" not in cfg.describe()
    check_confidence(ValidityConfig(), False)
    check_confidence(cfg, True)
    with pytest.raises(ValidityError, match="confidence stage"):
        check_confidence(cfg, False)


@pytest.mark.torch
def test_stage_needs_the_fusion_and_its_loss_reaches_only_the_stage():
    from models.confidence import ConfidenceStage
    from models.init import randomize
    from models.losses import dsm_loss
    from models.registry import build_model

    with pytest.raises(ValueError, match="confidence stage"):
        build_model("dsm-test", confidence_width=8)
    with pytest.raises(ValueError, match="confidence stage"):
        build_model("dsm-test", fusion_width=4, confidence_width=2)
    with pytest.raises(ValueError, match="width"):
        ConfidenceStage(3)
    net = randomize(build_model("dsm-test", fusion_width=4, confidence_width=4), seed=0).train()
    left, right = (torch.from_numpy(a.transpose(2, 0, 1).astype(np.float32))[None]
                   for a in textured_pair(64, 128, shift=5, seed=0))
    out = net(left, right)
    assert out.confidence_logit.shape == out.refined.shape
    gt = torch.full_like(out.refined, 5.0)
    loss = dsm_loss(out, gt, None, net.cfg.max_disparity)
    assert loss["confidence"] > 0
    loss["confidence"].backward()
    grads = {n.split(".")[0] for n, p in net.named_parameters() if p.grad is not None and p.grad.abs().sum() > 0}
    assert grads == {"confidence"}
    # the loss is the cross-entropy towards |error| <= 2 px
    logit = torch.tensor([[[[8.0, -8.0]]]])
    final, truth = torch.tensor([[[[5.0, 5.0]]]]), torch.tensor([[[[5.5, 9.0]]]])
    assert ConfidenceStage.loss(logit, final, truth, torch.ones_like(final, dtype=torch.bool)) < 1e-3
    assert ConfidenceStage.loss(-logit, final, truth, torch.ones_like(final, dtype=torch.bool)) > 7


@pytest.mark.torch
def test_confidence_exports_with_parity_and_reaches_the_files_and_the_report(tmp_path):
    """A random-weight model with the stage: the refine graph declares ``confidence``, onnxruntime agrees with
    PyTorch, the engine's confidence is a probability equal to PyTorch's (one window and tiles), the disparity is
    the model's without the stage, and ``dsm infer`` writes and reports it."""
    import cv2
    import onnx
    from click.testing import CliRunner

    from cli import main as cli
    from dsm_eval.confidence import SparsificationScorer
    from dsm_data.sample import StereoSample
    from dsm_infer.config import EngineConfig
    from dsm_infer.engine import StereoEngine
    from dsm_infer.io.pfm import read_pfm
    from export.export import export_graphs
    from models.init import randomize
    from models.registry import build_model

    torch.manual_seed(0)
    net = randomize(build_model("dsm-test", fusion_width=4, confidence_width=4), seed=0)
    with torch.no_grad():  # a confidence that varies over the image: the head reads the body
        net.confidence.head.weight.normal_(0, 0.5)
    report = export_graphs(net, tmp_path / "conf", parity_sizes=((64, 128),), measure_memory=False)
    assert report.ok and report.max_abs["64x128"][C.CONFIDENCE] < 1e-3, report.max_abs
    outputs = [o.name for o in onnx.load(str(tmp_path / "conf" / C.REFINE.filename)).graph.output]
    assert outputs == [C.REFINED, C.CONFIDENCE]

    left, right = textured_pair(96, 224, shift=9, seed=1)
    engine = StereoEngine(EngineConfig(model_dir=tmp_path / "conf", provider="cpu", scale="1"))
    assert engine.gives_confidence
    res = engine.predict(left, right)
    assert res.confidence.shape == res.disparity.shape and res.confidence.dtype == np.float32
    assert 0 <= res.confidence.min() and res.confidence.max() <= 1 and res.confidence.std() > 1e-3
    to_t = lambda a: torch.from_numpy(a.transpose(2, 0, 1).astype(np.float32))[None]  # noqa: E731
    with torch.no_grad():
        t = net.eval()(to_t(left), to_t(right))
    np.testing.assert_allclose(res.confidence, t.confidence_logit.sigmoid()[0, 0].numpy(), atol=2e-3)
    # the stage does not touch the disparity: the same weights without it give the same answer
    plain = build_model("dsm-test", fusion_width=4)
    plain.load_state_dict({k: v for k, v in net.state_dict().items() if not k.startswith("confidence.")})
    export_graphs(plain, tmp_path / "plain", parity_sizes=(), measure_memory=False)
    ref_engine = StereoEngine(EngineConfig(model_dir=tmp_path / "plain", provider="cpu", scale="1"))
    assert not ref_engine.gives_confidence
    ref = ref_engine.predict(left, right)
    assert ref.confidence is None
    np.testing.assert_array_equal(res.disparity, ref.disparity)
    # tiles blend the confidence as the other maps; enlarged, it comes back at the input's size unscaled
    wide_l, wide_r = textured_pair(96, 640, shift=9, seed=2)
    tiled = StereoEngine(EngineConfig(model_dir=tmp_path / "conf", provider="cpu", scale="1", tile_pixels=30_000))
    assert len(tiled.tile_plan(wide_l.shape[:2])) >= 2
    res_t, whole = tiled.predict(wide_l, wide_r), engine.predict(wide_l, wide_r)
    assert res_t.confidence.shape == wide_l.shape[:2] and 0 <= res_t.confidence.min() <= res_t.confidence.max() <= 1
    assert np.abs(res_t.confidence - whole.confidence).mean() < 0.01
    big = StereoEngine(EngineConfig(model_dir=tmp_path / "conf", provider="cpu", scale="0.5")).predict(left, right)
    assert big.confidence.shape == left.shape[:2] and big.confidence.max() <= 1

    scorer = SparsificationScorer()
    gt = np.full(left.shape[:2], 9.0, np.float32)
    scorer.add(StereoSample(name="p", left=left, right=right, disparity=gt, valid=np.ones_like(gt, bool)), res)
    assert set(scorer.summary()) == {"matchability", "uncertainty", "confidence"}

    cv2.imwrite(str(tmp_path / "l.png"), left)
    cv2.imwrite(str(tmp_path / "r.png"), right)
    out = tmp_path / "out"
    run = CliRunner().invoke(cli, ["infer", str(tmp_path / "l.png"), str(tmp_path / "r.png"), "-o", str(out),
                                   "--model", str(tmp_path / "conf"), "--provider", "cpu", "--scale", "1",
                                   "--min-confidence", "0.5", "--report"])
    assert run.exit_code == 0, run.output
    conf = read_pfm(out / "l_confidence.pfm")
    np.testing.assert_allclose(conf, res.confidence, atol=1e-6)
    png = cv2.imread(str(out / "l_confidence.png"), cv2.IMREAD_UNCHANGED)
    assert png.dtype == np.uint8 and np.abs(png.astype(float) - 255 * conf).max() <= 0.51
    valid = cv2.imread(str(out / "l_valid.png"), cv2.IMREAD_GRAYSCALE) > 0
    assert not (valid & (conf < 0.5)).any()
    page = (out / "index.html").read_text()
    assert ">confidence</th>" in page and "l_confidence.png" in page
    # a model without the stage: --min-confidence is refused before anything is written
    run = CliRunner().invoke(cli, ["infer", str(tmp_path / "l.png"), str(tmp_path / "r.png"), "-o",
                                   str(tmp_path / "out2"), "--model", str(tmp_path / "plain"), "--provider", "cpu",
                                   "--min-confidence", "0.5"])
    assert run.exit_code != 0 and "confidence stage" in run.output and "Traceback" not in run.output
    assert not (tmp_path / "out2").exists()
    # folders on Ray: refused by the driver from the graph's declared outputs, before a cluster starts
    for side, img in (("L", left), ("R", right)):
        (tmp_path / side).mkdir()
        cv2.imwrite(str(tmp_path / side / "p.png"), img)
    run = CliRunner().invoke(cli, ["infer", str(tmp_path / "L"), str(tmp_path / "R"), "-o", str(tmp_path / "out3"),
                                   "--model", str(tmp_path / "plain"), "--provider", "cpu", "--min-confidence",
                                   "0.5", "--ray", "--workers", "1"])
    assert run.exit_code != 0 and "confidence stage" in run.output and "Traceback" not in run.output
    assert not (tmp_path / "out3").exists()


@pytest.mark.torch
def test_occlusion_margin_marks_exactly_the_band_a_nearer_surface_hides():
    """Background at 10 px, a box at 30 px over columns 50..69: the right camera cannot see the 20 columns left of
    the box (30..49, where x - 10 lands under the box's x' - 30), and sees every other pixel."""
    from models.confidence import occlusion_margin

    d = torch.full((1, 1, 3, 120), 10.0)
    d[..., 50:70] = 30.0
    occluded = (occlusion_margin(d) >= 0)[0, 0]
    expected = torch.zeros(120, dtype=torch.bool)
    expected[30:50] = True
    assert torch.equal(occluded, expected.expand(3, 120))
    # a slanted background hides nothing from itself; past the image's right edge nothing counts
    ramp = torch.linspace(5, 20, 120).view(1, 1, 1, 120)
    assert not (occlusion_margin(ramp) >= 0).any()


@pytest.mark.torch
def test_fattening_margin_marks_the_band_right_of_a_foreground_edge_as_wide_as_the_jump():
    """Background at 10 px, a box at 30 px over columns 50..99: its first 20 columns (50..69) lie within the jump
    (20 px) of the background left of it; the box fattened 5 px to the left moves the band with its edge; the
    background (and anything past the image's left edge) is never marked; it agrees with the definition."""
    from models.confidence import fattening_margin

    d = torch.full((1, 1, 3, 120), 10.0)
    d[..., 50:100] = 30.0
    band = (fattening_margin(d) >= 0)[0, 0, 0]
    expected = torch.zeros(120, dtype=torch.bool)
    expected[50:70] = True
    assert torch.equal(band, expected)
    d[..., 45:50] = 30.0
    assert torch.equal((fattening_margin(d) >= 0)[0, 0, 0].nonzero().flatten(), torch.arange(45, 65))
    g = torch.Generator().manual_seed(0)
    r = (torch.rand(1, 1, 2, 40, generator=g) * 30).round()
    m = fattening_margin(r, 8)
    for x in range(1, 40):
        ks = range(1, min(8, x) + 1)
        want = torch.stack([r[..., x] - r[..., x - k] - k for k in ks]).amax(0)
        assert torch.equal(m[..., x], want), x
