"""``rotorsim plant RIG --speed-rpm S --out DIR [--modes N] [--frd]``: the linear plant as a named state
space, and its frequency response data."""
from __future__ import annotations

import json

from .common import (add_budget_options, add_set_option, check_out_folder, finite_float, load_cli_rig, points,
                     positive_int, print_text, refuse, speed_rpm)


def add_parser(sub) -> None:
    p = sub.add_parser("plant", help="the linear plant at a speed as a state space with named inputs and "
                                     "outputs (.npz, MATLAB .mat, JSON), and its frequency response (--frd)")
    p.add_argument("rig", help="rig file (YAML)")
    add_set_option(p)
    p.add_argument("--speed-rpm", type=speed_rpm, required=True, help="spin speed, rpm")
    p.add_argument("--input", action="append", default=None, metavar="NAME",
                   help="an input port; repeatable (default: every actuator command, imbalance.re, "
                        "imbalance.im)")
    p.add_argument("--output", action="append", default=[], metavar="NAME",
                   help="an output added to every sensor, command and actuator force (a station such "
                        "as x=0.5:y, a bearing force b1.force:x); repeatable")
    p.add_argument("--loop", choices=("open", "closed"), default=None,
                   help="default: closed when the rig has a controller (the summary says so); --loop open "
                        "is the plant a controller is designed for")
    p.add_argument("--modes", type=positive_int, default=None,
                   help="a reduced rotor with this many modes, its FRF error over the band reported "
                        "(default: the full rotor up to 400 free DOFs)")
    p.add_argument("--band-hz", type=finite_float, default=None,
                   help="the model's band: poles above it are named in the export (default: 10 x the rig's "
                        "top speed, at least 1 kHz, as rotorsim stability)")
    p.add_argument("--frd", action="store_true",
                   help="also write plant_frd.npz: the full model's response on a log grid, "
                        "control.frd(d['response'], d['omega'])")
    p.add_argument("--from-hz", type=finite_float, default=1.0, help="lowest frequency of --frd, Hz")
    p.add_argument("--to-hz", type=finite_float, default=None, help="highest frequency of --frd, Hz (default: "
                   "the band)")
    p.add_argument("--freq-points", type=points, default=1000, metavar="N", help="frequencies of --frd (log)")
    add_budget_options(p)
    p.add_argument("--out", metavar="DIR", default=None, help="folder for plant.npz, plant.mat, plant.json "
                   "(and plant_frd.npz; written as one set)")
    p.add_argument("--json", action="store_true", help="print the state space as JSON on stdout")
    p.set_defaults(func=run)


def run(args) -> int:
    import numpy as np

    from .. import linearize
    from ..budget import check_sweep
    from ..io import json_bytes, write_file_set

    check_out_folder(args.out)
    if args.band_hz is not None and not args.band_hz > 0:
        raise refuse("--band-hz", args.band_hz, "a frequency > 0 Hz")
    if args.frd and args.out is None:
        raise refuse("--frd", True, "--out DIR as well (the data are written to DIR/plant_frd.npz)")
    rig = load_cli_rig(args)
    lin = linearize(rig, args.speed_rpm, inputs=args.input, extra_outputs=args.output, loop=args.loop,
                    n_modes=args.modes, band_hz=args.band_hz)
    files = {"plant.npz": lin.npz_bytes(), "plant.mat": lin.mat_bytes(), "plant.json": json_bytes(lin.to_dict())}
    if args.frd:
        from ..analysis.plant_frd import frd_npz_bytes
        from ..plant import as_plant
        top = lin.band_hz if args.to_hz is None else args.to_hz
        if not args.from_hz > 0:
            raise refuse("--from-hz", args.from_hz, "a frequency > 0 Hz (the grid is log-spaced)")
        if not top > args.from_hz:
            raise refuse("--to-hz", top, f"a frequency above --from-hz ({args.from_hz:g})")
        check_sweep(rig, args.freq_points, key_path="--freq-points", source="command line")
        files["plant_frd.npz"] = frd_npz_bytes(lin, as_plant(rig).with_loop(lin.loop),
                                               np.geomspace(args.from_hz, top, args.freq_points))
    if args.out is not None:
        try:
            write_file_set(args.out, "plant", files)
        except OSError as err:
            raise refuse("--out", args.out, f"a folder the results can be written to ({err.strerror or err})") \
                from None
    text = json.dumps(lin.to_dict(), indent=2) if args.json else lin.summary()
    if args.frd:
        text += (f"\n  frequency response: {args.out}/plant_frd.npz, {args.freq_points} log-spaced frequencies "
                 f"{args.from_hz:g} .. {top:g} Hz of the full model (python: d = numpy.load(...); "
                 "control.frd(d['response'], d['omega']))") if not args.json else ""
    print_text(text)
    return 0
