"""Issue 13 item 3: models double precision cannot carry are refused with the key path.

The reference for an accepted light housing is an independent limit: a massless
housing is a spring-damper in series with the bearing, solved here by condensing
the housing DOFs out of the quadratic eigenproblem at each eigenvalue (fixed-point
on the dense determinant), not by rotorsim's solvers.
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

import rotorsim
from rotorsim.analysis.eigen import RESIDUAL_LIMIT, backward_error, damped_modes, system_at
from rotorsim.errors import InputError
from rotorsim.plant.conditioning import GYRO_RATIO, MASS_SPREAD

RIGS = Path(__file__).resolve().parents[1] / "rigs"


def _rig(tmp_path, name, pattern, repl):
    text = (RIGS / name).read_text()
    new, n = re.subn(pattern, repl, text, count=1)
    assert n == 1
    path = tmp_path / "rig.yaml"
    path.write_text(new)
    return rotorsim.load_rig(str(path))


def _refusal(rig):
    with pytest.raises(InputError) as err:
        rotorsim.build(rig)
    return err.value.problems[0]


@pytest.mark.parametrize("mass", ["1e-20", "1e-50", "1e-100", "1e-300"])
def test_light_housing_refused_with_its_key(tmp_path, mass):
    rig = _rig(tmp_path, "housing_example.yaml", r"housing: \{mass: 2.5,", f"housing: {{mass: {mass},")
    p = _refusal(rig)
    assert p.key_path == "bearings[0].housing.mass" and p.value == float(mass)
    assert f"{MASS_SPREAD:.0e}" in p.expected


@pytest.mark.parametrize("key, value, path", [("mass", "1e300", "disks[0].mass"), ("Id", "1e300", "disks[0].Id"),
                                              ("Ip", "1e308", "disks[0].Ip"), ("Ip", "1e30", "disks[0].Ip")])
def test_extreme_disk_refused(tmp_path, key, value, path):
    props = {"mass": "6.0", "Ip": "0.03", "Id": "0.015", key: value}
    disk = "{name: disk, x: 0.48, " + ", ".join(f"{k}: {v}" for k, v in props.items()) + "}"
    rig = _rig(tmp_path, "nasa_lewis_avc.yaml", r"\{name: disk, x: 0\.48[^}]*\}", disk)
    p = _refusal(rig)
    assert p.key_path == path and p.value == float(value)


def test_gyroscopic_ratio_of_shipped_rigs_is_physical():
    """The shipped rigs sit far inside the gyroscopic rule (a rigid body has Ip <= 2 Id)."""
    from rotorsim.plant.conditioning import _kinds, _row_max
    for f in sorted(RIGS.glob("*.yaml")):
        st = rotorsim.build(rotorsim.load_rig(str(f))).structure
        _, rot = _kinds(st.layout, st.free)
        mask = np.zeros(st.mats.n, bool)
        mask[rot] = True
        ratio = _row_max(np.abs(st.mats.G), st.mats.bw, mask)[rot] / st.mats.M[st.mats.bw][rot]
        assert np.max(ratio) <= 2.0 + 1e-9 < GYRO_RATIO, f.name


def test_huge_imbalance_refused(tmp_path):
    rig = _rig(tmp_path, "nasa_lewis_avc.yaml", r"amount: 5\.0e-5", "amount: 1e308")
    p = _refusal(rig)
    assert p.key_path == "imbalance[0].amount"
    # the limit is the rotor's mass times its length: shaft + disk of the surrogate, 0.5 m
    limit = float(re.search(r"\(([0-9.]+) kg m", p.expected).group(1))
    plant = rotorsim.build(rotorsim.load_rig(str(RIGS / "nasa_lewis_avc.yaml")))
    shaft = 7830.0 * np.pi / 4 * 0.025**2 * 0.5
    disk = 7830.0 * np.pi / 4 * (0.20**2 - 0.025**2) * 0.025
    assert limit == pytest.approx((shaft + disk) * 0.5, rel=1e-3)
    assert plant is not None


def _massless_housing_modes(plant, speed_rpm):
    """Eigenvalues of the housing example with its housing mass set to zero, by
    condensing the housing DOFs (static in mass, dynamic in damping) and solving the
    remaining nonlinear eigenproblem by Newton on the smallest singular value."""
    st = plant.structure
    M, D, K = (st.mats.to_dense(a) for a in system_at(st.mats, speed_rpm))
    h = np.array([st.free_index[d] for d in (st.layout.housing_dof["b1"], st.layout.housing_dof["b1"] + 1)])
    r = np.setdiff1d(np.arange(M.shape[0]), h)
    M[np.ix_(h, h)] = 0.0

    def P(s):
        A = s * s * M + s * D + K
        Arr, Arh, Ahr, Ahh = A[np.ix_(r, r)], A[np.ix_(r, h)], A[np.ix_(h, r)], A[np.ix_(h, h)]
        return Arr - Arh @ np.linalg.solve(Ahh, Ahr)

    return P


def test_light_housing_accepted_is_right(tmp_path):
    """1e-10 kg passes (mass spread 8e-12 of the disk's), and its modes are the massless
    limit's: det of the condensed pencil vanishes at each returned eigenvalue."""
    rig = _rig(tmp_path, "housing_example.yaml", r"housing: \{mass: 2.5,", "housing: {mass: 1e-10,")
    plant = rotorsim.build(rig)
    st = plant.structure
    px, py = st.pairs()
    ms = damped_modes(st.mats, 3000.0, 4, px, py)
    P = _massless_housing_modes(plant, 3000.0)
    for s in ms.eigenvalues:
        sv = np.linalg.svd(P(s), compute_uv=False)
        assert sv[-1] / sv[0] < 1e-9       # an eigenvalue of the massless model to ~9 digits
    # the residual rule that passes it
    M, D, K = system_at(st.mats, 3000.0)
    assert np.max(backward_error(M, D, K, st.mats.bw, ms.eigenvalues, ms.shapes)) < RESIDUAL_LIMIT


def test_light_housing_modes_reach_the_massless_limit_with_the_rule_lifted(tmp_path, monkeypatch):
    """With the a-priori rule lifted, a 1e-20 kg housing (whose companion-matrix modes had
    negative damping ratios) gives the modes of the massless limit: the dense solve is
    shift-inverted, so the low modes keep their relative accuracy next to a 1e20 spread.
    Reference: the same rig with 1e-8 kg, whose housing mode is far above the first four."""
    import rotorsim.plant.conditioning as cond
    monkeypatch.setattr(cond, "MASS_SPREAD", 1e320)
    light = rotorsim.modes(rotorsim.build(_rig(tmp_path, "housing_example.yaml", r"housing: \{mass: 2.5,",
                                                "housing: {mass: 1e-20,")), 3000.0, count=4)
    ref = rotorsim.modes(rotorsim.build(_rig(tmp_path, "housing_example.yaml", r"housing: \{mass: 2.5,",
                                              "housing: {mass: 1e-8,")), 3000.0, count=4)
    np.testing.assert_allclose(light.frequency_hz, ref.frequency_hz, rtol=1e-7)
    np.testing.assert_allclose(light.damping_ratio, ref.damping_ratio, rtol=1e-5)
    assert np.all(light.damping_ratio > 0)


def test_residual_check_refuses_wrong_modes(tmp_path, monkeypatch):
    """Eigenpairs that do not solve the model (here: eigenvalues moved by 0.1 %, as round-off
    of a model beyond double precision moves them) are refused naming the rig, never returned."""
    import rotorsim.analysis.eigen as eigen
    solve = eigen._dense_modes
    monkeypatch.setattr(eigen, "_dense_modes", lambda *a, **k: (lambda lv: (lv[0] * 1.001, lv[1]))(solve(*a, **k)))
    rig = _rig(tmp_path, "housing_example.yaml", r"housing: \{mass: 2.5,", "housing: {mass: 2.5,")
    plant = rotorsim.build(rig)
    with pytest.raises(InputError) as err:
        rotorsim.modes(plant, 3000.0, count=4, method="dense")
    assert "residual" in str(err.value) and str(rig.source) in str(err.value)


def test_cli_light_housing_exit_2(tmp_path, capsys):
    from rotorsim.cli import main
    rig = _rig(tmp_path, "housing_example.yaml", r"housing: \{mass: 2.5,", "housing: {mass: 1e-50,")
    assert main(["modes", str(rig.source), "--speed-rpm", "3000"]) == 2
    err = capsys.readouterr().err
    assert "bearings[0].housing.mass" in err and "Traceback" not in err
