"""``rotorsim actuator RIG NAME --freq-hz F`` prints the responses asked for, and a static
gain that is zero is printed as 0, not as its round-off (issue 23, item 12b, c).

Reference: a voice coil with its coil inductance, H_command = B l / (R + L s) and
H_motion = -(B l)^2 s / (R + L s) (the back-emf force), evaluated here directly at
s = 2 pi j f; H_motion(0) = 0 exactly.  The two channels share their pole, so the
realization is reduced (minreal) and its static gain carries round-off (-4.7e-10 N/m).
"""
import re

import numpy as np
import pytest
import yaml

from actuators import registry
from actuators.base import Actuator
from rotorsim.cli import main
from rotorsim.lti import tf
from tests.avc_helpers import avc_rig_dict

R, L, BL = 8.0, 5.0e-4, 35.0


class InductiveCoil(Actuator):
    type_name = "test_inductive_coil"
    description = "voice coil with inductance (test)"

    @classmethod
    def from_params(cls, params, key_path="params"):
        return cls()

    def channels(self):   # coefficients in ascending powers of s
        return tf([BL], [R, L]), tf([0.0, -BL**2], [R, L])


@pytest.fixture
def rig(tmp_path, monkeypatch):
    monkeypatch.setitem(registry.BUILTINS, "test_inductive_coil", f"{__name__}:InductiveCoil")
    d = avc_rig_dict()
    for a in d["actuators"]:
        a["type"], a["params"] = "test_inductive_coil", {}
    path = tmp_path / "coil.yaml"
    path.write_text(yaml.safe_dump(d))
    return str(path), d["actuators"][0]["name"]


def phase_error(deg, h):
    """Degrees between a printed phase and ``h``'s (the listing's phase may be unwrapped)."""
    return abs((deg - np.degrees(np.angle(h)) + 180.0) % 360.0 - 180.0)


def test_the_round_off_is_there_to_hide():
    # the test below means something only if the realization's gain is not exactly 0
    hm0 = InductiveCoil().static_gains()[1]
    assert hm0 != 0.0 and abs(hm0) < 1e-12 * BL**2 / L


def test_responses_at_the_asked_frequencies_with_units(rig, capsys):
    path, name = rig
    f = [10.0, 3000.0]
    assert main(["actuator", path, name, "--freq-hz", *map(str, f)]) == 0
    out = capsys.readouterr().out
    assert "N/V" in out and "N/m" in out
    assert re.search(r"force/motion 0 N/m", out), out          # not -4.7e-10 N/m
    header = out.splitlines().index(next(ln for ln in out.splitlines() if ln.startswith("response:")))
    rows = [ln.split() for ln in out.splitlines()[header + 1:header + 1 + len(f)]]
    for fk, row in zip(f, rows):
        s = 2j * np.pi * fk
        hc, hm = BL / (R + L * s), -BL**2 * s / (R + L * s)
        got = [float(v) for v in row]
        assert got[0] == pytest.approx(fk)
        assert got[1] == pytest.approx(abs(hc), rel=1e-5)
        assert phase_error(got[2], hc) <= 0.006                    # printed to 0.01 degree
        assert got[3] == pytest.approx(abs(hm), rel=1e-5)
        assert phase_error(got[4], hm) <= 0.006


def test_without_freq_hz_no_listing(rig, capsys):
    path, name = rig
    assert main(["actuator", path, name]) == 0
    assert "response:" not in capsys.readouterr().out     # 301 default points are for --json/--out
