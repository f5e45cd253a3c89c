"""Run-up transient of the reduced closed loop through a speed profile.

Equations of motion with a variable spin speed Omega(t), alpha = dOmega/dt:

    M q'' + (C + Omega G) q' + (K + alpha K_a) q = f(t).

The imbalance force includes the angular-acceleration term:
f_x = a (Omega^2 cos(theta + phi) + alpha sin(theta + phi)),
f_y = a (Omega^2 sin(theta + phi) - alpha cos(theta + phi)),
i.e. f = Re[F (Omega^2 - i alpha) e^{i theta}] with the complex pattern F of the
steady-state sweep.  Gyroscopic and speed-dependent bearing terms follow the
current speed.  A controller ``command_limit`` saturates the commands.

Spin-acceleration stiffness K_a (:mod:`rotorsim.fe.spin_acceleration`; docs/runup.md
derives it from the Lagrangian).  A disk's kinetic energy, in the Cardan angles rot_x,
rot_y and the spin angle phi, holds ``Ip phi' rot_x' rot_y``; which rotation the drive
prescribes decides where the alpha term lands:

* ``spin_acceleration="gyroscopic"`` (default): the drive holds the spin rate about the
  bearing axis z (the drive torque Ip alpha acts about z).  Then K_a = G, the gyroscopic
  matrix as assembled (rot_x row +Ip, rot_y row -Ip, and the shaft's rotary inertia
  element by element): Euler's law on H = Id n x n' + Ip Omega n.
* ``"cardan"``: the drive holds the last Cardan angle of the sequence rot_x, rot_y,
  spin: only the first rotation's (rot_x) equation has d/dt(Ip Omega rot_y),
  K_a = the rows of G of the y-plane DOFs (v, rot_x).
* ``"ross"``: ROSS 2.3's Ksdt (DiskElement.Kdt: +Ip in the rot_y row at rot_x;
  ShaftElement.Kst: the Euler-Bernoulli rotary-inertia rows of the x-plane, u and rot_y,
  with the opposite sign of G), K_a = -(x-plane rows of G) with the shaft's shear
  parameter set to 0; on a disk, the transpose of ``cardan``.  No prescribed rotation
  gives it; it is there to compare with ROSS's run-ups.
* ``"off"``: no term (the drive holds the spin rate about the disk's own axis).

Accuracy (tests/test_runup_reference.py: an overhung disk, Ip = 4.0 kg m^2,
run up 0..6000 rpm in 0.5 s, Ip alpha = 5e3 N m/rad, where the term changes the
orbit envelope by 16 %): against an independent LSODA integration of the full
model on the same time grid, the per-revolution envelope with the default
``steps_per_cycle=64`` is within 4.8e-4 of the peak, with 256 within 3.0e-5.
The per-revolution maximum of 64 samples per cycle also sits up to 2.3e-3 below
the continuous maximum (sampling, not integration).
Integration: :mod:`rotorsim.fe.transient_kernels`.  Bearing coefficients given as speed
tables are taken implicitly at every step's own speed (:mod:`rotorsim.analysis.runup_tables`,
:mod:`rotorsim.fe.transient_tables`): carried explicitly across a speed band, as the rest of
the speed dependence is, a steep table on a stiff film diverged where the model is stable
(tests/test_runup_speed_tables.py: against a Radau integration of the full model with the
coefficients at the instantaneous speed, 2.3e-6 of the envelope's peak).  Such rigs take the
dense kernel even with a large controller (the split has no implicit coefficient term).
"""
from __future__ import annotations

import warnings

import numpy as np

from .. import budget
from ..errors import MISSING, InputError, Problem
from ..fe.assembly import RPM
from ..fe.spin_acceleration import FORMS
from ..fe.transient_kernels import split_block, split_block_numpy, trapezoid_block, trapezoid_block_numpy
from ..fe.transient_tables import trapezoid_tables, trapezoid_tables_numpy
from ..plant import as_plant
from ..plant.state_space import first_order
from .drive_limits import limit_report, slew_per_step
from .growth import judge
from .passivity import passive_rotor
from .reduction import reduce_rotor
from .runup_digital import SampleAndHold, held_loop_growth, held_steps_per_cycle, sampled_step
from .runup_result import RunupResult, orbit_pairs
from .runup_split import ControllerSplit
from .runup_tables import CoefficientTerm
from .stability import describe_ranges, unstable_ranges, unstable_subject
from .sweep import response_probes

