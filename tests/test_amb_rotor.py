"""A rigid rotor levitated by two magnetic bearings under PD control, against closed forms.

The rotor: a uniform cylinder (a shaft 1000 times stiffer than steel, so its first bending
mode is far above the bearing modes) with a disk at mid-span, bearings ``[]``, one AMB
axis in x and y at each end (``a = L / 2`` from the centre), collocated probes of gain
``g_s``, PD control ``C(s) = kp + kd s`` on each axis.  Each AMB gives
``F = ki i + ks x`` (Schweitzer & Maslen, *Magnetic Bearings*, Springer 2009), so under
``i = -gain_amp g_s (kp x + kd x')`` each axis is a spring-damper

    k_eq = ki gain_amp g_s kp - ks        c_eq = ki gain_amp g_s kd

(the forms ROSS's MagneticBearingElement uses).  The rigid
body (m, Id about the centre, Ip) then has, with no speed coupling in translation,

    translation:  m s^2 + 2 c_eq s + 2 k_eq = 0            (x and y)
    tilt:         Id s^2 + 2 a^2 c_eq s + 2 a^2 k_eq = +/- i Ip W s   (gyroscopic pair at speed W)

and with zero command (AVC off) ``m s^2 = 2 ks``: a real pole at ``+sqrt(2 ks / m)``, and
``+a sqrt(2 ks / Id)`` in tilt.  An imbalance ``U`` at the centre drives translation only:
``X = U W^2 / (2 k_eq - m W^2 + 2 i c_eq W)``.  Mass properties are written here from the
cylinder's formulas, not read from the model.
"""
import math

import numpy as np
import pytest

import rotorsim
from rotorsim.analysis.stability import plant_poles
from rotorsim.cli import main
from rotorsim.plant import build
from rotorsim.rig.loader import rig_from_dict

MU0 = 4e-7 * math.pi
RHO, L, OD = 7830.0, 0.4, 0.04
DISK = {"mass": 4.0, "Ip": 0.012, "Id": 0.007}
GEOMETRY = {"gap": 5.0e-4, "bias_current": 2.0, "pole_area": 3.0e-4, "turns": 100, "pole_angle_deg": 22.5}
GS, KP, KD, AMP = 1.0e4, 2.0, 0.003, 0.8
U = 1.0e-5

# the bias linearization by hand (module docstring of actuators.magnetic_bearing)
_K4 = MU0 * 100 ** 2 * 3.0e-4 * math.cos(math.radians(22.5))
KI, KS = _K4 * 2.0 / 5.0e-4 ** 2, _K4 * 2.0 ** 2 / 5.0e-4 ** 3
K_EQ, C_EQ = KI * AMP * GS * KP - KS, KI * AMP * GS * KD

# rigid-body properties of the cylinder plus the disk
_R = OD / 2
_MS = RHO * math.pi * _R ** 2 * L
MASS = _MS + DISK["mass"]
ID = _MS * (L ** 2 / 12 + _R ** 2 / 4) + DISK["Id"]
IP = _MS * _R ** 2 / 2 + DISK["Ip"]
A = L / 2


def rig_dict(params=None, controller=True, bandwidth_hz=None):
    params = dict(GEOMETRY if params is None else params)
    params["amplifier"] = {"gain": AMP} if bandwidth_hz is None else {"gain": AMP, "bandwidth_hz": bandwidth_hz}
    sensors, actuators, loops = [], [], []
    for end, x in (("1", 0.0), ("2", L)):
        for d in ("x", "y"):
            sensors.append({"name": f"p{end}{d}", "x": x, "direction": d, "gain": GS})
            actuators.append({"name": f"m{end}{d}", "type": "magnetic_bearing", "x": x, "direction": d,
                              "params": params})
            loops.append({"sensor": f"p{end}{d}", "actuator": f"m{end}{d}"})
    data = {
        "name": "rigid rotor on two AMBs",
        "materials": {"stiff": {"E": 2.07e14, "nu": 0.29, "rho": RHO}},
        "shaft": [{"length": L, "od": OD, "material": "stiff", "elements": 4}],
        "disks": [{"name": "d", "x": L / 2, **DISK}],
        "bearings": [],
        "imbalance": [{"x": L / 2, "amount": U, "phase_deg": 0.0}],
        "sensors": sensors, "actuators": actuators,
    }
    if controller:
        data["controller"] = {"type": "pd", "kp": KP, "kd": KD, "loops": loops}
    return data


def load(**kw):
    return rig_from_dict(rig_dict(**kw))


