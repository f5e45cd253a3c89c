"""``rotorsim margins RIG [--speed-rpm S | --from-rpm A --to-rpm B --points N]``: loop margins and sensitivity."""
from __future__ import annotations

from .common import (add_output_options, add_set_option, any_int, emit_result, finite_float, load_cli_rig, refuse,
                     speed_rpm)
from .freq_grid import frequency_grid
from .speeds import add_range_options, default_points, speed_range


def add_parser(sub) -> None:
    p = sub.add_parser("margins", help="upper and lower gain, phase and delay margins, the Nyquist count and "
                                       "sensitivity peaks (ISO 14839-3 zones) of every control loop, at one "
                                       "speed or over speed")
    p.add_argument("rig", help="rig file (YAML)")
    add_set_option(p)
    add_range_options(p)
    p.add_argument("--speed-rpm", type=speed_rpm, default=None,
                   help="one speed, rpm (instead of --from-rpm/--to-rpm/--points)")
    p.add_argument("--from-hz", type=finite_float, default=1.0, help="lowest frequency of the log search grid, Hz")
    p.add_argument("--to-hz", type=finite_float, default=1.0e4, help="highest frequency of the search grid, Hz")
    p.add_argument("--freq-points", type=any_int, default=401, metavar="N",
                   help="log-spaced frequencies of the search grid; crossings and peaks are refined "
                        "between them by local solves")
    p.add_argument("--at-rpm", type=speed_rpm, default=None,
                   help="speed of the Nyquist and |S| curves (default: where the MIMO peak is largest)")
    p.add_argument("--delay-s", type=finite_float, default=0.0,
                   help="a pure delay added in every controller channel, s")
    add_output_options(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from .. import margins

    rig = load_cli_rig(args)
    if args.speed_rpm is not None:
        given = [o for o, v in (("--from-rpm", args.from_rpm), ("--to-rpm", args.to_rpm), ("--points", args.points))
                 if v is not None]
        if given:
            raise refuse(given[0], getattr(args, given[0][2:].replace("-", "_")),
                         "either --speed-rpm or a range (--from-rpm/--to-rpm/--points), not both")
    else:
        default_points(args, rig, cap=61)
    if args.freq_points < 3:
        raise refuse("--freq-points", args.freq_points, "a whole number of frequencies >= 3")
    if not args.delay_s >= 0:
        raise refuse("--delay-s", args.delay_s, "a delay >= 0 s")
    # the frequency grid alone first: 1e9 frequencies are refused before they are made
    _check_grid(rig, 1, args.freq_points, "--points", "command line")
    grid_args = type("G", (), {"from_hz": args.from_hz, "to_hz": args.to_hz, "points": args.freq_points,
                               "spacing": "log"})
    f = frequency_grid(grid_args)
    if args.speed_rpm is not None:
        speeds = [args.speed_rpm]
    else:
        speeds = speed_range(args, rig, "sweep", fallback_blocks=("campbell", "runup"),
                             check=lambda n, key, source: _check_grid(rig, n, f.size, key, source))
    return emit_result(margins(rig, speeds, freq_hz=f, detail_speed_rpm=args.at_rpm,
                               delay_s=float(args.delay_s)), args, "margins")


def _check_grid(rig, n_speeds: int, n_freq: int, speed_key: str, source: str) -> None:
    """The work budget of ``n_speeds`` x ``n_freq`` loop solves, blaming the larger factor
    (``--freq-points`` or what set the speeds)."""
    from dataclasses import replace

    from .. import budget
    from ..analysis.margins import margins_estimate   # the estimate rotorsim.margins checks itself
    key, value = ("--freq-points", n_freq) if n_freq >= n_speeds else (speed_key, n_speeds)
    work = margins_estimate(rig, n_speeds, n_freq)
    work = replace(work, work=f"margins on {n_speeds} speeds x {n_freq} frequencies ({work.work})")
    budget.require(work, key, value, source)
