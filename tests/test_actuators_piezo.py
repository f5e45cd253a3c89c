"""The two-mode piezo stack (Eqs. 29-50) against an independent derivation and Eq. 53."""
import numpy as np
import pytest

from actuators.piezo_stack import EQ53_DEN, EQ53_NUM, PiezoStack, published_eq53
from rotorsim.lti import pole_table, relative_error

STATED = dict(Ke=33.0e6, KH=15.0e6, m=0.09, me=0.023, CH=500.0, d33n=9.0e-7)
F = np.logspace(0.0, np.log10(5.0e4), 2000)


def _by_hand(form, Ke, KH, m, me, CH, d33n, kc=0.0):
    """Mass, damping, stiffness and drive of the two-mode model, written out from
    the energies: Phi1 = sin(pi x/2L), Phi2 = sin(3 pi x/2L), tip U = w1 - w2."""
    # int_0^L Phi1'^2 = (pi/2L)^2 L/2, so V = 1/2 EA/L pi^2/8 (w1^2 + 9 w2^2)
    Kmodes = np.diag([np.pi ** 2 / 8 * Ke, 9 * np.pi ** 2 / 8 * Ke])
    tip = np.outer([1.0, -1.0], [1.0, -1.0])
    if form == "consistent":
        # rho A int (Phi1 w1' + Phi2 w2')^2 = m/2 (w1'^2 + w2'^2); tip mass me (w1' - w2')^2
        M = m / 2 * np.eye(2) + me * tip
    else:
        # Eq. 37 as printed: (me/2 + m)(w1'^2 + w2'^2) - 2 m w1' w2'
        M = np.array([[me / 2 + m, -m], [-m, me / 2 + m]])
    return M, CH * tip, Kmodes + (KH - kc) * tip, d33n * Ke * np.array([1.0, -1.0])


def _tip_per_volt(M, C, K, f, s):
    out = []
    for sk in np.atleast_1d(s):
        w = np.linalg.solve(K + sk * C + sk ** 2 * M, f)
        out.append(w[0] - w[1])
    return np.array(out)


def _poles(M, C, K):
    Mi = np.linalg.inv(M)
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-Mi @ K, -Mi @ C]])
    return pole_table(np.linalg.eigvals(A))


def test_stated_parameters_give_the_model_notes_numbers():
    M, C, K, f = _by_hand("paper", **STATED)
    static = _tip_per_volt(M, C, K, f, 0.0)[0].real
    assert static == pytest.approx(5.751e-7, rel=2e-4)
    (p1, p2) = _poles(M, C, K)
    assert p1.frequency_hz == pytest.approx(3625.0, abs=1.0)
    assert p1.damping_ratio == pytest.approx(0.110, abs=5e-4)
    assert p2.frequency_hz == pytest.approx(21589.0, abs=1.0)
    assert p2.damping_ratio == pytest.approx(0.00075, abs=5e-6)
    # and the module agrees with the hand derivation
    g = PiezoStack(**STATED).displacement_tf()
    assert g.dcgain() == pytest.approx(static, rel=1e-12)
    mod = pole_table(g.poles())
    for a, b in zip(mod, (p1, p2)):
        assert a.frequency_hz == pytest.approx(b.frequency_hz, rel=1e-9)
        assert a.damping_ratio == pytest.approx(b.damping_ratio, rel=1e-7)


@pytest.mark.parametrize("form", ["paper", "consistent"])
def test_transfer_function_is_eq47_and_matches_the_matrices(form):
    stack = PiezoStack(**STATED, mass_form=form)
    s = 2j * np.pi * F
    hand = _tip_per_volt(*_by_hand(form, **STATED), s)
    assert relative_error(stack.displacement_tf()(s), hand) < 1e-9
    # Eq. 47: numerator (1.25 pi^2 Ke + m_num s^2) d33 n Ke, m_num = me (paper) or m (consistent)
    Ke, d33n = STATED["Ke"], STATED["d33n"]
    m_num = STATED["me"] if form == "paper" else STATED["m"]
    num = stack.displacement_tf().num
    assert num[0] == pytest.approx(1.25 * np.pi ** 2 * Ke * d33n * Ke, rel=1e-12)
    assert num[2] == pytest.approx(m_num * d33n * Ke, rel=1e-12)
    assert num[1] == 0.0


