"""``pusher``: a prescribed-displacement device acting through its own stiffness.

``force = k (gain command - motion)``: the device's end moves ``gain * command``
(m/V) and pushes the station through a spring ``k`` (N/m).  This is how the
authors' earlier piezo pushers were modelled.  No dynamics, so no states.
"""
from __future__ import annotations

from rotorsim.lti import StateSpace, gain, tf

from .base import Actuator
from .params import ParamChecker


class Pusher(Actuator):
    """Ideal displacement source in series with a spring."""

    type_name = "pusher"
    description = "prescribed displacement through a spring: force = k (gain command - motion)"

    def __init__(self, k: float, gain_m_per_v: float):
        self.k = k
        self.gain = gain_m_per_v

    @classmethod
    def from_params(cls, params, key_path: str = "params") -> "Pusher":
        ck = ParamChecker(params, key_path)
        ck.keys(("k", "gain"))
        k = ck.number("k", gt=0.0)
        g = ck.number("gain", gt=0.0)
        ck.done()
        return cls(k, g)

    def channels(self):
        return tf([self.k * self.gain], [1.0]), tf([-self.k], [1.0])

    def state_space(self) -> StateSpace:
        return gain([[self.k * self.gain, -self.k]])
