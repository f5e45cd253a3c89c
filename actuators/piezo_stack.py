"""The stacked piezoelectric actuator with two assumed modes (seed paper, Eqs. 29-53).

Modes ``Phi1 = sin(pi x / 2L)``, ``Phi2 = sin(3 pi x / 2L)``, ``L = n d0``; the tip
displacement is ``U = w1 - w2`` (Eq. 48) because ``Phi1(L) = 1``, ``Phi2(L) = -1``.
With ``P = [[1, -1], [-1, 1]]`` (a spring or damper on ``w1 - w2``)::

    K = pi^2/8 Ke diag(1, 9) + (KH - kc) P        (Eq. 34, tip spring KH)
    C = CH P
    M = [[m + me/2, -m], [-m, m + me/2]]          mass_form "paper"      (Eq. 37)
    M = [[m/2 + me, -me], [-me, m/2 + me]]        mass_form "consistent" (Eq. 25)
    f = d33n Ke V [1, -1]

Solving for ``U/V`` gives Eq. 47 with Delta of Eq. 50 exactly:
``G(s) = (1.25 pi^2 Ke + m_num s^2) d33n Ke / Delta(s)`` with ``m_num = me``
(paper form) or ``m`` (consistent form).

Eq. 37 swaps ``m`` and ``me`` relative to what Eq. 25 integrates to; Eq. 53 was
evidently computed with Eq. 37, so it is the default.  ``kc`` is the
electromechanical term that eliminating the charge with Eq. 45 leaves on
``w1 - w2``: ``kc = n d33^2 Ke^2 / c0``.  With the signs of Eq. 46 it *lowers* the
stiffness (a voltage-driven stack is softer than at constant charge).  The paper
drops it; it is included only when the disk capacitance ``c0`` is given.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from rotorsim.lti import StateSpace, TransferFunction, balance, tf

from .params import ParamChecker

MASS_FORMS = ("paper", "consistent")
PHYSICAL_KEYS = ("Ke", "KH", "m", "me", "CH", "d33n", "d33", "n", "c0", "mass_form")

# Eq. 53 as printed (ascending powers of s), tip displacement per volt, m/V.
EQ53_NUM = (5.2e-7, 0.0, 2.8e-17)
EQ53_DEN = (1.0, 8.843e-6, 1.784e-9, 4.35e-16, 8.26e-20)

_P = np.array([[1.0, -1.0], [-1.0, 1.0]])
_DRIVE = np.array([1.0, -1.0])


def published_eq53() -> TransferFunction:
    """The paper's Eq. 53 exactly as printed (m/V)."""
    return tf(EQ53_NUM, EQ53_DEN)


@dataclass(frozen=True)
class PiezoStack:
    """Two-mode stack model from physical parameters (SI units).

    Examples
    --------
    >>> p = PiezoStack(Ke=33e6, KH=15e6, m=0.09, me=0.023, CH=500.0, d33n=9e-7)
    >>> round(p.displacement_tf().dcgain() * 1e7, 3)
    5.751
    """

    Ke: float
    KH: float
    m: float
    me: float
    CH: float
    d33n: float
    mass_form: str = "paper"
    c0: float | None = None
    n: float | None = None

    @property
    def coupling_stiffness(self) -> float:
        """``n d33^2 Ke^2 / c0`` (0 when ``c0`` is not given)."""
        if self.c0 is None:
            return 0.0
        return self.d33n ** 2 * self.Ke ** 2 / (self.n * self.c0)

    def matrices(self):
        """``(M, C, K, f)`` of the two-mode model; ``f`` is the force per volt."""
        if self.mass_form == "paper":
            M = np.array([[self.m + self.me / 2, -self.m], [-self.m, self.m + self.me / 2]])
        else:
            M = np.array([[self.m / 2 + self.me, -self.me], [-self.me, self.m / 2 + self.me]])
        K = np.pi ** 2 / 8 * self.Ke * np.diag([1.0, 9.0]) + (self.KH - self.coupling_stiffness) * _P
        C = self.CH * _P
        return M, C, K, self.d33n * self.Ke * _DRIVE

    def displacement_tf(self) -> TransferFunction:
        """Tip displacement per volt ``U/V`` (Eq. 47 with Eq. 50), ascending in s."""
        M, C, K, f = self.matrices()
        z = [[np.array([K[i, j], C[i, j], M[i, j]]) for j in range(2)] for i in range(2)]
        delta = np.convolve(z[0][0], z[1][1]) - np.convolve(z[0][1], z[1][0])
        # U = w1 - w2 with w = Z^-1 f: numerator is (adj Z f)_1 - (adj Z f)_2
        adj = [[z[1][1], -z[0][1]], [-z[1][0], z[0][0]]]
        num = sum((adj[0][j] - adj[1][j]) * f[j] for j in range(2))
        return tf(num, delta)

    def state_space(self) -> StateSpace:
        """``U/V`` from the second-order form, states ``[w1, w2, w1'/w0, w2'/w0]``."""
        M, C, K, f = self.matrices()
        Mi = np.linalg.inv(M)
        w0 = float(np.sqrt(np.max(np.abs(np.linalg.eigvals(Mi @ K)))))
        A = np.block([[np.zeros((2, 2)), w0 * np.eye(2)],
                      [-Mi @ K / w0, -Mi @ C]])
        B = np.concatenate([np.zeros(2), Mi @ f / w0]).reshape(4, 1)
        Cm = np.array([[1.0, -1.0, 0.0, 0.0]])
        return balance(StateSpace(A, B, Cm, [[0.0]]))


