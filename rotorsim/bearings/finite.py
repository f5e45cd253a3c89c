"""The finite-length plain journal bearing: static equilibrium by Newton's method and
the eight coefficients by perturbation, on :mod:`rotorsim.bearings.reynolds`.

A converged solve or a refusal: the equilibrium is accepted when the film force
balances the load to ``tolerance`` (relative) and every pressure solve has converged;
otherwise :class:`ValueError` says what did not converge.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import short
from .film import RPM, FilmState, Geometry
from .reynolds import Grid, forces, optimal_omega, psor, stencil

DEFAULT_GRID = (180, 10)       # nodes round the film, intervals mid-plane -> edge
DEFAULT_TOLERANCE = 1e-8       # equilibrium: |film force + load| / |load|
PRESSURE_TOLERANCE = 1e-10     # pressure solves: relative change of a sweep
MAX_SWEEPS = 200_000
MAX_NEWTON = 60
MAX_ECCENTRICITY = 0.99
STEP = 1e-5                    # Newton's first Jacobian: perturbation, of C
# the coefficients' central differences, of C in position and of C W in velocity: large
# enough to span the film's rupture moving over the grid (a step of 1e-5 sees the
# pressure with its cavitated nodes frozen, 1.5 % off on the default grid), small enough
# for the differences' own error (< 1e-4)
COEFF_STEP = 5e-3
COEFF_PRESSURE_TOLERANCE = 1e-7   # their pressure solves: an error of 1e-7 / COEFF_STEP = 2e-5


@dataclass
class _Solver:
    grid: Grid
    omega_sor: float
    P: np.ndarray
    sweeps: int = 0
    start: np.ndarray | None = None     # where a kept-apart solve starts (else P)

    def force(self, X, Y, Vx=0.0, Vy=0.0, keep=True, tol=PRESSURE_TOLERANCE):
        P = self.P if keep else (self.P if self.start is None else self.start).copy()
        used, change = psor(P, *stencil(self.grid, X, Y, Vx, Vy), self.omega_sor, tol, MAX_SWEEPS)
        self.sweeps += used
        if not change < tol:
            raise ValueError(f"the film pressure did not converge in {MAX_SWEEPS} sweeps "
                             f"(relative change {change:.3g}; eccentricity {np.hypot(X, Y):.4g})")
        return forces(self.grid, P), P


def _start(geom, speed_rpm, load):
    """The short-bearing equilibrium, a good first guess (clipped inside the clearance)."""
    try:
        u = short.solve(geom, speed_rpm, load).position / geom.clearance
    except ValueError:
        w = np.asarray(load, float) / np.hypot(*load)
        u = 0.9 * np.array([[np.cos(0.7), -np.sin(0.7)], [np.sin(0.7), np.cos(0.7)]]) @ w
    r = np.hypot(*u)
    return u * min(1.0, 0.9 / r) if r > 0 else u


def solve(geom: Geometry, speed_rpm: float, load, grid=DEFAULT_GRID, tolerance=DEFAULT_TOLERANCE,
          previous: FilmState | None = None, _solver=None, guess=None) -> FilmState:
    """The finite bearing at ``speed_rpm`` under ``load`` (N, the force on the bearing).

    ``previous``: the state at a nearby speed (of a table), to start Newton from its
    journal position (or from ``guess``, m) with its stiffness as the first Jacobian.
    """
    load = np.asarray(load, float)
    w = float(np.hypot(*load))
    omega = speed_rpm * RPM
    if not (w > 0.0 and omega > 0.0):
        raise ValueError("a plain journal bearing needs a load and a speed > 0")
    g = Grid(int(grid[0]), int(grid[1]), geom.length / geom.diameter)
    scale = geom.viscosity * omega * geom.radius ** 4 / geom.clearance ** 2    # N per unit dimensionless force
    target = -load / scale
    sol = _solver if _solver is not None else _Solver(g, optimal_omega(g), np.zeros((g.m, g.n + 1)))
    if previous is not None:
        u = (previous.position if guess is None else np.asarray(guess, float)) / geom.clearance
        J = -previous.K * geom.clearance / scale
    else:
        u = _start(geom, speed_rpm, load)
        J = None
    f, _ = sol.force(*u)
    res = np.hypot(*(f - target)) / np.hypot(*target)
    if J is None and res > tolerance:
        J = np.empty((2, 2))
        for j in range(2):
            J[:, j] = (sol.force(*(u + STEP * np.eye(2)[j]), keep=False)[0] - f) / STEP
    it = 0
    while res > tolerance:       # Newton with Broyden's updates of the Jacobian, damped
        if it >= MAX_NEWTON:
            raise ValueError(f"the equilibrium did not converge in {MAX_NEWTON} Newton steps "
                             f"(residual {res:.3g} of the load)")
        it += 1
        step = np.linalg.solve(J, target - f)
        lam = 1.0
        while np.hypot(*(u + lam * step)) >= MAX_ECCENTRICITY:
            lam *= 0.5
            if lam < 1e-4:
                raise ValueError(f"the film cannot carry {w:.6g} N at {speed_rpm:.6g} rpm "
                                 f"(eccentricity ratio -> {MAX_ECCENTRICITY})")
        s = lam * step
        ft, _ = sol.force(*(u + s))
        J = J + np.outer(ft - f - J @ s, s) / (s @ s)
        u, f = u + s, ft
        res = np.hypot(*(f - target)) / np.hypot(*target)
    K, C = _coefficients(sol, u, scale, geom, omega)
    return _state(geom, g, speed_rpm, load, u, sol.P.copy(), K, C, it, res)


def table(geom: Geometry, speeds_rpm, loads, grid=DEFAULT_GRID, tolerance=DEFAULT_TOLERANCE) -> list:
    """:func:`solve` at every speed (ascending), each started from the one before."""
    g = Grid(int(grid[0]), int(grid[1]), geom.length / geom.diameter)
    sol = _Solver(g, optimal_omega(g), np.zeros((g.m, g.n + 1)))
    out, prev = [], None
    for s, w in zip(speeds_rpm, loads):
        guess = None
        if len(out) >= 2 and np.array_equal(out[-1].load, out[-2].load):
            # the journal's path over speed is smooth: extrapolate from the last two
            a, b = out[-2], out[-1]
            t = (float(s) - b.speed_rpm) / (b.speed_rpm - a.speed_rpm)
            guess = b.position + t * (b.position - a.position)
            if np.hypot(*guess) >= MAX_ECCENTRICITY * geom.clearance:
                guess = None
        prev = solve(geom, float(s), w, grid, tolerance, previous=prev, _solver=sol, guess=guess)
        out.append(prev)
    return out


def _coefficients(sol, u, scale, geom, omega):
    K = np.empty((2, 2))
    C = np.empty((2, 2))
    for j in range(2):
        d = np.zeros(2)
        h = min(COEFF_STEP, 0.25 * (MAX_ECCENTRICITY - np.hypot(*u)))
        d[j] = h
        f = []
        for plus, minus in (((*(u + d), 0.0, 0.0), (*(u - d), 0.0, 0.0)), ((*u, *d), (*u, *(-d)))):
            fp, Pp = sol.force(*plus, keep=False, tol=COEFF_PRESSURE_TOLERANCE)
            # the minus side starts from the plus side reflected about the equilibrium
            # (its error then O(h^2), not O(h): a third fewer sweeps)
            sol.start = np.maximum(2.0 * sol.P - Pp, 0.0)
            f += [fp, sol.force(*minus, keep=False, tol=COEFF_PRESSURE_TOLERANCE)[0]]
            sol.start = None
        K[:, j] = -(f[0] - f[1]) / (2 * h)
        C[:, j] = -(f[2] - f[3]) / (2 * h)
    return K * scale / geom.clearance, C * scale / (geom.clearance * omega)


def _state(geom, g, speed_rpm, load, u, P, K, C, it, res) -> FilmState:
    mu, r, c = geom.viscosity, geom.radius, geom.clearance
    omega = speed_rpm * RPM
    e = float(np.hypot(*u))
    phi = np.degrees(np.arctan2(u[1], u[0]) - np.arctan2(load[1], load[0]))
    phi = (phi + 180.0) % 360.0 - 180.0
    th = g.theta
    H = 1.0 - u[0] * np.cos(th) - u[1] * np.sin(th)
    wz = np.full(g.n + 1, g.dz)
    wz[0] = wz[-1] = 0.5 * g.dz
    dP = (np.roll(P, -1, axis=0) - np.roll(P, 1, axis=0)) / (2 * g.dtheta)
    # journal shear: Couette over the whole clearance (the cavitated film too) + pressure flow
    shear = (1.0 / H[:, None] + 0.5 * H[:, None] * dP) * wz[None, :]
    torque = mu * omega * r ** 4 / c * 2.0 * g.dtheta * shear.sum()
    # side leakage out of both edges, -h^3/(12 mu) dp/dz there (one-sided, second order)
    dPz = (-4.0 * P[:, -2] + P[:, -3]) / (2 * g.dz) if g.n >= 2 else -P[:, -2] / g.dz
    flow = -c * omega * r ** 2 / 6.0 * g.dtheta * np.sum(H ** 3 * dPz)
    return FilmState(speed_rpm=float(speed_rpm), load=load, eccentricity_ratio=e, attitude_angle_deg=float(phi),
                     position=u * c, sommerfeld=geom.sommerfeld(speed_rpm, float(np.hypot(*load))),
                     min_film_m=c * (1.0 - e), max_pressure_pa=float(P.max() * mu * omega * r ** 2 / c ** 2),
                     power_loss_w=float(torque * omega), flow_m3_per_s=float(flow), K=K, C=C,
                     iterations=it, residual=float(res))
