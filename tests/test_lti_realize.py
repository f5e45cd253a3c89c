"""Realization: poles and frequency response survive, orders are minimal."""
import numpy as np
import pytest

from rotorsim.lti import (
    feedback, gain, hankel_singular_values, join_inputs, minreal, parallel, pole_table,
    realize, relative_error, series, ss, tf, zpk,
)

F = np.logspace(0.0, np.log10(5.0e4), 1500)  # 1 Hz .. 50 kHz

CASES = {
    "eq53": tf([5.2e-7, 0.0, 2.8e-17], [1.0, 8.843e-6, 1.784e-9, 4.35e-16, 8.26e-20]),
    "G21_inv": tf([1.36e6, 8.726], [1.0, 1.285e-4, 1.2638e-8]),
    "G22": tf([-0.42, -1.189e-3], [1.0, 1.041e-3, 4.86e-7]),
    "real_poles": tf([1.0, 3.0e-3], [1.0, 1.1e-3, 1.0e-7, 1.0e-13]),
    "integrator": tf([5.0, 1.0e-3], [0.0, 1.0, 1.0e-4]),
    "biproper_highpass": tf([0.0, 0.0, 1.0e-8], [1.0, 1.0e-3, 1.0e-8]),
    "zpk_mixed": zpk([-1.0e3, -10.0 + 9.0e4j, -10.0 - 9.0e4j],
                     [-3.0, -200.0 + 2.0e4j, -200.0 - 2.0e4j, -5.0e4, -7.0e4], 1.0e9),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_response_and_poles_survive(name):
    h = CASES[name]
    sys = realize(h)
    assert sys.n_states == h.order
    assert relative_error(sys.freqresp(F)[:, 0, 0], h.freqresp(F)) < 1e-6
    p_tf = np.sort_complex(h.poles())
    p_ss = np.sort_complex(sys.poles())
    assert np.allclose(p_ss, p_tf, rtol=1e-8, atol=1e-9 * np.abs(p_tf).max())


@pytest.mark.parametrize("name", sorted(CASES))
def test_realization_is_well_conditioned(name):
    sys = realize(CASES[name])
    # entries of A in units of its own largest eigenvalue: no 1e20-scale companion entries
    scale = np.abs(sys.poles()).max()
    assert np.abs(sys.A).max() < 1e3 * scale


def test_raw_companion_form_would_be_badly_scaled():
    # why realize() exists: the companion matrix of Eq. 53's denominator
    den = np.array(CASES["eq53"].den)
    comp = np.zeros((4, 4))
    comp[:-1, 1:] = np.eye(3)
    comp[-1, :] = -den[:-1] / den[-1]
    assert np.abs(comp).max() > 1e18
    assert np.abs(realize(CASES["eq53"]).A).max() < 1e7


def test_improper_is_refused():
    with pytest.raises(ValueError, match="improper"):
        realize(tf([1.0, 1.0, 1.0], [1.0, 1.0]))


def test_common_factor_is_cancelled():
    h = tf(np.convolve([1.0, 1.0e-3], [2.0, 1.0]), np.convolve([1.0, 1.0e-3], [1.0, 2.0e-4, 1.0e-8]))
    sys = realize(h)
    assert sys.n_states == 2
    assert relative_error(sys.freqresp(F)[:, 0, 0], h.freqresp(F)) < 1e-6


def test_minreal_removes_shared_poles_between_inputs():
    a = tf([1.0], [1.0, 1.0e-3, 1.0e-7])
    b = tf([2.0, 1.0e-4], [1.0, 1.0e-3, 1.0e-7])
    joined = join_inputs(realize(a), realize(b))
    assert joined.n_states == 4
    red = minreal(joined)
    assert red.n_states == 2
    assert relative_error(red.freqresp(F), joined.freqresp(F)) < 1e-8


def test_minreal_does_not_lose_a_small_channel():
    # N/V ~ 1e-6 beside N/m ~ 1e9 through different poles: nothing may be dropped
    a = tf([1.0e-6], [1.0, 1.0e-3, 1.0e-7])
    b = tf([-1.0e9], [1.0, 5.0e-4])
    joined = join_inputs(realize(a), realize(b))
    red = minreal(joined)
    assert red.n_states == 3
    # orthogonal steps mix the two scales: accuracy of the weak channel drops, within 1e-6
    assert relative_error(red.freqresp(F)[:, 0, 0], a.freqresp(F)) < 1e-6
    assert relative_error(red.freqresp(F)[:, 0, 1], b.freqresp(F)) < 1e-9


def test_minreal_keeps_minimal_systems():
    sys = realize(CASES["zpk_mixed"])
    assert minreal(sys).n_states == sys.n_states
    hsv = hankel_singular_values(sys)
    assert hsv.min() > 1e-12 * hsv.max()


def test_series_parallel_feedback():
    g1, g2 = CASES["G21_inv"], CASES["G22"]
    s1, s2 = realize(g1), realize(g2)
    assert relative_error(series(s1, s2).freqresp(F)[:, 0, 0], (g1 * g2).freqresp(F)) < 1e-9
    assert relative_error(parallel(s1, gain([[3.0]])).freqresp(F)[:, 0, 0],
                          g1.freqresp(F) + 3.0) < 1e-9
    # unity negative feedback around an integrator k/s: pole at -k
    cl = feedback(ss([[0.0]], [[1.0]], [[1.0]], [[0.0]]), gain([[250.0]]))
    assert cl.poles()[0] == pytest.approx(-250.0)
    # against the closed-form loop transfer function
    k = realize(tf([2.0e-6], [1.0, 1.0e-4]))
    cl = feedback(s2, k)
    s = 2j * np.pi * F
    expect = g2(s) / (1 + k(s)[:, 0, 0] * g2(s))
    assert relative_error(cl(s)[:, 0, 0], expect) < 1e-9


def test_pole_table_frequency_and_damping():
    wn, zeta = 2 * np.pi * 1234.0, 0.05
    p = -zeta * wn + 1j * wn * np.sqrt(1 - zeta ** 2)
    (info,) = pole_table([p, np.conj(p)])
    assert info.frequency_hz == pytest.approx(1234.0)
    assert info.damping_ratio == pytest.approx(zeta)


def _random_system(rng):
    """Poles and zeros spread over 1 Hz .. 50 kHz, some lightly damped, some repeated."""
    def roots(count, stable=True):
        out = []
        while len(out) < count:
            w = 2 * np.pi * 10 ** rng.uniform(0.0, np.log10(5e4))
            if len(out) + 1 < count and rng.random() < 0.6:
                zeta = 10 ** rng.uniform(-3.5, -0.05)
                re = -zeta * w if stable else rng.choice([-1, 1]) * zeta * w
                pair = re + 1j * w * np.sqrt(1 - zeta ** 2)
                out += [pair, np.conj(pair)]
            else:
                out.append(-w if stable or rng.random() < 0.5 else w)
                if rng.random() < 0.15 and len(out) < count:
                    out.append(out[-1])  # a repeated real root
        return out
    n = int(rng.integers(1, 7))
    poles = roots(n)
    zeros = roots(int(rng.integers(0, n + 1)), stable=False)
    return zpk(zeros, poles, 10 ** rng.uniform(-8, 8))


def test_random_systems_survive_realization():
    # Pointwise 1e-6 wherever |H| is within six decades of its peak.  Deeper than that (a
    # notch, or a response falling 14 decades), any state-space evaluation forms the output
    # as a small difference of larger internal signals and loses relative digits; there
    # the bound is 1e-12 of the peak.
    rng = np.random.default_rng(20261212)
    s = 2j * np.pi * F
    strict = 0
    for _ in range(300):
        h = _random_system(rng)
        sys = realize(h)
        assert sys.n_states == h.order
        got, want = sys(s)[:, 0, 0], h(s)
        floor = 1e-6 * np.abs(want).max()
        assert np.all(np.abs(got - want) <= 1e-6 * np.maximum(np.abs(want), floor)), h
        strict += relative_error(got, want) < 1e-6
        p_tf, p_ss = np.sort_complex(h.poles()), np.sort_complex(sys.poles())
        # repeated roots are only determined to about sqrt(eps)
        assert np.allclose(p_ss, p_tf, rtol=1e-6, atol=1e-6 * np.abs(p_tf).max()), h
    assert strict >= 270  # most meet 1e-6 pointwise everywhere, notches included
