"""Crossovers that a fixed grid misses (issue 18): the digital NASA Lewis loop against an
independent z-domain loop, a lightly damped Jeffcott whose two gain crossovers lie inside one
grid step (closed form), an open-loop-unstable Jeffcott (negative stiffness under PD: the 0 Hz
phase crossover, the lower gain margin ks / (G kp), Nyquist P = 1) and the CLI's --speed-rpm."""
import json

import numpy as np
import pytest
import scipy.linalg as sla
import yaml
from scipy.optimize import brentq

import rotorsim
from rotorsim.cli import main
from rotorsim.rig import rig_from_dict

from design_helpers import C_DISK, G_ACT, G_SENSOR, K_SHAFT, M_DISK, jeffcott, jeffcott_dict

G = G_ACT * G_SENSOR


# --- (a) the sampled NASA Lewis loop, exactly in z ------------------------------------------------
T_S, DELAY = 1.0e-4, 1.0e-4          # 10 kHz, one sample of computation delay


def _z_domain_loop(rig):
    """L_ax1(f) of the exact discrete loop, built here: the open-loop plant (commands -> px, py)
    discretized by the zero-order hold (matrix exponential of the augmented matrix, Franklin,
    Powell & Workman, *Digital Control of Dynamic Systems*, 3rd ed., section 6.3), one sample of
    delay z^-1, the PD with its derivative filter by Tustin's rule, the loops' gains +-10 V/V,
    loop ax1 broken with the other three closed (Schur complement)."""
    acts = ["ax1", "ax2", "ay1", "ay2"]
    lin = rotorsim.linearize(rig, 0.0, inputs=acts, outputs=["px", "py"], loop="open")
    n, m = lin.A.shape[0], lin.B.shape[1]
    E = sla.expm(np.block([[lin.A, lin.B], [np.zeros((m, n + m))]]) * T_S)
    lam, V = np.linalg.eig(E[:n, :n])
    CV, WG = lin.C @ V, np.linalg.solve(V, E[:n, n:])
    kp, kd, wf = 5.06, 0.040, 2 * np.pi * 2000.0          # rigs/nasa_lewis_avc.yaml's controller
    gains = np.zeros((4, 2))
    gains[0, 0], gains[1, 0], gains[2, 1], gains[3, 1] = 10.0, -10.0, 10.0, -10.0

    def L1(f):
        z = np.exp(2j * np.pi * np.atleast_1d(np.asarray(f, float)) * T_S)
        Pd = np.einsum("ik,fk,kj->fij", CV, 1 / (z[:, None] - lam[None]), WG) / z[:, None, None]
        s = 2 / T_S * (z - 1) / (z + 1)
        Lu = (kp + kd * s / (1 + s / wf))[:, None, None] * (gains[None] @ Pd)
        return Lu[:, 0, 0] - (Lu[:, 0:1, 1:] @ np.linalg.solve(np.eye(3)[None] + Lu[:, 1:, 1:],
                                                               Lu[:, 1:, 0:1]))[:, 0, 0]
    return L1


