"""API 617 level I and ``rotorsim stability`` are one computation (issue 18 item 2).

Independent route: the same cross-coupling written into the rig as bearings at the
stages (``kxy = Q_i``, ``kyx = -Q_i``, assembled by the bearing element, not by level I)
and the onset bisected on :func:`rotorsim.stability` at the maximum continuous speed, for
the loop closed and for the controller failed (zero command), with and without the
actuator.  Closed form: a Jeffcott rotor on a PD pusher loop in x and y, whose forward
mode ``z = x + i y`` obeys ``m z'' + c z' + (k + G(s)) z - i Q z = 0``; at the onset
``s = i w``: ``k - m w^2 + Re G(i w) = 0`` and ``Q0 = c w + Im G(i w)`` (G the loop's
force per displacement), which reduces to Q0 = c w without the loop.
"""
import numpy as np
import pytest
from scipy.optimize import brentq

import rotorsim
from rotorsim.analysis.level1 import anticipated_qa, level1, level1_by_loop
from rotorsim.rig import rig_from_dict

from level1_helpers import N, STAGES, onset_by_bearings as _onset_by_bearings, two_disk as _two_disk  # noqa: I001


@pytest.mark.parametrize("kw", [dict(), dict(k_act=5e6)], ids=["soft pusher", "stiff pusher (elliptic modes)"])
def test_level1_q0_is_the_stability_onset_for_both_loop_states(kw):
    qa = float(anticipated_qa(STAGES, N).sum())
    closed, failed = level1_by_loop(_two_disk(**kw), STAGES, N)
    assert closed.loop == "loop closed (AVC on)" and failed.loop == "controller failed (zero command)"
    for res, avc in ((closed, True), (failed, False)):
        ref = _onset_by_bearings(avc, 10 * qa, **kw)
        if ref is None:
            assert res.q0_n_per_m is None
        else:
            assert res.q0_n_per_m == pytest.approx(ref, rel=1e-6)
            # the log-decrement curve of the poles Q feeds crosses zero where Q0 is
            k = int(np.searchsorted(res.q_n_per_m, res.q0_n_per_m))
            assert res.log_dec[k - 1] > 0 >= res.log_dec[k]
    # the stiff pusher: the rotor's modes are elliptic, whirling forward at some nodes and
    # backward at others; the old forward-only filter saw none of them (Q0 "> 10 qA") while
    # the rig goes unstable with the controller failed
    if kw:
        assert closed.q0_n_per_m is None and failed.q0_n_per_m is not None


def test_level1_q0_without_the_actuator_is_the_stability_onset():
    qa = float(anticipated_qa(STAGES, N).sum())
    res = level1(_two_disk(actuator=False), STAGES, N)
    assert res.loop == "no controller"
    assert res.q0_n_per_m == pytest.approx(_onset_by_bearings(None, 10 * qa, actuator=False), rel=1e-6)


# -- closed form: a Jeffcott rotor on a PD pusher loop ----------------------------------------
M_DISK, K_B, C_B, K_P, GAIN = 50.0, 1.0e6, 300.0, 2.0e5, 1.0e-6


def _jeffcott(loop=True):
    # a shaft 100 times stiffer than steel: rigid against the bearings and the pusher to 1e-6
    # (with steel's moduli the short thick shaft's shear flexibility moves Q0 by 4e-4)
    d = {"name": "Jeffcott", "materials": {"stiff": {"E": 211e11, "G": 81.2e11, "rho": 7810.0}},
         "shaft": [{"length": 0.4, "od": 0.2, "material": "stiff", "elements": 4}],
         "disks": [{"name": "d", "x": 0.2, "mass": M_DISK, "Ip": 0.5, "Id": 0.3}],
         "bearings": [{"name": f"b{i}", "x": x, "kxx": K_B, "kyy": K_B, "cxx": C_B, "cyy": C_B}
                      for i, x in ((1, 0.0), (2, 0.4))]}
    if loop:
        d["sensors"] = [{"name": f"p{a}", "x": 0.2, "direction": a, "gain": 1.0e4} for a in "xy"]
        d["actuators"] = [{"name": f"a{a}", "type": "pusher", "x": 0.2, "direction": a,
                           "params": {"k": K_P, "gain": GAIN}} for a in "xy"]
        d["controller"] = {"type": "pd", "kp": 20.0, "kd": 0.5, "derivative_filter_hz": 500.0,
                           "loops": [{"sensor": f"p{a}", "actuator": f"a{a}"} for a in "xy"]}
    return rig_from_dict(d, source="<jeffcott>")


def test_level1_of_a_jeffcott_rotor_on_a_pd_loop_against_the_closed_form():
    rig = _jeffcott()
    plant = rotorsim.build(rig)
    from rotorsim.analysis import api617
    m = api617.total_mass_kg(plant)               # the shaft is rigid here: it translates with the disk
    c, k = 2 * C_B, 2 * K_B
    wf = 2 * np.pi * 500.0

    def g_loop(w, closed):
        # pusher: F = K_P (GAIN u - x); controller: u = -C(s) 1e4 x, C = kp + kd s / (1 + s / wf)
        s = 1j * w
        cs = 20.0 + 0.5 * s / (1 + s / wf) if closed else 0.0
        return K_P + K_P * GAIN * 1.0e4 * cs

    stage = {"x": 0.2, "power_w": 2.0e5, "diameter_m": 0.3, "width_m": 0.02, "density_ratio": 1.5}
    n = 3000.0
    for res, closed in zip(level1_by_loop(rig, [stage], n, max_frequency_hz=200.0), (True, False)):
        w = brentq(lambda w: k - m * w ** 2 + g_loop(w, closed).real, 1.0, 1e4)
        q0 = c * w + g_loop(w, closed).imag
        assert res.q0_n_per_m == pytest.approx(q0, rel=1e-5), res.loop
        assert res.q0_pole["frequency_hz"] == pytest.approx(w / (2 * np.pi), rel=1e-5)


def test_level1_q0_is_c_w_without_a_loop():
    rig = _jeffcott(loop=False)
    from rotorsim.analysis import api617
    m = api617.total_mass_kg(rotorsim.build(rig))
    w = np.sqrt(2 * K_B / m)
    stage = {"x": 0.2, "power_w": 2.0e5, "diameter_m": 0.3, "width_m": 0.02, "density_ratio": 1.5}
    res = level1(rig, [stage], 3000.0, max_frequency_hz=200.0)
    assert res.q0_n_per_m == pytest.approx(2 * C_B * w, rel=1e-5)
    # log dec at Q = 0 of the forward mode: 2 pi zeta / sqrt(1 - zeta^2), zeta = c / (2 sqrt(k m))
    z = 2 * C_B / (2 * np.sqrt(2 * K_B * m))
    assert res.log_dec[0] == pytest.approx(2 * np.pi * z / np.sqrt(1 - z ** 2), rel=1e-5)
