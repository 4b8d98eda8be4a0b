"""Layering, enforced, in two ways.

Between packages (a fresh interpreter per package, the layers above it and the dependencies it must not need
blocked via ``sys.modules[name] = None``): engine (``dsm_infer``) <- data (``dsm_data``) <- evaluation
(``dsm_eval``) <- training (``models``) / ``export`` <- the CLI (``cli.py`` and its commands, ``dsm_cli/``).
The engine, data and evaluation are torch-free; the CLI imports without torch (the torch side is imported
inside the commands that need it); nothing below the CLI imports click or the CLI.

Inside the engine, by folder (statically, from every import statement, lazy ones included, followed
transitively; :data:`MUST_NOT_REACH`):

- the foundations ``errors``, ``contract``, ``config`` and ``types`` reach no folder but ``geometry/``;
- ``geometry/`` (calibration, depth, validity) and ``io/`` (file formats, colour maps, outputs) never reach
  ``runtime/``, ``engine``, ``batch/`` or ``report/``: they read and write files and numbers, with no
  session in sight, and import without onnxruntime;
- ``classical/`` (SGBM, the refine graph's candidate) reaches no other folder: OpenCV and numpy only;
- ``runtime/`` (sessions, backends, memory, padding, tiles, scales) reaches only the foundations: it never
  reads or writes a file format, and it is the only folder that imports onnxruntime;
- ``engine`` never reaches ``batch/`` or ``report/``; ``report/`` never reaches ``runtime/`` or ``engine``
  (it reads outputs from disk).

And no first-party module reaches itself through imports (:func:`test_no_import_cycles`).
"""

from __future__ import annotations

import ast
import subprocess
import sys
import textwrap
from pathlib import Path

import cv2
import pytest

from conftest import textured_pair

ROOT = Path(__file__).resolve().parents[1]

_TRAINING = ("torch", "onnx")
_CLI = ("cli", "dsm_cli", "click")
_ABOVE_ENGINE = ("dsm_data", "dsm_eval", "models", "export", *_CLI)

#: package -> modules that must not be imported (directly or not) by any of its modules.
BLOCKED = {
    "dsm_infer": (*_TRAINING, *_ABOVE_ENGINE),
    "dsm_data": (*_TRAINING, "onnxruntime", "dsm_eval", "models", "export", *_CLI),
    "dsm_eval": (*_TRAINING, "onnxruntime", "models", "export", *_CLI),
    "models": ("export", "onnxruntime", *_CLI),
    "export": _CLI,
    "dsm_cli": _TRAINING,
    "cli": _TRAINING,
    # folders of the engine that import without onnxruntime (see MUST_NOT_REACH for the whole rule)
    "dsm_infer.geometry": ("onnxruntime", "dsm_infer.runtime", "dsm_infer.engine", *_TRAINING, *_ABOVE_ENGINE),
    "dsm_infer.io": ("onnxruntime", "dsm_infer.runtime", "dsm_infer.engine", *_TRAINING, *_ABOVE_ENGINE),
    "dsm_infer.report": ("onnxruntime", "dsm_infer.runtime", "dsm_infer.engine", *_TRAINING, *_ABOVE_ENGINE),
    "dsm_infer.classical": ("onnxruntime", "dsm_infer.runtime", "dsm_infer.engine", *_TRAINING, *_ABOVE_ENGINE),
}

_FOUNDATIONS = ("dsm_infer.errors", "dsm_infer.contract", "dsm_infer.config", "dsm_infer.types")
_UPPER = ("dsm_infer.runtime", "dsm_infer.engine", "dsm_infer.batch", "dsm_infer.report")
#: engine module or folder -> the modules and folders it must never reach, directly or through others.
MUST_NOT_REACH = {
    **{name: ("dsm_infer.io", *_UPPER) for name in _FOUNDATIONS},
    "dsm_infer.geometry": ("dsm_infer.io", *_UPPER),
    "dsm_infer.io": _UPPER,
    "dsm_infer.classical": ("dsm_infer.io", "dsm_infer.geometry", *_UPPER),
    "dsm_infer.runtime": ("dsm_infer.io", "dsm_infer.geometry", "dsm_infer.types", "dsm_infer.engine",
                          "dsm_infer.batch", "dsm_infer.report"),
    "dsm_infer.engine": ("dsm_infer.batch", "dsm_infer.report"),
    "dsm_infer.report": ("dsm_infer.runtime", "dsm_infer.engine"),
}


