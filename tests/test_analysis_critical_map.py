"""Critical speed map: against Campbell crossings and the two analytic limits."""
import numpy as np
import pytest

import rotorsim
from rotorsim.analysis import critical_map
from rotorsim.rig import rig_from_dict

E, RHO, L, D = 2.1e11, 7800.0, 1.0, 0.05
A, I = np.pi * D**2 / 4, np.pi * D**4 / 64
MASS = RHO * A * L


def _uniform(beam="euler", n=20):
    return rig_from_dict({
        "name": "uniform", "beam": beam, "materials": {"s": {"E": E, "nu": 0.3, "rho": RHO}},
        "shaft": [{"length": L, "od": D, "material": "s", "elements": n}],
        "bearings": [{"name": "a", "x": 0.0, "kxx": 1e6, "kyy": 1e6},
                     {"name": "b", "x": L, "kxx": 1e6, "kyy": 1e6}]}, source="<uniform>")


@pytest.mark.parametrize("dense", [True, False])
def test_friswell_criticals_are_the_campbell_crossings(dense, monkeypatch):
    if not dense:
        monkeypatch.setattr(critical_map, "DENSE_LIMIT", 0)   # the ARPACK path
    rig = rotorsim.load_rig("rigs/friswell_5_9_1.yaml")       # isotropic 1e6 N/m, undamped
    crossings = rotorsim.campbell(rig, np.linspace(0.0, 6000.0, 61)).critical_speeds
    forward = [c["speed_rpm"] for c in crossings if c["whirl"] == "forward"]
    every = [c["speed_rpm"] for c in crossings]
    got = rotorsim.critical_speed_map(rig, [1e6], count=6)
    assert np.allclose(got.critical_speeds_rpm[0, :len(forward)], forward, rtol=1e-7)
    got_all = rotorsim.critical_speed_map(rig, [1e6], count=len(every), whirl="all")
    assert np.allclose(got_all.critical_speeds_rpm[0], every, rtol=1e-7)


def test_stiff_bearings_tend_to_the_pinned_shaft():
    k = 1e13
    w = rotorsim.critical_speed_map(_uniform(), [k], count=3).critical_speeds_rpm[0] * np.pi / 30
    exact = (np.arange(1, 4) * np.pi) ** 2 * np.sqrt(E * I / (RHO * A)) / L**2   # Euler-Bernoulli
    assert np.allclose(w, exact, rtol=2e-3)
    assert w[0] == pytest.approx(exact[0], rel=1e-5)


def test_soft_bearings_tend_to_the_rigid_rotor():
    k = 1e2      # far below the shaft's own stiffness (48 E I / L^3 = 3.1e6 N/m)
    w = rotorsim.critical_speed_map(_uniform(), [k], count=2).critical_speeds_rpm[0] * np.pi / 30
    # bounce sqrt(2k/m) and pitch sqrt(k L^2 / 2 / (m L^2 / 12)) = sqrt(6k/m)
    assert w == pytest.approx([np.sqrt(2 * k / MASS), np.sqrt(6 * k / MASS)], rel=1e-4)


def test_map_is_monotone_and_reports_the_rig_bearings(tmp_path):
    rig = rotorsim.load_rig("rigs/nelson_mcvaugh.yaml")
    ks = np.logspace(5, 10, 11)
    res = rotorsim.critical_speed_map(rig, ks, count=3)
    assert np.all(np.diff(res.critical_speeds_rpm, axis=0) > 0)     # stiffer bearings, higher
    assert res.rig_bearing_stiffness_n_per_m == [4.378e7]
    d = res.to_dict()
    assert d["whirl"] == "forward" and len(d["critical_speeds_rpm"]) == 3
    fig = res.plot()
    fig.savefig(tmp_path / "map.png")
    assert "4.378e+07 N/m" in res.summary()
    # at the rig's own bearings: the published forward criticals (VM247: 17159, 49983 rpm)
    assert res.rig_bearing_criticals_rpm[0, :2] == pytest.approx([17159.0, 49983.0], rel=5e-3)


def test_bad_arguments():
    rig = _uniform()
    with pytest.raises(ValueError, match="> 0"):
        rotorsim.critical_speed_map(rig, [0.0, 1e6])
    with pytest.raises(ValueError, match="forward"):
        rotorsim.critical_speed_map(rig, [1e6], whirl="sideways")


def test_cli(tmp_path, capsys):
    import json

    from rotorsim.cli import main

    assert main(["critical-map", "rigs/nelson_mcvaugh.yaml", "--points", "5", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert len(d["stiffness_n_per_m"]) == 5 and d["stiffness_n_per_m"][0] == pytest.approx(1e5)
    out = tmp_path / "map"
    assert main(["critical-map", "rigs/nelson_mcvaugh.yaml", "--from-k", "1e8", "--to-k", "1e7",
                 "--out", str(out)]) == 2
    assert "--to-k" in capsys.readouterr().err and not out.exists()
    assert main(["critical-map", "rigs/simply_supported.yaml"]) == 2     # no bearings
