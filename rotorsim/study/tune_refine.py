"""The local refinement after a tune's global search: COBYQA from the best feasible case found.

Differential evolution finds the basin; closing the last percent with it costs many
generations, and where a constraint is active (a least-damping bound: the best gain
is as far as the bound lets it go) its members, scattered over the box, land on the
good side of the bound only by chance.  A trust-region method built for bounds and
nonlinear constraints does that part in tens of evaluations: scipy's ``COBYQA``
(quadratic models of the objective and the constraints from the points it evaluated,
no derivatives), started at the best feasible case of the search.

It works in the box scaled to the unit square (a gain and a damping coefficient are
decades apart) with the objective scaled by its value at the start and each
constraint by its bound, so that the trust radius and the tolerances mean the same
for every key.  Every point it asks for is a study case run through the tune's
evaluator (so on every engine; a point asked for twice runs once), and is one of
the search's evaluations.  The search's answer is then the best feasible case of
all of them, feasible by the constraints exactly as written (COBYQA's own iterates
may sit a tolerance outside a bound and are never taken as the best for it).
"""
from __future__ import annotations

import numpy as np

#: the scaled objective and constraint of a case that failed (a refused value, a
#: singular solve): finite, so the models stay finite, and far outside the bounds
_FAILED_OBJECTIVE = 1.0e3
_FAILED_CONSTRAINT = -1.0e3


class _Budget(Exception):
    """Raised inside the objective when the refinement has used its evaluations."""


def scaled_constraint(value, op: str, bound: float, scale: float) -> float:
    """``value op bound`` as a number, >= 0 when met, in units of ``scale``; an infinite
    value (a margin without a crossover) is a finite distance, so that the models stay finite."""
    if value is None:
        return _FAILED_CONSTRAINT
    return float(np.clip((value - bound if op == ">=" else bound - value) / scale,
                         _FAILED_CONSTRAINT, -_FAILED_CONSTRAINT))


def refine(rows_at, number, constraint_number, spec, x0, evaluations: int, radius: float = 0.05) -> int:
    """Run COBYQA from ``x0`` for at most ``evaluations`` new cases; returns how many it ran.

    Parameters
    ----------
    rows_at : callable
        ``rows_at(points)`` -> the rows of an (N, keys) array of rig values (each case
        run once: a point seen before is not run again).
    number, constraint_number : callable
        ``number(row, column)`` -> the objective column's float, or None (a failed case, no
        value); ``constraint_number`` the same for a constraint's column (+inf for a margin
        without a crossover).
    spec : TuneSpec
        The box (``vary``), ``minimize`` and ``subject_to``.
    x0 : sequence of float
        The start: the best feasible case of the global search.
    evaluations : int
        The most new cases the refinement may run.
    radius : float
        The first trust radius, as a fraction of the box (each key's range).

    Returns
    -------
    int
        The new cases run (the rows of every point are in ``rows_at``'s store).
    """
    from scipy.optimize import Bounds, NonlinearConstraint, minimize
    if evaluations <= 0:
        return 0
    low = np.array([b.low for b in spec.vary])
    span = np.array([b.high - b.low for b in spec.vary])
    x0 = np.asarray(x0, float)
    u0 = np.clip((x0 - low) / span, 0.0, 1.0)
    seen: dict = {}

    def row(u):
        key = tuple(np.clip(np.asarray(u, float), 0.0, 1.0))
        if key not in seen:
            if len(seen) >= evaluations + 1:      # the start is a case of the search, not a new one
                raise _Budget
            # the start exactly as the search ran it (low + u0 * span may differ in the last bit)
            x = x0 if key == tuple(u0) else low + np.asarray(key) * span
            seen[key] = rows_at(np.atleast_2d(x))[0]
        return seen[key]

    start = row(u0)
    f0 = number(start, spec.minimize)
    scale_f = abs(f0) if f0 else 1.0
    # a bound of 0 (a margin >= 0) has no scale of its own: the constraint's own units then
    scales = [abs(b) if b else 1.0 for _, _, b in spec.subject_to]

    def objective(u):
        v = number(row(u), spec.minimize)
        return _FAILED_OBJECTIVE if v is None else v / scale_f

    def constraints(u):
        r = row(u)
        ok = number(r, spec.minimize) is not None
        return np.array([scaled_constraint(constraint_number(r, c) if ok else None, op, b, s)
                         for (c, op, b), s in zip(spec.subject_to, scales)] or [0.0])

    con = [NonlinearConstraint(constraints, 0.0, np.inf)] if spec.subject_to else []
    try:
        minimize(objective, u0, method="COBYQA", bounds=Bounds(np.zeros(u0.size), np.ones(u0.size)),
                 constraints=con, options={"maxfev": evaluations + 1, "initial_tr_radius": radius,
                                           "final_tr_radius": 1e-4, "disp": False})
    except _Budget:
        pass
    return len(seen) - 1
