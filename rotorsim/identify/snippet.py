"""Writing an identified transfer function as a rig-file YAML snippet.

Rig files hold transfer functions as ASCENDING powers of s
(``num: [b0, b1, ...]`` for ``b0 + b1 s + ...``), the way the seed paper
prints them. The snippet is one flow-style mapping, ready to paste under
``hydraulic:`` of a piezohydraulic actuator (name it ``G21_inv`` or ``G22``)
or as ``command:`` / ``motion:`` of a ``transfer_function`` actuator.
"""
from __future__ import annotations

import math
import re

_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


def yaml_float(x: float) -> str:
    """Format a float so that ``yaml.safe_load`` reads back exactly the same float.

    PyYAML follows YAML 1.1, where ``1e-20`` and ``1.36e6`` are strings: a
    float needs a dot in the mantissa and a sign in the exponent. The digits
    are Python's shortest round-trip representation: fewer digits would move a
    lightly damped zero or pole enough to change the response by 1e-7 near an
    antiresonance.

    Examples
    --------
    >>> yaml_float(1e-20), yaml_float(1360000.0), yaml_float(-0.42), yaml_float(3.0)
    ('1.0e-20', '1360000.0', '-0.42', '3.0')
    >>> yaml_float(1.2638e-08), yaml_float(2.5e16)
    ('1.2638e-8', '2.5e+16')
    """
    x = float(x)
    if not math.isfinite(x):
        raise ValueError(f"cannot write {x!r} as a rig coefficient")
    mant, _, exp = repr(x).partition("e")
    if "." not in mant:
        mant += ".0"
    if exp:
        sign = "-" if exp.startswith("-") else "+"
        return f"{mant}e{sign}{exp.lstrip('+-').lstrip('0') or '0'}"
    return mant


def block_name(name: str | None, fallback: str = "identified") -> str:
    """A YAML key for the block: ``name`` if it is a plain identifier, else ``fallback``.

    Examples
    --------
    >>> block_name("G21_inv"), block_name("my file"), block_name(None)
    ('G21_inv', 'identified', 'identified')
    """
    return name if name and _IDENT.match(name) else fallback


def coefficient_list(coeffs) -> str:
    """``[c0, c1, ...]`` in flow style.

    Examples
    --------
    >>> coefficient_list([1.0, 1.285e-4])
    '[1.0, 0.0001285]'
    """
    return "[" + ", ".join(yaml_float(c) for c in coeffs) + "]"


def rig_snippet(name: str, num, den, comments: list[str] | None = None) -> str:
    """The rig-file snippet for one transfer-function block.

    Parameters
    ----------
    name : str
        Key of the block (e.g. ``G21_inv``).
    num, den : sequence of float
        Ascending coefficients.
    comments : list of str, optional
        Lines written above the block as YAML comments.

    Returns
    -------
    str

    Examples
    --------
    >>> print(rig_snippet("G22", [-0.42, -1.189e-3], [1.0, 1.041e-3, 4.86e-7]), end="")
    G22: {num: [-0.42, -0.001189], den: [1.0, 0.001041, 4.86e-7]}
    """
    lines = [f"# {c}".rstrip() for c in (comments or [])]
    lines.append(f"{name}: {{num: {coefficient_list(num)}, den: {coefficient_list(den)}}}")
    return "\n".join(lines) + "\n"
