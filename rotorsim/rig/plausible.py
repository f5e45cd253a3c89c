"""Magnitudes outside the plausible range of their quantity: a rig written in mm, E in GPa,
a density in g/cm^3, a bearing far too stiff or too soft for the rotor it carries.

Each is legal as a number and means a wrong unit far more often than a real machine, so
it is refused (issue 23 item 7: ``length: 1500, od: 50`` gave a 2.3e10 kg rotor and exit
0) unless the caller accepts it: ``load_rig(..., allow_implausible=True)`` or
``--allow-implausible`` on the command line, which load the rig and warn instead.  The
ranges are wide on purpose (a dental-drill rotor to a turbine-generator train): inside
them nothing is said here, and :mod:`rotorsim.rig.unit_checks` still warns on the
values that are plausible but unusual.

A skeleton rig (no ``materials`` or no ``shaft``) that has no bearings or supports either
is told so in the same refusal (:func:`unsupported_problem`), so that one run lists every
section still to write.
"""
from __future__ import annotations

import math

from ..errors import MISSING, Problem
from ..number_grammar import parse_number
from .validate import as_list

ALLOW_HINT = "--allow-implausible (API: allow_implausible=True) accepts it with a warning"

#: (low, high) per quantity, in SI; docs/rig-format.md tabulates them with what each end stands for
SHAFT_LENGTH_M = (1e-3, 50.0)      # a 1 mm micro-rotor .. a 50 m turbine-generator train
SHAFT_OD_M = (1e-4, 5.0)           # a 0.1 mm wire .. a 5 m hydro-generator shaft
DISK_OD_M = (1e-3, 25.0)           # .. a hydro-generator rotor rim (about 20 m)
DISK_WIDTH_M = (1e-5, 10.0)
DENSITY_KG_M3 = (100.0, 3.0e4)     # foams .. osmium (22,600)
#: below this a density is a massless shaft, the Jeffcott rotor's idealization (tests use
#: 1e-7): accepted, since no unit slip lands there without lengths in mm as well (steel in
#: kg/mm^3 is 7.8e-6), which the length check refuses
MASSLESS_KG_M3 = 1e-2
#: soft polymers .. 1e16 Pa: a practically rigid shaft (tests use 2.1e14) is an
#: idealization; a wrong unit (GPa, MPa, psi) only ever lands below the range
MODULUS_PA = (1.0e8, 1.0e16)
#: a rotor heavier than this (the largest hydro-generator rotors are about 2e6 kg) has a
#: wrong mass, which the plant's conditioning check names; bearings are not judged on it
MAX_ROTOR_KG = 1e9
#: a bearing's largest direct stiffness k against the rotor's whole mass m:
#: sqrt(k / m) / 2 pi, Hz, a frequency no rotor-bearing mode comes near outside it
BEARING_HZ = (1e-2, 1e7)

# the unit a value probably was in: the first whose factor brings it into the band of
# common values (narrower than the accepted range, so that 3e7 reads as psi, not MPa)
_LENGTH_UNITS = None, ((1e-3, "mm"), (1e-2, "cm"), (0.0254, "inches"))   # band: the range
_DENSITY_UNITS = (500.0, 2.5e4), ((1e3, "g/cm^3"), (1e9, "kg/mm^3"), (1e12, "t/mm^3"), (16.018, "lb/ft^3"), (27679.9, "lb/in^3"))
_MODULUS_UNITS = (1e9, 1.2e12), ((1e9, "GPa"), (1e6, "MPa (N/mm^2)"), (6894.76, "psi"), (1e3, "kPa"))


def _looks_like(value: float, lo: float, hi: float, spec) -> str:
    band, units = spec
    lo, hi = band or (lo, hi)
    for factor, unit in units:
        if lo <= value * factor <= hi:
            return f"{value:g} looks like {unit}"
    return f"{value:g} is outside it"


def _range(ck_problems, source, key_path, value, lo, hi, quantity, unit, units):
    if lo <= value <= hi:
        return
    plural = {"density": "densities", "modulus": "moduli"}.get(quantity, quantity + "s")
    ck_problems.append(Problem(
        key_path, value,
        f"a {quantity} in {unit} within {lo:g}..{hi:g} {unit} ({plural} are in {unit}: "
        f"{_looks_like(value, lo, hi, units)}); {ALLOW_HINT}", source))


