"""One loop state of the API 617 report: every number the report judges, from one model.

A rig with a controller is assessed twice, the loop closed (AVC on) and the controller
failed (zero command, the actuators attached and passive: API 617's concern for a
machine whose stability or response relies on active control); any other rig once.
Within a state one plant gives the poles over speed (the Campbell diagram of a rig with
actuators and the damped-mode table), the damped critical speeds, the unbalance
responses with their AF and separation margins, the clearance check, level I and
the stability over speed, so the report's tables never mix models.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from ..fe.assembly import RPM
from . import api617
from .level1 import loop_label
from .peaks import damped_criticals

TOP_FACTOR = 1.25      # criticals are looked for up to 125 % of the trip speed
SWEEP_FACTOR = 1.5     # the unbalance responses run further, so a top critical's half-power band is seen


@dataclass
class UnbalanceCase:
    """One API unbalance response: ``unbalance_kg_m`` at ``x`` for the critical near ``critical_rpm``."""
    critical_rpm: float | None        # None: no critical in range (a response over the range)
    x: float
    unbalance_kg_m: float
    sweep: object                     # SweepResult (probes: stations at ``stations``)
    station: str = ""                 # where the peak is largest
    peak: object = None               # peaks.Peak
    margin: object = None             # api617.Margin
    w_kg: float = 0.0                 # the W of its Ur
    basis: str = ""                   # what W is (api617.unbalance_weight_kg)


@dataclass
class LoopAssessment:
    loop: str                         # level1.loop_label of the plant
    cases: list
    a1_m: float
    scc: float
    clearances: list                  # dicts: x, diametral_m, allowed_m, scaled_m, pass
    stability: object                 # StabilityResult over 0..1.25 trip
    level1: object = None
    poles: object = None              # PolesOverSpeed (rigs with actuators)
    notes: list = field(default_factory=list)

    def unstable_within(self, top_rpm: float) -> list:
        """The unstable speed ranges of this loop state that reach into 0..``top_rpm`` (where the
        unbalance responses are computed: no steady state is reached there)."""
        return [(a, b) for a, b in self.stability.unstable_ranges if a <= top_rpm]

    def criticals(self) -> list:
        out = []
        for c in self.cases:
            if c.peak is None:
                continue
            m = c.margin
            out.append({"speed_rpm": c.peak.speed_rpm, "station": c.station, "unbalance_x_m": c.x,
                        "unbalance_g_mm": c.unbalance_kg_m * 1e6, "unbalance_w_kg": c.w_kg,
                        "unbalance_basis": c.basis,
                        "amplification_factor": c.peak.amplification_factor,
                        "separation_margin_pct": m.separation_margin_pct,
                        "required_margin_pct": m.required_margin_pct, "pass": bool(m.passed)})
        return out

    def to_dict(self) -> dict:
        return {"loop": self.loop, "criticals": self.criticals(), "a1_m_pk_pk": self.a1_m, "scc": self.scc,
                "clearances": [dict(c) for c in self.clearances],
                "unstable_ranges_rpm": [list(r) for r in self.stability.unstable_ranges],
                "level1": None if self.level1 is None else level1_dict(self.level1), "notes": list(self.notes)}


def level1_dict(lv) -> dict:
    d = lv.to_dict()
    return {k: d[k] for k in ("qa_n_per_m", "q0_n_per_m", "log_dec_at_qa", "verdict", "loop", "q0_pole",
                              "at_qa_pole")}


@dataclass
class PolesOverSpeed:
    """Every pole up to ``max_frequency_hz`` at each speed (untracked), and the labelled
    poles at the operating speeds (the damped-mode table)."""
    speed_rpm: np.ndarray
    frequency_hz: list                # per speed: array
    damping_ratio: list
    loop: str
    max_frequency_hz: float
    table: list = field(default_factory=list)     # rows: speed, frequency, zeta, log dec, part, whirl


def poles_over_speed(plant, speeds, table_speeds, max_frequency_hz: float) -> PolesOverSpeed:
    """The loop's poles (the stability query's, :func:`~rotorsim.analysis.stability.plant_poles`)."""
    from .eigen import classify_whirl
    from .loop_poles import loop_poles
    from .stability import FULL_LIMIT, plant_poles, reduced_rotor, rotor_matrices

    reduced = reduced_rotor(plant, 30) if plant.n_free > FULL_LIMIT else None
    f, z = [], []
    for s in speeds:
        lam = plant_poles(plant, s, reduced)
        lam = lam[(lam.imag > 0) & (lam.imag <= 2 * np.pi * max_frequency_hz)]
        f.append(lam.imag / (2 * np.pi))
        z.append(-lam.real / np.abs(lam))
    rows = []
    xd, yd = plant.structure.layout.translational_dofs()
    for s in table_speeds:
        (M, D, K), basis = rotor_matrices(plant, s, reduced)
        for p in loop_poles(plant, M, D, K, basis, max_frequency_hz):
            if not p.s.imag > 0:
                continue
            phi = p.phi if basis is None else basis @ p.phi
            whirl = classify_whirl(plant.structure.expand(phi[:, None]), xd, yd)[0] if p.label == "rotor" else ""
            rows.append([s, p.frequency_hz, p.damping_ratio, 2 * np.pi * p.damping_ratio /
                         np.sqrt(max(1 - p.damping_ratio ** 2, 1e-300)), p.label, whirl])
    return PolesOverSpeed(np.asarray(speeds, float), f, z, loop_label(plant), float(max_frequency_hz), rows)


def imbalance_at(plant, x: float, amount: float) -> np.ndarray:
    """Free-DOF imbalance force per W^2 of ``amount`` (kg m) at the node nearest ``x``."""
    d = plant.layout.node_dof_at(x)
    f = np.zeros(plant.layout.n_dof, complex)
    f[d], f[d + 1] = amount, -1j * amount
    return f[plant.structure.free]


def antinode(plant, speed_rpm: float) -> float:
    """Shaft node of largest translation of the rotor pole nearest 1X at ``speed_rpm``,
    the loop as the plant says (the same poles the critical speeds come from)."""
    from .loop_poles import loop_poles
    from .stability import FULL_LIMIT, reduced_rotor, rotor_matrices

    reduced = reduced_rotor(plant, 30) if plant.n_free > FULL_LIMIT else None
    (M, D, K), basis = rotor_matrices(plant, speed_rpm, reduced)
    poles = [p for p in loop_poles(plant, M, D, K, basis) if p.s.imag > 0]
    rotor = [p for p in poles if p.label == "rotor"] or poles
    p = min(rotor, key=lambda q: abs(q.s.imag - speed_rpm * RPM))
    phi = plant.structure.expand(p.phi if basis is None else basis @ p.phi)
    xd, yd = plant.structure.layout.translational_dofs()
    return float(plant.layout.mesh.node_x[int(np.argmax(np.abs(phi[xd]) + np.abs(phi[yd])))])


def largest_pk_pk(res, xs, lo, hi) -> float:
    """Largest peak-to-peak major axis (2 a) at positions ``xs`` within ``lo..hi`` rpm."""
    from ..orbit import orbit_axes
    band = (res.speed_rpm >= lo) & (res.speed_rpm <= hi)
    if not np.any(band):
        return 0.0
    out = 0.0
    for x in xs:
        X, Y = res.station(f"x={float(x):g} x"), res.station(f"x={float(x):g} y")
        out = max(out, float(np.max(2 * orbit_axes(X[band], Y[band])[0])))
    return out


def assess(plant, op, probes, clear, stages, unbalance, points: int = 201,
           max_frequency_hz: float | None = None) -> LoopAssessment:
    """Everything the report judges for the plant's loop state (module docstring).
    ``unbalance(x)``: ``(amount kg m, W kg, basis)`` of the unbalance placed at ``x``."""
    from .level1 import level1
    from .stability import stability
    from .sweep import sweep

    top = TOP_FACTOR * op["trip_rpm"]
    fmax = max_frequency_hz if max_frequency_hz is not None else max(1000.0, 10 * top / 60)
    at = sorted(set(probes) | {c["x"] for c in clear})
    # the operating range's ends on the grid: A1 and the clearances are judged up to them
    speeds = np.union1d(np.linspace(0.0, SWEEP_FACTOR * op["trip_rpm"], points),
                        [op["min_rpm"], op["max_rpm"], op["trip_rpm"]])
    cases, notes, unseen = [], [], []
    for nc, _zeta in damped_criticals(plant, 1.0, top):
        x = antinode(plant, nc)
        ur, w, basis = unbalance(x)
        p2 = replace(plant, imbalance=imbalance_at(plant, x, ur), imbalance_positions=(x,))
        res = sweep(p2, speeds, at=at)
        case = UnbalanceCase(critical_rpm=nc, x=x, unbalance_kg_m=ur, sweep=res, w_kg=w, basis=basis)
        best = None
        for i, pr in enumerate(res.probes):
            if pr.name.startswith("x=") and float(pr.name[2:].split()[0]) in probes:
                for pk in res.peaks_of(i):
                    if abs(pk.speed_rpm - nc) <= 0.05 * nc and (best is None or pk.amplitude > best[1].amplitude):
                        best = (pr.name.rsplit(" ", 1)[0], pk)
        if best is None:
            unseen.append(f"{nc:.1f} rpm (unbalance at x = {x:g} m)")
            continue
        case.station, case.peak = best
        af = case.peak.amplification_factor if case.peak.converged else None
        case.margin = api617.margin(case.peak.speed_rpm, af, op["min_rpm"], op["max_rpm"])
        if not any(abs(c.peak.speed_rpm - case.peak.speed_rpm) <= 1e-3 * nc for c in cases):
            cases.append(case)
    if unseen:
        notes.append("damped critical speeds with no response peak at the probes (not excited: backward whirl "
                     "or heavily damped): " + ", ".join(unseen))
    if not cases:   # no critical in range: the response over the range still bounds A1 and the clearances
        x = antinode(plant, op["max_rpm"])
        ur, w, basis = unbalance(x)
        p2 = replace(plant, imbalance=imbalance_at(plant, x, ur), imbalance_positions=(x,))
        cases.append(UnbalanceCase(critical_rpm=None, x=x, unbalance_kg_m=ur, sweep=sweep(p2, speeds, at=at),
                                   w_kg=w, basis=basis))
        notes.append(f"no damped critical speed up to {top:g} rpm: one API unbalance response, at the antinode "
                     f"x = {x:g} m of the mode nearest 1X at {op['max_rpm']:g} rpm")
    avl = api617.vibration_limit_m(op["max_rpm"])
    a1 = max(largest_pk_pk(c.sweep, probes, op["min_rpm"], op["max_rpm"]) for c in cases)
    scc = api617.scale_factor(avl, a1)
    clearances = []
    for c in clear:
        worst = max((largest_pk_pk(case.sweep, [c["x"]], 0.0, op["trip_rpm"]) for case in cases), default=0.0)
        allowed = 0.75 * c["diametral_m"]
        clearances.append({"x": c["x"], "diametral_m": c["diametral_m"], "allowed_m": allowed,
                           "scaled_m": scc * worst, "pass": bool(scc * worst < allowed)})
    stab = stability(plant, np.linspace(0.0, top, 61), max_frequency_hz=fmax)
    lv = None if stages is None else level1(plant, stages, op["max_rpm"])
    poles = None
    if plant.actuators:
        poles = poles_over_speed(plant, np.linspace(0.0, top, 41), sorted({op["min_rpm"], op["max_rpm"]}),
                                 min(fmax, 3 * top / 60))
    return LoopAssessment(loop=loop_label(plant), cases=cases, a1_m=a1, scc=scc, clearances=clearances,
                          stability=stab, level1=lv, poles=poles, notes=notes)
