"""API 617 / API 684 lateral-analysis rules: separation margins, the API unbalance, the
vibration limit and its scale factor, and the rotor's static loads.

The rules as the project's issue 11 states them (the clauses are quoted in
docs/report.md):

- no separation margin is needed for AF < 2.5;
- a critical below the minimum operating speed needs SM >= min(16, 17 (1 - 1/(AF - 1.5))) %;
- one above the maximum continuous speed needs SM >= min(26, 10 + 17 (1 - 1/(AF - 1.5))) %;
- Ur = 6350 W / N g mm (W the journal static load in kg, N the maximum continuous speed in rpm),
  the analysis applying 2 Ur;
- Avl = min(25.4, 25.4 sqrt(12000 / N)) um peak-to-peak;
- Scc = Avl / A1, bounded to 1 <= Scc <= 6.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..fe.banded import band_to_sparse

GRAVITY = 9.80665     # m/s^2, the weight of a kg
AF_NO_MARGIN = 2.5
SCC_MAX, SCC_MIN = 6.0, 1.0


def required_margin_pct(af: float | None, below: bool) -> float:
    """The separation margin (%) API 617 asks of a critical of amplification factor ``af``
    below the minimum operating speed (``below``) or above the maximum continuous speed.
    ``af`` None (an undamped mode, AF without bound) asks the largest margin."""
    if af is not None and af < AF_NO_MARGIN:
        return 0.0
    term = 17.0 if af is None else 17.0 * (1.0 - 1.0 / (af - 1.5))
    return min(16.0, term) if below else min(26.0, 10.0 + term)


def separation_margin_pct(nc_rpm: float, min_rpm: float, max_rpm: float) -> tuple[float, str]:
    """(SM %, where): ``below`` the operating range, SM = 100 (Nmin - Nc) / Nmin; ``above``,
    SM = 100 (Nc - Nmc) / Nmc; ``inside``, the margin to the nearer end, negative."""
    if nc_rpm < min_rpm:
        return 100.0 * (min_rpm - nc_rpm) / min_rpm, "below"
    if nc_rpm > max_rpm:
        return 100.0 * (nc_rpm - max_rpm) / max_rpm, "above"
    inside = -100.0 * min(nc_rpm - min_rpm, max_rpm - nc_rpm) / max_rpm
    return inside, "inside"


@dataclass
class Margin:
    speed_rpm: float
    amplification_factor: float | None
    separation_margin_pct: float
    required_margin_pct: float
    where: str

    @property
    def passed(self) -> bool:
        return self.required_margin_pct == 0.0 or (self.where != "inside" and
                                                    self.separation_margin_pct >= self.required_margin_pct)


def margin(nc_rpm: float, af: float | None, min_rpm: float, max_rpm: float) -> Margin:
    """A critical's margin against the operating range and what API 617 requires of it."""
    sm, where = separation_margin_pct(nc_rpm, min_rpm, max_rpm)
    if where == "inside":
        req = 0.0 if af is not None and af < AF_NO_MARGIN else required_margin_pct(af, True)
    else:
        req = required_margin_pct(af, where == "below")
    return Margin(nc_rpm, af, sm, req, where)


def api_unbalance_kg_m(load_kg: float, max_rpm: float) -> float:
    """Ur = 6350 W / N in g mm, returned in kg m (1 g mm = 1e-6 kg m)."""
    return 6350.0 * load_kg / max_rpm * 1e-6


UNBALANCE_MULTIPLE = 2.0     # the analysis applies 2 Ur (API 617 8th ed. 4.8.2.7; 7th ed. 2.6.2.7)


def analysis_unbalance_kg_m(load_kg: float, max_rpm: float) -> float:
    """The unbalance of the unbalance response analysis: 2 Ur (docs/report.md), kg m."""
    return UNBALANCE_MULTIPLE * api_unbalance_kg_m(load_kg, max_rpm)


def vibration_limit_m(max_rpm: float) -> float:
    """Avl = min(25.4, 25.4 sqrt(12000 / N)) um peak-to-peak, in m."""
    return 25.4e-6 * min(1.0, float(np.sqrt(12000.0 / max_rpm)))


def scale_factor(avl_m: float, a1_m: float) -> float:
    """Scc = Avl / A1 bounded to [1, 6] (no amplitude: 6)."""
    if not a1_m > 0:
        return SCC_MAX
    return float(min(SCC_MAX, max(SCC_MIN, avl_m / a1_m)))