def test_digital_nasa_margins_equal_the_exact_discrete_loop():
    """Issue 18's case: the loop crosses |L| = 1 at 369.5, 374.5, 434.3 and 435.6 Hz; the last two
    lie inside one 2.3 % step of the default grid.  A 100,000-point grid of the z-domain loop,
    each crossing refined by brentq, gives the smallest phase margin 87.283 deg at 435.60 Hz and
    the delay margin 0.5566 ms (the grid read gave 95.83 deg and 0.711 ms)."""
    rig = rotorsim.load_rig("rigs/nasa_lewis_avc.yaml", overrides={"controller.sample_rate_hz": 1 / T_S,
                                                                   "controller.delay_s": DELAY})
    L1 = _z_domain_loop(rig)
    f = np.geomspace(1.0, 0.4999 / T_S, 100_000)
    L = L1(f)
    g = np.log(np.abs(L))
    gc = [brentq(lambda x: np.log(abs(L1(x)[0])), f[k], f[k + 1], xtol=1e-12)
          for k in np.flatnonzero(np.sign(g[:-1]) != np.sign(g[1:]))]
    assert len(gc) == 4 and abs(gc[3] / gc[2] - 1) < 0.0031       # two crossings 0.3 % apart
    Lc = L1(np.array(gc))
    pm = np.rad2deg(np.angle(-Lc))
    dm = np.mod(np.angle(-Lc), 2 * np.pi) / (2 * np.pi * np.array(gc))
    k = int(np.argmin(pm))
    pc = [brentq(lambda x: L1(x)[0].imag, f[j], f[j + 1], xtol=1e-12)
          for j in np.flatnonzero((np.sign(L.imag[:-1]) != np.sign(L.imag[1:])) & (L.real[:-1] < 0))]
    gms = -20 * np.log10(np.abs(L1(np.array(pc))))
    gm = gms[np.argmin(np.abs(gms))]
    assert abs(pm[k] - 87.28) < 0.01 and abs(np.min(dm) - 0.557e-3) < 1e-6
    lp = rotorsim.margins(rig, [0.0]).loops[0]
    # the frequency response keeps the fundamental harmonic of the sampled loop (no aliases):
    # it and the exact discrete loop differ by the plant's response beyond 10 kHz
    assert abs(lp.phase_margin_deg[0] / pm[k] - 1) < 1e-6
    assert abs(lp.gain_crossover_hz[0] / gc[k] - 1) < 1e-8
    assert abs(lp.delay_margin_s[0] / np.min(dm) - 1) < 1e-6
    assert abs(lp.gain_margin_db[0] / gm - 1) < 1e-5
    # a grid 10 times finer finds the same: nothing left to find
    fine = rotorsim.margins(rig, [0.0], freq_hz=np.geomspace(1.0, 1.0e4, 4001)).loops[0]
    assert abs(fine.phase_margin_deg[0] / lp.phase_margin_deg[0] - 1) < 1e-9


# --- (b) two gain crossovers inside one grid step: a lightly damped Jeffcott under P control -------
def _quadratic_crossovers(kp, kd, k=K_SHAFT):
    """w where G^2 (kp^2 + kd^2 w^2) = (k - m w^2)^2 + c^2 w^2, a quadratic in w^2."""
    r = np.roots([M_DISK ** 2, C_DISK ** 2 - 2 * k * M_DISK - G ** 2 * kd ** 2, k ** 2 - G ** 2 * kp ** 2])
    return np.sort(np.sqrt(r[(np.abs(r.imag) < 1e-9 * np.abs(r)) & (r.real > 0)].real))


def test_a_resonant_pair_of_gain_crossovers_inside_one_grid_step_is_found():
    """|L| = G kp / |k - m w^2 + i c w| peaks at 1.2 on the shaft's resonance (zeta 0.0072): it is
    above 1 only over 0.9 Hz around 88.5 Hz, between two points of the default grid (87.1 and
    89.1 Hz).  Both crossovers and their phase margins, by hand (no delay):
    arg L = -arg(k - m w^2 + i c w)."""
    wn = np.sqrt(K_SHAFT / M_DISK)
    kp = 1.2 * C_DISK * wn / G
    w1, w2 = _quadratic_crossovers(kp, 0.0)
    grid = np.geomspace(1.0, 1.0e4, 401)
    assert not np.any((grid > w1 / (2 * np.pi)) & (grid < w2 / (2 * np.pi)))      # the grid cannot see them
    pm = [180.0 - np.rad2deg(np.arctan2(C_DISK * w, K_SHAFT - M_DISK * w ** 2)) for w in (w1, w2)]
    lp = rotorsim.margins(jeffcott(controller={"type": "pd", "kp": kp, "kd": 0.0}), [0.0]).loops[0]
    k = int(np.argmin(pm))
    assert abs(lp.phase_margin_deg[0] / pm[k] - 1) < 1e-9
    assert abs(lp.gain_crossover_hz[0] / ((w1, w2)[k] / (2 * np.pi)) - 1) < 1e-9
    dm = min(np.deg2rad(p) / w for p, w in zip(pm, (w1, w2)))
    assert abs(lp.delay_margin_s[0] / dm - 1) < 1e-9
    assert not np.isfinite(lp.gain_margin_db[0])           # arg L > -180 deg: no phase crossover


# --- (c) negative stiffness: open loop unstable, PD stabilizes ----------------------------------
KS = 1.0e6                      # N/m, the net negative stiffness


def _unstable_jeffcott(kp, kd, delay=None):
    """The Jeffcott with each actuator adding K_SHAFT + KS of negative stiffness: the plant
    m s^2 + c s - KS per plane (a magnetic bearing's)."""
    data = jeffcott_dict(controller={"type": "pd", "kp": kp, "kd": kd, **({"delay_s": delay} if delay else {})})
    for a in data["actuators"]:
        a["params"]["motion"] = {"num": [K_SHAFT + KS], "den": [1.0]}
        a["params"]["allow_unstable"] = True
    return data


