"""Frequency response between named ports of the plant at one spin speed.

The ports are those of :mod:`rotorsim.plant.ports`: an actuator's name is its command
input (V) and ``NAME.force`` its force output (N); a sensor's name is its output (V);
``imbalance``; a station ``x=0.5:y`` is a force input (N) or a displacement output (m);
a bearing's transmitted force is ``NAME.force:x`` or ``NAME.force:y`` (a bearing
transmits in two directions, so its output names the direction).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import budget
from ..errors import InputError, Problem
from ..plant import as_plant
from ..plant.frequency import frequency_response as _plant_response
from ..results_repr import NotebookDisplay


@dataclass
class FrequencyResponse(NotebookDisplay):
    """``output / input`` at each frequency (complex), units per the port names."""

    speed_rpm: float
    input: str
    output: str
    loop: str
    freq_hz: np.ndarray
    value: np.ndarray
    rig_name: str = ""
    unit: str = ""            # of output / input, e.g. m/N, V/V

    @property
    def magnitude(self) -> np.ndarray:
        return np.abs(self.value)

    @property
    def phase_deg(self) -> np.ndarray:
        """Phase unwrapped along the frequency axis (continuous through -180 degrees)."""
        return np.rad2deg(np.unwrap(np.angle(self.value)))

    def to_dict(self) -> dict:
        return {"speed_rpm": self.speed_rpm, "input": self.input, "output": self.output, "loop": self.loop,
                "freq_hz": self.freq_hz.tolist(), "real": self.value.real.tolist(),
                "imag": self.value.imag.tolist(), "magnitude": self.magnitude.tolist(),
                "phase_deg": self.phase_deg.tolist()}

    def csv_table(self):
        d = self.to_dict()
        keys = ["freq_hz", "real", "imag", "magnitude", "phase_deg"]
        return keys, [list(r) for r in zip(*(d[k] for k in keys))]

    def summary(self) -> str:
        k = int(np.argmax(np.abs(self.value)))
        unit = f" {self.unit}" if self.unit else ""
        return (f"{self.rig_name}: {self.output} / {self.input}{f' ({self.unit})' if self.unit else ''} at "
                f"{self.speed_rpm:g} rpm, loop {self.loop}, {self.freq_hz[0]:g}..{self.freq_hz[-1]:g} Hz "
                f"({self.freq_hz.size} points): peak {abs(self.value[k]):.4e}{unit} at {self.freq_hz[k]:g} Hz")

    def plot(self):
        from ..plots.frf import plot_frf
        return plot_frf(self)

    def __repr__(self) -> str:
        return f"<FrequencyResponse {self.output}/{self.input}, {self.freq_hz.size} frequencies>"


def check_frequencies(freq_hz, key_path: str = "freq_hz", source: str = "arguments") -> np.ndarray:
    """``freq_hz`` as a 1-D float array: at least one value, each finite and >= 0."""
    try:
        f = np.atleast_1d(np.asarray(freq_hz, float))
    except (TypeError, ValueError):
        raise InputError([Problem(key_path, freq_hz, "frequencies in Hz (numbers)", source)]) from None
    if f.ndim != 1 or f.size == 0 or not np.all(np.isfinite(f)) or np.any(f < 0):
        bad = f[~(np.isfinite(f) & (f >= 0))] if f.ndim == 1 and f.size else f
        raise InputError([Problem(key_path, bad.tolist()[:3] if bad.size else [],
                                  "one or more finite frequencies >= 0 Hz", source)])
    return f


def check_points(plant, n_points: int, key_path: str, source: str = "") -> None:
    """Refuse more frequency points than the work budget allows (each point is one band solve,
    estimated as a sweep's speed)."""
    budget.check_sweep(plant, int(n_points), key_path=key_path, source=source or plant.source)


def frequency_response(rig, speed_rpm: float, input: str, output: str, freq_hz, loop: str | None = None):
    """The response of ``output`` to ``input`` at spin speed ``speed_rpm`` over ``freq_hz``.

    ``loop`` ``open`` (actuators attached, every command zero but the input) or
    ``closed`` (every loop closed; an input command adds to the controller's command);
    None: as the plant is (closed with a controller).  Names: :mod:`rotorsim.plant.ports`.
    All frequencies are solved in one call of the band kernel.

    Examples
    --------
    >>> import numpy as np, rotorsim
    >>> rig = rotorsim.load_rig("rigs/friswell_5_9_1.yaml")                        # doctest: +SKIP
    >>> h = rotorsim.frequency_response(rig, 0.0, "x=0.5:x", "x=0.5:x", np.linspace(1, 200, 400))  # doctest: +SKIP
    """
    plant = as_plant(rig)
    if loop is not None:
        plant = plant.with_loop(loop)
    f = check_frequencies(freq_hz)
    check_points(plant, f.size, "freq_hz")
    h = _plant_response(plant, float(speed_rpm), f, [input], [output])[:, 0, 0]
    if not np.all(np.isfinite(h)):
        bad = f[~np.isfinite(h)]
        raise InputError([Problem("freq_hz", bad.tolist()[:3], "frequencies where the plant's dynamic "
                                  "stiffness is not singular (an undamped resonance or a free body at 0 Hz)",
                                  plant.source)])
    from ..plant.ports import response_unit
    unit = response_unit(plant.input(input), plant.output(output))
    return FrequencyResponse(float(speed_rpm), input, output, plant.loop, f, h, plant.name, unit)
