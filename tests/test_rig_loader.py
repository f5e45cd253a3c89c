"""Valid rig files load into the right numbers."""
from __future__ import annotations

import math
import sys
import types
from pathlib import Path

import numpy as np
import pytest
import yaml

from rotorsim.errors import InputError, Problem
from rotorsim.rig import Coefficient, load_rig, rig_from_dict

RIGS = Path(__file__).resolve().parents[1] / "rigs"
SHARED = Path(__file__).resolve().parents[2] / "shared" / "validation"
if not SHARED.is_dir():   # a checkout without ../shared: the copy kept with the tests
    SHARED = Path(__file__).resolve().parent / "data" / "validation"


def minimal(**extra):
    """The smallest valid rig as a dict, plus ``extra`` top-level keys."""
    data = {
        "name": "t",
        "materials": {"steel": {"E": 2.0e11, "G": 8.0e10, "rho": 7800.0}},
        "shaft": [{"length": 1.0, "od": 0.05, "material": "steel"}],
    }
    data.update(extra)
    return data


def write(tmp_path, text, name="rig.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


# -- the published validation rigs ----------------------------------------------------

def test_friswell_rig_numbers():
    rig = load_rig(RIGS / "friswell_5_9_1.yaml")
    assert rig.beam == "timoshenko"
    assert rig.length == pytest.approx(1.5)
    steel = rig.materials["steel"]
    assert (steel.E, steel.G, steel.rho) == (211.0e9, 81.2e9, 7810.0)
    assert sum(s.elements for s in rig.shaft) == 6
    # rig-format.md prints disk 1 of this example by its mass properties (32.59 kg,
    # Ip 0.3296, Id 0.1781 kg m^2): the geometry rule must reproduce them.
    d1, d2 = rig.disks
    assert d1.x == 0.5 and d2.x == 1.0
    assert d1.mass == pytest.approx(32.59, abs=0.005)
    assert d1.Ip == pytest.approx(0.3296, abs=5e-5)
    assert d1.Id == pytest.approx(0.1781, abs=5e-5)
    # disk 2 from the rule written out by hand: od 0.35, id 0.05, w 0.07
    m2 = 7810.0 * math.pi * 0.07 * (0.35 ** 2 - 0.05 ** 2) / 4
    assert d2.mass == pytest.approx(m2, rel=1e-12)
    assert d2.mass == pytest.approx(51.53, abs=0.01)
    assert d2.Ip == pytest.approx(m2 * (0.35 ** 2 + 0.05 ** 2) / 8, rel=1e-12)
    assert d2.Id == pytest.approx(d2.Ip / 2 + m2 * 0.07 ** 2 / 12, rel=1e-12)
    assert [b.name for b in rig.bearings] == ["b1", "b2"]
    for b in rig.bearings:
        assert b.coefficient("kxx").at(0.0) == 1.0e6 and b.coefficient("kyy").at(4000) == 1.0e6
        assert b.coefficient("kxy").at(0.0) == 0.0 and b.coefficient("cxx").at(0.0) == 0.0
    assert [b.x for b in rig.bearings] == [0.0, 1.5]


# node positions and diameters as printed in nelson_mcvaugh_vm247.json
NELSON_NODES_CM = [0, 1.27, 5.08, 7.62, 8.89, 10.16, 10.67, 11.43, 12.70, 13.46, 16.51, 19.05,
                   22.86, 26.67, 28.70, 30.48, 31.50, 34.54, 35.56]
NELSON_OD_CM = [1.02, 2.04, 1.52, 4.06, 4.06, 6.60, 6.60, 5.08, 5.08, 2.54, 2.54, 3.04, 3.04,
                2.54, 2.54, 7.62, 4.06, 4.06]
NELSON_ID_CM = {7: 3.04, 8: 3.56, 18: 3.04}


def test_nelson_rig_matches_published_mesh():
    rig = load_rig(RIGS / "nelson_mcvaugh.yaml")
    assert rig.beam == "rayleigh"
    assert len(rig.shaft) == 18 and all(s.elements == 1 for s in rig.shaft)
    nodes = np.concatenate([[0.0], np.cumsum([s.length for s in rig.shaft])])
    np.testing.assert_allclose(nodes, np.array(NELSON_NODES_CM) / 100, atol=1e-12)
    for k, sec in enumerate(rig.shaft, start=1):
        assert sec.od == pytest.approx(NELSON_OD_CM[k - 1] / 100, abs=1e-12)
        assert sec.id == pytest.approx(NELSON_ID_CM.get(k, 0.0) / 100, abs=1e-12)
    (disk,) = rig.disks
    assert (disk.x, disk.mass, disk.Ip, disk.Id) == (0.0889, 1.401, 0.002, 0.00136)
    assert [(b.name, b.x) for b in rig.bearings] == [("b1", 0.1651), ("b2", 0.2870)]
    assert all(b.coefficient("kyy").at(0.0) == 4.378e7 for b in rig.bearings)
    assert rig.analysis["campbell"]["stop_rpm"] >= 96457  # covers the published criticals


def test_nelson_rig_agrees_with_shared_file():
    import json
    ref = json.loads((SHARED / "nelson_mcvaugh_vm247.json").read_text())
    assert ref["node_x_cm"] == NELSON_NODES_CM
    assert ref["element_od_cm"] == NELSON_OD_CM
    assert {int(k): v for k, v in ref["element_id_cm"].items()} == NELSON_ID_CM


def test_other_project_rigs_load():
    ss = load_rig(RIGS / "simply_supported.yaml")
    assert ss.bearings == () and ss.length == 1.0 and ss.shaft[0].elements == 20
    assert [(s.x, s.fix) for s in ss.supports] == [(0.0, ("x", "y")), (1.0, ("x", "y"))]
    hx = load_rig(RIGS / "housing_example.yaml")
    b1, b2 = hx.bearings
    assert b1.housing is not None and b1.housing.mass == 2.5 and not b1.speed_dependent
    assert b2.speed_dependent and b2.housing is None
    assert hx.sensors[2].station.housing == "b1" and hx.sensors[2].station.x is None


# -- numbers ------------------------------------------------------------------------

def test_numeric_strings_are_numbers(tmp_path):
    text = """
name: numbers
materials: {steel: {E: 2e11, nu: "0.3", rho: 7.8E3}}
shaft: [{length: 1, od: 5e-2, material: steel, elements: "2e1"}]
bearings:
  - {x: 0, kxx: 1e6, kxy: -3.5E-2, kyy: "1.0e+6", cxx: .5}
"""
    path = write(tmp_path, text)
    rig = load_rig(path)
    assert rig.materials["steel"].E == 2e11 and rig.materials["steel"].rho == 7800.0
    assert rig.shaft[0].od == 0.05 and rig.shaft[0].elements == 20
    (b,) = rig.bearings
    assert b.coefficient("kxx").value == 1.0e6
    assert b.coefficient("kxy").value == -0.035
    assert b.coefficient("kyy").value == 1.0e6
    assert b.coefficient("cxx").value == 0.5
    assert isinstance(b.coefficient("kxx").value, float)


def test_yaml_reads_exponent_numbers_as_floats():
    # Actuator params reach the plug-in unchecked, so the YAML reader itself must
    # give `1e6` as a number; a quoted "1e6" is the writer's explicit string.
    from rotorsim.rig.loader import parse_yaml
    data, problems = parse_yaml("a: [1e6, 1.0e6, -3.5E-2, 1.0e+6, '1e6', 10, on, yes]\n", "s")
    assert problems == []
    assert data["a"] == [1e6, 1e6, -0.035, 1e6, "1e6", 10, "on", "yes"]
    assert [type(v) for v in data["a"][:6]] == [float] * 4 + [str, int]


def test_G_from_nu():
    data = minimal(materials={"al": {"E": 7.0e10, "nu": 0.25, "rho": 2700.0}})
    data["shaft"][0]["material"] = "al"
    mat = rig_from_dict(data).materials["al"]
    assert mat.G == pytest.approx(7.0e10 / 2.5, rel=1e-15)
    assert mat.nu == pytest.approx(0.25, rel=1e-12)


def test_defaults():
    data = minimal(disks=[{"x": 0.5, "mass": 2.0, "Ip": 0.0, "Id": 0.0}],
                   bearings=[{"x": 0.0}, {"x": 1.0, "kxx": 1.0}],
                   imbalance=[{"x": 0.5, "amount": 1e-4}],
                   sensors=[{"name": "p", "x": 0.5, "direction": "-y"}])
    rig = rig_from_dict(data, source="mine")
    assert rig.beam == "timoshenko" and rig.description == "" and rig.source == "mine"
    sec = rig.shaft[0]
    assert sec.id == 0.0 and sec.elements == 1 and sec.shear_coefficient is None
    assert rig.disks[0].name == "d1"
    assert [b.name for b in rig.bearings] == ["b1", "b2"]
    assert rig.bearings[0].coefficients == {} and rig.bearings[0].housing is None
    assert rig.imbalance[0].phase_deg == 0.0
    s = rig.sensors[0]
    assert s.gain == 1.0 and s.bandwidth_hz is None and s.direction == "-y"
    assert rig.controller is None and rig.analysis == {} and rig.actuators == ()


def test_position_at_end_within_rounding_is_on_the_shaft():
    # 0.1 + 0.7 is 0.7999999999999999 in floating point; a bearing at the end, 0.8,
    # must still be on the shaft, and exactly at its end
    data = minimal(shaft=[{"length": 0.1, "od": 0.05, "material": "steel"},
                          {"length": 0.7, "od": 0.05, "material": "steel"}],
                   bearings=[{"x": 0.8}, {"x": 0.0}])
    rig = rig_from_dict(data)
    assert rig.length < 0.8
    assert rig.bearings[0].x == rig.length and rig.bearings[1].x == 0.0
    with pytest.raises(InputError) as err:
        rig_from_dict(minimal(bearings=[{"x": 1.0 + 1e-9}]))
    assert err.value.problems[0].key_path == "bearings[0].x"


# -- speed tables -------------------------------------------------------------------

def test_speed_table_interpolation(tmp_path):
    text = """
name: table
materials: {steel: {E: 2e11, G: 8e10, rho: 7800}}
shaft: [{length: 1, od: 0.05, material: steel}]
bearings:
  - x: 0
    kxx: {speed_rpm: [1000, 5000, 10000], value: [1.0e6, 1.2e6, 1.5e6]}
    cyy: {speed_rpm: [0], value: [42]}
    housing: {mass: 0.8, kxx: 5e6, kyy: {speed_rpm: [0, 100], value: [1, 3]}}
"""
    (b,) = load_rig(write(tmp_path, text)).bearings
    kxx = b.coefficient("kxx")
    assert kxx.speed_rpm == (1000.0, 5000.0, 10000.0)
    assert kxx.at(3000.0) == pytest.approx(1.1e6, rel=1e-12)
    assert kxx.at(7500.0) == pytest.approx(1.35e6, rel=1e-12)
    assert kxx.at(0.0) == 1.0e6 and kxx.at(20000.0) == 1.5e6  # held flat outside
    np.testing.assert_allclose(kxx.at(np.array([1000.0, 5000.0])), [1.0e6, 1.2e6])
    assert b.coefficient("cyy").at(12345.0) == 42.0
    assert b.speed_dependent
    assert b.housing.coefficient("kyy").at(50.0) == pytest.approx(2.0)
    assert b.housing.coefficient("cxx") == Coefficient(0.0)


# -- YAML details ---------------------------------------------------------------------

def test_on_key_is_not_a_boolean(tmp_path):
    text = """
name: on
materials: {steel: {E: 2e11, G: 8e10, rho: 7800}}
shaft: [{length: 1, od: 0.05, material: steel}]
bearings: [{name: left, x: 0, kxx: 1e6, housing: {mass: 1.0, kxx: 1e6}}]
sensors:
  - {name: h, on: housing:left, direction: y, gain: -2.5, bandwidth_hz: 1e4}
"""
    (s,) = load_rig(write(tmp_path, text)).sensors
    assert s.station.housing == "left" and s.gain == -2.5 and s.bandwidth_hz == 1e4


def test_rig_from_dict_accepts_yaml11_on_key():
    data = yaml.safe_load("""
name: yaml11
materials: {steel: {E: 2e11, G: 8e10, rho: 7800}}
shaft: [{length: 1, od: 0.05, material: steel}]
bearings: [{name: b1, x: 0, housing: {mass: 1.0}}]
sensors: [{name: h, on: housing:b1, direction: x}]
""")
    assert True in data["sensors"][0]  # what a plain YAML 1.1 reader gives
    assert rig_from_dict(data).sensors[0].station.housing == "b1"


def test_optional_lists_left_empty(tmp_path):
    text = ("name: e\nmaterials: {steel: {E: 2e11, G: 8e10, rho: 7800}}\n"
            "shaft: [{length: 1, od: 0.05, material: steel}]\ndisks:\nbearings: []\n")
    rig = load_rig(write(tmp_path, text))
    assert rig.disks == () and rig.bearings == ()


# -- controller and analysis ---------------------------------------------------------

class FakeActuator:
    """Stands in for a plug-in: records what the loader handed it."""

    def __init__(self, params, key_path):
        self.params, self.key_path = params, key_path

    @classmethod
    def from_params(cls, params, key_path):
        if "stiffness" not in params:
            raise InputError([Problem(f"{key_path}.stiffness", None, "a number > 0")])
        return cls(params, key_path)


@pytest.fixture
def fake_actuators(monkeypatch):
    registry = {"fake": FakeActuator}

    def get_actuator_type(name):
        try:
            return registry[name]
        except KeyError:
            raise KeyError(name) from None

    module = types.ModuleType("actuators")
    module.get_actuator_type = get_actuator_type
    module.available_actuator_types = lambda: [types.SimpleNamespace(name=n, error=None)
                                               for n in registry]
    monkeypatch.setitem(sys.modules, "actuators", module)
    return registry


CONTROL = dict(
    bearings=[{"name": "b1", "x": 0.0, "kxx": 1e6, "housing": {"mass": 0.8, "kxx": 5e6}}],
    sensors=[{"name": "px", "x": 0.25, "direction": "x", "gain": 7874.0}],
    actuators=[{"name": "ax1", "type": "fake", "on": "housing:b1", "direction": "-x",
                "params": {"stiffness": 1e6, "anything": {"nested": [1, 2]}}},
               {"name": "ax2", "type": "fake", "x": 0.75, "direction": "y",
                "params": {"stiffness": 2e6}}],
)


def test_actuators_and_pd_controller(fake_actuators):
    data = minimal(**CONTROL, controller={
        "type": "pd", "kp": "5.06", "kd": 0.004, "derivative_filter_hz": 2000,
        "loops": [{"sensor": "px", "actuator": "ax1"},
                  {"sensor": "px", "actuator": "ax2", "gain": -1}]})
    rig = rig_from_dict(data)
    ax1, ax2 = rig.actuators
    assert isinstance(ax1.model, FakeActuator)
    assert ax1.model.key_path == "actuators[0].params"
    assert ax1.model.params["anything"] == {"nested": [1, 2]}  # params are the plug-in's
    assert ax1.station.housing == "b1" and ax1.direction == "-x"
    assert ax2.station.x == 0.75 and ax2.model.key_path == "actuators[1].params"
    c = rig.controller
    assert c.type == "pd" and c.params == {"kp": 5.06, "kd": 0.004, "derivative_filter_hz": 2000.0}
    assert [(lp.sensor, lp.actuator, lp.gain) for lp in c.loops] == [("px", "ax1", 1.0),
                                                                     ("px", "ax2", -1.0)]


def test_transfer_function_controller(fake_actuators):
    data = minimal(**CONTROL, controller={
        "type": "transfer_function", "num": [1.0, "2e-3"], "den": [1.0, 1e-4, 0.0],
        "loops": [{"sensor": "px", "actuator": "ax2"}]})
    c = rig_from_dict(data).controller
    assert c.params["num"] == (1.0, 0.002) and c.params["den"] == (1.0, 1e-4, 0.0)


def test_plugin_problems_are_merged_with_the_rest(fake_actuators):
    data = minimal(**CONTROL)
    data["actuators"][1] = dict(data["actuators"][1], params={})
    data["actuators"].append({"name": "ax3", "type": "nonesuch", "x": 0.5, "direction": "x"})
    data["sensors"][0]["gain"] = 0
    with pytest.raises(InputError) as err:
        rig_from_dict(data, source="plug.yaml")
    by_path = {p.key_path: p for p in err.value.problems}
    assert set(by_path) == {"actuators[1].params.stiffness", "actuators[2].type",
                            "sensors[0].gain"}
    assert all(p.source == "plug.yaml" for p in err.value.problems)
    assert "fake" in by_path["actuators[2].type"].expected


def test_missing_actuator_package_is_a_problem(monkeypatch):
    monkeypatch.setitem(sys.modules, "actuators", None)  # makes `import actuators` fail
    data = minimal(actuators=[{"name": "a", "type": "x", "x": 0.5, "direction": "x"}])
    with pytest.raises(InputError) as err:
        rig_from_dict(data)
    (p,) = err.value.problems
    assert p.key_path == "actuators" and "not" in p.expected and "available" in p.expected
    rig_from_dict(minimal())  # rigs without actuators do not need the package


def test_analysis_block():
    rig = rig_from_dict(minimal(analysis={
        "sweep": {"start_rpm": 0, "stop_rpm": "1.2e4", "points": 601},
        "campbell": {"start_rpm": 100, "stop_rpm": 200, "points": 2},
        "modes": {"speed_rpm": 3000},
        "runup": {"start_rpm": 0, "stop_rpm": 12000, "duration_s": 10}}))
    a = rig.analysis
    assert a["sweep"] == {"start_rpm": 0.0, "stop_rpm": 12000.0, "points": 601}
    assert isinstance(a["sweep"]["points"], int)
    assert a["modes"] == {"speed_rpm": 3000.0, "count": 12}
    assert a["runup"]["duration_s"] == 10.0 and a["campbell"]["points"] == 2


def test_real_actuator_plugin_from_the_contract(tmp_path):
    pytest.importorskip("actuators.piezohydraulic")
    text = """
name: contract actuator
materials: {steel: {E: 2e11, G: 8e10, rho: 7800}}
shaft: [{length: 0.5, od: 0.05, material: steel}]
bearings: [{name: b1, x: 0.1, kxx: 1e6, housing: {mass: 0.8, kxx: 5.0e6}}]
sensors: [{name: px, x: 0.1651, direction: x, gain: 7874.0}]
actuators:
  - name: ax1
    type: piezohydraulic
    on: housing:b1
    direction: x
    params:
      piezo: {Ke: 33.0e6, KH: 15.0e6, m: 0.09, me: 0.023, CH: 500.0, d33n: 9.0e-7}
      hydraulic:
        G21_inv: {num: [1.36e6, 8.726], den: [1.0, 1.285e-4, 1.2638e-8]}
        G22:     {num: [-0.42, -1.189e-3], den: [1.0, 1.041e-3, 4.86e-7]}
  - {name: ax2, type: nonesuch, x: 0.2, direction: y}
controller: {type: pd, kp: 5.06, kd: 0.004, loops: [{sensor: px, actuator: ax1}]}
"""
    path = write(tmp_path, text)
    with pytest.raises(InputError) as err:
        load_rig(path)
    (p,) = err.value.problems
    assert p.key_path == "actuators[1].type" and "piezohydraulic" in p.expected
    rig = load_rig(write(tmp_path, text.replace("type: nonesuch", "type: piezohydraulic")
                         .replace("{name: ax2, type: piezohydraulic, x: 0.2, direction: y}",
                                  "{name: ax2, type: pusher, x: 0.2, direction: y, "
                                  "params: {k: 1.0e6, gain: 1.0e-6}}")))
    assert rig.actuators[0].model is not None and rig.actuators[0].station.housing == "b1"
    assert rig.actuators[1].model is not None
    bad = write(tmp_path, text.replace("Ke: 33.0e6", "Ke: -33.0e6"), name="bad.yaml")
    with pytest.raises(InputError) as err:
        load_rig(bad)
    paths = {p.key_path: p for p in err.value.problems}
    assert any(k.startswith("actuators[0].params.piezo") for k in paths), paths
    assert all(p.source == str(bad) for p in err.value.problems)


def test_python_callers_may_use_tuples_and_arrays():
    data = minimal(bearings=[{"x": 0.0, "kxx": {"speed_rpm": np.array([0.0, 100.0]),
                                                 "value": (1.0, 2.0)}}],
                   supports=[{"x": 1.0, "fix": ("x", "y")}])
    data["shaft"] = tuple(data["shaft"])
    rig = rig_from_dict(data)
    assert rig.bearings[0].coefficient("kxx").at(50.0) == pytest.approx(1.5)
    assert rig.supports[0].fix == ("x", "y")
    with pytest.raises(InputError) as err:  # a string is not a list of entries
        rig_from_dict(minimal(bearings="b1"))
    assert err.value.problems[0].key_path == "bearings"


def test_default_names_never_clash_with_given_ones():
    rig = rig_from_dict(minimal(bearings=[{"name": "b2", "x": 0.0}, {"x": 1.0}],
                                disks=[{"x": 0.5, "mass": 1.0, "Ip": 0.0, "Id": 0.0},
                                       {"name": "d1", "x": 0.6, "mass": 1.0, "Ip": 0.0,
                                        "Id": 0.0}]))
    names = [b.name for b in rig.bearings]
    assert names[0] == "b2" and names[1] != "b2" and names[1].startswith("b")
    assert rig.disks[1].name == "d1" and rig.disks[0].name not in ("d1", "")
    with pytest.raises(InputError) as err:  # the user's own clash is still refused
        rig_from_dict(minimal(bearings=[{"name": "b1", "x": 0.0}, {"name": "b1", "x": 1.0}]))
    assert err.value.problems[0].key_path == "bearings[1].name"
