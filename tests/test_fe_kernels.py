"""Element kernels: numba against the numpy twin, and exact rigid-body and static checks."""
import numpy as np
import pytest

from rotorsim.fe.shaft_kernels import scatter_banded, shaft_element_matrices
from rotorsim.fe.shaft_numpy import scatter_banded_numpy, shaft_element_matrices_numpy
from rotorsim.fe.banded import band_to_sparse
from rotorsim.model.sections import area_and_inertia, cowper_shear_coefficient

THEORIES = [(True, True), (False, True), (False, False)]  # timoshenko, rayleigh, euler


def _random_elements(n=7, seed=0):
    rng = np.random.default_rng(seed)
    od = rng.uniform(0.02, 0.2, n)
    return (rng.uniform(0.01, 0.4, n), od, od * rng.uniform(0, 0.8, n), rng.uniform(1e11, 3e11, n),
            rng.uniform(5e10, 1e11, n), rng.uniform(2000, 9000, n), rng.uniform(0.5, 0.95, n))


@pytest.mark.parametrize("shear,rotary", THEORIES)
def test_numba_kernel_matches_numpy_twin(shear, rotary):
    args = _random_elements()
    for a, b in zip(shaft_element_matrices(*args, shear, rotary), shaft_element_matrices_numpy(*args, shear, rotary)):
        assert np.allclose(a, b, rtol=1e-13, atol=1e-13 * np.max(np.abs(b)))


def test_scatter_matches_numpy_twin():
    rng = np.random.default_rng(3)
    n_el, bw = 6, 7
    dofs = (4 * np.arange(n_el)[:, None] + np.arange(8)).astype(np.int64)
    mats = rng.normal(size=(n_el, 8, 8))
    a = np.zeros((2 * bw + 1, 4 * n_el + 4))
    b = np.zeros_like(a)
    scatter_banded(a, bw, dofs, mats)
    scatter_banded_numpy(b, bw, dofs, mats)
    assert np.allclose(a, b)
    dense = band_to_sparse(a, bw).toarray()
    ref = np.zeros((4 * n_el + 4,) * 2)
    for e in range(n_el):
        ref[np.ix_(dofs[e], dofs[e])] += mats[e]
    assert np.allclose(dense, ref)


@pytest.mark.parametrize("shear,rotary", THEORIES)
def test_symmetry_and_rigid_body(shear, rotary):
    L, od, id_, E, G, rho, kappa = (np.array([v]) for v in (0.3, 0.08, 0.02, 2e11, 8e10, 7800.0, 0.8))
    K, M, Gy = (m[0] for m in shaft_element_matrices(L, od, id_, E, G, rho, kappa, shear, rotary))
    assert np.allclose(K, K.T) and np.allclose(M, M.T) and np.allclose(Gy, -Gy.T)
    A, I = area_and_inertia(od[0], id_[0])
    Lv = L[0]
    # rigid translation in x, and rigid rotation about y through z = L/2 (slope dx/dz = +rot_y)
    tx = np.array([1, 0, 0, 0, 1, 0, 0, 0.0])
    ry = np.array([-Lv / 2, 0, 0, 1, Lv / 2, 0, 0, 1.0])
    # in the y-z plane dy/dz = -rot_x
    rx = np.array([0, Lv / 2, 1, 0, 0, -Lv / 2, 1, 0.0])
    for q in (tx, ry, rx):
        assert np.allclose(K @ q, 0, atol=1e-6 * np.max(np.abs(K)))
    # shape functions reproduce linear fields: kinetic energies are exact
    assert tx @ M @ tx == pytest.approx(rho[0] * A * Lv, rel=1e-12)
    expected = rho[0] * A * Lv**3 / 12 + (rho[0] * I * Lv if rotary else 0.0)
    assert ry @ M @ ry == pytest.approx(expected, rel=1e-12)
    assert rx @ M @ rx == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("n_el", [1, 3])
def test_cantilever_tip_deflection_is_exact(n_el):
    """Tip load P on a clamped Timoshenko beam: d = P L^3 / (3 E I) + P L / (kappa G A)."""
    Ltot, od, id_, E, G, rho = 0.4, 0.1, 0.03, 2e11, 7.7e10, 7800.0
    kappa = float(cowper_shear_coefficient(od, id_, E / (2 * G) - 1))
    L = np.full(n_el, Ltot / n_el)
    K, _, _ = shaft_element_matrices(L, np.full(n_el, od), np.full(n_el, id_), np.full(n_el, E),
                                     np.full(n_el, G), np.full(n_el, rho), np.full(n_el, kappa), True, True)
    n = 4 * (n_el + 1)
    Kg = np.zeros((n, n))
    for e in range(n_el):
        d = np.arange(4 * e, 4 * e + 8)
        Kg[np.ix_(d, d)] += K[e]
    free = np.arange(4, n)
    P = 1000.0
    f = np.zeros(n)
    f[n - 4] = P       # x at the tip
    f[n - 3] = 2 * P   # y at the tip
    q = np.zeros(n)
    q[free] = np.linalg.solve(Kg[np.ix_(free, free)], f[free])
    A, I = area_and_inertia(od, id_)
    exact = P * Ltot**3 / (3 * E * I) + P * Ltot / (kappa * G * A)
    assert q[n - 4] == pytest.approx(exact, rel=1e-10)
    assert q[n - 3] == pytest.approx(2 * exact, rel=1e-10)
    # tip slopes: dx/dz = +rot_y, dy/dz = -rot_x; bending slope P L^2 / (2 E I)
    assert q[n - 1] == pytest.approx(P * Ltot**2 / (2 * E * I), rel=1e-10)
    assert q[n - 2] == pytest.approx(-2 * P * Ltot**2 / (2 * E * I), rel=1e-10)


def test_cowper_solid_and_thin_walled_limits():
    nu = 0.3
    assert cowper_shear_coefficient(1.0, 0.0, nu) == pytest.approx(6 * (1 + nu) / (7 + 6 * nu))
    # thin-walled tube: 2 (1 + nu) / (4 + 3 nu)
    assert cowper_shear_coefficient(1.0, 0.99999, nu) == pytest.approx(2 * (1 + nu) / (4 + 3 * nu), rel=1e-4)