def _growing(lam):
    """Growing poles, counted directly: the massless shaft's 1e10 rad/s modes carry round-off
    real parts of 1e-6 1/s, the growing ones here are above 100 1/s."""
    return int(np.sum(lam.real > 1e-6 * np.abs(lam)))


def test_open_loop_unstable_loop_has_a_lower_gain_margin_at_0_hz():
    """L = G (kp + kd s) e^{-s T} / (m s^2 + c s - ks): L(0) = -G kp / ks is on the negative real
    axis, so lowering the gain by ks / (G kp) destabilizes (Maciejowski, *Multivariable Feedback
    Design*, 1989, 2.8: P = 1 growing pole, one counterclockwise encirclement of -1)."""
    kp, kd, delay = 3.0 * KS / G, 0.054, 1.0e-4
    rig = rig_from_dict(_unstable_jeffcott(kp, kd, delay), source="<unstable jeffcott>")
    res = rotorsim.margins(rig, [0.0])
    lp = res.loops[0]
    assert abs(lp.lower_gain_margin_db[0] - 20 * np.log10(KS / (G * kp))) < 1e-9     # -9.54 dB
    assert lp.lower_phase_crossover_hz[0] == 0.0
    # the upper one: arg L = -180 deg at w > 0 (the delay), by hand
    def phase(w):
        return np.arctan2(kd * w, kp) - np.arctan2(C_DISK * w, -KS - M_DISK * w ** 2) - w * delay
    wpc = brentq(lambda w: np.mod(phase(w) + np.pi, 2 * np.pi) - np.pi, 2 * np.pi * 50, 2 * np.pi * 5e3,
                 xtol=1e-13)
    mag = G * np.hypot(kp, kd * wpc) / np.hypot(KS + M_DISK * wpc ** 2, C_DISK * wpc)
    assert abs(lp.upper_gain_margin_db[0] / (-20 * np.log10(mag)) - 1) < 1e-8
    assert abs(lp.upper_phase_crossover_hz[0] / (wpc / (2 * np.pi)) - 1) < 1e-8
    (wgc,) = _quadratic_crossovers(kp, kd, k=-KS)
    pm = 180.0 + np.rad2deg(phase(wgc))
    assert abs(lp.phase_margin_deg[0] / pm - 1) < 1e-8
    assert lp.gain_margin_db[0] == lp.lower_gain_margin_db[0]      # the nearer 0 dB here
    assert lp.open_loop_unstable_poles[0] == 1 and lp.encirclements[0] == 1
    assert res.nyquist_counted[0] and res.closed_loop_unstable_poles[0] == 0
    # the eigenvalues agree (the delay as its Pade approximant): the closed loop is stable, the
    # open loop (commands zero) has one growing pole per plane
    assert _growing(rotorsim.linearize(rig, 0.0).poles()) == 0
    assert _growing(rotorsim.linearize(rig, 0.0, loop="open").poles()) == 2
    assert "lowering the gain" in res.summary() and "closed loop stable" in res.summary()
    d = res.to_dict()["loops"][0]
    assert d["open_loop_unstable_poles"] == [1] and d["lower_phase_crossover_hz"] == [0.0]


def test_too_little_stiffness_is_counted_unstable_as_the_eigenvalues_say():
    """G kp < ks: the loop cannot hold the negative stiffness; |L(0)| < 1, no encirclement, the
    Nyquist count gives Z = 1 growing pole per plane (two over both), as the eigenvalues do."""
    rig = rig_from_dict(_unstable_jeffcott(0.5 * KS / G, 0.054), source="<weak>")
    res = rotorsim.margins(rig, [0.0])
    assert res.nyquist_counted[0] and res.closed_loop_unstable_poles[0] == 2
    assert _growing(rotorsim.linearize(rig, 0.0).poles()) == 2
    assert "CLOSED LOOP UNSTABLE" in res.summary()


