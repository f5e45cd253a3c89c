"""critical-map's CSV: a stiffness with fewer critical speeds than asked leaves empty cells, never
``nan`` (issue 22 item 4), the same cases as the JSON's nulls."""
import csv
import json

from rotorsim.cli import main

RIG = """name: two-node rotor
materials:
  steel: {E: 2.11e11, nu: 0.3, rho: 7810.0}
shaft:
  - {length: 0.8, od: 0.04, material: steel, elements: 1}
disks:
  - {name: d1, x: 0.8, mass: 50, Ip: 5, Id: 2.5}
bearings:
  - {name: b1, x: 0.0, kxx: 5.0e7, kyy: 5.0e7}
  - {name: b2, x: 0.8, kxx: 5.0e7, kyy: 5.0e7}
"""


def test_missing_criticals_are_empty_cells(tmp_path):
    (tmp_path / "r.yaml").write_text(RIG)
    assert main(["critical-map", str(tmp_path / "r.yaml"), "--count", "12", "--points", "5",
                 "--out", str(tmp_path / "o")]) == 0
    text = (tmp_path / "o" / "critical_map.csv").read_text()
    assert "nan" not in text.lower()
    rows = list(csv.reader(text.splitlines()))[1:]
    data = json.loads((tmp_path / "o" / "critical_map.json").read_text())["critical_speeds_rpm"]
    # 8 DOFs: at most 4 forward modes, so columns 5..12 are empty, as the JSON's nulls
    for i, row in enumerate(rows):
        assert [c == "" for c in row[1:]] == [data[m][i] is None for m in range(12)]
        assert row[5:] == [""] * 8 and all(float(c) > 0 for c in row[1:4])
