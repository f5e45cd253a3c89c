"""Identified blocks used where they are meant to go: rig files and actuator models.

The closed-loop rotor sweep of the issue's last must-show is not here (the
closed-loop rotor code does not exist yet); this checks the step before it:
the pasted snippet loads through the rig loader, the actuator sees exactly the
fitted block, and its force channels match those of the block the
measurement came from within the fit error.
"""
from pathlib import Path

import numpy as np
import pytest
from numpy.polynomial import polynomial as P

from rotorsim.identify import Measurement, fit_transfer_function, identify, rig_snippet

DATA = Path(__file__).parent / "data" / "identify"
G21_INV = ([1.36e6, 8.726], [1.0, 1.285e-4, 1.2638e-8])   # stable reading of Eq. 66
G22 = ([-0.42, -1.189e-3], [1.0, 1.041e-3, 4.86e-7])       # stable reading of Eq. 67
PIEZO = dict(Ke=33e6, KH=15e6, m=0.09, me=0.023, CH=500.0, d33n=9e-7)

RIG = """
name: identified hydraulic block
materials: {{steel: {{E: 2.0e+11, G: 8.0e+10, rho: 7800.0}}}}
shaft: [{{length: 0.5, od: 0.05, material: steel}}]
bearings: [{{name: b1, x: 0.1, kxx: 1.0e+6, kyy: 1.0e+6}}]
actuators:
  - name: ax1
    type: piezohydraulic
    x: 0.2
    direction: x
    params:
      piezo: {{Ke: 33.0e+6, KH: 15.0e+6, m: 0.09, me: 0.023, CH: 500.0, d33n: 9.0e-7}}
      hydraulic:
{hydraulic}
"""


def indent(snippet: str, n: int = 8) -> str:
    return "\n".join(" " * n + line for line in snippet.splitlines())


def tf(num, den, f):
    s = 2j * np.pi * np.asarray(f)
    return P.polyval(s, num) / P.polyval(s, den)


def test_identified_blocks_load_into_a_piezohydraulic_actuator(tmp_path):
    pytest.importorskip("actuators.piezohydraulic")
    loader = pytest.importorskip("rotorsim.rig.loader")
    g21 = identify(DATA / "paper_g21.csv", 1, 2)
    g22 = identify(DATA / "paper_g22.csv", 1, 2)
    rig_path = tmp_path / "rig.yaml"
    rig_path.write_text(RIG.format(hydraulic=indent(g21.snippet()) + "\n" + indent(g22.snippet())))
    rig = loader.load_rig(rig_path)
    act = rig.actuators[0].model
    f = np.geomspace(10.0, 5000.0, 200)
    np.testing.assert_allclose(act.block.G21_inv.freqresp(f), g21.response(f), rtol=1e-9)
    np.testing.assert_allclose(act.block.G22.freqresp(f), g22.response(f), rtol=1e-9)

    # the same actuator with the blocks the measurements were made from
    true_path = tmp_path / "true.yaml"
    true_path.write_text(RIG.format(hydraulic=indent(
        rig_snippet("G21_inv", *G21_INV) + rig_snippet("G22", *G22))))
    true_act = loader.load_rig(true_path).actuators[0].model
    s = 2j * np.pi * f
    (hc, hm), (tc, tm) = act.transfer(s), true_act.transfer(s)
    for got, want in ((hc, tc), (hm, tm)):
        db = 20 * np.log10(np.abs(got / want))
        assert np.abs(db).max() < 0.5
        assert np.abs(np.angle(got / want, deg=True)).max() < 3.0


def test_piezo_fit_matches_the_actuators_package_model():
    mod = pytest.importorskip("actuators.piezo_stack")
    theirs = mod.PiezoStack(**PIEZO).displacement_tf()
    # the test's own derivation (test_identify_fit.piezo_stack) and theirs agree ...
    from test_identify_fit import noisy, piezo_stack
    num, den = piezo_stack()
    f = np.arange(50.0, 30000.0, 5.0)
    np.testing.assert_allclose(theirs.freqresp(f), tf(num, den, f), rtol=1e-9)
    # ... and a noisy measurement of their model is fitted back to their poles
    model, _ = fit_transfer_function(f, noisy(theirs.freqresp(f), 11), 2, 4)
    want = np.sort_complex(np.asarray(theirs.poles(), complex))
    got = np.sort_complex(model.poles())
    assert np.abs(got - want).max() / np.abs(want).min() < 0.02
    assert np.abs(20 * np.log10(np.abs(model.at_hz(f) / theirs.freqresp(f)))).max() < 0.5
    # and the fitted block is accepted as a stack transfer function by a transfer_function actuator
    tfa = pytest.importorskip("actuators.transfer_function")
    r = identify(Measurement(f, noisy(theirs.freqresp(f), 12) * 1.36e6), 2, 4, name="command")
    import yaml
    params = yaml.safe_load(r.snippet())
    act = tfa.TransferFunctionActuator.from_params(params)
    np.testing.assert_allclose(act.command.freqresp(f), r.response(f), rtol=1e-9, atol=0)
