"""The actuator interface every plug-in implements.

An actuator is a linear block at one station along one line of action::

    force(s) = H_command(s) * command(s) + H_motion(s) * motion(s)

``command`` in V (from the controller), ``motion`` in m (the station's
displacement along the line of action), ``force`` in N (on the station, along
the line of action).  A positive command pushes (``H_command(0) > 0``); a passive
actuator resists motion (``H_motion(0) < 0``).

A new actuator is one short class: set ``type_name`` and ``description``,
implement :meth:`Actuator.from_params` and :meth:`Actuator.channels`; the base
class derives :meth:`transfer` and a minimal :meth:`state_space` from them.
Override :meth:`state_space` when the model has a natural structure to keep, and
:meth:`Actuator.structure` when the actuator attaches a mass, stiffness or damping to
its station (the channels must be proper: a moving mass belongs there).

Whatever a plug-in returns is checked where it is evaluated: :meth:`transfer` must
be finite at every ``s`` asked for (the loader probes only two frequencies) and
:meth:`state_space` must give a finite :class:`~rotorsim.lti.StateSpace`; a
subclass's own overrides are wrapped with the same checks.  A failure is an
:class:`~rotorsim.errors.InputError` naming the plug-in, so an analysis never writes
NaN or ends in an internal error over a plug-in's numbers.
"""
from __future__ import annotations

import functools
from collections.abc import Mapping
from typing import ClassVar

import numpy as np

from rotorsim.errors import InputError, Problem

from rotorsim.intervals import runs_where
from rotorsim.lti import (
    StateSpace, TransferFunction, balance, join_inputs, minreal, pole_table, realize,
)


def _plugin_problem(actuator, found, expected: str) -> InputError:
    cls = type(actuator)
    return InputError([Problem(f"actuator type {cls.type_name!r}", found,
                               f"{expected} (plug-in {cls.__module__}.{cls.__qualname__})")])


def _plugin_raised(actuator, err: BaseException, called: str) -> InputError:
    """The plug-in's own code raised: its failure, named as its own (traceback kept)."""
    from rotorsim.plugin_failure import plugin_failure
    cls = type(actuator)
    return InputError([plugin_failure(cls, err, called, f"actuators of type {cls.type_name!r}")])


def _raised_by_rotorsim(err: BaseException) -> bool:
    """True if ``err`` was raised in rotorsim's own code: a StateSpace refusing non-finite
    numbers or an improper channel refused by the realization is a bad value the plug-in
    gave, worded as such, not a crash of the plug-in's code."""
    tb = err.__traceback__
    while tb is not None and tb.tb_next is not None:
        tb = tb.tb_next
    return tb is not None and tb.tb_frame.f_globals.get("__name__", "").startswith("rotorsim.")


def _checked_response(actuator, s, hc, hm):
    """``(hc, hm)`` as arrays, or an InputError at the first non-finite value."""
    with np.errstate(all="ignore"):
        s, hc, hm = np.broadcast_arrays(np.asarray(s, complex), np.asarray(hc, complex),
                                        np.asarray(hm, complex))
        bad = ~(np.isfinite(hc) & np.isfinite(hm))
    if np.any(bad):
        k = np.unravel_index(int(np.argmax(bad)), bad.shape)
        raise _plugin_problem(actuator, f"H_command = {hc[k]}, H_motion = {hm[k]} at s = {s[k]}",
                              "a frequency response that is finite at every frequency "
                              f"(it is not at {abs(s[k].imag) / (2 * np.pi):.6g} Hz)")
    return hc, hm


def _wrap_transfer(method):
    @functools.wraps(method)
    def transfer(self, s):
        try:
            hc, hm = method(self, s)
        except InputError:
            raise
        except Exception as err:  # the plug-in's own failure, named as its own
            raise _plugin_raised(self, err, "transfer") from err
        return _checked_response(self, s, hc, hm)
    return transfer


def _wrap_state_space(method):
    @functools.wraps(method)
    def state_space(self):
        # a model is fixed once made (from_params): its realization is made and checked
        # once, not at every validation, budget and build step of every study case
        memo = getattr(self, "__dict__", {}).setdefault("_state_space_memo", {})
        if method not in memo:
            memo[method] = _checked_state_space(self, method)
        return memo[method]
    return state_space


def _checked_state_space(self, method):
    try:
        ss = method(self)
    except InputError:
        raise
    except Exception as err:  # StateSpace refuses non-finite matrices with ValueError
        if _raised_by_rotorsim(err):
            raise _plugin_problem(self, f"{type(err).__name__}: {err}",
                                  "a finite state-space realization") from err
        raise _plugin_raised(self, err, "state_space") from err
    if not isinstance(ss, StateSpace):
        raise _plugin_problem(self, repr(ss)[:120], "a state_space() that returns a StateSpace")
    return ss


def _share_poles(a: np.ndarray, b: np.ndarray, rtol: float = 1e-8) -> bool:
    return any(abs(p - q) <= rtol * max(abs(q), 1e-300) for p in a for q in b)


