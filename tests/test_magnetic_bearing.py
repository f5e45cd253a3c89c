"""The ``magnetic_bearing`` actuator: its bias linearization, limits, CLI output, statics, refusals.

References written here, not taken from the module: the differential-pair force law of
Schweitzer & Maslen, *Magnetic Bearings* (Springer 2009) (two magnets ``k i^2 /
g^2``, ``k = mu0 n^2 A cos(alpha) / 4``, currents ``i0 +- ic``, gaps ``g0 -+ x``),
differentiated numerically; the coil voltage ``R i + L di/dt``; and the statics of a beam
on two point supports.
"""
import json
import math

import numpy as np
import pytest
import yaml

from actuators import get_actuator_type
from rotorsim.cli import main
from rotorsim.errors import InputError

MU0 = 4e-7 * math.pi
GEO = {"gap": 5.0e-4, "bias_current": 2.0, "pole_area": 3.0e-4, "turns": 100, "pole_angle_deg": 22.5}


def make(params, key_path="actuators[0].params"):
    return get_actuator_type("magnetic_bearing").from_params(params, key_path=key_path)


def pair_force(ic, x, g0=5.0e-4, i0=2.0, area=3.0e-4, n=100, alpha_deg=22.5):
    """The nonlinear force of the differential pair along +x (the magnet at +x pulls)."""
    k = MU0 * n ** 2 * area * math.cos(math.radians(alpha_deg)) / 4
    return k * ((i0 + ic) ** 2 / (g0 - x) ** 2 - (i0 - ic) ** 2 / (g0 + x) ** 2)


@pytest.mark.parametrize("geo", [GEO, dict(GEO, gap=8.0e-4, bias_current=3.5, turns=240, pole_angle_deg=0.0)])
def test_ki_ks_are_the_slopes_of_the_force_law(geo):
    amb = make(dict(geo))
    kw = dict(g0=geo["gap"], i0=geo["bias_current"], area=geo["pole_area"], n=geo["turns"],
              alpha_deg=geo["pole_angle_deg"])
    di, dx = 1e-4 * geo["bias_current"], 1e-5 * geo["gap"]
    ki = (pair_force(di, 0.0, **kw) - pair_force(-di, 0.0, **kw)) / (2 * di)
    ks = (pair_force(0.0, dx, **kw) - pair_force(0.0, -dx, **kw)) / (2 * dx)
    assert amb.ki == pytest.approx(ki, rel=1e-7) and amb.ks == pytest.approx(ks, rel=1e-7)
    assert amb.ks > 0     # the force points the way the rotor moved
    hc0, hm0 = amb.static_gains()
    assert hc0 == pytest.approx(ki, rel=1e-7) and hm0 == pytest.approx(ks, rel=1e-7)


def test_amplifier_is_folded_into_the_command_channel():
    amb = make(dict(GEO, amplifier={"gain": 0.5, "bandwidth_hz": 800.0}))
    f = np.array([10.0, 800.0, 5000.0])
    hc, hm = amb.frequency_response(f)
    want = amb.ki * 0.5 / (1 + 1j * f / 800.0)
    np.testing.assert_allclose(hc, want, rtol=1e-12)
    np.testing.assert_allclose(hm, amb.ks, rtol=1e-12)
    assert amb.order == 1 and amb.poles()[0].real == pytest.approx(-2 * math.pi * 800.0)


@pytest.mark.parametrize("i_max", [3.0, 4.0, 7.0])
def test_load_capacity_from_the_force_law(i_max):
    amb = make(dict(GEO, current_limit_a=i_max))
    cap = amb.load_capacity()
    i0 = 2.0
    ic = min(i_max - i0, i0)   # both coil currents i0 +- ic stay within [0, i_max]
    assert cap["control_current_a"] == pytest.approx(ic)
    assert cap["linear_n"] == pytest.approx(pair_force(ic, 0.0), rel=1e-12)   # exact at the centre
    k = MU0 * 100 ** 2 * 3.0e-4 * math.cos(math.radians(22.5)) / 4
    assert cap["saturated_n"] == pytest.approx(k * i_max ** 2 / 5.0e-4 ** 2, rel=1e-12)
    assert cap["saturated_n"] >= cap["linear_n"] * (1 - 1e-12)


