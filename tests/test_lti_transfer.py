"""Transfer functions in ascending powers of s: evaluation, roots, algebra."""
import numpy as np
import pytest

from rotorsim.lti import polynomials as poly
from rotorsim.lti import tf, zpk

EQ53 = ([5.2e-7, 0.0, 2.8e-17], [1.0, 8.843e-6, 1.784e-9, 4.35e-16, 8.26e-20])


def test_ascending_order_is_respected():
    h = tf([1.0, 2.0], [3.0, 0.0, 1.0])  # (1 + 2s) / (3 + s^2)
    s = 0.7 + 0.2j
    assert h(s) == pytest.approx((1 + 2 * s) / (3 + s ** 2), rel=1e-14)


def test_small_leading_coefficients_are_kept():
    # 8.26e-20 s^4 matters at 20 kHz; a normalizer that drops it would change the response
    h = tf(*EQ53)
    s = 2j * np.pi * 2.0e4
    direct = sum(c * s ** k for k, c in enumerate(EQ53[0])) / sum(c * s ** k for k, c in enumerate(EQ53[1]))
    assert h.order == 4
    assert h(s) == pytest.approx(direct, rel=1e-12)
    dropped = tf(EQ53[0], EQ53[1][:4])
    assert abs(dropped(s) / direct - 1) > 0.1


def test_roots_in_scaled_frequency_match_the_polynomial():
    den = np.array(EQ53[1])
    r = poly.roots(den)
    assert len(r) == 4
    for root in r:
        # each root is a root to working precision, relative to the size of the terms
        terms = np.abs(den * root ** np.arange(5))
        assert abs(poly.polyval(den, root)) < 1e-10 * terms.max()
    # conjugate pairs exactly
    assert np.allclose(np.sort_complex(r), np.sort_complex(np.conj(r)), rtol=1e-15, atol=0)


def test_zpk_round_trip():
    zeros = [-100.0, -30.0 + 400.0j, -30.0 - 400.0j]
    poles = [-5.0, -50.0 + 5000.0j, -50.0 - 5000.0j, -2.0e4]
    h = zpk(zeros, poles, 7.0)
    assert np.allclose(np.sort_complex(h.poles()), np.sort_complex(poles), rtol=1e-10)
    assert np.allclose(np.sort_complex(h.zeros()), np.sort_complex(zeros), rtol=1e-10)
    assert h.gain() == pytest.approx(7.0)
    s = 1j * 321.0
    expect = 7.0 * np.prod([s - z for z in zeros]) / np.prod([s - p for p in poles])
    assert h(s) == pytest.approx(expect, rel=1e-12)


def test_zpk_refuses_unpaired_complex_roots():
    with pytest.raises(ValueError):
        zpk([], [-1.0 + 2.0j], 1.0)


def test_properness_and_static_gain():
    assert tf([1.0, 1.0], [1.0, 1.0]).is_proper()
    assert not tf([1.0, 1.0, 1.0], [1.0, 1.0]).is_proper()
    assert tf([1.0], [1.0, 1.0]).is_strictly_proper()
    assert tf([3.0], [2.0, 1.0]).dcgain() == 1.5
    assert tf([1.0], [0.0, 1.0]).dcgain() == float("inf")


def test_algebra_matches_pointwise_products_and_sums():
    a = tf([1.36e6, 8.726], [1.0, 1.285e-4, 1.2638e-8])
    b = tf([-0.42, -1.189e-3], [1.0, 1.041e-3, 4.86e-7])
    s = 2j * np.pi * np.array([1.0, 300.0, 4.0e4])
    assert np.allclose((a * b)(s), a(s) * b(s), rtol=1e-12)
    assert np.allclose((a + b)(s), a(s) + b(s), rtol=1e-12)
    assert np.allclose((-a)(s), -a(s), rtol=0)
    assert np.allclose((2.0 * a)(s), 2.0 * a(s), rtol=1e-15)


def test_normalized_keeps_the_function():
    h = tf([2.0, 4.0], [2.0, 1.0])
    n = h.normalized()
    assert n.den[0] == 1.0 and n(3j) == pytest.approx(h(3j))
