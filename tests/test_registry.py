"""One declaration per analysis and per element kind; every consumer reads it.

Fails when an analysis is declared but missing from the facade, the command line, studies or
budgets, when a consumer lists one that is not declared, or when an element kind does not
say what of the rig it is made from (the builder's reuse key would miss it).
"""
import importlib
import inspect
import pkgutil

import pytest

import rotorsim
from rotorsim import elements, registry
from rotorsim.study import computes, spec


def test_every_declared_analysis_loads_and_the_facade_gives_it():
    for a in registry.ANALYSES:
        func = a.load()
        assert callable(func) and inspect.isclass(a.result_type()), a.name
        assert getattr(rotorsim, a.name).__wrapped__ is func, a.name
    assert set(registry.NAMES) <= set(rotorsim.__all__)


def test_every_command_runs_a_declared_analysis_or_is_named_as_another_kind():
    import rotorsim.cli as cli
    commands = {info.name[len("cmd_"):].replace("_", "-") for info in pkgutil.iter_modules(cli.__path__)
                if info.name.startswith("cmd_")}
    declared = {a.command for a in registry.ANALYSES if a.command}
    assert declared <= commands, declared - commands
    assert commands == declared | set(registry.OTHER_COMMANDS), commands ^ (declared | set(registry.OTHER_COMMANDS))


def test_study_computes_are_the_declared_ones_and_complete():
    assert set(computes.COMPUTES) == {a.name for a in registry.ANALYSES if a.study}
    assert spec.ANALYSES.keys() == computes.COMPUTES.keys()
    for c in computes.COMPUTES.values():
        assert all(callable(f) for f in (c.run, c.columns, c.estimate, c.column_names)), c.name
        assert c.parse is None or callable(c.parse)


@pytest.mark.parametrize("name", sorted(computes.COMPUTES))
def test_a_study_entry_of_each_compute_is_read_with_its_keys(name):
    entry = {"analysis": name, **{k: v for k, v in {
        "from_rpm": 0.0, "to_rpm": 3000.0, "points": 3, "speed_rpm": 1000.0, "duration_s": 0.1}.items()
        if k in computes.COMPUTES[name].keys}}
    if name == "margins":
        entry.pop("from_rpm"), entry.pop("to_rpm"), entry.pop("points")
    study = spec.study_from_dict({"rig": "rigs/nasa_lewis_avc.yaml", "vary": [{"key": "controller.kp", "values": [1.0]}],
                                  "compute": [entry]}, source="<registry test>")
    assert [c.analysis for c in study.compute] == [name]


def test_every_element_kind_declares_its_rig_parts():
    for kind in elements.KINDS:
        assert callable(getattr(kind, "from_rig", None)) and callable(getattr(kind, "rig_parts", None)), kind
    modules = {info.name for info in pkgutil.iter_modules(elements.__path__)} - {"base"}
    assert modules == {k.__name__.rsplit(".", 1)[1] for k in elements.KINDS}, "a module not in KINDS"


def test_rotor_parts_see_a_change_of_every_kind():
    from rotorsim.plant.build import rotor_parts
    from rotorsim.rig import rig_from_dict
    from tests.avc_helpers import avc_rig_dict

    base = rotor_parts(rig_from_dict(avc_rig_dict(), source="<a>"))
    for change in (lambda d: d["shaft"][0].update(od=0.041),
                   lambda d: d["disks"][0].update(width=0.031),
                   lambda d: d["bearings"][1].update(kxx=2.1e7),
                   lambda d: d["bearings"][0]["housing"].update(mass=2.1),
                   lambda d: d.update(supports=[{"x": 0.8, "fix": ["x"]}])):
        d = avc_rig_dict()
        change(d)
        assert rotor_parts(rig_from_dict(d, source="<b>")) != base
    d = avc_rig_dict(kp=3.0)        # the controller is not the rotor
    assert rotor_parts(rig_from_dict(d, source="<c>")) == base


def test_the_registry_module_imports_no_numerics():
    import subprocess
    import sys
    code = "import sys, rotorsim.registry; print('numpy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_the_declared_functions_are_importable_by_name():
    for a in registry.ANALYSES:
        module, _, attr = a.function.partition(":")
        assert hasattr(importlib.import_module(module), attr)
