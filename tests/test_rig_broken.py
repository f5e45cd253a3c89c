"""Broken rig files are refused: every problem named, nothing computed, exit status 2.

Each file in tests/data/broken_rigs/ starts with a comment saying what is wrong
with it.  The table gives, per file, the key path the problem must be reported
at, a fragment of the expected message, and how many problems the file has (so
one mistake does not drown in follow-on messages).
"""
from __future__ import annotations

from pathlib import Path

import pytest

from rotorsim.errors import MISSING, InputError
from rotorsim.rig import load_rig

BROKEN = Path(__file__).parent / "data" / "broken_rigs"

# file, key path, fragment of "expected ...", number of problems in the file
TABLE = [
    ("missing_name", "name", "rig name", 1),
    ("missing_materials", "materials", "material name", 1),
    ("missing_shaft", "shaft", "at least one shaft section", 1),
    ("empty_shaft", "shaft", "at least one shaft section", 1),
    ("top_level_typo", "bearing", "did you mean 'bearings'", 1),
    ("bearing_key_typo", "bearings[0].kxxx", "did you mean 'kxx'", 1),
    ("beam_typo", "beam", "'timoshenko', 'rayleigh', 'euler'", 1),
    ("negative_length", "shaft[0].length", "> 0", 1),
    ("id_not_below_od", "shaft[1].id", "< od (0.05)", 1),
    ("unknown_material", "shaft[0].material", "name of a material in `materials` (steel)", 1),
    ("G_and_nu", "materials.steel", "not both", 1),
    ("no_G_or_nu", "materials.steel.G", "exactly one", 1),
    ("nu_out_of_range", "materials.steel.nu", "> -1 and < 0.5", 1),
    ("boolean_stiffness", "bearings[0].kyy", "not a boolean", 1),
    ("nan_stiffness", "bearings[0].kyy", "finite number", 1),
    ("infinite_density", "materials.steel.rho", "finite number > 0", 1),
    ("text_for_number", "shaft[0].od", "finite number > 0", 1),
    ("fractional_elements", "shaft[0].elements", "whole number >= 1", 1),
    ("disk_both_ways", "disks[0]", "not both", 1),
    ("disk_missing_Id", "disks[0].Id", ">= 0", 1),
    ("disk_outside_shaft", "disks[1].x", "[0, 1.5]", 1),
    ("duplicate_bearing_names", "bearings[1].name", "not used before", 1),
    ("speed_table_lengths", "bearings[1].kxx.value", "as many values as speeds", 1),
    ("speed_table_not_increasing", "bearings[1].kyy.speed_rpm[2]", "strictly increasing", 1),
    ("speed_table_negative_speed", "bearings[0].kxx.speed_rpm[0]", ">= 0", 1),
    ("housing_without_mass", "bearings[0].housing.mass", "> 0", 1),
    ("sensor_on_unhoused_bearing", "sensors[0].on", "bearing 'b2' has no housing", 1),
    ("sensor_on_unknown_bearing", "sensors[0].on", "no bearing 'b9'", 1),
    ("sensor_x_and_on", "sensors[0]", "either x or on, not both", 1),
    ("sensor_bad_direction", "sensors[0].direction", "'x', 'y', '-x', '-y'", 1),
    ("sensor_zero_gain", "sensors[0].gain", "not 0", 1),
    ("support_bad_fix", "supports[0].fix", "x, y, rx, ry", 1),
    ("negative_imbalance", "imbalance[0].amount", ">= 0", 1),
    ("actuator_unknown_type", "actuators[0].type", "registered actuator type", 1),
    ("actuator_duplicate_names", "actuators[1].name", "not used before", 1),
    ("actuator_params_not_mapping", "actuators[0].params", "mapping of actuator parameters", 1),
    ("shaft_damping_negative", "shaft[0].damping.internal", ">= 0", 1),
    ("mimo_controller_bad_shape", "controller.B", "2 x 2 matrix", 1),
    ("controller_unknown_type", "controller.type", "'pd', 'transfer_function'", 2),
    ("controller_improper_tf", "controller.num", "proper transfer function", 2),
    ("loop_unknown_names", "controller.loops[0].sensor", "name of a sensor in the rig (px)", 2),
    ("analysis_stop_below_start", "analysis.sweep.stop_rpm", "> 3000", 1),
    ("analysis_too_few_points", "analysis.campbell.points", ">= 2", 1),
    ("yaml_syntax_error", "line 13, column 5", "valid YAML", 1),
    ("yaml_bad_indent", "line 7, column 5", "valid YAML", 1),
    ("duplicate_key", "bearings[0].kxx", "given at line 14 and again at line 15", 1),
    ("top_level_list", "(top level)", "mapping of rig keys", 1),
    ("empty_file", "(top level)", "mapping of rig keys", 1),
]


