"""Published and closed-form numbers: Friswell 5.9.1, Nelson & McVaugh, simply supported shafts."""
import json
from pathlib import Path

import numpy as np
import pytest

import rotorsim
from rotorsim.model.sections import area_and_inertia, cowper_shear_coefficient

from fe_helpers import STEEL, uniform_shaft

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "validation"
COPY = ROOT / "tests" / "data" / "validation"   # the same files, for checkouts without ../shared


def _validation(name):
    path = SHARED / name if (SHARED / name).exists() else COPY / name
    return json.loads(path.read_text())


@pytest.mark.parametrize("name", ["friswell_5_9_1.json", "nelson_mcvaugh_vm247.json"])
def test_copied_validation_data_equals_the_shared_files(name):
    if not (SHARED / name).exists():
        pytest.skip(f"{SHARED / name} not present: the copy in tests/data/validation is used")
    assert json.loads((SHARED / name).read_text()) == json.loads((COPY / name).read_text())


@pytest.mark.parametrize("speed", ["0", "4000"])
def test_friswell_5_9_1_frequencies(speed):
    ref = _validation("friswell_5_9_1.json")
    expected = np.array(ref["natural_frequencies_rad_s"][speed])
    rig = rotorsim.load_rig(ROOT / "rigs" / "friswell_5_9_1.yaml")
    res = rotorsim.modes(rig, float(speed), count=len(expected))
    got = res.frequency_hz * 2 * np.pi
    assert np.allclose(got, expected, rtol=ref["tolerance_relative"], atol=0)


def test_friswell_5_9_1_whirl_directions():
    rig = rotorsim.load_rig(ROOT / "rigs" / "friswell_5_9_1.yaml")
    res = rotorsim.modes(rig, 4000.0, count=6)
    # gyroscopic stiffening raises forward modes and lowers backward ones: each pair is B then F
    assert res.whirl == ["backward", "forward"] * 3


def test_nelson_mcvaugh_critical_speeds():
    ref = _validation("nelson_mcvaugh_vm247.json")
    rig = rotorsim.load_rig(ROOT / "rigs" / "nelson_mcvaugh.yaml")
    res = rotorsim.campbell(rig, np.linspace(0, 100000, 41), count=8)
    got = np.array(res.critical_speeds_rpm[:5])
    expected = np.array(ref["critical_speeds_rpm_1x"][:5])
    assert got.size == 5
    assert np.allclose(got, expected, rtol=ref["tolerance_relative_first_five"], atol=0)
    labels = [c["whirl"] for c in res.critical_speeds[:5]]
    assert labels == [lab.split()[0] for lab in ref["critical_speeds_labels"][:5]]


def _timoshenko_pinned(n, L, od, id_, E, G, rho, kappa):
    """Closed-form Timoshenko frequency (rad/s) of mode n, pinned-pinned."""
    A, I = area_and_inertia(od, id_)
    k = n * np.pi / L
    # det [[kGA k^2 - rho A w^2, -kGA k], [-kGA k, E I k^2 + kGA - rho I w^2]] = 0, quadratic in w^2
    kga = kappa * G * A
    a = rho * A * rho * I
    b = -(rho * A * (E * I * k**2 + kga) + rho * I * kga * k**2)
    c = kga * k**2 * (E * I * k**2 + kga) - (kga * k) ** 2
    return np.sqrt((-b - np.sqrt(b * b - 4 * a * c)) / (2 * a))


def _euler_pinned(n, L, od, id_, E, rho):
    A, I = area_and_inertia(od, id_)
    return (n * np.pi / L) ** 2 * np.sqrt(E * I / (rho * A))


def _pinned_errors(L, od, id_, element_counts):
    E, rho, nu = STEEL["E"], STEEL["rho"], STEEL["nu"]
    G = E / (2 * (1 + nu))
    kappa = float(cowper_shear_coefficient(od, id_, nu))
    exact = np.array([_timoshenko_pinned(n, L, od, id_, E, G, rho, kappa) for n in (1, 2, 3)])
    euler = np.array([_euler_pinned(n, L, od, id_, E, rho) for n in (1, 2, 3)])
    errors = []
    for n_el in element_counts:
        res = rotorsim.modes(uniform_shaft(L, od, id_, n_el), 0.0, count=6)
        got = res.frequency_hz[::2] * 2 * np.pi   # each frequency is a double (x and y)
        errors.append(np.max(np.abs(got / exact - 1)))
    return np.array(errors), exact / euler


def test_simply_supported_timoshenko_20_elements():
    """The standard slender shaft (L/d = 20): under 0.1 % at 20 elements."""
    errors, t_over_e = _pinned_errors(1.0, 0.05, 0.0, [5, 10, 20])
    assert t_over_e[2] < 0.98          # shear and rotary inertia lower mode 3 by > 2 %
    assert errors[-1] < 1e-3
    assert errors[0] > errors[1] > errors[2]


@pytest.mark.parametrize("od,id_", [(0.1, 0.0), (0.1, 0.06)])
def test_stubby_hollow_timoshenko_converges(od, id_):
    """L/d = 6: shear matters (mode 3 is 15-20 % below Euler).

    Elements much shorter than the section is deep make the shear parameter large
    and the element tends to the linear Timoshenko element, so the frequencies
    converge as h^2 there (error / 4 per halving): 80 elements are needed for 0.1 %.
    """
    errors, t_over_e = _pinned_errors(0.6, od, id_, [20, 40, 80])
    assert t_over_e[2] < 0.85
    assert errors[-1] < 1e-3
    assert np.all(errors[:-1] / errors[1:] > 3.5)


def test_simply_supported_euler_converges():
    L, od = 1.0, 0.05
    exact = np.array([_euler_pinned(n, L, od, 0.0, STEEL["E"], STEEL["rho"]) for n in (1, 2, 3)])
    res = rotorsim.modes(uniform_shaft(L, od, 0.0, 20, beam="euler"), 0.0, count=6)
    got = res.frequency_hz[::2] * 2 * np.pi
    assert np.allclose(got, exact, rtol=1e-4)


def test_rayleigh_includes_rotary_inertia_only():
    """Rayleigh beam, pinned: w^2 = E I k^4 / (rho A + rho I k^2)."""
    L, od = 0.6, 0.1
    A, I = area_and_inertia(od, 0.0)
    E, rho = STEEL["E"], STEEL["rho"]
    k = np.pi * np.arange(1, 4) / L
    exact = np.sqrt(E * I * k**4 / (rho * A + rho * I * k**2))
    res = rotorsim.modes(uniform_shaft(L, od, 0.0, 20, beam="rayleigh"), 0.0, count=6)
    assert np.allclose(res.frequency_hz[::2] * 2 * np.pi, exact, rtol=2e-4)
