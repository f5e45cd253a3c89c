"""Sample and hold in a run-up: a digital controller driving the continuous plant.

The plant is integrated open loop (commands are inputs) by the same trapezoidal kernel;
at every sampling instant t_k = k T the sensors are read, the discrete controller
(Tustin, :mod:`rotorsim.plant.digital`) computes ``u_k``, and ``u_k`` is applied
``delay`` later and held until the next one arrives.  The integration step divides T
exactly; the delay is rounded to the nearest step (an error of at most h/2, reported as
``delay_steps``).  Limits act on the held command: clipped to the command limit; with a
current limit the applied command ramps toward each new value at ``I/C``
(:mod:`rotorsim.analysis.drive_limits`).  A held command changes only at a grid point,
so each step sees a constant (or linearly ramping) command: the trapezoid is exact there.
"""
from __future__ import annotations

import numpy as np


def sampled_step(plant, h: float) -> tuple[float, int, int]:
    """(step, steps per sample, delay in steps): the largest step <= ``h`` dividing T."""
    T = plant.controller.sample_period
    p = max(1, int(np.ceil(T / h - 1e-9)))
    step = T / p
    return step, p, int(round(plant.controller.delay / step))


def held_steps_per_cycle(plant, steps_per_cycle: int, top_rpm: float) -> int:
    """Steps per revolution at the top speed once the step divides a sample period: what the
    work budget counts (a 1 MHz sampler makes a run-up of a million steps per second)."""
    if not (plant.closed and plant.controller.sampled):
        return steps_per_cycle
    f = max(abs(top_rpm) / 60.0, 1e-9)
    return max(steps_per_cycle, int(np.ceil(1.0 / (plant.controller.sample_period * f))))


def held_loop_growth(plant, reduced, speed_rpm: float) -> float:
    """Largest real part (1/s) of the sampled closed loop's poles at one speed: the run-up's
    plant runs open, so its own matrix says nothing about the loop's stability."""
    from .stability import plant_growing
    s, grows = plant_growing(plant, speed_rpm, reduced)
    return float(np.max(s.real[grows])) if np.any(grows) else 0.0


class SampleAndHold:
    """The discrete controller, its delay line and the held commands, step by step."""

    def __init__(self, plant, p: int, d: int, n: int, limit: float, slew: np.ndarray):
        c = plant.controller
        Ad, Bd, Cd, Dd = c.discrete
        na, ns = len(plant.actuators), len(plant.sensors)
        rows = [plant.index_of("actuator", a) for a in c.outputs]
        cols = [plant.index_of("sensor", s) for s in c.inputs]
        self.Ad, self.Bd = Ad, np.zeros((Ad.shape[0], ns))
        self.Bd[:, cols] = Bd
        self.Cd = np.zeros((na, Ad.shape[0]))
        self.Cd[rows] = Cd
        self.Dd = np.zeros((na, ns))
        self.Dd[np.ix_(rows, cols)] = Dd
        self.xd = np.zeros(Ad.shape[0])
        self.p, self.d, self.limit, self.slew = p, d, limit, slew
        self.queue = []                     # (step index, command) waiting for its delay
        self.held = np.zeros(na)            # the command the hold gives, before limits
        self.applied = np.zeros(na)
        self.demand = np.zeros((n + 1, na))
        self.v_out = np.zeros((n + 1, na))
        self.done = -1

    def events(self, i0: int, i1: int) -> np.ndarray:
        """Grid points in [i0, i1] where the hold may change: samples and their arrivals."""
        k = np.arange(i0, i1 + 1)
        return k[(k % self.p == 0) | ((k >= self.d) & ((k - self.d) % self.p == 0)) | (k == i0) | (k == i1)]

    def at(self, i: int, y: np.ndarray) -> None:
        """At grid point ``i`` with the sensor signals ``y``: sample, and release what is due."""
        if i <= self.done:
            return
        self.done = i
        if i % self.p == 0:
            u = -(self.Cd @ self.xd + self.Dd @ y)
            self.xd = self.Ad @ self.xd + self.Bd @ y
            self.queue.append((i + self.d, u))
        while self.queue and self.queue[0][0] <= i:
            self.held = self.queue.pop(0)[1]

    def fill(self, i0: int, i1: int, u_cmd: np.ndarray) -> None:
        """The applied commands on [i0, i1] into ``u_cmd`` (i1 - i0 + 1, n_act)."""
        target = np.clip(self.held, -self.limit, self.limit) if self.limit > 0 else self.held
        m = np.arange(i1 - i0 + 1)[:, None]
        if np.any(self.slew > 0):
            gap = target - self.applied
            step = np.where(self.slew > 0, np.minimum(m * self.slew, np.abs(gap)), np.abs(gap))
            v = self.applied + np.sign(gap) * step
            v[0] = np.where(self.slew > 0, self.applied, target)
        else:
            v = np.broadcast_to(target, (m.size, target.size))
        u_cmd[:] = v
        self.demand[i0:i1 + 1] = self.held
        self.v_out[i0:i1 + 1] = v
        self.applied = np.array(v[-1], float)
