"""API 617 level I stability: anticipated cross-coupling qA, the cross-coupling Q0 at which
the machine becomes unstable, and the verdict, for one loop state.

Per stage (impeller) ``i`` at station ``x_i`` (all SI; C = 9.55 turns W / rpm into N m)

    qA_i = P_i Bc C (rho_d / rho_s)_i / (Dc_i Hc_i N),   Bc = 3,  C = 9.55,

``P`` the stage's power (W), ``Dc`` its diameter and ``Hc`` its (smallest) flow-path width
(m), ``N`` the maximum continuous speed (rpm): qA in N/m.  The applied cross-coupling
``Q`` is shared among the stations as their qA_i, each a stiffness ``K_xy = Q_i``,
``K_yx = -Q_i`` between the shaft at ``x_i`` and ground (force ``F_x = -Q_i y``,
``F_y = Q_i x``: tangential, along forward whirl), exactly what a bearing with those
coefficients at ``x_i`` adds.

One computation with ``rotorsim stability``: the cross-coupling is added to the rotor's
stiffness (:func:`rotorsim.analysis.stability.rotor_matrices`) and the poles of the
plant, loop as given (closed: the controller acting; open: actuators attached, zero
command) are judged by the stability rule (:func:`~rotorsim.analysis.stability.plant_growing`),
so Q0 is the smallest Q at which ``stability`` of the rig with those bearings finds a
growing pole at the maximum continuous speed.  The log-decrement curve follows the
poles the cross-coupling feeds: over one cycle of a mode whose stage orbits are
``x = Re(X e^{iwt})``, ``y = Re(Y e^{iwt})`` the cross-coupling does the work
``2 pi Q_i Im(X conj(Y))``, positive for a forward-whirling orbit at the stages; the
curve is the least log decrement among the poles with positive work, up to
``max_frequency_hz`` (an anisotropic rotor's modes are elliptic and whirl forward at
some nodes and backward at others: they are fed all the same, and are not left out).
For a Jeffcott rotor with damping ``c`` the forward mode loses its damping at Q0 = c w.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..results_repr import short_repr

BC, C_SI = 3.0, 9.55
RATIO_LIMIT, LOG_DEC_LIMIT = 2.0, 0.1
TOP_RATIO = 10.0       # the sweep runs to 10 qA


def anticipated_qa(stages, max_rpm: float) -> np.ndarray:
    """qA_i (N/m) of each stage: dicts with ``power_w, diameter_m, width_m, density_ratio``."""
    return np.array([s["power_w"] * BC * C_SI * s["density_ratio"] / (s["diameter_m"] * s["width_m"] * max_rpm)
                     for s in stages], float)


def loop_label(plant) -> str:
    """The loop state a result is for, as the report prints it."""
    if plant.controller is None:
        return "no controller" if not plant.actuators else "actuators attached, no controller (zero command)"
    return "loop closed (AVC on)" if plant.closed else "controller failed (zero command)"


def stage_rows(plant, stages) -> list:
    """(x row, y row) free-DOF vectors of the shaft displacement at each stage."""
    from ..plant.ports import Signal
    return [tuple(plant.station_vector(Signal("station", "", x=float(s["x"]), direction=d), f"level1.stages[{i}].x")
                  for d in ("x", "y")) for i, s in enumerate(stages)]


def cross_coupling(rows, shares, n: int) -> np.ndarray:
    """Free-DOF stiffness of a unit total cross-coupling Q = 1 shared as ``shares``:
    K_xy = Q_i, K_yx = -Q_i at each stage (the force on the shaft is -K q)."""
    K = np.zeros((n, n))
    for (vx, vy), w in zip(rows, shares):
        K += w * (np.outer(vx, vy) - np.outer(vy, vx))
    return K


@dataclass
class Level1Result:
    __repr__ = short_repr
    speed_rpm: float
    qa_n_per_m: float
    q_n_per_m: np.ndarray           # the applied cross-couplings swept
    log_dec: np.ndarray             # least log dec of the poles Q feeds, at each
    q0_n_per_m: float | None        # None: stable over the sweep (> 10 qA)
    log_dec_at_qa: float
    verdict: str
    rig_name: str = ""
    loop: str = ""                  # loop_label of the plant analysed
    q0_pole: dict = field(default_factory=dict)      # the pole that grows first at Q0
    at_qa_pole: dict = field(default_factory=dict)   # the least damped fed pole at qA
    max_frequency_hz: float = 0.0

    @property
    def ratio(self) -> float | None:
        return None if self.q0_n_per_m is None else self.q0_n_per_m / self.qa_n_per_m

    @property
    def passed(self) -> bool:
        return not self.verdict.startswith("level II")

    def to_dict(self) -> dict:
        return {"qa_n_per_m": self.qa_n_per_m, "q0_n_per_m": self.q0_n_per_m,
                "log_dec_at_qa": self.log_dec_at_qa, "verdict": self.verdict, "speed_rpm": self.speed_rpm,
                "loop": self.loop, "q0_pole": dict(self.q0_pole), "at_qa_pole": dict(self.at_qa_pole),
                "max_frequency_hz": self.max_frequency_hz,
                "q_n_per_m": self.q_n_per_m.tolist(),
                "log_dec": [None if not np.isfinite(d) else float(d) for d in self.log_dec]}

    def plot(self):
        from ..plots.level1 import plot_level1
        return plot_level1(self)


def verdict(q0: float | None, qa: float, log_dec_qa: float, top_ratio: float = TOP_RATIO) -> str:
    """API 617's level I screening (docs/report.md gives the clauses)."""
    ratio = np.inf if q0 is None else q0 / qa
    needs = []
    if ratio < RATIO_LIMIT:
        needs.append(f"Q0/qA = {ratio:.3g} < {RATIO_LIMIT:g}")
    if log_dec_qa < LOG_DEC_LIMIT:
        needs.append(f"log dec at qA = {log_dec_qa:.3g} < {LOG_DEC_LIMIT:g}")
    if needs:
        return "level II required (" + "; ".join(needs) + ")"
    if ratio < top_ratio:
        return (f"level I passed on Q0/qA = {ratio:.3g} >= 2 and log dec {log_dec_qa:.3g} >= 0.1; "
                f"with Q0/qA < 10 API 617 also asks the critical speed ratio / gas density chart "
                f"(region B needs level II), not evaluated here")
    return f"level I passed (Q0/qA >= {top_ratio:g}, log dec at qA {log_dec_qa:.3g} >= 0.1)"


