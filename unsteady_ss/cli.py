"""Command line: ``unsteady-ss reproduce --out DIR`` (the main job).

Argument parsing only; the work is :func:`unsteady_ss.paper.reproduce.reproduce`.
"""

from __future__ import annotations

import argparse
import sys

from .paper.reproduce import MAX_MONTE_CARLO_RUNS, reproduce

__all__ = ["main"]


def _build_parser():
    parser = argparse.ArgumentParser(
        prog="unsteady-ss",
        description="Wells & Queijo (1978) simplified unsteady aerodynamics: reproduce the "
                    "paper's figures and tables.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    rep = sub.add_parser(
        "reproduce",
        help="write every reproduced figure (PNG), table (Markdown, CSV) and results.json",
        description="Write every figure (PNG) and table (Markdown and CSV) that the package "
                    "reproduces, and results.json with the numbers behind them, into DIR.",
    )
    rep.add_argument("--out", required=True, metavar="DIR",
                     help="output folder (created if missing; must be empty unless --force)")
    rep.add_argument("--force", action="store_true",
                     help="replace an earlier output in a non-empty folder (other files are "
                          "kept)")
    rep.add_argument("--monte-carlo", type=_runs, default=0, metavar="N",
                     help="also run the Monte-Carlo study over N noise seeds per input "
                          "(local processes; default 0: skip)")
    return parser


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
        0 on success; 2 for a usage error or an output place that cannot be
        written (one line ``unsteady-ss: error: ...`` on stderr, no
        traceback); 130 when interrupted (Ctrl-C or ``SIGTERM``), with the
        output folder left as it was.
    """
    if argv is not None and (isinstance(argv, (str, bytes)) or not isinstance(argv, (list, tuple))
                             or not all(isinstance(a, str) for a in argv)):
        raise TypeError(f"argv must be a list of strings; got {argv!r}")
    parser = _build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse has printed the usage and its message
        return int(exc.code or 0)
    if args.command is None:
        parser.print_help()
        return 2
    try:
        reproduce(args.out, force=args.force, monte_carlo_runs=args.monte_carlo)
    except (ValueError, TypeError, OSError) as exc:
        print(f"unsteady-ss: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("unsteady-ss: interrupted; the output folder was left as it was", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