@pytest.mark.parametrize("form", ["paper", "consistent"])
def test_state_space_matches_transfer_function(form):
    stack = PiezoStack(**STATED, mass_form=form)
    sys = stack.state_space()
    assert sys.n_states == 4
    assert relative_error(sys.freqresp(F)[:, 0, 0], stack.displacement_tf().freqresp(F)) < 1e-6


def test_eq53_twin_is_eq53_exactly():
    g = published_eq53()
    assert g.num.tolist() == [5.2e-7, 0.0, 2.8e-17]
    assert g.den.tolist() == [1.0, 8.843e-6, 1.784e-9, 4.35e-16, 8.26e-20]
    s = 2j * np.pi * F
    direct = (5.2e-7 + 2.8e-17 * s ** 2) / (
        1 + 8.843e-6 * s + 1.784e-9 * s ** 2 + 4.35e-16 * s ** 3 + 8.26e-20 * s ** 4)
    assert relative_error(g(s), direct) < 1e-12
    p = pole_table(g.poles())
    assert p[0].frequency_hz == pytest.approx(3819.0, abs=1.0)
    assert p[1].frequency_hz == pytest.approx(23075.0, abs=1.0)


def test_coefficient_ratios_against_eq53():
    g = PiezoStack(**STATED).displacement_tf().normalized()
    ratios = [g.num[0] / EQ53_NUM[0], g.num[2] / EQ53_NUM[2]] + [
        g.den[k] / EQ53_DEN[k] for k in range(1, 5)]
    assert ratios == pytest.approx([1.106, 1.160, 1.095, 1.111, 1.257, 1.268], abs=1e-3)


def test_forms_differ_only_in_mass():
    paper = PiezoStack(**STATED).displacement_tf()
    cons = PiezoStack(**STATED, mass_form="consistent").displacement_tf()
    assert paper.dcgain() == pytest.approx(cons.dcgain(), rel=1e-14)
    assert abs(paper.num[2] / cons.num[2] - STATED["me"] / STATED["m"]) < 1e-12


def test_capacitance_adds_the_coupling_term_of_eq45():
    n, c0 = 1800.0, 1.0e-7
    d33 = STATED["d33n"] / n
    params = dict(STATED)
    stack = PiezoStack(**params, c0=c0, n=n)
    kc = n * d33 ** 2 * STATED["Ke"] ** 2 / c0
    assert stack.coupling_stiffness == pytest.approx(kc, rel=1e-12)
    # eliminate q from the full 3x3 system of Eq. 46 at each frequency
    Ke, KH, m, me, CH = (STATED[k] for k in ("Ke", "KH", "m", "me", "CH"))
    beta = d33 * n * Ke / c0  # d33 EA / (d0 c0) = d33 n Ke / c0
    out = []
    for sk in 2j * np.pi * F:
        a = np.pi ** 2 / 8 * Ke + KH + (me / 2 + m) * sk ** 2 + CH * sk
        d = 9 * np.pi ** 2 / 8 * Ke + KH + (me / 2 + m) * sk ** 2 + CH * sk
        b = -(KH + m * sk ** 2 + CH * sk)  # Eq. 46: -(KH - m w^2 + j CH w)
        H = np.array([[a, b, -beta], [b, d, beta], [-beta / n, beta / n, 1.0 / c0]])
        w1, w2, _ = np.linalg.solve(H, [0.0, 0.0, 1.0])
        out.append(w1 - w2)
    assert relative_error(stack.displacement_tf().freqresp(F), np.array(out)) < 1e-9
    # a voltage-driven stack is softer than at constant charge: more static stroke
    assert stack.displacement_tf().dcgain() > PiezoStack(**STATED).displacement_tf().dcgain()
