"""Win-test throughput for the standard rules: full and incremental tests.

Run: python bench/rules.py [--boards N]
"""
from __future__ import annotations

import argparse
import random
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout's package, not an installed one

from c4drake.game.board import RED, YELLOW, Board, other  # noqa: E402
from c4drake.game.rules import bit, bitboards, standard  # noqa: E402


def random_positions(n: int, rng: random.Random) -> list[Board]:
    out = []
    rules = standard()
    while len(out) < n:
        b, player = rules.new_board(), YELLOW
        for _ in range(rng.randint(1, 40)):
            b.drop(rng.choice(b.legal_moves()), player)
            if rules.outcome_after_move(b) is not None:
                break
            player = other(player)
        out.append(b)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--boards", type=int, default=20000)
    args = ap.parse_args()
    rules = standard()
    boards = random_positions(args.boards, random.Random(0))
    bits = [bitboards(b) for b in boards]
    last = [bit(*b.history[-1], b.rows) for b in boards]

    t = time.perf_counter()
    for y, r in bits:
        rules.wins_bits(y, r, YELLOW)
        rules.wins_bits(r, y, RED)
    full = time.perf_counter() - t

    t = time.perf_counter()
    for (y, r), cb in zip(bits, last):
        rules.wins_at(y, r, YELLOW, cb)
        rules.wins_at(r, y, RED, cb)
    inc = time.perf_counter() - t

    t = time.perf_counter()
    for b in boards:
        rules.is_win(b, YELLOW)
        rules.is_win(b, RED)
    with_conversion = time.perf_counter() - t

    n = len(boards)
    print(f"standard rules, {n} random positions, both players tested per board")
    print(f"  full test on bitboards        : {n / full:12,.0f} boards/s")
    print(f"  incremental (last move only)  : {n / inc:12,.0f} boards/s")
    print(f"  full test from Board objects  : {n / with_conversion:12,.0f} boards/s")


if __name__ == "__main__":
    main()