#: First-party packages (and top-level modules) whose import graph must have no cycle.
FIRST_PARTY = ("dsm_infer", "dsm_data", "dsm_eval", "models", "export", "dsm_cli", "cli")


def _modules(root: Path, packages: tuple[str, ...]) -> dict[str, tuple[Path, bool]]:
    """Dotted module name -> (file, is a package ``__init__``) for every ``.py`` file of ``packages``."""
    out = {}
    for package in packages:
        single = root / f"{package}.py"
        files = [single] if single.is_file() else sorted((root / package).rglob("*.py"))
        for path in files:
            parts = list(path.relative_to(root).with_suffix("").parts)
            is_pkg = parts[-1] == "__init__"
            out[".".join(parts[:-1] if is_pkg else parts)] = (path, is_pkg)
    return out


def import_graph(root: Path, packages: tuple[str, ...]) -> dict[str, set[str]]:
    """Module -> the first-party modules it imports, from every ``import`` statement in its source.

    The rule: an edge is any ``import`` / ``from ... import`` anywhere in the file (module level, inside
    functions, under ``TYPE_CHECKING``), resolved to the deepest module of ``packages`` it names (``from
    ..io import atomic`` -> ``dsm_infer.io.atomic``; ``from .memory import MB`` -> ``...memory``). A lazy
    import inside a function is still an arrow: it only hides a circle until the function runs.
    """
    mods = _modules(root, packages)
    graph: dict[str, set[str]] = {m: set() for m in mods}
    for name, (path, is_pkg) in mods.items():
        here = name if is_pkg else name.rpartition(".")[0]
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    parts = here.split(".")[: len(here.split(".")) - node.level + 1]
                    base = ".".join(parts + ([node.module] if node.module else []))
                else:
                    base = node.module or ""
                targets = [base] + [f"{base}.{a.name}" for a in node.names]
            else:
                continue
            for target in targets:
                while target and target not in mods:
                    target = target.rpartition(".")[0]
                if target and target != name:
                    graph[name].add(target)
    return graph


def import_cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan), each sorted: the circles."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def test_no_import_cycles():
    """No first-party module reaches itself through imports (e.g. engine -> memory -> engine, issue 36)."""
    assert import_cycles(import_graph(ROOT, FIRST_PARTY)) == []


def _within(name: str, prefix: str) -> bool:
    return name == prefix or name.startswith(prefix + ".")


def _reach(graph: dict[str, set[str]], start: str) -> dict[str, str]:
    """Every module ``start`` reaches -> the module that imports it on the way (for the failure message)."""
    seen, todo = {start: ""}, [start]
    while todo:
        v = todo.pop()
        for w in graph[v]:
            if w not in seen:
                seen[w] = v
                todo.append(w)
    del seen[start]
    return seen


@pytest.mark.parametrize("source", list(MUST_NOT_REACH))
def test_engine_folders_keep_their_layer(source: str) -> None:
    """No module of ``source`` reaches a module of ``MUST_NOT_REACH[source]``, lazy imports included."""
    graph = import_graph(ROOT, ("dsm_infer",))
    bad = []
    for name in graph:
        if _within(name, source):
            bad += [f"{name} reaches {w} (imported by {via})" for w, via in _reach(graph, name).items()
                    if any(_within(w, banned) for banned in MUST_NOT_REACH[source])]
    assert not bad, "\n".join(bad)


