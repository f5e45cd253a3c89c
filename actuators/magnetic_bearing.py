"""``magnetic_bearing``: one axis of an active magnetic bearing, linearized at its bias.

Two opposed electromagnets (one pole pair each, poles at ``pole_angle_deg`` to the axis)
driven in the differential mode: currents ``i0 + ic`` and ``i0 - ic``, air gaps
``g0 - x`` and ``g0 + x``.  Each magnet pulls with ``k i^2 / g^2``, ``k = mu0 n^2 A
cos(alpha) / 4`` (G. Schweitzer, E. H. Maslen (eds.), *Magnetic Bearings: Theory, Design,
and Application to Rotating Machinery*, Springer 2009: the magnet force and its bias
linearization; the reference ROSS cites for its ``MagneticBearingElement``), so the axis
force is::

    F(ic, x) = k [ (i0 + ic)^2 / (g0 - x)^2 - (i0 - ic)^2 / (g0 + x)^2 ]

and at the centre, to first order, ``F = ki ic + ks x`` with::

    ki = dF/dic = 4 k i0 / g0^2   = mu0 n^2 A i0 cos(alpha) / g0^2        (N/A)
    ks = dF/dx  = 4 k i0^2 / g0^3 = mu0 n^2 A i0^2 cos(alpha) / g0^3      (N/m)

the forms of ROSS's ``MagneticBearingElement``.  ``ks > 0`` is a *negative* stiffness:
the force points the way the rotor moved.  That is the device's nature, so the sign
rule that asks ``allow_unstable`` of other types exempts this one
(:mod:`rotorsim.rig.actuator_sign`).

The command (V) drives the control current through the amplifier, ``ic = gain /
(1 + s / (2 pi bandwidth_hz)) u``; until the block diagram has amplifier blocks, the
amplifier is folded into the command channel::

    H_command(s) = ki gain / (1 + s / w_b)        H_motion(s) = ks

Load capacity (``current_limit_a`` = ``i_max``, each coil's current in [0, i_max]): at
the centre the differential pair is exactly linear in ``ic``, ``F = 4 k i0 ic / g0^2 =
ki ic``, while both currents stay in range, ``ic <= min(i_max - i0, i0)``; hence the
linear capacity ``F_lin = ki min(i_max - i0, i0)``.  Past that, one coil is off and
the other at ``i_max``: ``F_sat = k i_max^2 / g0^2 = ki i_max^2 / (4 i0)`` is the most the
pair can pull at the centre (iron saturation not modelled; ``F_sat = F_lin`` when
``i_max = 2 i0``).  A coil ``{inductance_h, resistance_ohm, supply_voltage_v}`` bounds
the slew: the coil at ``i0`` has ``V_s - R i0`` left to change its current, so ``dF/dt
<= ki (V_s - R i0) / L``; a sinusoidal control current of amplitude ``I`` at ``w`` needs
``R i0 + I sqrt(R^2 + w^2 L^2) <= V_s``, so the capacity current is available up to the
power bandwidth ``w_p = sqrt(((V_s - R i0) / ic_max)^2 - R^2) / L``.  These limits are
reported (``rotorsim actuator``, ``rotorsim check``); no analysis enforces them yet.

``clearance_m`` (optional): the radial clearance ``Cmin`` of the auxiliary (touchdown)
bearing beside this AMB, below the gap ``g0``; sweeps grade the orbit there against it by
ISO 14839-2 (:mod:`rotorsim.analysis.amb_zones`).
"""
from __future__ import annotations

import math
from collections.abc import Mapping

from rotorsim.errors import MISSING
from rotorsim.lti import StateSpace, gain, tf

from .base import Actuator
from .params import ParamChecker

MU0 = 4.0e-7 * math.pi      # H/m, the value ROSS and Schweitzer & Maslen use
CONSTANT_KEYS = ("ki", "ks")
GEOMETRY_KEYS = ("gap", "bias_current", "pole_area", "turns", "pole_angle_deg")
OTHER_KEYS = ("amplifier", "coil", "current_limit_a", "clearance_m")
AMPLIFIER_KEYS = ("gain", "bandwidth_hz")
COIL_KEYS = ("inductance_h", "resistance_ohm", "supply_voltage_v")


