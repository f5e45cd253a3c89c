"""Sweeps that never miss a peak (issue 11 items 1-2): refinement round every peak and
damped critical speed, the half-power amplification factor, ``--no-refine``.

References: a single-mode (Jeffcott-like) rotor whose peak and half-power points follow
from the closed-form SDOF imbalance response; dense local sweeps solved independently.
"""
import json

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

import rotorsim
from rotorsim.cli import main
from rotorsim.fe.assembly import RPM
from rotorsim.rig import rig_from_dict

STEEL = {"E": 211.0e9, "G": 81.2e9, "rho": 7810.0}
HOLLOW = {
    "name": "hollow shaft 1.2 m", "materials": {"steel": STEEL},
    "shaft": [{"length": 1.2, "od": 0.08, "id": 0.03, "material": "steel", "elements": 12}],
    "disks": [{"name": "d1", "x": 0.6, "od": 0.4, "id": 0.08, "width": 0.08, "material": "steel"}],
    "bearings": [{"name": f"b{i}", "x": x, "kxx": 1e8, "kyy": 1e8, "cxx": 1e3, "cyy": 1e3}
                 for i, x in ((1, 0.0), (2, 1.2))],
    "imbalance": [{"x": 0.6, "amount": 1e-4}],
}
# single mode: a short, very stiff shaft (bending 1.6e-5 of the bearings' stiffness away) on
# two soft isotropic bearings, imbalance at the centre: only the rigid translation is excited
K_B, DISK, U = 1.0e5, 50.0, 1.0e-3
SHAFT_MASS = np.pi / 4 * 0.2 ** 2 * 0.4 * STEEL["rho"]
MASS = SHAFT_MASS + DISK
WN = np.sqrt(2 * K_B / MASS)


def jeffcott(zeta):
    c = zeta * np.sqrt(2 * K_B * MASS)      # each bearing: total damping 2 zeta sqrt(k m)
    return rig_from_dict({
        "name": "single mode", "materials": {"steel": STEEL},
        "shaft": [{"length": 0.4, "od": 0.2, "material": "steel", "elements": 4}],
        "disks": [{"name": "d", "x": 0.2, "mass": DISK, "Ip": 0.5, "Id": 0.3}],
        "bearings": [{"name": f"b{i}", "x": x, "kxx": K_B, "kyy": K_B, "cxx": c, "cyy": c}
                     for i, x in ((1, 0.0), (2, 0.4))],
        "imbalance": [{"x": 0.2, "amount": U}],
    }, source="<jeffcott>")


def sdof(r, zeta):
    """Imbalance response of the single mode per (U / M): r^2 / |1 - r^2 + 2 i zeta r|."""
    return r * r / np.abs(1 - r * r + 2j * zeta * r)


def sdof_half_power_af(zeta):
    """The half-power AF the method must return for this curve (its own bias included)."""
    peak = minimize_scalar(lambda r: -sdof(r, zeta), bounds=(0.5, 2.0), method="bounded",
                           options={"xatol": 1e-12}).x
    level = sdof(peak, zeta) / np.sqrt(2)
    r1 = brentq(lambda r: sdof(r, zeta) - level, 0.3, peak, xtol=1e-14)
    r2 = brentq(lambda r: sdof(r, zeta) - level, peak, 5.0, xtol=1e-14)
    return peak / (r2 - r1)


def orbit_peaks(res):
    return res.peaks_of(len(res.probes))


@pytest.mark.parametrize("zeta", [0.01, 0.03, 0.1])
def test_half_power_af_of_a_single_mode(zeta):
    n = WN / RPM
    res = rotorsim.sweep(jeffcott(zeta), np.linspace(0.2 * n, 3 * n, 141))
    (pk,) = orbit_peaks(res)
    exact = sdof_half_power_af(zeta)
    assert pk.amplification_factor == pytest.approx(exact, rel=2e-3)
    # the half-power estimate's bias against 1 / (2 zeta) is what the SDOF curve gives
    bias = exact * 2 * zeta - 1
    assert abs(pk.amplification_factor * 2 * zeta - 1 - bias) < 2e-3
    # the peak speed and amplitude: r = 1 / sqrt(1 - 2 zeta^2), A = (U/M) / (2 zeta sqrt(1 - zeta^2))
    assert pk.speed_rpm == pytest.approx(n / np.sqrt(1 - 2 * zeta ** 2), rel=1e-3)
    assert pk.amplitude == pytest.approx(U / MASS / (2 * zeta * np.sqrt(1 - zeta ** 2)), rel=2e-3)


def test_a_1e4_damped_peak_from_a_20_rpm_grid_is_found_to_0p1_percent():
    zeta = 1e-4
    n = WN / RPM
    grid = np.arange(0.0, 3 * n, 20.0)
    res = rotorsim.sweep(jeffcott(zeta), grid)
    (pk,) = orbit_peaks(res)
    exact = U / MASS / (2 * zeta * np.sqrt(1 - zeta ** 2))
    # the dense local solve (an independent sweep at 1e-4 rpm spacing round the peak)
    fine_speeds = np.linspace(pk.speed_rpm - 0.5, pk.speed_rpm + 0.5, 10001)
    fine = rotorsim.sweep(jeffcott(zeta), fine_speeds, refine=False)
    dense = np.max(fine.major_semi_axis)
    assert abs(pk.amplitude / dense - 1) < 1e-3
    assert abs(pk.amplitude / exact - 1) < 2e-3
    assert res.added_speeds_rpm.size > 0 and set(grid) <= set(res.speed_rpm)
    grid_only = rotorsim.sweep(jeffcott(zeta), grid, refine=False)
    assert np.max(grid_only.major_semi_axis) < 0.5 * dense          # what the grid alone reports


