"""The short plain journal bearing (Ocvirk, pi-film): closed forms.

Reynolds' equation without its circumferential pressure flow (valid for L/D small),
``d/dz (h^3 / 12 mu  dp/dz) = (W / 2) dh/dtheta + dh/dt``, integrates to
``p = 6 mu G / h^3 (z^2 - L^2 / 4)``; the film carries pressure where it is positive
(the pi-film; negative pressure is set to zero).  In the frame of the line of
centres (angle ``a`` from it, ``h = C (1 - e cos a)``), with the integrals over the
pressurized half ``a in (pi, 2 pi)`` (Booker's, worked out in docs/bearings.md)

    J11 = -2 e / (1 - e^2)^2,   J20 = pi / (2 (1 - e^2)^(3/2)),
    J02 = pi (1 + 2 e^2) / (2 (1 - e^2)^(5/2)),

the film force on the journal is, ``A = mu R L^3 / C^2``,

    F_r = A [e (W/2 - psi') J11 - e' J02],   F_t = A [e (W/2 - psi') J20 - e' J11]

which gives the classical load (Friswell et al. 2010, eq. 5.69; Childs 1993, ch. 3)
``W = mu W R L^3 / (4 C^2)  e sqrt(16 e^2 + pi^2 (1 - e^2)) / (1 - e^2)^2``, the attitude
``tan phi = pi sqrt(1 - e^2) / (4 e)``, and by differentiation the eight stiffness
and damping coefficients in closed form (the damping is symmetric).  The spin is
counterclockwise in the x-y plane (x toward y), as everywhere in rotorsim.
"""
from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from .film import RPM, FilmState, Geometry, rotation

MAX_ECCENTRICITY = 0.99   # beyond it the film is thinner than 1 % of the clearance


def integrals(e: float) -> tuple[float, float, float]:
    """``J11, J20, J02`` over the pi-film at eccentricity ratio ``e``."""
    s = 1.0 - e * e
    return -2.0 * e / s ** 2, np.pi / (2.0 * s ** 1.5), np.pi * (1.0 + 2.0 * e * e) / (2.0 * s ** 2.5)


def load_capacity(geom: Geometry, e: float, omega: float) -> float:
    """|film force| (N) at eccentricity ratio ``e`` and spin ``omega`` (rad/s)."""
    return (geom.viscosity * omega * geom.radius * geom.length ** 3 / (4.0 * geom.clearance ** 2)
            * e * np.sqrt(16.0 * e * e + np.pi ** 2 * (1.0 - e * e)) / (1.0 - e * e) ** 2)


def eccentricity_for(geom: Geometry, load_n: float, omega: float) -> float:
    """The eccentricity ratio at which the film carries ``load_n`` (ValueError beyond
    ``MAX_ECCENTRICITY``)."""
    if load_capacity(geom, MAX_ECCENTRICITY, omega) < load_n:
        raise ValueError(f"the film cannot carry {load_n:.6g} N at {omega / RPM:.6g} rpm "
                         f"(eccentricity ratio > {MAX_ECCENTRICITY})")
    return brentq(lambda e: load_capacity(geom, e, omega) - load_n, 0.0, MAX_ECCENTRICITY, xtol=1e-15, rtol=1e-15)


def polar_coefficients(geom: Geometry, e: float, omega: float) -> tuple[np.ndarray, np.ndarray, float, float]:
    """Stiffness and damping in the (radial, tangential) frame of the line of centres
    (force on the bearing per motion along e_r, e_t), and the static F_r, F_t on the journal."""
    A = geom.viscosity * geom.radius * geom.length ** 3 / geom.clearance ** 2
    J11, J20, J02 = integrals(e)
    s = 1.0 - e * e
    Fr, Ft = A * e * omega / 2 * J11, A * e * omega / 2 * J20
    dFr = A * omega / 2 * (-4.0 * e * (1.0 + e * e) / s ** 3)          # d(e J11)/de
    dFt = A * omega / 2 * (np.pi / 2 * (1.0 + 2.0 * e * e) / s ** 2.5)  # d(e J20)/de
    c = geom.clearance
    # F_cart = R(psi) F_polar: its derivatives by (e, psi) are R [[dFr, -Ft], [dFt, Fr]];
    # (e, psi) by the motion along (e_r, e_t): diag(1, 1/e) / C
    K = -np.array([[dFr, -Ft / e], [dFt, Fr / e]]) / c
    D = A / c * np.array([[J02, J11], [J11, J20]])
    return K, D, Fr, Ft


def solve(geom: Geometry, speed_rpm: float, load) -> FilmState:
    """The short bearing at ``speed_rpm`` under ``load`` (N, (x, y): the force the journal
    puts on the bearing)."""
    load = np.asarray(load, float)
    w = float(np.hypot(*load))
    omega = speed_rpm * RPM
    if not (w > 0.0 and omega > 0.0):
        raise ValueError("a plain journal bearing needs a load and a speed > 0")
    e = eccentricity_for(geom, w, omega)
    Kp, Dp, Fr, Ft = polar_coefficients(geom, e, omega)
    # the film force on the journal balances the load: its angle psi + atan2(Ft, Fr) is -load's
    psi = np.arctan2(-load[1], -load[0]) - np.arctan2(Ft, Fr)
    R = rotation(psi)
    K, D = R @ Kp @ R.T, R @ Dp @ R.T
    phi = np.arctan2(Ft, -Fr)          # attitude angle, from the load line toward rotation
    c, mu, L, r = geom.clearance, geom.viscosity, geom.length, geom.radius
    cm = (-1.0 + np.sqrt(1.0 + 24.0 * e * e)) / (4.0 * e)      # where dp/da = 0 (Ocvirk)
    pmax = 3.0 * mu * omega * L ** 2 * e / (4.0 * c ** 2) * np.sqrt(1.0 - cm * cm) / (1.0 - e * cm) ** 3
    # Couette shear over the whole clearance plus the pressure-flow torque e W sin(phi) / 2
    torque = 2.0 * np.pi * mu * omega * r ** 3 * L / (c * np.sqrt(1.0 - e * e)) + c * e * w * np.sin(phi) / 2.0
    return FilmState(speed_rpm=float(speed_rpm), load=load, eccentricity_ratio=float(e),
                     attitude_angle_deg=float(np.degrees(phi)),
                     position=c * e * np.array([np.cos(psi), np.sin(psi)]),
                     sommerfeld=geom.sommerfeld(speed_rpm, w), min_film_m=c * (1.0 - e),
                     max_pressure_pa=float(pmax), power_loss_w=float(torque * omega),
                     flow_m3_per_s=float(e * omega * r * c * L), K=K, C=D, iterations=0, residual=0.0)
