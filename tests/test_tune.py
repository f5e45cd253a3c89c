"""rotorsim tune: the best of a differential evolution against a dense grid and single runs."""
import csv
import json

import numpy as np
import pytest
import yaml

import rotorsim
from rotorsim.cli import main
from rotorsim.study import study_from_dict
from rotorsim.study.tune_spec import tune_from_dict

from avc_helpers import avc_rig_dict

OBJECTIVE = "sweep.px.peak_amplitude_m"
CONSTRAINT = "stability.least_damping_ratio>=2e-5"
COMPUTE = [{"analysis": "sweep", "from_rpm": 0, "to_rpm": 30000, "points": 31},
           {"analysis": "stability", "from_rpm": 0, "to_rpm": 30000, "points": 2}]
# negative kp softens the housing support and moves the response's peak; too much of it,
# or too much kd through the actuators' lag, destabilises: the constrained best is inside
BOX = {"controller.kp": (-160.0, 20.0), "controller.kd": (0.0, 0.16)}


@pytest.fixture
def small(tmp_path):
    rig = avc_rig_dict()
    rig["shaft"][0]["elements"] = 2         # a small rotor: each case is about 0.1 s
    (tmp_path / "small.yaml").write_text(yaml.safe_dump(rig))
    return tmp_path


def tune_dict(**search):
    return {"rig": "small.yaml", "vary": [{"key": k, "from": a, "to": b} for k, (a, b) in BOX.items()],
            "compute": COMPUTE, "minimize": OBJECTIVE, "subject_to": [CONSTRAINT], "seed": 1,
            "search": search}


def test_the_cli_best_is_the_least_feasible_evaluation_and_a_single_run_gives_its_numbers(small, capsys):
    (small / "t.yaml").write_text(yaml.safe_dump(tune_dict(popsize=2, maxiter=1, refine=6)))
    out = small / "out"
    assert main(["tune", str(small / "t.yaml"), "--out", str(out), "--json",
                 "--set", "bearings[1].kxx=3.0e7"]) == 0
    shown = json.loads(capsys.readouterr().out)
    assert sorted(p.name for p in out.iterdir()) == ["best.yaml", "tune.csv", "tune.json", "tune.png"]
    assert json.loads((out / "tune.json").read_text()) == shown
    rows = json.loads(json.dumps(list(csv.DictReader((out / "tune.csv").open()))))
    assert shown["evaluations"] == len(rows) == len({(x["controller.kp"], x["controller.kd"]) for x in rows})
    feasible = [float(x[OBJECTIVE]) for x in rows
                if x["status"] == "ok" and float(x["stability.least_damping_ratio"]) >= 2e-5]
    assert feasible and shown["feasible"] and shown["value"] == min(feasible)
    # independent: the rig loaded with the best values and the --set, one sweep
    rig = rotorsim.load_rig(small / "small.yaml", overrides={**shown["best"], "bearings[1].kxx": 3.0e7})
    sweep = rotorsim.sweep(rig, np.linspace(0, 30000, 31))
    assert np.max(np.abs(sweep.station("px"))) == pytest.approx(shown["value"], rel=1e-12)
    snippet = yaml.safe_load((out / "best.yaml").read_text())
    assert snippet == {"controller": {"kp": shown["best"]["controller.kp"], "kd": shown["best"]["controller.kd"]}}
    # a tuned key set on the command line is refused, naming it
    assert main(["tune", str(small / "t.yaml"), "--set", "controller.kp=1"]) == 2
    assert "controller.kp" in capsys.readouterr().err


@pytest.mark.parametrize("change, where", [
    ({"vary": [{"key": "controller.kp", "from": 2.0, "to": 1.0}]}, "vary[0].to"),
    ({"vary": [{"key": "controller..kp", "from": 0, "to": 1}]}, "vary[0].key"),
    ({"subject_to": ["damping > 2"]}, "subject_to[0]"),
    ({"search": {"popsize": 1}}, "search.popsize"),
    ({"minim": "x"}, "minim"),
])
def test_a_bad_tune_file_names_the_key_path(small, change, where):
    bad = {**tune_dict(), **change}
    with pytest.raises(rotorsim.InputError) as err:
        tune_from_dict(bad, "t.yaml", base=small)
    assert any(p.key_path == where for p in err.value.problems), [p.message() for p in err.value.problems]


def test_an_objective_that_is_no_column_is_refused_with_the_columns(small):
    spec = tune_from_dict({**tune_dict(popsize=2, maxiter=1), "minimize": "sweep.nowhere.peak_amplitude_m"},
                          "t.yaml", base=small)
    with pytest.raises(rotorsim.InputError) as err:
        rotorsim.tune(spec)
    assert "minimize" in err.value.problems[0].message() and OBJECTIVE in err.value.problems[0].message()


