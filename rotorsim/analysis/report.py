"""The rotor engineer's report: the API 617 / API 684 lateral analysis of a rig.

Rig summary (mass, length, static bearing loads), undamped critical speed map and
Campbell diagram with the operating range, damped modes at the operating speeds, one
unbalance response per damped critical speed (API unbalance at the mode's antinode)
with AF / SM / Scc and the clearance check, level I stability when its inputs are
given, and the closed loop's stability for a rig with a controller.  Numbers only
here; the pages are drawn by :mod:`rotorsim.plots.report_pages`.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from ..errors import InputError, Problem
from ..plant import as_plant
from . import api617
from .peaks import damped_criticals

TOP_FACTOR = 1.25      # criticals are looked for up to 125 % of the trip speed
SWEEP_FACTOR = 1.5     # the unbalance responses run further, so a top critical's half-power band is seen


@dataclass
class UnbalanceCase:
    """One API unbalance response: Ur at ``x`` for the critical near ``critical_rpm``."""
    critical_rpm: float | None        # None: no critical in range (a response over the range)
    x: float
    unbalance_kg_m: float
    sweep: object                     # SweepResult (probes: stations at ``stations``)
    station: str = ""                 # where the peak is largest
    peak: object = None               # peaks.Peak
    margin: object = None             # api617.Margin


@dataclass
class ReportResult:
    rig_name: str
    source: str
    operating: dict                   # min_rpm, max_rpm, trip_rpm
    summary_rows: list                # (label, value) pairs for the rig summary
    static_loads_kg: dict
    total_mass_kg: float
    shaft_length_m: float
    critical_map: object
    campbell: object
    modes: list                       # ModesResult at min and max operating speed
    cases: list                       # UnbalanceCase
    avl_m: float
    a1_m: float
    scc: float
    clearances: list                  # dicts: x, diametral_m, allowed_m, scaled_m, pass
    level1: object = None
    stability: object = None          # closed loop (a rig with a controller)
    notes: list = field(default_factory=list)

    # -- verdicts ---------------------------------------------------------------------------------
    def criticals(self) -> list:
        out = []
        for c in self.cases:
            if c.peak is None:
                continue
            m = c.margin
            out.append({"speed_rpm": c.peak.speed_rpm, "station": c.station,
                        "amplification_factor": c.peak.amplification_factor,
                        "separation_margin_pct": m.separation_margin_pct,
                        "required_margin_pct": m.required_margin_pct, "pass": bool(m.passed)})
        return out

    def verdicts(self) -> list:
        """(item, pass, where it comes from) for every check the report makes."""
        out = []
        for i, c in enumerate(self.criticals()):
            out.append((f"separation margin of the critical at {c['speed_rpm']:.0f} rpm", c["pass"],
                        f"Table 3, row {i + 1}"))
        for i, c in enumerate(self.clearances):
            out.append((f"scaled response at the clearance x = {c['x']:g} m", c["pass"], f"Table 4, row {i + 1}"))
        if self.level1 is not None:
            out.append(("level I stability", not self.level1.verdict.startswith("level II"), "Table 5"))
        if self.stability is not None:
            out.append(("closed-loop stability", bool(self.stability.stable), "Figure 6"))
        return out

    @property
    def verdict(self) -> str:
        bad = [f"{what} ({where})" for what, ok, where in self.verdicts() if not ok]
        return "pass" if not bad else "fail: " + "; ".join(bad)

    def to_dict(self) -> dict:
        lv = None if self.level1 is None else {k: self.level1.to_dict()[k] for k in
                                               ("qa_n_per_m", "q0_n_per_m", "log_dec_at_qa", "verdict")}
        return {"rig": self.rig_name, "operating": dict(self.operating), "criticals": self.criticals(),
                "level1": lv, "verdict": self.verdict,
                "total_mass_kg": self.total_mass_kg, "shaft_length_m": self.shaft_length_m,
                "bearing_static_loads_kg": dict(self.static_loads_kg),
                "avl_m_pk_pk": self.avl_m, "a1_m_pk_pk": self.a1_m, "scc": self.scc,
                "clearances": [dict(c) for c in self.clearances],
                "closed_loop_unstable_ranges_rpm": None if self.stability is None else
                [list(r) for r in self.stability.unstable_ranges],
                "notes": list(self.notes)}

    def summary(self) -> str:
        lines = [f"{self.rig_name}: API 617 lateral analysis, operating {self.operating['min_rpm']:g}.."
                 f"{self.operating['max_rpm']:g} rpm (trip {self.operating['trip_rpm']:g})"]
        for c in self.criticals():
            af = "n/a" if c["amplification_factor"] is None else f"{c['amplification_factor']:.3g}"
            lines.append(f"  critical {c['speed_rpm']:9.1f} rpm at {c['station']}: AF {af}, SM "
                         f"{c['separation_margin_pct']:.1f} % (needs {c['required_margin_pct']:.1f} %) "
                         f"{'pass' if c['pass'] else 'FAIL'}")
        if self.level1 is not None:
            lines.append(f"  level I: {self.level1.verdict}")
        lines.append(f"  verdict: {self.verdict}")
        return "\n".join(lines)


def operating_range(rig, min_rpm=None, max_rpm=None, trip_rpm=None) -> dict:
    """The operating range from the arguments, else the rig's ``analysis.operating``."""
    given = dict(rig.analysis.get("operating", {}))
    for key, v in (("min_rpm", min_rpm), ("max_rpm", max_rpm), ("trip_rpm", trip_rpm)):
        if v is not None:
            given[key] = float(v)
    if "trip_rpm" not in given and "max_rpm" in given:
        given["trip_rpm"] = given["max_rpm"]
    missing = [k for k in ("min_rpm", "max_rpm") if k not in given]
    if missing:
        raise InputError([Problem("analysis.operating", None, "an operating range: analysis.operating: {min_rpm, "
                                  "max_rpm, trip_rpm} in the rig, or --min-rpm --max-rpm [--trip-rpm]", rig.source)])
    lo, hi, trip = given["min_rpm"], given["max_rpm"], given["trip_rpm"]
    if not 0 < lo <= hi <= trip:
        raise InputError([Problem("analysis.operating", f"{lo:g}, {hi:g}, {trip:g}",
                                  "0 < min_rpm <= max_rpm <= trip_rpm", rig.source)])
    return {"min_rpm": lo, "max_rpm": hi, "trip_rpm": trip}


