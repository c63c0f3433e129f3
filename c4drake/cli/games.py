"""`c4drake games [--json]`: the saved games, as the dialogue offers them."""
from __future__ import annotations

import argparse
import json


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("games", help="list the saved games (the games taught, in the data directory)")
    p.add_argument("--json", action="store_true",
                   help='print [{"name": ..., "file": ..., "conditions": N}]; an unreadable file has "error"')
    p.set_defaults(func=_games)


def _games(args: argparse.Namespace) -> int:
    from dialogue.library import Library
    from dialogue.paths import games_dir
    from dialogue.words import ways_to_win

    games = Library(games_dir()).games()
    if args.json:
        print(json.dumps([g.to_json() for g in games]))
        return 0
    if not games:
        print(f"no saved games yet (they go in {games_dir()})")
    for g in games:
        if g.rules is None:
            print(f"   {g.path}: cannot be read ({g.error})")
        else:
            print(f"{g.name}: {ways_to_win(len(g.rules.conditions))} ({g.path})")
    return 0
