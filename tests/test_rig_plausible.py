"""Implausible magnitudes are refused unless allowed (issue 23 item 7: `length: 1500, od: 50`
gave exit 0 and a 2.3e10 kg rotor), and a rig missing its sections says so for each.

The references are hand computations: the Friswell 5.9.1 rotor's mass (107.1 kg, as
tests/test_check_units.py derives it) and sqrt(k / m) / 2 pi for a bearing on it."""
import argparse
import math
from pathlib import Path

import pytest
import yaml

import rotorsim
from rotorsim.cli import build_parser, main
from rotorsim.errors import InputError
from rotorsim.rig import plausible, rig_from_dict

ROOT = Path(__file__).resolve().parents[1]
FRISWELL = "rigs/friswell_5_9_1.yaml"
MM = {   # Friswell 5.9.1 with its lengths in mm (the rig)
    "name": "in mm", "materials": {"steel": {"E": 211.0e9, "G": 81.2e9, "rho": 7810.0}},
    "shaft": [{"length": 1500, "od": 50, "material": "steel", "elements": 6}],
    "disks": [{"name": "d1", "x": 500, "od": 280, "id": 50, "width": 70, "material": "steel"}],
    "bearings": [{"name": "b1", "x": 0, "kxx": 1e6, "kyy": 1e6}, {"name": "b2", "x": 1500, "kxx": 1e6, "kyy": 1e6}],
}


