"""Stability margins and sensitivity of the control loops over speed.

Loop ``i`` is broken at actuator ``i``'s command with every other loop closed.  With the
plant's signals (``u = r - K y``, the command input ``r`` adding to the controller's
command) and ``Lu = K P`` the loop transfer with every command cut
(:func:`rotorsim.plant.frequency.command_loop_gain`), injecting ``r_i`` with loop ``i``
cut and the others closed returns ``u_i = -L_i r_i`` at the cut, where

    L_i = Lu_ii - Lu_io (I + Lu_oo)^-1 Lu_oi     (o: every other driven actuator),

the Schur complement; closing loop ``i`` too gives ``u_i = r_i / (1 + L_i)``, the
``i``-th diagonal entry of the input sensitivity ``S = (I + Lu)^-1``.  Per loop and speed:

- gain margin (dB), ``-20 log10 |L_i|`` at a phase crossover (``L_i`` real and
  negative); of several, the one nearest 0 dB (negative: lowering the gain destabilizes);
- phase margin (deg), ``180 + arg L_i`` in (-180, 180] at a gain crossover
  (``|L_i| = 1``); of several, the smallest;
- delay margin (s), the smallest delay that turns a gain crossover onto -1:
  ``((arg L_i + 180) mod 360) / w`` in radians over rad/s, minimum over the crossovers
  (equal to phase margin / crossover frequency when there is one crossover);
- the peak of ``|S_i| = |1 / (1 + L_i)|`` over frequency and its ISO 14839-3 zone
  (A below 3, B below 4, C below 5, D above); and for the whole controller the peak of
  the largest singular value of ``S``.

Gain margins: ``upper`` the smallest increase (dB > 0) and ``lower`` the smallest decrease
(dB < 0) of the loop gain that puts ``L_i`` on -1, one for each side of the crossovers;
an open-loop-unstable loop (negative stiffness: a magnetic bearing) crosses the negative
real axis at 0 Hz, where ``L_i(0) < -1``, and has a lower margin there.  Margins without a
crossing are ``None`` (infinite).  With them the Nyquist count: ``P``, the growing poles of
``L_i`` (loop ``i`` cut, the others closed), ``N``, its counterclockwise encirclements of
-1, and the closed loop's growing poles ``Z = P - N`` (0: stable), from the generalized
Nyquist criterion (:mod:`rotorsim.analysis.margins_poles`).  Margins describe a loop whose
closed loop is stable; ``Z`` says whether it is (and ``rotorsim stability`` says so by
eigenvalues).

Frequencies: the log grid (default 1 Hz .. 10 kHz, 401 points), seeded with every
lightly damped pole of the open-loop plant, the controller and each broken loop, and bisected until no pair
of crossings can hide in an interval (:mod:`rotorsim.analysis.crossovers`); each crossing
refined by a root search on the plant's exact frequency response, each peak (the three
largest local maxima of each curve on the log grid and, for ``|S_i|``, on the refined grid)
by a golden-section search (:mod:`rotorsim.analysis.loop_search`).
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from .. import budget
from ..errors import InputError, Problem
from ..plant import as_plant
from ..plant.frequency import command_loop_gain
from .crossovers import crossovers, grid_maxima, refine_grid, seed_frequencies, take_phase_crossover, windings
from .loop_search import loop_peaks
from .margins_poles import controller_poles, cut_loop_poles, plant_open_poles
from .margins_result import LoopMargins, MarginsResult, zone  # noqa: F401  (the public names live here too)
from .response import check_frequencies

DEFAULT_GRID = (1.0, 1.0e4, 401)     # 100 per decade: 2.3 % apart
PEAK_CANDIDATES = 3                  # local maxima of each curve refined


class _Delayed:
    """A controller with a pure delay ``e^{-s T}`` in every channel (``delay_s`` of
    :func:`margins`); the frequency solve reads only ``inputs``, ``outputs`` and ``response``."""

    def __init__(self, ctrl, delay_s):
        self.ctrl, self.delay_s = ctrl, float(delay_s)
        self.inputs, self.outputs = ctrl.inputs, ctrl.outputs

    def __getattr__(self, name):
        return getattr(self.ctrl, name)

    def response(self, s):
        s = np.atleast_1d(np.asarray(s, complex))
        return self.ctrl.response(s) * np.exp(-s * self.delay_s)[:, None, None]


def _loop_gains(Lu, driven):
    """L_i (n_pts, n_driven) by the Schur complement, S = (I + Lu)^-1 on the driven commands and
    ``det(I + Lu_oo)`` of the other loops (n_pts, n_driven; 1 for a single loop)."""
    Ld = Lu[:, driven][:, :, driven]
    n = len(driven)
    out = np.zeros(Ld.shape[:2], complex)
    dets = np.ones(Ld.shape[:2], complex)
    for i in range(n):
        o = [j for j in range(n) if j != i]
        out[:, i] = Ld[:, i, i]
        if o:
            io, oi = Ld[:, i, o][:, None, :], Ld[:, o, i][:, :, None]
            oo = np.eye(n - 1)[None] + Ld[:, o][:, :, o]
            out[:, i] -= (io @ np.linalg.solve(oo, oi))[:, 0, 0]
            dets[:, i] = np.linalg.det(oo)
    S = np.linalg.inv(np.eye(n)[None] + Ld)
    return out, S, dets


def margins_estimate(plant, n_speeds: int, n_freq: int) -> budget.Estimate:
    """The work of :func:`margins`: the grid, its seeds and bisections (counted as 400 more
    frequencies per speed) and one eigen solution of the open-loop plant per speed."""
    parts = [budget.sweep_estimate(plant, n_speeds * (n_freq + 400)), budget.stability_estimate(plant, n_speeds)]
    return budget.Estimate(max(e.memory_bytes for e in parts), sum(e.seconds for e in parts),
                           " + ".join(e.work for e in parts))


def _check_args(plant, speeds_rpm, freq_hz, delay_s):
    if plant.controller is None:
        raise InputError([Problem("controller", None, "a rig with a controller (margins are of its loops)",
                                  plant.source)])
    if delay_s and not (np.isfinite(delay_s) and delay_s > 0):
        raise InputError([Problem("delay_s", delay_s, "a finite delay >= 0 s", "arguments")])
    speeds = np.atleast_1d(np.asarray(speeds_rpm, float))
    if speeds.ndim != 1 or speeds.size == 0 or not np.all(np.isfinite(speeds)):
        raise InputError([Problem("speeds_rpm", speeds_rpm, "one or more finite speeds", "arguments")])
    f = np.geomspace(*DEFAULT_GRID) if freq_hz is None else check_frequencies(freq_hz)
    if f.size < 3 or np.any(f <= 0) or np.any(np.diff(f) <= 0):
        raise InputError([Problem("freq_hz", f.tolist()[:3], "at least 3 increasing frequencies > 0 Hz",
                                  "arguments")])
    return speeds, f


def margins(rig, speeds_rpm, freq_hz=None, detail_speed_rpm: float | None = None, delay_s: float = 0.0,
            kernel: str = "numba") -> MarginsResult:
    """Gain, phase and delay margins, Nyquist counts and sensitivity peaks of every loop at each speed.

    ``freq_hz``: the log grid the search starts from (default 1 Hz .. 10 kHz, 401
    points), seeded and bisected so that no crossover is missed
    (:mod:`rotorsim.analysis.crossovers`); every crossing and peak is then refined by
    local solves.  ``detail_speed_rpm``: the speed whose Nyquist and sensitivity curves
    the result keeps (default: the speed of the largest MIMO peak).  ``delay_s``: a pure
    delay added in every controller channel (a design study, and the analytic test's
    delay).  The loop is always the closed one.

    Examples
    --------
    >>> import numpy as np, rotorsim
    >>> rig = rotorsim.load_rig("rigs/nasa_lewis_avc.yaml")                      # doctest: +SKIP
    >>> res = rotorsim.margins(rig, np.linspace(0, 12000, 61))                   # doctest: +SKIP
    >>> res.loops[0].phase_margin_deg, res.zone_mimo                             # doctest: +SKIP
    """
    plant = as_plant(rig)
    speeds, f = _check_args(plant, speeds_rpm, freq_hz, delay_s)
    plant = plant.with_loop("closed")
    if delay_s:
        plant = replace(plant, controller=_Delayed(plant.controller, delay_s))
    budget.require(margins_estimate(plant, speeds.size, f.size), "speeds_rpm", speeds.size, plant.source)
    ctrl_rows = {plant.index_of("actuator", a) for a in plant.controller.outputs}
    driven = [i for i in range(len(plant.actuators)) if i in ctrl_rows]
    undriven = [a.name for i, a in enumerate(plant.actuators) if i not in ctrl_rows]
    ns, nf, nl = speeds.size, f.size, len(driven)

    def evaluate(spin, x):
        """(L, S, det(I + L_others)) at points (spin rpm, log f; -inf: 0 Hz); a point asked
        for twice (loops of equal brackets, as symmetric loops have) is solved once."""
        pts, back = np.unique(np.c_[spin, x], axis=0, return_inverse=True)
        with np.errstate(all="ignore"):
            Lu = command_loop_gain(plant, pts[:, 0], 2 * np.pi * np.exp(pts[:, 1]), kernel)
            L_, S_, D_ = _loop_gains(Lu, driven)
        back = back.reshape(-1)
        return L_[back], S_[back], D_[back]

    x = np.log(f)
    L, S, D = evaluate(np.repeat(speeds, nf), np.tile(x, ns))
    L, D = L.reshape(ns, nf, nl), D.reshape(ns, nf, nl)
    sigma = np.linalg.svd(S, compute_uv=False)[:, 0].reshape(ns, nf)
    if not (np.all(np.isfinite(L)) and np.all(np.isfinite(sigma))):
        raise InputError([Problem("speeds_rpm", speeds.tolist()[:3], "speeds and frequencies where the plant's "
                                  "dynamic stiffness is not singular", plant.source)])
    sens = np.abs(1.0 / (1.0 + L))
    spin_of, loop_of = np.repeat(speeds, nl), np.tile(np.arange(nl), ns)
    n_curves = ns * nl

    def LD_at(c, xs):
        L_, _, D_ = evaluate(spin_of[c], xs)
        return L_[np.arange(c.size), loop_of[c]], D_[np.arange(c.size), loop_of[c]]

    # seeds: every lightly damped pole of the open-loop plant and the controller, per speed
    ctrl_p, ctrl_grow = controller_poles(plant.controller.ctrl if delay_s else plant.controller, f[-1])
    curve0, x0, p_open = [], [], np.zeros(ns, int)
    for j, spin in enumerate(speeds):
        lam, p_open[j] = plant_open_poles(plant, spin)
        p_open[j] += ctrl_grow
        xs = np.log(seed_frequencies(np.r_[lam, ctrl_p], f[0], f[-1]))
        own = {}                 # with several loops, each broken loop's own poles too (once per twin)
        for l_ in range(nl):
            twin = next((m for m in own if np.allclose(L[j, :, l_], L[j, :, m], rtol=1e-9, atol=0)), None)
            if nl > 1 and twin is None:
                cut = cut_loop_poles(plant, spin, plant.actuators[driven[l_]].name)
                # a mode the other loops leave where it was is seeded already
                near = np.min(np.abs(cut[:, None] - lam[None, :]), axis=1, initial=np.inf) < 0.25 * np.abs(cut.real)
                own[l_] = seed_frequencies(cut[~near], f[0], f[-1])
            xl = np.setdiff1d(np.union1d(xs, np.log(own[l_ if twin is None else twin])) if nl > 1 else xs, x)
            curve0.append(np.full(xl.size, j * nl + l_))
            x0.append(xl)
    # the log grid's points are solved already; the seeds join them
    base = (np.repeat(np.arange(n_curves), nf), np.tile(x, n_curves), np.moveaxis(L, 2, 1).reshape(-1),
            np.moveaxis(D, 2, 1).reshape(-1))
    grid = refine_grid(LD_at, np.concatenate(curve0), np.concatenate(x0), known=base)
    res = crossovers(grid, n_curves, lambda c, xs: LD_at(c, xs)[0])
    # DC: a loop real and below -1 at 0 Hz (negative stiffness) crosses there
    try:
        L0, D0 = LD_at(np.arange(n_curves), np.full(n_curves, -np.inf))
    except np.linalg.LinAlgError:     # singular at 0 Hz (a rigid-body mode): no DC crossing, no count
        L0 = D0 = np.full(n_curves, np.nan + 0j)
    dc = np.isfinite(L0) & (np.abs(L0.imag) <= 1e-9 * np.abs(L0)) & (L0.real < 0)
    for c in np.flatnonzero(dc):
        take_phase_crossover(res, c, -20 * np.log10(abs(L0[c].real)), 0.0)
    n_i, ok_i = windings(grid, n_curves, 1 + L0, 1 + grid.L)
    n_o, ok_o = windings(grid, n_curves, D0, grid.D)
    p_i = np.repeat(p_open, nl) - n_o                  # growing poles of the others' closed loop
    z = (p_i - n_i).reshape(ns, nl)
    counted = np.all((ok_i & ok_o).reshape(ns, nl), axis=1) & np.all(z == z[:, :1], axis=1)
    # peaks of |S_i| and of the largest singular value: refined around each grid maximum
    # |S_i| also from the refined grid's maxima (it resolves every turn of 1 + L_i), and sigma_max
    # there too (sigma_max >= |S_ii|: the MIMO peak is never below a loop's)
    km = grid_maxima(grid, np.abs(1 / (1 + grid.L)), 1)       # resolved there: the largest is the peak's
    extra = (grid.curve[km], grid.x[km - 1], grid.x[km + 1], np.abs(1 / (1 + grid.L[km])), np.exp(grid.x[km]))
    peak, peak_hz = loop_peaks(np.moveaxis(sens, 2, 1).reshape(n_curves, nf), sigma, x, f, speeds, spin_of,
                               loop_of, evaluate, extra, PEAK_CANDIDATES)
    loops = []
    shape = (ns, nl)
    for l_, i in enumerate(driven):
        col = {k: v.reshape(shape)[:, l_] for k, v in res.items()}
        loops.append(LoopMargins(plant.actuators[i].name, col["gm"], col["pm"], col["dm"], col["wgc"], col["wpc"],
                                 peak[:n_curves].reshape(shape)[:, l_], peak_hz[:n_curves].reshape(shape)[:, l_],
                                 col["gm_up"], col["gm_lo"], col["wpc_up"], col["wpc_lo"],
                                 p_i.reshape(shape)[:, l_], n_i.reshape(shape)[:, l_]))
    mimo, mimo_hz = peak[n_curves:], peak_hz[n_curves:]
    if detail_speed_rpm is None:
        kd = int(np.argmax(mimo))
        detail, Ld, sd = float(speeds[kd]), L[kd], sigma[kd]
    else:
        detail = float(detail_speed_rpm)
        Ld, Sd, _ = evaluate(np.full(nf, detail), x)
        sd = np.linalg.svd(Sd, compute_uv=False)[:, 0]
        kd = int(np.flatnonzero(speeds == detail)[0]) if np.any(speeds == detail) else None
    curves = None if kd is None else [(np.exp(grid.x[grid.curve == kd * nl + l_]), grid.L[grid.curve == kd * nl + l_])
                                      for l_ in range(nl)]
    if not np.all(np.isfinite(peak)):
        raise InputError([Problem("speeds_rpm", speeds.tolist()[:3], "speeds and frequencies where the plant's "
                                  "dynamic stiffness is not singular", plant.source)])
    return MarginsResult(speeds, loops, mimo, mimo_hz, f, detail, Ld, sd, undriven, float(delay_s), plant.name,
                         z[:, 0], counted, curves)
