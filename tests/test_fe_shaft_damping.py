"""Stationary proportional shaft damping, ``shaft[i].damping: {alpha, beta}``.

On a pinned shaft at rest every mode of ``M q'' + (alpha M + beta K) q' + K q = 0``
keeps its undamped shape, with damping ratio ``alpha / (2 w) + beta w / 2`` and
damped frequency ``w sqrt(1 - zeta^2)``: an exact check of the assembled C.
"""
import copy

import numpy as np
import pytest
import yaml

import rotorsim
from rotorsim.errors import InputError
from rotorsim.rig import rig_from_dict

with open("rigs/simply_supported.yaml") as fh:
    PINNED = yaml.safe_load(fh)
ALPHA, BETA = 8.0, 2.0e-5


def _pinned(alpha=None, beta=None, elements=20):
    data = copy.deepcopy(PINNED)
    sec = data["shaft"][0]
    sec["elements"] = elements
    damping = {k: v for k, v in (("alpha", alpha), ("beta", beta)) if v is not None}
    if damping:
        sec["damping"] = damping
    return rig_from_dict(data, source="<pinned>")


@pytest.mark.parametrize("method, elements", [("dense", 4), ("sparse", 20)])
@pytest.mark.parametrize("alpha, beta", [(ALPHA, 0.0), (0.0, BETA), (ALPHA, BETA)])
def test_modal_damping_of_proportional_damping(method, elements, alpha, beta):
    bare = rotorsim.modes(_pinned(elements=elements), 0.0, count=4, method=method)
    damped = rotorsim.modes(_pinned(alpha, beta, elements), 0.0, count=4, method=method)
    w = 2 * np.pi * bare.frequency_hz[::2]            # each frequency twice (x and y planes)
    zeta = alpha / (2 * w) + beta * w / 2
    assert np.all(bare.damping_ratio == 0.0)
    assert np.allclose(damped.damping_ratio[::2], zeta, rtol=1e-6)
    assert np.allclose(damped.frequency_hz[::2], bare.frequency_hz[::2] * np.sqrt(1 - zeta**2),
                       rtol=1e-8)


def test_resonant_peak_scales_as_one_over_zeta():
    """Driven at its first natural frequency, a lightly damped pinned shaft responds as
    (static modal response) / (2 zeta): doubling beta halves the response.  Euler beam,
    so there are no gyroscopics and the speed only sets the forcing frequency."""
    amps = []
    for beta in (BETA, 2 * BETA):
        data = copy.deepcopy(PINNED)
        data["beam"] = "euler"
        data["imbalance"] = [{"x": 0.5, "amount": 1e-5}]
        data["shaft"][0]["damping"] = {"beta": beta}
        rig = rig_from_dict(data, source="<e>")
        mode = rotorsim.modes(rig, 0.0, count=1)
        assert mode.damping_ratio[0] < 0.02            # lightly damped: one mode dominates
        res = rotorsim.sweep(rig, [mode.frequency_hz[0] * 60.0], at=[0.5])
        amps.append(res.to_dict()["stations"][0]["amplitude_m"][0])
    assert amps[0] / amps[1] == pytest.approx(2.0, rel=1e-2)


@pytest.mark.parametrize("damping, key_path, fragment", [
    ({"alpha": -1.0}, "shaft[0].damping.alpha", ">= 0"),
    ({"beta": "lots"}, "shaft[0].damping.beta", "number"),
    ({"gamma": 1.0}, "shaft[0].damping.gamma", "alpha"),
    (3.0, "shaft[0].damping", "mapping"),
])
def test_bad_damping_is_refused(damping, key_path, fragment):
    data = copy.deepcopy(PINNED)
    data["shaft"][0]["damping"] = damping
    with pytest.raises(InputError) as err:
        rig_from_dict(data, source="d.yaml")
    problems = {p.key_path: p for p in err.value.problems}
    assert key_path in problems, problems
    assert fragment in problems[key_path].expected