def test_cli_one_speed(tmp_path, capsys):
    rig_file = tmp_path / "u.yaml"
    rig_file.write_text(yaml.safe_dump(_unstable_jeffcott(3.0 * KS / G, 0.054)))
    assert main(["margins", str(rig_file), "--speed-rpm", "0", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["speed_rpm"] == [0.0]
    assert abs(data["loops"][0]["lower_gain_margin_db"][0] - 20 * np.log10(1 / 3)) < 1e-9
    code = main(["margins", str(rig_file), "--speed-rpm", "0", "--from-rpm", "0", "--out", str(tmp_path / "bad")])
    err = capsys.readouterr().err
    assert code == 2 and "--speed-rpm" in err and "Traceback" not in err
    assert not (tmp_path / "bad").exists()


@pytest.mark.parametrize("offset", [0.0, 0.37])
def test_seeds_sample_every_lightly_damped_pole(offset):
    """Each lightly damped pole puts its frequency and +-0.5, 1 half-power half-widths on the grid."""
    from rotorsim.analysis.crossovers import seed_frequencies
    w, sigma = 2 * np.pi * (100.0 + offset), 0.5
    f = seed_frequencies([-sigma + 1j * w, -sigma - 1j * w, -1e3 + 1j * 10.0, -0.2 * w + 1j * w], 1.0, 1e4)
    expected = (w + sigma * np.array([-1, -0.5, 0, 0.5, 1])) / (2 * np.pi)
    assert np.allclose(f, expected, rtol=1e-14)          # the better damped poles seed nothing


def test_a_sensitivity_peak_narrower_than_the_grid_is_refined():
    """P control with a delay of a quarter period at the shaft's resonance: there L passes 0.8 from
    -1 (|L| peaks at 0.8, arg L = -180 deg), a |S| peak of 5 only 1.4 % wide.  Against the closed
    form |1 / (1 + G kp e^{-i w T} / (k - m w^2 + i c w))| on a dense grid and golden section."""
    wn = np.sqrt(K_SHAFT / M_DISK)
    kp, delay = 0.8 * C_DISK * wn / G, np.pi / (2 * wn)

    def sens(w):
        return np.abs(1 / (1 + G * kp * np.exp(-1j * w * delay) / (K_SHAFT - M_DISK * w ** 2 + 1j * C_DISK * w)))
    w = np.linspace(0.95 * wn, 1.05 * wn, 200_001)
    k = int(np.argmax(sens(w)))
    from scipy.optimize import minimize_scalar
    best = minimize_scalar(lambda v: -sens(v), bracket=(w[k - 1], w[k], w[k + 1]), tol=1e-12)
    ref, ref_hz = -best.fun, best.x / (2 * np.pi)
    grid = np.geomspace(1.0, 1.0e4, 401)
    assert np.max(sens(2 * np.pi * grid)) < 0.9 * ref                # the grid alone under-reports it
    res = rotorsim.margins(jeffcott(controller={"type": "pd", "kp": kp, "kd": 0.0}), [0.0], delay_s=delay)
    lp = res.loops[0]
    assert abs(lp.sensitivity_peak[0] / ref - 1) < 1e-8 and abs(lp.sensitivity_peak_hz[0] / ref_hz - 1) < 1e-5
    assert abs(res.sensitivity_peak_mimo[0] / ref - 1) < 1e-8          # decoupled planes: the same peak
    assert res.nyquist_counted[0] and res.closed_loop_unstable_poles[0] == 0


def test_nyquist_count_equals_the_sampled_loops_growing_eigenvalues():
    """nasa_lewis_avc sampled at 5 kHz with 0.3 ms of delay destabilizes its 437..470 Hz modes: the
    Nyquist count Z = P - N from the frequency response equals the number of growing eigenvalues
    of the exactly discretized closed loop (rotorsim/plant/digital.py, |z| > 1): 4 at 0 rpm (the
    isotropic rotor's x and y pairs), 2 at 3000 rpm (one whirl of the split pair)."""
    from rotorsim.analysis.stability import plant_growing
    rig = rotorsim.load_rig("rigs/nasa_lewis_avc.yaml", overrides={"controller.sample_rate_hz": 5e3,
                                                                   "controller.delay_s": 3e-4})
    speeds = [0.0, 3000.0]
    res = rotorsim.margins(rig, speeds)
    plant = rotorsim.build(rig)
    growing = [int(np.sum(plant_growing(plant, s)[1])) for s in speeds]
    assert growing == [4, 2]
    assert np.all(res.nyquist_counted) and res.closed_loop_unstable_poles.tolist() == growing
    assert "CLOSED LOOP UNSTABLE" in res.summary()


def test_a_notch_filters_pair_of_crossovers_is_found():
    """A 20 dB notch 2 Hz wide at 395 Hz where |L| is near 1 (PD on the Jeffcott): |L| dips below 1
    and back within 1.4 % (392.43, 397.96 Hz), a crossing pair at the controller's lightly damped
    zeros.  Against the closed form L = G (kp + kd s) N(s) / (m s^2 + c s + k), N the notch of
    docs/control.md, every sign change of log|L| on a 2,000,001-point grid refined by brentq."""
    kp, kd, f0, width, depth = 100.0, 0.5, 395.0, 2.0, 20.0
    rig = jeffcott(controller={"type": "pd", "kp": kp, "kd": kd,
                               "filters": [{"type": "notch", "freq_hz": f0, "width_hz": width, "depth_db": depth}]})
    w0, zp = 2 * np.pi * f0, width / (2 * f0)
    zz = zp * 10 ** (-depth / 20)

    def L(f):
        s = 2j * np.pi * np.asarray(f, float)
        notch = (s ** 2 + 2 * zz * w0 * s + w0 ** 2) / (s ** 2 + 2 * zp * w0 * s + w0 ** 2)
        return G * (kp + kd * s) * notch / (M_DISK * s ** 2 + C_DISK * s + K_SHAFT)
    f = np.geomspace(1.0, 1.0e4, 2_000_001)
    g = np.log(np.abs(L(f)))
    gc = [brentq(lambda x: np.log(abs(L(x))), f[k], f[k + 1], xtol=1e-13)
          for k in np.flatnonzero(np.sign(g[:-1]) != np.sign(g[1:]))]
    assert len(gc) == 3 and 1.01 < gc[1] / gc[0] < 1.02
    grid = np.geomspace(1.0, 1.0e4, 401)
    assert not np.any((grid > gc[0]) & (grid < gc[1]))           # between two points of the default grid
    pm = np.rad2deg(np.angle(-L(np.array(gc))))
    lp = rotorsim.margins(rig, [0.0]).loops[0]
    k = int(np.argmin(pm))
    assert k in (0, 1) and abs(lp.phase_margin_deg[0] / pm[k] - 1) < 1e-8
    assert abs(lp.gain_crossover_hz[0] / gc[k] - 1) < 1e-9
    dm = np.mod(np.deg2rad(pm), 2 * np.pi) / (2 * np.pi * np.array(gc))
    assert abs(lp.delay_margin_s[0] / np.min(dm) - 1) < 1e-8


def test_a_pole_the_other_loop_creates_is_a_seed_and_its_crossover_pair_is_found():
    """Two P loops on one plane (px -> ax, px -> ax2, gains 1 and g): with ax2's loop closed the
    x plane is m s^2 + c s + k' (k' = k + G kp g: 2.25 k, 132.7 Hz, zeta 0.0048), a pole the
    open-loop plant (88.5 Hz) does not have.  Broken at ax, L = G kp / (m s^2 + c s + k') peaks
    at 1.2 there: two crossovers 0.6 % apart between two grid points, by hand."""
    from rotorsim.analysis.margins_poles import cut_loop_poles
    kprime = 2.25 * K_SHAFT
    wp = np.sqrt(kprime / M_DISK)
    kp = 1.2 * C_DISK * wp / G
    g = (kprime - K_SHAFT) / (G * kp)
    data = jeffcott_dict(controller={"type": "pd", "kp": kp, "kd": 0.0})
    second = {**data["actuators"][0], "name": "ax2"}
    data["actuators"].insert(1, second)
    data["controller"]["loops"].insert(1, {"sensor": "px", "actuator": "ax2", "gain": g})
    rig = rig_from_dict(data, source="<two loops>")
    poles = cut_loop_poles(rotorsim.build(rig), 0.0, "ax")
    ref = np.roots([M_DISK, C_DISK, kprime])
    # the seed is L's own pole (the eigenvalues of the first-order loop carry the FE model's
    # 1e-7: the seeds need only be near)
    assert all(np.min(np.abs(poles - r)) < 1e-6 * abs(r) for r in ref)
    w1, w2 = _quadratic_crossovers(kp, 0.0, k=kprime)
    grid = np.geomspace(1.0, 1.0e4, 401)
    assert not np.any((grid > w1 / (2 * np.pi)) & (grid < w2 / (2 * np.pi)))
    pm = [180.0 - np.rad2deg(np.arctan2(C_DISK * w, kprime - M_DISK * w ** 2)) for w in (w1, w2)]
    lp = rotorsim.margins(rig, [0.0]).loops[0]
    assert lp.actuator == "ax"
    k = int(np.argmin(pm))
    assert abs(lp.phase_margin_deg[0] / pm[k] - 1) < 1e-9
    assert abs(lp.gain_crossover_hz[0] / ((w1, w2)[k] / (2 * np.pi)) - 1) < 1e-9
