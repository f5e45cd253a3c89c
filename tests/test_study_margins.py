"""Margins in studies and tunes: columns against rotorsim.margins run on the rig built here,
the one-line tune form with a sensitivity constraint, refusals by key path."""
import csv
import json

import numpy as np
import pytest
import yaml

import rotorsim
from rotorsim.cli import main
from rotorsim.study import study_from_dict

from avc_helpers import avc_rig_dict

SPEEDS = {"from_rpm": 0, "to_rpm": 30000, "points": 4}


@pytest.fixture
def small(tmp_path):
    rig = avc_rig_dict()
    rig["shaft"][0]["elements"] = 2         # a small rotor: a case is a fraction of a second
    rig["analysis"] = {"sweep": {"start_rpm": 0, "stop_rpm": 30000, "points": 7}}
    (tmp_path / "small.yaml").write_text(yaml.safe_dump(rig))
    return tmp_path


def worst(result):
    """The worst over loops and speeds, reduced here from the per-loop arrays of rotorsim.margins."""
    def least(arrays):
        a = np.concatenate(arrays)
        return float(a[np.isfinite(a)].min()) if np.isfinite(a).any() else None
    return {"sensitivity_peak": float(max(result.sensitivity_peak_mimo)),
            "loop_sensitivity_peak": float(max(max(lp.sensitivity_peak) for lp in result.loops)),
            "gain_margin_db": least([np.abs(lp.gain_margin_db) for lp in result.loops]),
            "phase_margin_deg": least([lp.phase_margin_deg for lp in result.loops]),
            "delay_margin_s": least([lp.delay_margin_s for lp in result.loops])}


def test_margins_columns_equal_rotorsim_margins_on_the_rig_built_with_the_case_values(small):
    kps = [1.0, -90.0, 20.0]
    spec = study_from_dict({
        "rig": "small.yaml", "vary": [{"key": "controller.kp", "values": kps}],
        "compute": [{"analysis": "sweep", "from_rpm": 0, "to_rpm": 30000, "points": 7},
                    {"analysis": "margins", **SPEEDS},
                    {"analysis": "margins", "speed_rpm": 6000, "freq_points": 201, "delay_s": 1e-4}],
        # an empty phase margin (no gain crossover at any speed) is infinite: it meets >= 30
        "best": {"minimize": "sweep.px.peak_amplitude_m", "subject_to": ["margins.phase_margin_deg>=30"]}},
        "s.yaml", base=small)
    table = rotorsim.study(spec)
    assert [r["status"] for r in table.rows] == ["ok"] * 3
    for kp, row in zip(kps, table.rows):
        rig = rotorsim.load_rig(small / "small.yaml", overrides={"controller.kp": kp})
        for prefix, direct in (("margins", rotorsim.margins(rig, np.linspace(0, 30000, 4))),
                               ("margins_2", rotorsim.margins(rig, [6000.0], freq_hz=np.geomspace(1, 1e4, 201),
                                                              delay_s=1e-4))):
            for name, value in worst(direct).items():
                got = row[f"{prefix}.{name}"]
                assert (got is None and value is None) or got == pytest.approx(value, rel=1e-12), (kp, prefix, name)
            k = int(np.argmax(direct.sensitivity_peak_mimo))
            assert row[f"{prefix}.sensitivity_peak_speed_rpm"] == direct.speed_rpm[k]
            assert row[f"{prefix}.sensitivity_zone"] == direct.zone_mimo[k]
            # sigma_max(S) bounds every diagonal entry |S_ii|
            assert row[f"{prefix}.loop_sensitivity_peak"] <= row[f"{prefix}.sensitivity_peak"] * (1 + 1e-9)
    pm = [r["margins.phase_margin_deg"] for r in table.rows]
    assert pm[0] is None and pm[1] < 30 and pm[2] < 30        # kp = 1: |L| < 1 everywhere
    peaks = [r["sweep.px.peak_amplitude_m"] for r in table.rows]
    assert min(peaks) < peaks[0] and table.best == 0          # the constraint, not the objective, chose


def test_a_margins_compute_on_a_rig_without_a_controller_is_that_cases_refusal(small):
    rig = yaml.safe_load((small / "small.yaml").read_text())
    del rig["controller"]
    (small / "passive.yaml").write_text(yaml.safe_dump(rig))
    table = rotorsim.study(study_from_dict({"rig": "passive.yaml", "vary": [{"key": "bearings[1].kxx",
                                                                             "values": [2e7]}],
                                            "compute": [{"analysis": "margins", "speed_rpm": 0}]},
                                           "s.yaml", base=small))
    assert table.rows[0]["status"].startswith("refused") and "controller" in table.rows[0]["status"]