def test_hollow_shaft_example_of_the_issue():
    rig = rig_from_dict(HOLLOW, source="<hollow>")
    grid = np.linspace(0, 12000, 601)
    res = rotorsim.sweep(rig, grid)
    top = max(orbit_peaks(res), key=lambda p: p.amplitude)
    fine_speeds = np.linspace(top.speed_rpm - 1.0, top.speed_rpm + 1.0, 20001)
    fine = rotorsim.sweep(rig, fine_speeds, refine=False)
    k = int(np.argmax(np.max(fine.major_semi_axis, axis=1)))
    assert abs(top.amplitude / np.max(fine.major_semi_axis) - 1) < 1e-3
    assert abs(top.speed_rpm / fine_speeds[k] - 1) < 1e-3
    with pytest.warns(RuntimeWarning, match="narrower than the grid step 20 rpm"):
        coarse = rotorsim.sweep(rig, grid, refine=False)
    assert np.max(coarse.major_semi_axis) < top.amplitude / 10      # the under-report of the issue
    # AF ~ 1 / (2 zeta) of that mode, zeta from its eigenvalue at the critical speed
    zeta = rotorsim.modes(rig, top.speed_rpm, count=2).damping_ratio[1]
    assert top.amplification_factor == pytest.approx(1 / (2 * zeta), rel=0.02)


def test_closed_loop_sweep_is_refined_too():
    rig = rotorsim.load_rig("rigs/nasa_lewis_avc.yaml")
    res = rotorsim.sweep(rig, np.linspace(0, 12000, 41), avc=True)
    i = [p.name for p in res.probes].index("disk_x")
    top = max(res.peaks_of(i), key=lambda p: p.amplitude)
    fine_speeds = np.linspace(top.speed_rpm - 30.0, top.speed_rpm + 30.0, 601)
    fine = np.abs(rotorsim.sweep(rig, fine_speeds, avc=True, refine=False).station("disk_x"))
    assert abs(top.amplitude / fine.max() - 1) < 1e-3
    assert res.added_speeds_rpm.size > 0


def test_cli_json_has_peaks_and_no_refine_warns(tmp_path, capsys):
    path = tmp_path / "hollow.json"
    path.write_text(json.dumps(HOLLOW))
    assert main(["sweep", str(path), "--from-rpm", "2000", "--to-rpm", "4000", "--points", "101",
                 "--at", "0.6", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    st = d["stations"][0]
    assert set(st["peaks"][0]) == {"speed_rpm", "amplitude_m", "amplification_factor", "converged"}
    assert d["refined"] and len(d["speed_rpm"]) == 101 + len(d["added_speeds_rpm"])
    assert main(["sweep", str(path), "--from-rpm", "2000", "--to-rpm", "4000", "--points", "101",
                 "--no-refine", "--json"]) == 0
    out = capsys.readouterr()
    assert "narrower than the grid step 20 rpm" in out.err
    assert len(json.loads(out.out)["speed_rpm"]) == 101


def test_a_studys_amplification_factor_column_is_the_sdof_half_power_af(tmp_path):
    """The study column ``sweep.S.amplification_factor`` (issue 12 item 2) per case of a
    damping scan of the single-mode rotor, against the closed-form SDOF curve's."""
    import yaml
    from rotorsim.study import study_from_dict
    rig = jeffcott(0.05)
    data = {"name": "single mode", "materials": {"steel": STEEL},
            "shaft": [{"length": 0.4, "od": 0.2, "material": "steel", "elements": 4}],
            "disks": [{"name": "d", "x": 0.2, "mass": DISK, "Ip": 0.5, "Id": 0.3}],
            "bearings": [{"name": b.name, "x": b.x, "kxx": K_B, "kyy": K_B, "cxx": 1.0, "cyy": 1.0}
                         for b in rig.bearings],
            "imbalance": [{"x": 0.2, "amount": U}]}
    (tmp_path / "one.yaml").write_text(yaml.safe_dump(data))
    zetas = [0.02, 0.08]
    cs = [z * np.sqrt(2 * K_B * MASS) for z in zetas]
    n = WN / RPM
    spec = study_from_dict({"rig": "one.yaml", "combine": "paired",
                            "vary": [{"key": f"bearings[{i}].{c}", "values": cs} for i in (0, 1) for c in ("cxx", "cyy")],
                            "compute": [{"analysis": "sweep", "from_rpm": 0.2 * n, "to_rpm": 3 * n, "points": 141,
                                         "at": [0.2]}]}, "scan.yaml", base=tmp_path)
    rows = rotorsim.study(spec).rows
    for z, row in zip(zetas, rows):
        assert row["status"] == "ok"
        assert row["sweep.x_0.2_x.amplification_factor"] == pytest.approx(sdof_half_power_af(z), rel=2e-3)
