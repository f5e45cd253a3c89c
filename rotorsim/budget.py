"""Work budgets: estimate an analysis's memory and time from its sizes, refuse beyond a limit.

A sweep of ``10**9`` speeds or a run-up of ``10**9`` seconds is a typing slip, not a
job: without a budget it ends in ``MemoryError`` or runs until killed.  Each
``check_*`` function below estimates, from the rig's sizes alone (nothing is
assembled), the memory the analysis will hold and the time it will take, and
raises :class:`~rotorsim.errors.InputError` naming the value that asked for the
work, the estimate and the limit, when either estimate exceeds the budget.

The estimates are deliberately simple and conservative (the rates are those of
one busy core); they decide only refusals, never results:

* ``FLOPS = 1e9`` floating-point operations per second for compiled loops and
  LAPACK;
* ``VALUE_BYTES = 64`` bytes and ``VALUE_SECONDS = 2e-6`` s per result number
  (held in numpy, again as a Python float for JSON, and written as text);
* a dense eigen solution of order ``N`` costs ``30 N^3`` operations; a sparse
  (ARPACK) one ``ARPACK_SOLVE_S = 0.05`` s plus ``128 (count + 4) n b`` operations
  (``n`` DOFs, half band ``b``); a critical-map point costs 10 of them;
* a sweep with actuators (the closed-loop steady state, solved speed by speed)
  ``CLOSED_LOOP_SPEED_S = 1e-3`` s per speed.

Measured on the NASA Lewis surrogate (90 free DOFs, 36 controller states) the
estimates are 0.9 to 4 times the real time, and the memory 1 to 5 times the
real peak; a refusal names the estimate, so a user who knows better raises the limit.

The default budget is ``DEFAULT_GIB`` = 4 GiB and ``DEFAULT_SECONDS`` = 3600 s of
estimated work; ``ROTORSIM_BUDGET_GIB`` / ``ROTORSIM_BUDGET_S`` in the environment,
or :func:`configure` (the command line's ``--budget-gib`` / ``--budget-s``) raise it.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass

import numpy as np

from .errors import InputError, Problem

DEFAULT_GIB = 4.0
DEFAULT_SECONDS = 3600.0
ENV_GIB, ENV_SECONDS = "ROTORSIM_BUDGET_GIB", "ROTORSIM_BUDGET_S"
FLOPS = 1e9
VALUE_BYTES = 64
VALUE_SECONDS = 2e-6
ARPACK_SOLVE_S = 0.05
CLOSED_LOOP_SPEED_S = 1e-3
GIB = 2.0 ** 30
# a speed above this is a slip: the fastest rotating machines (dental turbines,
# micro gas turbines) stay below 5e5 rpm
MAX_SPEED_RPM = 1e6
# a frequency above this is a slip too: the identify file's ceiling, past any sensor or
# actuator bandwidth (1e300 Hz overflowed a plug-in's response, which was then blamed)
MAX_FREQUENCY_HZ = 1e12
# must match the analyses' own switches (rotorsim/analysis/eigen.py, stability.py)
DENSE_EIGEN_LIMIT = 40
STABILITY_FULL_LIMIT = 400


@dataclass(frozen=True)
class Budget:
    """Limits on one analysis: memory in bytes and estimated time in seconds."""

    memory_bytes: float = DEFAULT_GIB * GIB
    seconds: float = DEFAULT_SECONDS


@dataclass(frozen=True)
class Estimate:
    """What an analysis will need; ``work`` says in words what was counted."""

    memory_bytes: float
    seconds: float
    work: str


_configured: Budget | None = None


def configure(gib: float | None = None, seconds: float | None = None) -> Budget:
    """Set the process-wide budget (``None`` keeps that part of the current one)."""
    global _configured
    base = current()
    _configured = Budget(base.memory_bytes if gib is None else gib * GIB,
                         base.seconds if seconds is None else seconds)
    return _configured


def reset() -> None:
    """Forget :func:`configure`'s budget (back to the environment's or the default)."""
    global _configured
    _configured = None


def current() -> Budget:
    """The budget in force: :func:`configure`'s, else the environment's, else the default."""
    if _configured is not None:
        return _configured
    return Budget(_env_number(ENV_GIB, DEFAULT_GIB) * GIB, _env_number(ENV_SECONDS, DEFAULT_SECONDS))


def _env_number(name: str, default: float) -> float:
    text = os.environ.get(name)
    if text is None or not text.strip():
        return default
    from .number_grammar import parse_number
    value = parse_number(text)
    if value is None or not value > 0:
        raise InputError([Problem(name, text, "a number > 0 (a work budget)", "environment")])
    return value


def require(estimate: Estimate, key_path: str, value, source: str = "",
            budget: Budget | None = None) -> Estimate:
    """Raise :class:`InputError` at ``key_path`` when ``estimate`` exceeds ``budget``."""
    budget = current() if budget is None else budget
    over = []
    if not estimate.memory_bytes <= budget.memory_bytes:
        over.append(f"memory {_gib(estimate.memory_bytes)} GiB above the {_gib(budget.memory_bytes)} "
                    f"GiB budget (--budget-gib or {ENV_GIB} raises it)")
    if not estimate.seconds <= budget.seconds:
        over.append(f"time {_duration(estimate.seconds)} above the {_duration(budget.seconds)} "
                    f"budget (--budget-s or {ENV_SECONDS} raises it)")
    if over:
        raise InputError([Problem(key_path, value, f"a size whose estimated work fits the budget; "
                                  f"{estimate.work} needs " + " and ".join(over), source)])
    global _last
    _last = estimate
    return estimate


_last: Estimate | None = None


def last_estimate() -> Estimate | None:
    """The estimate the last accepted check made (the command line's busy line shows it)."""
    return _last


def forget_estimate() -> None:
    global _last
    _last = None


def _gib(nbytes: float) -> str:
    return f"{nbytes / GIB:.3g}" if math.isfinite(nbytes) else "inf"


def _duration(seconds: float) -> str:
    if not math.isfinite(seconds):
        return "unbounded"
    if seconds < 120:
        return f"{seconds:.3g} s"
    if seconds < 7200:
        return f"{seconds / 60:.3g} min"
    return f"{seconds / 3600:.3g} h"


# -- model sizes ------------------------------------------------------------
@dataclass(frozen=True)
class ModelSize:
    """Upper bounds of a rig's model sizes, from its lists alone."""

    nodes: int
    dofs: int
    half_band: int
    control_states: int
    actuators: int
    sensors: int = 0
    imbalances: int = 0
    controller_states: int = 0     # the controller's own (part of control_states)
    sampled: bool = False          # a digital controller (sample_rate_hz)
    internal_damping: bool = False  # rotating shaft damping (its modes cost more: _eigen_seconds)


def model_size(rig) -> ModelSize:
    """Nodes (element ends plus one per component that may add a node), DOFs (4 per
    node, 2 per housing), the half bandwidth and the controller's states; of a built
    plant (:func:`rotorsim.build`), its exact sizes (a ModelSize is returned as it is)."""
    if isinstance(rig, ModelSize):
        return rig
    if hasattr(rig, "structure"):
        st = rig.structure
        ctrl = (rig.controller.n_states if rig.controller is not None else 0)
        ctrl += sum(b.realization.n_states for b in (*rig.sensors, *rig.actuators))
        c = rig.controller
        return ModelSize(nodes=st.n_nodes, dofs=st.mats.n, half_band=st.mats.bw, control_states=ctrl,
                         actuators=len(rig.actuators), sensors=len(rig.sensors),
                         imbalances=len(rig.imbalance_positions),
                         controller_states=c.n_states if c is not None else 0,
                         sampled=bool(c is not None and c.sampled),
                         internal_damping=any(bool(np.any(getattr(getattr(e, "mesh", None), "damping_internal", 0.0)))
                                              for e in st.elements))
    nodes = (sum(s.elements for s in rig.shaft) + 1 + len(rig.disks) + len(rig.bearings)
             + len(rig.supports) + len(rig.imbalance) + len(rig.sensors) + len(rig.actuators))
    housings = sum(b.housing is not None for b in rig.bearings)
    ctrl = _controller_states(rig) + sum(1 for s in rig.sensors if s.bandwidth_hz is not None)
    ctrl += sum(_actuator_order(a.model) for a in rig.actuators)
    c = rig.controller
    return ModelSize(nodes=nodes, dofs=4 * nodes + 2 * housings, half_band=8 + 2 * min(housings, 1),
                     control_states=ctrl, actuators=len(rig.actuators), sensors=len(rig.sensors),
                     imbalances=len(rig.imbalance), controller_states=_controller_states(rig),
                     sampled=bool(c is not None and c.params.get("sample_rate_hz")),
                     internal_damping=any(s.damping_internal > 0 for s in rig.shaft))


def _controller_states(rig) -> int:
    c = rig.controller
    if c is None:
        return 0
    loops = max(len(c.loops), 1)
    if c.type == "state_space":
        return len(c.params.get("A") or ()) * (1 if c.is_mimo else loops)
    if c.type == "transfer_function":
        return max(len(c.params.get("den") or ()) - 1, 0) * loops
    return loops  # pd: one derivative filter state per loop


def _actuator_order(model) -> int:
    try:
        return int(model.order)
    except Exception:  # a stand-in without a realization: it adds no states we can count
        return 0


def _eigen_seconds(dofs: int, half_band: int, count: int, internal_damping: bool = False) -> float:
    """One eigen solution.  ARPACK shift-invert: Python-level set-up and iterations, a band LU
    and about 16 Arnoldi steps per wanted pair, each a band solve.  Rotating (internal)
    damping (:mod:`rotorsim.analysis.eigen_cluster`): four times that (three band solves a
    step, the wanted set sometimes asked for twice) and 20 ms per mode for its refinement.
    Measured on the internal-damping rig with 2,000 elements (8,004 DOFs, 12 modes, a quiet
    machine): 0.15-0.20 s a speed without internal damping (estimate 0.14 s), 0.53-1.27 s
    with it (estimate 0.80 s; before eigen_cluster 0.21-3.2 s, and 3-77 s on a loaded one).
    """
    if dofs <= DENSE_EIGEN_LIMIT:
        return 30.0 * (2 * dofs) ** 3 / FLOPS
    seconds = ARPACK_SOLVE_S + (8.0 * dofs * half_band ** 2 + 128.0 * (count + 4) * dofs * half_band) / FLOPS
    return 4.0 * seconds + 0.02 * (count + 4) if internal_damping else seconds


# -- estimates per analysis ---------------------------------------------------
def sweep_estimate(rig, n_speeds: int, n_at: int = 0) -> Estimate:
    """Band LU per speed; the response at every node (x, y), sensor and ``at`` position."""
    size = model_size(rig)
    columns = 2 * size.nodes + 2 * n_at + size.sensors + 2 * size.actuators
    values = 2.0 * n_speeds * columns      # complex: two real numbers each
    ops = n_speeds * 8.0 * (size.dofs + size.control_states) * size.half_band ** 2
    per_speed = CLOSED_LOOP_SPEED_S if size.actuators else 0.0
    return Estimate(values * VALUE_BYTES, ops / FLOPS + n_speeds * per_speed + values * VALUE_SECONDS,
                    f"a sweep of {n_speeds} speeds x {size.dofs} DOFs")


def campbell_estimate(rig, n_speeds: int, count: int = 8) -> Estimate:
    """One eigen solution per speed; the tracked mode shapes are all kept."""
    size = model_size(rig)
    kept = count + 4
    memory = n_speeds * size.dofs * kept * 16.0 + n_speeds * kept * 3 * VALUE_BYTES
    seconds = n_speeds * _eigen_seconds(size.dofs, size.half_band, count, size.internal_damping)
    how = " with internal damping" if size.internal_damping else ""
    return Estimate(memory, seconds + n_speeds * kept * 3 * VALUE_SECONDS,
                    f"a Campbell diagram of {n_speeds} speeds x {size.dofs} DOFs x {kept} modes{how}")


def critical_map_estimate(rig, n_stiffness: int, count: int = 4) -> Estimate:
    size = model_size(rig)
    seconds = n_stiffness * 10 * _eigen_seconds(size.dofs, size.half_band, count)
    memory = 4.0 * size.dofs * size.half_band * 16 + n_stiffness * count * VALUE_BYTES
    return Estimate(memory, seconds + n_stiffness * count * VALUE_SECONDS,
                    f"a critical speed map of {n_stiffness} stiffnesses x {size.dofs} DOFs")


def stability_estimate(rig, n_speeds: int, n_modes: int | None = None) -> Estimate:
    """A dense eigen solution of the whole first-order closed loop per speed."""
    size = model_size(rig)
    if n_modes is None and size.dofs <= STABILITY_FULL_LIMIT:
        order = 2 * size.dofs + size.control_states
    else:
        order = 2 * ((n_modes or 30) + size.actuators + size.imbalances) + size.control_states
    memory = 6.0 * order ** 2 * 16 + n_speeds * 4 * VALUE_BYTES
    ops = n_speeds * 30.0 * order ** 3
    return Estimate(memory, ops / FLOPS + n_speeds * 4 * VALUE_SECONDS,
                    f"a stability analysis of {n_speeds} speeds x {order} states")


def runup_steps(start_rpm: float, stop_rpm: float, duration_s: float, steps_per_cycle: int = 64) -> float:
    """The run-up's step count: ``steps_per_cycle`` per revolution at top speed, at least 2000."""
    f_max = max(abs(start_rpm), abs(stop_rpm)) / 60.0
    return max(duration_s * steps_per_cycle * f_max, 2000.0)


# must match rotorsim/analysis/runup_split.py MIN_STATES
SPLIT_MIN_STATES = 24


def runup_estimate(rig, start_rpm: float, stop_rpm: float, duration_s: float, n_modes: int = 20,
                   steps_per_cycle: int = 64, n_at: int = 0) -> Estimate:
    """Every step's outputs and the speed profile (about 12 numbers per step) are held.

    Time, in operations at ``FLOPS`` (coefficients measured on the NASA Lewis surrogate with
    controllers of 2 to 300 states, 84 to 382 closed-loop states, tests/test_budget.py):
    0.5 s of set-up; per step ``N^2`` (the dense kernel's products with the ``N x N``
    transition matrix), or with a controller split off (:mod:`rotorsim.analysis.runup_split`:
    ``n_c >= SPLIT_MIN_STATES`` continuous states) ``4 n_p^2 + 40 N`` on the plant's
    ``n_p = N - n_c`` states; per 1 % speed band three closed loops built (``23 N^2`` each) and
    ``1.5 N^3`` for the dense transition matrices (``1.5 n_p^3`` split); about 34 stability
    checks of ``1.5 N^3`` (a dense eigenvalue solve).
    """
    size = model_size(rig)
    steps = runup_steps(start_rpm, stop_rpm, duration_s, steps_per_cycle)
    order = 2 * (n_modes + size.actuators + size.imbalances) + size.control_states
    n_c = size.controller_states if size.controller_states >= SPLIT_MIN_STATES and not size.sampled else 0
    n_p = order - n_c
    outputs = size.sensors + 2 * n_at + size.actuators + 2 * size.imbalances
    memory = steps * (outputs + 12) * 8.0
    top = max(abs(start_rpm), abs(stop_rpm), 1e-9)
    bands = min(steps, math.ceil(abs(stop_rpm - start_rpm) / (0.01 * top)) + 1)
    checks = math.ceil(bands / max(1, (bands - 1) // 25))
    per_step = (4.0 * n_p ** 2 + 40.0 * order) if n_c else float(order) ** 2
    per_band = 3 * 23.0 * order ** 2 + 1.5 * (n_p if n_c else order) ** 3
    ops = steps * per_step + bands * per_band + checks * 1.5 * order ** 3
    how = f", the controller's {n_c} split off" if n_c else ""
    return Estimate(memory, 0.5 + ops / FLOPS, f"a run-up of {steps:.3g} steps x {order} states{how}")


# -- checks the analyses and the command line call ------------------------------
def check_sweep(rig, n_speeds: int, n_at: int = 0, key_path: str = "speeds_rpm", source: str = "",
                budget: Budget | None = None) -> Estimate:
    """Refuse a sweep beyond the budget (``key_path`` names what asked for its size)."""
    return require(sweep_estimate(rig, n_speeds, n_at), key_path, n_speeds, source, budget)


def check_campbell(rig, n_speeds: int, count: int = 8, key_path: str = "speeds_rpm", source: str = "",
                   budget: Budget | None = None) -> Estimate:
    return require(campbell_estimate(rig, n_speeds, count), key_path, n_speeds, source, budget)


def check_critical_map(rig, n_stiffness: int, count: int = 4, key_path: str = "stiffness_n_per_m",
                       source: str = "", budget: Budget | None = None) -> Estimate:
    return require(critical_map_estimate(rig, n_stiffness, count), key_path, n_stiffness, source, budget)


def check_stability(rig, n_speeds: int, n_modes: int | None = None, key_path: str = "speeds_rpm",
                    source: str = "", budget: Budget | None = None) -> Estimate:
    return require(stability_estimate(rig, n_speeds, n_modes), key_path, n_speeds, source, budget)


def check_runup(rig, start_rpm: float, stop_rpm: float, duration_s: float, n_modes: int = 20,
                steps_per_cycle: int = 64, n_at: int = 0, key_path: str = "duration_s", source: str = "",
                budget: Budget | None = None, value=None) -> Estimate:
    """Refuse a run-up beyond the budget; ``value`` (default ``duration_s``) is the one
    ``key_path`` names."""
    est = runup_estimate(rig, start_rpm, stop_rpm, duration_s, n_modes, steps_per_cycle, n_at)
    return require(est, key_path, duration_s if value is None else value, source, budget)


def analysis_block_problems(rig) -> list[Problem]:
    """Problems of the rig's ``analysis:`` defaults that exceed the budget (the loader calls
    this once the rig is built: the estimates need its sizes)."""
    checks = {"sweep": lambda b: check_sweep(rig, b["points"], key_path="analysis.sweep.points",
                                             source=rig.source),
              "campbell": lambda b: check_campbell(rig, b["points"], key_path="analysis.campbell.points",
                                                   source=rig.source),
              "runup": lambda b: check_runup(rig, b["start_rpm"], b["stop_rpm"], b["duration_s"],
                                             key_path="analysis.runup.duration_s", source=rig.source)}
    out = []
    for kind, check in checks.items():
        if kind in rig.analysis:
            try:
                check(rig.analysis[kind])
            except InputError as err:
                out.extend(err.problems)
    return out


def speed_problem(value: float, key_path: str, source: str = "") -> Problem | None:
    """A problem when ``|value|`` exceeds :data:`MAX_SPEED_RPM`, else ``None``."""
    if abs(value) <= MAX_SPEED_RPM:
        return None
    return Problem(key_path, value, f"a speed of magnitude <= {MAX_SPEED_RPM:g} rpm (faster than any "
                   "rotating machine)", source)
