"""Work budgets (issue 13, item 1): sizes estimated before the work, refused beyond a limit.

Before: `--points 1000000000` on sweep, campbell, critical-map and stability ended in
MemoryError (exit 1), a 10,000,000-point sweep ran until killed, `--duration-s 1e9`
asked for TiB and `--to-rpm 1e300` printed a 200-digit speed.
"""
import tracemalloc

import numpy as np
import pytest

import rotorsim
from rotorsim import budget
from rotorsim.cli import main
from rotorsim.errors import InputError
from rotorsim.rig import rig_from_dict

from avc_helpers import avc_rig_dict

FRISWELL = "rigs/friswell_5_9_1.yaml"
NASA = "rigs/nasa_lewis_avc.yaml"


@pytest.fixture(autouse=True)
def _fresh_budget(monkeypatch):
    monkeypatch.delenv(budget.ENV_GIB, raising=False)
    monkeypatch.delenv(budget.ENV_SECONDS, raising=False)
    budget.reset()
    yield
    budget.reset()


def test_model_size_counts_what_the_rig_lists():
    rig = rotorsim.load_rig(FRISWELL)
    size = budget.model_size(rig)
    # 6 elements -> 7 nodes, plus one per disk (2) and bearing (2) that may add a node
    assert (size.nodes, size.dofs, size.half_band, size.control_states) == (11, 44, 8, 0)
    # the mesh itself never has more nodes than the bound
    assert rotorsim.build(rig).structure.n_nodes <= size.nodes


def test_sweep_estimate_by_hand():
    rig = rotorsim.load_rig(FRISWELL)
    est = budget.sweep_estimate(rig, 1000)
    values = 2 * 1000 * (2 * 11)                     # complex x and y at 11 nodes
    assert est.memory_bytes == values * budget.VALUE_BYTES
    ops = 1000 * 8.0 * 44 * 8 ** 2
    assert est.seconds == pytest.approx(ops / budget.FLOPS + values * budget.VALUE_SECONDS, rel=1e-12)


def test_sweep_memory_estimate_covers_the_result_arrays():
    rig = rotorsim.load_rig("rigs/housing_example.yaml")
    n = 2000
    res = rotorsim.sweep(rig, np.linspace(0, 3000, n))   # below its 3750 rpm onset
    held = res.node_x.nbytes + res.node_y.nbytes + res.readings.nbytes
    assert budget.sweep_estimate(rig, n).memory_bytes >= held


def test_runup_steps_follow_the_integrator_rule():
    # 64 steps per revolution at top speed: 12000 rpm = 200 rev/s for 10 s -> 128000 steps;
    # the integrator never takes fewer than 2000
    assert budget.runup_steps(0, 12000, 10.0) == 128000
    assert budget.runup_steps(0, 10, 0.1) == 2000
    rig = rotorsim.load_rig(NASA)
    assert rotorsim.runup(rig, 0, 3000, 0.5).n_steps == pytest.approx(budget.runup_steps(0, 3000, 0.5), abs=1)


def test_require_names_estimate_limit_and_option():
    est = budget.Estimate(memory_bytes=8 * budget.GIB, seconds=10.0, work="a sweep of 9 speeds")
    with pytest.raises(InputError) as err:
        budget.require(est, "--points", 9, "command line", budget.Budget(4 * budget.GIB, 3600))
    msg = err.value.problems[0].message()
    assert "--points" in msg and "found 9" in msg and "8 GiB" in msg and "4 GiB" in msg
    assert "--budget-gib" in msg
    budget.require(est, "--points", 9, budget=budget.Budget(8 * budget.GIB, 10.0))   # exactly at it


def test_environment_raises_and_bad_environment_is_refused(monkeypatch):
    monkeypatch.setenv(budget.ENV_GIB, "64")
    assert budget.current().memory_bytes == 64 * budget.GIB
    monkeypatch.setenv(budget.ENV_GIB, "lots")
    with pytest.raises(InputError) as err:
        budget.current()
    assert err.value.problems[0].key_path == budget.ENV_GIB


@pytest.mark.parametrize("command", [
    ["sweep", NASA, "--from-rpm", "0", "--to-rpm", "5000", "--points", "1000000000"],
    ["sweep", NASA, "--from-rpm", "0", "--to-rpm", "5000", "--points", "10000000"],
    ["campbell", FRISWELL, "--from-rpm", "0", "--to-rpm", "5000", "--points", "1000000000"],
    ["stability", FRISWELL, "--from-rpm", "0", "--to-rpm", "5000", "--points", "1000000000"],
    ["critical-map", FRISWELL, "--points", "1000000000"],
    ["runup", NASA, "--from-rpm", "0", "--to-rpm", "5000", "--duration-s", "1e9"],
])
def test_huge_work_is_refused_before_it_starts_with_the_estimate(command, capsys):
    """Refused before anything of the size is allocated: the peak traced allocation (numpy
    reports its buffers to tracemalloc) stays far below the work's gigabytes."""
    tracemalloc.start()
    try:
        assert main(command) == 2
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 200e6, peak
    err = capsys.readouterr().err
    assert "needs" in err and "budget" in err and "internal error" not in err
    assert "--points" in err or "--duration-s" in err


def test_budget_option_raises_and_lowers_the_limit(capsys):
    args = ["sweep", NASA, "--from-rpm", "0", "--to-rpm", "5000", "--points", "200"]
    assert main(args + ["--budget-gib", "0.00001"]) == 2
    assert "above the 1e-05 GiB budget" in capsys.readouterr().err
    assert main(args) == 0              # the next run starts from the default again
    capsys.readouterr()


@pytest.mark.parametrize("flag,value", [("--to-rpm", "1e9"), ("--to-rpm", "1e300"),
                                        ("--from-rpm", "2e6")])
def test_absurd_speeds_are_refused_on_the_command_line(flag, value, capsys):
    args = ["runup", NASA, "--from-rpm", "0", "--to-rpm", "5000", "--duration-s", "1"]
    args[args.index(flag) + 1] = value
    with pytest.raises(SystemExit) as info:
        main(args)
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert "1e+06 rpm" in err and len(err) < 2000


def test_analysis_block_is_judged_at_load():
    data = avc_rig_dict()
    data["analysis"] = {"sweep": {"start_rpm": 0, "stop_rpm": 6000, "points": 10 ** 9},
                        "runup": {"start_rpm": 0, "stop_rpm": 6000, "duration_s": 1e9},
                        "modes": {"speed_rpm": 5e6}}
    with pytest.raises(InputError) as err:
        rig_from_dict(data, "r.yaml")
    paths = {p.key_path for p in err.value.problems}
    assert paths == {"analysis.modes.speed_rpm"}     # reading problems first
    del data["analysis"]["modes"]
    with pytest.raises(InputError) as err:
        rig_from_dict(data, "r.yaml")
    paths = {p.key_path for p in err.value.problems}
    assert paths == {"analysis.sweep.points", "analysis.runup.duration_s"}
    budget.configure(gib=1e9, seconds=1e12)
    assert rig_from_dict(data).analysis["sweep"]["points"] == 10 ** 9
