"""Issue 13 item 11: a run-up with a controller of many states, split from the plant
(rotorsim/analysis/runup_split.py), is the dense kernel's recurrence in other coordinates.

Checked against the dense kernel (round-off), the numpy twin of the numba kernel, and an
independent computation: the steady state of a constant-speed run-up against the
frequency-domain sweep of the full (unreduced) model."""
from __future__ import annotations

import copy
import importlib
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

import rotorsim
from rotorsim import budget
from rotorsim.analysis import runup_split
from rotorsim.rig import rig_from_dict

RIG = Path(__file__).resolve().parents[1] / "rigs" / "nasa_lewis_avc.yaml"
runup_module = importlib.import_module("rotorsim.analysis.runup")


def _controller(n: int, seed: int = 1) -> dict:
    """The rig's PD loops as a MIMO state space (2 derivative-filter states, the same
    transfer functions) plus n - 2 states of a dense, stable filter bank coupled in weakly
    (a random orthogonal similarity of 2x2 blocks, poles -0.3 w +- i w, 20 Hz..5 kHz)."""
    rng = np.random.default_rng(seed)
    g, kp, kd, wf = 10.0, 5.06, 0.040, 2 * np.pi * 2000
    A, B, C = np.zeros((n, n)), np.zeros((n, 2)), np.zeros((4, n))
    sign = np.array([[1, 0], [-1, 0], [0, 1], [0, -1]], float)     # ax1, ax2, ay1, ay2 from px, py
    for j in range(2):
        A[j, j], B[j, j] = -wf, 1.0
        C[:, j] = -g * kd * wf ** 2 * sign[:, j]
    k = n - 2
    blk = np.zeros((k, k))
    for i, w in enumerate(2 * np.pi * np.geomspace(20, 5000, k // 2)):
        blk[2 * i:2 * i + 2, 2 * i:2 * i + 2] = [[-0.3 * w, w], [-w, -0.3 * w]]
    Q, _ = np.linalg.qr(rng.standard_normal((k, k)))
    A[2:, 2:] = Q @ blk @ Q.T
    B[2:] = 1e-2 * rng.standard_normal((k, 2))
    C[:, 2:] = 1e-2 * rng.standard_normal((4, k))
    return {"type": "state_space", "inputs": ["px", "py"], "outputs": ["ax1", "ax2", "ay1", "ay2"],
            "A": A.tolist(), "B": B.tolist(), "C": C.tolist(), "D": (g * (kp + kd * wf) * sign).tolist()}


def _plant(n: int, **extra):
    data = yaml.safe_load(RIG.read_text())
    data["controller"] = dict(_controller(n), **extra)
    data.pop("analysis", None)
    return rotorsim.build(rig_from_dict(data, source="<split>"))


@pytest.fixture(scope="module")
def plant40():
    return _plant(40)


def _rel(a, b):
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


def _counted(monkeypatch):
    calls = []
    real = runup_module.split_block
    monkeypatch.setattr(runup_module, "split_block", lambda *a: calls.append(1) or real(*a))
    return calls


def test_split_is_the_dense_recurrence(plant40, monkeypatch):
    calls = _counted(monkeypatch)
    a = rotorsim.runup(plant40, 0.0, 12000.0, 0.3)
    assert calls                                    # the split path ran
    b = rotorsim.runup(plant40, 0.0, 12000.0, 0.3, split=False)
    for key in ("envelope_m", "command_envelope_v", "major_semi_axis_m"):
        assert _rel(getattr(a, key), getattr(b, key)) < 1e-9, key


def test_split_with_saturated_commands(monkeypatch):
    """The limit gaps (command limit 20 V against peaks of 45 V) take the same path."""
    plant = _plant(30, command_limit=20.0)
    calls = _counted(monkeypatch)
    a = rotorsim.runup(plant, 0.0, 12000.0, 0.3)
    b = rotorsim.runup(plant, 0.0, 12000.0, 0.3, split=False)
    assert calls and np.max(a.command_envelope_v) == pytest.approx(20.0)
    assert _rel(a.envelope_m, b.envelope_m) < 1e-9 and _rel(a.command_envelope_v, b.command_envelope_v) < 1e-9


def test_numba_kernel_and_numpy_twin_agree(plant40):
    a = rotorsim.runup(plant40, 0.0, 6000.0, 0.1)
    b = rotorsim.runup(plant40, 0.0, 6000.0, 0.1, kernel="numpy")
    assert _rel(a.envelope_m, b.envelope_m) < 1e-12 and _rel(a.command_envelope_v, b.command_envelope_v) < 1e-12


@pytest.mark.parametrize("speed", [3000.0, 9000.0])
def test_constant_speed_steady_state_is_the_sweep(plant40, speed):
    """3 s at constant speed: the last revolutions' envelope is the steady-state amplitude of
    the full model's sweep to 2e-3 (measured 1.2e-5..4.2e-4: the 20-mode reduction, the
    trapezoid's phase error at 64 steps a turn, and a maximum read from 64 samples a turn)."""
    res = rotorsim.runup(plant40, speed, speed, 3.0)
    sweep = rotorsim.sweep(plant40, [speed], refine=False).to_dict()["stations"]
    amp = {s["name"]: s["amplitude_m"][0] for s in sweep}
    env = res.envelope_m[-20:].max(axis=0)
    for name, value in zip(res.names, env):
        assert value == pytest.approx(amp[name], rel=2e-3), name


def test_an_ill_conditioned_controller_keeps_the_dense_kernel():
    """A defective A (a Jordan chain) has no well-conditioned modal basis: no split."""
    ctrl = _controller(30)
    A = np.array(ctrl["A"])
    A[2:, 2:] = -1000.0 * np.eye(28) + np.diag(np.full(27, 1.0), 1)
    ctrl["A"] = A.tolist()
    data = yaml.safe_load(RIG.read_text())
    data["controller"] = ctrl
    plant = rotorsim.build(rig_from_dict(data, source="<jordan>"))
    assert runup_split._real_modal(np.asarray(plant.controller.A, float)) is None


def test_budget_counts_the_split_controller(plant40, monkeypatch):
    """The estimate follows the split (a plant of n_p states, not N) and counts the work the
    run-up does: its step count and the state sizes (closed loop N, split-off plant n_p) are
    the ones the run-up used (a count of operations, not this machine's speed: the timing
    is benchmarks/avc.py's)."""
    e2, e300 = (budget.runup_estimate(budget.ModelSize(nodes=24, dofs=90, half_band=10, control_states=34 + n,
                                                         actuators=4, sensors=4, imbalances=1,
                                                         controller_states=n), 0, 12000, 2.0)
                for n in (2, 300))
    assert "controller's 300 split off" in e300.work and e300.seconds < 20 * e2.seconds
    seen = {}
    make = runup_module.ControllerSplit.make

    def spy(plant, cl):
        cut = make(plant, cl)
        seen.update(N=cl.A.shape[0], n_p=None if cut is None else cut.n_p)
        return cut

    monkeypatch.setattr(runup_module.ControllerSplit, "make", staticmethod(spy))
    res = rotorsim.runup(plant40, 0.0, 12000.0, 0.5)
    est = budget.runup_estimate(plant40, 0.0, 12000.0, 0.5)
    assert res.n_steps == round(budget.runup_steps(0.0, 12000.0, 0.5))
    steps, order = re.search(r"of (\S+) steps x (\d+) states", est.work).groups()
    assert float(steps) == pytest.approx(res.n_steps, rel=1e-3)
    # the estimate's order is an upper bound: the basis holds n_modes modes plus one static
    # deflection per actuator and imbalance, and the reduction drops the statics the modes
    # already span (here all of them: reduced_size 20)
    size = budget.model_size(plant40)
    statics = 2 * (size.actuators + size.imbalances)
    assert seen["N"] == 2 * res.reduced_size + size.control_states
    assert seen["N"] <= int(order) <= seen["N"] + statics
    n_c = plant40.controller.n_states
    assert seen["n_p"] == seen["N"] - n_c and f"controller's {n_c} split off" in est.work
    assert budget.SPLIT_MIN_STATES == runup_split.MIN_STATES