def test_coil_slew_and_power_bandwidth_from_the_coil_voltage():
    L, R, V = 5.0e-3, 1.5, 48.0
    amb = make(dict(GEO, current_limit_a=4.0, coil={"inductance_h": L, "resistance_ohm": R,
                                                      "supply_voltage_v": V}))
    lim = amb.coil_limits()
    assert lim["force_slew_n_per_s"] == pytest.approx(amb.ki * (V - R * 2.0) / L)
    # at the power bandwidth the capacity current's sinusoid needs exactly the supply voltage
    w = 2 * math.pi * lim["power_bandwidth_hz"]
    ic = amb.load_capacity()["control_current_a"]
    t = np.linspace(0, 2 * math.pi / w, 20001)
    v = R * (2.0 + ic * np.sin(w * t)) + L * ic * w * np.cos(w * t)
    assert np.max(v) == pytest.approx(V, rel=1e-6)


def test_constants_and_geometry_forms_are_the_same_model():
    a = make(dict(GEO, current_limit_a=4.0))
    b = make({"ki": a.ki, "ks": a.ks, "bias_current": 2.0, "current_limit_a": 4.0})
    f = np.logspace(0, 4, 9)
    for ha, hb in zip(a.frequency_response(f), b.frequency_response(f)):
        np.testing.assert_array_equal(ha, hb)
    assert a.load_capacity() == b.load_capacity()


REFUSALS = [
    ({"gap": 0.0}, "actuators[0].params.gap"),
    ({"gap": -1e-3}, "actuators[0].params.gap"),
    ({"turns": 0}, "actuators[0].params.turns"),
    ({"pole_area": -3e-4}, "actuators[0].params.pole_area"),
    ({"bias_current": 0.0}, "actuators[0].params.bias_current"),
    ({"current_limit_a": 0.0}, "actuators[0].params.current_limit_a"),
    ({"current_limit_a": 1.5}, "actuators[0].params.current_limit_a"),     # below the 2 A bias
    ({"current_limit_a": 2.0}, "actuators[0].params.current_limit_a"),     # no capacity left
    ({"pole_angle_deg": 90.0}, "actuators[0].params.pole_angle_deg"),
    ({"ki": 27.0}, "actuators[0].params.gap"),                             # both forms at once
    ({"amplifier": {"gain": 0.0}}, "actuators[0].params.amplifier.gain"),
    ({"amplifier": {"gain": 1.0, "bw": 3.0}}, "actuators[0].params.amplifier.bw"),
    ({"coil": {"inductance_h": 1e-3, "resistance_ohm": 10.0, "supply_voltage_v": 12.0}},
     "actuators[0].params.coil.supply_voltage_v"),                        # cannot hold 2 A
    ({"gapp": 5e-4}, "actuators[0].params.gapp"),
]


@pytest.mark.parametrize("change,key", REFUSALS)
def test_bad_params_are_refused_with_their_key_path(change, key):
    with pytest.raises(InputError) as err:
        make(dict(GEO, **change))
    assert key in str(err.value)


@pytest.mark.parametrize("params,key", [({"ki": 0.0, "ks": 1e5}, "ki"), ({"ki": 27.0, "ks": -1e5}, "ks"),
                                        ({"ki": 27.0}, "ks")])
def test_bad_constants_are_refused(params, key):
    with pytest.raises(InputError) as err:
        make(params)
    assert f"actuators[0].params.{key}" in str(err.value)


def test_constants_with_a_limit_need_the_bias():
    with pytest.raises(InputError, match=r"actuators\[0\]\.params\.bias_current"):
        make({"ki": 27.0, "ks": 1e5, "current_limit_a": 4.0})


