"""The linear plant at one spin speed as a state space with named inputs and outputs.

``x' = A x + B w``, ``z = C x + D w`` from :func:`rotorsim.plant.state_space.first_order`,
the one interconnection the stability analysis and the run-up use.  Inputs by default:
every actuator's command (V) and the imbalance as two real force patterns,
``imbalance.re`` and ``imbalance.im``: the rig's complex imbalance force ``F`` (per unit
W^2) acts as ``f(t) = Re(F) w_re(t) - Im(F) w_im(t)``, so a steady spin at ``W`` is
``w_re = W^2 cos(W t)``, ``w_im = W^2 sin(W t)`` and the phasor response to ``F`` is
``H_re - i H_im``.  Outputs by default: every sensor (V), each actuator's ``.command``
(V) and ``.force`` (N); any station displacement (m) or bearing force ``B.force:x`` (N)
may be added.  Closed loop (the default
with a controller) an input command adds to the controller's.
"""
from __future__ import annotations

import io
from dataclasses import dataclass, field

import numpy as np

from .. import budget
from ..errors import InputError, Problem
from ..fe.banded import band_to_sparse
from ..plant import as_plant
from ..plant.state_space import first_order
from ..results_repr import short_repr
from .eigen import system_at
from .reduction import reduce_rotor
from .stability import FULL_LIMIT

IMBALANCE_INPUTS = ("imbalance.re", "imbalance.im")


