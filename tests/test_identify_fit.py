"""Fitting synthetic noisy measurements back to the models they came from.

The models are the stable reading of the seed paper's Eqs. 66 and 67 (the
s^2 terms of the printed denominators taken with a plus sign, see
docs/identify.md) and the two-mode piezo stack (Eqs. 47/50), derived here
from the physical parameters. Noise: 1 % magnitude and 1 degree phase,
Gaussian, seeded.
"""
import numpy as np
import pytest
from numpy.polynomial import polynomial as P

from rotorsim.errors import InputError
from rotorsim.identify import fit_transfer_function

G21_INV = ([1.36e6, 8.726], [1.0, 1.285e-4, 1.2638e-8])          # stable reading of Eq. 66
G22 = ([-0.42, -1.189e-3], [1.0, 1.041e-3, 4.86e-7])              # stable reading of Eq. 67
SEEDS = [0, 1, 2]


def response(num, den, f):
    s = 2j * np.pi * np.asarray(f)
    return P.polyval(s, num) / P.polyval(s, den)


def noisy(h, seed):
    rng = np.random.default_rng(seed)
    return h * (1 + 0.01 * rng.standard_normal(h.size)) * np.exp(
        1j * np.deg2rad(rng.standard_normal(h.size)))


def piezo_stack(Ke=33e6, KH=15e6, m=0.09, me=0.023, CH=500.0, d33n=9e-7):
    """Tip displacement per volt, Eq. 47 with Delta of Eq. 50, ascending in s."""
    pi2 = np.pi ** 2
    mm = me / 2 + m
    a = [pi2 / 8 * Ke + KH, CH, mm]
    b = [9 * pi2 / 8 * Ke + KH, CH, mm]
    c = [KH, CH, m]
    delta = P.polysub(P.polymul(a, b), P.polymul(c, c))
    num = np.array([1.25 * pi2 * Ke, 0.0, me]) * d33n * Ke
    return num / delta[0], delta / delta[0]


def sorted_poles(den):
    r = P.polyroots(den)
    return r[np.lexsort((r.imag, np.abs(r)))]


def check_fit(num, den, f, n, m, seed, pole_tol=0.02, db_tol=0.5):
    true = response(num, den, f)
    model, info = fit_transfer_function(f, noisy(true, seed), n, m)
    pt, pf = sorted_poles(den), model.poles()
    assert pf.size == pt.size
    rel = np.abs(pf - pt) / np.abs(pt)
    assert rel.max() < pole_tol, (pt, pf)
    fit = model.at_hz(f)
    db = 20 * np.log10(np.abs(fit / true))
    deg = np.rad2deg(np.angle(fit / true))
    assert np.abs(db).max() < db_tol
    assert np.abs(deg).max() < 3.0
    assert np.all(pf.real < 0)
    return model, info, rel.max(), np.abs(db).max()


@pytest.mark.parametrize("seed", SEEDS)
def test_g21_inv_fitted_back(seed):
    f = np.geomspace(10.0, 10e3, 300)
    model, info, _, _ = check_fit(*G21_INV, f, 1, 2, seed)
    assert model.den[0] == 1.0            # paper style: unit constant term
    assert model.num[0] == pytest.approx(1.36e6, rel=0.02)


@pytest.mark.parametrize("seed", SEEDS)
def test_g22_fitted_back(seed):
    f = np.geomspace(1.0, 3000.0, 300)
    model, _, _, _ = check_fit(*G22, f, 1, 2, seed)
    assert model.num[0] == pytest.approx(-0.42, rel=0.02)
    poles = model.poles()
    wn = np.abs(poles[0])
    assert wn / (2 * np.pi) == pytest.approx(228.3, rel=0.02)
    assert -poles[0].real / wn == pytest.approx(0.746, rel=0.02)


def test_piezo_model_derivation():
    num, den = piezo_stack()
    wn = np.abs(sorted_poles(den))[::2] / (2 * np.pi)
    assert wn == pytest.approx([3625.0, 21589.0], rel=1e-3)
    assert num[0] == pytest.approx(5.751e-7, rel=1e-3)   # static gain, model-notes table


@pytest.mark.parametrize("seed", SEEDS)
def test_piezo_stack_fitted_back(seed):
    num, den = piezo_stack()
    # An FFT analyser's linear grid; the 21.6 kHz mode is only ~32 Hz wide
    f = np.arange(50.0, 30000.0, 5.0)
    check_fit(num, den, f, 2, 4, seed)


# The comparison with actuators.piezo_stack is in test_identify_rig.py.


