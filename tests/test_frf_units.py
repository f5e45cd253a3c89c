"""``rotorsim frf`` states the unit of output / input in its summary (issue 23, item 12d).

The unit follows from the ports (rotorsim/plant/ports.py): a station force in N to a station
displacement in m is m/N; an actuator's command in V to a sensor's output in V is V/V.
"""
import re

import pytest

from rotorsim.cli import main


@pytest.mark.parametrize("rig,inp,out,unit", [
    ("rigs/friswell_5_9_1.yaml", "x=0.5:x", "x=0.5:x", "m/N"),
    ("rigs/nasa_lewis_avc.yaml", "ax1", "px", "V/V"),
])
def test_the_summary_states_the_unit(capsys, rig, inp, out, unit):
    assert main(["frf", rig, "--speed-rpm", "0", "--input", inp, "--output", out,
                 "--points", "50"]) == 0
    text = capsys.readouterr().out
    assert f"{out} / {inp} ({unit})" in text
    assert re.search(rf"peak \d\.\d{{4}}e[+-]\d+ {re.escape(unit)} at ", text), text
