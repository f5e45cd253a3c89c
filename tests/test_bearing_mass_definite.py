"""Bearing mass coefficients: an unsymmetric one is solved, one that makes the kinetic energy
negative is refused by name (issue 22 item 7: run-ups ended in LinAlgError).

The rule (rotorsim/plant/conditioning.py): the symmetric part of the assembled M is positive
definite at every speed of the bearing mass tables.  Accepted models are checked against an
independent computation: the run-up's peak speed against the first critical speed that the
constant-speed eigen solution gives.
"""
import copy

import numpy as np
import pytest

import rotorsim
from rotorsim.cli import main
from rotorsim.errors import InputError
from rotorsim.rig import rig_from_dict

BASE = {
    "name": "bearing mass",
    "materials": {"steel": {"E": 2.11e11, "nu": 0.3, "rho": 7810.0}},
    "shaft": [{"length": 0.8, "od": 0.04, "material": "steel", "elements": 8}],
    "disks": [{"name": "d1", "x": 0.4, "od": 0.25, "id": 0.04, "width": 0.03, "material": "steel"}],
    "bearings": [{"name": "b1", "x": 0.0, "kxx": 5.0e7, "kyy": 5.0e7, "cxx": 200.0, "cyy": 200.0},
                 {"name": "b2", "x": 0.8, "kxx": 5.0e7, "kyy": 5.0e7, "cxx": 200.0, "cyy": 200.0}],
    "imbalance": [{"x": 0.4, "amount": 2.0e-5, "phase_deg": 0}],
}


def _rig(**mass):
    data = copy.deepcopy(BASE)
    data["bearings"][0].update(mass)
    return rig_from_dict(data, "bm.yaml")


@pytest.mark.parametrize("mass, key, found", [
    ({"mxx": -1.0, "myy": -1.0}, "bearings[0].mxx", -1.0),          # more than the end node's 0.36 kg
    ({"mxy": 0.3}, "bearings[0].mxy", 0.3),                          # cross terms with no direct mass
    ({"mxx": 0.2, "myy": 0.2, "mxy": 1.5, "myx": 1.5}, "bearings[0].mxy", 1.5),
    ({"myy": {"speed_rpm": [0, 3000], "value": [0.0, -3.0]}}, "bearings[0].myy", "-3.0 at 3000 rpm"),
])
def test_an_indefinite_mass_is_refused_by_its_key(mass, key, found):
    with pytest.raises(InputError) as err:
        rotorsim.build(_rig(**mass))
    (p,) = err.value.problems
    assert p.key_path == key and p.value == found and "positive definite" in p.expected


def test_the_cli_refuses_it_with_exit_2(tmp_path, capsys):
    import yaml
    data = copy.deepcopy(BASE)
    data["bearings"][0].update(mxx=-1.0, myy=-1.0)
    path = tmp_path / "neg.yaml"
    path.write_text(yaml.safe_dump(data))
    for command in (["runup", str(path), "--from-rpm", "0", "--to-rpm", "3000", "--duration-s", "0.2"],
                    ["modes", str(path)], ["stability", str(path), "--from-rpm", "0", "--to-rpm", "3000"]):
        assert main(command) == 2
        assert "bearings[0].mxx" in capsys.readouterr().err


# an unsymmetric mass is not conservative: the model says the rotor is (weakly) unstable,
# and the run-up says so too, which is a result about the model, not a failure
@pytest.mark.filterwarnings("ignore:the rotor is unstable")
@pytest.mark.parametrize("mass", [{"mxx": -0.1, "myy": -0.1},                      # negative, smaller than the node's
                                  {"mxx": 0.3, "myy": 0.3, "mxy": 0.2, "myx": 0.05}])   # unsymmetric, definite part
def test_accepted_masses_run_up_through_the_critical_speed(mass):
    rig = _rig(**mass)
    # the first forward critical speed: where the forward mode's frequency (gyroscopically
    # stiffened by the disk) equals the running speed, by fixed-point iteration on the eigen solution
    crit = 60.0 * rotorsim.modes(rig, 0.0, count=2).frequency_hz[0]
    for _ in range(8):
        m = rotorsim.modes(rig, crit, count=4)
        crit = 60.0 * float(m.frequency_hz[[w == "forward" for w in m.whirl]][0])
    duration = 2.0
    r = rotorsim.runup(rig, 0.0, 1.5 * crit, duration)
    assert r.divergence is None and np.all(np.isfinite(r.envelope_m))
    peak = r.speed_rpm[int(np.argmax(r.envelope_m[:, 0]))]
    # a lightly damped resonance passed at a constant acceleration a peaks late by about
    # 2 sqrt(eta), eta = a / w^2 (Lewis 1932, "Vibration during acceleration through a critical
    # speed", Trans. ASME 54; here eta = 0.0019, a lag of about 9 %): between the critical and 3 sqrt(eta)
    w = crit * np.pi / 30
    eta = (1.5 * w / duration) / w ** 2
    assert crit * 0.99 < peak < crit * (1 + 3 * np.sqrt(eta)), (peak, crit, eta)