def _write(tmp_path, data, name="rig.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data))
    return str(path)


def test_a_shaft_in_mm_is_refused_naming_key_value_range_and_unit(tmp_path, capsys):
    path = _write(tmp_path, MM)
    assert main(["check", path]) == 2
    captured = capsys.readouterr()
    lines = captured.err.splitlines()
    assert captured.out == "" and "Traceback" not in captured.err
    for key, value, rng in (("shaft[0].length", "1500", "0.001..50 m"), ("shaft[0].od", "50", "0.0001..5 m"),
                            ("disks[0].od", "280", "0.001..25 m"), ("disks[0].width", "70", "1e-05..10 m")):
        (line,) = [ln for ln in lines if f": {key}: found {value}" in ln]
        assert rng in line and f"lengths are in m: {value} looks like mm" in line, line
        assert "--allow-implausible" in line
    assert len(lines) == 4


def test_allowed_on_request_with_a_warning_cli_and_api(tmp_path, capsys):
    path = _write(tmp_path, MM)
    assert main(["check", path, "--allow-implausible", "--json"]) == 0
    err = capsys.readouterr().err
    assert err.count("rotorsim: warning:") >= 4 and "shaft[0].length: found 1500" in err
    with pytest.raises(InputError) as refused:
        rotorsim.load_rig(path)
    assert [p.key_path for p in refused.value.problems] == [
        "shaft[0].length", "shaft[0].od", "disks[0].od", "disks[0].width"]
    with pytest.warns(UserWarning, match=r"shaft\[0\]\.length: found 1500.*accepted as written"):
        rig = rotorsim.load_rig(path, allow_implausible=True)
    # the mm rotor as written: rho pi/4 od^2 L, 2.3e10 kg of shaft (the number)
    assert plausible.rotor_mass_kg(rig) > 7810.0 * math.pi / 4 * 50 ** 2 * 1500 == pytest.approx(2.3e10, rel=0.01)


@pytest.mark.parametrize("key,value,hint", [
    ("materials.steel.rho", 7.81, "7.81 looks like g/cm^3"),
    ("materials.steel.rho", 0.283, "0.283 looks like lb/in^3"),
    ("materials.steel.rho", 7.81e9, "7.81e+09 is outside it"),
    ("materials.steel.E", 211.0, "211 looks like GPa"),
    ("materials.steel.E", 211.0e3, "211000 looks like MPa"),
    ("materials.steel.E", 3.06e7, "looks like psi"),
])
def test_material_magnitudes_name_the_unit_they_look_like(key, value, hint):
    with pytest.raises(InputError) as err:
        # G scaled with E (the same Poisson's ratio), so only the magnitude is wrong
        rotorsim.load_rig(FRISWELL, overrides={key: value, "materials.steel.G": value * 81.2 / 211.0}
                          if key.endswith("E") else {key: value})
    msgs = [p.message() for p in err.value.problems if p.key_path == key]
    assert msgs and hint in msgs[0], [p.message() for p in err.value.problems]


def test_bearing_stiffness_against_the_rotor_mass():
    """sqrt(k / m) / 2 pi of the Friswell rotor (107.1 kg) on one bearing: 1e6 N/m is 15.4 Hz,
    1e19 N/m 4.9e7 Hz (refused: a rigid support is a `supports` entry), 1e-3 N/m 4.9e-4 Hz
    (refused), and 1e15 N/m on it, 4.9e5 Hz, is still a (deliberately stiff) bearing."""
    rig = rotorsim.load_rig(FRISWELL)
    m = plausible.rotor_mass_kg(rig)
    assert m == pytest.approx(107.1, abs=0.05)
    for k, ok in ((1e15, True), (1e19, False), (1e-3, False)):
        over = {"bearings[1].kxx": k, "bearings[1].kyy": k}
        if ok:
            rotorsim.load_rig(FRISWELL, overrides=over)
            continue
        with pytest.raises(InputError) as err:
            rotorsim.load_rig(FRISWELL, overrides=over)
        (p,) = err.value.problems
        hz = math.sqrt(k / m) / (2 * math.pi)
        assert p.key_path == "bearings[1].kxx/kyy" and f"found {hz:.3g} Hz" in p.expected
        assert f"{m:.4g} kg" in p.expected


def test_every_shipped_rig_and_the_idealized_test_rigs_pass():
    for path in sorted((ROOT / "rigs").glob("*.yaml")):
        rotorsim.load_rig(path)
    # the tests' idealizations: a near-rigid 2 cm shaft (E 2.1e14 Pa, tests/test_plant.py) and
    # the Jeffcott rotor's massless shaft (rho 1e-7, tests/design_helpers.py)
    for E, rho in ((2.1e14, 7800.0), (2.1e11, 1e-7)):
        rig_from_dict({"name": "ideal", "beam": "euler", "materials": {"m": {"E": E, "nu": 0.3, "rho": rho}},
                       "shaft": [{"length": 0.02, "od": 0.05, "material": "m", "elements": 2}],
                       "disks": [{"x": 0.01, "mass": 10.0, "Ip": 0.0, "Id": 0.0}],
                       "bearings": [{"x": 0.0, "kxx": 5e5}, {"x": 0.02, "kxx": 5e5}]})
    # a rotor of absurd mass is the plant conditioning's to name (disks[0].mass), not the bearings'
    rig = rotorsim.load_rig(FRISWELL, overrides={"disks[0]": {"x": 0.5, "mass": 1e300, "Ip": 1.0, "Id": 1.0}})
    assert rig.disks[0].mass == 1e300


def test_a_rig_of_only_name_and_shaft_reports_every_missing_section(tmp_path, capsys):
    path = _write(tmp_path, {"name": "bare", "shaft": [{"length": 1.5, "od": 0.05, "material": "steel"}]})
    assert main(["check", path]) == 2
    err = capsys.readouterr().err
    assert ": materials: missing" in err and ": bearings: missing" in err
    assert len(err.splitlines()) == 2
    # complete but for bearings: a free-free rotor, accepted (tests/test_growth.py uses them)
    free = {"name": "free", "materials": {"s": {"E": 2.1e11, "nu": 0.3, "rho": 7800.0}},
            "shaft": [{"length": 1.0, "od": 0.05, "material": "s"}]}
    assert rig_from_dict(free).bearings == () and rig_from_dict(dict(free, bearings=[])).bearings == ()
    with pytest.raises(InputError) as only_name:
        rig_from_dict({"name": "x"})
    assert [p.key_path for p in only_name.value.problems] == ["materials", "shaft", "bearings"]


def test_every_command_that_loads_a_rig_takes_allow_implausible():
    (sub,) = [a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction)]
    with_rig = []
    for name, parser in sub.choices.items():
        parsers = {name: parser}
        for a in parser._actions:
            if isinstance(a, argparse._SubParsersAction):      # reproduce fig16
                parsers = {f"{name} {k}": p for k, p in a.choices.items()}
        for label, p in parsers.items():
            options = {s for a in p._actions for s in a.option_strings}
            positional = {a.dest for a in p._actions if not a.option_strings}
            if "rig" in positional or "--set" in options and label != "tune":
                with_rig.append(label)
                assert "--allow-implausible" in options, label
    assert {"check", "modes", "sweep", "runup", "report", "reproduce fig16"} <= set(with_rig)
