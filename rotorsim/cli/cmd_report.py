"""``rotorsim report RIG --out DIR``: the API 617 / API 684 lateral analysis as one PDF
with a JSON and a Markdown twin."""
from __future__ import annotations

from .common import add_output_options, add_set_option, check_out_folder, load_cli_rig, print_text, refuse, speed_rpm


def add_parser(sub) -> None:
    p = sub.add_parser("report", help="API 617 lateral analysis: PDF, JSON and Markdown report")
    p.add_argument("rig", help="rig file (YAML)")
    for key, what in (("min", "minimum operating"), ("max", "maximum continuous"), ("trip", "trip")):
        p.add_argument(f"--{key}-rpm", type=speed_rpm, default=None,
                       help=f"{what} speed (default: the rig's analysis.operating.{key}_rpm)")
    add_set_option(p)
    add_output_options(p)
    p.set_defaults(func=run)


def run(args) -> int:
    import json

    from ..analysis.report import report
    from ..io import json_bytes, write_file_set
    from ..plots.report_pages import markdown, pages, pdf_bytes, sections
    from ..threads import blas_limited

    check_out_folder(args.out)
    _check_order(args)
    rig = load_cli_rig(args)
    with blas_limited():
        result = report(rig, args.min_rpm, args.max_rpm, args.trip_rpm)
    data = result.to_dict()
    if args.out is not None:
        figs = pages(result)
        # what each PDF page shows, so the PDF's contents can be read without a PDF reader
        listed = dict(data, pdf_pages=[sections(f) for f in figs])
        files = {"report.json": json_bytes(listed), "report.md": markdown(result).encode("utf-8"),
                 "report.pdf": pdf_bytes(figs)}
        try:
            write_file_set(args.out, "report", files)
        except OSError as err:
            raise refuse("--out", args.out, f"a folder the results can be written to ({err.strerror or err})") from None
    if args.json:
        print_text(json.dumps({k: data[k] for k in ("criticals", "level1", "verdict")}, indent=2))
    else:
        print_text(result.summary())
    return 0


def _check_order(args) -> None:
    """The speeds given on the command line in order, named by their flags (the rig's
    analysis.operating is judged by report itself, in its own words)."""
    from ..errors import InputError, Problem
    problems = []
    if args.min_rpm is not None and not args.min_rpm > 0:
        problems.append(Problem("--min-rpm", args.min_rpm, "a minimum operating speed > 0 rpm", "command line"))
    given = [(f"--{k}-rpm", getattr(args, f"{k}_rpm")) for k in ("min", "max", "trip")]
    given = [(flag, v) for flag, v in given if v is not None]
    for (flag_a, a), (flag_b, b) in zip(given, given[1:]):
        if b < a:
            problems.append(Problem(flag_b, b, f"a speed >= {flag_a} ({a:g} rpm): {', '.join(f for f, _ in given)} "
                                    "in increasing order", "command line"))
    if problems:
        raise InputError(problems)