@pytest.mark.slow
def test_tune_reaches_a_dense_grids_best_within_1_percent_with_10x_fewer_evaluations(small):
    from concurrent.futures import ProcessPoolExecutor
    from multiprocessing import get_context

    from rotorsim.study.tune import most_evaluations, tune
    distributed = pytest.importorskip("dask.distributed")
    n = 33          # 1089 cases: over 10x the search's 108 at most
    grid = rotorsim.study(study_from_dict({
        "rig": "small.yaml", "compute": COMPUTE,
        "vary": [{"key": k, "range": {"from": a, "to": b, "points": n}} for k, (a, b) in BOX.items()],
        "best": {"minimize": OBJECTIVE, "subject_to": [CONSTRAINT]}}, "grid.yaml", base=small),
        engine="processes", workers=2)
    best = grid.rows[grid.best]
    # the grid's best is inside the box, not on its edge (else the box, not the rig, decides)
    for k, (a, b) in BOX.items():
        assert a < best[k] < b and best[k] not in (grid.rows[0][k], grid.rows[-1][k])
    # ... and the least-damping bound, not the objective alone, holds it there: the grid's least
    # objective over every stable-or-not case is lower (the constrained best is on the bound)
    assert min(r[OBJECTIVE] for r in grid.rows if r["status"] == "ok") < 0.95 * best[OBJECTIVE]
    # differential evolution (6 x 2 keys, rounded up to 16 members; 5 generations: 80 cases) then
    # COBYQA (at most 28): at most 108 cases by construction, a tenth of the grid's 1089, for every
    # seed.  Measured on a 41 x 41 grid: seeds 1..10 all end at 0.9805-0.9807 of the grid's best (a
    # grid point near the bound; the refinement finds the bound between grid lines) in 101-108
    # evaluations (so a refinement budget of 28 changes none of them); differential evolution
    # alone, in its 80, stopped 5 % to 31 % above it.  Two seeds here (the suite's time)
    specs = [tune_from_dict({**tune_dict(popsize=6, maxiter=4, tol=0.0, refine=28), "seed": seed}, "t.yaml",
                            base=small) for seed in range(1, 3)]
    assert all(most_evaluations(spec) * 10 <= n * n for spec in specs)
    with ProcessPoolExecutor(max_workers=2, mp_context=get_context("spawn")) as pool:
        found = list(pool.map(tune, specs))
    step = {k: (b - a) / (n - 1) for k, (a, b) in BOX.items()}
    for seed, res in zip(range(1, 3), found):
        assert res.feasible and res.evaluations * 10 <= n * n, seed
        assert res.value <= 1.01 * best[OBJECTIVE], (seed, res.value / best[OBJECTIVE])
        assert res.row["stability.least_damping_ratio"] >= 2e-5
        # the tuned best is inside the box too, a grid step or more from every edge
        assert all(a + step[k] <= res.best[k] <= b - step[k] for k, (a, b) in BOX.items()), (seed, res.best)
    # independent of the search's bookkeeping: the rig loaded with seed 1's best, one sweep
    rig = rotorsim.load_rig(small / "small.yaml", overrides=found[0].best)
    sweep = rotorsim.sweep(rig, np.linspace(0, 30000, 31))
    assert np.max(np.abs(sweep.station("px"))) == pytest.approx(found[0].value, rel=1e-12)
    # worker processes (127.0.0.1): in-process workers are threads of this process, and
    # warnings.catch_warnings (case.run_case's warnings column) is process-wide, so threads
    # running cases at once swap their warnings between rows
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        on_dask = rotorsim.tune(specs[0], client=client)
    assert on_dask.engine == "dask" and on_dask.best == found[0].best and on_dask.table.rows == found[0].table.rows


def test_a_search_beyond_the_work_budget_is_refused_at_maxiter(small):
    from rotorsim import budget
    spec = tune_from_dict(tune_dict(popsize=200, maxiter=10_000), "t.yaml", base=small)
    budget.configure(seconds=60.0)
    try:
        with pytest.raises(rotorsim.InputError) as err:
            rotorsim.tune(spec)
    finally:
        budget.reset()
    assert err.value.problems[0].key_path == "search.maxiter"


def test_the_flag_form_is_the_tune_file_it_spells(small, capsys):
    """rotorsim tune RIG --vary KEY LOW HIGH --minimize peak[:STATION] --subject-to RULE."""
    rig = yaml.safe_load((small / "small.yaml").read_text())
    rig["analysis"] = {"sweep": {"start_rpm": 0, "stop_rpm": 30000, "points": 31}}
    (small / "small.yaml").write_text(yaml.safe_dump(rig))
    argv = ["tune", str(small / "small.yaml"), "--vary", "controller.kp", "-160", "20",
            "--vary", "controller.kd", "0", "0.16", "--minimize", "peak", "--subject-to", "least_damping>=2e-5"]
    from rotorsim.cli import build_parser
    from rotorsim.cli.cmd_tune import _flag_tune
    spec = _flag_tune(build_parser().parse_args(argv))
    same = tune_from_dict({"rig": str(small / "small.yaml"), "seed": 0, "minimize": OBJECTIVE,
                           "subject_to": [CONSTRAINT],
                           "compute": [{"analysis": "sweep", "from_rpm": 0, "to_rpm": 30000, "points": 31},
                                       {"analysis": "stability", "from_rpm": 0, "to_rpm": 30000, "points": 25}],
                           "vary": [{"key": k, "from": a, "to": b} for k, (a, b) in BOX.items()]}, source="command line")
    assert spec == same          # px is the rig's first sensor
    assert main(argv[:-4] + ["--minimize", "nope"]) == 2          # no such column: refused, listed
    assert "nope" in capsys.readouterr().err
