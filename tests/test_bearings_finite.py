"""The finite-length Reynolds solver: its pressure against an independent solve of the
same complementarity problem, against Raimondi & Boyd's finite-bearing table, against
the short bearing at small L/D and the long (Sommerfeld) bearing at large L/D, and its
grid convergence."""
import numpy as np
import pytest

from rotorsim.bearings import finite, short
from rotorsim.bearings.film import RPM, Geometry
from rotorsim.bearings.reynolds import Grid, forces, optimal_omega, psor, solve_active_set, stencil


def _pressure(grid, X, Y, Vx=0.0, Vy=0.0, project=True):
    P = np.zeros((grid.m, grid.n + 1))
    sweeps, change = psor(P, *stencil(grid, X, Y, Vx, Vy), optimal_omega(grid), 1e-13, 10 ** 6, project)
    assert change < 1e-13
    return P


@pytest.mark.parametrize("X, Y, Vx, Vy", [(0.3, -0.5, 0.0, 0.0), (0.0, -0.8, 0.05, -0.02), (0.1, 0.1, 0.0, 0.3)])
def test_psor_equals_the_active_set_solve(X, Y, Vx, Vy):
    grid = Grid(36, 8, 0.75)
    P = _pressure(grid, X, Y, Vx, Vy)
    Q = solve_active_set(grid, X, Y, Vx, Vy)
    assert np.abs(P - Q).max() <= 1e-9 * P.max()
    assert np.all(P >= 0.0) and (P == 0.0).any()        # cavitated somewhere


def _sommerfeld_and_attitude(ld, eps, grid=finite.DEFAULT_GRID):
    """S = (mu N / P)(R / C)^2 and the attitude angle at eccentricity ratio ``eps``."""
    g = Grid(grid[0], grid[1], ld)
    F = forces(g, _pressure(g, eps, 0.0))
    # W = mu w R^4 / C^2 |F|, P = W / (L D), L = ld D, D = 2 R: S = 4 ld / (2 pi |F|)
    return 4.0 * ld / (2.0 * np.pi * np.hypot(*F)), np.degrees(np.arctan2(F[1], -F[0]))


# Raimondi & Boyd (1958), Trans. ASLE 1, table for L/D = 1 (Reynolds boundary conditions):
# eccentricity ratio -> Sommerfeld number, attitude angle (deg)
RAIMONDI_BOYD_LD1 = {0.2: (0.631, 74.02), 0.4: (0.264, 63.10), 0.6: (0.121, 50.58), 0.8: (0.0446, 36.24)}


@pytest.mark.parametrize("eps", sorted(RAIMONDI_BOYD_LD1))
def test_raimondi_boyd_finite_bearing_table(eps):
    S, phi = _sommerfeld_and_attitude(1.0, eps)
    S_rb, phi_rb = RAIMONDI_BOYD_LD1[eps]
    assert S == pytest.approx(S_rb, rel=0.02)
    # the attitude comes out 1.4..3.6 deg above the 1958 table (docs/bearings.md)
    assert abs(phi - phi_rb) < 4.0


def test_newton_equilibrium_recovers_the_eccentricity_of_the_table():
    geom = Geometry(diameter=0.1, length=0.1, clearance=1.0e-4, viscosity=0.03)
    S, phi = _sommerfeld_and_attitude(1.0, 0.6)
    speed = 3000.0
    w = geom.viscosity * speed / 60 * geom.length * geom.diameter * (geom.radius / geom.clearance) ** 2 / S
    st = finite.solve(geom, speed, (0.0, -w))
    # not to round-off: the grid's nodes sit differently against a line of centres
    # along x (the table's) and one about 50 deg off -y (this load's)
    assert st.eccentricity_ratio == pytest.approx(0.6, abs=2e-4)
    assert st.attitude_angle_deg == pytest.approx(phi, abs=0.05)
    assert st.sommerfeld == pytest.approx(S, rel=1e-12)
    assert 0 < st.iterations < finite.MAX_NEWTON and st.residual <= finite.DEFAULT_TOLERANCE


