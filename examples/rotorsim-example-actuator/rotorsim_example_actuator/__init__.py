"""An electrodynamic shaker (voice coil) as a rotorsim actuator plug-in.

The coil (resistance R, inductance L) is driven by the command voltage; the
force is ``Kf i`` and the coil's motion induces the back-EMF ``Kf v``; a
suspension spring ``k`` ties the moving part to the frame::

    force = Kf / (R + L s) * command - (k + Kf^2 s / (R + L s)) * motion

The back-EMF term is a damper seen through the coil's electrical lag, so the
device is passive with zero command.
"""
from actuators import Actuator
from actuators.params import ParamChecker
from rotorsim.lti import tf


class VoiceCoil(Actuator):
    type_name = "voice_coil"
    description = "electrodynamic shaker: coil R, L, force constant Kf, suspension k"

    def __init__(self, Kf, R, L, k):
        self.Kf, self.R, self.L, self.k = Kf, R, L, k

    @classmethod
    def from_params(cls, params, key_path="params"):
        ck = ParamChecker(params, key_path)
        ck.keys(("Kf", "R", "L", "k"))
        Kf = ck.number("Kf", gt=0.0)   # N/A
        R = ck.number("R", gt=0.0)     # ohm
        L = ck.number("L", ge=0.0)     # H
        k = ck.number("k", gt=0.0)     # N/m
        ck.done()
        return cls(Kf, R, L, k)

    def channels(self):
        coil = [self.R, self.L]  # ascending: R + L s
        command = tf([self.Kf], coil)
        motion = tf([-self.k * self.R, -(self.k * self.L + self.Kf ** 2)], coil)
        return command, motion
