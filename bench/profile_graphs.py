"""Where the engine's time goes: OpenVINO's per-node counters (``PERF_COUNT``) on the model folder's three graphs.

Runs the graphs in the engine's order on one pair (``examples/`` resized to ``--size``, a multiple of 32, so the
refine graph sees a real disparity and matchability), each compiled for that static shape with the engine's own
settings (:meth:`dsm_infer.runtime.openvino.OpenVINOGraph.config`) plus ``PERF_COUNT``, and prints per graph its
wall time and the executed nodes' time summed by operation type and by module (the exporter's node-name scope,
e.g. ``/refine/rematch``), medians over ``--repeats`` runs after one warm-up. Profile before optimising: the table
says what a cheaper formulation would have to remove.

    python bench/profile_graphs.py --size 384x1248 --precision int8 --json bench/results/profile_graphs.json
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections import defaultdict
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from bench.machine import machine_info  # noqa: E402
from dsm_infer import contract as C  # noqa: E402
from dsm_infer.runtime import openvino as ovr  # noqa: E402


def scope(node_name: str, depth: int) -> str:
    """The first ``depth`` components of an exported node's name (``/refine/rematch/conv1/Conv`` -> ``/refine/rematch``
    at depth 2); names without a path (OpenVINO's own inserted nodes) are grouped as ``(other)``."""
    parts = [p for p in node_name.split("/") if p]
    if not node_name.startswith("/") or len(parts) < 2:
        return "(other)"
    return "/" + "/".join(parts[:min(depth, len(parts) - 1)])


def profile_graph(graph: ovr.OpenVINOGraph, feeds: dict[str, np.ndarray], repeats: int, depth: int) -> dict:
    """Wall time and per-node counters of one graph on ``feeds`` (medians over ``repeats`` runs)."""
    model = ovr.core().read_model(str(graph.path))
    model.reshape({k: list(v.shape) for k, v in feeds.items()})
    compiled = ovr.core().compile_model(model, "CPU", {**graph.config(), "PERF_COUNT": "YES"})
    request = compiled.create_infer_request()
    inputs = {k: np.ascontiguousarray(v, dtype=np.float32) for k, v in feeds.items()}
    request.infer(inputs)  # warm-up
    walls, per_node = [], defaultdict(list)
    node_type: dict[str, str] = {}
    for _ in range(repeats):
        t0 = time.perf_counter()
        request.infer(inputs)
        walls.append(time.perf_counter() - t0)
        for info in request.profiling_info:
            if str(info.status).endswith("EXECUTED"):
                per_node[info.node_name].append(info.real_time.total_seconds())
                node_type[info.node_name] = f"{info.node_type} ({info.exec_type})"
    median = {n: statistics.median(t) for n, t in per_node.items()}
    by_type, by_scope = defaultdict(float), defaultdict(float)
    for n, t in median.items():
        by_type[node_type[n]] += t
        by_scope["(layout reorders)" if node_type[n].startswith("Reorder") else scope(n, depth)] += t
    outputs = {name: np.array(request.get_tensor(port).data, copy=True)
               for name, port in ovr._outputs(compiled).items()}
    return {
        "wall_s": statistics.median(walls),
        "nodes_s": sum(median.values()),
        "nodes": len(median),
        "by_type": dict(sorted(by_type.items(), key=lambda kv: -kv[1])),
        "by_scope": dict(sorted(by_scope.items(), key=lambda kv: -kv[1])),
        "top_nodes": [{"name": n, "type": node_type[n], "s": t}
                      for n, t in sorted(median.items(), key=lambda kv: -kv[1])[:30]],
        "_outputs": outputs,
    }


def pair(height: int, width: int) -> tuple[np.ndarray, np.ndarray]:
    """The example pair resized to height x width, as the graphs take it (1, 3, H, W) BGR 0..255."""
    views = []
    for name in ("left.png", "right.png"):
        img = cv2.imread(str(ROOT / "examples" / name), cv2.IMREAD_COLOR)
        img = cv2.resize(img, (width, height), interpolation=cv2.INTER_AREA)
        views.append(img.transpose(2, 0, 1)[None].astype(np.float32))
    return views[0], views[1]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model-dir", type=Path, default=ROOT / "dsm_infer" / "weights")
    ap.add_argument("--size", default="384x1248", help="HEIGHTxWIDTH, multiples of 32")
    ap.add_argument("--precision", choices=("fp32", "bf16", "int8"), default="fp32")
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--depth", type=int, default=2, help="node-name components that make a module")
    ap.add_argument("--top", type=int, default=8, help="rows per graph in the printed tables")
    ap.add_argument("--nodes", type=int, default=0, help="also print the N costliest nodes of each graph")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    height, width = (int(v) for v in args.size.lower().split("x"))
    if height % C.STRIDE or width % C.STRIDE:
        ap.error(f"--size must be multiples of {C.STRIDE}, got {args.size}")
    ok, why = ovr.status()
    if not ok:
        print(f"error: {why}", file=sys.stderr)
        return 1

    graphs = ovr.load_graphs(args.model_dir, args.precision, args.threads)
    left, right = pair(height, width)
    results: dict[str, dict] = {}
    feeds = {C.LEFT: left, C.RIGHT: right}
    results["initial"] = profile_graph(graphs["initial"], feeds, args.repeats, args.depth)
    score = results["initial"]["_outputs"][C.SCORE]
    names = set(graphs["matchability"].input_names())
    feeds = {C.SCORE: score, **({C.LEFT: left} if C.LEFT in names else {})}
    results["matchability"] = profile_graph(graphs["matchability"], feeds, args.repeats, args.depth)
    out = results["matchability"]["_outputs"]
    names = set(graphs["refine"].input_names())
    feeds = {C.LEFT: left, C.DISPARITY: out[C.DISPARITY], C.MATCHABILITY: out[C.MATCHABILITY],
             **({C.RIGHT: right} if C.RIGHT in names else {})}
    from dsm_infer.classical.feeds import batch_maps  # noqa: PLC0415

    feeds |= batch_maps(names, left, right, out[C.DISPARITY])  # SGBM's maps where the model reads them, as the engine
    results["refine"] = profile_graph(graphs["refine"], feeds, args.repeats, args.depth)

    total = sum(r["wall_s"] for r in results.values())
    print(f"{args.size}, OpenVINO {args.precision}, medians of {args.repeats}; all three graphs {total:.3f} s")
    for name, r in results.items():
        r.pop("_outputs")
        print(f"\n{name}: {r['wall_s']:.3f} s wall ({r['wall_s'] / total:.0%}), {r['nodes_s']:.3f} s in "
              f"{r['nodes']} nodes")
        for title, table in (("operation", r["by_type"]), ("module", r["by_scope"])):
            print(f"  | {title} | ms | share |")
            for key, t in list(table.items())[:args.top]:
                print(f"  | {key} | {1e3 * t:.1f} | {t / r['nodes_s']:.0%} |")
        for n in r["top_nodes"][:args.nodes]:
            print(f"  {1e3 * n['s']:6.2f} ms  {n['type']:36s} {n['name']}")
    if args.json:
        report = {"size": args.size, "precision": args.precision, "repeats": args.repeats,
                  "model_dir": str(args.model_dir), "total_wall_s": total, "graphs": results,
                  "machine": machine_info(args.threads)}
        tmp = args.json.with_suffix(args.json.suffix + ".tmp")
        tmp.write_text(json.dumps(report, indent=1))
        tmp.replace(args.json)
        print(f"\nwrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