class Actuator:
    """Base class of actuator plug-ins (see the module docstring).

    Examples
    --------
    >>> from rotorsim.lti import tf
    >>> class Spring(Actuator):
    ...     type_name = "spring"
    ...     description = "a plain spring: force = -k motion"
    ...     def __init__(self, k):
    ...         self.k = k
    ...     @classmethod
    ...     def from_params(cls, params, key_path="params"):
    ...         return cls(float(params["k"]))
    ...     def channels(self):
    ...         return tf([0.0], [1.0]), tf([-self.k], [1.0])
    >>> Spring.from_params({"k": 1e5}).static_gains()
    (0.0, -100000.0)
    """

    type_name: ClassVar[str] = ""
    description: ClassVar[str] = ""
    inputs: ClassVar[tuple[str, ...]] = ("command", "motion")
    outputs: ClassVar[tuple[str, ...]] = ("force",)
    #: True if ``from_params`` reads ``params.allow_unstable`` itself; otherwise the rig
    #: loader takes that key out first (it applies the negative-stiffness rule to every type)
    reads_allow_unstable: ClassVar[bool] = False

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        # a plug-in's own evaluation methods get the checks the base class's have
        if "transfer" in cls.__dict__:
            cls.transfer = _wrap_transfer(cls.__dict__["transfer"])
        if "state_space" in cls.__dict__:
            cls.state_space = _wrap_state_space(cls.__dict__["state_space"])

    @classmethod
    def from_params(cls, params: Mapping, key_path: str = "params") -> "Actuator":
        """Validate ``params`` and build the actuator.

        Raise :class:`rotorsim.errors.InputError` with one Problem per issue,
        key paths like ``f"{key_path}.piezo.Ke"``.
        """
        raise NotImplementedError

    def channels(self) -> tuple[TransferFunction, TransferFunction]:
        """``(H_command, H_motion)`` as transfer functions (N/V, N/m)."""
        raise NotImplementedError

    def structure(self) -> dict:
        """What the actuator adds to the rotor's structure at its station, along its line of
        action: ``{"mass": kg, "stiffness": N/m, "damping": N s/m}`` (any subset; none: ``{}``).

        A moving mass (a voice coil's, a shaker's armature) is ``-m s^2`` in the motion channel,
        improper, so no realization can hold it; declared here it joins the structure's mass
        matrix, exactly and in every analysis (modes and Campbell included).  The same for a
        suspension's stiffness and a back-emf's damping ``(B l)^2 / R``.  The channels then
        carry only what is left (e.g. ``H_command = B l / R``, ``H_motion = 0``).
        """
        return {}

    def transfer(self, s) -> tuple[np.ndarray, np.ndarray]:
        """``(H_command(s), H_motion(s))`` at complex ``s`` (array), in N/V and N/m."""
        hc, hm = self.channels()
        s = np.asarray(s, dtype=complex)
        return hc(s), hm(s)

    def state_space(self) -> StateSpace:
        """Minimal, well-conditioned realization; inputs [command, motion], output [force]."""
        hc, hm = self.channels()
        joined = join_inputs(realize(hc), realize(hm))
        if not _share_poles(hc.poles(), hm.poles()):
            # minimal channels with distinct poles: the joined system is minimal already
            return joined
        # a common denominator would otherwise be realized twice
        return balance(minreal(joined))

    # -- conveniences built on the interface -------------------------------
    def frequency_response(self, f_hz) -> tuple[np.ndarray, np.ndarray]:
        """``transfer`` at ``s = 2 pi j f``."""
        return self.transfer(2j * np.pi * np.asarray(f_hz, dtype=float))

    def static_gains(self) -> tuple[float, float]:
        """``(H_command(0), H_motion(0))`` from the realization (real numbers)."""
        g = self.state_space().dcgain()
        return float(g[0, 0]), float(g[0, 1])

    def active_bands(self, f_hz) -> list[tuple[float, float]]:
        """Frequency bands (Hz) where, with zero command, the actuator feeds power
        into the station it is attached to.

        Over one cycle of motion ``x``, the actuator does work ``pi |x|^2
        Im H_motion(j w)`` on the station; a passive device has
        ``Im H_motion <= 0`` everywhere.  Curve-fitted models often do not.
        """
        f = np.asarray(f_hz, dtype=float)
        _, hm = self.frequency_response(f)
        scale = np.max(np.abs(hm)) if hm.size else 0.0
        return runs_where(f, hm.imag > 1e-12 * scale)

    @property
    def order(self) -> int:
        return self.state_space().n_states

    def poles(self) -> np.ndarray:
        return self.state_space().poles()

    def pole_table(self):
        return pole_table(self.poles())

    def __repr__(self) -> str:
        return f"<{type(self).__name__} type={self.type_name!r}>"


Actuator.transfer = _wrap_transfer(Actuator.transfer)
Actuator.state_space = _wrap_state_space(Actuator.state_space)
