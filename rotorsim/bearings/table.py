"""Bearings given by their coefficients: constant, or tables over speed.

:class:`Coefficient` is one coefficient (constant, or a speed table interpolated
linearly and held at the end values outside it); :class:`TabulatedBearing` is the
twelve of a bearing, as the rig's ``kxx: ...`` keys give them; :class:`ConstantBearing`
is the same from three constant 2 x 2 matrices.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .base import BEARING_COEFFICIENTS, BearingCoefficients, BearingModel


@dataclass(frozen=True)
class Coefficient:
    """A bearing coefficient: constant, or tabulated over speed.

    Between table points the value is interpolated linearly; outside the table it
    is held at the end values.
    """

    value: float | tuple[float, ...]
    speed_rpm: tuple[float, ...] | None = None
    # the table as arrays, made once: converting a 10,000-point table on every call
    # made checking such a rig take 19 s
    _table: tuple = field(default=(), init=False, repr=False, compare=False)

    def __post_init__(self):
        if self.speed_rpm is not None:
            object.__setattr__(self, "_table", (np.asarray(self.speed_rpm, float),
                                                np.asarray(self.value, float)))

    @property
    def is_constant(self) -> bool:
        return self.speed_rpm is None

    def at(self, speed_rpm):
        """Value at ``speed_rpm`` (scalar or array)."""
        if self.speed_rpm is None:
            return np.full(np.shape(speed_rpm), float(self.value)) if np.ndim(speed_rpm) else float(self.value)
        out = np.interp(speed_rpm, *self._table)
        return float(out) if np.ndim(out) == 0 else out


ZERO = Coefficient(0.0)


class TabulatedBearing(BearingModel):
    """Twelve coefficients ``k|c|m`` x ``xx|xy|yx|yy``, each a :class:`Coefficient`
    (missing keys are zero).

    Examples
    --------
    >>> b = TabulatedBearing({"kxx": Coefficient((1e7, 2e7), (0.0, 1000.0))})
    >>> float(b.coefficients(500.0).K[0, 0]), float(b.coefficients(500.0).K[1, 1])
    (15000000.0, 0.0)
    """

    type_name = "coefficients"
    description = "stiffness, damping and mass coefficients, constant or tabulated over speed"

    def __init__(self, coefficients: dict):
        self._coefficients = {k: coefficients[k] for k in BEARING_COEFFICIENTS if k in coefficients}

    @classmethod
    def from_table(cls, speeds_rpm, K, C, M=None) -> "TabulatedBearing":
        """From (n, 2, 2) stacks of K, C (and M) at ``speeds_rpm`` (strictly increasing)."""
        speeds = tuple(float(s) for s in speeds_rpm)
        stacks = {"k": np.asarray(K, float), "c": np.asarray(C, float)}
        if M is not None:
            stacks["m"] = np.asarray(M, float)
        out = {}
        for key in BEARING_COEFFICIENTS:
            if key[0] in stacks:
                i, j = "xy".index(key[1]), "xy".index(key[2])
                out[key] = Coefficient(tuple(float(v) for v in stacks[key[0]][:, i, j]), speeds)
        return cls(out)

    @property
    def is_constant(self) -> bool:
        return all(c.is_constant for c in self._coefficients.values())

    def entry(self, key: str) -> Coefficient:
        return self._coefficients.get(key, ZERO)

    def table_speeds_rpm(self) -> np.ndarray:
        points = set()
        for c in self._coefficients.values():
            if c.speed_rpm is not None:
                points.update(c.speed_rpm)
        return np.array(sorted(points))

    def coefficients(self, speed_rpm, load=None) -> BearingCoefficients:
        shape = np.shape(speed_rpm)
        out = {m: np.zeros(shape + (2, 2)) for m in "kcm"}
        for key, c in self._coefficients.items():
            out[key[0]][..., "xy".index(key[1]), "xy".index(key[2])] = c.at(speed_rpm)
        return BearingCoefficients(out["k"], out["c"], out["m"])


class ConstantBearing(TabulatedBearing):
    """Constant 2 x 2 stiffness ``K`` (N/m), damping ``C`` (N s/m) and mass ``M`` (kg).

    Examples
    --------
    >>> b = ConstantBearing(K=[[1e8, 0], [0, 2e8]], C=[[1e3, 0], [0, 1e3]])
    >>> b.coefficients([0.0, 3000.0]).K.shape
    (2, 2, 2)
    """

    type_name = "constant"
    description = "constant stiffness, damping and mass matrices"

    def __init__(self, K=None, C=None, M=None):
        coefs = {}
        for prefix, mat in (("k", K), ("c", C), ("m", M)):
            if mat is None:
                continue
            mat = np.asarray(mat, float).reshape(2, 2)
            for i, a in enumerate("xy"):
                for j, b in enumerate("xy"):
                    if mat[i, j] != 0.0:
                        coefs[f"{prefix}{a}{b}"] = Coefficient(float(mat[i, j]))
        super().__init__(coefs)
