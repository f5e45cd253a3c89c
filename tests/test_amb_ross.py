"""rigs/amb_rotor_example.yaml against ROSS's AMB example rotor: the unbalance response.

Reference: tests/data/ross_amb_example.json, made by benchmarks/ross_amb_reference.py with
ROSS (its version in the file) in a separate venv, from ROSS's own
``rotor_example_amb_general_controllers()`` (origin doi.org/10.14393/ufu.di.2015.186).
ROSS replaces each AMB by speed-synchronous coefficients, ``k_eq(W) = ks + ki k_amp k_sense
Re C(iW)`` and ``c_eq(W) = ki k_amp k_sense Im C(iW) / W``; rotorsim keeps the AMBs, probes
and PID blocks as a closed loop and solves it at ``s = i W``.  A steady state at 1X is the
same either way, so the two must agree to round-off, at every node, in x and y, complex
(magnitude and phase).
"""
import json
import math
import os
import warnings

import numpy as np
import pytest

import rotorsim
from actuators.magnetic_bearing import bias_constants

HERE = os.path.dirname(os.path.abspath(__file__))
RIG = "rigs/amb_rotor_example.yaml"


@pytest.fixture(scope="module")
def ross():
    with open(os.path.join(HERE, "data", "ross_amb_example.json")) as f:
        return json.load(f)


@pytest.fixture(scope="module")
def ours(ross):
    rig = rotorsim.load_rig(RIG)
    with warnings.catch_warnings():      # 20 speeds are coarser than the 6340 rpm peak: as meant
        warnings.simplefilter("ignore")
        res = rotorsim.sweep(rig, np.array(ross["speed_rpm"]), refine=False, check_stability=False)
    return rig, res


def complex_of(block):
    return np.array(block["re"]) + 1j * np.array(block["im"])


def test_the_mesh_is_ross_node_by_node(ross, ours):
    _, res = ours
    np.testing.assert_allclose(res.node_positions, ross["node_positions_m"], rtol=0, atol=1e-12)


def test_the_amb_constants_are_ross(ross, ours):
    rig, _ = ours
    a = ross["amb"]
    p = rig.actuators[0].params
    ki, ks = bias_constants(p["gap"], p["bias_current"], p["pole_area"], p["turns"], p["pole_angle_deg"])
    # ROSS stores ks as a (negative) bearing stiffness; rotorsim's is its magnitude
    assert ki == pytest.approx(a["ki_n_per_a"], rel=1e-12)
    assert ks == pytest.approx(-a["ks_n_per_m"], rel=1e-12)
    assert math.radians(p["pole_angle_deg"]) == pytest.approx(a["alpha"], rel=1e-14)


def test_the_closed_loop_unbalance_response_is_ross_at_20_speeds(ross, ours):
    _, res = ours
    assert len(ross["speed_rpm"]) == 20
    for ax, theirs in (("x", complex_of(ross["x"])), ("y", complex_of(ross["y"]))):
        mine = res.node_x if ax == "x" else res.node_y
        scale = np.max(np.abs(theirs), axis=1, keepdims=True)    # per speed: the largest node
        err = np.max(np.abs(mine - theirs) / scale)
        assert err < 1e-6, f"{ax}: largest difference {err:.2e} of the speed's largest amplitude"
    # at the AMBs themselves (nodes 12 and 43), each against its own amplitude
    for n in ross["amb"]["nodes"]:
        for mine, block in ((res.node_x, ross["x"]), (res.node_y, ross["y"])):
            np.testing.assert_allclose(mine[:, n], complex_of(block)[:, n], rtol=1e-6)
