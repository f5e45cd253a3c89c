"""ISO 14839-2 displacement zones of AMB stations in a sweep, against a hand computation.

The rotor: the rigid rotor on two AMBs of tests/test_amb_rotor.py (closed forms there).
An imbalance ``U`` at the centre drives translation only, so the orbit at either AMB is
the circle of radius ``|X| = |U W^2 / (2 k_eq - m W^2 + 2 i c_eq W)|``; its major
semi-axis is ``|X|``.  ISO 14839-2:2004 grades the peak over the speeds against the
auxiliary bearings' minimum radial clearance ``Cmin``: A below 0.3 Cmin, B below 0.4,
C below 0.5, D above.
"""
import copy
import math

import numpy as np
import pytest

import rotorsim
from rotorsim.analysis.amb_zones import zone
from rotorsim.errors import InputError
from rotorsim.rig.loader import rig_from_dict
from tests.test_amb_rotor import C_EQ, K_EQ, MASS, U, rig_dict

SPEEDS = np.linspace(500.0, 20000.0, 40)


def peak_by_hand():
    w = SPEEDS * 2 * math.pi / 60
    x = np.abs(U * w ** 2 / (2 * K_EQ - MASS * w ** 2 + 2j * C_EQ * w))
    return float(np.max(x)), float(SPEEDS[int(np.argmax(x))])


def with_clearances(clearances: dict):
    d = rig_dict()
    for a in d["actuators"]:
        a["params"] = copy.deepcopy(a["params"])
        if a["name"] in clearances:
            a["params"]["clearance_m"] = clearances[a["name"]]
    return d


def test_zone_limits_are_the_standard_fractions():
    assert [zone(f) for f in (0.0, 0.2999, 0.3, 0.3999, 0.4, 0.4999, 0.5, 2.0)] == \
        ["A", "A", "B", "B", "C", "C", "D", "D"]


@pytest.mark.filterwarnings("ignore:a peak near")
def test_each_amb_station_is_graded_by_its_orbit_over_the_clearance():
    peak, at = peak_by_hand()
    # station 1: Cmin = peak / 0.35 (zone B); station 2: x gives a wide clearance, y a
    # narrow one, peak / 0.45 (zone C): the smaller is the station's Cmin
    c1, c2 = peak / 0.35, peak / 0.45
    rig = rig_from_dict(with_clearances({"m1x": c1, "m1y": c1, "m2x": 10 * c2, "m2y": c2}))
    res = rotorsim.sweep(rig, SPEEDS, avc=True, refine=False)
    z1, z2 = res.displacement_zones
    assert z1.actuators == ("m1x", "m1y") and z2.actuators == ("m2x", "m2y")
    assert (z1.x_m, z2.x_m) == (0.0, 0.4)
    assert (z1.clearance_m, z2.clearance_m) == (c1, c2)
    for z, frac in ((z1, 0.35), (z2, 0.45)):
        assert z.peak_major_semi_axis_m == pytest.approx(peak, rel=1e-3)   # rigid: the shaft is 1000x steel
        assert z.fraction_of_clearance == pytest.approx(frac, rel=1e-3)
        assert z.speed_rpm == at
    assert (z1.zone, z2.zone) == ("B", "C")
    d = res.to_dict()["iso14839_2_zones"]
    assert [e["zone"] for e in d] == ["B", "C"] and d[0]["actuators"] == ["m1x", "m1y"]
    assert "zone B" in res.summary() and "zone C" in res.summary()


@pytest.mark.filterwarnings("ignore:a peak near")
def test_no_clearance_no_zones():
    res = rotorsim.sweep(rig_from_dict(rig_dict()), SPEEDS[:3], avc=True, refine=False)
    assert res.displacement_zones == [] and "iso14839_2_zones" not in res.to_dict()


@pytest.mark.parametrize("value, expected", [(0.0, "> 0"), (-1e-4, "> 0"), (5.0e-4, "below the air gap"),
                                             (1.0e-3, "below the air gap")])
def test_a_clearance_not_inside_the_gap_is_refused(value, expected):
    with pytest.raises(InputError) as e:
        rig_from_dict(with_clearances({"m2y": value}))
    p = e.value.problems[0]
    assert p.key_path.endswith("actuators[3].params.clearance_m"), p.key_path
    assert expected in p.expected
