"""Actuators that attach a moving mass, a stiffness or a damping to the rotor (structure()).

Reference: the same rotor with those parts written as a disk (mass, no inertia) and a
bearing (stiffness, damping) at the actuator's station: other elements, other rig keys,
the same physics, so modes and responses must agree to round-off.
"""
import copy

import numpy as np
import pytest

import rotorsim
from actuators import registry
from actuators.base import Actuator
from rotorsim.errors import InputError
from rotorsim.lti import tf
from rotorsim.rig import rig_from_dict
from tests.avc_helpers import avc_rig_dict

BL, R, MASS, K_SUSP = 20.0, 4.0, 0.5, 2.0e4


class VoiceCoil(Actuator):
    """A voice-coil shaker: force B l i, i = V / R; armature mass, suspension, back-emf damping."""
    type_name = "test_voice_coil"
    description = "voice coil with a moving armature (test)"

    def __init__(self, mass):
        self.mass = mass

    @classmethod
    def from_params(cls, params, key_path="params"):
        return cls(float(params.get("mass", MASS)))

    def channels(self):
        return tf([BL / R], [1.0]), tf([0.0], [1.0])

    def structure(self):
        return {"mass": self.mass, "stiffness": K_SUSP, "damping": BL**2 / R}


class ImproperCoil(VoiceCoil):
    type_name = "test_improper_coil"

    def channels(self):   # the moving mass written into the motion channel: -m s^2
        return tf([BL / R], [1.0]), tf([0.0, 0.0, -self.mass], [1.0])

    def structure(self):
        return {}


@pytest.fixture(autouse=True)
def coils(monkeypatch):
    monkeypatch.setitem(registry.BUILTINS, "test_voice_coil", f"{__name__}:VoiceCoil")
    monkeypatch.setitem(registry.BUILTINS, "test_improper_coil", f"{__name__}:ImproperCoil")


def with_coils(kind="test_voice_coil", mass=MASS):
    d = avc_rig_dict()
    d.pop("controller")
    d["actuators"] = [{"name": "vx", "type": kind, "x": 0.6, "direction": "x", "params": {"mass": mass}},
                      {"name": "vy", "type": kind, "x": 0.6, "direction": "-y", "params": {"mass": mass}}]
    d["sensors"] = [{"name": "sx", "x": 0.6, "direction": "x", "gain": 1.0}]
    return d


def as_disk_and_bearing():
    d = avc_rig_dict()
    d.pop("controller")
    d["actuators"], d["sensors"] = [], [{"name": "sx", "x": 0.6, "direction": "x", "gain": 1.0}]
    d["disks"].append({"name": "armature", "x": 0.6, "mass": MASS, "Ip": 0.0, "Id": 0.0})
    d["bearings"].append({"name": "suspension", "x": 0.6, "kxx": K_SUSP, "kyy": K_SUSP,
                          "cxx": BL**2 / R, "cyy": BL**2 / R})
    return d


def test_a_moving_mass_is_the_rotors_in_modes_and_responses():
    coil = rotorsim.build(rig_from_dict(with_coils(), source="<coils>"))
    ref = rotorsim.build(rig_from_dict(as_disk_and_bearing(), source="<disk and bearing>"))
    a, b = rotorsim.modes(coil, 3000.0, count=8), rotorsim.modes(ref, 3000.0, count=8)
    np.testing.assert_allclose(a.frequency_hz, b.frequency_hz, rtol=1e-9)
    np.testing.assert_allclose(a.damping_ratio, b.damping_ratio, rtol=1e-7, atol=1e-12)
    speeds = np.linspace(500.0, 9000.0, 41)
    sa = rotorsim.sweep(coil, speeds, at=[0.6], refine=False).station("x=0.6 x")
    sb = rotorsim.sweep(ref, speeds, at=[0.6], refine=False).station("x=0.6 x")
    np.testing.assert_allclose(sa, sb, rtol=1e-9)
    # and the mass matters: without it the first mode moves
    light = rotorsim.build(rig_from_dict(with_coils(mass=0.0), source="<light>"))
    assert abs(rotorsim.modes(light, 3000.0, count=8).frequency_hz[0] / a.frequency_hz[0] - 1) > 1e-3


def test_a_force_from_the_command_is_bl_over_r():
    coil = rotorsim.build(rig_from_dict(with_coils(), source="<coils>"))
    f = rotorsim.frequency_response(coil, 0.0, "vx", "vx.force", np.array([10.0, 500.0]))
    np.testing.assert_allclose(f.magnitude, BL / R,
                               rtol=1e-12)


def test_a_moving_mass_in_the_motion_channel_is_refused_with_the_way_out():
    with pytest.raises(InputError) as err:
        rig_from_dict(with_coils("test_improper_coil"), source="<improper>")
    text = err.value.problems[0].message()
    assert "actuators[0].type" in text and "structure()" in text and "proper" in text, text


def test_a_structure_with_a_negative_mass_is_refused():
    with pytest.raises(InputError, match=r"actuators\[0\]\.type.*its mass is -1"):
        rig_from_dict(with_coils(mass=-1.0), source="<negative>")


def test_a_changed_moving_mass_is_a_different_rotor_for_reuse():
    heavy = rotorsim.build(rig_from_dict(with_coils(), source="<coils>"))
    light = rotorsim.build(rig_from_dict(with_coils(mass=0.1), source="<coils>"), reuse=heavy)
    assert light.structure is not heavy.structure