def bias_constants(gap: float, bias_current: float, pole_area: float, turns: float,
                   pole_angle_deg: float) -> tuple[float, float]:
    """``(ki, ks)`` of the differential pair at its bias (module docstring).

    Examples
    --------
    >>> ki, ks = bias_constants(5.0e-4, 2.0, 3.0e-4, 100, 22.5)
    >>> round(ki, 2), round(ks, -1)
    (27.86, 111450.0)
    """
    k4 = MU0 * turns ** 2 * pole_area * math.cos(math.radians(pole_angle_deg))
    return k4 * bias_current / gap ** 2, k4 * bias_current ** 2 / gap ** 3


class MagneticBearing(Actuator):
    """One AMB axis: ``force = ki ic + ks motion``, ``ic`` from the command by the amplifier."""

    type_name = "magnetic_bearing"
    description = ("active magnetic bearing axis, differential pair at its bias: force = ki"
                   " gain/(1 + s/w_b) command + ks motion (ks > 0, negative stiffness)")

    def __init__(self, ki: float, ks: float, amplifier_gain: float = 1.0,
                 bandwidth_hz: float | None = None, bias_current: float | None = None,
                 current_limit: float | None = None, coil: Mapping | None = None,
                 geometry: Mapping | None = None, clearance: float | None = None):
        self.ki, self.ks = ki, ks
        self.clearance = clearance      # m: the auxiliary (touchdown) bearing's radial clearance
        self.amplifier_gain, self.bandwidth_hz = amplifier_gain, bandwidth_hz
        self.bias_current, self.current_limit = bias_current, current_limit
        self.coil = dict(coil) if coil else None
        self.geometry = dict(geometry) if geometry else None

    @classmethod
    def from_params(cls, params, key_path: str = "params") -> "MagneticBearing":
        ck = ParamChecker(params, key_path)
        ck.keys(CONSTANT_KEYS + GEOMETRY_KEYS + OTHER_KEYS)
        p = ck.params
        ki, ks, i0, geometry = _constants_or_geometry(ck)
        given = any(k in p for k in CONSTANT_KEYS)
        amp_gain, bandwidth = _amplifier(ck)
        i_max = ck.number("current_limit_a", gt=0.0, default=None)
        coil = _coil(ck)
        clearance = _clearance(ck, geometry)
        _needs_bias(ck, i0, given and "bias_current" not in p)
        if i0 is not None and i_max is not None and not i0 < i_max:
            ck.add("current_limit_a", p["current_limit_a"],
                   f"a current limit above the bias current {i0:g} A (each coil carries"
                   " i0 + ic and i0 - ic within [0, current_limit_a])")
        if coil and i0 is not None and not coil["supply_voltage_v"] > coil["resistance_ohm"] * i0:
            ck.add("coil.supply_voltage_v", p["coil"]["supply_voltage_v"],
                   f"a supply voltage above R i0 = {coil['resistance_ohm'] * i0:g} V, or the"
                   " coil cannot even hold its bias current")
        ck.done()
        return cls(ki, ks, amp_gain, bandwidth, i0, i_max, coil, geometry, clearance)

    # -- the linear model ------------------------------------------------------------
    @property
    def force_per_command(self) -> float:
        """``ki gain``, N/V: the static command gain."""
        return self.ki * self.amplifier_gain

    def channels(self):
        hc = (tf([self.force_per_command], [1.0]) if self.bandwidth_hz is None else
              tf([self.force_per_command], [1.0, 1.0 / (2 * math.pi * self.bandwidth_hz)]))
        return hc, tf([self.ks], [1.0])

    def state_space(self) -> StateSpace:
        if self.bandwidth_hz is None:
            return gain([[self.force_per_command, self.ks]])
        wb = 2 * math.pi * self.bandwidth_hz
        # state: the control current (A); force = ki ic + ks motion
        return StateSpace([[-wb]], [[wb * self.amplifier_gain, 0.0]], [[self.ki]], [[0.0, self.ks]])

    # -- limits ----------------------------------------------------------------------
    def load_capacity(self) -> dict | None:
        """Capacity at the centre (module docstring), or None without ``current_limit_a``.

        ``control_current_a`` is ``min(i_max - i0, i0)``, ``linear_n`` is ``ki`` times it,
        ``saturated_n`` is ``ki i_max^2 / (4 i0)`` (one coil at ``i_max``, the other off).
        """
        if self.current_limit is None or self.bias_current is None:
            return None
        i0, imax = self.bias_current, self.current_limit
        ic = min(imax - i0, i0)
        return {"control_current_a": ic, "linear_n": self.ki * ic,
                "saturated_n": self.ki * imax ** 2 / (4 * i0)}

    def coil_limits(self) -> dict | None:
        """``force_slew_n_per_s`` and, with a current limit, ``power_bandwidth_hz`` (None when
        the supply cannot drive the capacity current even at DC): module docstring."""
        if self.coil is None:
            return None
        L, R, V = (self.coil[k] for k in COIL_KEYS)
        headroom = V - R * self.bias_current
        out = {"force_slew_n_per_s": self.ki * headroom / L, "power_bandwidth_hz": None}
        cap = self.load_capacity()
        if cap is not None:
            ratio = headroom / cap["control_current_a"]
            out["power_bandwidth_hz"] = (math.sqrt(ratio ** 2 - R ** 2) / (2 * math.pi * L)
                                         if ratio > R else None)
        return out


