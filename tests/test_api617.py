"""API 617 / 684 rules (issue 11 items 3-5): separation margins at their boundaries,
the API unbalance, vibration limit and scale factor by hand, the rotor's static loads by
the lever rule, and level I stability's Q0 = c w of a Jeffcott rotor."""
import numpy as np
import pytest

import rotorsim
from rotorsim.analysis import api617
from rotorsim.analysis.level1 import anticipated_qa, level1, verdict
from rotorsim.plant import build
from rotorsim.rig import rig_from_dict


@pytest.mark.parametrize("af,below,expected", [
    (2.49, True, 0.0), (2.49, False, 0.0),                      # no margin under 2.5
    (2.5, True, 0.0), (2.5, False, 10.0),                       # AF - 1.5 = 1: the bracket is 0
    (3.5, True, 8.5), (3.5, False, 18.5),                       # 17 (1 - 1/2) = 8.5
    (1e6, True, 16.0), (1e6, False, 26.0),                      # capped
    (None, True, 16.0), (None, False, 26.0),                    # undamped: the caps
])
def test_required_margin_at_its_boundaries(af, below, expected):
    assert api617.required_margin_pct(af, below) == pytest.approx(expected, abs=1e-4)


def test_required_margin_formula_over_a_table():
    for af in np.linspace(2.5, 40, 25):
        t = 17 * (1 - 1 / (af - 1.5))
        assert api617.required_margin_pct(af, True) == pytest.approx(min(16, t))
        assert api617.required_margin_pct(af, False) == pytest.approx(min(26, 10 + t))
    # the caps take over where 17 (1 - 1/(AF - 1.5)) = 16, i.e. AF = 1.5 + 17: below 18.5 not yet
    assert api617.required_margin_pct(18.4, True) < 16 == api617.required_margin_pct(18.6, True)


def test_separation_margin_and_pass():
    assert api617.separation_margin_pct(4000, 5000, 10000) == (20.0, "below")
    assert api617.separation_margin_pct(12000, 5000, 10000) == (20.0, "above")
    m = api617.margin(12000, 3.5, 5000, 10000)                   # needs 18.5 %, has 20 %
    assert m.passed and m.required_margin_pct == pytest.approx(18.5)
    assert not api617.margin(11800, 3.5, 5000, 10000).passed    # 18 % < 18.5 %
    assert not api617.margin(7000, 3.5, 5000, 10000).passed     # inside the range
    assert api617.margin(7000, 2.0, 5000, 10000).passed         # critically damped: no margin


@pytest.mark.parametrize("n,avl_um", [(3000, 25.4), (12000, 25.4), (48000, 12.7), (27000, 25.4 * np.sqrt(12 / 27))])
def test_vibration_limit(n, avl_um):
    assert api617.vibration_limit_m(n) == pytest.approx(avl_um * 1e-6)


def test_unbalance_and_scale_factor_by_hand():
    # 6350 g mm per kg per rpm: 500 kg at 10000 rpm -> 317.5 g mm = 3.175e-4 kg m
    assert api617.api_unbalance_kg_m(500.0, 10000.0) == pytest.approx(3.175e-4)
    assert api617.scale_factor(25.4e-6, 10e-6) == pytest.approx(2.54)
    assert api617.scale_factor(25.4e-6, 1e-6) == 6.0         # capped at 6
    assert api617.scale_factor(25.4e-6, 50e-6) == 1.0        # never scaled down


def test_static_loads_by_the_lever_rule():
    p = build(rotorsim.load_rig("rigs/friswell_5_9_1.yaml"))
    rho = 7810.0
    shaft = rho * np.pi / 4 * 0.05 ** 2 * 1.5
    d1, d2 = (rho * np.pi * 0.07 * (od ** 2 - 0.05 ** 2) / 4 for od in (0.28, 0.35))
    assert api617.total_mass_kg(p) == pytest.approx(shaft + d1 + d2, rel=1e-12)
    r2 = (shaft * 0.75 + d1 * 0.5 + d2 * 1.0) / 1.5
    loads = api617.bearing_static_loads_kg(p)
    assert loads["b2"] == pytest.approx(r2, rel=1e-9)
    assert loads["b1"] == pytest.approx(shaft + d1 + d2 - r2, rel=1e-9)


# -- level I ------------------------------------------------------------------------------------
K_B, C_B, DISK = 1.0e6, 300.0, 50.0


def _jeffcott():
    return rig_from_dict({
        "name": "Jeffcott", "materials": {"steel": {"E": 211e9, "G": 81.2e9, "rho": 7810.0}},
        "shaft": [{"length": 0.4, "od": 0.2, "material": "steel", "elements": 4}],
        "disks": [{"name": "d", "x": 0.2, "mass": DISK, "Ip": 0.5, "Id": 0.3}],
        "bearings": [{"name": f"b{i}", "x": x, "kxx": K_B, "kyy": K_B, "cxx": C_B, "cyy": C_B}
                     for i, x in ((1, 0.0), (2, 0.4))],
    }, source="<jeffcott>")