def rigid_poles(speed_rpm=0.0, bandwidth_hz=None):
    """Closed-form rigid-body poles: translation twice (x, y), tilt as a gyroscopic pair."""
    w = speed_rpm * 2 * math.pi / 60
    if bandwidth_hz is None:
        trans = np.roots([MASS, 2 * C_EQ, 2 * K_EQ])
        tilt = np.concatenate([np.roots([ID, 2 * A ** 2 * C_EQ - sgn * 1j * IP * w, 2 * A ** 2 * K_EQ])
                               for sgn in (1, -1)])
        return np.concatenate([trans, trans, tilt])
    # (m s^2 - 2 ks)(1 + s / wb) + 2 ki gain g_s (kp + kd s) = 0, the amplifier's lag included
    wb = 2 * math.pi * bandwidth_hz
    g = KI * AMP * GS
    out = []
    for mass, arm in ((MASS, 1.0), (ID, A ** 2)):
        cubic = np.polyadd(np.polymul([mass, 0.0, -2 * arm * KS], [1 / wb, 1.0]), [2 * arm * g * KD, 2 * arm * g * KP])
        out += [np.roots(cubic)] * 2
    return np.concatenate(out)


def assert_poles_found(want, got, rtol):
    got = list(got)
    for p in want:
        k = int(np.argmin([abs(q - p) for q in got]))
        assert abs(got[k] - p) <= rtol * abs(p), (p, got[k])
        got.pop(k)


def test_the_hand_constants_are_the_issue_numbers():
    # the numbers of the issue's example (and of ROSS's forms for these parameters)
    assert KI == pytest.approx(27.86, rel=1e-3) and KS == pytest.approx(1.1145e5, rel=1e-3)


@pytest.mark.parametrize("speed_rpm", [0.0, 20000.0])
def test_closed_loop_poles_are_the_rigid_rotor_on_k_eq_c_eq(speed_rpm):
    poles = plant_poles(build(load(), loop="closed"), speed_rpm)
    want = rigid_poles(speed_rpm)
    low = poles[np.abs(poles) < 5 * np.max(np.abs(want))]
    assert low.size == want.size, "the rigid-body poles only, the shaft's bending far above"
    assert_poles_found(want, low, 1e-4)


def test_amplifier_bandwidth_adds_its_lag_to_the_loop():
    poles = plant_poles(build(load(bandwidth_hz=300.0), loop="closed"), 0.0)
    want = rigid_poles(0.0, bandwidth_hz=300.0)
    low = poles[np.abs(poles) < 5 * np.max(np.abs(want))]
    assert low.size == want.size
    assert_poles_found(want, low, 1e-4)


def test_avc_off_the_rotor_is_unstable_with_the_negative_stiffness_pole():
    rig = load()
    poles = plant_poles(build(rig, loop="open"), 0.0)
    real = np.sort(poles.real[np.abs(poles.imag) < 1e-6 * np.abs(poles)])[::-1]
    # translation (x, y) and tilt (x, y): four real right-half-plane poles, nothing else growing
    trans, tilt = math.sqrt(2 * KS / MASS), A * math.sqrt(2 * KS / ID)
    assert np.sum(poles.real > 1e-6 * np.max(np.abs(poles))) == 4
    np.testing.assert_allclose(real[:4], sorted([trans, trans, tilt, tilt], reverse=True), rtol=1e-5)
    result = rotorsim.stability(rig, np.linspace(0, 10000, 5), avc=False)
    assert not result.stable and result.unstable_ranges == [(0.0, 10000.0)]
    assert rotorsim.stability(rig, np.linspace(0, 10000, 5), avc=True).stable


def test_imbalance_response_is_the_translational_closed_form():
    speeds = np.linspace(500.0, 20000.0, 20)
    res = rotorsim.sweep(load(), speeds, avc=True, refine=False)
    node = int(np.argmin(np.abs(res.node_positions - L / 2)))
    w = speeds * 2 * math.pi / 60
    want = U * w ** 2 / (2 * K_EQ - MASS * w ** 2 + 2j * C_EQ * w)
    np.testing.assert_allclose(np.abs(res.node_x[:, node]), np.abs(want), rtol=1e-4)
    np.testing.assert_allclose(np.abs(res.node_y[:, node]), np.abs(want), rtol=1e-4)
    # the phase lag of a spring-damper: 0 well below resonance, towards 180 deg above
    lag = np.angle(res.node_x[:, node] / want)
    assert np.max(np.abs(np.angle(np.exp(1j * (lag - lag[0]))))) < 1e-4


@pytest.mark.filterwarnings("ignore:a peak near")   # a coarse grid on purpose
def test_geometry_and_constants_give_the_same_rotor():
    constants = {"ki": KI, "ks": KS}
    speeds = np.linspace(500.0, 20000.0, 7)
    a = rotorsim.sweep(load(), speeds, avc=True, refine=False)
    b = rotorsim.sweep(load(params=constants), speeds, avc=True, refine=False)
    np.testing.assert_allclose(b.node_x, a.node_x, rtol=1e-10)
    pa = np.sort_complex(plant_poles(build(load(), loop="open"), 3000.0))
    pb = np.sort_complex(plant_poles(build(load(params=constants), loop="open"), 3000.0))
    np.testing.assert_allclose(pb, pa, rtol=1e-9)