def _constants_or_geometry(ck: ParamChecker):
    """``(ki, ks, bias current or None, geometry or None)`` from either form (None on a problem)."""
    p = ck.params
    given = [k for k in CONSTANT_KEYS if k in p]
    shape = [k for k in GEOMETRY_KEYS if k in p and k != "bias_current"]
    if given and shape:
        ck.add(shape[0], p[shape[0]], "either the constants ki and ks or the geometry ("
               + ", ".join(GEOMETRY_KEYS) + "), not both (bias_current may go with ki, ks)")
        return None, None, None, None
    if given:
        return (ck.number("ki", gt=0.0), ck.number("ks", ge=0.0),
                ck.number("bias_current", gt=0.0, default=None), None)
    if not shape and "bias_current" not in p:
        ck.add("", dict(p), "the constants ki (N/A) and ks (N/m), or the geometry " + ", ".join(GEOMETRY_KEYS))
        return None, None, None, None
    geometry = {"gap": ck.number("gap", gt=0.0), "bias_current": ck.number("bias_current", gt=0.0),
                "pole_area": ck.number("pole_area", gt=0.0), "turns": ck.number("turns", gt=0.0),
                "pole_angle_deg": _angle(ck)}
    if None in geometry.values():
        return None, None, None, None
    return (*bias_constants(**geometry), geometry["bias_current"], geometry)


def _angle(ck: ParamChecker):
    a = ck.number("pole_angle_deg", ge=0.0)
    if a is not None and not a < 90.0:
        ck.add("pole_angle_deg", ck.params["pole_angle_deg"],
               "an angle in [0, 90) degrees between each pole and the bearing axis")
        return None
    return a


def _amplifier(ck: ParamChecker):
    spec = ck.mapping("amplifier", required=False,
                      what="an amplifier {gain: A/V, bandwidth_hz: optional}")
    if spec is None:
        return 1.0, None        # ideal: the command is the control current, 1 A/V
    ck.keys(AMPLIFIER_KEYS, spec, "amplifier")
    g = ck.number("gain", spec, "amplifier", gt=0.0)
    bw = ck.number("bandwidth_hz", spec, "amplifier", gt=0.0, default=None)
    return (1.0 if g is None else g), bw


def _coil(ck: ParamChecker):
    spec = ck.mapping("coil", required=False,
                      what="a coil {inductance_h, resistance_ohm, supply_voltage_v}")
    if spec is None:
        return None
    ck.keys(COIL_KEYS, spec, "coil")
    out = {"inductance_h": ck.number("inductance_h", spec, "coil", gt=0.0),
           "resistance_ohm": ck.number("resistance_ohm", spec, "coil", ge=0.0),
           "supply_voltage_v": ck.number("supply_voltage_v", spec, "coil", gt=0.0)}
    return None if None in out.values() else out


def _clearance(ck: ParamChecker, geometry):
    """``clearance_m``: the auxiliary bearing's radial clearance, below the air gap g0 (the
    touchdown bearing catches the rotor before it reaches the magnets), or None."""
    c = ck.number("clearance_m", gt=0.0, default=None)
    if c is not None and geometry and geometry["gap"] is not None and not c < geometry["gap"]:
        ck.add("clearance_m", ck.params["clearance_m"],
               f"an auxiliary bearing clearance below the air gap {geometry['gap']:g} m (the"
               " touchdown bearing must catch the rotor before it reaches the magnets)")
        return None
    return c


def _needs_bias(ck: ParamChecker, i0, constants_without_bias: bool) -> None:
    """Limits and coils are about coil currents: with ki, ks alone the bias is unknown."""
    if not constants_without_bias:
        return
    for key in ("current_limit_a", "coil"):
        if key in ck.params:
            ck.add("bias_current", MISSING,
                   f"the bias current i0 in A, which {key} needs (with ki and ks given)")
            return
