"""The layer rules of docs/architecture.md, as import-linter contracts (pyproject.toml).

import-linter reads every import statement, function-local ones included, so a rule broken
inside a function body fails here as well as one at the top of a module.
"""
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]


def test_the_import_contracts_hold(monkeypatch):
    cli = pytest.importorskip("importlinter.cli", reason="import-linter is in the dev extra")
    monkeypatch.chdir(ROOT)
    assert cli.lint_imports(config_filename=str(ROOT / "pyproject.toml"), no_cache=True) == 0


def test_only_the_command_line_and_the_papers_figures_call_the_package_facade():
    # the facade (rotorsim/__init__.py) imports studies and analyses on first use: a module
    # below it that imported it back would close a cycle that no contract above can name
    grimp = pytest.importorskip("grimp", reason="import-linter's graph library")
    graph = grimp.build_graph("rotorsim", "actuators")
    callers = graph.find_modules_that_directly_import("rotorsim")
    assert all(m.startswith(("rotorsim.cli", "rotorsim.reproduce")) for m in callers), sorted(callers)


def test_no_import_cycle_between_folders():
    """Folders (rotorsim's subpackages and top-level modules, actuators) import each other
    without cycles, function-local imports counted (grimp reads every import)."""
    grimp = pytest.importorskip("grimp", reason="import-linter's graph library")
    graph = grimp.build_graph("rotorsim", "actuators")

    def folder(module):
        # a subpackage is one node; a top-level module (errors, budget, the facade) is its own
        parts = module.split(".")
        return parts[0] if parts[0] != "rotorsim" else ".".join(parts[:2])

    edges = {}
    for m in graph.modules:
        for d in graph.find_modules_directly_imported_by(m):
            a, b = folder(m), folder(d)
            if a != b:
                edges.setdefault(a, set()).add(b)

    def reaches(a, b, seen=()):
        return any(n == b or (n not in seen and reaches(n, b, (*seen, n))) for n in edges.get(a, ()))

    cycles = sorted((a, b) for a in edges for b in edges[a] if reaches(b, a))
    assert not cycles, cycles
