"""Command line: ``unsteady-ss reproduce | model | identify ... --out DIR``, ``--version``.

Argument parsing only; the work is :func:`unsteady_ss.paper.reproduce.reproduce`
(the main job), :func:`unsteady_ss.commands.model_report` and
:func:`unsteady_ss.commands.identify_report`.
"""

from __future__ import annotations

import argparse
import importlib.metadata
import sys
import warnings

from .commands import (IDENTIFY_FILES, MODEL_FILES, identify_report, model_report,
                             nuisance_estimates)
from .paper.reproduce import MAX_MONTE_CARLO_RUNS, reproduce

__all__ = ["main"]


_MODEL_EXAMPLE = f"""example:
  unsteady-ss model examples/my_aircraft.toml --out my-aircraft

writes {", ".join(MODEL_FILES)} into DIR."""
_IDENTIFY_EXAMPLE = f"""example:
  unsteady-ss identify examples/identify_navion.toml --out navion-fit

writes {", ".join(IDENTIFY_FILES)} into DIR.
Exit status 0 for a fit that succeeded, 1 for one that did not (its files are
written, the message printed), 2 for bad input. The configuration's keys are
those of examples/identify_navion.toml (docs/cli.md)."""
_REPRODUCE_EXAMPLE = """example:
  unsteady-ss reproduce --out results"""


def _version():
    """The installed package's version (the source tree's when it is not installed)."""
    try:
        return importlib.metadata.version("unsteady_ss")
    except importlib.metadata.PackageNotFoundError:
        return "unknown (not installed)"


def _build_parser():
    parser = argparse.ArgumentParser(
        prog="unsteady-ss",
        description="Wells & Queijo (1978) simplified unsteady aerodynamics: reproduce the "
                    "paper's figures and tables, analyse your aircraft, identify its "
                    "derivatives from your flight data.",
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {_version()}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    rep = sub.add_parser(
        "reproduce",
        help="write every reproduced figure (PNG), table (Markdown, CSV) and results.json",
        description="Write every figure (PNG) and table (Markdown and CSV) that the package\n"
                    "reproduces, and results.json with the numbers behind them, into DIR.",
        epilog=_REPRODUCE_EXAMPLE, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _out_arguments(rep)
    rep.add_argument("--monte-carlo", type=_runs, default=0, metavar="N",
                     help="also run the Monte-Carlo study over N noise seeds per input "
                          "(local processes; default 0: skip)")
    mod = sub.add_parser(
        "model", help="modes, Bode plots and gust RMS of your aircraft file",
        description="For the aircraft of a TOML file: the modes, the Bode plots of q and n_z\n"
                    "per elevator and the RMS responses in moderate turbulence, of the\n"
                    "unsteady model against the quasi-steady one (PNG, CSV and JSON).",
        epilog=_MODEL_EXAMPLE, formatter_class=argparse.RawDescriptionHelpFormatter)
    mod.add_argument("aircraft", metavar="AIRCRAFT.toml", help="the aircraft file")
    _out_arguments(mod)
    ide = sub.add_parser(
        "identify", help="estimate derivatives from your flight data (output error)",
        description="Estimate the parameters a configuration file names from the flight data\n"
                    "file it names (output error, with Cramer-Rao bounds); write the estimates,\n"
                    "the diagnostics, the fit and residual plots and the saved result.",
        epilog=_IDENTIFY_EXAMPLE, formatter_class=argparse.RawDescriptionHelpFormatter)
    ide.add_argument("config", metavar="CONFIG.toml", help="the configuration file")
    _out_arguments(ide)
    return parser


def _out_arguments(parser):
    """``--out DIR`` and ``--force``, the same for every command."""
    parser.add_argument("--out", required=True, metavar="DIR",
                        help="output folder (created if missing; must be empty unless --force)")
    parser.add_argument("--force", action="store_true",
                        help="replace an earlier output in a non-empty folder (other files are "
                             "kept)")


def _runs(text):
    """``--monte-carlo N``: an integer 0 to MAX_MONTE_CARLO_RUNS (argparse reports the error)."""
    expected = f"expected an integer from 0 to {MAX_MONTE_CARLO_RUNS}"
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{expected}; got {text!r}") from None
    if not 0 <= value <= MAX_MONTE_CARLO_RUNS:  # checked here, so that the message names N
        raise argparse.ArgumentTypeError(f"{expected}; got {value}")
    return value


def main(argv=None):
    """Entry point of the ``unsteady-ss`` command; returns the exit status.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
        0 on success; 1 for an ``identify`` fit that did not succeed (its
        output written, the message on stderr); 2 for a usage error, bad
        input or an output place that cannot be written (one line
        ``unsteady-ss: error: ...`` on stderr, no traceback); 130 when
        interrupted (Ctrl-C or ``SIGTERM``), with the output folder left as
        it was.
    """
    if argv is not None and (isinstance(argv, (str, bytes)) or not isinstance(argv, (list, tuple))
                             or not all(isinstance(a, str) for a in argv)):
        raise TypeError(f"argv must be a list of strings; got {argv!r}")
    parser = _build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse has printed the usage and its message (or --version)
        return int(exc.code or 0)
    if args.command is None:
        parser.print_help()
        return 2
    try:
        with warnings.catch_warnings():  # each warning once, on one line
            warnings.showwarning = _warning_printer()
            return _run(args)
    except (ValueError, TypeError, OSError) as exc:
        print(f"unsteady-ss: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("unsteady-ss: interrupted; the output folder was left as it was", file=sys.stderr)
        return 130


def _run(args):
    """Run the command of the parsed `args`; return the exit status."""
    if args.command == "reproduce":
        reproduce(args.out, force=args.force, monte_carlo_runs=args.monte_carlo)
        return 0
    if args.command == "model":
        model_report(args.aircraft, args.out, force=args.force)
        print(f"unsteady-ss model: wrote {args.out}")
        return 0
    result = identify_report(args.config, args.out, force=args.force,
                             log=lambda line: print(f"unsteady-ss identify: {line}"))
    if not result.success:
        print(f"unsteady-ss identify: the fit did not succeed (its files are in {args.out}): "
              f"{_one_line(result.message)}", file=sys.stderr)
        return 1
    print(f"unsteady-ss identify: wrote {args.out}; converged in {result.iterations} "
          "iterations:")
    for name in result.names:  # the estimates with their Cramer-Rao bounds
        print(f"  {name} = {result.params[name]:.6g} +- {result.std[name]:.2g}")
    for name, value, std in nuisance_estimates(result):  # biases, initial states
        print(f"  {name} = {value:.6g} +- {std:.2g}")
    return 0


def _warning_printer():
    """A ``warnings.showwarning`` that prints each warning's text once, on one line."""
    seen = set()

    def show(message, category, filename, lineno, file=None, line=None):
        text = f"unsteady-ss: warning: {_one_line(message)} ({category.__name__})"
        if text not in seen:
            seen.add(text)
            print(text, file=sys.stderr if file is None else file)
    return show


def _one_line(message):
    """`message` (an exception or text) on one line."""
    return " ".join(str(message).split())


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
