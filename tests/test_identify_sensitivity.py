"""Sensitivity arithmetic of the seed paper (Eqs. 64-67) and the sensitivity file."""
from fractions import Fraction

import pytest

from rotorsim.errors import InputError
from rotorsim.identify import (impedance_scale_factors, ratio_scale, read_sensitivities,
                               resolve_scaling, sidecar_path)
from rotorsim.identify.sensitivity import parse_sensitivities

BETA_IN, BETA_OUT, ALPHA_FORCE = 7559.0, 9960.0, 7.225e-3   # V/m, V/m, V/N, as printed


def test_paper_factors_to_printed_precision():
    f = impedance_scale_factors(beta_in=BETA_IN, beta_out=BETA_OUT, alpha_force=ALPHA_FORCE)
    # The paper prints 1.046e6 (4 significant digits) and 1.32 (3 digits).
    assert f"{f['G21_inv']:.4g}" == "1.046e+06"
    assert f"{f['G22']:.3g}" == "1.32"


def test_paper_factors_exact_quotients():
    # Exact: 7559 / 7.225e-3 = 302360000/289 = 1046228.3737..., 9960 / 7559 = 1.3176346...
    exact_g21 = Fraction(7559) / Fraction("7.225e-3")
    exact_g22 = Fraction(9960) / Fraction(7559)
    f = impedance_scale_factors(BETA_IN, BETA_OUT, ALPHA_FORCE)
    assert f["G21_inv"] == pytest.approx(float(exact_g21), rel=1e-14)
    assert f["G22"] == pytest.approx(float(exact_g22), rel=1e-14)
    assert float(exact_g21) == pytest.approx(1046228.3737, abs=1e-3)
    assert float(exact_g22) == pytest.approx(1.317635, abs=1e-6)


def test_ratio_scale_is_reference_over_response():
    # V_Fout / V_in -> F_out / X_in: multiply by beta_in / alpha_force, not its inverse.
    assert ratio_scale(response_sensitivity=ALPHA_FORCE, reference_sensitivity=BETA_IN) \
        == pytest.approx(1.046e6, rel=5e-4)
    assert ratio_scale(2.0, 8.0) == 4.0


def test_sidecar_file_with_sensitivities_and_units(tmp_path):
    csv = tmp_path / "g21.csv"
    side = sidecar_path(csv)
    assert side == tmp_path / "g21.sensitivities.yaml"
    # 7.225e-3 and 1.046e6-style numbers are text to YAML 1.1: must still be accepted
    side.write_text("name: G21_inv\n"
                    "response: {sensitivity: 7.225e-3, unit: V/N}\n"
                    "reference: {sensitivity: 7559, unit: V/m}\n")
    s = resolve_scaling(csv)
    assert s.factor == pytest.approx(BETA_IN / ALPHA_FORCE)
    assert s.unit == "N/m"
    assert s.name == "G21_inv"
    assert s.origin == str(side)


def test_scale_key_and_yaml11_exponent(tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text("scale: 1.046e6\n")
    assert read_sensitivities(p).factor == 1.046e6


def test_command_line_wins_over_sidecar(tmp_path):
    csv = tmp_path / "m.csv"
    sidecar_path(csv).write_text("scale: 5.0\n")
    assert resolve_scaling(csv, scale=2.0).factor == 2.0
    assert resolve_scaling(csv).factor == 5.0
    assert resolve_scaling(csv, use_sidecar=False).factor == 1.0


@pytest.mark.parametrize("data, key", [
    ({"scale": 1.0, "response": {"sensitivity": 1.0}}, "response"),
    ({"response": {"sensitivity": 1.0}}, "reference"),
    ({"response": {"sensitivity": 0}, "reference": {"sensitivity": 1.0}}, "response.sensitivity"),
    ({"response": {"sensitivity": "abc"}, "reference": {"sensitivity": 1.0}},
     "response.sensitivity"),
    ({"response": {"sens": 1.0}, "reference": {"sensitivity": 1.0}}, "response.sens"),
    ({"scale": 2.0, "gain": 3}, "gain"),
    ({"scale": None}, "scale"),
    ([1, 2], "(top level)"),
])
def test_bad_sensitivity_files(data, key):
    with pytest.raises(InputError) as err:
        parse_sensitivities(data, "x.yaml")
    assert key in [p.key_path for p in err.value.problems]
    assert all(p.source == "x.yaml" for p in err.value.problems)


def test_conflicting_command_line_values():
    with pytest.raises(InputError, match="not both"):
        resolve_scaling(scale=2.0, response_sensitivity=1.0, reference_sensitivity=1.0)
    with pytest.raises(InputError, match="--reference-sensitivity"):
        resolve_scaling(response_sensitivity=1.0)
    with pytest.raises(InputError, match="nonzero"):
        resolve_scaling(scale=0.0)


def test_missing_sensitivity_file(tmp_path):
    with pytest.raises(InputError, match="missing"):
        read_sensitivities(tmp_path / "nope.yaml")
