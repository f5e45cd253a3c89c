"""The short-bearing film force by quadrature, for tests: an independent computation of
what rotorsim.bearings.short gives in closed form.

Short-bearing pressure (Ocvirk; Friswell et al. 2010 section 5.5.2), fixed frame, theta
from x, journal at (x, y) moving at (vx, vy), spin omega counterclockwise:
h = C - x cos(theta) - y sin(theta), G = (omega/2) dh/dtheta + dh/dt,
p = 6 mu G / h^3 (z^2 - L^2/4) where positive (the pi-film), zero elsewhere.
"""
import numpy as np
from scipy.optimize import brentq

NODES, WEIGHTS = np.polynomial.legendre.leggauss(600)


def film_force(mu, L, R, C, omega, x, y, vx=0.0, vy=0.0):
    """Force on the journal (N), by Gauss-Legendre quadrature over where p > 0."""
    a, b = omega / 2 * x - vy, -omega / 2 * y - vx      # G = a sin(theta) + b cos(theta)
    delta = np.arctan2(b, a)
    lo, hi = np.pi - delta, 2 * np.pi - delta            # where G < 0, i.e. p > 0
    th = 0.5 * (hi - lo) * NODES + 0.5 * (hi + lo)
    wq = 0.5 * (hi - lo) * WEIGHTS
    h = C - x * np.cos(th) - y * np.sin(th)
    G = a * np.sin(th) + b * np.cos(th)
    common = mu * L ** 3 * R * G / h ** 3 * wq
    return np.array([np.sum(common * np.cos(th)), np.sum(common * np.sin(th))])


def short_coefficients(mu, L, R, C, omega, weight):
    """K, C (2 x 2, force on the bearing per journal motion) of a short bearing carrying
    ``weight`` N downward (-y): equilibrium by Friswell's load relation (eq. 5.69) and
    tan(phi) = pi sqrt(1 - e^2) / (4 e); coefficients by central differences of the force."""
    def load(e):
        return mu * omega * 2 * R * L ** 3 / (8 * C ** 2) * e * np.sqrt(16 * e ** 2 + np.pi ** 2 * (1 - e ** 2)) / (1 - e ** 2) ** 2
    e = brentq(lambda e: load(e) - weight, 1e-12, 0.999999, xtol=1e-15)
    phi = np.arctan(np.pi * np.sqrt(1 - e ** 2) / (4 * e))
    x, y = C * e * np.sin(phi), -C * e * np.cos(phi)     # below the centre, toward +x (the rotation)
    hq, hv = 1e-5 * C, 1e-5 * C * omega
    K, D = np.empty((2, 2)), np.empty((2, 2))
    for j in range(2):
        d = np.eye(2)[j]
        K[:, j] = -(film_force(mu, L, R, C, omega, x + hq * d[0], y + hq * d[1]) -
                    film_force(mu, L, R, C, omega, x - hq * d[0], y - hq * d[1])) / (2 * hq)
        D[:, j] = -(film_force(mu, L, R, C, omega, x, y, *(hv * d)) -
                    film_force(mu, L, R, C, omega, x, y, *(-hv * d))) / (2 * hv)
    return K, D, e
