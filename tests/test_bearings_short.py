"""The short-bearing closed forms against an independent computation: the film force
integrated numerically from the short-bearing pressure (pi-film: the positive part of
p = 6 mu G / h^3 (z^2 - L^2/4), Ocvirk; Friswell et al. 2010 section 5.5.2), and the
coefficients by central differences of that force in x, y and their velocities."""
import numpy as np
import pytest

from rotorsim.bearings.film import RPM, Geometry
from rotorsim.bearings.short import solve

GEOM = Geometry(diameter=0.05, length=0.01, clearance=5.0e-5, viscosity=0.02)
NODES, WEIGHTS = np.polynomial.legendre.leggauss(600)


def film_force(g, omega, x, y, vx=0.0, vy=0.0):
    """Force on the journal (fixed frame, theta from x), by quadrature over where p > 0."""
    a, b = omega / 2 * x - vy, -omega / 2 * y - vx      # G = a sin(theta) + b cos(theta)
    delta = np.arctan2(b, a)
    lo, hi = np.pi - delta, 2 * np.pi - delta            # where G < 0, i.e. p > 0
    th = 0.5 * (hi - lo) * NODES + 0.5 * (hi + lo)
    wq = 0.5 * (hi - lo) * WEIGHTS
    h = g.clearance - x * np.cos(th) - y * np.sin(th)
    G = a * np.sin(th) + b * np.cos(th)
    common = g.viscosity * g.length ** 3 * g.radius * G / h ** 3 * wq
    return np.array([np.sum(common * np.cos(th)), np.sum(common * np.sin(th))])


def friswell_load(g, e, omega):
    """Friswell et al. (2010) eq. 5.69 rearranged: the load the short film carries."""
    return (g.viscosity * omega * g.diameter * g.length ** 3 / (8 * g.clearance ** 2)
            * e * np.sqrt(16 * e ** 2 + np.pi ** 2 * (1 - e ** 2)) / (1 - e ** 2) ** 2)


@pytest.mark.parametrize("load", [(0.0, -20.0), (0.0, -150.0), (0.0, -900.0), (60.0, -40.0), (0.0, -4000.0)])
def test_equilibrium_and_coefficients_against_the_integrated_film(load):
    speed = 3000.0
    omega = speed * RPM
    st = solve(GEOM, speed, load)
    e = st.eccentricity_ratio
    assert 0.05 < e < 0.95
    w = np.hypot(*load)
    assert friswell_load(GEOM, e, omega) == pytest.approx(w, rel=1e-10)
    assert np.tan(np.radians(st.attitude_angle_deg)) == pytest.approx(np.pi * np.sqrt(1 - e ** 2) / (4 * e), rel=1e-10)
    x, y = st.position
    # the film force on the journal balances the load it puts on the bearing
    np.testing.assert_allclose(film_force(GEOM, omega, x, y), -np.asarray(load), rtol=0, atol=1e-9 * w)
    # the journal sits off the load line toward the rotation (counterclockwise)
    assert load[0] * y - load[1] * x > 0
    hq = 1e-5 * GEOM.clearance
    hv = hq * omega
    K = np.empty((2, 2))
    C = np.empty((2, 2))
    for j in range(2):
        dq = np.eye(2)[j]
        K[:, j] = -(film_force(GEOM, omega, *(st.position + hq * dq)) -
                    film_force(GEOM, omega, *(st.position - hq * dq))) / (2 * hq)
        C[:, j] = -(film_force(GEOM, omega, x, y, *(hv * dq)) - film_force(GEOM, omega, x, y, *(-hv * dq))) / (2 * hv)
    np.testing.assert_allclose(st.K, K, rtol=0, atol=1e-6 * np.abs(K).max())
    np.testing.assert_allclose(st.C, C, rtol=0, atol=1e-6 * np.abs(C).max())


def test_side_flow_and_min_film():
    st = solve(GEOM, 6000.0, (0.0, -500.0))
    e = st.eccentricity_ratio
    # side leakage of the short film: e W R C L (the inflow dh/dt + W/2 dh/dtheta over the pi-film)
    assert st.flow_m3_per_s == pytest.approx(e * 6000 * RPM * GEOM.radius * GEOM.clearance * GEOM.length, rel=1e-12)
    assert st.min_film_m == pytest.approx(GEOM.clearance * (1 - e), rel=1e-12)
    # max pressure: the z = 0 pressure maximized by brute force over the film
    th = np.linspace(np.pi, 2 * np.pi, 200001)
    p = -3 * GEOM.viscosity * 6000 * RPM * GEOM.length ** 2 * e / (4 * GEOM.clearance ** 2) * np.sin(th) / (1 - e * np.cos(th)) ** 3
    assert st.max_pressure_pa == pytest.approx(p.max(), rel=1e-8)


def test_a_load_the_film_cannot_carry_is_refused():
    with pytest.raises(ValueError, match="cannot carry"):
        solve(GEOM, 100.0, (0.0, -1.0e6))
    with pytest.raises(ValueError, match="needs a load"):
        solve(GEOM, 3000.0, (0.0, 0.0))
