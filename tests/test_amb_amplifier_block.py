"""The AMB amplifier as a diagram block: an ``amplifier`` block between a ``pd`` block and the
AMB (whose own amplifier is then 1 A/V, ideal) closes the same loop as the amplifier folded
into the actuator.  Reference: the closed-form rigid-body poles of tests/test_amb_rotor.py,
``(m s^2 - 2 ks)(1 + s / w_b) + 2 ki gain g_s (kp + kd s) = 0`` per plane, translation
and tilt.
"""
import copy

import numpy as np

from rotorsim.analysis.stability import plant_poles
from rotorsim.plant import build
from rotorsim.rig.loader import rig_from_dict
from tests.test_amb_rotor import AMP, KD, KP, assert_poles_found, rig_dict, rigid_poles

BANDWIDTH_HZ = 300.0


def diagram_rig():
    d = copy.deepcopy(rig_dict())
    blocks, links = [], []
    for a in d["actuators"]:
        a["params"] = dict(a["params"], amplifier={"gain": 1.0})
        axis = a["name"][1:]                       # "1x": probe p1x drives AMB m1x
        blocks += [{"name": f"c{axis}", "type": "pd", "kp": KP, "kd": KD},
                   {"name": f"amp{axis}", "type": "amplifier", "gain": AMP, "bandwidth_hz": BANDWIDTH_HZ}]
        links += [{"from": f"p{axis}", "to": f"c{axis}"}, {"from": f"c{axis}", "to": f"amp{axis}"},
                  {"from": f"amp{axis}", "to": a["name"]}]
    d["controller"] = {"type": "diagram", "blocks": blocks, "connections": links}
    return rig_from_dict(d)


def test_an_amplifier_block_adds_its_lag_as_the_folded_amplifier_does():
    poles = plant_poles(build(diagram_rig(), loop="closed"), 0.0)
    want = rigid_poles(0.0, bandwidth_hz=BANDWIDTH_HZ)
    low = poles[np.abs(poles) < 5 * np.max(np.abs(want))]
    assert low.size == want.size
    assert_poles_found(want, low, 1e-4)