def _pole_dict(lam, fed=None) -> dict:
    out = {"frequency_hz": float(abs(lam.imag) / (2 * np.pi)), "real_part_per_s": float(lam.real),
           "log_dec": float(-2 * np.pi * lam.real / abs(lam.imag)) if lam.imag != 0 else None}
    if fed is not None:
        out["fed_by_cross_coupling"] = bool(fed)
    return out


class _Level1Solver:
    """The plant's poles at one speed with ``Q`` times the unit cross-coupling added."""

    def __init__(self, plant, stages, speed_rpm, shares):
        from .stability import FULL_LIMIT, reduced_rotor
        self.plant, self.speed = plant, float(speed_rpm)
        self.reduced = reduced_rotor(plant, 30) if plant.n_free > FULL_LIMIT else None
        self.rows = stage_rows(plant, stages)
        self.shares = np.asarray(shares, float)
        self.dK = cross_coupling(self.rows, self.shares, plant.n_free)

    def excess(self, q: float) -> float:
        """> 0 exactly when a pole grows (the stability rule), continuous in Q."""
        from .growth import growth_excess
        from .stability import plant_growing
        return growth_excess(*plant_growing(self.plant, self.speed, self.reduced, added_stiffness=q * self.dK))

    def fed_poles(self, q: float, max_frequency_hz: float) -> list:
        """[(pole s, fed)] of the oscillating poles up to ``max_frequency_hz``."""
        from .loop_poles import loop_poles
        from .stability import rotor_matrices
        (M, D, K), basis = rotor_matrices(self.plant, self.speed, self.reduced, q * self.dK)
        out = []
        for p in loop_poles(self.plant, M, D, K, basis, max_frequency_hz):
            if not p.s.imag > 0:
                continue
            phi = p.phi if basis is None else basis @ p.phi
            xy = [(vx @ phi, vy @ phi, w) for (vx, vy), w in zip(self.rows, self.shares)]
            work = sum(w * float(np.imag(X * np.conj(Y))) for X, Y, w in xy)
            scale = sum(w * (abs(X) ** 2 + abs(Y) ** 2) for X, Y, w in xy)
            out.append((p.s, work > 1e-9 * scale))
        return out

    def least_fed(self, q: float, max_frequency_hz: float):
        fed = [s for s, f in self.fed_poles(q, max_frequency_hz) if f]
        if not fed:
            return np.inf, None
        s = min(fed, key=lambda s: -s.real / abs(s.imag))
        return float(-2 * np.pi * s.real / s.imag), s


