"""One number grammar at every entry point, and mapping keys that are always the names written.

docs/limits.md: a number is ASCII decimal; ``0x10``, ``0b10000``, ``1_000_000``, YAML 1.1's
sexagesimal ``1:00`` (which PyYAML reads as 60) and octal ``010`` (read as 8) are not what
the user meant.  Issue 22 found them accepted in rig files and ``--set`` because PyYAML's
YAML 1.1 resolvers turned them into ints before the grammar saw them.  Each entry point
(rig file, ``--set``, study file, tune file, command-line flags, identify's sensitivities
file) is tried here.
"""
import shutil
from pathlib import Path

import pytest

import rotorsim
from rotorsim.cli import main
from rotorsim.errors import InputError
from rotorsim.rig.loader import parse_yaml

ROOT = Path(__file__).resolve().parents[1]
HOUSING = ROOT / "rigs" / "housing_example.yaml"
NOT_NUMBERS = ["0x10", "0b10000", "1_000_000", "1:00", "0o17", "1.2.3", "2001-12-14"]


@pytest.mark.parametrize("text", NOT_NUMBERS)
def test_yaml_reader_leaves_non_decimal_forms_as_strings(text):
    data, problems = parse_yaml(f"a: {text}\n", "t.yaml")
    assert not problems and data == {"a": text}


@pytest.mark.parametrize("text, value", [("12", 12), ("-3", -3), ("010", 10), ("1e6", 1e6), ("+.5", 0.5),
                                         ("2.5E-3", 2.5e-3), ("1.", 1.0)])
def test_yaml_reader_reads_decimal_numbers(text, value):
    data, _ = parse_yaml(f"a: {text}\n", "t.yaml")
    assert data["a"] == value and type(data["a"]) is type(value)


def test_yaml_keys_are_the_names_written():
    data, _ = parse_yaml("m: {on: 1, off: 2, yes: 3, no: 4, true: 5, 1: 6, null: 7, 1:00: 8}\n", "t.yaml")
    assert list(data["m"]) == ["on", "off", "yes", "no", "true", "1", "null", "1:00"]
    # merge keys keep working
    data, _ = parse_yaml("a: &a {x: 1}\nb: {<<: *a, y: 2}\n", "t.yaml")
    assert data["b"] == {"x": 1, "y": 2}


def _rig_text(old, new):
    text = HOUSING.read_text()
    assert old in text
    return text.replace(old, new, 1)


@pytest.mark.parametrize("text", ["0x10", "0b10000", "1_000_000", "1:00"])
def test_rig_file_refuses_them_with_the_key(tmp_path, capsys, text):
    path = tmp_path / "r.yaml"
    path.write_text(_rig_text("elements: 8", f"elements: {text}"))
    assert main(["check", str(path)]) == 2
    err = capsys.readouterr().err
    assert "shaft[0].elements" in err and text in err and "ASCII decimal" in err


def test_octal_looking_count_is_decimal(tmp_path):
    path = tmp_path / "r.yaml"
    path.write_text(_rig_text("elements: 8", "elements: 010"))
    rig = rotorsim.load_rig(path)
    assert rig.shaft[0].elements == 10        # PyYAML's YAML 1.1 reading gave 8


@pytest.mark.parametrize("text", ["0x10", "1_000_000", "1:00"])
def test_set_refuses_them(capsys, text):
    assert main(["modes", str(HOUSING), "--set", f"bearings[0].kxx={text}"]) == 2
    err = capsys.readouterr().err
    assert "bearings[0].kxx" in err and text in err


@pytest.mark.parametrize("flag", ["--points", "--from-rpm"])
@pytest.mark.parametrize("text", ["0x10", "1_000", "1:00", "\u0661\u0660", "nan"])
def test_command_line_flags_use_the_grammar(capsys, flag, text):
    with pytest.raises(SystemExit) as stop:
        main(["sweep", str(HOUSING), flag, text])
    assert stop.value.code == 2
    assert flag in capsys.readouterr().err


def test_command_line_flags_read_decimal(capsys):
    # 2e1 is twenty, as a rig file's count: the same grammar
    from rotorsim.cli.common import finite_float, points
    assert points("2e1") == 20 and finite_float(" 1e3 ") == 1000.0


def _study(tmp_path, body):
    shutil.copy(HOUSING, tmp_path / "base.yaml")
    path = tmp_path / "s.yaml"
    path.write_text("rig: base.yaml\n" + body)
    return path