def mass_outboard_kg(rig, x_bearing: float, side: int, x_start: float = 0.0) -> float:
    """The rotor's mass outboard of a bearing at ``x_bearing`` (``side`` -1: towards the
    shaft's start, +1: towards its end): shaft sections by their geometry and the disks
    beyond the bearing, the overhung mass API 617 bases an overhung mode's unbalance on."""
    out, x = 0.0, float(x_start)
    for sec in rig.shaft:
        a, b = x, x + sec.length
        lo, hi = (a, min(b, x_bearing)) if side < 0 else (max(a, x_bearing), b)
        if hi > lo:
            out += sec.material.rho * np.pi / 4 * (sec.od ** 2 - sec.id ** 2) * (hi - lo)
        x = b
    return out + float(sum(d.mass for d in rig.disks if (d.x - x_bearing) * side > 0))


def unbalance_weight_kg(rig, x_unbalance: float, total_kg: float, x_start: float = 0.0) -> tuple[float, str]:
    """``(W, basis)`` of Ur for a mode whose largest deflection is at ``x_unbalance``: the
    overhung mass when that is outboard of the end bearings (API 617: "for bending modes
    where the maximum deflection occurs at the shaft ends, the overhung mass"), else the
    sum of the journal loads, the rotor's mass."""
    xs = [float(b.x) for b in rig.bearings]
    if xs and x_unbalance < min(xs):
        return mass_outboard_kg(rig, min(xs), -1, x_start), f"overhung mass outboard of x = {min(xs):g} m"
    if xs and x_unbalance > max(xs):
        return mass_outboard_kg(rig, max(xs), +1, x_start), f"overhung mass outboard of x = {max(xs):g} m"
    return total_kg, "the rotor's mass (sum of the journal loads)"


# -- statics ------------------------------------------------------------------------------------
def _shaft_y(plant) -> np.ndarray:
    """Free-DOF vector of a unit rigid translation of the shaft in y (housings at rest)."""
    _, y = plant.structure.node_translations()
    e = np.zeros(plant.n_free)
    e[y[y >= 0]] = 1.0
    return e


def total_mass_kg(plant) -> float:
    """The rotor's translating mass, e^T M e for a unit rigid translation (shaft and disks)."""
    M = band_to_sparse(plant.mats.M, plant.mats.bw)
    e = _shaft_y(plant)
    return float(e @ (M @ e))


def bearing_static_loads_kg(plant) -> dict:
    """Each bearing's share of the rotor's weight (kg, signed), gravity along -y: the statics of
    :func:`rotorsim.fe.statics.static_solution` (the structure at rest), each bearing's vertical
    load.

    Positive: the bearing holds the shaft up (carries weight); negative: it holds the shaft
    down (an overhung rotor's far bearing, by the lever rule).  On a rotor held by its
    bearings alone the loads sum to its weight (:func:`total_mass_kg`)."""
    from ..fe.statics import static_solution

    if not plant.bearing_names:     # levitated (magnetic bearings) or on ideal supports only
        return {}
    st = plant.structure
    loads = static_solution(st.layout, st.elements, 0.0, gravity=(0.0, -GRAVITY), source=plant.source).bearing_loads
    # bearing_loads: the force the journal puts on the bearing (down, -y, when it carries weight)
    return {name: float(-loads[name][1] / GRAVITY) for name in plant.bearing_names}


UNLOADED_FRACTION = 0.01    # of the rotor's weight: below it a bearing counts as unloaded


def load_flags(loads_kg: dict, total_kg: float) -> dict:
    """``{bearing: why}`` for each bearing an engineer should look at: one that holds the
    shaft down (negative load) or carries under 1 % of the rotor's weight (unloaded: a
    fluid-film bearing's coefficients, which depend on its load, are then doubtful, and a
    rolling element bearing may skid)."""
    out = {}
    for name, w in loads_kg.items():
        if w < -UNLOADED_FRACTION * total_kg:
            out[name] = f"negatively loaded ({w:.4g} kg): it holds the shaft down"
        elif abs(w) <= UNLOADED_FRACTION * total_kg:
            out[name] = f"unloaded ({w:.4g} kg, under 1 % of the rotor's {total_kg:.4g} kg)"
    return out
