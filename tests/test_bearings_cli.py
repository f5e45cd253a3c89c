"""``rotorsim bearing RIG NAME``: the table, its files, and refused input (exit 2,
key path named, nothing written)."""
import json

import numpy as np
import pytest
import yaml

from rotorsim.bearings import short
from rotorsim.bearings.film import Geometry
from rotorsim.cli import main

RIG = "rigs/jeffcott_plain_journal.yaml"
G = 9.80665


def test_json_table_at_the_statics_load(capsys):
    assert main(["bearing", RIG, "b2", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["bearing"] == "b2" and len(data["speeds_rpm"]) == 47
    for key in ("eccentricity_ratio", "attitude_angle_deg", "sommerfeld", "min_film_m", "max_pressure_pa",
                "power_loss_w", "flow_m3_per_s", "kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"):
        assert len(data[key]) == 47 and np.all(np.isfinite(data[key]))
    # half the rotor's weight (lever rule: symmetric), then the short bearing at that load
    w = (20.0 + 1000.0 * np.pi * 0.025 ** 2 * 0.4) * G / 2
    st = short.solve(Geometry(0.05, 0.015, 8.0e-5, 0.02), data["speeds_rpm"][10], (0.0, -w))
    assert data["eccentricity_ratio"][10] == pytest.approx(st.eccentricity_ratio, rel=1e-9)
    assert data["kxy"][10] == pytest.approx(st.K[0, 1], rel=1e-9)


def test_out_writes_the_set(tmp_path, capsys):
    assert main(["bearing", RIG, "b1", "--out", str(tmp_path)]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bearing.csv", "bearing.json", "bearing.png"]
    header = (tmp_path / "bearing.csv").read_text().splitlines()[0].split(",")
    assert header[:3] == ["speed_rpm", "eccentricity_ratio", "attitude_angle_deg"] and "cyy" in header


def _broken(tmp_path, **change):
    data = yaml.safe_load(open(RIG))
    data["bearings"][0].update(change)
    path = tmp_path / "rig.yaml"
    path.write_text(yaml.safe_dump(data))
    return str(path)


@pytest.mark.parametrize("key, value, expected", [
    ("radial_clearance", 0.0, "bearings[0].radial_clearance"),
    ("radial_clearance", -1e-5, "bearings[0].radial_clearance"),
    ("diameter", 0.0, "bearings[0].diameter"),
    ("length", -0.01, "bearings[0].length"),
    ("viscosity", 0.0, "bearings[0].viscosity"),
    ("load", {"x": 0.0, "y": 0.0}, "bearings[0].load"),
    ("load", {"x": 0.0, "y": -1.0e7}, "a load the film can carry"),
    ("model", "long", "bearings[0].model"),
    ("speeds_rpm", {"from": 0, "to": 100, "points": 3}, "bearings[0].speeds_rpm.from"),
    ("grid", {"circumferential": 4}, "bearings[0].grid.circumferential"),
])
def test_bad_input_is_refused_with_its_key_path(tmp_path, capsys, key, value, expected):
    out = tmp_path / "out"
    assert main(["bearing", _broken(tmp_path, **{key: value}), "b1", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert expected in err and "Traceback" not in err
    assert not out.exists() or not any(out.iterdir())


def test_names_that_are_not_plain_journal_bearings(capsys):
    assert main(["bearing", RIG, "nope"]) == 2
    assert "b1, b2" in capsys.readouterr().err
    assert main(["bearing", "rigs/friswell_5_9_1.yaml", "b1"]) == 2
    assert "plain_journal" in capsys.readouterr().err
