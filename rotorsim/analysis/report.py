"""The rotor engineer's report: the API 617 / API 684 lateral analysis of a rig.

Rig summary (mass, length, signed static bearing loads), undamped critical speed map
and Campbell diagram with the operating range, damped modes at the operating speeds,
one unbalance response per damped critical speed (2 Ur at the mode's antinode) with
AF / SM / Scc and the clearance check, level I stability when its inputs are given, and
the stability over speed: for a rig with a controller every check twice, the loop
closed and the controller failed (:mod:`rotorsim.analysis.report_loop`).  The verdict
is ``pass``, ``fail`` or ``incomplete`` (something not assessed, ``not_assessed``
says what and why).  Numbers only here; the pages are drawn by
:mod:`rotorsim.plots.report_pages`.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError, Problem
from ..plant import as_plant
from . import api617
from .drawing import draw
from .report_loop import SWEEP_FACTOR, TOP_FACTOR, UnbalanceCase, assess, level1_dict  # noqa: F401


@dataclass
class ReportResult:
    rig_name: str
    source: str
    operating: dict                   # min_rpm, max_rpm, trip_rpm
    summary_rows: list                # (label, value) pairs for the rig summary
    static_loads_kg: dict
    total_mass_kg: float
    shaft_length_m: float
    critical_map: object              # None: not applicable (no bearings)
    campbell: object                  # CampbellResult (no actuators), else None: the loops' poles
    modes: list                       # ModesResult at min and max operating speed
    loops: list                       # LoopAssessment per loop state, the first the plant's own
    avl_m: float
    unbalance_w_kg: float = 0.0
    not_assessed: list = field(default_factory=list)     # (item, why)
    notes: list = field(default_factory=list)
    drawing: object = None            # Drawing of the plant (rotorsim draw): the PDF's second page

    # the first loop state's numbers, under the names the report had before it had two
    @property
    def cases(self) -> list:
        return self.loops[0].cases

    @property
    def a1_m(self) -> float:
        return self.loops[0].a1_m

    @property
    def scc(self) -> float:
        return self.loops[0].scc

    @property
    def clearances(self) -> list:
        return self.loops[0].clearances

    @property
    def level1(self):
        return self.loops[0].level1

    @property
    def stability(self):
        return self.loops[0].stability

    def criticals(self) -> list:
        return self.loops[0].criticals()

    # -- verdicts ---------------------------------------------------------------------------------
    def verdicts(self) -> list:
        """(item, pass, where it comes from) for every check the report makes, each loop state's
        labelled with it."""
        out = []
        several = len(self.loops) > 1
        for la in self.loops:
            tag = f" [{la.loop}]" if several or la.loop != "no controller" else ""
            if la.unstable_within(SWEEP_FACTOR * self.operating["trip_rpm"]):
                # no steady state to judge: the state's stability (below) is its verdict, and
                # report() lists its margins and clearances as not assessed
                out.append((f"stable from 0 to {TOP_FACTOR * self.operating['trip_rpm']:g} rpm{tag}",
                            bool(la.stability.stable), f"Figure 6{_suffix(self, la)}"))
                continue
            for i, c in enumerate(la.criticals()):
                out.append((f"separation margin of the critical at {c['speed_rpm']:.0f} rpm{tag}", c["pass"],
                            f"Table 3{_suffix(self, la)}, row {i + 1}"))
            for i, c in enumerate(la.clearances):
                out.append((f"scaled response at the clearance x = {c['x']:g} m{tag}", c["pass"],
                            f"Table 4{_suffix(self, la)}, row {i + 1}"))
            if la.level1 is not None:
                out.append((f"level I stability{tag}", la.level1.passed, f"Table 5{_suffix(self, la)}"))
            out.append((f"stable from 0 to {TOP_FACTOR * self.operating['trip_rpm']:g} rpm{tag}",
                        bool(la.stability.stable), f"Figure 6{_suffix(self, la)}"))
        return out

    @property
    def failed(self) -> list:
        return [f"{what} ({where})" for what, ok, where in self.verdicts() if not ok]

    @property
    def verdict(self) -> str:
        """``fail`` when a check fails, else ``incomplete`` when something was not assessed,
        else ``pass``."""
        return "fail" if self.failed else "incomplete" if self.not_assessed else "pass"

    def to_dict(self) -> dict:
        first = self.loops[0]
        return {"rig": self.rig_name, "operating": dict(self.operating), "criticals": self.criticals(),
                "level1": None if first.level1 is None else level1_dict(first.level1), "verdict": self.verdict,
                "failed": self.failed,
                "not_assessed": [{"item": a, "why": b} for a, b in self.not_assessed],
                "verdicts": [{"item": w, "pass": bool(ok), "where": where} for w, ok, where in self.verdicts()],
                "total_mass_kg": self.total_mass_kg, "shaft_length_m": self.shaft_length_m,
                "bearing_static_loads_kg": dict(self.static_loads_kg),
                "bearing_load_flags": api617.load_flags(self.static_loads_kg, self.total_mass_kg),
                "unbalance": {"multiple_of_ur": api617.UNBALANCE_MULTIPLE, "w_kg": self.unbalance_w_kg,
                              "ur_g_mm": 1e6 * api617.api_unbalance_kg_m(self.unbalance_w_kg,
                                                                         self.operating["max_rpm"]),
                              "applied_g_mm": 1e6 * api617.analysis_unbalance_kg_m(self.unbalance_w_kg,
                                                                                   self.operating["max_rpm"])},
                "avl_m_pk_pk": self.avl_m, "a1_m_pk_pk": first.a1_m, "scc": first.scc,
                "clearances": [dict(c) for c in first.clearances],
                "closed_loop_unstable_ranges_rpm": None if not first.loop.startswith("loop closed") else
                [list(r) for r in first.stability.unstable_ranges],
                "loop_states": [la.to_dict() for la in self.loops],
                "models": self.models(),
                "notes": list(self.notes)}

    def models(self) -> dict:
        """Which model each table and figure comes from."""
        first = self.loops[0].loop
        passive = "the rotor on its " + ("bearings" if self.static_loads_kg else "supports") + " (no actuators)"
        return {"critical_speed_map": "not applicable (no bearings)" if self.critical_map is None else
                "the rotor alone, actuators detached, every bearing isotropic and undamped, its stiffness swept",
                "campbell": passive if self.campbell is not None else f"the plant's poles, {first}",
                "damped_modes": passive if self.campbell is not None else f"the plant's poles, {first}",
                "mode_shapes": "the rotor structure (actuators detached)",
                "criticals_and_unbalance_responses": passive if self.campbell is not None else
                "the plant's poles and responses, " + "; ".join(la.loop for la in self.loops)}

    def summary(self) -> str:
        lines = [f"{self.rig_name}: API 617 lateral analysis, operating {self.operating['min_rpm']:g}.."
                 f"{self.operating['max_rpm']:g} rpm (trip {self.operating['trip_rpm']:g})"]
        for la in self.loops:
            for c in la.criticals():
                af = "n/a" if c["amplification_factor"] is None else f"{c['amplification_factor']:.3g}"
                lines.append(f"  critical {c['speed_rpm']:9.1f} rpm at {c['station']} ({la.loop}): AF {af}, SM "
                             f"{c['separation_margin_pct']:.1f} % (needs {c['required_margin_pct']:.1f} %) "
                             f"{'pass' if c['pass'] else 'FAIL'}")
            if la.level1 is not None:
                lines.append(f"  level I ({la.loop}): {la.level1.verdict}")
        lines.append(f"  verdict: {self.verdict}")
        lines += [f"    FAIL: {f}" for f in self.failed]
        lines += [f"    not assessed: {a}: {b}" for a, b in self.not_assessed]
        return "\n".join(lines)


def _suffix(result, la) -> str:
    """Table/figure letter of a loop state: none for one state, a/b for two."""
    return "" if len(result.loops) == 1 else "ab"[result.loops.index(la)]


def operating_range(rig, min_rpm=None, max_rpm=None, trip_rpm=None) -> dict:
    """The operating range from the arguments, else the rig's ``analysis.operating``; a
    refusal names where each number came from (the flag or the rig key)."""
    given = dict(rig.analysis.get("operating", {}))
    where = {k: f"analysis.operating.{k}" for k in given}
    for key, v in (("min_rpm", min_rpm), ("max_rpm", max_rpm), ("trip_rpm", trip_rpm)):
        if v is not None:
            given[key] = float(v)
            where[key] = "--" + key.replace("_", "-")
    if "trip_rpm" not in given and "max_rpm" in given:
        given["trip_rpm"] = given["max_rpm"]
        where["trip_rpm"] = f"trip_rpm (not given: {where['max_rpm']})"
    missing = [k for k in ("min_rpm", "max_rpm") if k not in given]
    if missing:
        raise InputError([Problem("analysis.operating", None, "an operating range: analysis.operating: {min_rpm, "
                                  "max_rpm, trip_rpm} in the rig, or --min-rpm --max-rpm [--trip-rpm]", rig.source)])
    lo, hi, trip = given["min_rpm"], given["max_rpm"], given["trip_rpm"]
    if not 0 < lo <= hi <= trip:
        pair = ("min_rpm", "max_rpm") if not 0 < lo <= hi else ("max_rpm", "trip_rpm")
        names = ", ".join(f"{where[k]} = {given[k]:g}" for k in pair)   # only the two out of order
        keys = " and ".join(dict.fromkeys(where[k].split(" (")[0] for k in pair))
        raise InputError([Problem(keys, names, "0 < min_rpm <= max_rpm <= trip_rpm (minimum, maximum continuous "
                                  "and trip speed)", rig.source)])
    return {"min_rpm": lo, "max_rpm": hi, "trip_rpm": trip}


def check_mass(rig, plant, speeds) -> None:
    """Refuse a mass matrix that is not symmetric positive definite at the report's speeds:
    the report's modal reduction, critical speeds and mode shapes need a positive mass
    (a negative bearing mass coefficient larger than the shaft's mass at its node makes
    the rotor's mass indefinite: a mode of negative kinetic energy, no physical rotor)."""
    import scipy.linalg as sla

    from ..fe.banded import band_to_sparse
    for s in speeds:
        M = band_to_sparse(plant.mats.mass_at(s), plant.mats.bw).toarray()
        sym = np.abs(M - M.T).max() <= 1e-12 * max(np.abs(M).max(), 1e-300)
        try:
            ok = sym and bool(sla.cho_factor(M, check_finite=True))
        except (np.linalg.LinAlgError, ValueError):
            ok = False
        if ok:
            continue
        keys = [(i, b, key) for i, b in enumerate(rig.bearings) for key in ("mxx", "myy", "mxy", "myx")
                if b.coefficient(key).at(s) != 0.0]
        neg = [(i, b, key) for i, b, key in keys if key in ("mxx", "myy") and b.coefficient(key).at(s) < 0]
        i, b, key = (neg or keys or [(None, None, None)])[0]
        path = "bearings" if i is None else f"bearings[{i}].{key}"
        value = None if b is None else f"{b.coefficient(key).at(s):g} kg at {s:g} rpm"
        what = ("bearing mass coefficients that keep the rotor's mass matrix symmetric (mxy = myx) and "
                "positive definite: the API report's modes and critical speeds need a positive mass")
        raise InputError([Problem(path, value, what, rig.source)])


def probe_positions(plant) -> list:
    """Where the response is read: the shaft sensors, else the bearings (journals), else
    (ideal supports only) every shaft node."""
    xs = sorted({st.x for st in plant.sensor_stations if getattr(st, "x", None) is not None})
    return xs or sorted({float(b.x) for b in plant.bearings}) or sorted(set(map(float, plant.layout.mesh.node_x)))


def report(rig, min_rpm=None, max_rpm=None, trip_rpm=None, points: int = 201) -> ReportResult:
    """The API 617 lateral analysis of ``rig`` (see the module's docstring)."""
    from .campbell import campbell
    from .critical_map import critical_speed_map
    from .modes import modes

    op = operating_range(rig, min_rpm, max_rpm, trip_rpm)
    plant = as_plant(rig)
    top = TOP_FACTOR * op["trip_rpm"]
    check_mass(rig, plant, [0.0, op["min_rpm"], op["max_rpm"], top])
    loads = api617.bearing_static_loads_kg(plant)
    total = api617.total_mass_kg(plant)
    length = float(plant.layout.mesh.node_x[-1] - plant.layout.mesh.node_x[0])
    rows = [("total rotor mass", f"{total:.4g} kg"), ("shaft length", f"{length:.4g} m"),
            ("disks", ", ".join(d.name for d in rig.disks) or "none"),
            ("bearings", ", ".join(f"{b.name}{' (in a housing)' if b.housing is not None else ''}"
                                   for b in rig.bearings) or "none"),
            ("supports", ", ".join(f"x = {s.x:g} m" for s in rig.supports) or "none"),
            ("sensors", ", ".join(plant.sensor_names) or "none"),
            ("actuators", ", ".join(plant.actuator_names) or "none"),
            ("controller", "none" if plant.controller is None else f"{rig.controller.type}")]
    rows += [(f"static load on {b}", f"{w:.4g} kg ({w * api617.GRAVITY:.4g} N)") for b, w in loads.items()]
    not_assessed, notes = [], []
    for b, why in api617.load_flags(loads, total).items():
        notes.append(f"look at bearing {b}: {why}")
    if rig.supports:
        notes.append("ideal supports carry part of the weight: the bearing loads do not sum to the rotor's"
                     if rig.bearings else "ideal supports carry the weight (no bearings)")
    cmap = None
    if rig.bearings:
        # the bearing models' stiffness (a plain journal bearing's from its film)
        kb = [abs(float(e.coefficient("kxx").at(op["max_rpm"]))) for e in plant.structure.elements
              if hasattr(e, "model") and hasattr(e, "housed")]
        k_mid = float(np.exp(np.mean(np.log([k for k in kb if k > 0])))) if any(k > 0 for k in kb) else 1e8
        cmap = critical_speed_map(rig, np.logspace(np.log10(k_mid) - 3, np.log10(k_mid) + 3, 31), count=4)
    else:
        not_assessed.append(("undamped critical speed map (Figure 1)",
                             "not applicable: the rig has no bearings (ideal supports or magnetic bearings "
                             "only), and the map varies bearing stiffness"))
    camp = None if plant.actuators else campbell(plant, np.linspace(0.0, top, 41), count=8)
    mds = [modes(plant, s, count=8) for s in sorted({op["min_rpm"], op["max_rpm"]})]
    probes = probe_positions(plant)
    clear = list(rig.analysis.get("clearances", []))
    if not clear:
        not_assessed.append(("scaled response against the running clearances (Table 4)",
                             "no running clearances given (analysis.clearances)"))
    stages = rig.analysis["level1"]["stages"] if "level1" in rig.analysis else None
    if stages is None:
        not_assessed.append(("level I stability (Table 5)", "no stage data given (analysis.level1.stages)"))
    x0 = float(plant.layout.mesh.node_x[0])

    def unbalance(x):
        w, basis = api617.unbalance_weight_kg(rig, x, total, x0)
        return api617.analysis_unbalance_kg_m(w, op["max_rpm"]), w, basis
    states = [True, False] if plant.controller is not None else [None]
    loops = [assess(plant.with_avc(a) if a is not None else plant, op, probes, clear, stages, unbalance, points)
             for a in states]
    for la in loops:
        notes += [f"{n} ({la.loop})" for n in la.notes]
        unstable = la.unstable_within(SWEEP_FACTOR * op["trip_rpm"])
        if unstable:
            where = ", ".join(f"{a:g}" if a == b else f"{a:g}..{b:g}" for a, b in unstable)
            not_assessed.append((f"separation margins, amplification factors and clearances [{la.loop}]",
                                 f"unstable at {where} rpm: the unbalance response has no steady state there "
                                 "(the stability check is this state's verdict)"))
        lv = la.level1
        if lv is not None and lv.passed and lv.ratio is not None and lv.ratio < 10:
            not_assessed.append((f"level I critical speed ratio / average gas density chart [{la.loop}]",
                                 f"Q0/qA = {lv.ratio:.3g} is below 10: API 617 then places the machine on the "
                                 "chart (region B needs level II); the gas density is not in the rig"))
    return ReportResult(rig_name=plant.name, source=plant.source, operating=op, summary_rows=rows,
                        static_loads_kg=loads, total_mass_kg=total, shaft_length_m=length, critical_map=cmap,
                        campbell=camp, modes=mds, loops=loops, avl_m=api617.vibration_limit_m(op["max_rpm"]),
                        unbalance_w_kg=total, not_assessed=not_assessed, notes=notes, drawing=draw(plant))