__all__ = ["RunupResult", "runup", "spin_acceleration_stiffness"]

SPIN_ACCELERATION = FORMS

#: A station displacement (m) beyond which a run-up is stopped as diverged: no rotor moves
#: a metre sideways, and a linear model stopped there never overflows to NaN.
DIVERGENCE_M = 1.0


def _first_divergent(y_block: np.ndarray, n_stations: int) -> int | None:
    """Index in ``y_block`` of the first step whose station output is beyond DIVERGENCE_M
    (or not finite), None when the block stayed within it.  Called once per block."""
    bad = ~(np.abs(y_block[:, :n_stations]) <= DIVERGENCE_M)
    rows = np.flatnonzero(bad.any(axis=1))
    return int(rows[0]) if rows.size else None


def _divergence(env, speed, time, y, t, stopped_rpm, stopped_s, unstable_at, model_rate):
    """The :class:`Divergence` of a stopped run-up.

    The growth rate is measured over the last three decades before the bound: the time
    the running peak of the station outputs ``y`` (per step, at times ``t``) took from
    1e-3 DIVERGENCE_M to the last step within it, ``ln(ratio) / time``.  The rise began
    at the last revolution whose envelope (``env``) did not grow."""
    from .runup_result import Divergence
    peak = np.maximum.accumulate(np.max(np.abs(y), axis=1)) if y.size else np.zeros(1)
    i0 = int(np.searchsorted(peak, 1e-3 * DIVERGENCE_M))
    i0 = min(i0, peak.size - 2) if peak.size > 1 else 0
    rate = 0.0
    if peak.size > 1 and peak[i0] > 0 and t[-1] > t[i0]:
        rate = float(np.log(peak[-1] / peak[i0]) / (t[-1] - t[i0]))
    rev = np.max(env, axis=1) if env.size else np.zeros(0)
    k = rev.size - 1
    while k > 0 and rev[k - 1] < rev[k]:
        k -= 1
    rise = (float(speed[k]), float(time[k])) if rev.size else (float(stopped_rpm), float(stopped_s))
    return Divergence(stopped_at_rpm=float(stopped_rpm), stopped_at_s=float(stopped_s), amplitude_m=DIVERGENCE_M,
                      growth_per_s=rate, model_growth_per_s=model_rate, rise_from_rpm=rise[0], rise_from_s=rise[1],
                      unstable_from_rpm=float(min(unstable_at)) if unstable_at else None)


def spin_acceleration_stiffness(plant, kind: str = "gyroscopic"):
    """K_a of ``M q'' + (C + Omega G) q' + (K + alpha K_a) q = f`` on the free DOFs (sparse),
    one of :data:`SPIN_ACCELERATION` (:func:`rotorsim.fe.spin_acceleration.spin_acceleration_stiffness`)."""
    from ..fe.spin_acceleration import spin_acceleration_stiffness as assembled
    return assembled(plant.structure, kind)


def _held_block(step, hold, x, x_prev, i0, i1, Phi, GB, GE, w, wf, GA, alpha, af, u, C_out, y, cl, tables):
    """One speed block of a sampled loop: the kernel between the hold's events."""
    na = cl.command_rows.shape[0]
    none = -np.ones(na)
    ev = hold.events(i0, i1)
    for a, b in zip(ev[:-1], ev[1:]):
        hold.at(a, cl.C @ x)
        hold.fill(a, b, u[a:b + 1, 2:])
        more = () if tables is None else (*tables[:3], tables[3][a - i0:b - i0 + 1])
        x, x_prev = step(x, x_prev, Phi, GB, GE, w[a:b + 1], wf, GA, np.ascontiguousarray(alpha[a:b + 1]), af,
                         np.ascontiguousarray(u[a:b + 1]), C_out, y[a:b + 1], cl.command_rows,
                         np.zeros((Phi.shape[0], na)), -1.0, none, np.zeros(na), np.zeros((b - a + 1, na)), *more)
    return x, x_prev


