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
lightly damped pole of the open-loop plant and the controller and bisected until no pair
of crossings can hide in an interval (:mod:`rotorsim.analysis.crossovers`); each crossing
refined by a root search on the plant's exact frequency response, each peak (the three
largest local maxima of each curve on the log grid and, for ``|S_i|``, on the refined grid)
by a golden-section search (:mod:`rotorsim.analysis.loop_search`).
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from .. import budget
from ..errors import InputError, Problem
from ..plant import as_plant
from ..plant.frequency import command_loop_gain
from ..results_repr import short_repr
from .crossovers import crossovers, grid_maxima, refine_grid, seed_frequencies, take_phase_crossover, windings
from .loop_search import loop_peaks
from .margins_poles import controller_poles, plant_open_poles
from .response import check_frequencies

ZONE_LIMITS = ((3.0, "A"), (4.0, "B"), (5.0, "C"))     # ISO 14839-3 peak sensitivity; D above
DEFAULT_GRID = (1.0, 1.0e4, 401)     # 100 per decade: 2.3 % apart
PEAK_CANDIDATES = 3                  # local maxima of each curve refined


def zone(peak: float) -> str:
    """ISO 14839-3 zone of a peak sensitivity (A < 3, B < 4, C < 5, else D)."""
    return next((z for limit, z in ZONE_LIMITS if peak < limit), "D")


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


@dataclass
class LoopMargins:
    """One loop's margins over speed (arrays in speed order; NaN-free: no crossing is inf)."""

    __repr__ = short_repr
    actuator: str
    gain_margin_db: np.ndarray
    phase_margin_deg: np.ndarray
    delay_margin_s: np.ndarray
    gain_crossover_hz: np.ndarray       # of the phase margin
    phase_crossover_hz: np.ndarray      # of the gain margin
    sensitivity_peak: np.ndarray
    sensitivity_peak_hz: np.ndarray
    upper_gain_margin_db: np.ndarray = None     # the smallest increase that destabilizes (> 0 dB)
    lower_gain_margin_db: np.ndarray = None     # the smallest decrease (< 0 dB)
    upper_phase_crossover_hz: np.ndarray = None
    lower_phase_crossover_hz: np.ndarray = None
    open_loop_unstable_poles: np.ndarray = None     # P of L_i (int; -1: not counted)
    encirclements: np.ndarray = None                # N: counterclockwise of -1 by L_i (int)

    @property
    def zone(self) -> list:
        return [zone(p) for p in self.sensitivity_peak]


def _finite(a) -> list:
    """JSON: an infinite margin (no crossing) is null."""
    return [float(v) if np.isfinite(v) else None for v in np.asarray(a, float)]


def _counts(a, known) -> list:
    """JSON: a Nyquist count, null where it was not counted."""
    return [int(v) if k else None for v, k in zip(a, known)]


