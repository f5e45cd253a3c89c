"""Every ``Examples`` section of the package's docstrings runs and gives what it shows."""
import doctest
import importlib
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
MODULES = sorted(".".join(p.relative_to(ROOT).with_suffix("").parts)
                 for pkg in ("rotorsim", "actuators") for p in (ROOT / pkg).rglob("*.py")
                 if p.name not in ("__main__.py",))


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples_run_as_written(name, monkeypatch):
    monkeypatch.chdir(ROOT)    # examples name rig files from the repository root
    module = importlib.import_module(name.removesuffix(".__init__"))
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE, report=True)
    assert result.failed == 0, f"{result.failed} of {result.attempted} examples in {name} failed (output above)"


def test_the_examples_are_many():
    # a collection that found no module would pass every case above
    assert len(MODULES) > 100