def _dense_block(step, hold, x, x_prev, i0, i1, Af, h, I, cl, Ad, E, w, wf, alpha, af, u, C_out, y, limit, slew,
                 v, v_out, tables=None):
    """One speed band by the dense kernel: Phi and Gam of the frozen matrix ``Af``.
    ``tables``: None, or ``(P, Q, D)`` of the implicit coefficient term (runup_tables)."""
    L = I - 0.5 * h * Af
    Phi = np.linalg.solve(L, I + 0.5 * h * Af)
    Gam = np.linalg.solve(L, 0.5 * h * I)
    if tables is not None:
        P, Q, D = tables
        R = np.ascontiguousarray(Gam @ P)
        tables = (R, Q, np.ascontiguousarray(Q @ R), D)
    if hold is not None:
        return _held_block(step, hold, x, x_prev, i0, i1, Phi, Gam @ cl.B, Gam @ Ad, w, wf, Gam @ E,
                           alpha, af, u, C_out, y, cl, tables)
    return step(x, x_prev, Phi, Gam @ cl.B, Gam @ Ad, w[i0:i1 + 1], wf, Gam @ E,
                np.ascontiguousarray(alpha[i0:i1 + 1]), af, u[i0:i1 + 1], C_out,
                y[i0:i1 + 1], cl.command_rows, Gam @ cl.command_inputs, limit, slew, v, v_out[i0:i1 + 1],
                *(tables or ()))


def stroke_rows(plant, T) -> np.ndarray:
    """Each actuator's motion (its stroke) as a row over the reduced coordinates."""
    return np.array([a.motion @ T for a in plant.actuators]).reshape(len(plant.actuators), T.shape[1])


def _speed_profile(t, start_rpm, stop_rpm, duration_s, speed_rpm):
    if speed_rpm is None:
        w = (start_rpm + (stop_rpm - start_rpm) * t / duration_s) * RPM
        alpha = np.full_like(t, (stop_rpm - start_rpm) * RPM / duration_s)
        theta = start_rpm * RPM * t + 0.5 * alpha * t**2
        return w, alpha, theta
    w = np.asarray(np.vectorize(speed_rpm)(t), float) * RPM
    theta = np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1]) * np.diff(t))])
    return w, np.gradient(w, t), theta


