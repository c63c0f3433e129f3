"""`c4drake analyze --moves SEQ [--rules FILE] [--time S] [--json]`: solve a position.

With `--json`, one object: `exact` says whether the value is proved (then `plies`,
when found in time, are the moves to the end with best play and `best_moves` every
best move; without them `best_moves` is one move that keeps the value); otherwise
`best_moves` is a heuristic search's guess."""
from __future__ import annotations

import argparse
import json

from c4drake.game.board import Board, BoardError, other
from c4drake.game.rules import RuleSet, standard
from c4drake.search.engine import Engine, table_bits


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("analyze", help="game value, plies to the end and best moves of a position",
                       description="Solve the position reached by a move sequence from the empty board.")
    p.add_argument("--moves", required=True, metavar="SEQ",
                   help="0-based column digits from the empty board, players alternating from yellow"
                        " ('' = empty board)")
    p.add_argument("--rules", metavar="FILE", help="rules file (default: the standard game)")
    p.add_argument("--time", type=float, default=10.0, metavar="SECONDS",
                   help="time limit (default 10; a minute or more gets a search table of 400 MB, not 48)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=run)


def position(rules: RuleSet, moves: str) -> tuple[Board, int]:
    """The board after ``moves`` and the player to move; errors if illegal or finished."""
    moves = moves.strip()
    for i, ch in enumerate(moves):
        if not ch.isdigit():
            raise BoardError(f"move {i + 1}: {ch!r} is not a column digit")
    board, player = rules.new_board(), 1
    for i, ch in enumerate(moves):
        try:
            board.drop(int(ch), player)
        except BoardError as e:
            raise BoardError(f"move {i + 1} ({ch}): {e}") from None
        result = rules.outcome_after_move(board)
        if result is not None:
            how = "it is a draw" if result == 0 else f"{'yellow' if result == 1 else 'red'} has won"
            extra = "" if i + 1 == len(moves) else "; moves after it cannot be played"
            raise BoardError(f"the game is already over after move {i + 1}: {how}{extra}")
        player = other(player)
    return board, player


def run(args: argparse.Namespace) -> int:
    rules = RuleSet.load(args.rules) if args.rules else standard()
    if not args.time > 0:
        raise ValueError(f"--time must be positive, got {args.time}")
    board, player = position(rules, args.moves)
    result = Engine(rules, table_bits(args.time)).solve(board, player, args.time)
    if args.json:
        print(json.dumps(result.to_dict()))
        return 0
    who = "yellow" if player == 1 else "red"
    if result.exact:
        verdict = {1: f"{who} (to move) wins", 0: "draw", -1: f"{who} (to move) loses"}[result.value]
        if result.plies is not None:
            print(f"{verdict} in {result.plies} more move(s) with best play")
            print(f"best moves: {', '.join(map(str, result.best_moves))}")
        else:
            print(f"{verdict} with best play (proved; the number of moves not found within {args.time:g} s)")
            print(f"a move that keeps it: {result.best_moves[0]}")
    else:
        print(f"not solved within {args.time:g} s; best move found (a guess): {result.best_moves[0]}")
    print(f"searched {result.nodes} nodes to depth {result.depth} in {result.seconds:.3f} s")
    return 0
