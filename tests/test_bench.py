"""Smoke tests of the benchmark scripts (bench/run.py, bench/accuracy.py): they run, and their JSON has the
documented schema. No timing is asserted: figures from a shared CI machine mean nothing."""

from __future__ import annotations

import importlib.util
import json
import numbers
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
BENCH = ROOT / "bench"
#: The export's parity tolerance on the disparity, px (export.export.PARITY_ATOL_PX).
PARITY_ATOL_PX = 1e-3


def _run(args: list[str], timeout: float = 120, env: dict | None = None) -> subprocess.CompletedProcess:
    proc = subprocess.run([sys.executable, *args], cwd=str(ROOT), capture_output=True, text=True, timeout=timeout,
                          check=False, env=None if env is None else {**os.environ, **env})
    assert proc.returncode == 0, f"{args[0]} failed:\n{proc.stdout[-2000:]}\n{proc.stderr[-4000:]}"
    return proc


def _is_num(v) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, bool)


def _check_metrics(m: dict) -> None:
    assert set(m) >= {"n_pixels", "epe", "bad1", "bad2", "bad3", "d1"}
    assert isinstance(m["n_pixels"], int)
    for k in ("epe", "bad1", "bad3", "d1"):
        assert m[k] is None or _is_num(m[k]), (k, m[k])


