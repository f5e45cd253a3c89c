"""Modes of a mesh whose every node is held: refused by name, not ``argmax of an empty sequence``.

Issue 22 item 8: one shaft element between two pinned supports leaves only rotations free, so
a mode has no lateral motion at any node (nothing to normalize, classify or plot).  Two
elements already give the pinned-pinned frequency (checked against the closed form).
"""
import math

import pytest

import rotorsim
from rotorsim.cli import main
from rotorsim.errors import InputError
from rotorsim.rig import rig_from_dict

E, RHO, D, L = 2.11e11, 7810.0, 0.04, 0.8


def _rig(elements):
    return rig_from_dict({"name": "pinned", "beam": "euler",
                          "materials": {"steel": {"E": E, "nu": 0.3, "rho": RHO}},
                          "shaft": [{"length": L, "od": D, "material": "steel", "elements": elements}],
                          "supports": [{"x": 0.0, "fix": ["x", "y"]}, {"x": L, "fix": ["x", "y"]}]}, "one.yaml")


def test_one_element_between_supports_is_refused_by_modes_and_campbell():
    for run in (lambda r: rotorsim.modes(r, 0.0, count=2), lambda r: rotorsim.campbell(r, [0.0, 1000.0], count=2)):
        with pytest.raises(InputError) as err:
            run(_rig(1))
        assert err.value.problems[0].key_path == "supports"
        assert "shaft[i].elements >= 2" in err.value.problems[0].expected


def test_the_cli_says_so_with_exit_2(tmp_path, capsys):
    import yaml
    path = tmp_path / "one.yaml"
    path.write_text(yaml.safe_dump({"name": "pinned", "materials": {"steel": {"E": E, "nu": 0.3, "rho": RHO}},
                                    "shaft": [{"length": L, "od": D, "material": "steel", "elements": 1}],
                                    "supports": [{"x": 0.0, "fix": ["x", "y"]}, {"x": L, "fix": ["x", "y"]}]}))
    for command in (["modes", str(path)], ["campbell", str(path), "--from-rpm", "0", "--to-rpm", "1000"]):
        assert main(command) == 2
        assert "supports" in capsys.readouterr().err


def test_two_elements_give_the_pinned_pinned_frequency():
    # Euler-Bernoulli pinned-pinned: w1 = (pi / L)^2 sqrt(E I / (rho A)) (Blevins, Formulas for
    # Natural Frequency and Mode Shape, 1979, table 8-1); two cubic elements are within 1 % of it
    area, inertia = math.pi * D ** 2 / 4, math.pi * D ** 4 / 64
    exact = (math.pi / L) ** 2 * math.sqrt(E * inertia / (RHO * area)) / (2 * math.pi)
    f = rotorsim.modes(_rig(2), 0.0, count=2).frequency_hz
    assert f[0] == pytest.approx(exact, rel=1e-2) and f[1] == pytest.approx(exact, rel=1e-2)
