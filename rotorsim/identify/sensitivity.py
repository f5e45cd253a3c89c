"""Turning a measured voltage ratio into a physical transfer function.

A shaker-table measurement gives the ratio of two transducer voltages,
``V_response / V_reference``. Each transducer has a sensitivity (volts per
unit of what it measures), so the physical ratio is::

    response / reference = (s_reference / s_response) * (V_response / V_reference)

That factor is what the seed paper computes in Eqs. 64-67. For the blocked
output test (Eq. 66) the response is the output force gauge
(alpha_force = 7.225e-3 V/N) and the reference the input piston probe
(beta_in = 7559 V/m), so G21^-1 = F_out / X_in = (beta_in / alpha_force)
V_Fout / V_in = 1.046e6 V_Fout / V_in. For the free output test (Eq. 67) the
response is the input probe and the reference the output probe
(beta_out = 9960 V/m): G22 = X_in / X_out = (beta_out / beta_in) V_in / V_out
= 1.32 V_in / V_out.

Sensitivity file
----------------
The sensitivities may sit in a small YAML file beside the measurement,
``<stem>.sensitivities.yaml`` for ``<stem>.csv`` (found automatically), or be
named with ``--sensitivities FILE``. Keys::

    response:  {sensitivity: 7.225e-3, unit: V/N, name: output force gauge}
    reference: {sensitivity: 7559.0, unit: V/m, name: input piston probe}
    name: G21_inv        # optional: key of the block in the written snippet

or, when the factor is already known::

    scale: 1.046e6
    name: G21_inv

``sensitivity`` is in volts per unit of the measured quantity and must be a
nonzero finite number; ``unit`` and ``name`` are optional and only used in the
report (with both units given as ``V/<quantity unit>`` the block's unit is
worked out, e.g. ``N/m``). ``scale`` and ``response``/``reference`` exclude
each other. Numbers written like ``1.046e6`` (which YAML 1.1 reads as text)
are accepted.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path


from ..errors import MISSING, InputError, Problem


def ratio_scale(response_sensitivity: float, reference_sensitivity: float) -> float:
    """Factor that turns ``V_response / V_reference`` into ``response / reference``.

    Parameters
    ----------
    response_sensitivity : float
        Sensitivity of the transducer on the numerator (response) side, V per unit.
    reference_sensitivity : float
        Sensitivity of the transducer on the denominator (reference) side, V per unit.

    Returns
    -------
    float
        ``reference_sensitivity / response_sensitivity``.

    Examples
    --------
    The seed paper's Eq. 66 (force gauge over input probe):

    >>> round(ratio_scale(7.225e-3, 7559.0) / 1e6, 3)
    1.046
    """
    return reference_sensitivity / response_sensitivity


def impedance_scale_factors(beta_in: float, beta_out: float, alpha_force: float) -> dict:
    """The seed paper's two factors for the hydraulic block (Eqs. 64-67).

    Parameters
    ----------
    beta_in : float
        Input piston probe sensitivity, V/m.
    beta_out : float
        Output piston probe sensitivity, V/m.
    alpha_force : float
        Output force gauge sensitivity, V/N.

    Returns
    -------
    dict
        ``G21_inv``: factor on V_Fout / V_in (blocked output), N/m per V/V,
        ``G22``: factor on V_in / V_out (free output), dimensionless.

    Examples
    --------
    >>> f = impedance_scale_factors(7559.0, 9960.0, 7.225e-3)
    >>> f"{f['G21_inv']:.4g}", f"{f['G22']:.3g}"
    ('1.046e+06', '1.32')
    """
    return {"G21_inv": ratio_scale(alpha_force, beta_in),
            "G22": ratio_scale(beta_in, beta_out)}


@dataclass(frozen=True)
class Scaling:
    """The factor applied to a measurement, and where it came from.

    Parameters
    ----------
    factor : float
        Multiplies the measured ratio.
    origin : str
        ``"none"``, ``"command line"`` or the sensitivity file's path.
    response_sensitivity, reference_sensitivity : float or None
        The sensitivities, when the factor was computed from them.
    unit : str
        Unit of the scaled response, when it can be worked out ("" otherwise).
    name : str
        Block name asked for in the sensitivity file ("" otherwise).

    Examples
    --------
    >>> Scaling.from_sensitivities(7.225e-3, 7559.0, "V/N", "V/m").unit
    'N/m'
    """

    factor: float = 1.0
    origin: str = "none"
    response_sensitivity: float | None = None
    reference_sensitivity: float | None = None
    unit: str = ""
    name: str = ""

    @classmethod
    def from_sensitivities(cls, response: float, reference: float, response_unit: str = "",
                           reference_unit: str = "", origin: str = "command line",
                           name: str = "") -> "Scaling":
        """The factor ``reference / response``, with the block unit when both units are V/..."""
        return cls(ratio_scale(response, reference), origin, float(response), float(reference),
                   _block_unit(response_unit, reference_unit), name)

    def to_dict(self) -> dict:
        """Plain values for the JSON report."""
        return {"factor": self.factor, "origin": self.origin,
                "response_sensitivity": self.response_sensitivity,
                "reference_sensitivity": self.reference_sensitivity,
                "unit": self.unit}


def _block_unit(response_unit: str, reference_unit: str) -> str:
    def quantity(u: str) -> str | None:
        u = u.replace(" ", "")
        return u[2:] if u.startswith("V/") and len(u) > 2 else None
    num, den = quantity(response_unit or ""), quantity(reference_unit or "")
    if num is None or den is None:
        return ""
    return "1" if num == den else f"{num}/{den}"


def _as_number(value, key: str, source: str, problems: list) -> float | None:
    from ..number_grammar import parse_number
    x = parse_number(value)      # the one grammar: 0x10, 1_000, nan, Unicode digits are not numbers
    if value is None:
        problems.append(Problem(key, MISSING, "a number", source))
        return None
    if x is None or not math.isfinite(x) or x == 0:
        problems.append(Problem(key, value, "a nonzero finite number", source))
        return None
    return x


def parse_sensitivities(data, source: str) -> Scaling:
    """Check the content of a sensitivity file (see the module docstring).

    Parameters
    ----------
    data : object
        The loaded YAML.
    source : str
        File name for messages.

    Returns
    -------
    Scaling

    Examples
    --------
    >>> s = parse_sensitivities({"response": {"sensitivity": 7559.0},
    ...                          "reference": {"sensitivity": 9960.0}}, "g22.yaml")
    >>> round(s.factor, 2)
    1.32
    """
    problems: list[Problem] = []
    if not isinstance(data, dict):
        raise InputError([Problem("(top level)", data,
                                  "a mapping with response/reference or scale", source)])
    known = {"response", "reference", "scale", "name"}
    for key in data:
        if key not in known:
            problems.append(Problem(str(key), data[key], "one of " + ", ".join(sorted(known)),
                                    source))
    name = data.get("name", "")
    if not isinstance(name, str):
        problems.append(Problem("name", name, "a block name (text)", source))
        name = ""
    if "scale" in data:
        for key in ("response", "reference"):
            if key in data:
                problems.append(Problem(key, data[key], "no response/reference when scale is given",
                                        source))
        factor = _as_number(data["scale"], "scale", source, problems)
        if problems:
            raise InputError(problems)
        return Scaling(factor, source, name=name)
    parts = {}
    for key in ("response", "reference"):
        entry = data.get(key)
        if entry is None:
            problems.append(Problem(key, MISSING, "{sensitivity: <V per unit>} (or a scale key)",
                                    source))
            continue
        if not isinstance(entry, dict):
            problems.append(Problem(key, entry, "a mapping like {sensitivity: 7559.0, unit: V/m}",
                                    source))
            continue
        for sub in entry:
            if sub not in ("sensitivity", "unit", "name"):
                problems.append(Problem(f"{key}.{sub}", entry[sub],
                                        "one of sensitivity, unit, name", source))
        unit = entry.get("unit", "")
        if not isinstance(unit, str):
            problems.append(Problem(f"{key}.unit", unit, "a unit written as text, e.g. V/m",
                                    source))
            unit = ""
        parts[key] = (_as_number(entry.get("sensitivity"), f"{key}.sensitivity", source,
                                 problems), unit)
    if problems:
        raise InputError(problems)
    (s_resp, u_resp), (s_ref, u_ref) = parts["response"], parts["reference"]
    return Scaling.from_sensitivities(s_resp, s_ref, u_resp, u_ref, origin=source, name=name)


def sidecar_path(measurement_path: str | Path) -> Path:
    """The sensitivity file looked for beside a measurement.

    Examples
    --------
    >>> sidecar_path("data/g21.csv").name
    'g21.sensitivities.yaml'
    """
    p = Path(measurement_path)
    return p.with_name(p.stem + ".sensitivities.yaml")


def read_sensitivities(path: str | Path) -> Scaling:
    """Read and check a sensitivity YAML file.

    Raises
    ------
    InputError
        When the file is missing, is not YAML, or its keys are wrong.
    """
    path = Path(path)
    source = str(path)
    if not path.is_file():
        raise InputError([Problem("file", MISSING, "an existing sensitivity YAML file", source)])
    from ..rig.loader import parse_yaml     # the rig files' YAML: its numbers and string keys
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise InputError([Problem("file", "not readable", f"UTF-8 text ({err})", source)]) from None
    data, problems = parse_yaml(text, source)
    if problems:
        raise InputError(problems)
    return parse_sensitivities(data, source)


def resolve_scaling(measurement_path: str | Path | None = None, scale: float | None = None,
                    response_sensitivity: float | None = None,
                    reference_sensitivity: float | None = None,
                    sensitivities: str | Path | None = None, use_sidecar: bool = True) -> Scaling:
    """Decide which factor applies, from explicit values, a named file or the sidecar.

    Explicit values (``scale``, or both sensitivities) win over a sidecar file
    beside the measurement; giving both explicit values and a named
    ``sensitivities`` file is refused as ambiguous.

    Examples
    --------
    >>> resolve_scaling(scale=2.0).factor
    2.0
    >>> resolve_scaling().origin
    'none'
    """
    problems = []
    src = "command line"
    if scale is not None and (response_sensitivity is not None
                              or reference_sensitivity is not None):
        problems.append(Problem("--scale", scale,
                                "either --scale or the two sensitivities, not both", src))
    if (response_sensitivity is None) != (reference_sensitivity is None):
        given = "--response-sensitivity" if response_sensitivity is not None \
            else "--reference-sensitivity"
        other = "--reference-sensitivity" if response_sensitivity is not None \
            else "--response-sensitivity"
        problems.append(Problem(other, MISSING, f"{other} together with {given}", src))
    explicit = scale is not None or response_sensitivity is not None \
        or reference_sensitivity is not None
    if explicit and sensitivities is not None:
        problems.append(Problem("--sensitivities", str(sensitivities),
                                "a sensitivity file or values on the command line, not both",
                                src))
    for key, value in (("--scale", scale), ("--response-sensitivity", response_sensitivity),
                       ("--reference-sensitivity", reference_sensitivity)):
        if value is not None and (not math.isfinite(value) or value == 0):
            problems.append(Problem(key, value, "a nonzero finite number", src))
    if problems:
        raise InputError(problems)
    if scale is not None:
        return Scaling(float(scale), src)
    if response_sensitivity is not None:
        return Scaling.from_sensitivities(response_sensitivity, reference_sensitivity)
    if sensitivities is not None:
        return read_sensitivities(sensitivities)
    if use_sidecar and measurement_path is not None:
        side = sidecar_path(measurement_path)
        if side.is_file():
            return read_sensitivities(side)
    return Scaling()