@pytest.mark.parametrize("compute, where", [
    ({"analysis": "margins"}, "compute[0].speed_rpm"),
    ({"analysis": "margins", "speed_rpm": 100, "from_rpm": 0}, "compute[0].from_rpm"),
    ({"analysis": "margins", "speed_rpm": -1}, "compute[0].speed_rpm"),
    ({"analysis": "margins", "from_rpm": 10, "to_rpm": 10, "points": 3}, "compute[0].to_rpm"),
    ({"analysis": "margins", "from_rpm": 0, "to_rpm": 10}, "compute[0].points"),
    ({"analysis": "margins", "speed_rpm": 100, "freq_points": 2}, "compute[0].freq_points"),
    ({"analysis": "margins", "speed_rpm": 100, "from_hz": 0}, "compute[0].from_hz"),
    ({"analysis": "margins", "speed_rpm": 100, "to_hz": 0.5}, "compute[0].to_hz"),
    ({"analysis": "margins", "speed_rpm": 100, "delay_s": -1e-3}, "compute[0].delay_s"),
    ({"analysis": "margins", "speed_rpm": 100, "delay": 1e-3}, "compute[0].delay"),
])
def test_a_bad_margins_compute_is_refused_with_its_key_path(small, compute, where):
    with pytest.raises(rotorsim.InputError) as err:
        study_from_dict({"rig": "small.yaml", "vary": [{"key": "controller.kp", "values": [1.0]}],
                         "compute": [compute]}, "s.yaml", base=small)
    assert [p.key_path for p in err.value.problems] == [where], [p.message() for p in err.value.problems]


def test_a_bad_margins_compute_in_a_study_file_exits_2_naming_it(small, capsys):
    (small / "s.yaml").write_text("rig: small.yaml\nvary:\n  - {key: controller.kp, values: [1.0]}\n"
                                  "compute:\n  - {analysis: margins, speed_rpm: 0, freq_points: 1}\n")
    assert main(["study", str(small / "s.yaml")]) == 2
    assert "compute[0].freq_points" in capsys.readouterr().err


@pytest.mark.slow   # the quick subset's longest (8.5 s on the shared machine): a whole tune
def test_the_one_line_tune_with_a_sensitivity_peak_constraint_runs_end_to_end(small, capsys):
    out = small / "out"
    argv = ["tune", str(small / "small.yaml"), "--vary", "controller.kp", "-160", "20", "--minimize", "peak",
            "--subject-to", "sensitivity_peak<=3", "--popsize", "2", "--maxiter", "1", "--refine", "4",
            "--points", "4", "--seed", "3", "--json", "--out", str(out)]
    assert main(argv) == 0
    shown = json.loads(capsys.readouterr().out)
    # scipy's population: 2 x 1 key, at least 5, rounded up to 8 for the Sobol' start; two generations
    assert shown["feasible"] and shown["evaluations"] <= 8 * 2 + 4
    (rule,) = shown["subject_to"]
    assert rule["column"] == "margins.sensitivity_peak" and rule["op"] == "<=" and rule["value"] <= 3
    rows = list(csv.DictReader((out / "tune.csv").open()))
    assert len(rows) == shown["evaluations"]
    # the constraint decided: cases the search ran break it, and the best is the least of those meeting it
    sens = [float(r["margins.sensitivity_peak"]) for r in rows]
    assert max(sens) > 3
    assert shown["value"] == min(float(r["sweep.px.peak_amplitude_m"]) for r, s in zip(rows, sens) if s <= 3)
    # independent: the rig loaded with the best gain, rotorsim.margins and rotorsim.sweep over the
    # rig's analysis.sweep range at --points 4 (margins at min(4, 25))
    rig = rotorsim.load_rig(small / "small.yaml", overrides=shown["best"])
    direct = rotorsim.margins(rig, np.linspace(0, 30000, 4))
    assert max(direct.sensitivity_peak_mimo) == pytest.approx(rule["value"], rel=1e-12)
    sweep = rotorsim.sweep(rig, np.linspace(0, 30000, 4))
    assert np.max(np.abs(sweep.station("px"))) == pytest.approx(shown["value"], rel=1e-12)
    # the short names of the other margins are spelled into their columns
    from rotorsim.cli import build_parser
    from rotorsim.cli.cmd_tune import _flag_tune
    spec = _flag_tune(build_parser().parse_args(argv[:8] + ["--subject-to", "gain_margin>=6",
                                                            "--subject-to", "phase_margin>=30"]))
    assert spec.subject_to == (("margins.gain_margin_db", ">=", 6.0), ("margins.phase_margin_deg", ">=", 30.0))
    assert [c.analysis for c in spec.compute] == ["sweep", "margins"] and spec.compute[1].params["points"] == 7
    # a bad search flag is refused naming the flag
    assert main(argv[:8] + ["--popsize", "1"]) == 2
    assert "--popsize: found 1" in capsys.readouterr().err
