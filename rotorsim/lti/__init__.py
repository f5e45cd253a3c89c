"""A small LTI toolkit: transfer functions in ascending powers of s, robust
realization, state space, interconnection and frequency response.

It knows nothing about rotors; actuators and controllers build on it.

Examples
--------
>>> from rotorsim.lti import tf, realize
>>> g = tf([1.36e6, 8.726], [1.0, 1.285e-4, 1.2638e-8])
>>> sys = realize(g)
>>> sys.n_states, sys.is_stable()
(2, True)
"""
from .minimal import hankel_singular_values, minreal  # noqa: F401
from .polynomials import polyval, roots  # noqa: F401
from .realize import balance, realize  # noqa: F401
from .response import (  # noqa: F401
    PoleInfo, bode, frequency_response, pole_table, relative_error,
)
from .statespace import (  # noqa: F401
    StateSpace, feedback, gain, join_inputs, parallel, resolvent_at, series, ss,
)
from .transfer import TransferFunction, tf, zpk  # noqa: F401

__all__ = [
    "TransferFunction", "tf", "zpk", "StateSpace", "ss", "gain", "series", "parallel",
    "join_inputs", "resolvent_at", "feedback", "realize", "balance", "minreal", "hankel_singular_values",
    "pole_table", "PoleInfo", "frequency_response", "bode", "relative_error", "polyval", "roots",
]