def _rig(tmp_path, change=None, supports=None, disk_x=0.2, ends=(0.0, 0.4)):
    data = yaml.safe_load(open("rigs/amb_jeffcott.yaml"))
    data["disks"][0]["x"] = disk_x
    for a, s in zip(data["actuators"], data["sensors"]):
        a["x"] = s["x"] = ends[0] if a["name"].startswith("m1") else ends[1]
        a["params"] = dict(a["params"], **(change or {}))
    if supports:
        data["supports"] = supports
    path = tmp_path / "amb.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize("change,key", [({"gap": 0.0}, "actuators[0].params.gap"),
                                        ({"turns": -5}, "actuators[0].params.turns"),
                                        ({"pole_area": 0.0}, "actuators[0].params.pole_area"),
                                        ({"bias_current": -2.0}, "actuators[0].params.bias_current"),
                                        ({"bias_current": 5.0}, "actuators[0].params.current_limit_a")])
def test_cli_refuses_bad_amb_params_with_exit_2(tmp_path, capsys, change, key):
    assert main(["check", str(_rig(tmp_path, change))]) == 2
    err = capsys.readouterr().err
    assert key in err and "Traceback" not in err


def test_an_amb_on_a_supported_dof_is_refused(tmp_path, capsys):
    path = _rig(tmp_path, supports=[{"x": 0.0, "fix": ["x", "y"]}])
    assert main(["check", str(path)]) == 2
    err = capsys.readouterr().err
    assert "actuators[0].x" in err and "held by a support" in err


def test_the_shipped_rig_is_accepted_without_allow_unstable(capsys):
    assert main(["check", "rigs/amb_jeffcott.yaml"]) == 0
    out = capsys.readouterr().out
    assert "AMB m1y at rest, centred" in out and "margin" in out and "off centre by -85.7 um" in out


