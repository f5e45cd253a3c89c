"""ROSS's AMB example rotor: its unbalance response, the reference of tests/test_amb_ross.py.

Run only with a python that has ROSS (a separate venv: ROSS is not a rotorsim dependency)::

    python3 -m venv /tmp/rossvenv && /tmp/rossvenv/bin/pip install /work/ross_src "plotly<7"
    /tmp/rossvenv/bin/python benchmarks/ross_amb_reference.py --out tests/data/ross_amb_example.json

It needs a ROSS with ``ross/bearings/magnetic/`` (the snapshot at /work/ross_src, version
string 2.3.0).  Installed from that snapshot, pip leaves out ROSS's data files
(new_units.txt, available_materials.toml, assets/, ...): they were copied from the snapshot's
ross/ into the venv's site-packages/ross/ by hand, or ``import ross`` fails.

The rotor is ROSS's own ``rotor_example_amb_general_controllers()``
(ross/bearings/magnetic/amb_models.py; from doi.org/10.14393/ufu.di.2015.186), used as ROSS
builds it, except that its two ``MagneticBearingElement`` s are rebuilt with
``frequency=`` the speeds solved (ROSS's default samples its PID at 50 log-spaced
frequencies, 1..1e4 rad/s) and their coefficient functions made to pass through those
samples (:func:`_interpolate_through`: ROSS's smoothing spline does not); the response with
ROSS's own spline is stored too, as ``x_as_ross_interpolates``.  Everything else (g0, i0, ag,
nw, alpha, kp, ki, kd, n_f, k_amp, k_sense) is read back from the elements ROSS made.

``--time N`` instead times N runs of the unbalance response at ``--speeds`` speeds and
writes the wall times (benchmarks/amb.py runs that): ROSS's banners go to stdout, so the
results go to the ``--out`` file only.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import platform
import sys
import time
import warnings

RPM = 2.0 * math.pi / 60.0
SPEEDS_RPM = [1000.0 + 1500.0 * k for k in range(20)]     # 1000 .. 29500 rpm
UNBALANCE_NODE, UNBALANCE_KG_M = 27, 0.010 * 0.002          # ROSS's AMB tests: 10 g at 2 mm


def _plain(v):
    """A value ROSS stored (a numpy scalar or 0-d array), as the float its checks accept."""
    import numpy as np

    a = np.asarray(v, float)
    return float(a) if a.ndim == 0 else [float(x) for x in a]


def amb_rotor(rs, speeds_rad, exact=True):
    """ROSS's example rotor with its AMBs' coefficients sampled at ``speeds_rad``; ``exact``:
    and returned at those speeds as sampled (:func:`_interpolate_through`)."""
    from ross.bearings.magnetic.amb_models import rotor_example_amb_general_controllers

    base = rotor_example_amb_general_controllers()
    ambs = []
    for b in base.bearing_elements:
        ambs.append(rs.MagneticBearingElement(
            n=b.n, g0=_plain(b.g0), i0=_plain(b.i0), ag=_plain(b.ag), nw=_plain(b.nw),
            alpha=_plain(b.alpha), k_amp=_plain(b.k_amp), k_sense=_plain(b.k_sense),
            kp_pid=_plain(b.kp_pid), kd_pid=_plain(b.kd_pid), ki_pid=_plain(b.ki_pid),
            n_f=_plain(b.n_f), frequency=list(speeds_rad), tag=b.tag))
    rotor = rs.Rotor(base.shaft_elements, base.disk_elements, ambs)
    if exact:
        _interpolate_through(rotor.bearing_elements)
    return base, rotor


def _interpolate_through(bearings):
    """Make each AMB's coefficient functions pass through its own samples.

    ROSS's BearingElement fits a coefficient given at several frequencies with
    scipy.interpolate.UnivariateSpline (ross/bearing_seal_element.py,
    _process_coefficient), a smoothing spline that does not pass through its data: at
    1000 rpm the AMB stiffness it returns is 27.88 N/m where its own k_eq is 25.47 N/m.
    Piecewise-linear interpolation through the samples returns them exactly at the
    speeds solved (the only speeds asked for)."""
    from scipy.interpolate import interp1d

    for b in bearings:
        for name in ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"):
            setattr(b, f"{name}_interpolated", interp1d(b.frequency, getattr(b, name), kind="linear"))


def reference(rs) -> dict:
    speeds = [s * RPM for s in SPEEDS_RPM]
    base, rotor = amb_rotor(rs, speeds)
    resp = rotor.run_unbalance_response(UNBALANCE_NODE, UNBALANCE_KG_M, 0.0, frequency=speeds)
    q = resp.forced_resp                       # (ndof, n_speeds) complex
    _, spline = amb_rotor(rs, speeds, exact=False)
    q_spline = spline.run_unbalance_response(UNBALANCE_NODE, UNBALANCE_KG_M, 0.0, frequency=speeds).forced_resp
    nd = rotor.number_dof
    n_nodes = len(rotor.nodes_pos)
    b0 = base.bearing_elements[0]
    return {
        "source": "ROSS rotor_example_amb_general_controllers() (ross/bearings/magnetic/amb_models.py),"
                  " MagneticBearingElement (ross/bearing_seal_element.py); rig origin"
                  " doi.org/10.14393/ufu.di.2015.186",
        "ross_version": rs.__version__,
        "ross_source": "snapshot /work/ross_src (version string 2.3.0, with ross/bearings/magnetic/;"
                       " no git metadata in the snapshot)",
        "python": platform.python_version(),
        "made_by": "benchmarks/ross_amb_reference.py",
        "convention": "q = Re(Q exp(i W t)); ROSS's unbalance force Fx = m e W^2 exp(i phase),"
                      " Fy = -i Fx, phase 0",
        "unbalance": {"node": UNBALANCE_NODE, "kg_m": UNBALANCE_KG_M, "phase_rad": 0.0},
        "amb": {"nodes": [int(b.n) for b in rotor.bearing_elements], "g0": _plain(b0.g0), "i0": _plain(b0.i0),
                "ag": _plain(b0.ag), "nw": _plain(b0.nw), "alpha": _plain(b0.alpha), "kp": _plain(b0.kp_pid),
                "ki": _plain(b0.ki_pid),
                "kd": _plain(b0.kd_pid), "n_f": _plain(b0.n_f), "k_amp": _plain(b0.k_amp), "k_sense": _plain(b0.k_sense),
                "ki_n_per_a": _plain(b0.ki), "ks_n_per_m": _plain(b0.ks),
                "k_eq_n_per_m": [float(v) for v in rotor.bearing_elements[0].k_eq],
                "c_eq_n_s_per_m": [float(v) for v in rotor.bearing_elements[0].c_eq]},
        "node_positions_m": [float(v) for v in rotor.nodes_pos],
        "speed_rpm": SPEEDS_RPM,
        "x": {"re": [[float(q[nd * n, k].real) for n in range(n_nodes)] for k in range(len(speeds))],
              "im": [[float(q[nd * n, k].imag) for n in range(n_nodes)] for k in range(len(speeds))]},
        "y": {"re": [[float(q[nd * n + 1, k].real) for n in range(n_nodes)] for k in range(len(speeds))],
              "im": [[float(q[nd * n + 1, k].imag) for n in range(n_nodes)] for k in range(len(speeds))]},
        "x_as_ross_interpolates": {
            "note": "the same with ROSS's own smoothing-spline coefficients (UnivariateSpline)",
            "re": [[float(q_spline[nd * n, k].real) for n in range(n_nodes)] for k in range(len(speeds))],
            "im": [[float(q_spline[nd * n, k].imag) for n in range(n_nodes)] for k in range(len(speeds))]},
        "total_mass_kg": float(rotor.m),
    }


def speed_grid(n_speeds: int) -> list:
    """``n_speeds`` speeds 0..30000 rpm (rad/s), the first 1e-3 rad/s: ROSS's c_eq is
    Im C(iW) / W, undefined at rest."""
    speeds = [(30000.0 * k / (n_speeds - 1)) * RPM for k in range(n_speeds)]
    speeds[0] = 1e-3
    return speeds


def timing(rs, n_speeds: int, runs: int) -> dict:
    """Wall times of the unbalance response at :func:`speed_grid` speeds on a rotor built
    beforehand (untimed, as rotorsim's plant), after one warm-up run; with the response at
    the AMB nodes, for benchmarks/amb.py to check that the two solved the same model."""
    speeds = speed_grid(n_speeds)
    t0 = time.perf_counter()
    _, rotor = amb_rotor(rs, speeds)
    build_s = time.perf_counter() - t0

    def run():
        return rotor.run_unbalance_response(UNBALANCE_NODE, UNBALANCE_KG_M, 0.0, frequency=speeds)

    t0 = time.perf_counter()
    resp = run()
    first = time.perf_counter() - t0
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        run()
        times.append(time.perf_counter() - t0)
    nd, q = rotor.number_dof, resp.forced_resp
    nodes = [int(b.n) for b in rotor.bearing_elements]
    return {"n_speeds": n_speeds, "speed_rad_s": speeds, "times_s": times, "first_s": first,
            "build_s": build_s, "ross_version": rs.__version__, "amb_nodes": nodes,
            "x_re": [[float(q[nd * n, k].real) for n in nodes] for k in range(n_speeds)],
            "x_im": [[float(q[nd * n, k].imag) for n in nodes] for k in range(n_speeds)]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--time", type=int, default=0, help="time this many runs instead")
    ap.add_argument("--speeds", type=int, default=601)
    args = ap.parse_args(argv)
    warnings.filterwarnings("ignore")
    import ross as rs

    out = timing(rs, args.speeds, args.time) if args.time else reference(rs)
    with open(args.out + ".tmp", "w") as f:
        json.dump(out, f, indent=1)
    os.replace(args.out + ".tmp", args.out)
    print(f"ross {rs.__version__}: wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
