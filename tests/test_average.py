"""Checkpoint averaging (models/average.py): the mean of one trajectory's weights, for export."""

from __future__ import annotations

import pytest

torch = pytest.importorskip("torch")

from models.average import average_checkpoints, main  # noqa: E402
from models.checkpoint import CheckpointError, load_model, save_checkpoint  # noqa: E402
from models.init import randomize  # noqa: E402
from models.registry import build_model  # noqa: E402

pytestmark = pytest.mark.torch


def _saved(tmp_path, seed: int, variant: str = "dsm-test", **extra):
    net = randomize(build_model(variant), seed=seed)
    path = tmp_path / f"{variant}_{seed}.pt"
    save_checkpoint(path, net, **extra)
    return net, path


def test_mean_of_floats_last_integers_and_it_loads(tmp_path):
    (a, pa), (b, pb) = _saved(tmp_path, 0), _saved(tmp_path, 1, optimizer={"x": 1})
    sa, sb = a.state_dict(), b.state_dict()
    ints = [k for k, v in sb.items() if not v.is_floating_point()]
    assert ints and any("running_var" in k for k in sa)  # the net has BatchNorm statistics and counters
    sb[ints[0]] += 7
    torch.save({**torch.load(pb, weights_only=True), "model": sb}, pb)

    out = average_checkpoints([pa, pb])
    for k, v in out["model"].items():
        if v.is_floating_point():
            assert torch.allclose(v, (sa[k] + sb[k]) / 2), k
        else:
            assert torch.equal(v, sb[k]), k  # from the last checkpoint, not averaged
    assert "optimizer" not in out and out["averaged_from"] == [str(pa), str(pb)]

    dst = tmp_path / "avg.pt"
    assert main([str(dst), str(pa), str(pb)]) == 0
    net = load_model(dst)
    probe = next(k for k in sa if k.endswith("weight") and sa[k].dim() > 1)
    assert torch.allclose(net.state_dict()[probe], (sa[probe] + sb[probe]) / 2)


def test_refuses_one_file_and_different_architectures(tmp_path, capsys):
    _, pa = _saved(tmp_path, 0)
    _, pf = _saved(tmp_path, 0, variant="dsm-fast")
    with pytest.raises(CheckpointError, match="at least two"):
        average_checkpoints([pa])
    assert main([str(tmp_path / "avg.pt"), str(pa), str(pf)]) == 2
    assert "differ in names or shapes" in capsys.readouterr().err
    assert not (tmp_path / "avg.pt").exists()
