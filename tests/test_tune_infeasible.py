"""A tune that no evaluated case satisfies: exit 3, no best.yaml, each constraint's best value seen.

The reference for "best value seen" is the search's own table as written (tune.csv, read
back with csv), and for the limiting pole a dense eigen solution of the closed loop at the
reported case and speed (numpy.linalg.eigvals on the first-order matrix, not the
stability analysis' solver).
"""
import csv
import json

import numpy as np
import pytest
import yaml

from rotorsim.cli import main

from avc_helpers import avc_rig_dict

DAMPING = "stability.least_damping_ratio"
SENS = "margins.sensitivity_peak"
COMPUTE = [{"analysis": "sweep", "from_rpm": 0, "to_rpm": 30000, "points": 31},
           {"analysis": "stability", "from_rpm": 0, "to_rpm": 30000, "points": 2},
           {"analysis": "margins", "speed_rpm": 0, "freq_points": 101}]


@pytest.fixture
def small(tmp_path):
    rig = avc_rig_dict()
    rig["shaft"][0]["elements"] = 2
    (tmp_path / "small.yaml").write_text(yaml.safe_dump(rig))
    return tmp_path


def _tune_file(small, rules):
    (small / "t.yaml").write_text(yaml.safe_dump({
        "rig": "small.yaml", "compute": COMPUTE, "minimize": "sweep.px.peak_amplitude_m", "subject_to": rules,
        "vary": [{"key": "controller.kp", "from": -160.0, "to": 20.0},
                 {"key": "controller.kd", "from": 0.0, "to": 0.16}],
        "seed": 1, "search": {"popsize": 2, "maxiter": 1, "refine": 0}}))
    return small / "t.yaml"


def _closed_loop_least_damped(small, kp, kd, rpm):
    """(damping ratio, frequency Hz) of the least damped pole: dense eigvals of the closed loop."""
    from rotorsim import build, load_rig
    from rotorsim.analysis.eigen import system_at
    from rotorsim.fe.banded import band_to_sparse
    from rotorsim.plant.state_space import first_order
    plant = build(load_rig(small / "small.yaml", overrides={"controller.kp": kp, "controller.kd": kd}))
    M, D, K = (band_to_sparse(a, plant.mats.bw).toarray() for a in system_at(plant.mats, rpm))
    lam = np.linalg.eigvals(first_order(plant, M, D, K).A)
    lam = lam[np.abs(lam.imag) > 1.0]           # oscillating poles (as the stability analysis ranks them)
    zeta = -lam.real / np.abs(lam)
    k = int(np.argmin(zeta))
    return zeta[k], abs(lam[k].imag) / (2 * np.pi)


def test_nothing_feasible_exits_3_writes_no_best_yaml_and_reports_the_best_seen(small, capsys):
    path = _tune_file(small, [f"{DAMPING}>=0.9", f"{SENS}<=1.0"])
    out = small / "out"
    out.mkdir()
    (out / "best.yaml").write_text("controller: {kp: 1.0}\n")       # an earlier run's answer
    assert main(["tune", str(path), "--out", str(out)]) == 3
    text = capsys.readouterr().out
    assert sorted(p.name for p in out.iterdir()) == ["tune.csv", "tune.json", "tune.png"]
    rows = [r for r in csv.DictReader((out / "tune.csv").open()) if r["status"] == "ok"]
    assert len(rows) >= 8
    best_damping = max(float(r[DAMPING]) for r in rows)
    best_sens = min(float(r[SENS]) for r in rows)
    assert best_damping < 0.9 and best_sens > 1.0     # (a sensitivity peak is never below 1 with a crossover)
    shown = json.loads((out / "tune.json").read_text())
    assert shown["feasible"] is False and shown["value"] is None
    reach = {e["column"]: e for e in shown["constraints_reached"]}
    assert reach[DAMPING]["best_seen"] == best_damping and reach[SENS]["best_seen"] == best_sens
    assert reach[DAMPING]["short_by"] == pytest.approx(0.9 - best_damping, rel=1e-12)
    assert reach[SENS]["short_by"] == pytest.approx(best_sens - 1.0, rel=1e-12)
    # the closest constraint is the least shortfall relative to its bound
    rel = {DAMPING: (0.9 - best_damping) / 0.9, SENS: (best_sens - 1.0) / 1.0}
    assert shown["closest_constraint"]["column"] == min(rel, key=rel.get)
    assert f"closest: {min(rel, key=rel.get)}" in text and "exit status 3" in text
    assert f"best {best_damping:.6g}" in text and f"best {best_sens:.6g}" in text
    # the limiting pole named is the least damped pole of that case, by a dense eigen solution
    at = reach[DAMPING]["at"]
    row = next(r for r in rows if float(r[DAMPING]) == best_damping)
    zeta, f_hz = _closed_loop_least_damped(small, at["controller.kp"], at["controller.kd"],
                                           float(row["stability.least_damped_speed_rpm"]))
    assert zeta == pytest.approx(best_damping, rel=1e-6)
    assert f"the {f_hz:.4g} Hz pole" in reach[DAMPING]["limited_by"]
    # no rig snippet on stdout: nothing to paste
    assert "controller:\n" not in text


def test_nothing_feasible_json_still_exits_3(small, capsys):
    path = _tune_file(small, [f"{DAMPING}>=0.9"])
    assert main(["tune", str(path), "--json"]) == 3
    shown = json.loads(capsys.readouterr().out)
    assert shown["feasible"] is False and shown["closest_constraint"]["column"] == DAMPING


def test_the_infeasible_snippet_is_commented_out_and_says_so(small):
    import rotorsim
    res = rotorsim.tune(str(_tune_file(small, [f"{DAMPING}>=0.9"])))
    snippet = res.rig_snippet()
    assert snippet.startswith("# INFEASIBLE")
    assert yaml.safe_load(snippet) is None         # only comments: nothing a rig would read
    fig = res.plot()                               # tune.png says so too
    assert "INFEASIBLE" in fig.texts[0].get_text()
