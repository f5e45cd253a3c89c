"""What a search that found nothing feasible did reach: each constraint's best value seen.

A tune (:mod:`rotorsim.study.tune`) whose evaluations all break a constraint has no
answer, and the least-violation point differential evolution ends on is no rig to
use.  What the engineer needs instead is how far the box is from the constraints:
for each constraint the best value any evaluated case reached (the attainable floor
or ceiling, as far as the search saw), by how much that falls short of the bound,
the constraint closest to being met (the least shortfall relative to its bound),
and, for a damping constraint, which pole limits it: the least damped pole of
every evaluated case (a ``stability`` compute's ``least_damped_frequency_hz`` and
``_speed_rpm``), named as one mode when the tuned keys never moved it.
"""
from __future__ import annotations

import re

import numpy as np

from .spec import constraint_number

_DAMPING = re.compile(r"^(stability(?:_[0-9]+)?)\.least_damping_ratio$")
#: least damped frequencies of the evaluated cases within this fraction of each other are one mode
SAME_MODE = 0.02


def constraint_reach(rows: list, constraints, keys) -> list[dict]:
    """For each ``(column, op, bound)``: the best value over the ok rows and where, the shortfall.

    ``best_seen`` is the largest value for ``>=`` (the least for ``<=``) of the rows the
    constraint can be judged on (None when there is none, or when it is an empty margin
    column: infinite); ``met_by_some``: some case meets this constraint on its own;
    ``short_by`` how far the best value is from the bound (positive: short), ``relative``
    that over ``|bound|`` (None for a zero bound); ``at`` the tuned values of that case;
    ``limited_by`` names the least damped pole for a damping constraint.
    """
    out = []
    for column, op, bound in constraints:
        seen = [(v, r) for r in rows if (v := constraint_number(r, column)) is not None]
        entry = {"column": column, "op": op, "bound": bound, "best_seen": None, "met_by_some": False,
                 "short_by": None, "relative": None, "at": None, "limited_by": None}
        if seen:
            value, row = (max if op == ">=" else min)(seen, key=lambda vr: vr[0])
            short = bound - value if op == ">=" else value - bound
            entry.update(met_by_some=bool(short <= 0), at={k: row.get(k) for k in keys},
                         limited_by=_limiting_pole(column, row, rows))
            if np.isfinite(value):
                entry.update(best_seen=float(value), short_by=float(short),
                             relative=float(short / abs(bound)) if bound else None)
        out.append(entry)
    return out


def _limiting_pole(column: str, best_row: dict, rows: list) -> str | None:
    """The pole (or frequency and speed) that holds a constrained column at its best value seen."""
    m = _DAMPING.match(column)
    if m is None:
        return _margin_where(column, best_row)
    prefix = m.group(1)
    f, s = best_row.get(f"{prefix}.least_damped_frequency_hz"), best_row.get(f"{prefix}.least_damped_speed_rpm")
    if not isinstance(f, (int, float)):
        return None
    where = f"the {f:.4g} Hz pole at {s:.6g} rpm" if isinstance(s, (int, float)) else f"the {f:.4g} Hz pole"
    every = np.array([r[f"{prefix}.least_damped_frequency_hz"] for r in rows if r.get("status") == "ok" and
                      isinstance(r.get(f"{prefix}.least_damped_frequency_hz"), (int, float))])
    same = int(np.sum(np.abs(every - f) <= SAME_MODE * f))
    if every.size > 1 and same == every.size:
        return (f"{where}: the least damped pole of all {every.size} ok cases is this mode "
                f"({every.min():.4g}..{every.max():.4g} Hz), which the tuned keys do not move")
    return f"{where} (the least damped pole of {same} of the {every.size} ok cases)"


def _margin_where(column: str, row: dict) -> str | None:
    m = re.match(r"^(margins(?:_[0-9]+)?)\.(sensitivity_peak|gain_margin_db|phase_margin_deg|delay_margin_s)$",
                 column)
    if m is None:
        return None
    prefix, what = m.groups()
    if what == "sensitivity_peak":
        f, s = row.get(f"{prefix}.sensitivity_peak_hz"), row.get(f"{prefix}.sensitivity_peak_speed_rpm")
        return f"the sensitivity peak at {f:.4g} Hz, {s:.6g} rpm" if isinstance(f, float) and \
            isinstance(s, float) else None
    s = row.get(f"{prefix}.{what.rsplit('_', 1)[0]}_speed_rpm")
    return f"the crossover at {s:.6g} rpm" if isinstance(s, float) else None


def closest(reach: list[dict]) -> dict | None:
    """The unmet constraint with the least relative shortfall (the least absolute one among
    zero bounds; None when each constraint is met by some case)."""
    unmet = [e for e in reach if not e["met_by_some"]]
    if not unmet:
        return None
    return min(unmet, key=lambda e: (e["short_by"] is None, e["relative"] is None,
                                     e["relative"] if e["relative"] is not None else e["short_by"] or 0.0))


def infeasible_lines(reach: list[dict]) -> list[str]:
    """The summary's lines of a search with no feasible case."""
    lines = ["  no evaluated case meets the constraints (exit status 3: searched, nothing feasible);"
             " best value seen of each constrained column:"]
    for e in reach:
        rule = f"{e['column']} {e['op']} {e['bound']:g}"
        if e["at"] is None:
            lines.append(f"    {rule}: no evaluated case has a value (every case failed or left it empty)")
            continue
        where = ", ".join(f"{k} = {v:.6g}" if isinstance(v, float) else f"{k} = {v}" for k, v in e["at"].items())
        best = "no crossover (infinite)" if e["best_seen"] is None else f"{e['best_seen']:.6g}"
        state = "met by some case on its own" if e["met_by_some"] else f"short by {e['short_by']:.4g}"
        lines.append(f"    {rule}: best {best} ({state}) at {where}")
        if e["limited_by"]:
            lines.append(f"      limited by {e['limited_by']}")
    near = closest(reach)
    if near is None:
        lines.append("  each constraint is met by some case, but no case meets all of them at once")
    elif near["short_by"] is not None:
        share = f" ({100 * near['relative']:.3g} % of the bound)" if near["relative"] is not None else ""
        lines.append(f"  closest: {near['column']} {near['op']} {near['bound']:g}, short by "
                     f"{near['short_by']:.4g}{share}")
    return lines
