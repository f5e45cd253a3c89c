"""Every built-in actuator: realization vs transfer function, minimal order, conventions."""
import numpy as np
import pytest

from actuators import available_actuator_types, get_actuator_type
from rotorsim.lti import hankel_singular_values, minreal, pole_table, relative_error

F = np.logspace(0.0, np.log10(5.0e4), 2000)  # 1 Hz .. 50 kHz
PIEZO = {"Ke": 33.0e6, "KH": 15.0e6, "m": 0.09, "me": 0.023, "CH": 500.0, "d33n": 9.0e-7}
HYD = {"G21_inv": {"num": [1.36e6, 8.726], "den": [1.0, 1.285e-4, 1.2638e-8]},
       "G22": {"num": [-0.42, -1.189e-3], "den": [1.0, 1.041e-3, 4.86e-7]}}

# (type, params, minimal order)
BUILT = {
    "piezohydraulic": ("piezohydraulic", {"piezo": PIEZO, "hydraulic": HYD}, 8),
    "piezohydraulic_consistent": (
        "piezohydraulic", {"piezo": dict(PIEZO, mass_form="consistent"), "hydraulic": HYD}, 8),
    "piezohydraulic_eq53": ("piezohydraulic", {"piezo": {
        "num": [5.2e-7, 0.0, 2.8e-17], "den": [1.0, 8.843e-6, 1.784e-9, 4.35e-16, 8.26e-20]},
        "hydraulic": HYD}, 8),
    "hydraulic": ("hydraulic", dict(HYD, input_gain=1.0e-5), 4),
    "transfer_function": ("transfer_function", {
        "command": {"num": [2.0, 1.0e-4], "den": [1.0, 2.0e-4, 4.0e-8]},
        "motion": {"zeros": [], "poles": ["-300+8000j", [-300.0, -8000.0], -2.0e4],
                   "gain": -3.0e13}}, 5),
    "transfer_function_common_den": ("transfer_function", {
        "command": {"num": [2.0, 1.0e-4], "den": [1.0, 2.0e-4, 4.0e-8]},
        "motion": {"num": [-1.0e5], "den": [1.0, 2.0e-4, 4.0e-8]}}, 2),
    "pusher": ("pusher", {"k": 2.0e7, "gain": 5.0e-7}, 0),
    "magnetic_bearing": ("magnetic_bearing", {
        "gap": 5.0e-4, "bias_current": 2.0, "pole_area": 3.0e-4, "turns": 100, "pole_angle_deg": 22.5,
        "amplifier": {"gain": 0.8, "bandwidth_hz": 1500.0}}, 1),
    "magnetic_bearing_ideal": ("magnetic_bearing", {"ki": 27.86, "ks": 1.1145e5}, 0),
}
#: types whose negative stiffness is their physics (rotorsim.rig.actuator_sign)
NEGATIVE_STIFFNESS = {"magnetic_bearing"}


def _union(a, b):
    """Poles of both channels, a pole the two share counted once."""
    out, rest = list(a), list(b)
    for p in a:
        near = [q for q in rest if abs(q - p) <= 1e-9 * abs(p)]
        if near:
            rest.remove(near[0])
    return np.sort_complex(np.array(out + rest))


def build(key):
    kind, params, _ = BUILT[key]
    return get_actuator_type(kind).from_params(params, key_path="actuators[0].params")


def test_every_builtin_type_is_covered():
    builtins = {t.name for t in available_actuator_types() if t.source == "built-in"}
    assert builtins == {v[0] for v in BUILT.values()}


@pytest.mark.parametrize("key", sorted(BUILT))
def test_state_space_matches_transfer(key):
    act = build(key)
    sys = act.state_space()
    assert (sys.n_inputs, sys.n_outputs) == (2, 1)
    H = sys.freqresp(F)
    hc, hm = act.frequency_response(F)
    assert relative_error(H[:, 0, 0], hc) < 1e-6
    assert relative_error(H[:, 0, 1], hm) < 1e-6
    # transfer() and channels() are two routes to the same function
    tc, tm = act.channels()
    s = 2j * np.pi * F
    assert relative_error(tc(s), hc) < 1e-9 and relative_error(tm(s), hm) < 1e-9


@pytest.mark.parametrize("key", sorted(BUILT))
def test_realization_order_is_minimal(key):
    act = build(key)
    sys = act.state_space()
    assert sys.n_states == BUILT[key][2]
    if sys.n_states:
        assert minreal(sys).n_states == sys.n_states
        # poles of the realization are the poles of the channels, nothing extra
        tc, tm = act.channels()
        want = _union(tc.poles(), tm.poles())
        got = np.sort_complex(sys.poles())
        assert len(got) == len(want)
        assert np.allclose(got, want, rtol=1e-7)


def test_piezohydraulic_hankel_singular_values_are_all_significant():
    sys = build("piezohydraulic").state_space()
    # inputs in V and m differ by ~1e6 in scale; compare channel by channel
    for j in range(2):
        sub = type(sys)(sys.A, sys.B[:, j:j + 1], sys.C, sys.D[:, j:j + 1])
        hsv = hankel_singular_values(minreal(sub))
        assert hsv.min() > 1e-10 * hsv.max()
    assert sys.n_states == 8


def test_piezohydraulic_poles_are_stack_and_hydraulic_poles():
    table = pole_table(build("piezohydraulic").poles())
    got = [(round(p.frequency_hz), round(p.damping_ratio, 3)) for p in table]
    assert got == [(228, 0.747), (1416, 0.572), (3625, 0.110), (21589, 0.001)]


@pytest.mark.parametrize("key", sorted(BUILT))
def test_sign_conventions(key):
    act = build(key)
    hc0, hm0 = act.static_gains()
    assert hc0 > 0, "a positive command pushes"
    if BUILT[key][0] in NEGATIVE_STIFFNESS:
        assert hm0 > 0, "an AMB pulls the rotor the way it moved"
    else:
        assert hm0 < 0, "a passive actuator resists motion"
    # the realization's static gains are the transfer functions' at s = 0
    tc, tm = act.transfer(np.array([0.0]))
    assert hc0 == pytest.approx(tc[0].real, rel=1e-9)
    assert hm0 == pytest.approx(tm[0].real, rel=1e-9)


def test_hydraulic_static_meaning():
    act = get_actuator_type("hydraulic").from_params(HYD)
    hc0, hm0 = act.static_gains()
    assert hc0 == pytest.approx(1.36e6)           # blocked force per metre of input stroke
    assert hm0 == pytest.approx(-1.36e6 * 0.42)   # stiffness seen by the station
    # free output (force 0): the output piston moves out 1/0.42 = 2.38 times the stroke
    assert -hc0 / hm0 == pytest.approx(2.38, abs=0.005)


def test_piezohydraulic_command_gain_is_stack_times_block():
    act = build("piezohydraulic")
    hc0, _ = act.static_gains()
    assert hc0 == pytest.approx(5.751e-7 * 1.36e6, rel=2e-4)


def test_pusher_force_law():
    act = build("pusher")
    hc, hm = act.transfer(np.array([1j * 123.0]))
    assert hc[0] == pytest.approx(2.0e7 * 5.0e-7)
    assert hm[0] == pytest.approx(-2.0e7)