def rotor_mass_kg(rig) -> float:
    """Shaft plus disks (housings carry no rotor mass)."""
    shaft = sum(s.material.rho * math.pi / 4 * (s.od ** 2 - s.id ** 2) * s.length for s in rig.shaft)
    return float(shaft + sum(d.mass for d in rig.disks))


def _direct_stiffness(coefficients) -> float:
    """The largest |kxx| or |kyy| of a bearing or housing, over its speed table."""
    out = 0.0
    for key in ("kxx", "kyy"):
        c = coefficients.get(key)
        if c is not None:
            values = c.value if isinstance(c.value, tuple) else (c.value,)
            out = max(out, max(abs(v) for v in values))
    return out


def implausible_problems(rig, data: dict) -> list[Problem]:
    """One :class:`~rotorsim.errors.Problem` per magnitude outside its quantity's range.

    ``data`` is the mapping ``rig`` was validated from (a disk given by geometry keeps only
    its mass properties in the :class:`~rotorsim.rig.types.Rig`)."""
    out, src = [], rig.source
    length = rig.length
    long_sections = [i for i, s in enumerate(rig.shaft) if s.length > SHAFT_LENGTH_M[1]]
    for i in long_sections:
        _range(out, src, f"shaft[{i}].length", rig.shaft[i].length, *SHAFT_LENGTH_M, "length", "m",
               _LENGTH_UNITS)
    if not long_sections and not SHAFT_LENGTH_M[0] <= length <= SHAFT_LENGTH_M[1]:
        _range(out, src, "shaft", length, *SHAFT_LENGTH_M, "length", "m", _LENGTH_UNITS)
    for i, s in enumerate(rig.shaft):
        _range(out, src, f"shaft[{i}].od", s.od, *SHAFT_OD_M, "length", "m", _LENGTH_UNITS)
    for name, m in rig.materials.items():
        if m.rho >= MASSLESS_KG_M3:
            _range(out, src, f"materials.{name}.rho", m.rho, *DENSITY_KG_M3, "density", "kg/m^3",
                   _DENSITY_UNITS)
        _range(out, src, f"materials.{name}.E", m.E, *MODULUS_PA, "modulus", "Pa", _MODULUS_UNITS)
    for i, raw in enumerate(as_list(data.get("disks")) or ()):
        for key, (lo, hi) in (("od", DISK_OD_M), ("width", DISK_WIDTH_M)):
            value = parse_number(raw.get(key)) if isinstance(raw, dict) else None
            if value is not None:
                _range(out, src, f"disks[{i}].{key}", value, lo, hi, "length", "m", _LENGTH_UNITS)
    if out:          # a mass from wrong lengths or densities says nothing more about the bearings
        return out
    mass = rotor_mass_kg(rig)
    if not 0.0 < mass <= MAX_ROTOR_KG:
        return out
    for i, b in enumerate(rig.bearings):
        for where, coefs in ((f"bearings[{i}]", b.coefficients),
                             (f"bearings[{i}].housing", b.housing.coefficients if b.housing else {})):
            k = _direct_stiffness(coefs)
            if k == 0.0:
                continue          # a damper only, or a coefficient left out
            hz = math.sqrt(k / mass) / (2 * math.pi)
            lo, hi = BEARING_HZ
            if not lo <= hz <= hi:
                out.append(Problem(
                    f"{where}.kxx/kyy", k,
                    f"a stiffness in N/m that the rotor's {mass:.4g} kg would ride at "
                    f"{lo:g}..{hi:g} Hz (sqrt(k/m)/2pi; found {hz:.3g} Hz: check k is in N/m and "
                    f"the rotor's lengths and densities; a rigid support is a `supports` entry); "
                    f"{ALLOW_HINT}", src))
    return out


def accepted_warning(problem: Problem) -> str:
    """The warning for an implausible value accepted on request."""
    return problem.message().replace(f"; {ALLOW_HINT}", "") + " (accepted as written: implausible values allowed)"


def unsupported_problem(data: dict, source: str) -> Problem | None:
    """A skeleton rig (``materials`` or ``shaft`` missing) without bearings or supports:
    say that these are missing too, so one refusal lists every section to write.  A rig
    complete but for them is a free-free rotor, accepted as before."""
    if "bearings" in data or data.get("supports") or ("materials" in data and "shaft" in data):
        return None
    return Problem("bearings", MISSING, "a list of bearings (or `supports`) holding the rotor; "
                   "`bearings: []` (or none) is a free-free rotor", source)
