"""Passivity with zero command: stiffness at low frequency, and single-mass oscillators.

The paper's hydraulic fits (Eqs. 66-67, stable reading) are not positive-real:
between about 160 Hz and 1.6 kHz the block, with its input piston held, feeds
power into whatever it pushes on.  The tests below show what does hold, show
that every instability found is explained by that band, and keep the stronger
claim ("never destabilizes") as a strict expected failure so that it is
noticed when the model changes.
"""
import numpy as np
import pytest

from actuators import get_actuator_type
from rotorsim.lti import StateSpace, feedback

PIEZO = {"Ke": 33.0e6, "KH": 15.0e6, "m": 0.09, "me": 0.023, "CH": 500.0, "d33n": 9.0e-7}
HYD = {"G21_inv": {"num": [1.36e6, 8.726], "den": [1.0, 1.285e-4, 1.2638e-8]},
       "G22": {"num": [-0.42, -1.189e-3], "den": [1.0, 1.041e-3, 4.86e-7]}}
PAPER = {
    "hydraulic": ("hydraulic", HYD),
    "piezohydraulic": ("piezohydraulic", {"piezo": PIEZO, "hydraulic": HYD}),
}
PASSIVE = {
    "pusher": ("pusher", {"k": 5.0e6, "gain": 1.0e-6}),
    # spring-damper through a first-order lag: passive when c >= k tau
    "transfer_function": ("transfer_function", {
        "command": {"num": [1.0], "den": [1.0]},
        "motion": {"num": [-5.0e5, -200.0], "den": [1.0, 1.0e-4]}}),
}
GRID = [(m, fn, zeta) for m in (0.1, 1.0, 10.0, 100.0)
        for fn in np.logspace(0.0, 4.0, 25) for zeta in (1e-3, 1e-2, 0.1)]


def build(kind, params):
    return get_actuator_type(kind).from_params(params)


def closed_loop_poles(act, m, fn, zeta):
    """A mass on a spring and damper, with the actuator attached, command zero."""
    wn = 2 * np.pi * fn
    k, c = m * wn ** 2, 2 * zeta * m * wn
    plant = StateSpace([[0.0, 1.0], [-k / m, -c / m]], [[0.0], [1.0 / m]], [[1.0, 0.0]], [[0.0]])
    sys = act.state_space()
    motion = StateSpace(sys.A, sys.B[:, 1:2], sys.C, sys.D[:, 1:2])
    return feedback(plant, motion, sign=+1.0).poles()


def unstable_cases(act):
    out = []
    for m, fn, zeta in GRID:
        p = closed_loop_poles(act, m, fn, zeta)
        worst = p[np.argmax(p.real)]
        if worst.real > 0:
            out.append((m, fn, zeta, worst))
    return out


@pytest.mark.parametrize("key", sorted(PAPER) + sorted(PASSIVE))
def test_positive_stiffness_at_low_frequency(key):
    act = build(*{**PAPER, **PASSIVE}[key])
    _, hm = act.frequency_response(np.logspace(-2, 1, 50))
    assert np.all(-hm.real > 0)
    assert -act.static_gains()[1] > 0


def test_closed_loop_check_detects_an_active_device():
    # the check can fail: a "negative damper" destabilizes the oscillator
    act = build("transfer_function", {"command": {"num": [1.0], "den": [1.0]},
                                      "motion": {"num": [-1.0e5, 50.0], "den": [1.0, 1.0e-5]}})
    assert unstable_cases(act)


@pytest.mark.parametrize("key", sorted(PASSIVE))
def test_passive_devices_never_destabilize(key):
    act = build(*PASSIVE[key])
    assert act.active_bands(np.logspace(0, 5, 2000)) == []
    assert unstable_cases(act) == []


@pytest.mark.parametrize("key", sorted(PAPER))
def test_every_instability_lies_in_a_band_where_the_fit_feeds_power(key):
    act = build(*PAPER[key])
    bands = act.active_bands(np.logspace(0, 5, 4000))
    assert bands, "the printed fits are not positive-real (see module docstring)"
    for m, fn, zeta, pole in unstable_cases(act):
        f = abs(pole.imag) / (2 * np.pi)
        assert any(0.95 * lo <= f <= 1.05 * hi for lo, hi in bands), (m, fn, zeta, f, bands)


@pytest.mark.parametrize("key", sorted(PAPER))
def test_heavy_or_damped_structures_stay_stable(key):
    # a modal mass of 10 kg or more with 5 % damping, anywhere from 1 Hz to 10 kHz
    act = build(*PAPER[key])
    for m in (10.0, 100.0, 1000.0):
        for fn in np.logspace(0.0, 4.0, 40):
            assert closed_loop_poles(act, m, fn, 0.05).real.max() < 0, (m, fn)


@pytest.mark.xfail(strict=True, reason="Eqs. 66-67 as fitted feed power into the station between"
                   " about 160 Hz and 1.6 kHz, so a light, lightly damped oscillator tuned there"
                   " is destabilized; see docs/actuators.md")
@pytest.mark.parametrize("key", sorted(PAPER))
def test_paper_block_never_destabilizes_any_oscillator(key):
    assert unstable_cases(build(*PAPER[key])) == []