def test_stability_cli_names_the_unstable_range_with_avc_off(tmp_path, capsys):
    import yaml
    path = tmp_path / "amb.yaml"
    path.write_text(yaml.safe_dump(rig_dict()))
    assert main(["stability", str(path), "--avc", "off", "--from-rpm", "0", "--to-rpm", "6000",
                 "--points", "4"]) == 0
    out = capsys.readouterr().out
    assert "AVC off" in out and "UNSTABLE from 0 to 6000 rpm" in out


def test_shipped_amb_jeffcott_is_near_its_rigid_closed_forms():
    """rigs/amb_jeffcott.yaml's comments: rigid-rotor forms, within the shaft's flexibility."""
    rig = rotorsim.load_rig("rigs/amb_jeffcott.yaml")
    rho, length, r = 7830.0, 0.4, 0.02
    ro, ri, w = 0.075, 0.02, 0.03
    ms, md = rho * math.pi * r ** 2 * length, rho * math.pi * (ro ** 2 - ri ** 2) * w
    m = ms + md
    Id = ms * (length ** 2 / 12 + r ** 2 / 4) + md / 12 * (3 * (ro ** 2 + ri ** 2) + w ** 2)
    k, c, a = KI * 1e4 * 2.0 - KS, KI * 1e4 * 0.003, 0.2
    want = np.concatenate([np.roots([m, 2 * c, 2 * k]), np.roots([Id, 2 * a ** 2 * c, 2 * a ** 2 * k])])
    poles = plant_poles(build(rig, loop="closed"), 0.0)
    for p in want:
        assert np.min(np.abs(poles - p)) < 0.02 * abs(p)     # the shaft bends: 1 % here
    open_poles = plant_poles(build(rig, loop="open"), 0.0)
    np.testing.assert_allclose(np.sort(open_poles.real)[-4:],
                               [math.sqrt(2 * KS / m)] * 2 + [a * math.sqrt(2 * KS / Id)] * 2, rtol=1e-2)


def test_modes_of_a_bearingless_rotor_are_free_free():
    """`modes` gives the bare rotor's modes: without bearings, rigid-body modes at ~0 Hz and
    the free-free bending modes; Euler-Bernoulli free-free beam: (beta L)^2 sqrt(EI / (rho A L^4))
    with beta L = 4.73004, 7.85320 (Blevins, Formulas for Natural Frequency, table 8-1)."""
    data = rig_dict()
    length, od, E = 1.0, 0.02, 2.07e11
    data.update(beam="euler", disks=[], imbalance=[],
                materials={"steel": {"E": E, "nu": 0.29, "rho": RHO}},
                shaft=[{"length": length, "od": od, "material": "steel", "elements": 40}])
    for entry in data["sensors"] + data["actuators"]:
        entry["x"] = min(entry["x"], length)
    res = rotorsim.modes(rig_from_dict(data), 0.0, count=8)
    f = np.asarray(res.frequency_hz)
    rigid, bending = f[f < 1.0], f[f >= 1.0]
    assert rigid.size == 4 and np.all(rigid < 1e-2)
    EI, rhoA = E * math.pi * od ** 4 / 64, RHO * math.pi * od ** 2 / 4
    want = [bl ** 2 * math.sqrt(EI / (rhoA * length ** 4)) / (2 * math.pi) for bl in (4.73004, 7.85320)]
    np.testing.assert_allclose(bending[[0, 2]], want, rtol=1e-5)
    np.testing.assert_allclose(bending[[1, 3]], want, rtol=1e-5)     # x and y