@pytest.mark.parametrize("disk_x", [0.2, 0.3])
def test_static_currents_are_the_beam_reactions(tmp_path, capsys, disk_x):
    assert main(["check", str(_rig(tmp_path, disk_x=disk_x)), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    g, span = 9.80665, 0.4
    # two point supports at 0 and 0.4 m: a statically determinate beam
    w_shaft, w_disk = d["shaft_mass_kg"] * g, d["disk_mass_kg"] * g
    r2 = w_shaft / 2 + w_disk * disk_x / span
    r1 = w_shaft + w_disk - r2
    loads = d["amb_static_loads"]
    amb = make(dict(GEO, current_limit_a=4.0))
    assert loads["m1y"]["load_n"] == pytest.approx(r1, rel=1e-9)
    assert loads["m2y"]["load_n"] == pytest.approx(r2, rel=1e-9)
    assert loads["m1x"]["load_n"] == pytest.approx(0.0, abs=1e-9 * r1)
    assert loads["m2y"]["static_current_a"] == pytest.approx(r2 / amb.ki, rel=1e-9)
    assert loads["m2y"]["margin_n"] == pytest.approx(amb.ki * 2.0 - r2, rel=1e-9)


def test_static_currents_not_determined_when_the_rotor_is_not_held(tmp_path, capsys):
    # both AMB planes at one station: the rotor can tilt about it at rest
    assert main(["check", str(_rig(tmp_path, ends=(0.0, 0.0)))]) == 0
    assert "not determined" in capsys.readouterr().out


def test_actuator_cli_prints_the_amb_numbers_with_units(tmp_path, capsys):
    path = _rig(tmp_path, {"amplifier": {"gain": 0.5, "bandwidth_hz": 1000.0},
                           "coil": {"inductance_h": 5e-3, "resistance_ohm": 1.5, "supply_voltage_v": 48.0}})
    assert main(["actuator", str(path), "m1x", "--freq-hz", "1", "1000"]) == 0
    out = capsys.readouterr().out
    for text in ("ki 27.8636 N/A", "ks 111454 N/m", "0.5 A/V", "bandwidth 1000 Hz",
                 "load capacity at the centre: 55.7271 N", "N/s", "power bandwidth"):
        assert text in out, text
    assert main(["actuator", str(path), "m1x", "--freq-hz", "1", "1000", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)["magnetic_bearing"]
    assert d["ki_n_per_a"] == pytest.approx(27.8636, rel=1e-5)
    assert d["load_capacity"]["linear_n"] == pytest.approx(2 * d["ki_n_per_a"])


def test_the_docs_example_loads_as_written(tmp_path, capsys):
    import re
    from pathlib import Path
    doc = (Path(__file__).resolve().parents[1] / "docs" / "actuators.md").read_text()
    section = doc[doc.index("### Magnetic bearing"):doc.index("## Numerics: realizations")]
    (block,) = re.findall(r"```yaml\n(.*?)```", section, flags=re.S)
    data = yaml.safe_load(open("rigs/amb_jeffcott.yaml"))
    data["actuators"] = yaml.safe_load(block)["actuators"]
    data["controller"]["loops"] = [{"sensor": "p1x", "actuator": "m1x"}]
    path = tmp_path / "doc.yaml"
    path.write_text(yaml.safe_dump(data))
    assert main(["actuator", str(path), "m1x", "--freq-hz", "10"]) == 0
    out = capsys.readouterr().out
    assert "ki 27.8636 N/A" in out and "bandwidth 2000 Hz" in out and "power bandwidth" in out


def test_an_amb_on_a_housing_carries_that_bearings_reaction(tmp_path, capsys):
    data = yaml.safe_load(open("rigs/amb_jeffcott.yaml"))
    data["disks"][0]["x"] = 0.3
    data["bearings"] = [{"name": "b1", "x": 0.0, "kxx": 2e7, "kyy": 2e7},
                        {"name": "b2", "x": 0.4, "kxx": 2e7, "kyy": 2e7,
                         "housing": {"mass": 5.0, "kxx": 1e6, "kyy": 1e6, "cxx": 500.0, "cyy": 500.0}}]
    amb = dict(data["actuators"][0], name="h2y", direction="y", on="housing:b2")
    del amb["x"]
    data["actuators"] = [amb]
    data["sensors"] = [{"name": "h", "on": "housing:b2", "direction": "y", "gain": 1.0e4}]
    data["controller"]["loops"] = [{"sensor": "h", "actuator": "h2y"}]
    path = tmp_path / "housing.yaml"
    path.write_text(yaml.safe_dump(data))
    assert main(["check", str(path), "--json"]) == 0          # no allow_unstable needed
    d = json.loads(capsys.readouterr().out)
    g = 9.80665
    # the housing held at its centre: the shaft on two supports, b2's reaction through it
    r2 = d["shaft_mass_kg"] * g / 2 + d["disk_mass_kg"] * g * 0.3 / 0.4
    assert d["amb_static_loads"]["h2y"]["load_n"] == pytest.approx(r2, rel=1e-9)


def test_neither_form_is_one_clear_problem():
    with pytest.raises(InputError) as err:
        make({"amplifier": {"gain": 1.0}}, key_path="actuators[2].params")
    (p,) = err.value.problems
    assert p.key_path == "actuators[2].params" and "ki" in p.expected and "gap" in p.expected


def test_only_the_builtin_class_is_exempt_from_the_sign_rule():
    from actuators.magnetic_bearing import MagneticBearing
    from rotorsim.rig.actuator_sign import check_motion_sign
    from rotorsim.rig.validate import Checker

    class LookAlike(MagneticBearing):     # same type_name, another module: not the built-in
        pass

    ck = Checker("<test>")
    assert check_motion_sign(ck, make(dict(GEO)), {}, "actuators[0].params", False)
    assert not check_motion_sign(ck, LookAlike(27.0, 1e5), {}, "actuators[0].params", False)
    assert "negative stiffness" in ck.problems[0].message()