def test_level1_q0_is_c_w_for_a_jeffcott_rotor():
    p = build(_jeffcott())
    mass = api617.total_mass_kg(p)
    w = np.sqrt(2 * K_B / mass)
    stage = {"x": 0.2, "power_w": 2.0e5, "diameter_m": 0.3, "width_m": 0.02, "density_ratio": 1.5}
    n = 3000.0
    qa = anticipated_qa([stage], n)[0]
    assert qa == pytest.approx(2.0e5 * 3 * 9.55 * 1.5 / (0.3 * 0.02 * n))
    res = level1(p, [stage], n, max_frequency_hz=2 * w / (2 * np.pi))
    assert res.q0_n_per_m == pytest.approx(2 * C_B * w, rel=5e-3)
    assert res.log_dec[0] == pytest.approx(2 * np.pi * 2 * C_B / (2 * np.sqrt(2 * K_B * mass)), rel=5e-3)


def test_level1_verdicts():
    assert verdict(1.5, 1.0, 0.5).startswith("level II required (Q0/qA = 1.5 < 2)")
    assert "log dec at qA = 0.05 < 0.1" in verdict(5.0, 1.0, 0.05)
    assert verdict(None, 1.0, 0.3).startswith("level I passed (Q0/qA >= 10")
    assert "region B" in verdict(5.0, 1.0, 0.3)


def _overhung(disk_mass=6.0):
    """A statically determinate two-bearing rotor with an overhung disk (bearings at 0 and
    0.4 m, disk at 0.5 m): the lever rule gives the far bearing a negative load."""
    return rig_from_dict({
        "name": "overhung", "materials": {"steel": {"E": 2.07e11, "nu": 0.29, "rho": 7830.0}},
        "shaft": [{"length": 0.4, "od": 0.025, "material": "steel", "elements": 8},
                  {"length": 0.1, "od": 0.025, "material": "steel", "elements": 2}],
        "disks": [{"name": "d", "x": 0.5, "mass": disk_mass, "Ip": 0.03, "Id": 0.015}],
        "bearings": [{"name": "b1", "x": 0.0, "kxx": 2e7, "kyy": 2e7},
                     {"name": "b2", "x": 0.4, "kxx": 2e7, "kyy": 2e7,
                      "housing": {"mass": 10.0, "kxx": 1e6, "kyy": 1e6}}],
    }, source="<overhung>")


def test_static_loads_keep_their_sign_by_the_lever_rule():
    # lever rule by hand: moments about b2 (x = 0.4) of the shaft (CG 0.25 m) and the disk (0.5 m)
    shaft = 7830.0 * np.pi / 4 * 0.025 ** 2 * 0.5
    b1 = (shaft * (0.4 - 0.25) - 6.0 * (0.5 - 0.4)) / 0.4
    b2 = shaft + 6.0 - b1
    assert b1 < 0                                              # the turbine-end bearing holds it down
    p = build(_overhung())
    loads = api617.bearing_static_loads_kg(p)
    assert loads["b1"] == pytest.approx(b1, rel=1e-9) and loads["b2"] == pytest.approx(b2, rel=1e-9)
    total = api617.total_mass_kg(p)
    assert sum(loads.values()) == pytest.approx(total, rel=1e-9) == shaft + 6.0
    flags = api617.load_flags(loads, total)
    assert set(flags) == {"b1"} and "negatively loaded" in flags["b1"]
    # a disk that puts the rotor's centre of gravity over b2: b1 unloaded, flagged
    m0 = shaft * 0.15 / 0.1                                    # b1 = 0 by the lever rule
    p0 = build(_overhung(m0))
    l0 = api617.bearing_static_loads_kg(p0)
    assert abs(l0["b1"]) < 1e-9 * m0
    assert "unloaded" in api617.load_flags(l0, api617.total_mass_kg(p0))["b1"]


def test_check_prints_signed_loads_and_flags_them(capsys):
    from rotorsim.cli import main
    assert main(["check", "rigs/nasa_lewis_avc.yaml", "--json"]) == 0
    import json
    d = json.loads(capsys.readouterr().out)
    # lever rule on the rig's own numbers: shaft 0.5 m x 25 mm (CG 0.25 m), disk at 0.48 m
    shaft = 7830.0 * np.pi / 4 * 0.025 ** 2 * 0.5
    disk = 7830.0 * np.pi / 4 * (0.2 ** 2 - 0.025 ** 2) * 0.025
    b1 = (shaft * 0.15 - disk * 0.08) / 0.4
    assert d["bearing_static_loads_kg"]["b1"] == pytest.approx(b1, rel=1e-9)
    assert b1 == pytest.approx(-0.4900516, abs=1e-7)          # the issue's -0.490 kg
    assert "negatively loaded" in d["bearing_load_flags"]["b1"]
