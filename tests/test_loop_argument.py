"""One loop argument for every query: loop="open"|"closed", avc= its older alias."""
import numpy as np
import pytest

import rotorsim
from rotorsim.errors import InputError

RIG = "rigs/nasa_lewis_avc.yaml"


@pytest.fixture(scope="module")
def plant():
    return rotorsim.build(rotorsim.load_rig(RIG))


def test_loop_and_avc_name_the_same_switch(plant):
    speeds = np.array([3000.0, 9000.0])
    for loop, avc in (("open", False), ("closed", True)):
        a = rotorsim.sweep(plant, speeds, refine=False, loop=loop)
        b = rotorsim.sweep(plant, speeds, refine=False, avc=avc)
        assert a.avc == b.avc == avc
        np.testing.assert_array_equal(a.readings, b.readings)
        s1 = rotorsim.stability(plant, speeds, loop=loop)
        s2 = rotorsim.stability(plant, speeds, avc=avc)
        np.testing.assert_array_equal(s1.damping_ratio, s2.damping_ratio)
    # and the loop changes the answer (the switch is not ignored)
    closed = rotorsim.sweep(plant, speeds, refine=False, loop="closed").readings
    opened = rotorsim.sweep(plant, speeds, refine=False, loop="open").readings
    assert np.max(np.abs(closed - opened)) > 1e-3 * np.max(np.abs(opened))


def test_a_bad_or_contradicting_loop_is_refused(plant):
    with pytest.raises(InputError, match="loop: found 'on'; expected open or closed"):
        rotorsim.stability(plant, [0.0], loop="on")
    with pytest.raises(InputError, match="avc: found True"):
        rotorsim.sweep(plant, [1000.0], avc=True, loop="open")


def test_the_runup_takes_the_same_loop_argument(plant):
    a = rotorsim.runup(plant, 0.0, 3000.0, 0.05, loop="open")
    b = rotorsim.runup(plant, 0.0, 3000.0, 0.05, avc=False)
    assert a.avc is False and b.avc is False
    np.testing.assert_array_equal(a.envelope_m, b.envelope_m)