def level1(plant, stages, max_rpm: float, points: int = 21, max_frequency_hz: float | None = None,
           avc: bool | None = None) -> Level1Result:
    """Level I at the maximum continuous speed ``max_rpm`` for the plant's loop (``avc``
    None) or the loop ``avc`` asks: Q swept 0..10 qA, Q0 the root of the stability
    rule's growth excess (Brent's method to 1e-6 qA) between the first unstable point and
    the one before it; the log decrement of the fed poles up to ``max_frequency_hz``
    (default 3 times ``max_rpm``) at each Q and at qA."""
    from scipy.optimize import brentq

    from ..plant import as_plant

    plant = as_plant(plant, avc)
    qa_i = anticipated_qa(stages, max_rpm)
    qa = float(np.sum(qa_i))
    solver = _Level1Solver(plant, stages, max_rpm, qa_i / qa)
    fmax = max_frequency_hz if max_frequency_hz is not None else 3.0 * max_rpm / 60.0
    qs = np.linspace(0.0, TOP_RATIO * qa, points)
    excess = np.array([solver.excess(q) for q in qs])
    decs = np.array([solver.least_fed(q, fmax)[0] for q in qs])
    q0, q0_pole = None, {}
    bad = np.flatnonzero(excess > 0)
    if bad.size:
        k = int(bad[0])
        q0 = 0.0 if k == 0 else float(brentq(lambda q: solver.excess(q) or -1e-300, qs[k - 1], qs[k],
                                             xtol=1e-6 * qa))
        # the pole that grows first: largest real part just past Q0, fed or not
        past = solver.fed_poles(q0 + 1e-5 * qa, np.inf)
        if past:
            s, f = max(past, key=lambda sf: sf[0].real - 1e-9 * abs(sf[0]))
            q0_pole = _pole_dict(s, f)
    dqa, s_qa = solver.least_fed(qa, fmax)
    return Level1Result(speed_rpm=float(max_rpm), qa_n_per_m=qa, q_n_per_m=qs, log_dec=decs, q0_n_per_m=q0,
                        log_dec_at_qa=dqa, verdict=verdict(q0, qa, dqa), rig_name=plant.name,
                        loop=loop_label(plant), q0_pole=q0_pole,
                        at_qa_pole={} if s_qa is None else _pole_dict(s_qa, True), max_frequency_hz=float(fmax))


def level1_by_loop(plant, stages, max_rpm: float, **kw) -> list:
    """Level I for every loop state an engineer signs: the loop closed and the controller
    failed (zero command) for a rig with a controller; the one state otherwise."""
    from ..plant import as_plant
    plant = as_plant(plant)
    states = [True, False] if plant.controller is not None else [None]
    return [level1(plant, stages, max_rpm, avc=a, **kw) for a in states]
