"""Transfer functions with ascending coefficients: :func:`tf` and :func:`zpk`."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import polynomials as poly


@dataclass(frozen=True, eq=False)
class TransferFunction:
    """A SISO rational transfer function ``num(s) / den(s)``.

    Coefficients are in ASCENDING powers of s.  Create with :func:`tf` or
    :func:`zpk`.  Evaluation uses the coefficients as given (Horner's rule),
    never a normalized copy, so tiny high-order coefficients are kept.

    Examples
    --------
    >>> h = tf([1.0], [1.0, 1.0e-3])        # 1 / (1 + 1e-3 s)
    >>> round(float(abs(h(1j * 1000.0))), 6)
    0.707107
    >>> h.poles()
    array([-1000.+0.j])
    """

    num: np.ndarray
    den: np.ndarray

    def __post_init__(self):
        object.__setattr__(self, "num", poly.as_coefficients(self.num))
        object.__setattr__(self, "den", poly.as_coefficients(self.den))
        if not np.any(self.den):
            raise ValueError("denominator is zero")

    # -- structure -------------------------------------------------------
    @property
    def order(self) -> int:
        """Degree of the denominator."""
        return poly.degree(self.den)

    def is_proper(self) -> bool:
        return poly.degree(self.num) <= self.order or not np.any(self.num)

    def is_strictly_proper(self) -> bool:
        return poly.degree(self.num) < self.order or not np.any(self.num)

    def poles(self) -> np.ndarray:
        return poly.roots(self.den)

    def zeros(self) -> np.ndarray:
        return poly.roots(self.num) if np.any(self.num) else np.zeros(0, complex)

    def gain(self) -> float:
        """``k`` in ``k prod(s - z) / prod(s - p)``: ratio of top coefficients."""
        return float(self.num[-1] / self.den[-1])

    def dcgain(self) -> float:
        """``H(0)``; infinite for a pole at the origin."""
        with np.errstate(divide="ignore"):
            return float(self.num[0] / self.den[0]) if self.den[0] else float("inf")

    def natural_scale(self) -> float:
        """A frequency (rad/s) about which the coefficients are balanced."""
        return poly.natural_scale(self.den) if self.order else poly.natural_scale(self.num)

    # -- evaluation ------------------------------------------------------
    def __call__(self, s):
        s = np.asarray(s, dtype=complex)
        w0 = self.natural_scale()
        # Evaluate in p = s / w0 so that every term is of moderate size.
        return poly.polyval(poly.scaled(self.num, w0), s / w0) / \
            poly.polyval(poly.scaled(self.den, w0), s / w0)

    def freqresp(self, f_hz) -> np.ndarray:
        """Complex response at frequencies in Hz."""
        return self(2j * np.pi * np.asarray(f_hz, dtype=float))

    # -- algebra ---------------------------------------------------------
    def __mul__(self, other: "TransferFunction") -> "TransferFunction":
        other = _as_tf(other)
        return TransferFunction(np.convolve(self.num, other.num), np.convolve(self.den, other.den))

    __rmul__ = __mul__

    def __add__(self, other: "TransferFunction") -> "TransferFunction":
        other = _as_tf(other)
        a = np.convolve(self.num, other.den)
        b = np.convolve(other.num, self.den)
        n = max(len(a), len(b))
        return TransferFunction(np.pad(a, (0, n - len(a))) + np.pad(b, (0, n - len(b))),
                                np.convolve(self.den, other.den))

    __radd__ = __add__

    def __neg__(self) -> "TransferFunction":
        return TransferFunction(-self.num, self.den)

    def normalized(self) -> "TransferFunction":
        """The same function with ``den[0] == 1`` (as the seed paper prints them)."""
        if not self.den[0]:
            raise ValueError("pole at the origin: cannot normalize den(0) to 1")
        return TransferFunction(self.num / self.den[0], self.den / self.den[0])

    def __repr__(self) -> str:
        return f"tf(num={self.num.tolist()}, den={self.den.tolist()})"


def _as_tf(x) -> TransferFunction:
    if isinstance(x, TransferFunction):
        return x
    return TransferFunction(np.array([float(x)]), np.array([1.0]))


def tf(num, den) -> TransferFunction:
    """Transfer function from ASCENDING coefficients.

    Parameters
    ----------
    num, den : sequence of float
        ``num[k]`` multiplies ``s**k``.

    Examples
    --------
    >>> g = tf([5.2e-7, 0.0, 2.8e-17], [1.0, 8.843e-6, 1.784e-9, 4.35e-16, 8.26e-20])
    >>> g.order
    4
    """
    return TransferFunction(np.asarray(num, dtype=float), np.asarray(den, dtype=float))


def zpk(zeros, poles, gain: float) -> TransferFunction:
    """Transfer function ``gain * prod(s - z) / prod(s - p)``.

    Complex zeros and poles must come in conjugate pairs.

    Examples
    --------
    >>> h = zpk([], [-10.0], 10.0)
    >>> h.dcgain()
    1.0
    """
    return TransferFunction(poly.from_roots(zeros, gain), poly.from_roots(poles))
