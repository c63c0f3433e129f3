"""`c4drake match --rules FILE --levels A,B [--games N] [--time S] [--seed S] [--prove S] [--json]`.

Level A against level B on a rule set: N games (default 20) at S seconds a move
(default 1), A playing yellow in games 0, 2, 4, ..., each game from two opening
moves drawn uniformly from the seed. Prints A's wins, losses and draws; with
`--json` the last line of standard output is
`{"wins": W, "losses": L, "draws": D, "games": N, "forced": F}`, F counting the
lost games whose position after the opening moves the engine proved lost for
A's side, in S seconds a game (--prove; some proofs take minutes).
Several `--rules` files print a table (with `--json`, one line per file, in
order). Where standard error is a terminal, one line there says how far the
match has got.
"""
from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from c4drake.cli.args import positive_int, seconds, seed
from c4drake.game.rules import RuleSet, standard
from c4drake.search.levels import LEVEL_NAMES, PROVE_TIME, parse_level

if TYPE_CHECKING:
    from c4drake.experiments.matches import MatchResult


def two_levels(text: str) -> tuple[str | int, str | int]:
    parts = [p.strip() for p in text.split(",")]
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f"give two levels separated by a comma (e.g. perfect,paper), got {text!r}")
    try:
        return parse_level(parts[0]), parse_level(parts[1])
    except ValueError as e:
        raise argparse.ArgumentTypeError(str(e)) from None


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("match", help="one playing level against another on a rule set",
                       description=__doc__.split("\n\n")[1])
    p.add_argument("--rules", type=Path, action="append", metavar="FILE",
                   help="rules file (repeat for a table; default: the standard game)")
    p.add_argument("--levels", required=True, type=two_levels, metavar="A,B",
                   help=f"two levels of {', '.join(LEVEL_NAMES)}: A plays B")
    p.add_argument("--games", type=positive_int, default=20, help="games per rules file (default 20)")
    p.add_argument("--time", type=seconds, default=1.0, metavar="S", help="seconds a move (default 1)")
    p.add_argument("--seed", type=seed, default=0, help="seed of the openings and the levels' randomness")
    p.add_argument("--prove", type=seconds, default=PROVE_TIME, metavar="S",
                   help="seconds to prove a lost game lost from its opening, so that it counts as forced "
                        "(default %(default)g)")
    p.add_argument("--json", action="store_true", help="one JSON line per rules file")
    p.set_defaults(func=_match)


def _match(args: argparse.Namespace) -> int:
    from c4drake.experiments.matches import play_match

    level_a, level_b = args.levels
    files = args.rules or [None]
    rows = []
    terminal = sys.stderr.isatty()
    for path in files:
        rules = RuleSet.load(path) if path is not None else standard()
        name = path.name if path is not None else "standard"
        res = play_match(rules, level_a, level_b, args.games, args.time, args.seed, args.prove,
                         progress=_progress(name, args.games) if terminal else None)
        if terminal:
            print(file=sys.stderr)
        rows.append((name, res))
        if args.json:
            print(json.dumps(res.to_json()), flush=True)
    if args.json:
        return 0
    print(f"level {level_a} against level {level_b}, {args.games} games a file at {args.time:g} s a move "
          f"(seed {args.seed}); wins, losses and draws for {level_a}")
    width = max(len(n) for n, _ in rows)
    print(f"{'rules':{width}}  {'wins':>5} {'losses':>6} {'draws':>5} {'forced':>6}")
    for name, res in rows:
        print(f"{name:{width}}  {res.wins:>5} {res.losses:>6} {res.draws:>5} {res.forced:>6}")
        for game in res.lost:
            print(f"{'':{width}}  lost as {game}")
    return 0


def _progress(name: str, games: int) -> Callable[[MatchResult], None]:
    """One line on the terminal, written again after each game: where a long match has got to."""
    def show(res: MatchResult) -> None:
        print(f"\r{name}: game {res.games} of {games}: {res.wins} won, {res.losses} lost, {res.draws} drawn",
              end="", file=sys.stderr, flush=True)
    return show
