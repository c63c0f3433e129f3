"""Build or extend the classic game's opening book (``c4drake/search/data/opening_book.json``).

Why here and not in the package: building needs the play engine (its
fixed-depth move in lost positions) while the engine reads the book, so the
builder stands outside the package and the package has no cycle. What the
book holds and why is said in :mod:`c4drake.search.book`.

Run: ``python3 tools/build_opening_book.py --plies 6 --jobs 2 [--minutes M]``
(entries already in the file are kept, so a stopped build resumes).
"""
from __future__ import annotations

import argparse
import itertools
import multiprocessing
import sys
import time
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from c4drake.game.board import Board  # noqa: E402
from c4drake.game.rules import standard  # noqa: E402
from c4drake.search.book import BOOK_PATH, LOST_DEPTH, H, OpeningBook, W, canonical, position  # noqa: E402
from c4drake.search.classic_solver import ORDER, ClassicSolver  # noqa: E402
from c4drake.search.engine import Engine  # noqa: E402
from c4drake.search.results import Solved  # noqa: E402


def _legal(moves: str) -> list[int]:
    return [c for c in range(W) if moves.count(str(c)) < H]


def targets(book: OpeningBook, plies: int) -> list[str]:
    """Positions up to ``plies`` chips that the book lacks, one sequence per canonical position.

    Plies 2 and 3: every position. From ply 4 on: a book position two plies
    up with a move, that move and every reply (the book follows its own moves)."""
    layers: dict[int, list[str]] = {}
    for n in range(2, plies + 1):
        if n <= 3:
            seqs = ["".join(cols) for cols in itertools.product("0123456", repeat=n)]
        else:
            seqs = []
            for s in layers[n - 2]:
                entry = book.lookup_bits(*position(s))
                if entry is None or entry.column is None:
                    continue
                t = s + str(entry.column)
                if not ClassicSolver.won_by_last(*position(t)):
                    seqs += [t + str(c) for c in _legal(t)]
        seen: set[tuple[int, int]] = set()
        layer = []
        for s in seqs:
            key = canonical(s)
            if key not in seen and not ClassicSolver.won_by_last(*position(s)):
                seen.add(key)
                layer.append(s)
        layers[n] = layer
    return [s for n in sorted(layers) for s in layers[n] if book.lookup_bits(*position(s)) is None]


def derive(book: OpeningBook, seqs: list[str]) -> dict[str, Solved]:
    """Entries for positions whose every child is in the book: a minimax step, no search.

    Solving the 121 positions after three chips is far cheaper than solving the 25
    after two, and gives the latter for free."""
    out: dict[str, Solved] = {}
    for seq in seqs:
        values = []
        for c in (c for c in ORDER if c in _legal(seq)):
            entry = book.lookup_bits(*position(seq + str(c)))
            if entry is None:
                break
            values.append(Solved(-entry.value, c))
        else:
            best = max(values, key=lambda e: e.value)  # the first best, in centre-first order
            out[seq] = _lost_unnamed(best)
    return out


def _lost_unnamed(solved: Solved) -> Solved:
    """A lost position's column is left for :func:`fill_lost` to name."""
    return Solved(solved.value, None) if solved.value < 0 else solved


@dataclass(frozen=True)
class Solution:
    """One position solved by a worker, and how long it took."""

    moves: str
    solved: Solved
    seconds: float


def _solve_group(seqs: list[str]) -> list[Solution]:
    solver = _worker_solver()
    out = []
    for seq in seqs:
        t = time.perf_counter()
        solved = solver.best(seq)
        out.append(Solution(seq, _lost_unnamed(solved), time.perf_counter() - t))
    return out


def fill_lost(book: OpeningBook) -> OpeningBook:
    """Give each lost position the move of a depth-``LOST_DEPTH`` search (see c4drake.search.book)."""
    missing = [m for m, entry in book.entries.items() if entry.column is None]
    if not missing:
        return book
    engine = Engine(standard())
    entries = dict(book.entries)
    for moves in missing:
        board = Board.from_moves(moves)
        entries[moves] = Solved(entries[moves].value, engine.deepening_move(board, board.to_move(), LOST_DEPTH))
    return OpeningBook(entries)


@lru_cache(maxsize=1)
def _worker_solver() -> ClassicSolver:
    """One solver (and its 600 MB table) per worker process, kept warm between groups."""
    return ClassicSolver()


def build(path: Path, plies: int, jobs: int, deadline: float | None) -> OpeningBook:
    """Extend the book at ``path`` to ``plies``, saving after every group solved."""
    book = OpeningBook.load(path)
    while True:
        book = fill_lost(book)
        book.save(path)
        todo = targets(book, plies)
        derived = derive(book, [s for s in todo if len(s) == 2])
        if derived:
            book = OpeningBook({**book.entries, **derived})
            book.save(path)
            print(f"{len(derived)} positions after two chips derived from their children", flush=True)
            continue
        todo = [s for s in todo if len(s) > 2]
        if not todo:
            return book
        groups: dict[str, list[str]] = {}
        for seq in todo:  # positions sharing their first two moves share most of their trees
            groups.setdefault(min(seq[:2], "".join(str(W - 1 - int(c)) for c in seq[:2])), []).append(seq)
        print(f"{len(todo)} positions to solve in {len(groups)} groups", flush=True)
        with multiprocessing.Pool(jobs) as pool:
            for results in pool.imap_unordered(_solve_group, list(groups.values())):
                for done in results:
                    book.entries[done.moves] = done.solved
                    print(f"{done.moves:8s} value {done.solved.value:+d} column {done.solved.column}"
                          f" {done.seconds:7.1f} s", flush=True)
                book = fill_lost(OpeningBook(book.entries))
                book.save(path)
                if deadline is not None and time.time() > deadline:
                    pool.terminate()
                    print("deadline reached; the book is saved and a rerun resumes it", flush=True)
                    return book


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--plies", type=int, default=6, help="deepest position stored, in chips played (default 6)")
    ap.add_argument("--jobs", type=int, default=2, help="worker processes (each holds a 600 MB table)")
    ap.add_argument("--out", type=Path, default=BOOK_PATH, help="book file, extended in place")
    ap.add_argument("--minutes", type=float, default=None, help="stop after this long (resume later)")
    args = ap.parse_args(argv)
    if args.plies < 2:
        ap.error("--plies must be at least 2")
    deadline = time.time() + 60 * args.minutes if args.minutes else None
    book = build(args.out, args.plies, args.jobs, deadline)
    print(f"{len(book)} positions in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