@dataclass
class MarginsResult:
    __repr__ = short_repr
    speed_rpm: np.ndarray
    loops: list                         # LoopMargins per driven actuator
    sensitivity_peak_mimo: np.ndarray
    sensitivity_peak_mimo_hz: np.ndarray
    freq_hz: np.ndarray                 # the grid
    detail_speed_rpm: float             # where the frequency curves below are kept
    detail_loop_gain: np.ndarray        # (n_freq, n_loops) L_i on the grid
    detail_sigma_max: np.ndarray        # (n_freq,) largest singular value of S
    undriven: list = field(default_factory=list)
    delay_s: float = 0.0
    rig_name: str = ""
    closed_loop_unstable_poles: np.ndarray = None     # Z = P - N per speed (int)
    nyquist_counted: np.ndarray = None                # per speed: the counts are resolved
    detail_curves: list = None          # per loop (freq_hz, L) on the refined grid at the detail speed

    @property
    def zone_mimo(self) -> list:
        return [zone(p) for p in self.sensitivity_peak_mimo]

    def to_dict(self) -> dict:
        return {"speed_rpm": self.speed_rpm.tolist(),
                "loops": [{"actuator": lp.actuator, "gain_margin_db": _finite(lp.gain_margin_db),
                           "phase_margin_deg": _finite(lp.phase_margin_deg),
                           "delay_margin_s": _finite(lp.delay_margin_s),
                           "sensitivity_peak": lp.sensitivity_peak.tolist(), "zone": lp.zone,
                           "gain_crossover_hz": _finite(lp.gain_crossover_hz),
                           "phase_crossover_hz": _finite(lp.phase_crossover_hz),
                           "sensitivity_peak_hz": lp.sensitivity_peak_hz.tolist(),
                           "upper_gain_margin_db": _finite(lp.upper_gain_margin_db),
                           "lower_gain_margin_db": _finite(lp.lower_gain_margin_db),
                           "upper_phase_crossover_hz": _finite(lp.upper_phase_crossover_hz),
                           "lower_phase_crossover_hz": _finite(lp.lower_phase_crossover_hz),
                           "open_loop_unstable_poles": _counts(lp.open_loop_unstable_poles, self.nyquist_counted),
                           "encirclements": _counts(lp.encirclements, self.nyquist_counted)}
                          for lp in self.loops],
                "closed_loop_unstable_poles": _counts(self.closed_loop_unstable_poles, self.nyquist_counted),
                "sensitivity_peak_mimo": self.sensitivity_peak_mimo.tolist(), "zone_mimo": self.zone_mimo,
                "sensitivity_peak_mimo_hz": self.sensitivity_peak_mimo_hz.tolist(),
                "frequency_grid_hz": {"from": float(self.freq_hz[0]), "to": float(self.freq_hz[-1]),
                                      "points": int(self.freq_hz.size), "spacing": "log"},
                "undriven_actuators": list(self.undriven), "delay_s": self.delay_s}

    def csv_table(self):
        cols = ["speed_rpm"]
        data = [self.speed_rpm]
        for lp in self.loops:
            for q in ("gain_margin_db", "phase_margin_deg", "delay_margin_s", "gain_crossover_hz",
                      "phase_crossover_hz", "sensitivity_peak", "sensitivity_peak_hz", "upper_gain_margin_db",
                      "lower_gain_margin_db", "upper_phase_crossover_hz", "lower_phase_crossover_hz"):
                cols.append(f"{lp.actuator}_{q}")
                data.append(getattr(lp, q))
        cols += ["mimo_sensitivity_peak", "mimo_sensitivity_peak_hz"]
        data += [self.sensitivity_peak_mimo, self.sensitivity_peak_mimo_hz]
        cols += [f"{lp.actuator}_{q}" for lp in self.loops for q in ("open_loop_unstable_poles", "encirclements")]
        data += [np.where(self.nyquist_counted, getattr(lp, q), np.inf) for lp in self.loops
                 for q in ("open_loop_unstable_poles", "encirclements")]
        cols.append("closed_loop_unstable_poles")
        data.append(np.where(self.nyquist_counted, self.closed_loop_unstable_poles, np.inf))
        counts = [c.endswith(("_unstable_poles", "_encirclements")) for c in cols]
        rows = [["" if not np.isfinite(v) else int(v) if n else float(v) for v, n in zip(r, counts)]
                for r in zip(*data)]
        zones = [[lp.zone for lp in self.loops] + [self.zone_mimo]]
        cols += [f"{lp.actuator}_zone" for lp in self.loops] + ["mimo_zone"]
        for k, r in enumerate(rows):
            r.extend(z[k] for z in zones[0])
        return cols, rows

    def summary(self) -> str:
        s = self.speed_rpm
        at = f"at {s[0]:g} rpm" if s.size == 1 else f"{s[0]:g}..{s[-1]:g} rpm ({s.size} speeds)"
        lines = [f"{self.rig_name}: loop margins and sensitivity, {at}, "
                 f"loops broken at each actuator's command with the others closed"
                 + (f", {self.delay_s:g} s added delay" if self.delay_s else "")]
        for lp in self.loops:
            def worst(a, low=True):
                fin = np.isfinite(a)
                if not np.any(fin):
                    return None, None
                k = int(np.flatnonzero(fin)[np.argmin(np.abs(a[fin]) if low else -a[fin])])
                return a[k], s[k]
            up, us = worst(lp.upper_gain_margin_db)
            lo, ls = worst(lp.lower_gain_margin_db)
            pm, ps = worst(lp.phase_margin_deg)
            dm, ds = worst(lp.delay_margin_s)
            k = int(np.argmax(lp.sensitivity_peak))
            gain = ("gain margin none (no phase crossover)" if up is None and lo is None else
                    "gain margin " + ", ".join(t for t in (
                        None if up is None else f"+{up:.2f} dB at {us:g} rpm",
                        None if lo is None else f"{lo:.2f} dB (x{10 ** (lo / 20):.3g}, lowering the gain) at "
                                                f"{ls:g} rpm") if t))
            text = [f"  {lp.actuator}: {gain}",
                    "phase margin " + ("none (no gain crossover)" if pm is None else f"{pm:.1f} deg at {ps:g} rpm"),
                    "delay margin " + ("none" if dm is None else f"{dm:.3g} s at {ds:g} rpm"),
                    f"peak |S| {lp.sensitivity_peak[k]:.3f} (zone {lp.zone[k]}) at "
                    f"{lp.sensitivity_peak_hz[k]:.1f} Hz, {s[k]:g} rpm"]
            lines.append("; ".join(text))
        k = int(np.argmax(self.sensitivity_peak_mimo))
        lines.append(f"  MIMO: peak largest singular value of S {self.sensitivity_peak_mimo[k]:.3f} (zone "
                     f"{self.zone_mimo[k]}) at {self.sensitivity_peak_mimo_hz[k]:.1f} Hz, {s[k]:g} rpm "
                     "(ISO 14839-3: A < 3, B < 4, C < 5, D above)")
        if self.undriven:
            lines.append(f"  not driven by the controller (no loop): {', '.join(self.undriven)}")
        lines.append(self._nyquist_line())
        return "\n".join(lines)

    def _nyquist_line(self) -> str:
        """The Nyquist count in words: where the closed loop is stable, where not, where not counted."""
        z, ok, s = self.closed_loop_unstable_poles, self.nyquist_counted, self.speed_rpm
        p = [int(np.max(lp.open_loop_unstable_poles[ok])) if np.any(ok) else 0 for lp in self.loops]
        head = (f"  Nyquist (P growing poles of each broken loop, up to {max(p)}; closed loop Z = P - N): "
                if np.any(ok) else "  Nyquist: ")
        if not np.any(ok):
            return head + "not counted (L infinite at 0 Hz: a pole there; |L| not below 0.5 at the band's top; or a turn unresolved)"
        bad = ok & (z != 0)
        text = head + ("closed loop stable at every counted speed" if not np.any(bad) else
                       f"CLOSED LOOP UNSTABLE at {np.sum(bad)} speed(s) from {s[bad][0]:g} rpm (Z = "
                       f"{int(z[bad][0])}): the margins do not apply there")
        if not np.all(ok):
            text += f"; not counted at {np.sum(~ok)} speed(s)"
        return text

    def plot(self):
        from ..plots.margins import plot_margins
        return plot_margins(self)


