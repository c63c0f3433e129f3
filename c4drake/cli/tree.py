"""`c4drake tree apply --board DEMO.txt --ops OPS.json [--json]`: replay a question.

Every hypothetical board the robot asks about is the demonstration's branch
changed by the tree's operations; the teaching transcript lists them per
question. This command turns a demonstration into its branch the way the
learner does (docs/gametree.md), applies the operations in order and prints
the board they give, so anyone can check a question. It imports nothing of
Drake or OpenCV.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from c4drake.game.board import Board
from c4drake.game.gametree import board_to_branch, branch_to_board
from c4drake.game.operations import apply_operations, parse_operations


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("tree", help="the game tree's operations (replay a question from its operations)")
    ts = p.add_subparsers(dest="tree_command", metavar="ACTION", required=True)
    a = ts.add_parser("apply", help="apply operations to a demonstration's branch and print the board",
                      description="Turn the demonstrated board into its branch (unknown steps where a player "
                                  "shows no chip), apply the operations in order, print the branch's board.")
    a.add_argument("--board", required=True, type=Path, metavar="DEMO.txt",
                   help="the demonstration: board text, top row first (or a JSON list of rows)")
    a.add_argument("--ops", required=True, type=Path, metavar="OPS.json",
                   help='a JSON list of operations, e.g. [["translate", 1, 2], ["add_action", 3, 2, 0]] '
                        '(or a transcript question with an "operations" key)')
    a.add_argument("--json", action="store_true", help='print {"board": [rows, top first]}')
    a.set_defaults(func=_apply)


def read_operations(path: Path) -> list:
    """The operations list from OPS.json (a list, or an object holding "operations")."""
    try:
        data = json.loads(path.read_text())
    except OSError as e:
        raise ValueError(f"{path}: cannot read ({e.strerror})") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise ValueError(f"{path}: not JSON ({e})") from None
    if isinstance(data, dict) and "operations" in data:
        data = data["operations"]
    try:
        return parse_operations(data)
    except ValueError as e:
        raise ValueError(f"{path}: {e}") from None


def _apply(args: argparse.Namespace) -> int:
    demo = Board.load(args.board)
    branch = apply_operations(board_to_branch(demo, pad=True), read_operations(args.ops))
    board = branch_to_board(branch)
    print(json.dumps({"board": board.to_text()}) if args.json else "\n".join(board.to_text()))
    return 0