def check_piezo(ck: ParamChecker, spec: Mapping, prefix: str) -> PiezoStack | None:
    """Read a physical piezo stack from ``spec`` (a mapping at ``prefix``)."""
    ck.keys(PHYSICAL_KEYS, spec, prefix)
    Ke = ck.number("Ke", spec, prefix, gt=0.0)
    KH = ck.number("KH", spec, prefix, ge=0.0)
    m = ck.number("m", spec, prefix, gt=0.0)
    me = ck.number("me", spec, prefix, ge=0.0)
    CH = ck.number("CH", spec, prefix, ge=0.0)
    mass_form = spec.get("mass_form", "paper")
    if mass_form not in MASS_FORMS:
        ck.add(f"{prefix}.mass_form", mass_form,
               "paper (Eq. 37, the default; reproduces Eq. 53) or consistent (Eq. 25)")
        mass_form = None
    d33n, n = _drive_constant(ck, spec, prefix)
    c0 = ck.number("c0", spec, prefix, gt=0.0, default=None)
    if c0 is not None and n is None and "d33n" in spec:
        ck.add(f"{prefix}.c0", spec["c0"],
               "with c0, d33 and n given separately (the coupling stiffness"
               " n d33^2 Ke^2 / c0 needs n), not d33n")
        return None
    if None in (Ke, KH, m, me, CH, d33n, mass_form):
        return None
    stack = PiezoStack(Ke, KH, m, me, CH, d33n, mass_form, c0, n if c0 is not None else None)
    if c0 is not None:
        K = stack.matrices()[2]
        if np.min(np.linalg.eigvalsh(K)) <= 0:
            ck.add(f"{prefix}.c0", spec["c0"],
                   f"a capacitance large enough that the stack stays stiff: the coupling"
                   f" stiffness n d33^2 Ke^2 / c0 = {stack.coupling_stiffness:.4g} N/m"
                   " makes the stiffness matrix indefinite")
            return None
    return stack


def _drive_constant(ck: ParamChecker, spec: Mapping, prefix: str):
    """``(d33 n, n)`` from ``d33n``, or from ``d33`` and ``n`` (n is None for d33n)."""
    has_product, has_parts = "d33n" in spec, ("d33" in spec or "n" in spec)
    if has_product and has_parts:
        ck.add(f"{prefix}.d33n", spec["d33n"], "either d33n or both d33 and n, not both forms")
        return None, None
    if has_product:
        return ck.number("d33n", spec, prefix, gt=0.0), None
    if not has_parts:
        ck.add(f"{prefix}.d33n", None,
               "d33n (m/V, Eq. 52), or d33 (m/V per plate) and n (number of plates)")
        return None, None
    d33 = ck.number("d33", spec, prefix, gt=0.0)
    n = ck.number("n", spec, prefix, gt=0.0)
    if d33 is None or n is None:
        return None, None
    return d33 * n, n