@pytest.mark.parametrize("integral", [0.0, 300.0])
def test_pid_as_a_transfer_function_carries_a_static_load_without_offset(integral):
    """docs/actuators.md's PID, C(s) = kp + ki_c/s + kd s/(1 + tau s), as a transfer_function
    controller; a force at the centre moves the rigid rotor by F / (m s^2 + 2 (ki g_s C(s) - ks)):
    a PD offset 1 / (2 k_eq) at DC, none with the integral term."""
    tau = 1 / (2 * math.pi * 2000.0)
    data = rig_dict()
    loops = data["controller"]["loops"]
    data["controller"] = {"type": "transfer_function", "loops": loops,
                          "num": [integral, KP + integral * tau, KP * tau + KD] if integral else
                          [KP, KP * tau + KD],
                          "den": [0.0, 1.0, tau] if integral else [1.0, tau]}
    f = np.array([1e-3, 0.1, 3.0, 10.0])   # well below the bending modes: quasi-static bending
    h = rotorsim.frequency_response(rig_from_dict(data), 0.0, f"x={L / 2}:y", f"x={L / 2}:y", f).value
    s = 2j * math.pi * f
    C = KP + integral / s + KD * s / (1 + tau * s)
    want = 1 / (MASS * s ** 2 + 2 * (KI * AMP * GS * C - KS))
    # plus the stiff shaft's own static bending between the two AMBs (Timoshenko, centre load,
    # kappa = 6 (1 + nu) / (7 + 6 nu)): what remains once the integrator has centred the ends
    E, nu = 2.07e14, 0.29
    area, inertia = math.pi * OD ** 2 / 4, math.pi * OD ** 4 / 64
    kappa = 6 * (1 + nu) / (7 + 6 * nu)
    bending = L ** 3 / (48 * E * inertia) + L / (4 * kappa * E / (2 * (1 + nu)) * area)
    np.testing.assert_allclose(h, want + bending, rtol=1e-4)
    if integral:
        assert abs(h[0]) < 1e-4 / (2 * K_EQ)      # no offset at rest
    else:
        assert abs(h[0]) == pytest.approx(1 / (2 * (KI * AMP * GS * KP - KS)), rel=1e-4)


def test_sweep_and_runup_with_avc_off_say_the_loop_is_unstable():
    rig = load()
    with pytest.warns(RuntimeWarning, match=r"^the rotor with its actuators \(AVC off, zero command\) is unstable"):
        rotorsim.sweep(rig, np.linspace(0.0, 6000.0, 7), avc=False, refine=False)
    with pytest.warns(RuntimeWarning, match="unstable"):
        rotorsim.runup(rig, 0.0, 3000.0, 0.2, avc=False)


@pytest.mark.parametrize("integral", [False, True])
def test_check_gives_the_pd_offset_and_current_at_rest(tmp_path, capsys, integral):
    """A PD holds the rigid rotor off centre by x = -m g / (2 k_eq); its current then carries
    the weight share and the negative stiffness, (m g / 2 - ks x) / ki; a PID centres it."""
    import json

    import yaml
    data = rig_dict()
    if integral:
        loops = data["controller"]["loops"]
        tau, ki_c = 1e-4, 50.0    # kp + ki_c / s + kd s / (1 + tau s)
        data["controller"] = {"type": "transfer_function", "num": [ki_c, KP + ki_c * tau, KP * tau + KD],
                              "den": [0.0, 1.0, tau], "loops": loops}
    path = tmp_path / "amb.yaml"
    path.write_text(yaml.safe_dump(data))
    assert main(["check", str(path), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    g = 9.80665
    share = MASS * g / 2
    assert d["amb_static_loads"]["m2y"]["load_n"] == pytest.approx(share, rel=1e-9)
    assert d["amb_static_loads"]["m2y"]["static_current_a"] == pytest.approx(share / KI, rel=1e-9)
    if integral:
        assert d["amb_controller_offsets"] is None
        return
    off = d["amb_controller_offsets"]["m2y"]
    x = -share / K_EQ
    assert off["offset_m"] == pytest.approx(x, rel=1e-4)
    assert off["current_a"] == pytest.approx((share - KS * x) / KI, rel=1e-4)
    assert d["amb_controller_offsets"]["m1x"]["offset_m"] == 0.0


def test_check_says_when_the_static_offset_leaves_the_gap(capsys):
    """ROSS's AMB example has ki kp = ks exactly (kp = i0/g0 = 1000): k_eq = ki kp - ks = 0, no
    static stiffness, so any offset the solve gives is round-off over zero and far beyond the
    1 mm gap: check must say so; the AMB Jeffcott's -m g / (2 k_eq) = -85.7 um is within its
    0.5 mm gap and is printed plainly."""
    from rotorsim.cli import main
    assert main(["check", "rigs/amb_rotor_example.yaml"]) == 0
    out = capsys.readouterr().out
    offsets = [ln for ln in out.splitlines() if "off centre" in ln]
    assert offsets and all("BEYOND the 1000 um" in ln for ln in offsets)
    assert main(["check", "rigs/amb_jeffcott.yaml"]) == 0
    out = capsys.readouterr().out
    offsets = [ln for ln in out.splitlines() if "off centre" in ln]
    assert offsets and not any("BEYOND" in ln for ln in offsets)


def test_check_says_a_rotor_on_magnetic_bearings_alone_is_free_free_without_them(capsys):
    # no bearings, no supports: "cannot become unstable without actuators" would mislead
    from rotorsim.cli import main
    assert main(["check", "rigs/amb_jeffcott.yaml"]) == 0
    out = capsys.readouterr().out
    assert "nothing holds the rotor (no bearings, no supports)" in out and "cannot become unstable" not in out
