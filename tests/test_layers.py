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