def refuse(path):
    with pytest.raises(InputError) as err:
        load_rig(path)
    return err.value.problems


def test_table_covers_every_file():
    assert len(TABLE) >= 20
    files = {p.stem for p in BROKEN.glob("*.yaml")} - {"multiple_problems"}
    assert files == {row[0] for row in TABLE}


@pytest.mark.parametrize("stem, key_path, fragment, count", TABLE, ids=[r[0] for r in TABLE])
def test_broken_rig_is_refused(stem, key_path, fragment, count):
    path = BROKEN / f"{stem}.yaml"
    problems = refuse(path)
    assert len(problems) == count, [p.message() for p in problems]
    matching = [p for p in problems if p.key_path == key_path]
    assert matching, [p.message() for p in problems]
    problem = matching[0]
    assert fragment in problem.expected
    assert problem.source == str(path)
    message = problem.message()
    assert message.startswith(f"{path}: {key_path}: ")
    assert ("missing" in message) if problem.value is MISSING else ("found" in message)


def test_all_problems_of_a_file_are_reported():
    problems = refuse(BROKEN / "multiple_problems.yaml")
    assert [(p.key_path, p.value) for p in problems] == [
        ("materials.steel.E", -2.11e11),
        ("shaft[0].elements", 0),
        ("disks[1].x", 2.0),
        ("bearings[0].kyy", "abc"),
        ("sensors[0].direction", "up"),
    ]


def test_unreadable_files(tmp_path):
    (p,) = refuse(tmp_path / "nonesuch.yaml")
    assert p.key_path == "(file)" and "existing rig file" in p.expected
    assert p.source == str(tmp_path / "nonesuch.yaml")
    (p,) = refuse(tmp_path)
    assert "not a folder" in p.expected
    binary = tmp_path / "binary.yaml"
    binary.write_bytes(b"name: \xff\xfe\x00\n")
    (p,) = refuse(binary)
    assert "UTF-8" in p.expected


def test_values_in_messages():
    (p,) = refuse(BROKEN / "text_for_number.yaml")
    assert "found '5 cm'" in p.message()
    (p,) = refuse(BROKEN / "bearing_key_typo.yaml")
    assert "found 1000000.0" in p.message()  # YAML 1.2 reading: `1.0e6` is a number
    (p,) = refuse(BROKEN / "yaml_syntax_error.yaml")
    assert "kxx: 1.0e6" in p.message()  # the offending line is quoted


# -- the command line ----------------------------------------------------------------

CLI_CASES = [row[0] for row in TABLE] + ["multiple_problems"]


@pytest.mark.parametrize("stem", CLI_CASES)
def test_cli_refuses_broken_rig(stem, tmp_path, capsys):
    pytest.importorskip("rotorsim.cli.cmd_modes")
    from rotorsim.cli import main

    path = BROKEN / f"{stem}.yaml"
    out = tmp_path / "out"
    status = main(["modes", str(path), "--speed-rpm", "1000", "--out", str(out)])
    captured = capsys.readouterr()
    assert status == 2
    assert "Traceback" not in captured.err and "Traceback" not in captured.out
    expected = len(refuse(path))
    lines = [ln for ln in captured.err.splitlines() if ln.startswith("rotorsim: error: ")]
    assert len(lines) == expected, captured.err
    assert all(str(path) in ln for ln in lines)
    assert not out.exists() or not any(out.iterdir())


def test_cli_missing_rig_file(tmp_path, capsys):
    pytest.importorskip("rotorsim.cli.cmd_modes")
    from rotorsim.cli import main

    out = tmp_path / "out"
    status = main(["modes", str(tmp_path / "nonesuch.yaml"), "--speed-rpm", "1000",
                   "--out", str(out)])
    captured = capsys.readouterr()
    assert status == 2 and "Traceback" not in captured.err and "existing rig file" in captured.err
    assert not out.exists()
