"""``rotorsim check`` (issue 11 item 8): total mass, shaft length and static bearing loads
by hand, and warnings on values that usually mean wrong units (refused when implausible:
rotorsim/rig/plausible.py)."""
import json

import numpy as np
import pytest
import yaml

from rotorsim.cli import main

MM_RIG = {   # Friswell 5.9.1 written in mm, N/mm and GPa: accepted, and 0.0066 Hz without a warning before
    "name": "friswell in mm", "materials": {"steel": {"E": 211.0e3, "G": 81.2e3, "rho": 7.81e-6}},
    "shaft": [{"length": 1500, "od": 50, "material": "steel", "elements": 6}],
    "disks": [{"name": "d1", "x": 500, "mass": 1e-9, "Ip": 1e-12, "Id": 1e-12}],
    "bearings": [{"name": "b1", "x": 0, "kxx": 1e3, "kyy": 1e3}, {"name": "b2", "x": 1500, "kxx": 1e3, "kyy": 1e3}],
}


def test_check_prints_mass_length_and_static_loads(capsys):
    assert main(["check", "rigs/friswell_5_9_1.yaml", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    rho = 7810.0
    shaft = rho * np.pi / 4 * 0.05 ** 2 * 1.5
    d1, d2 = (rho * np.pi * 0.07 * (od ** 2 - 0.05 ** 2) / 4 for od in (0.28, 0.35))
    assert d["total_mass_kg"] == pytest.approx(shaft + d1 + d2, rel=1e-12)
    r2 = (shaft * 0.75 + d1 * 0.5 + d2 * 1.0) / 1.5                  # lever rule about b1
    assert d["bearing_static_loads_kg"]["b2"] == pytest.approx(r2, rel=1e-9)
    assert d["bearing_static_loads_n"]["b1"] == pytest.approx((shaft + d1 + d2 - r2) * 9.80665, rel=1e-9)
    assert d["unit_warnings"] == []
    assert main(["check", "rigs/friswell_5_9_1.yaml"]) == 0
    out = capsys.readouterr().out
    assert "total mass 107.1 kg" in out and "shaft length 1.5 m" in out and "b2 556.2 N" in out


def test_check_warns_on_a_rig_in_mm_when_implausible_values_are_allowed(tmp_path, capsys):
    """Refused by default since issue 23 item 7 (tests/test_rig_plausible.py); accepted on
    request, with these warnings still said."""
    path = tmp_path / "mm.yaml"
    path.write_text(yaml.safe_dump(MM_RIG))
    assert main(["check", str(path)]) == 2
    capsys.readouterr()
    assert main(["check", str(path), "--allow-implausible"]) == 0
    err = capsys.readouterr().err
    for fragment in ("shaft: 1500 m long", "materials.steel.E: 211000 Pa", "materials.steel.rho: 7.81e-06",
                     "disks[0] (d1): 1e-09 kg, lighter than the shaft under it"):
        assert fragment in err, fragment
    data = dict(MM_RIG, shaft=[{"length": 0.04, "od": 0.05, "material": "steel"}],
                bearings=[{"name": "b1", "x": 0, "kxx": 1e3}], disks=[])
    path.write_text(yaml.safe_dump(data))
    assert main(["check", str(path), "--json", "--allow-implausible"]) == 0
    assert any(w.startswith("shaft[0].od: 0.05 m, more than the shaft's length 0.04 m")
               for w in json.loads(capsys.readouterr().out)["unit_warnings"])