def test_literal_eq66_pole_is_reflected_unless_asked():
    # The printed Eq. 66 (minus sign on s^2) has a pole at s = +15329 rad/s.
    num, den = [1.36e6, 8.726], [1.0, 1.285e-4, -1.2638e-8]
    f = np.geomspace(10.0, 10e3, 200)
    h = response(num, den, f)
    kept, info = fit_transfer_function(f, h, 1, 2, stable=False)
    assert np.abs(kept.poles().real).max() > 1e4 and kept.poles().real.max() > 0
    np.testing.assert_allclose(kept.den, den, rtol=1e-6)
    mirrored, info = fit_transfer_function(f, h, 1, 2)
    assert np.all(mirrored.poles().real < 0)
    assert info.reflected >= 1
    expect = np.sort(np.abs(P.polyroots(den)))
    np.testing.assert_allclose(np.sort(np.abs(mirrored.poles())), expect, rtol=1e-6)


def test_integrator_gives_monic_denominator():
    f = np.geomspace(1.0, 1e3, 100)
    s = 2j * np.pi * f
    h = 50.0 / (s * (1 + s / 600.0))
    model, _ = fit_transfer_function(f, h, 0, 2)
    assert model.den[-1] == pytest.approx(1.0)
    assert abs(model.den[0]) < 1e-9 * np.abs(model.den).max()
    np.testing.assert_allclose(model.at_hz(f), h, rtol=1e-8)


def test_coherence_weights_discount_bad_points():
    num, den = G22
    f = np.geomspace(1.0, 3000.0, 200)
    true = response(num, den, f)
    h = noisy(true, 7)
    coherence = np.ones(f.size)
    bad = np.arange(5, 200, 10)
    h[bad] *= 1.5 * np.exp(0.5j)          # leakage-like outliers
    coherence[bad] = 0.02
    plain, _ = fit_transfer_function(f, h, 1, 2)
    weighted, _ = fit_transfer_function(f, h, 1, 2, weights=coherence)
    err = lambda mdl: np.abs(20 * np.log10(np.abs(mdl.at_hz(f) / true))).max()
    # unweighted, the outliers pull the fit ~0.3 dB off; weighted, they barely count
    assert err(weighted) < 0.1
    assert err(plain) > 5 * err(weighted)


def test_noise_free_fit_is_exact_for_paper_coefficients():
    for num, den in (G21_INV, G22, piezo_stack()):
        f = np.geomspace(10.0, 3e4, 400)
        n, m = len(num) - 1, len(den) - 1
        model, info = fit_transfer_function(f, response(num, den, f), n, m)
        assert info.converged
        np.testing.assert_allclose(model.den, den, rtol=1e-6)
        np.testing.assert_allclose(model.num[np.nonzero(num)], np.asarray(num)[np.nonzero(num)],
                                   rtol=1e-6)


@pytest.mark.parametrize("kwargs, key", [
    (dict(num_order=-1, den_order=2), "num_order"),
    (dict(num_order=1, den_order=2.5), "den_order"),
    (dict(num_order=3, den_order=4, npts=7), "points"),
])
def test_bad_fit_arguments(kwargs, key):
    npts = kwargs.pop("npts", 50)
    f = np.geomspace(1, 100, npts)
    with pytest.raises(InputError) as err:
        fit_transfer_function(f, 1 / (1 + 1j * f), **kwargs)
    assert key in [p.key_path for p in err.value.problems]


def test_bad_arrays_refused():
    f = np.geomspace(1, 100, 20)
    h = 1 / (1 + 1j * f)
    with pytest.raises(InputError, match="strictly increasing"):
        fit_transfer_function(f[::-1], h, 0, 1)
    h2 = h.copy()
    h2[3] = np.nan
    with pytest.raises(InputError, match="finite"):
        fit_transfer_function(f, h2, 0, 1)
    with pytest.raises(InputError, match="weight"):
        fit_transfer_function(f, h, 0, 1, weights=-np.ones(20))


def test_frequency_scaling_keeps_the_problem_well_conditioned():
    # In powers of s the piezo columns span ~1e-20..1 (cond ~1e19); in x = s / w0
    # with column equilibration the least-squares matrix is tame.
    from rotorsim.identify.fit import _design
    num, den = piezo_stack()
    f = np.arange(50.0, 30000.0, 5.0)
    h = response(num, den, f)
    model, info = fit_transfer_function(f, h, 2, 4)
    x = 1j * 2 * np.pi * f / info.w0
    a, _ = _design(x, h, 2, 4, 1 / np.abs(h))
    assert np.linalg.cond(a / np.linalg.norm(a, axis=0)) < 1e4
    raw, _ = _design(1j * 2 * np.pi * f, h, 2, 4, 1 / np.abs(h))
    assert np.linalg.cond(raw) > 1e15
    span = lambda c: np.abs(c).max() / np.abs(c).min()
    assert span(model.den) > 1e18 and span(model.den_x) < 1e5


def test_too_high_order_is_flagged():
    from rotorsim.identify import Measurement, identify
    f = np.geomspace(1.0, 3000.0, 300)
    h = noisy(response(*G22, f), 0)
    assert identify(Measurement(f, h), 1, 2).warnings() == []
    assert identify(Measurement(f, h), 3, 4).warnings() != []
