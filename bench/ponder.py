"""Pondering figures: what thinking in the person's turn adds to the robot's moves.

Run: python bench/ponder.py [--families house,five,...] [--positions 16] [--think 6] [--time 2] [--seed 0]

For each family (bench/engine.py's FAMILIES), ``--positions`` positions with the
person to move after 8-16 moves of level-4 self-play from two random moves (the
same on every version of the engine; level 4 is a fixed-depth search); the
person's reply is `paper`'s. Then `perfect` moves at ``--time`` s twice, each
time from a fresh engine: once straight away, once after ``--think`` seconds of
pondering while the person "thinks" (:mod:`c4drake.search.ponder`). Printed per
family: how many of the moves were proved (a win, draw, loss or "no loss"),
rather than best guesses, with and without pondering; how many moves changed;
how many of the moves played without pondering the pondering proved to lose
while the move it led to is not known to (a loss avoided); and the losing moves
the pondering proved. One process, the ponder thread on the second core: run it
alone on the machine.
"""
from __future__ import annotations

import argparse
import random
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout's package, not an installed one
sys.path.insert(0, str(Path(__file__).resolve().parent))

from engine import FAMILIES, NAME_WIDTH, self_play_position  # noqa: E402

from c4drake.game.board import other  # noqa: E402
from c4drake.search.engine import Engine  # noqa: E402
from c4drake.search.ponder import Ponderer, timed_study  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--families", default="house,five,yrry,y-diag3,gap")
    ap.add_argument("--positions", type=int, default=16)
    ap.add_argument("--think", type=float, default=6.0, help="seconds the person thinks (default 6)")
    ap.add_argument("--time", type=float, default=2.0, help="seconds a robot move (default 2)")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    print(f"perfect at {args.time:g} s a move, with and without {args.think:g} s of pondering first; "
          f"{args.positions} positions a family, 8-16 moves of level-4 self-play")
    print(f"{'family':{NAME_WIDTH}} {'proved without':>15} {'proved with':>12} {'changed':>8} "
          f"{'lost avoided':>13} {'facts':>6} {'wall':>6}")
    for name in args.families.split(","):
        rules = FAMILIES[name]
        t0 = time.perf_counter()
        rng = random.Random(args.seed)
        plain_proved = pondered_proved = changed = avoided = found = samples = 0
        selfplay, paper = Engine(rules), Engine(rules)  # paper's search keeps no table: one engine serves
        while samples < args.positions:
            start = self_play_position(selfplay, rng.randint(8, 16), rng)
            if start is None:
                continue
            board, person = start
            robot = other(person)
            reply = paper.choose(board, person, level="paper", time_limit=1.0, rng=rng).column
            after = board.copy()
            after.drop(reply, person)
            if rules.outcome_after_move(after) is not None:
                continue
            samples += 1
            plain = Engine(rules).choose(after, robot, level="perfect", time_limit=args.time)
            engine = Engine(rules)
            timed_study(Ponderer(engine), board, robot, args.think)
            found += len(engine.memory)
            pondered = engine.choose(after, robot, level="perfect", time_limit=args.time)
            plain_proved += plain.proof is not None
            pondered_proved += pondered.proof is not None
            changed += plain.column != pondered.column
            lost = engine.memory.losing(after)
            avoided += plain.column in lost and pondered.column not in lost
        print(f"{name:{NAME_WIDTH}} {f'{plain_proved}/{samples}':>15} {f'{pondered_proved}/{samples}':>12} "
              f"{changed:>8} {avoided:>13} {found:>6} {time.perf_counter() - t0:>5.0f}s", flush=True)
    print("(proved: the move's proof is a win, draw, loss or 'no loss', not a best guess; lost avoided: the "
          "move played without pondering is one the pondering proved to lose, and the move played after it is "
          "not; facts: losing moves the pondering proved)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
