"""Rotor statics: the deflection and bearing loads under gravity and given forces.

``K(W) q = F``: ``K`` the rotor's stiffness at spin speed ``W`` (each bearing's
static stiffness from its model, ideal supports removed, ``W Kc`` included), ``F``
the weight of every structural mass (the consistent load ``M_s r_g``, ``r_g`` the
rigid translation by the gravity vector: shaft, disks, housings; bearing added mass
is not weight) and the given station forces.  The load a bearing carries is the force
the journal puts on it, ``K_b d`` with ``d`` the journal's motion relative to the
bearing (or its housing).  For a statically determinate rotor it is the lever rule
whatever the stiffness; on three or more bearings the stiffness decides the shares.

:func:`resolve_bearing_loads` is where load-dependent models (fluid films) get their
load: the statics and the bearings' operating points iterated to consistency.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import scipy.sparse.linalg as spla

from ..bearings.table import ConstantBearing
from ..errors import InputError, Problem
from .assembly import assemble, restrict_to_free

GRAVITY = 9.80665        # m/s^2, standard gravity, along -y
MAX_ITERATIONS = 40
LOAD_TOLERANCE = 1e-9    # relative change of the loads between two passes
ZERO_LOAD = 1e-9         # a bearing load below this fraction of the weight is none


@dataclass(frozen=True)
class StaticSolution:
    """Static deflection ``q`` (layout DOFs) and the load each bearing carries (N, x and y)."""

    speed_rpm: float
    q: np.ndarray
    bearing_loads: dict          # name -> (2,) force the journal puts on the bearing, N
    total_force: np.ndarray      # (2,) sum of the applied forces (weight + given), N

    def to_dict(self) -> dict:
        return {"speed_rpm": self.speed_rpm, "total_force_n": self.total_force.tolist(),
                "bearing_loads_n": {k: v.tolist() for k, v in self.bearing_loads.items()}}


def _is_bearing(e) -> bool:
    return hasattr(e, "model") and hasattr(e, "housed")


def gravity_force(layout, elements, gravity=(0.0, -GRAVITY)) -> np.ndarray:
    """The consistent weight ``M_s r_g`` of every structural mass (layout DOFs)."""
    mats = assemble(layout, [e for e in elements if not _is_bearing(e)])
    r = np.zeros(layout.n_dof)
    x, y = layout.translational_dofs()
    r[x], r[y] = gravity
    for h in layout.housing_dof.values():
        r[h], r[h + 1] = gravity
    return mats.to_sparse(mats.M) @ r


def _station_forces(layout, forces) -> np.ndarray:
    f = np.zeros(layout.n_dof)
    for x, fx, fy in forces:
        d = layout.node_dof_at(x)
        f[d] += fx
        f[d + 1] += fy
    return f


def _relative(layout, b) -> tuple[int, int | None]:
    return layout.node_dof_at(b.x), (layout.extra_dof[("housing", b.name)] if b.housed else None)


def _motion(q, a, h) -> np.ndarray:
    return q[a:a + 2] - (q[h:h + 2] if h is not None else 0.0)


def static_solution(layout, elements, speed_rpm: float = 0.0, forces=(), gravity=(0.0, -GRAVITY),
                    offsets=None, source: str = "") -> StaticSolution:
    """Deflection and bearing loads of ``elements`` on ``layout`` at ``speed_rpm``.

    ``forces``: ``(x, fx, fy)`` station forces (N).  ``offsets``: bearing name -> (2,)
    force added to the bearing's linear ``K_b d`` (a linearized nonlinear bearing
    ``f(d) = W0 + K_b (d - d0)`` has offset ``W0 - K_b d0``).
    """
    offsets = offsets or {}
    mats, free = restrict_to_free(assemble(layout, elements))
    K, _ = mats.stiffness_damping_at(float(speed_rpm))
    F = gravity_force(layout, elements, gravity) + _station_forces(layout, forces)
    bearings = [e for e in elements if _is_bearing(e)]
    for b in bearings:
        if b.name in offsets:   # the offset force acts on the bearing: minus on the journal
            a, h = _relative(layout, b)
            F[a:a + 2] -= offsets[b.name]
            if h is not None:
                F[h:h + 2] += offsets[b.name]
    A = mats.to_sparse(K).tocsc()
    try:
        with np.errstate(all="ignore"):
            lu = spla.splu(A)
            qf = lu.solve(F[free])
    except RuntimeError:
        qf = np.full(free.size, np.nan)
    # backward error of the solve: a singular K (a free rigid-body motion) shows as a huge one
    scale = abs(A).sum(axis=1).max() * np.abs(qf).max() + np.abs(F).max() if np.all(np.isfinite(qf)) else 0.0
    if not np.all(np.isfinite(qf)) or np.abs(A @ qf - F[free]).max() > 1e-9 * max(scale, 1e-300):
        raise InputError([Problem("bearings", [b.name for b in bearings],
                                  "bearings and supports that hold the rotor statically (its stiffness at "
                                  f"{speed_rpm:g} rpm is singular: a rigid-body motion is free)", source)])
    q = np.zeros(layout.n_dof)
    q[free] = qf
    loads = {}
    for b in bearings:
        a, h = _relative(layout, b)
        k = np.asarray(b.model.coefficients(float(speed_rpm)).K, float)
        loads[b.name] = k @ _motion(q, a, h) + np.asarray(offsets.get(b.name, np.zeros(2)), float)
    F_all = gravity_force(layout, elements, gravity) + _station_forces(layout, forces)
    x, y = layout.translational_dofs()
    hd = np.array([d for d in layout.housing_dof.values()], dtype=np.int64)
    total = np.array([F_all[np.concatenate([x, hd])].sum(), F_all[np.concatenate([y, hd + 1])].sum()])
    return StaticSolution(float(speed_rpm), q, loads, total)


def _provisional(elements, pending, stiffness) -> list:
    """``elements`` with each load-dependent bearing a linear spring ``stiffness[name]``."""
    return [replace(e, model=ConstantBearing(K=stiffness[e.name])) if _is_bearing(e) and e.name in pending else e
            for e in elements]


def _loads_at(layout, elements, speeds, forces, gravity, offsets_at, source):
    out = {}
    for k, s in enumerate(speeds):
        sol = static_solution(layout, elements, s, forces, gravity, offsets_at(k), source)
        for name, w in sol.bearing_loads.items():
            out.setdefault(name, np.zeros((len(speeds), 2)))[k] = w
    return out


def resolve_bearing_loads(layout, elements, forces=(), gravity=(0.0, -GRAVITY), source: str = "") -> list:
    """``elements`` with every load-dependent bearing model evaluated at its static load.

    The loads come from :func:`static_solution`.  When they do not depend on the
    bearings' stiffness (a statically determinate rotor: checked by solving with two
    different provisional stiffness sets) one pass is exact.  Otherwise the statics and
    the bearings' operating points are iterated to consistency, at each speed where
    the models tabulate: each bearing linearized at its operating point,
    ``f(d) = W + K_b (d - d_W)`` (``d_W`` the journal's static position under ``W``
    when the model gives it), the rotor solved, the loads updated, until they change by
    less than ``LOAD_TOLERANCE`` (refused after ``MAX_ITERATIONS`` passes).
    """
    pending = {e.name: e for e in elements if _is_bearing(e) and e.needs_load}
    if not pending:
        return list(elements)
    speeds = np.unique(np.concatenate([np.asarray(e.model.load_speeds_rpm, float) for e in pending.values()]))
    k0 = 1e8
    probes = []
    for scale in ((1.0, 1.0), (1.0, 3.0)):
        stiff = {n: np.diag(scale) * k0 * (1.0 + i) ** (scale[1] - 1.0) for i, n in enumerate(pending)}
        probes.append(static_solution(layout, _provisional(elements, pending, stiff), 0.0, forces, gravity,
                                      source=source).bearing_loads)
    scale_w = max(max(np.abs(w).max() for w in p.values()) for p in probes) or 1.0
    weight = np.hypot(*static_solution(layout, _provisional(elements, pending, {n: np.eye(2) * k0 for n in pending}),
                                       0.0, forces, gravity, source=source).total_force)
    for n, e in pending.items():   # a share of round-off is no load: refused, with why
        if np.hypot(*probes[0][n]) <= ZERO_LOAD * max(weight, scale_w):
            raise InputError([Problem(f"{e.key_path}.load", "static", "a bearing the rotor's statics load "
                                      f"(its share of the weight is {np.hypot(*probes[0][n]):.3g} N: with no load "
                                      "a plain journal bearing sits centred and is unstable at every speed, oil "
                                      "whip); move it, or give load: {x: N, y: N}", source)])
    determinate = all(np.abs(probes[0][n] - probes[1][n]).max() <= 1e-9 * scale_w for n in pending)
    loads = {n: np.tile(probes[0][n], (speeds.size, 1)) for n in pending}

    def resolved(loads):
        out = {}
        for n, e in pending.items():
            idx = np.searchsorted(speeds, np.asarray(e.model.load_speeds_rpm, float))
            out[n] = e.at_load(loads[n][idx])
        return out

    done = resolved(loads)
    if determinate:
        return [done.get(e.name, e) if _is_bearing(e) else e for e in elements]
    for _ in range(MAX_ITERATIONS):
        trial = [done.get(e.name, e) if _is_bearing(e) else e for e in elements]

        def offsets_at(k):
            out = {}
            for n, b in done.items():
                pos = getattr(b.model, "journal_positions", None)
                if pos is not None:
                    s = float(speeds[k])
                    at = b.model.table_speeds_rpm()
                    d = np.array([np.interp(s, at, np.asarray(pos, float)[:, i]) for i in range(2)])
                    out[n] = loads[n][k] - np.asarray(b.model.coefficients(s).K, float) @ d
            return out

        new = _loads_at(layout, trial, speeds, forces, gravity, offsets_at, source)
        change = max(np.abs(new[n] - loads[n]).max() for n in pending) / scale_w
        loads = {n: new[n] for n in pending}
        if change < LOAD_TOLERANCE:
            return trial
        done = resolved(loads)
    raise InputError([Problem("bearings", sorted(pending), "bearing loads that the statics and the bearings' "
                              f"operating points make consistent within {MAX_ITERATIONS} passes", source)])
