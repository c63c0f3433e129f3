"""`c4drake rules standard|check FILE`: print and validate rule files."""
from __future__ import annotations

import argparse

from c4drake.game.rules import RuleSet, standard


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("rules", help="print the standard rules or check a rules file")
    rs = p.add_subparsers(dest="rules_command", metavar="ACTION", required=True)
    rs.add_parser("standard", help="print the standard rule file").set_defaults(func=_standard)
    c = rs.add_parser("check", help="validate a rules file and summarise its conditions")
    c.add_argument("file")
    c.set_defaults(func=_check)


def _standard(args: argparse.Namespace) -> int:
    print(standard().dumps())
    return 0


def _check(args: argparse.Namespace) -> int:
    rules = RuleSet.load(args.file)
    print(f"{args.file}: {rules.rows} x {rules.columns} board, {len(rules.conditions)} condition(s)")
    for line in rules.summary():
        print(f"  {line}")
    return 0