def _imbalance_at(plant, x: float, amount: float) -> np.ndarray:
    """Free-DOF imbalance force per W^2 of ``amount`` (kg m) at the node nearest ``x``."""
    d = plant.layout.node_dof_at(x)
    f = np.zeros(plant.layout.n_dof, complex)
    f[d], f[d + 1] = amount, -1j * amount
    return f[plant.structure.free]


def _antinode(plant, speed_rpm: float) -> float:
    """Shaft node of largest translation of the forward mode whose frequency is nearest 1X."""
    from .modes import modes
    ms = modes(plant, speed_rpm, count=12)
    fwd = [m for m, w in enumerate(ms.whirl) if w != "backward"] or list(range(len(ms.whirl)))
    m = min(fwd, key=lambda j: abs(ms.frequency_hz[j] - speed_rpm / 60.0))
    amp = np.abs(ms.shape_x[:, m]) + np.abs(ms.shape_y[:, m])
    return float(ms.node_x[int(np.argmax(amp))])


def probe_positions(plant) -> list:
    """Where the response is read: the shaft sensors, else the bearings (journals)."""
    xs = sorted({st.x for st in plant.sensor_stations if getattr(st, "x", None) is not None})
    return xs or sorted({float(b.x) for b in plant.bearings})


def report(rig, min_rpm=None, max_rpm=None, trip_rpm=None, points: int = 201) -> ReportResult:
    """The API 617 lateral analysis of ``rig`` (see the module's docstring)."""
    from .campbell import campbell
    from .critical_map import critical_speed_map
    from .level1 import level1
    from .modes import modes
    from .stability import stability
    from .sweep import sweep

    op = operating_range(rig, min_rpm, max_rpm, trip_rpm)
    plant = as_plant(rig)
    top = TOP_FACTOR * op["trip_rpm"]
    loads = api617.bearing_static_loads_kg(plant)
    total = api617.total_mass_kg(plant)
    length = float(plant.layout.mesh.node_x[-1] - plant.layout.mesh.node_x[0])
    rows = [("total rotor mass", f"{total:.4g} kg"), ("shaft length", f"{length:.4g} m"),
            ("disks", ", ".join(d.name for d in rig.disks) or "none"),
            ("bearings", ", ".join(plant.bearing_names) or "none"),
            ("sensors", ", ".join(plant.sensor_names) or "none"),
            ("actuators", ", ".join(plant.actuator_names) or "none"),
            ("controller", "none" if plant.controller is None else f"{rig.controller.type}, loop {plant.loop}")]
    rows += [(f"static load on {b}", f"{w:.4g} kg ({w * api617.GRAVITY:.4g} N)") for b, w in loads.items()]
    # the bearing models' stiffness (a plain journal bearing's from its film)
    kb = [abs(float(e.coefficient("kxx").at(op["max_rpm"]))) for e in plant.structure.elements
          if hasattr(e, "model") and hasattr(e, "housed")]
    k_mid = float(np.exp(np.mean(np.log([k for k in kb if k > 0])))) if any(k > 0 for k in kb) else 1e8
    cmap = critical_speed_map(rig, np.logspace(np.log10(k_mid) - 3, np.log10(k_mid) + 3, 31), count=4)
    camp = campbell(plant, np.linspace(0.0, top, 41), count=8)
    mds = [modes(plant, s, count=8) for s in sorted({op["min_rpm"], op["max_rpm"]})]
    probes = probe_positions(plant)
    clear = list(rig.analysis.get("clearances", []))
    at = sorted(set(probes) | {c["x"] for c in clear})
    # the operating range's ends on the grid: A1 and the clearances are judged up to them
    speeds = np.union1d(np.linspace(0.0, SWEEP_FACTOR * op["trip_rpm"], points),
                        [op["min_rpm"], op["max_rpm"], op["trip_rpm"]])
    cases, notes = [], []
    w_total = float(sum(loads.values())) or total
    ur = api617.api_unbalance_kg_m(w_total, op["max_rpm"])
    for nc, _zeta in damped_criticals(plant, 1.0, top):
        x = _antinode(plant, nc)
        p2 = replace(plant, imbalance=_imbalance_at(plant, x, ur), imbalance_positions=(x,))
        res = sweep(p2, speeds, at=at)
        case = UnbalanceCase(critical_rpm=nc, x=x, unbalance_kg_m=ur, sweep=res)
        best = None
        for i, pr in enumerate(res.probes):
            if pr.name.startswith("x=") and float(pr.name[2:].split()[0]) in probes:
                for pk in res.peaks_of(i):
                    if abs(pk.speed_rpm - nc) <= 0.05 * nc and (best is None or pk.amplitude > best[1].amplitude):
                        best = (pr.name.rsplit(" ", 1)[0], pk)
        if best is None:
            notes.append(f"the damped critical speed {nc:.1f} rpm shows no response peak to an unbalance at "
                         f"x = {x:g} m (not excited: backward whirl or heavily damped)")
            continue
        case.station, case.peak = best
        af = case.peak.amplification_factor if case.peak.converged else None
        case.margin = api617.margin(case.peak.speed_rpm, af, op["min_rpm"], op["max_rpm"])
        if not any(abs(c.peak.speed_rpm - case.peak.speed_rpm) <= 1e-3 * nc for c in cases):
            cases.append(case)
    if not cases:   # no critical in range: the response over the range still bounds A1 and the clearances
        x = _antinode(plant, op["max_rpm"])
        p2 = replace(plant, imbalance=_imbalance_at(plant, x, ur), imbalance_positions=(x,))
        cases.append(UnbalanceCase(critical_rpm=None, x=x, unbalance_kg_m=ur, sweep=sweep(p2, speeds, at=at)))
        notes.append(f"no damped critical speed up to {top:g} rpm: one API unbalance response, at the antinode "
                     f"x = {x:g} m of the mode nearest 1X at {op['max_rpm']:g} rpm")
    avl = api617.vibration_limit_m(op["max_rpm"])
    a1 = 0.0
    for c in cases:
        a1 = max(a1, _largest_pk_pk(c.sweep, probes, op["min_rpm"], op["max_rpm"]))
    scc = api617.scale_factor(avl, a1)
    clearances = []
    for c in clear:
        worst = max((_largest_pk_pk(case.sweep, [c["x"]], 0.0, op["trip_rpm"]) for case in cases), default=0.0)
        allowed = 0.75 * c["diametral_m"]
        clearances.append({"x": c["x"], "diametral_m": c["diametral_m"], "allowed_m": allowed,
                           "scaled_m": scc * worst, "pass": bool(scc * worst < allowed)})
    lv = None
    if "level1" in rig.analysis:
        lv = level1(plant, rig.analysis["level1"]["stages"], op["max_rpm"])
    stab = None
    if plant.controller is not None:
        stab = stability(plant, np.linspace(0.0, top, 61), max_frequency_hz=max(1000.0, 10 * top / 60))
    return ReportResult(rig_name=plant.name, source=plant.source, operating=op, summary_rows=rows,
                        static_loads_kg=loads, total_mass_kg=total, shaft_length_m=length, critical_map=cmap,
                        campbell=camp, modes=mds, cases=cases, avl_m=avl, a1_m=a1, scc=scc,
                        clearances=clearances, level1=lv, stability=stab, notes=notes)


def _largest_pk_pk(res, xs, lo, hi) -> float:
    """Largest peak-to-peak major axis (2 a) at positions ``xs`` within ``lo..hi`` rpm."""
    from .sweep import orbit_axes
    band = (res.speed_rpm >= lo) & (res.speed_rpm <= hi)
    if not np.any(band):
        return 0.0
    out = 0.0
    for x in xs:
        X, Y = res.station(f"x={float(x):g} x"), res.station(f"x={float(x):g} y")
        out = max(out, float(np.max(2 * orbit_axes(X[band], Y[band])[0])))
    return out