def _imported_names(path: Path) -> set[str]:
    """Absolute module names that a file imports anywhere (relative imports left out)."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and not node.level and node.module:
            names.add(node.module)
    return names


def test_onnxruntime_only_in_runtime_and_click_only_in_the_cli():
    """onnxruntime is imported only by ``dsm_infer/runtime/`` (and the export's ORT parity check); click only
    by ``cli.py``, ``dsm_cli/`` and ``python -m export``'s entry script. Lazy imports count."""
    bad = []
    for name, (path, _) in _modules(ROOT, FIRST_PARTY).items():
        imported = {n.split(".")[0] for n in _imported_names(path)}
        if "onnxruntime" in imported and not (_within(name, "dsm_infer.runtime") or _within(name, "export")):
            bad.append(f"{name} imports onnxruntime")
        if "click" in imported and not (name == "cli" or _within(name, "dsm_cli") or name == "export.__main__"):
            bad.append(f"{name} imports click")
        if "dsm_cli" in imported and not (name == "cli" or _within(name, "dsm_cli") or name == "export.__main__"):
            bad.append(f"{name} imports the CLI layer")
    assert not bad, "\n".join(bad)


def test_results_hold_only_data():
    """Scripts live in ``bench/`` (one-off research ones in ``bench/analysis/``), never among the results."""
    assert sorted(str(p.relative_to(ROOT)) for p in (ROOT / "bench" / "results").rglob("*.py")) == []


def test_cycle_finder_finds_a_lazy_circle(tmp_path):
    """The finder sees a circle closed by a function-level import, across a subpackage."""
    (tmp_path / "pkg" / "sub").mkdir(parents=True)
    (tmp_path / "pkg" / "__init__.py").write_text("")
    (tmp_path / "pkg" / "sub" / "__init__.py").write_text("")
    (tmp_path / "pkg" / "a.py").write_text("from .sub.b import f\n")
    (tmp_path / "pkg" / "sub" / "b.py").write_text("def f():\n    from ..a import g  # noqa\n")
    (tmp_path / "pkg" / "c.py").write_text("from pkg import a\n")
    assert import_cycles(import_graph(tmp_path, ("pkg",))) == [["pkg.a", "pkg.sub.b"]]


def _python(code: str, blocked: tuple[str, ...] = _TRAINING) -> subprocess.CompletedProcess:
    block = "import sys\n" + "".join(f"sys.modules[{name!r}] = None\n" for name in blocked)
    return subprocess.run([sys.executable, "-c", block + textwrap.dedent(code)], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)


@pytest.mark.parametrize("package", list(BLOCKED))
def test_package_imports_with_higher_layers_blocked(package: str) -> None:
    """Every module of ``package`` imports while the modules of ``BLOCKED[package]`` cannot be imported."""
    r = _python(f"""
        import importlib, pkgutil
        pkg = importlib.import_module({package!r})
        names = [pkg.__name__]
        if hasattr(pkg, "__path__"):
            names += [m.name for m in pkgutil.walk_packages(pkg.__path__, pkg.__name__ + ".")]
        for name in names:
            if name.endswith("__main__"):
                continue
            importlib.import_module(name)
        print(len(names))
    """, BLOCKED[package])
    assert r.returncode == 0 and int(r.stdout.strip()) >= 1, r.stderr[-3000:]


def test_infer_without_torch(onnx_model_dir, tmp_path):
    left, right = textured_pair(40, 64)
    cv2.imwrite(str(tmp_path / "l.png"), left)
    cv2.imwrite(str(tmp_path / "r.png"), right)
    out = tmp_path / "out"
    r = _python(f"""
        import cli
        cli.main(["infer", {str(tmp_path / 'l.png')!r}, {str(tmp_path / 'r.png')!r}, "-o", {str(out)!r},
                  "--model", {str(onnx_model_dir)!r}])
    """)
    assert r.returncode == 0, r.stderr
    assert (out / "l_disparity.png").is_file() and (out / "l_matchability.pfm").is_file()