def _loop_gains(Lu, driven):
    """L_i (n_pts, n_driven) by the Schur complement and S = (I + Lu)^-1 on the driven commands."""
    Ld = Lu[:, driven][:, :, driven]
    n = len(driven)
    out = np.zeros(Ld.shape[:2], complex)
    for i in range(n):
        o = [j for j in range(n) if j != i]
        out[:, i] = Ld[:, i, i]
        if o:
            io, oi = Ld[:, i, o][:, None, :], Ld[:, o, i][:, :, None]
            oo = np.eye(n - 1)[None] + Ld[:, o][:, :, o]
            out[:, i] -= (io @ np.linalg.solve(oo, oi))[:, 0, 0]
    S = np.linalg.inv(np.eye(n)[None] + Ld)
    return out, S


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
    L, S, _ = evaluate(np.repeat(speeds, nf), np.tile(x, ns))
    L = L.reshape(ns, nf, nl)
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
        xs = np.union1d(x, np.log(seed_frequencies(np.r_[lam, ctrl_p], f[0], f[-1])))
        for l_ in range(nl):
            curve0.append(np.full(xs.size, j * nl + l_))
            x0.append(xs)
    grid = refine_grid(LD_at, np.concatenate(curve0), np.concatenate(x0))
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
    km = grid_maxima(grid, np.abs(1 / (1 + grid.L)), PEAK_CANDIDATES)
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
