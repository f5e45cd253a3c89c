"""What a bearing model is: an object that gives its coefficients at any speed.

A bearing couples a shaft station to ground (or to its housing) through the force
``-(K d + C d' + M d'')``, ``d`` the (x, y) motion of the journal relative to the
bearing, y vertical.  A model gives the three 2 x 2 matrices at any spin speed
(and, when it depends on it, at a static load); the bearing element asks the model
(:mod:`rotorsim.elements.bearing`), so a new model (fluid film, seal, a user's own)
is one class here or in a plug-in (:mod:`rotorsim.bearings.registry`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

BEARING_COEFFICIENTS = ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy", "mxx", "mxy", "myx", "myy")


@dataclass(frozen=True)
class BearingCoefficients:
    """Stiffness ``K`` (N/m), damping ``C`` (N s/m), mass ``M`` (kg): each ``(..., 2, 2)``
    over the speeds asked for, rows and columns ``(x, y)``."""

    K: np.ndarray
    C: np.ndarray
    M: np.ndarray

    def entry(self, key: str) -> np.ndarray:
        """One coefficient by its rig name (``kxy`` is ``K[..., 0, 1]``)."""
        mat = {"k": self.K, "c": self.C, "m": self.M}[key[0]]
        return mat[..., "xy".index(key[1]), "xy".index(key[2])]


class BearingModel:
    """Base of every bearing model.

    A model sets ``type_name`` and ``description`` and implements
    :meth:`coefficients`.  A plug-in also provides ``from_params(params, key_path)``
    (a classmethod making the model from the rig entry's ``params``; raise
    :class:`ValueError` naming what is wrong).  A model whose coefficients depend on
    the static load it carries (a fluid film) sets ``needs_load = True`` and
    implements :meth:`at_load`; the builder then computes the load from the rotor's
    statics (:mod:`rotorsim.fe.statics`) and uses the model it returns.
    """

    type_name: str = ""
    description: str = ""
    needs_load: bool = False

    @property
    def is_constant(self) -> bool:
        """Whether the coefficients are the same at every speed."""
        return False

    def coefficients(self, speed_rpm, load=None) -> BearingCoefficients:   # pragma: no cover - abstract
        """K, C, M at ``speed_rpm`` (scalar or array), at static ``load`` (N, (x, y)) if used."""
        raise NotImplementedError

    def at_load(self, loads):
        """The model at the static loads ``loads`` (n_speeds, 2) (N, x and y, the force the
        journal puts on the bearing) at :attr:`load_speeds_rpm`: a load-free model."""
        raise NotImplementedError(f"{type(self).__name__} does not depend on a load")

    #: where a load-dependent model needs its loads (rpm)
    load_speeds_rpm: tuple = (0.0,)

    def table_speeds_rpm(self) -> np.ndarray:
        """Speeds between which the coefficients are linear (empty: none known)."""
        return np.zeros(0)

    def entry(self, key: str):
        """One coefficient as assembly reads it (``at(speeds)``, ``is_constant``,
        ``value``, ``speed_rpm``)."""
        return ModelEntry(self, key)

    def static_stiffness(self, speed_rpm: float = 0.0) -> np.ndarray:
        """The 2 x 2 stiffness the statics use (K at ``speed_rpm``)."""
        return np.asarray(self.coefficients(float(speed_rpm)).K, float)


class ModelEntry:
    """One coefficient of a model, in the form assembly reads coefficients."""

    def __init__(self, model: BearingModel, key: str):
        self.model, self.key = model, key

    @property
    def is_constant(self) -> bool:
        return self.model.is_constant

    @property
    def value(self) -> float:
        return float(self.at(0.0))

    @property
    def speed_rpm(self):
        points = self.model.table_speeds_rpm()
        return tuple(points) if len(points) else None

    def at(self, speed_rpm):
        out = np.asarray(self.model.coefficients(speed_rpm).entry(self.key), float)
        return float(out) if out.ndim == 0 else out
