"""``rotorsim identify``: fit a transfer function to a measured frequency response.

Writes, into ``--out DIR``, ``<name>.yaml`` (the rig snippet, ascending
coefficients), ``<name>.json`` (fit report), ``<name>.csv`` (measured and
fitted magnitude/phase) and ``<name>.png`` (Bode comparison). Everything is
computed before the first file is written, so refused input or a failed fit
leaves no files behind.
"""
from __future__ import annotations

import io
import json
import sys
from pathlib import Path

from ..errors import InputError, Problem
from .common import add_output_options, check_out_folder, finite_float, whole_number

_order = whole_number(0)


def add_parser(subparsers) -> None:
    p = subparsers.add_parser(
        "identify",
        help="fit a transfer function to a measured frequency response",
        description="Fit a stable low-order transfer function to a measured frequency "
                    "response (CSV with frequency_hz and mag/phase_deg, mag_db/phase_deg or "
                    "real/imag; optional coherence) and write it as a rig-file snippet with "
                    "ascending coefficients. See docs/identify.md.")
    p.add_argument("measurement", metavar="MEASUREMENT", help="measurement CSV file")
    p.add_argument("--num-order", type=_order, required=True, metavar="N",
                   help="numerator order")
    p.add_argument("--den-order", type=_order, required=True, metavar="M",
                   help="denominator order")
    g = p.add_argument_group("scaling (default: <stem>.sensitivities.yaml beside the CSV, "
                             "else 1)")
    g.add_argument("--scale", type=finite_float, metavar="F",
                   help="multiply the measured ratio by F (e.g. 1.046e6)")
    g.add_argument("--response-sensitivity", type=finite_float, metavar="S",
                   help="sensitivity of the numerator (response) transducer, V per unit")
    g.add_argument("--reference-sensitivity", type=finite_float, metavar="S",
                   help="sensitivity of the denominator (reference) transducer, V per unit")
    g.add_argument("--sensitivities", metavar="FILE",
                   help="sensitivity YAML file (keys: response/reference or scale)")
    g.add_argument("--no-sidecar", action="store_true",
                   help="ignore <stem>.sensitivities.yaml beside the CSV")
    p.add_argument("--name", help="key of the block in the snippet (e.g. G21_inv, G22)")
    p.add_argument("--band", nargs=2, type=finite_float, metavar=("LOW", "HIGH"),
                   help="fit only the points between LOW and HIGH Hz")
    p.add_argument("--allow-unstable", action="store_true",
                   help="keep right-half-plane poles instead of mirroring them")
    p.add_argument("--no-coherence", action="store_true",
                   help="do not weight the fit by the coherence column")
    p.add_argument("--absolute", action="store_true",
                   help="fit absolute instead of relative error")
    add_output_options(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from ..identify import identify  # keeps `rotorsim --help` fast
    from ..identify.result import improper_orders

    improper = improper_orders(args.num_order, args.den_order, "--num-order")
    if improper:
        raise InputError([improper])
    check_out_folder(args.out)
    out = Path(args.out) if args.out else None
    result = identify(
        args.measurement, args.num_order, args.den_order, scale=args.scale,
        response_sensitivity=args.response_sensitivity,
        reference_sensitivity=args.reference_sensitivity, sensitivities=args.sensitivities,
        use_sidecar=not args.no_sidecar, use_coherence=not args.no_coherence,
        stable=not args.allow_unstable, band_hz=args.band, name=args.name,
        relative=not args.absolute)
    data = result.to_dict()
    if out is not None:
        files = _render(result, data)
        from ..io import write_bytes_atomic
        for suffix, payload in files.items():
            write_bytes_atomic(out / f"{result.name}{suffix}", payload)
    if args.json:
        json.dump(data, sys.stdout, indent=2)
        sys.stdout.write("\n")
    else:
        print(result.summary())
    return 0


def _render(result, data) -> dict:
    import csv

    header, rows = result.csv_table()
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    w.writerows([[f"{v:.10g}" for v in r] for r in rows])
    fig = result.plot()
    png = io.BytesIO()
    fig.savefig(png, format="png", dpi=120, bbox_inches="tight")
    return {".yaml": result.snippet().encode("utf-8"),
            ".json": (json.dumps(data, indent=2) + "\n").encode("utf-8"),
            ".csv": buf.getvalue().encode("utf-8"),
            ".png": png.getvalue()}