@pytest.mark.parametrize("text", ["0x10", "1_000", "1:00"])
def test_study_file_refuses_them(tmp_path, capsys, text):
    path = _study(tmp_path, "vary:\n  - {key: bearings[0].kxx, range: {from: 1.0e7, to: 2.0e7, points: %s}}\n"
                            "compute:\n  - {analysis: modes, speed_rpm: 0}\n" % text)
    assert main(["study", str(path)]) == 2
    err = capsys.readouterr().err
    assert "vary[0].range.points" in err and text in err


def test_study_values_out_of_grammar_are_refused_per_case(tmp_path):
    from rotorsim.study import study
    path = _study(tmp_path, "vary:\n  - {key: bearings[0].kxx, values: [0x10, 2.0e7]}\n"
                            "compute:\n  - {analysis: modes, speed_rpm: 0, count: 2}\n")
    rows = study(path).rows
    assert rows[0]["status"].startswith("refused") and "0x10" in rows[0]["status"]
    assert rows[1]["status"] == "ok"


def test_tune_file_refuses_them(tmp_path):
    from rotorsim.study.tune_spec import load_tune
    shutil.copy(HOUSING, tmp_path / "base.yaml")
    path = tmp_path / "t.yaml"
    path.write_text("rig: base.yaml\nvary:\n  - {key: bearings[0].kxx, from: 1.0e7, to: 0x10}\n"
                    "minimize: stability.least_damping_ratio\n")
    with pytest.raises(InputError) as err:
        load_tune(path)
    assert any("0x10" in p.message() for p in err.value.problems)


def test_identify_sensitivities_file_uses_the_grammar(tmp_path):
    from rotorsim.identify.sensitivity import read_sensitivities
    path = tmp_path / "m.sensitivities.yaml"
    path.write_text("scale: 0x10\n")
    with pytest.raises(InputError) as err:
        read_sensitivities(path)
    assert "scale" in err.value.problems[0].message()


def test_study_rig_with_yaml11_boolean_keys(tmp_path):
    """Issue 22 item 9: a study of a rig with `on:` (and any YAML 1.1 boolean word) as keys."""
    from rotorsim.study import study
    shutil.copy(HOUSING, tmp_path / "base.yaml")
    text = HOUSING.read_text()
    assert "on: housing:b1" in text              # the sensor on the housing, key written bare
    path = _study(tmp_path, "vary:\n  - {key: sensors[2].on, values: [housing:b1]}\n"
                            "  - {key: bearings[0].kxx, values: [1.0e7, 2.0e7]}\n"
                            "compute:\n  - {analysis: modes, speed_rpm: 0, count: 2}\n")
    result = study(path, out=tmp_path / "out")
    assert [r["status"] for r in result.rows] == ["ok", "ok"]
    # `true:`/`yes:` written as keys are names the rig reader refuses by name, never a TypeError
    (tmp_path / "base.yaml").write_text(text.replace("beam: timoshenko", "beam: timoshenko\nyes: 1\ntrue: 2"))
    with pytest.raises(InputError) as err:
        study(path, out=tmp_path / "out2")
    assert {p.key_path for p in err.value.problems} >= {"yes", "true"}


def test_study_of_a_rig_written_back_by_pyyaml(tmp_path):
    """Issue 22 item 9 as found: a rig read by yaml.safe_load (`on` -> True) and written back by
    yaml.safe_dump says `true: housing:b1`; a study of it ended in a TypeError (a boolean key
    beside string keys in the study's fingerprint).  `true` where `on` belongs means `on`."""
    import yaml
    from rotorsim.study import study
    data = yaml.safe_load(HOUSING.read_text())
    assert True in data["sensors"][2]
    (tmp_path / "base.yaml").write_text(yaml.safe_dump(data))
    assert "true: housing:b1" in (tmp_path / "base.yaml").read_text()
    path = tmp_path / "s.yaml"
    path.write_text("rig: base.yaml\nvary:\n  - {key: bearings[0].kxx, values: [1.0e7, 2.0e7]}\n"
                    "compute:\n  - {analysis: modes, speed_rpm: 0, count: 2}\n")
    result = study(path, out=tmp_path / "out")
    assert [r["status"] for r in result.rows] == ["ok", "ok"]


def test_a_5000_digit_number_is_refused_by_key_not_by_pythons_int_limit(tmp_path, capsys):
    # Python refuses int() of more than 4300 digits (ValueError): the reader makes it inf
    path = tmp_path / "r.yaml"
    path.write_text(_rig_text("kxx: 5.0e7", "kxx: " + "9" * 5000))
    assert main(["check", str(path)]) == 2
    assert "bearings[0].kxx" in capsys.readouterr().err
    assert main(["modes", str(HOUSING), "--set", "bearings[0].kxx=" + "9" * 5000]) == 2
    assert "bearings[0].kxx" in capsys.readouterr().err