def runup(rig, start_rpm: float, stop_rpm: float, duration_s: float, avc: bool | None = None,
          speed_rpm=None, n_modes: int = 20, steps_per_cycle: int = 64, at=(), kernel: str = "numba",
          progress=None, spin_acceleration: str = "gyroscopic", split: bool = True,
          loop: str | None = None) -> RunupResult:
    """Time-integrate the reduced closed loop through a run-up.

    ``speed_rpm`` optionally replaces the linear ramp by any function of time
    (s -> rpm).  The step resolves the fastest running speed with
    ``steps_per_cycle`` steps; ``progress(fraction)`` is called per block.
    Stations: the rig's sensors and x and y at each ``at``; a rig with neither is
    watched at its imbalance positions.  Orbits (major semi-axis per revolution):
    each ``at`` position and each station a sensor pair reads in x and y.
    ``spin_acceleration`` chooses the alpha K_a term (module docstring, docs/runup.md):
    ``gyroscopic`` (K_a = G, default), ``cardan``, ``ross`` (ROSS 2.3's, to compare with
    its run-ups) or ``off``.  A continuous controller of
    many states is advanced split from the plant (:mod:`rotorsim.analysis.runup_split`,
    the same recurrence at O(N) a step); ``split=False`` keeps the dense kernel.
    ``loop`` ``"closed"`` or ``"open"`` (actuators attached, zero command); ``avc`` True/False
    is its older alias; neither: closed when the rig has a controller.

    Returns
    -------
    RunupResult
    """
    if spin_acceleration not in SPIN_ACCELERATION:
        raise InputError([Problem("spin_acceleration", spin_acceleration,
                                  "one of " + ", ".join(SPIN_ACCELERATION), "runup()")])
    plant = as_plant(rig, avc, loop)
    problems = [Problem(key, value, expected, "arguments") for key, value, expected, bad in (
        ("start_rpm", start_rpm, "a finite speed >= 0", not (0.0 <= start_rpm < np.inf)),
        ("stop_rpm", stop_rpm, "a finite speed >= 0", not (0.0 <= stop_rpm < np.inf)),
        ("duration_s", duration_s, "a finite duration > 0", not (0.0 < duration_s < np.inf))) if bad]
    if not np.any(plant.imbalance):
        problems.append(Problem("imbalance", MISSING, "at least one imbalance for a run-up (an `imbalance: "
                                "[{x, amount}]` list in the rig, or --set / overrides={'imbalance': [...]})",
                                plant.source))
    if problems:
        raise InputError(problems)
    top = stop_rpm if speed_rpm is None else max(start_rpm, stop_rpm, float(np.max(np.abs(
        np.vectorize(speed_rpm)(np.linspace(0, duration_s, 2001))))))
    budget.check_runup(plant, start_rpm, top, duration_s, n_modes=n_modes,
                       steps_per_cycle=held_steps_per_cycle(plant, steps_per_cycle, top),
                       n_at=len(at), source=plant.source)
    mid = 0.5 * (start_rpm + stop_rpm)
    red = reduce_rotor(plant, n_modes=n_modes, ref_speed_rpm=mid)
    T = red.T
    Ka = T.T @ (spin_acceleration_stiffness(plant, spin_acceleration) @ T)
    F = plant.imbalance
    patterns = [("imbalance.re", F.real), ("imbalance.im", -F.imag)]
    f_max = max(abs(start_rpm), abs(stop_rpm)) / 60.0
    if speed_rpm is not None:
        probe_t = np.linspace(0, duration_s, 2001)
        f_max = max(f_max, float(np.max(np.abs(np.vectorize(speed_rpm)(probe_t)))) / 60.0)
    h = min(1.0 / (steps_per_cycle * max(f_max, 1e-9)), duration_s / 2000)
    sampled = plant.closed and plant.controller.sampled
    if sampled:      # the step divides the sample period (runup_digital)
        h, per_sample, delay_steps = sampled_step(plant, h)
        n = max(1, int(np.floor(duration_s / h + 1e-9)))
        t = np.arange(n + 1) * h
    else:
        n = int(np.ceil(duration_s / h))
        t = np.linspace(0.0, duration_s, n + 1)
        h = t[1] - t[0]
    w, alpha, theta = _speed_profile(t, start_rpm, stop_rpm, duration_s, speed_rpm)
    z = (w**2 - 1j * alpha) * np.exp(1j * theta)
    u = np.ascontiguousarray(np.c_[z.real, z.imag])
    loop_plant, commands, sensed = plant, [], []
    if sampled:      # the plant runs open; the held commands are inputs
        loop_plant, commands, sensed = plant.with_loop("open"), list(plant.actuator_names), list(plant.sensor_names)
        u = np.ascontiguousarray(np.c_[u, np.zeros((n + 1, len(commands)))])
    if not at and not plant.sensors:
        at = plant.imbalance_positions
    probes = response_probes(plant, at)

    def build(speed_rad):
        M, D, K = red.matrices_at(speed_rad / RPM)
        return first_order(loop_plant, M, D, K, T, inputs=patterns + commands, outputs=sensed)

    cl0 = build(w[0])
    N = cl0.A.shape[0]
    r = red.size
    # dA/dalpha: alpha K_a enters the velocity rows as -M^-1 alpha K_a on the positions
    # (M the identity for an M-orthonormal basis; bearing mass can make it speed-dependent,
    # taken here at the mean speed)
    E = np.zeros((N, N))
    E[r:2 * r, :r] = -np.linalg.solve(red.matrices_at(mid)[0], Ka)
    na = len(plant.actuators)
    C_out = np.zeros((len(probes) + 2 * na, N))
    for j, p in enumerate(probes):
        free = plant.structure.free_index[p.dofs]
        ok = free >= 0
        C_out[j, :red.size] = p.weights[ok] @ T[free[ok]]
    C_out[len(probes):len(probes) + na] = cl0.command_rows
    C_out[len(probes) + na:, :red.size] = stroke_rows(plant, T)
    y = np.zeros((n + 1, C_out.shape[0]))
    limit = plant.command_limit if (plant.closed and plant.command_limit is not None) else -1.0
    delta = 0.005 * max(np.max(np.abs(w)), 1.0)
    bins = np.floor(w / (2 * delta)).astype(np.int64)
    cuts = np.r_[0, np.flatnonzero(np.diff(bins)) + 1, n]
    cuts = np.unique(cuts)
    # speed-tabulated bearing coefficients: implicit at every step's speed (runup_tables);
    # the controller split has no such term, so those rigs take the dense kernel
    coef = CoefficientTerm.make(plant, red, N)
    if coef is None:
        step = trapezoid_block if kernel == "numba" else trapezoid_block_numpy
    else:
        step = trapezoid_tables if kernel == "numba" else trapezoid_tables_numpy
    split_step = split_block if kernel == "numba" else split_block_numpy
    cut = ControllerSplit.make(plant, cl0) if split and not sampled and coef is None else None
    if cut is not None:
        C_split, n_p = cut.columns(C_out), cut.n_p
    slew = slew_per_step(plant, h) if plant.closed else -np.ones(na)
    v = np.zeros(na)                      # applied commands (drive_limits)
    v_out = np.zeros((n + 1, na))
    hold = SampleAndHold(plant, per_sample, delay_steps, n, limit, slew) if sampled else None
    x = np.zeros(N)
    x_prev = np.zeros(N)
    I = np.eye(N)
    unstable_at = []
    stop = None
    check_every = max(1, (len(cuts) - 1) // 25)
    passive = not plant.actuators and passive_rotor(plant, [float(np.min(w)) / RPM, float(np.max(w)) / RPM])
    for b, (i0, i1) in enumerate(zip(cuts[:-1], cuts[1:])):
        wf = 0.5 * (w[i0:i1 + 1].min() + w[i0:i1 + 1].max())
        cl = build(wf)
        dw = max(delta, 1.0)
        Ad = (build(wf + dw).A - build(wf - dw).A) / (2 * dw)
        tables = None
        if coef is not None:    # the coefficients leave the explicit A_d: taken implicitly
            P = coef.P(red, wf / RPM, N)
            S_hi, S_lo, S_f = coef.S([(wf + dw) / RPM, (wf - dw) / RPM, wf / RPM])
            Ad = Ad - P @ ((S_hi - S_lo) / (2 * dw)) @ coef.Q
            tables = (P, coef.Q, np.ascontiguousarray(coef.S(w[i0:i1 + 1] / RPM) - S_f))
        af = float(np.mean(alpha[i0:i1 + 1]))   # exact for a ramp; the rest is carried explicitly
        Af = cl.A + af * E
        if cut is not None and cut.explicit_on_plant(Ad, E, cl.B, cl.command_inputs):
            xs, xs_prev = split_step(cut.to_split(x), cut.to_split(x_prev), n_p, *cut.block(Af, h),
                                     np.ascontiguousarray(Ad[:n_p, :n_p]), w[i0:i1 + 1], wf,
                                     np.ascontiguousarray(E[:n_p, :n_p]), np.ascontiguousarray(alpha[i0:i1 + 1]),
                                     af, np.ascontiguousarray(cl.B[:n_p]), u[i0:i1 + 1], C_split, y[i0:i1 + 1],
                                     cut.columns(cl.command_rows), np.ascontiguousarray(cl.command_inputs[:n_p]),
                                     limit, slew, v, v_out[i0:i1 + 1], h)
            x, x_prev = cut.from_split(xs), cut.from_split(xs_prev)
        else:
            x, x_prev = _dense_block(step, hold, x, x_prev, i0, i1, Af, h, I, cl, Ad, E, w, wf, alpha, af, u, C_out,
                                     y, limit, slew, v, v_out, tables)
        bad = _first_divergent(y[i0:i1 + 1], len(probes))
        if bad is not None:     # an unstable system: stop before the numbers overflow
            stop = i0 + bad
            lam, grows = judge(cl.A, red.data_error(wf / RPM, N))
            model_rate = float(np.max(lam.real))
            if np.any(grows):
                unstable_at.append(wf / RPM)
            break
        # stability at constant speed (alpha = 0), by the rule the stability analysis uses
        # (analysis/growth.py, with the reduced basis' round-off); a rotor check shows passive
        # cannot go unstable
        if b % check_every == 0 and not passive and (
                held_loop_growth(plant, red, wf / RPM) > 0 if hold is not None
                else np.any(judge(cl.A, red.data_error(wf / RPM, N))[1])):
            unstable_at.append(wf / RPM)
        if progress is not None:
            progress(i1 / n)
    diverged = stop is not None
    if diverged:
        stopped_rpm, stopped_s = float(w[stop] / RPM), float(t[stop])
        y_stop, t_stop = y[:stop, :len(probes)], t[:stop]
        n = int(stop) - 1   # the last step within the bound
        y, w, t, theta = y[:n + 1], w[:n + 1], t[:n + 1], theta[:n + 1]
    if unstable_at:   # the ranges rotorsim.stability names (full model, onsets bisected)
        ranges = unstable_ranges(plant, float(np.min(w)) / RPM, float(np.max(w)) / RPM) or \
            [(min(unstable_at), max(unstable_at))]
        warnings.warn(f"{unstable_subject(plant)} is unstable at {describe_ranges(ranges)} rpm of this run-up",
                      RuntimeWarning)
    demand = y[:, len(probes):len(probes) + na]
    if hold is not None:
        v_out, demand = hold.v_out, hold.demand
    v_out, demand = v_out[:n + 1], demand[:n + 1]     # a stopped run-up keeps the steps it made
    rev = np.floor(theta / (2 * np.pi)).astype(np.int64)
    starts = np.r_[0, np.flatnonzero(np.diff(rev)) + 1]
    if starts.size > 1:
        # the last group never completes its turn (at most it is the single end point
        # on a revolution boundary): its maxima would cover part of a turn
        n_keep = starts[-1]
        y, w, t, starts, v_out = y[:n_keep], w[:n_keep], t[:n_keep], starts[:-1], v_out[:n_keep]
        demand = demand[:n_keep]
    else:
        n_keep = n + 1
    env = np.maximum.reduceat(np.abs(y), starts, axis=0)      # (n_revolutions, n_outputs)
    counts = np.diff(np.r_[starts, n_keep])
    speed = np.add.reduceat(w, starts) / counts / RPM
    mid_t = np.add.reduceat(t, starts) / counts
    p = len(probes)
    env = np.hstack([env[:, :p], np.maximum.reduceat(np.abs(v_out), starts, axis=0)]) if na else env[:, :p]
    limits, peaks = limit_report(plant, limit, demand, v_out, y[:, p + na:], h, starts, speed)
    orbits = orbit_pairs(probes, plant.sensor_stations)
    radius = np.sqrt(y[:, [o.x_index for o in orbits]] ** 2 + y[:, [o.y_index for o in orbits]] ** 2)
    major = np.maximum.reduceat(radius, starts, axis=0) if orbits else np.zeros((starts.size, 0))
    divergence = (_divergence(env[:, :p], speed, mid_t, y_stop, t_stop, stopped_rpm, stopped_s, unstable_at, model_rate)
                  if diverged else None)
    if diverged:
        warnings.warn(divergence.summary().replace("DIVERGED: stopped", "run-up stopped"), RuntimeWarning)
    return RunupResult(speed_rpm=speed, names=[q.name for q in probes], directions=[q.direction for q in probes],
                       envelope_m=env[:, :p], command_envelope_v=env[:, p:],
                       actuator_names=list(plant.actuator_names), time_step_s=float(h), n_steps=n,
                       avc=plant.closed, reduced_size=red.size, rig_name=plant.name, time_s=mid_t,
                       orbits=orbits, major_semi_axis_m=major, spin_acceleration=spin_acceleration,
                       divergence=divergence, limits=limits, drive_peaks=peaks)
