"""passive_rotor: a cheap sufficient condition for stability, and the sweep's warning."""
import warnings

import numpy as np
import pytest

import rotorsim
from rotorsim.analysis.passivity import passive_rotor
from rotorsim.rig import rig_from_dict

RIGS = {name: rotorsim.load_rig(f"rigs/{name}.yaml") for name in
        ("friswell_5_9_1", "nelson_mcvaugh", "simply_supported", "housing_example", "internal_damping")}


def _one_bearing_rig(**coefficients):
    return rig_from_dict({
        "name": "t", "materials": {"s": {"E": 2.1e11, "nu": 0.3, "rho": 7800.0}},
        "shaft": [{"length": 1.0, "od": 0.05, "material": "s", "elements": 6}],
        "bearings": [{"name": "a", "x": 0.0, "kxx": 1e7, "kyy": 1e7, "cxx": 100.0, "cyy": 100.0},
                     dict({"name": "b", "x": 1.0}, **coefficients)],
        "imbalance": [{"x": 0.5, "amount": 1e-4}],
    }, source="<t>")


@pytest.mark.parametrize("name, passive", [
    ("friswell_5_9_1", True), ("nelson_mcvaugh", True), ("simply_supported", True),
    ("housing_example", False),        # cross-coupled bearing, kxy != kyx
    ("internal_damping", False),       # circulatory term of internal shaft damping
])
def test_passive_rotor_of_the_rigs(name, passive):
    assert passive_rotor(RIGS[name], [0.0, 12000.0]) is passive


@pytest.mark.parametrize("name", ["friswell_5_9_1", "nelson_mcvaugh"])
def test_a_passive_rotor_is_stable_by_eigenvalues(name):
    speeds = np.linspace(0.0, 30000.0 if name == "nelson_mcvaugh" else 10000.0, 7)
    assert passive_rotor(RIGS[name], speeds)
    assert rotorsim.stability(RIGS[name], speeds).stable


def test_table_points_inside_the_range_are_checked():
    # cxx dips below zero at 5000 rpm only: fine on 0..2000 rpm, not on 0..10000 rpm
    rig = _one_bearing_rig(kxx=1e7, kyy=1e7, cyy=100.0,
                           cxx={"speed_rpm": [0, 5000, 10000], "value": [100.0, -50.0, 100.0]})
    assert passive_rotor(rig, [0.0, 2000.0])
    assert not passive_rotor(rig, [0.0, 10000.0])
    # symmetric cross-coupling inside a positive definite block is still passive
    assert passive_rotor(_one_bearing_rig(kxx=1e7, kyy=1e7, kxy=2e6, kyx=2e6), [0.0, 1.0])
    assert not passive_rotor(_one_bearing_rig(kxx=1e7, kyy=1e7, kxy=2e6), [0.0, 1.0])


def test_sweep_warns_through_an_unstable_range_only():
    with pytest.warns(RuntimeWarning, match="the rotor is unstable at"):
        rotorsim.sweep(RIGS["internal_damping"], np.linspace(0.0, 12000.0, 25))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rotorsim.sweep(RIGS["housing_example"], np.linspace(0.0, 3000.0, 25))
        rotorsim.sweep(RIGS["internal_damping"], np.linspace(0.0, 4000.0, 25))


def test_check_says_whether_the_bare_rotor_can_go_unstable(capsys):
    from rotorsim.cli import main

    assert main(["check", "rigs/friswell_5_9_1.yaml"]) == 0
    assert "cannot become unstable" in capsys.readouterr().out
    assert main(["check", "rigs/housing_example.yaml"]) == 0
    assert "may become unstable" in capsys.readouterr().out
