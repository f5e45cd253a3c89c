"""The ``rotorsim`` command line.

Each subcommand is one module ``rotorsim/cli/cmd_<name>.py`` defining
``add_parser(subparsers)``, which registers the subcommand and sets
``func=run`` on it.  Modules are discovered, so adding a command touches no
shared file.  Exit status: 0 success, 2 refused input, 1 internal error, 3 a
search (``tune``) that ran and found nothing feasible (a command's ``run`` returns it).
"""
from __future__ import annotations

import argparse
import importlib
import os
import pkgutil
import sys
import traceback
import warnings

from ..errors import InputError

EXIT_OK, EXIT_INTERNAL, EXIT_INPUT = 0, 1, 2


def _command_modules():
    pkg = importlib.import_module(__name__)
    for info in sorted(pkgutil.iter_modules(pkg.__path__), key=lambda i: i.name):
        if info.name.startswith("cmd_"):
            yield importlib.import_module(f"{__name__}.{info.name}")


class HelpFormatter(argparse.HelpFormatter):
    """Help that shows every option's default (what ArgumentDefaultsHelpFormatter does),
    except where there is none to show: ``None`` (the rig's ``analysis:`` block or the
    help text says what happens) and off-by-default flags."""

    def _get_help_string(self, action):
        text = action.help or ""
        shown = action.default not in (None, False, [], argparse.SUPPRESS)
        if action.option_strings and shown and "default" not in text.lower():
            text += " (default: %(default)s)"
        return text


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose subcommands (and theirs) all use :class:`HelpFormatter`."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", HelpFormatter)
        super().__init__(*args, **kwargs)


def build_parser() -> argparse.ArgumentParser:
    from .. import __version__

    parser = Parser(
        prog="rotorsim",
        description="Rotordynamics of rotor-bearing systems with active vibration control.")
    parser.add_argument("--version", action="version", version=f"rotorsim {__version__}")
    parser.add_argument("--debug", action="store_true", help="show tracebacks of internal errors and of a plug-in's own failures")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for module in _command_modules():
        module.add_parser(sub)
    return parser


def report_input_error(err: InputError) -> None:
    for problem in err.problems:
        print(f"rotorsim: error: {problem.message()}", file=sys.stderr)


def _show_warning(message, category, filename, lineno, file=None, line=None):
    from .busy import clear
    clear()      # not on top of the elapsed-time line
    print(f"rotorsim: warning: {message}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    os.environ.setdefault("MPLBACKEND", "Agg")
    warnings.showwarning = _show_warning
    parser = build_parser()
    args = parser.parse_args(argv)  # argparse itself exits 2 on bad usage
    try:
        from .first_run import announce_compilation
        announce_compilation()   # one line on stderr if the numba kernels are about to compile
        from .busy import Elapsed
        with Elapsed(getattr(args, "command", None) or "command"):   # a line on a terminal past ~2 s
            return int(args.func(args) or 0)
    except InputError as err:
        if args.debug:   # a plug-in's own failure: the traceback its author needs to find the line
            for problem in err.problems:
                if getattr(problem, "trace", ""):
                    print(problem.trace, end="", file=sys.stderr)
        # problems found in a model (not in the file's text) carry no source: they are the rig's
        rig = getattr(args, "rig", None)
        report_input_error(err.with_source(rig) if isinstance(rig, str) else err)
        return EXIT_INPUT
    except KeyboardInterrupt:
        print("rotorsim: interrupted", file=sys.stderr)
        return EXIT_INTERNAL
    except MemoryError:
        # only reachable past the work budget (rotorsim/budget.py), raised by the user
        print("rotorsim: error: not enough memory for this analysis (the work budget was "
              "raised above what this machine has; lower --budget-gib or the sizes)", file=sys.stderr)
        return EXIT_INPUT
    except BrokenPipeError:
        # stdout closed early (`rotorsim ... | head -1`): the reader has what it wanted;
        # point stdout at /dev/null so the interpreter's final flush stays quiet
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return EXIT_OK
    except Exception as err:  # an internal error: say so plainly, trace only on request
        if args.debug:
            traceback.print_exc()
        print(f"rotorsim: internal error: {type(err).__name__}: {err}"
              " (rerun with --debug for the traceback)", file=sys.stderr)
        return EXIT_INTERNAL


def entry() -> None:
    # The matrices here are small (dense eig below a few hundred states, band solves):
    # BLAS threads buy little and, on a busy 2-core machine, cost up to 30x in contention.
    # Must be set before numpy loads; a user's own setting wins.
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    sys.exit(main())
