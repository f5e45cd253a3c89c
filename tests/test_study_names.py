"""A study's best: or a tune naming a column no compute makes, or a tuned key that is no number of
the rig, is refused before anything runs (exit 2, the key named, the choices listed).

The columns the refusal lists are checked against the rows real cases write (run_case)."""
import numpy as np
import pytest
import yaml

import rotorsim
from rotorsim.cli import main
from rotorsim.study.case import CaseContext, run_case
from rotorsim.study.names import check_tuned_keys, result_columns
from rotorsim.study.spec import study_from_dict
from rotorsim.study.tune_spec import Bound

from avc_helpers import avc_rig_dict

COMPUTE = [{"analysis": "sweep", "from_rpm": 0, "to_rpm": 3000, "points": 3, "at": [0.2]},
           {"analysis": "stability", "from_rpm": 0, "to_rpm": 3000, "points": 2},
           {"analysis": "runup", "from_rpm": 0, "to_rpm": 600, "duration_s": 0.05, "modes": 8},
           {"analysis": "modes", "speed_rpm": 0, "count": 3},
           {"analysis": "margins", "speed_rpm": 0, "freq_points": 21},
           {"analysis": "sweep", "from_rpm": 0, "to_rpm": 3000, "points": 3}]


def _small():
    rig = avc_rig_dict()
    rig["shaft"][0]["elements"] = 2
    return rig


@pytest.mark.parametrize("sensors", [True, False])
def test_the_columns_named_are_the_columns_a_case_writes(sensors):
    rig = _small()
    if not sensors:            # no sensor: no controller either; the run-up watches the imbalance
        for k in ("sensors", "actuators", "controller"):
            rig.pop(k)
    compute = [c for c in COMPUTE if sensors or c["analysis"] != "margins"]
    spec = study_from_dict({"rig": "r.yaml", "vary": [{"key": "bearings[1].kxx", "values": [2e7]}],
                            "compute": compute}, "s.yaml")
    row = run_case(CaseContext(base=rig, source="<small>", compute=spec.compute), 0, {"bearings[1].kxx": 2e7})
    assert row["status"] == "ok", row["status"]
    written = [k for k in row if k not in ("case", "bearings[1].kxx", "status", "warnings")]
    plant = rotorsim.build(rotorsim.rig.rig_from_dict(rig, "<small>"))
    assert result_columns(plant, spec.compute) == written


@pytest.fixture
def folder(tmp_path):
    (tmp_path / "small.yaml").write_text(yaml.safe_dump(_small()))
    return tmp_path


def test_a_best_minimize_that_is_no_column_is_refused_before_any_case(folder, capsys):
    (folder / "s.yaml").write_text(yaml.safe_dump({
        "rig": "small.yaml", "vary": [{"key": "controller.kp", "values": [0.5, 1.0]}],
        "compute": COMPUTE[:2],
        "best": {"minimize": "sweep.nowhere.peak_amplitude_m",
                 "subject_to": ["stability.least_damping_ratio>=0.0", "stability.stable>=1"]}}))
    out = folder / "out"
    assert main(["study", str(folder / "s.yaml"), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "best.minimize: found 'sweep.nowhere.peak_amplitude_m'" in err
    assert "sweep.px.peak_amplitude_m" in err and "stability.least_damping_ratio" in err     # the choices
    assert "best.subject_to[1]: found 'stability.stable'" in err     # true/false, no number
    assert "best.subject_to[0]" not in err
    assert not out.exists() or not any(out.iterdir())                # nothing ran, nothing written


def test_a_tuned_key_that_is_no_number_of_the_rig_is_refused_naming_vary(folder, capsys):
    argv = ["tune", str(folder / "small.yaml"), "--minimize", "peak", "--from-rpm", "0", "--to-rpm", "3000",
            "--points", "3", "--popsize", "2", "--maxiter", "1", "--refine", "0", "--out", str(folder / "o")]
    assert main(argv + ["--vary", "nowhere.x", "0", "1"]) == 2
    err = capsys.readouterr().err
    assert "--vary: found 'nowhere.x'" in err and "nowhere: no such key" in err
    assert "controller.kp" in err and "bearings[0].kxx" in err                # the rig's numbers
    assert not (folder / "o").exists()
    assert main(argv + ["--vary", "controller.kp", "0", "1", "--vary", "controller.kpp", "0", "1"]) == 2
    err = capsys.readouterr().err
    assert "--vary: found 'controller.kpp'" in err and "did you mean 'kp'" in err
    assert "controller.kd" in err and "bearings[0].kxx" not in err            # numbers under controller
    assert main(argv + ["--vary", "controller", "0", "1"]) == 2
    assert "a key path of a number of the rig (it holds a mapping there)" in capsys.readouterr().err
    # the tune file names its own key path
    (folder / "t.yaml").write_text(yaml.safe_dump({
        "rig": "small.yaml", "vary": [{"key": "controller.kp", "from": 0, "to": 1},
                                      {"key": "bearings[7].kxx", "from": 1e6, "to": 2e6}],
        "compute": COMPUTE[:1], "minimize": "sweep.px.peak_amplitude_m"}))
    assert main(["tune", str(folder / "t.yaml")]) == 2
    assert "vary[1].key: found 'bearings[7].kxx'" in capsys.readouterr().err


def test_a_key_the_format_allows_but_the_file_leaves_out_may_be_tuned():
    rig = _small()
    # the first bearing has no kxy: a new key the validator accepts; an existing number passes too
    check_tuned_keys(rig, [Bound("bearings[0].kxy", 0.0, 1e5), Bound("controller.kp", -1.0, 1.0)], "t", "<small>")
    with pytest.raises(rotorsim.InputError) as err:
        check_tuned_keys(rig, [Bound("bearings[0].kxq", 0.0, 1e5)], "t", "<small>")
    assert err.value.problems[0].key_path == "vary[0].key" and "kyx" in err.value.problems[0].expected


def test_a_tune_constraint_on_no_column_is_refused_naming_subject_to(folder, capsys):
    argv = ["tune", str(folder / "small.yaml"), "--vary", "controller.kp", "0", "1", "--minimize", "peak",
            "--subject-to", "least_damping>=0", "--subject-to", "stability.least_dampin_ratio>=0.1",
            "--from-rpm", "0", "--to-rpm", "3000", "--points", "3"]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "--subject-to: found 'stability.least_dampin_ratio'" in err and err.count("rotorsim: error") == 1
    assert np.all([c in err for c in ("stability.least_damping_ratio", "sweep.px.peak_amplitude_m")])