@dataclass
class LinearPlant:
    """The state space of the plant at ``speed_rpm``; ``states`` names the blocks of ``x``."""

    __repr__ = short_repr
    speed_rpm: float
    loop: str
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    input_names: list
    output_names: list
    states: dict = field(default_factory=dict)     # part -> [first, stop) of x
    model: str = "full"
    rig_name: str = ""
    band_hz: float = 1000.0                  # the model's band: poles above it are the FE mesh's
    reduction_error: float | None = None     # a reduced model's FRF error over the band (plant_frd)

    @property
    def n_states(self) -> int:
        return self.A.shape[0]

    def beyond_band(self, poles=None) -> np.ndarray:
        """Mask of the poles above the model's band (``|p| / 2 pi > band_hz``)."""
        p = self.poles() if poles is None else poles
        return np.abs(p) / (2 * np.pi) > self.band_hz

    def poles(self) -> np.ndarray:
        """Eigenvalues of ``A`` (computed once: the files, the JSON and the summary all list them)."""
        key = self.A.tobytes()
        if getattr(self, "_poles", (None,))[0] != key:
            self._poles = (key, np.linalg.eigvals(self.A) if self.A.size else np.zeros(0, complex))
        return self._poles[1]

    def response(self, freq_hz) -> np.ndarray:
        """``C (i w I - A)^-1 B + D``: (n_freq, n_outputs, n_inputs)."""
        s = 2j * np.pi * np.atleast_1d(np.asarray(freq_hz, float))
        eye = np.eye(self.n_states)
        return np.array([self.C @ np.linalg.solve(sk * eye - self.A, self.B) + self.D for sk in s])

    def arrays(self) -> dict:
        """Everything as plain arrays and lists (the JSON, .npz and .mat contents)."""
        poles = self.poles()
        d = {"rig": self.rig_name, "speed_rpm": self.speed_rpm, "loop": self.loop, "model": self.model,
             "inputs": list(self.input_names), "outputs": list(self.output_names),
             "n_states": self.n_states, "states": {k: list(v) for k, v in self.states.items()},
             "A": self.A, "B": self.B, "C": self.C, "D": self.D, "band_hz": self.band_hz,
             "poles": poles, "poles_beyond_band": self.beyond_band(poles)}
        if self.reduction_error is not None:
            d["reduction_error"] = self.reduction_error
        return d

    def to_dict(self) -> dict:
        d = self.arrays()
        for k in "ABCD":
            d[k] = d[k].tolist()
        d["poles"] = {"real": d["poles"].real.tolist(), "imag": d["poles"].imag.tolist()}
        d["poles_beyond_band"] = d["poles_beyond_band"].tolist()
        return d

    def npz_bytes(self) -> bytes:
        d = self.arrays()
        buf = io.BytesIO()
        extra = {} if self.reduction_error is None else {"reduction_error": self.reduction_error}
        np.savez(buf, A=self.A, B=self.B, C=self.C, D=self.D, inputs=np.array(d["inputs"], dtype=str),
                 outputs=np.array(d["outputs"], dtype=str), speed_rpm=self.speed_rpm, loop=self.loop,
                 state_parts=np.array(list(self.states), dtype=str),
                 state_ranges=np.array(list(self.states.values()), dtype=np.int64).reshape(-1, 2),
                 band_hz=self.band_hz, poles=d["poles"], poles_beyond_band=d["poles_beyond_band"], **extra)
        return buf.getvalue()

    def mat_bytes(self) -> bytes:
        """MATLAB 5 .mat: A, B, C, D, inputs and outputs (cell arrays of names), speed_rpm, loop;
        in MATLAB ``ss(A, B, C, D, 'InputName', inputs, 'OutputName', outputs)``."""
        import scipy.io
        cell = lambda names: np.array(list(names), dtype=object).reshape(-1, 1)
        buf = io.BytesIO()
        scipy.io.savemat(buf, {"A": self.A, "B": self.B, "C": self.C, "D": self.D,
                               "inputs": cell(self.input_names), "outputs": cell(self.output_names),
                               "speed_rpm": self.speed_rpm, "loop": self.loop,
                               "state_parts": cell(self.states),
                               "state_ranges": np.array(list(self.states.values()), float).reshape(-1, 2),
                               "band_hz": self.band_hz, "poles": self.poles().reshape(-1, 1),
                               "poles_beyond_band": self.beyond_band().astype(float).reshape(-1, 1)},
                         oned_as="column")
        return buf.getvalue()

    def to_control(self):
        """A python-control ``StateSpace`` with the named inputs and outputs (``pip install
        rotorsim[control]``).  python-control reserves ``.`` in signal names (``sys.signal``),
        so each ``.`` is written ``_`` there: ``ax1.command`` is ``ax1_command``,
        ``imbalance.re`` is ``imbalance_re`` (:func:`control_names`)."""
        try:
            import control
        except ImportError:
            raise ImportError("to_control() needs the python-control package: "
                              "pip install 'rotorsim[control]'") from None
        return control.ss(self.A, self.B, self.C, self.D, inputs=control_names(self.input_names),
                          outputs=control_names(self.output_names), name=f"{self.rig_name or 'plant'} at "
                          f"{self.speed_rpm:g} rpm ({self.loop})")

    def summary(self) -> str:
        from .growth import judge
        poles, grows = judge(self.A)
        beyond = self.beyond_band(poles)
        loop = ("LOOP CLOSED: the rig's controller is inside and each command input adds to its command "
                "(u = r - K y); for controller design export the open-loop plant with --loop open"
                if self.loop == "closed" else "loop open: actuator commands in, every loop cut (the plant a "
                "controller is designed for)")
        model = self.model if self.reduction_error is None else (
            f"{self.model}, reduction error {100 * self.reduction_error:.3g} % (largest |H_reduced - H| over "
            f"each channel's largest |H|, {self.band_hz / 1000:g} .. {self.band_hz:g} Hz)")
        inside = poles[~beyond & (poles.imag >= 0)]
        least = ""
        if inside.size:
            z = -inside.real / np.maximum(np.abs(inside), 1e-300)
            k = int(np.argmin(z))
            least = f"; least damped within the band zeta {z[k]:.3g} at {abs(inside[k].imag) / (2 * np.pi):.4g} Hz"
        return "\n".join([
            f"{self.rig_name}: linear plant at {self.speed_rpm:g} rpm, {self.n_states} states",
            f"  {loop}",
            f"  model: {model}",
            f"  inputs  ({len(self.input_names)}): {', '.join(self.input_names)}",
            f"  outputs ({len(self.output_names)}): {', '.join(self.output_names)}",
            f"  poles: {int(np.sum(grows))} unstable" + (" (the plant at this speed is unstable)" if np.any(grows)
                                                          else "") + least,
            f"  {int(np.sum(beyond))} of {poles.size} poles beyond the model's band ({self.band_hz:g} Hz), "
            "marked in poles_beyond_band: the mesh's high shaft modes (lightly damped or undamped: a least "
            "damping over every pole reads them), a reduced basis' static corrections, fast actuator and "
            "filter poles" if np.any(beyond) else f"  every pole within the model's band "
                                                                 f"({self.band_hz:g} Hz)"])


def control_names(names) -> list:
    """Port names as python-control signal names: ``.`` -> ``_``, kept distinct (a second
    ``a_b`` becomes ``a_b_2``).

    Examples
    --------
    >>> control_names(["ax1.command", "x=0.5:y", "ax1_command"])
    ['ax1_command', 'x=0_5:y', 'ax1_command_2']
    """
    out, seen = [], set()
    for name in names:
        base = new = str(name).replace(".", "_")
        k = 1
        while new in seen:
            k += 1
            new = f"{base}_{k}"
        seen.add(new)
        out.append(new)
    return out


def _inputs(plant, inputs):
    """Port names -> first_order's inputs (the imbalance as its two real force patterns)."""
    F = plant.imbalance
    patterns = {"imbalance.re": F.real, "imbalance.im": -F.imag}
    if inputs is None:
        inputs = [*plant.actuator_names, *(IMBALANCE_INPUTS if np.any(F) else ())]
    out = []
    for k, name in enumerate(inputs):
        if name == "imbalance":
            out.extend((n, patterns[n]) for n in IMBALANCE_INPUTS)
        elif name in patterns:
            out.append((name, patterns[name]))
        else:
            plant.input(name, f"inputs[{k}]")
            out.append(name)
    if not np.any(F) and any(not isinstance(w, str) for w in out):
        raise InputError([Problem("inputs", "imbalance", "an input the rig has (it has no imbalance)",
                                  plant.source)])
    return out