def _load_module(name: str):
    spec = importlib.util.spec_from_file_location(name, BENCH / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.torch
def test_conv_flop_counter_counts_macs():
    torch = pytest.importorskip("torch")
    from torch import nn

    flops = _load_module("conv_flops")
    net = nn.Sequential(nn.Conv2d(3, 8, 3, padding=1), nn.ReLU(),
                        nn.ConvTranspose2d(8, 4, 4, stride=2, padding=1), nn.Conv3d(1, 2, 3, padding=1, groups=1))
    with flops.count_conv_flops(net[:3]) as c:
        net[:3](torch.zeros(1, 3, 16, 16))
    # conv: every output element 3*3*3 MACs; deconv: every *input* element scatters into 4*4*4.
    assert c["flops"] == 2 * (16 * 16 * 8 * 27 + 16 * 16 * 8 * 4 * 16)
    assert c["calls"] == 2
    with flops.count_conv_flops(net) as c2:
        pass
    assert c2["flops"] == 0  # hooks are removed on exit, and only calls inside count


@pytest.mark.torch
@pytest.mark.slow
def test_run_quick_json_schema(tmp_path, int8_model):
    pytest.importorskip("torch")
    pytest.importorskip("onnx")
    out = tmp_path / "bench.json"
    # The int8 graphs of the same network (dsm-test, seed 0) from the session's quantization: copied, not
    # quantized again (the bench's --int8-from; its ungated NNCF run took a third of this test's 80 s)
    int8_from = ["--int8-from", str(int8_model[0])] if int8_model else []
    proc = _run([str(BENCH / "run.py"), "--quick", "--json", str(out), *int8_from], timeout=600)
    assert "engine" in proc.stdout and "folder mode" in proc.stdout
    data = json.loads(out.read_text())
    assert set(data) == {"machine", "results"}
    machine = data["machine"]
    for k in ("cpu_model", "onnxruntime", "torch", "opencv", "numpy", "python"):
        assert isinstance(machine[k], str), k
    assert isinstance(machine["cores"], int) and machine["cores"] >= 1
    assert isinstance(machine["threads"], int) and machine["threads"] >= 1
    assert _is_num(machine["matmul_gflops_per_s"]) and machine["matmul_gflops_per_s"] > 0
    assert machine["matmul"]["n"] == 2048
    assert machine["cpu_steal"] is None or 0.0 <= machine["cpu_steal"] <= 1.0
    assert len(data["results"]) == 1
    r = data["results"][0]
    assert r["size"] == [128, 256] and r["variant"] == "dsm-test"
    assert "random-init" in r["weights"]
    for k in ("engine_s", "torch_s", "sgbm_s", "peak_rss_mb", "torch_peak_rss_mb", "sgbm_peak_rss_mb", "gflops",
              "engine_gflops_per_s", "engine_fraction_of_matmul", "parity_max_abs_px", "folder_s_per_pair",
              "folder_inference_s_per_pair", "folder_pairs_per_s", "engine_pairs_per_s", "folder_peak_rss_mb",
              "folder_pure_s_per_pair", "folder_vs_pure"):
        assert _is_num(r[k]), (k, r[k])
    assert r["gflops"] > 0 and r["peak_rss_mb"] > 0
    assert set(r["per_graph_s"]) == {"initial", "matchability", "refine", "total"}
    assert all(_is_num(v) for v in r["per_graph_s"].values())
    assert set(r["torch_per_stage_s"]) == {"score", "matchability", "refine"}
    assert len(r["engine_runs_s"]) == r["repeats"] == 1
    assert r["tiles"] == 1 and r["tiled"] is False
    assert isinstance(r["engine_config"], dict) and r["engine_config"]["refine"] is True
    assert r["folder_pairs"] == 2 and r["folder_rounds"] == 2
    assert r["folder_vs_pure"] == pytest.approx(r["folder_pure_s_per_pair"] / r["folder_s_per_pair"], rel=1e-2)
    # Same weights in both runtimes: the export's own tolerance holds (a correctness check, not timing).
    assert r["parity_ok"] is True and r["parity_max_abs_px"] <= PARITY_ATOL_PX
    # Every backend side by side; engine_s is the one 'auto' picked (named in the row and in machine)
    assert r["backend"] == machine["default_backend"] and "cpu-fp32" in r["engine_s_by_backend"]
    assert r["engine_s"] == r["engine_s_by_backend"][r["backend"]]
    assert set(r["parity_max_abs_px_by_backend"]) == set(r["engine_s_by_backend"])


def test_run_help():
    proc = _run([str(BENCH / "run.py"), "--help"], timeout=60)
    for opt in ("--sizes", "--variants", "--repeats", "--json", "--quick", "--big"):
        assert opt in proc.stdout


@pytest.mark.torch
@pytest.mark.slow
def test_accuracy_quick_json_schema(tmp_path, onnx_model_dir):
    out = tmp_path / "acc.json"
    img_dir = tmp_path / "img"
    has_skimage = importlib.util.find_spec("skimage") is not None
    proc = _run([str(BENCH / "accuracy.py"), "--quick", "--model", str(onnx_model_dir), "--real", "--out-dir",
                 str(img_dir), "--json", str(out)], timeout=600)
    assert "SGBM" in proc.stdout and "paper: matchable" in proc.stdout
    data = json.loads(out.read_text())
    assert set(data) == {"machine", "model", "sgbm", "rules", "procedural", "real"}
    assert data["model"]["variant"] == "dsm-test" and data["model"]["max_disparity"] == 64
    assert data["sgbm"]["num_disparities"] == 192 and data["sgbm"]["P1"] == 600 and data["sgbm"]["P2"] == 2400
    assert set(data["rules"]) >= {"paper", "quantile"}
    proc_sec = data["procedural"]
    assert proc_sec["pairs"] == 2 and proc_sec["size"] == [128, 256]
    met = proc_sec["metrics"]
    assert set(met) == {"dsm", "dsm_initial", "sgbm", "sgbm_estimated"}
    assert set(met["dsm"]) >= {"all", "noc", "matchable", "unmatchable", "top_matchability", "rest_matchability"}
    assert set(met["sgbm"]) >= {"all", "noc", "matchable", "unmatchable"}
    for method in met.values():
        for group in method.values():
            assert isinstance(group["images"], int)
            _check_metrics(group["pixel_weighted"])
            _check_metrics(group["per_image_mean"])
    # The split partitions the GT pixels.
    d = met["dsm"]
    assert (d["matchable"]["pixel_weighted"]["n_pixels"] + d["unmatchable"]["pixel_weighted"]["n_pixels"]
            == d["all"]["pixel_weighted"]["n_pixels"])
    assert (img_dir / "procedural_1000000_model_vs_sgbm.png").is_file()
    if has_skimage:
        real = data["real"]
        assert real is not None and "dsm" in real["metrics"] and "noc" not in real["metrics"]["dsm"]
        _check_metrics(real["metrics"]["sgbm"]["all"]["pixel_weighted"])
        assert all(Path(p).is_file() for p in real["images"])
    else:
        assert data["real"] is None


@pytest.mark.torch
def test_ablation_scores_checkpoints(tmp_path, photo_cache):
    pytest.importorskip("torch")
    from models.checkpoint import save_checkpoint
    from models.registry import build_model

    ckpt = tmp_path / "a.pt"
    save_checkpoint(ckpt, build_model("dsm-test", refine=False))
    out = tmp_path / "ablation.json"
    _run([str(BENCH / "ablation.py"), "--run", f"base={ckpt}", "--run", f"again={ckpt}", "--n", "1",
          "--size", "64x128", "--real", "--photo-thin", "1", "--json", str(out)], timeout=600,
         env={"DSM_PHOTO_CACHE": str(photo_cache)})
    data = json.loads(out.read_text())
    runs = data["runs"]
    assert set(runs) == {"base", "again"} and runs["base"]["refine"] is False
    for r in runs.values():
        _check_metrics(r["final"])
        _check_metrics(r["initial"])
        assert 0 <= r["motorcycle"]["bad2"] <= 100 and r["motorcycle"]["epe"] > 0
        # one pair: its EPE is the pixel-weighted EPE and the median; the ranges split the same pixels
        assert r["per_pair_epe"] == pytest.approx([r["final"]["epe"]], rel=1e-5) == [r["median_pair_epe"]]
        parts = [v for v in r["epe_by_disparity"].values() if v["share"] > 0]
        assert sum(v["share"] for v in parts) == pytest.approx(1.0)
        assert sum(v["share"] * v["epe"] for v in parts) == pytest.approx(r["final"]["epe"], rel=1e-4)
        _check_metrics(r["photo_thin"])
        _check_metrics(r["photo_thin_edges"])
        # the photo pixels split into those both cameras see and those only the left one sees
        seen, hidden, whole = r["photo_thin_visible"], r["photo_thin_left_only"], r["photo_thin"]
        _check_metrics(seen)
        assert hidden["n_pixels"] > 0 and seen["n_pixels"] + hidden["n_pixels"] == whole["n_pixels"]
        assert (seen["n_pixels"] * seen["epe"] + hidden["n_pixels"] * hidden["epe"]
                == pytest.approx(whole["n_pixels"] * whole["epe"], rel=1e-5))
        # the confidences' ranking of the bad-2 pixels: no ranking beats the optimal one
        for key in ("auc", "photo_thin_auc"):
            assert set(r[key]) == {"matchability", "uncertainty"} and all(v >= 0.999 for v in r[key].values()), r[key]
    _check_metrics(data["photo_thin_sgbm"]["all"])
    assert data["photo_thin_pairs"] == 1
    # SGBM set to the scene's range is a good matcher there; random weights are not.
    assert data["motorcycle_sgbm"]["bad2"] < 20 < runs["base"]["motorcycle"]["bad2"]
    # Same weights, same pairs: the same scores (up to float reductions split differently by threads).
    assert runs["base"]["final"] == pytest.approx(runs["again"]["final"], rel=1e-5, abs=1e-6)
    # ... so the pair-by-pair view finds no pair better, on every set scored
    assert data["paired"] == {"again": {k: {"better": 0, "pairs": 1, "median_ratio": pytest.approx(1.0, rel=1e-5)}
                                        for k in ("procedural", "photo_thin")}}


def test_ablation_pairs_each_run_with_the_first():
    paired_with_first = _load_module("ablation").paired_with_first
    results = {"start": {"per_pair_epe": [1.0, 2.0, 4.0], "photo_per_pair_epe": [3.0, 3.0]},
               "a": {"per_pair_epe": [0.5, 2.0, 8.0], "photo_per_pair_epe": [1.5, 2.0]},
               "b": {"per_pair_epe": [1.0, 1.0, 1.0]}}
    out = paired_with_first(results)
    assert out["a"]["procedural"] == {"better": 1, "pairs": 3, "median_ratio": 1.0}  # ratios 0.5, 1, 2
    assert out["a"]["photo"] == {"better": 2, "pairs": 2, "median_ratio": pytest.approx(7 / 12)}
    assert out["b"] == {"procedural": {"better": 2, "pairs": 3, "median_ratio": 0.5}}  # no photo set scored
    assert paired_with_first({}) == {} and paired_with_first({"only": results["start"]}) == {}


def test_steal_fraction_reads_the_counters():
    steal_fraction = _load_module("machine").steal_fraction
    a = {"user": 100, "idle": 100, "steal": 0}
    assert steal_fraction(a, {"user": 160, "idle": 120, "steal": 20}) == 0.2
    assert steal_fraction(None, a) is None and steal_fraction(a, a) is None


def test_ablation_reference_row_comes_from_an_earlier_table(tmp_path):
    reference_row = _load_module("ablation").reference_row
    table = tmp_path / "part1.json"
    scored = {"n": 50, "size": [384, 768], "photo_pairs": 32, "photo_thin_pairs": 0}
    table.write_text(json.dumps({**scored, "runs": {"base_w12": {"per_pair_epe": [1.0, 2.0], "motorcycle": {}}}}))
    name, row = reference_row(f"{table}:base_w12", {**scored, "real": True})
    assert name == "base_w12" and row == {"per_pair_epe": [1.0, 2.0], "motorcycle": {}, "from": str(table)}
    # pair i must be pair i: another pair count, size or photo set is refused, as is a row that is not there
    for bad in ({**scored, "n": 20}, {**scored, "photo_pairs": 16}, {**scored, "size": [256, 512]}):
        with pytest.raises(SystemExit, match="scored with"):
            reference_row(f"{table}:base_w12", {**bad, "real": False})
    with pytest.raises(SystemExit, match="no row 'base'"):
        reference_row(f"{table}:base", {**scored, "real": False})
    with pytest.raises(SystemExit, match="cannot read"):
        reference_row(f"{tmp_path / 'missing.json'}:base", {**scored, "real": False})
    # a row without Motorcycle cannot stand beside runs that score it
    table.write_text(json.dumps({**scored, "runs": {"base_w12": {"per_pair_epe": [1.0]}}}))
    with pytest.raises(SystemExit, match="real"):
        reference_row(f"{table}:base_w12", {**scored, "real": True})


@pytest.mark.torch
def test_profile_graphs_accounts_for_each_graph(tmp_path, onnx_model_dir):
    pytest.importorskip("openvino")
    out = tmp_path / "profile.json"
    proc = _run([str(BENCH / "profile_graphs.py"), "--model-dir", str(onnx_model_dir), "--size", "64x128",
                 "--repeats", "1", "--threads", "1", "--json", str(out)])
    assert "all three graphs" in proc.stdout
    data = json.loads(out.read_text())
    assert set(data["graphs"]) == {"initial", "matchability", "refine"}
    for g in data["graphs"].values():
        assert g["nodes"] > 0 and g["wall_s"] > 0
        # Both groupings share out the same executed nodes' time.
        assert sum(g["by_type"].values()) == pytest.approx(g["nodes_s"])
        assert sum(g["by_scope"].values()) == pytest.approx(g["nodes_s"])
    scope = _load_module("profile_graphs").scope
    assert scope("/refine/rematch/conv1/Conv", 2) == "/refine/rematch" and scope("Convert_123", 2) == "(other)"


def test_profile_graphs_refuses_a_size_off_the_stride():
    proc = subprocess.run([sys.executable, str(BENCH / "profile_graphs.py"), "--size", "100x128"], cwd=str(ROOT),
                          capture_output=True, text=True, timeout=60, check=False)
    assert proc.returncode != 0 and "multiples of 32" in proc.stderr


def test_cold_start_reads_the_engines_timings_from_the_clis_own_log_line(caplog):
    """bench/cold_start.py parses `dsm -v infer`'s summary line: pinned against the line the CLI writes."""
    import logging

    import numpy as np

    from dsm_cli.infer import _log_result
    from dsm_infer.geometry.validity import ValidityConfig
    from dsm_infer.types import StereoResult

    class Engine:
        variant, max_disparity, config = "dsm-fast", 192, type("C", (), {"resolved_model_dir": "weights"})()
        backend = type("B", (), {"label": "openvino-int8"})()

    z = np.zeros((4, 4), np.float32)
    result = StereoResult(disparity=z, initial=z, matchability=z - 1, uncertainty=z + 1, refined=True, scale=0.5,
                          timings={"initial": 0.41, "matchability": 0.12, "refine": 0.33, "coarse": 0.2, "total": 1.63})
    with caplog.at_level(logging.INFO, logger="dsm"):
        _log_result(Engine(), result, ValidityConfig())
    total, stages = _load_module("cold_start").engine_seconds(caplog.text)
    assert total == 1.63 and stages == {"initial": 0.41, "matchability": 0.12, "refine": 0.33, "coarse": 0.2}


def test_memory_fit_reads_each_window_against_the_profiles_line(tmp_path, onnx_model_dir):
    """bench/memory_fit.py on the test model's export (its stored profile), two small windows on onnxruntime: each
    window's peak is read beside the line, and the run names the planner's margin."""
    out = tmp_path / "fit.json"
    proc = _run([str(BENCH / "memory_fit.py"), "--model-dir", str(onnx_model_dir), "--backends", "cpu-fp32",
                 "--windows", "64x128", "128x256", "--json", str(out)], timeout=300)
    assert "largest peak over the line" in proc.stdout
    data = json.loads(out.read_text())
    assert data["windows"] == [[64, 128], [128, 256]]
    (r,) = data["results"]
    assert r["backend"] == "cpu-fp32" and r["profile_source"] != "measured at load"  # the export's
    assert [row["window"] for row in r["rows"]] == ["64x128", "128x256"]
    for row in r["rows"]:
        assert row["peak_mb"] > 0 and row["predicted_mb"] > r["baseline_mb"] and _is_num(row["over_line_ratio"])
    assert data["largest_over_line"] == max(row["over_line_ratio"] for row in r["rows"])
