"""The `c4drake` command: one entry point, one sub-command per job.

Each sub-command lives in the module that owns its concept and registers
itself here through ``add_parser(subparsers)``; this file only wires them up,
so adding a command never means editing another module's code.
"""
from __future__ import annotations

import os
import signal
import sys


def _interrupted(signum: int, frame: object) -> None:
    """A Ctrl-C while this module itself loads: one line, no traceback (`main` then takes over)."""
    sys.stderr.write("interrupted\n")
    os._exit(130)


_default = signal.signal(signal.SIGINT, _interrupted)

# after the handler, so that a Ctrl-C while these load is quiet too
import argparse
import importlib
from typing import Sequence

signal.signal(signal.SIGINT, _default)

# (module, attribute) pairs; each provides add_parser(subparsers) that sets `func`.
COMMANDS: list[tuple[str, str]] = [
    ("c4drake.cli.rules", "add_parser"),
    ("c4drake.cli.learn", "add_parser"),
    ("c4drake.cli.analyze", "add_parser"),
    ("c4drake.cli.dialogue", "add_parser"),
    ("c4drake.cli.games", "add_parser"),
    ("c4drake.cli.scene", "add_parser"),
    ("c4drake.cli.check", "add_parser"),
    ("c4drake.cli.tree", "add_parser"),
    ("c4drake.cli.match", "add_parser"),
]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="c4drake",
        description="Teach a simulated Baxter robot Connect Four and its variants, then play it.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for module, attr in COMMANDS:
        getattr(importlib.import_module(module), attr)(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run one command; a Ctrl-C at any moment (start-up included) ends it with one line, not a traceback."""
    try:
        parser = build_parser()
        from c4drake.cli.dialogue import dialogue_argv  # no sub-command (or only dialogue options) = the dialogue
        args = parser.parse_args(dialogue_argv(sys.argv[1:] if argv is None else argv))
        if not getattr(args, "func", None):
            parser.print_help()
            return 0
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # e.g. `c4drake rules standard | head`
        sys.stderr.close()
        return 0
    except (ValueError, OSError) as e:  # our domain errors are ValueErrors with one-line messages
        print(f"c4drake: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