def test_finite_tends_to_the_short_bearing_at_small_length():
    errors = []
    for ld in (0.25, 0.125, 0.0625):
        g = Grid(72, 12, ld)
        W = np.hypot(*forces(g, _pressure(g, 0.5, 0.0)))
        geom = Geometry(0.05, ld * 0.05, 5e-5, 0.02)
        Ws = short.load_capacity(geom, 0.5, 1.0) / (geom.viscosity * geom.radius ** 4 / geom.clearance ** 2)
        errors.append(abs(W / Ws - 1.0))
    assert errors[0] > errors[1] > errors[2] and errors[2] < 0.01
    # the eight coefficients at L/D = 0.1 under the same load (eccentricity ratio 0.6)
    geom = Geometry(0.05, 0.005, 5e-5, 0.02)
    a, b = finite.solve(geom, 4000.0, (0.0, -15.0)), short.solve(geom, 4000.0, (0.0, -15.0))
    assert b.eccentricity_ratio == pytest.approx(0.6, abs=0.05)
    assert a.eccentricity_ratio == pytest.approx(b.eccentricity_ratio, rel=0.01)
    np.testing.assert_allclose(a.K, b.K, atol=0.02 * np.abs(b.K).max())
    np.testing.assert_allclose(a.C, b.C, atol=0.02 * np.abs(b.C).max())
    assert a.flow_m3_per_s == pytest.approx(b.flow_m3_per_s, rel=0.02)


def test_finite_tends_to_the_long_bearing_at_large_length():
    """Mid-plane pressure at L/D = 8 against the infinitely long bearing's (Sommerfeld 1904):
    with h = C (1 - e cos theta), p C^2/(mu W R^2) = -6 e sin(theta)(2 - e cos theta) / ((2 + e^2)(1 - e cos theta)^2);
    the half-Sommerfeld film keeps its positive half."""
    e = 0.5
    g = Grid(144, 64, 8.0)
    th = g.theta
    P_long = -6 * e * np.sin(th) * (2 - e * np.cos(th)) / ((2 + e ** 2) * (1 - e * np.cos(th)) ** 2)
    full = _pressure(g, e, 0.0, project=False)[:, 0]
    assert np.abs(full - P_long).max() < 2e-3 * np.abs(P_long).max()
    # the half-Sommerfeld force per unit length: the positive half of P_long integrated (radial
    # and tangential components: 12 e^2 / ((2 + e^2)(1 - e^2)) and 6 pi e / ((2 + e^2) sqrt(1 - e^2)))
    half = np.maximum(full, 0.0)
    f = -np.array([np.sum(half * np.cos(th)), np.sum(half * np.sin(th))]) * g.dtheta
    assert -f[0] == pytest.approx(12 * e ** 2 / ((2 + e ** 2) * (1 - e ** 2)), rel=3e-3)
    assert f[1] == pytest.approx(6 * np.pi * e / ((2 + e ** 2) * np.sqrt(1 - e ** 2)), rel=3e-3)


@pytest.mark.parametrize("geom, speed, w", [
    (Geometry(0.05, 0.025, 5.0e-5, 0.02), 3000.0, 100.0),     # L/D 0.5, e 0.14
    (Geometry(0.05, 0.025, 5.0e-5, 0.02), 3000.0, 1500.0),    # L/D 0.5, e 0.68
    (Geometry(0.05, 0.015, 8.0e-5, 0.02), 500.0, 101.9),      # L/D 0.3, e 0.85 (the shipped rig)
    (Geometry(0.05, 0.05, 5.0e-5, 0.02), 3000.0, 3000.0),     # L/D 1, e 0.46
])
def test_default_grid_is_within_half_a_percent(geom, speed, w):
    fine = finite.solve(geom, speed, (0.0, -w), grid=(432, 48))
    default = finite.solve(geom, speed, (0.0, -w))
    assert default.eccentricity_ratio == pytest.approx(fine.eccentricity_ratio, rel=0.005)
    for a, b in ((default.K, fine.K), (default.C, fine.C)):
        assert np.abs(a - b).max() <= 0.005 * np.abs(b).max()


def test_too_heavy_a_load_is_refused():
    geom = Geometry(diameter=0.05, length=0.025, clearance=5.0e-5, viscosity=0.02)
    with pytest.raises(ValueError, match="cannot carry"):
        finite.solve(geom, 200.0, (0.0, -5.0e5))
