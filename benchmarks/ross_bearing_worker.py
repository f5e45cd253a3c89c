"""Peer worker: ROSS's plain journal bearing on the geometry of benchmarks/bearings.py.

Run only with the peer venv's python (``python -m benchmarks.bearings --peer ross`` does
that); ROSS is not a rotorsim dependency.  Results go to the JSON file named by ``--out``.

ROSS 2.3's ``PlainJournal`` is a thermo-hydro-dynamic model (the oil's viscosity from its
temperature field, lubricant ``ISOVG32`` at 50 C: about 0.02 Pa s, the isoviscous value of
the rotorsim case) of a bearing with two axial grooves (two 176 deg pads, ROSS's
documented configuration; a 360 deg film is not one of its geometries).  The physics is not
the same as rotorsim's isoviscous 360 deg film: this is a cost comparison on the same
geometry, load and speeds, with the coefficients recorded beside it.
"""
from __future__ import annotations

import argparse
import json
import time

import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--speeds", type=int, default=40)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    from ross.bearings.plain_journal import PlainJournal
    from ross.units import Q_

    speeds = np.linspace(500.0, 10000.0, args.speeds)
    t = time.perf_counter()
    c = time.process_time()
    b = PlainJournal(n=0, axial_length=0.025, journal_radius=0.025, radial_clearance=5e-5,
                     elements_circumferential=60, elements_axial=10, n_pad=2, pad_arc_length=176, preload=0,
                     geometry="circular", reference_temperature=50, frequency=Q_(list(speeds), "RPM"),
                     fxs_load=0, fys_load=-300.0, groove_factor=[0.52, 0.48], lubricant="ISOVG32",
                     sommerfeld_type=2, initial_guess=[0.1, -0.1], method="perturbation",
                     operating_type="flooded", oil_supply_pressure=0, oil_flow_v=Q_(37.86, "l/min"))
    wall, cpu = time.perf_counter() - t, time.process_time() - c
    out = {"speeds_rpm": speeds.tolist(), "wall_s": wall, "cpu_s": cpu, "grid": [60, 10, "per pad, 2 pads"],
           **{k: np.asarray(getattr(b, k), float).tolist() for k in ("kxx", "kxy", "kyx", "kyy", "cxx", "cyy")}}
    with open(args.out, "w") as fh:
        json.dump(out, fh)


if __name__ == "__main__":
    main()
