"""The plain journal bearing as a bearing model: geometry, oil and load -> coefficients.

The rig gives ``diameter, length, radial_clearance, viscosity``, the ``model``
(``finite``: the Reynolds equation, :mod:`rotorsim.bearings.finite`; ``short``: the
closed form, :mod:`rotorsim.bearings.short`), the ``load`` (``static``: the bearing's
share of the rotor's weight and given loads, from the statics; or ``{x, y}`` in N) and
the speeds where the coefficients are computed.  Between and beyond those speeds the
coefficients are those of the table (linear, held at the ends), as for a rig's own
speed tables.  Tables are cached by geometry, model, grid and loads, so a study that
does not vary the bearing computes it once.
"""
from __future__ import annotations

from collections import OrderedDict

import numpy as np

from ..errors import InputError, Problem
from . import finite, short
from .base import BearingModel
from .film import Geometry
from .table import TabulatedBearing

_CACHE: OrderedDict = OrderedDict()
CACHE_SIZE = 64


class PlainJournalTable(TabulatedBearing):
    """The coefficient table of a plain journal bearing at its loads, with each speed's
    :class:`~rotorsim.bearings.film.FilmState` (eccentricity, attitude, film, flow...)."""

    type_name = "plain_journal"

    def __init__(self, states, model: str = "finite"):
        self.states, self.model = tuple(states), model
        speeds = [s.speed_rpm for s in self.states]
        base = TabulatedBearing.from_table(speeds, [s.K for s in self.states], [s.C for s in self.states])
        super().__init__(base._coefficients)
        #: journal centre relative to the bearing's at each table speed (m): the statics'
        #: linearization point
        self.journal_positions = np.array([s.position for s in self.states])


class PlainJournalBearing(BearingModel):
    """A plain (360 deg) journal bearing, isoviscous, aligned.

    Examples
    --------
    >>> b = PlainJournalBearing.from_params({"diameter": 0.05, "length": 0.01, "radial_clearance": 5e-5,
    ...     "viscosity": 0.02, "model": "short", "load": (0.0, -200.0), "speeds_rpm": (1000.0, 3000.0)})
    >>> round(b.table().states[1].eccentricity_ratio, 4)
    0.7361
    """

    type_name = "plain_journal"
    description = "plain journal bearing from geometry, viscosity and load (finite-length Reynolds or short)"

    def __init__(self, geometry: Geometry, model: str, load, speeds_rpm, grid=finite.DEFAULT_GRID,
                 tolerance=finite.DEFAULT_TOLERANCE, key_path: str = "bearings", source: str = ""):
        self.geometry, self.model, self.load = geometry, model, load
        self.load_speeds_rpm = tuple(float(s) for s in speeds_rpm)
        self.grid, self.tolerance = tuple(int(g) for g in grid), float(tolerance)
        self.key_path, self.source = key_path, source
        self._fixed = None

    @classmethod
    def from_params(cls, params: dict, key_path: str = "bearings", source: str = "") -> "PlainJournalBearing":
        geom = Geometry(float(params["diameter"]), float(params["length"]), float(params["radial_clearance"]),
                        float(params["viscosity"]))
        return cls(geom, params.get("model", "finite"), params.get("load", "static"), params["speeds_rpm"],
                   params.get("grid", finite.DEFAULT_GRID), params.get("tolerance", finite.DEFAULT_TOLERANCE),
                   key_path, source)

    @property
    def needs_load(self) -> bool:
        return isinstance(self.load, str)

    def states(self, loads) -> tuple:
        """The :class:`FilmState` at every speed under ``loads`` (n_speeds, 2), cached."""
        loads = np.asarray(loads, float).reshape(len(self.load_speeds_rpm), 2)
        key = (self.geometry, self.model, self.grid, self.tolerance, self.load_speeds_rpm, loads.tobytes())
        if key in _CACHE:
            _CACHE.move_to_end(key)
            return _CACHE[key]
        small = np.hypot(loads[:, 0], loads[:, 1]) <= 0.0
        if np.any(small):
            raise InputError([Problem(f"{self.key_path}.load", loads[small][0].tolist(),
                                      "a bearing that carries a load (with none the journal sits centred and "
                                      "a plain journal bearing is unstable at every speed: oil whip); give "
                                      "load: {x: N, y: N}", self.source)])
        try:
            if self.model == "short":
                out = tuple(short.solve(self.geometry, s, w) for s, w in zip(self.load_speeds_rpm, loads))
            else:
                out = tuple(finite.table(self.geometry, self.load_speeds_rpm, loads, self.grid, self.tolerance))
        except ValueError as err:
            raise InputError([Problem(f"{self.key_path}.load", f"{np.abs(loads).max():.6g} N",
                                      f"a load the film can carry over speeds_rpm ({err}): a larger or longer "
                                      "bearing, a smaller clearance, a more viscous oil or higher speeds",
                                      self.source)]) from None
        _CACHE[key] = out
        while len(_CACHE) > CACHE_SIZE:
            _CACHE.popitem(last=False)
        return out

    def at_load(self, loads) -> PlainJournalTable:
        return PlainJournalTable(self.states(loads), self.model)

    def table(self) -> PlainJournalTable:
        """The table at the rig's given load (``load: {x, y}``)."""
        if self._fixed is None:
            if self.needs_load:
                raise ValueError("load: static: the load comes from the rotor's statics (build the rig)")
            self._fixed = self.at_load(np.tile(np.asarray(self.load, float), (len(self.load_speeds_rpm), 1)))
        return self._fixed

    # a given load: the model is its table
    def entry(self, key):
        return self.table().entry(key)

    def coefficients(self, speed_rpm, load=None):
        if load is not None:
            loads = np.tile(np.asarray(load, float), (len(self.load_speeds_rpm), 1))
            return self.at_load(loads).coefficients(speed_rpm)
        return self.table().coefficients(speed_rpm)

    def table_speeds_rpm(self) -> np.ndarray:
        return np.asarray(self.load_speeds_rpm)