def default_outputs(plant) -> list:
    return [*plant.sensor_names, *(f"{a}.command" for a in plant.actuator_names),
            *(f"{a}.force" for a in plant.actuator_names)]


def default_band_hz(rig, speed_rpm: float) -> float:
    """The model's band as ``rotorsim stability`` takes it: 10 x the top running speed (the rig's
    sweep, Campbell or run-up range, else this speed), at least 1 kHz."""
    top = abs(float(speed_rpm))
    analysis = getattr(rig, "analysis", None) or {}
    for name in ("sweep", "campbell", "runup"):
        if "stop_rpm" in analysis.get(name, {}):
            top = max(top, float(analysis[name]["stop_rpm"]))
            break
    return max(1000.0, 10 * top / 60)


def linearize(rig, speed_rpm: float, inputs=None, outputs=None, extra_outputs=(), loop: str | None = None,
              n_modes: int | None = None, band_hz: float | None = None) -> LinearPlant:
    """The plant at ``speed_rpm`` as a state space with named inputs and outputs.

    ``inputs`` / ``outputs``: port names (:mod:`rotorsim.plant.ports`; inputs also
    ``imbalance.re``, ``imbalance.im`` or ``imbalance`` for both); None: the defaults of
    the module docstring.  ``extra_outputs`` are added to the outputs (stations such as
    ``x=0.5:y``).  ``loop``: ``open``, ``closed`` or None (closed with a controller).  The
    full model up to 400 free DOFs, else (or with ``n_modes``) the reduced rotor of
    :mod:`rotorsim.analysis.reduction`, its error against the full model over the band
    reported (:func:`rotorsim.analysis.plant_frd.reduction_error`).  ``band_hz``: the model's
    band (default :func:`default_band_hz`); the export names the poles beyond it.

    Examples
    --------
    >>> import rotorsim
    >>> lin = rotorsim.linearize(rotorsim.load_rig("rigs/nasa_lewis_avc.yaml"), 6000.0, loop="open")  # doctest: +SKIP
    >>> lin.input_names[:2], lin.n_states                                                          # doctest: +SKIP
    """
    plant = as_plant(rig)
    if loop is not None:
        plant = plant.with_loop(loop)
    if not np.isfinite(speed_rpm):
        raise InputError([Problem("speed_rpm", speed_rpm, "a finite speed", "arguments")])
    band = default_band_hz(rig, speed_rpm) if band_hz is None else float(band_hz)
    if not (np.isfinite(band) and band > 0):
        raise InputError([Problem("band_hz", band_hz, "a frequency > 0 Hz", "arguments")])
    budget.check_stability(plant, 1, n_modes, key_path="speed_rpm", source=plant.source)
    ins = _inputs(plant, inputs)
    outs = [*(default_outputs(plant) if outputs is None else outputs), *extra_outputs]
    for k, name in enumerate(outs):
        plant.output(name, f"outputs[{k}]")
    if n_modes is None and plant.n_free <= FULL_LIMIT:
        M, D, K = (band_to_sparse(a, plant.mats.bw).toarray() for a in system_at(plant.mats, float(speed_rpm)))
        T, model = None, "full"
    else:
        red = reduce_rotor(plant, n_modes=n_modes or 30, ref_speed_rpm=float(speed_rpm))
        (M, D, K), T, model = red.matrices_at(float(speed_rpm)), red.T, f"reduced ({red.size} coordinates)"
    sys = first_order(plant, M, D, K, T, inputs=ins, outputs=outs, speed_rpm=float(speed_rpm))
    r = sys.n_coords
    parts = sys.parts
    a0, s0, xc = parts["actuator_states"], parts["sensor_states"], parts["controller_states"]
    states = {"rotor_positions": (0, r), "rotor_velocities": (r, 2 * r)}
    for i, a in enumerate(plant.actuators):
        states[f"{a.name}.states"] = (int(a0[i]), int(a0[i + 1]))
    for j, x in enumerate(plant.sensors):
        if s0[j + 1] > s0[j]:
            states[f"{x.name}.states"] = (int(s0[j]), int(s0[j + 1]))
    if xc.stop > xc.start:
        states["controller.states"] = (int(xc.start), int(xc.stop))
    states = {k: v for k, v in states.items() if v[1] > v[0]}
    lin = LinearPlant(float(speed_rpm), plant.loop, sys.A, sys.B, sys.C, sys.D, list(sys.input_names),
                      list(sys.output_names), states, model, plant.name, band)
    if T is not None:
        from .plant_frd import reduction_error
        lin.reduction_error = reduction_error(lin, plant, band)
    return lin
