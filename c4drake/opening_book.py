"""An opening book for the classic game, so ``perfect`` starts right.

In the first few moves one proof takes minutes, far over a move's time
limit, and a search cut short can pick a losing move there (two of 500
games against ``paper`` were lost that way: ``533`` and ``6113``). So the
positions the robot meets first are solved ahead of time by
:mod:`c4drake.classic_solver` and stored with one move that keeps each
position's value:

* every position after two chips (the robot moves third) and after three
  (it moves fourth), whatever was played;
* from four chips on (``--plies``, 6 in the shipped book), every position
  after the book's own move and any reply: the book follows its own moves
  and every answer. A book to four chips still lost 4 games in 300: three
  at six chips (``114244``: only 2 keeps the draw, and a cold proof takes
  the classic solver 3-4 s) and one at five (``32223``).

In a lost position any move loses against best play, so the book stores the
move of a fixed-depth search (depth ``LOST_DEPTH``, the same every time), the
kind of move that gives a fallible opponent chances to go wrong; the book's
lines go on through it, so an opponent who errs there (``6113`` was one)
lands in a solved position again.

Only the classic rules use the book (the engine checks the rule set by
meaning); taught variants keep the search. Keys are ``(cur, mask)`` bitboards
as in the solver, so a book line serves either colour, and every entry also
answers for its mirror image.

Build or extend it (entries already in the file are kept, so a build can be
stopped and resumed): ``python3 -m c4drake.opening_book --plies 6 --jobs 2``.
The shipped book (1758 positions) took about 80 minutes on two cores.
"""
from __future__ import annotations

import argparse
import itertools
import json
import multiprocessing
import sys
import time
from functools import lru_cache
from pathlib import Path

from .board import YELLOW, Board
from .classic_solver import ORDER, ClassicSolver
from .rules import bitboards

BOOK_PATH = Path(__file__).parent / "data" / "opening_book.json"
FORMAT = "c4drake.opening_book/1"
LOST_DEPTH = 12  # the search depth that picks the book's move in a lost position
W, H = 7, 6


def mirror(bits: int) -> int:
    """The same chips with the columns reversed."""
    out = 0
    for c in range(W):
        out |= ((bits >> (c * (H + 1))) & ((1 << (H + 1)) - 1)) << ((W - 1 - c) * (H + 1))
    return out


def position(moves: str) -> tuple[int, int]:
    """``(cur, mask)`` after column digits from the empty board."""
    cur, mask, _ = ClassicSolver.position(moves)
    return cur, mask


def canonical(moves: str) -> tuple[int, int]:
    """One key for a position and its mirror image."""
    cur, mask = position(moves)
    return min((cur, mask), (mirror(cur), mirror(mask)))


class OpeningBook:
    """Solved classic positions: ``(cur, mask) -> (value, column or None)``."""

    def __init__(self, entries: dict[str, tuple[int, int | None]]) -> None:
        """``entries``: move sequence -> (value for the side to move, a column keeping it;
        when lost, the column a fixed-depth search picks; None until the builder fills it)."""
        self.entries = dict(entries)
        self._table: dict[tuple[int, int], tuple[int, int | None]] = {}
        for moves, (value, column) in self.entries.items():
            cur, mask = position(moves)
            self._table[(cur, mask)] = (value, column)
            flipped = None if column is None else W - 1 - column
            self._table.setdefault((mirror(cur), mirror(mask)), (value, flipped))

    def __len__(self) -> int:
        return len(self.entries)

    @classmethod
    def load(cls, path: str | Path = BOOK_PATH) -> "OpeningBook":
        path = Path(path)
        if not path.exists():
            return cls({})
        d = json.loads(path.read_text())
        if d.get("format") != FORMAT:
            raise ValueError(f"{path}: not an opening book (format {d.get('format')!r}, want {FORMAT!r})")
        return cls({m: (int(v), None if c is None else int(c)) for m, (v, c) in d["entries"].items()})

    def save(self, path: str | Path = BOOK_PATH) -> None:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        about = ("classic 7x6 four-in-a-line; moves are 0-based columns from the empty board; [value for the "
                 f"side to move, a column keeping it (when lost: a depth-{LOST_DEPTH} search's column)]")
        lines = [f"  {json.dumps(m)}: {json.dumps(list(self.entries[m]))}"
                 for m in sorted(self.entries, key=lambda s: (len(s), s))]
        text = (f'{{"format": {json.dumps(FORMAT)},\n "about": {json.dumps(about)},\n "entries": {{\n'
                + ",\n".join(lines) + "\n}}\n")  # one position a line, so a diff shows what a build added
        tmp = path.with_suffix(".tmp")
        tmp.write_text(text)
        tmp.replace(path)

    def lookup_bits(self, cur: int, mask: int) -> tuple[int, int | None] | None:
        return self._table.get((cur, mask))

    def lookup(self, board: Board, player: int) -> tuple[int, int | None] | None:
        """(value, column) for ``player`` to move on a classic ``board``, or None if not in the book."""
        yellow, red = bitboards(board)
        cur = yellow if player == YELLOW else red
        return self.lookup_bits(cur, yellow | red)


@lru_cache(maxsize=1)
def default_book() -> OpeningBook:
    return OpeningBook.load()


# -- building ---------------------------------------------------------------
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
                if entry is None or entry[1] is None:
                    continue
                t = s + str(entry[1])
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


def derive(book: OpeningBook, seqs: list[str]) -> dict[str, tuple[int, int | None]]:
    """Entries for positions whose every child is in the book: a minimax step, no search.

    Solving the 121 positions after three chips is far cheaper than solving the 25
    after two, and gives the latter for free."""
    out: dict[str, tuple[int, int | None]] = {}
    for seq in seqs:
        values = []
        for c in (c for c in ORDER if c in _legal(seq)):
            entry = book.lookup_bits(*position(seq + str(c)))
            if entry is None:
                break
            values.append((-entry[0], c))
        else:
            value, column = max(values, key=lambda vc: vc[0])  # the first best, in centre-first order
            out[seq] = (value, None if value < 0 else column)
    return out


def _solve_group(seqs: list[str]) -> list[tuple[str, int, int | None, float]]:
    solver = _worker_solver()
    out = []
    for seq in seqs:
        t = time.perf_counter()
        value, column = solver.best(seq)
        out.append((seq, value, None if value < 0 else column, time.perf_counter() - t))
    return out


def fill_lost(book: OpeningBook) -> OpeningBook:
    """Give each lost position the move of a depth-``LOST_DEPTH`` search (see the module docstring)."""
    from .engine import Engine  # the engine imports this module
    from .rules import standard
    missing = [m for m, (v, c) in book.entries.items() if c is None]
    if not missing:
        return book
    engine = Engine(standard())
    entries = dict(book.entries)
    for moves in missing:
        board = Board.from_moves(moves)
        entries[moves] = (entries[moves][0], engine.deepening_move(board, board.to_move(), LOST_DEPTH))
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
                for seq, value, column, secs in results:
                    book.entries[seq] = (value, column)
                    print(f"{seq:8s} value {value:+d} column {column} {secs:7.1f} s", flush=True)
                book = fill_lost(OpeningBook(book.entries))
                book.save(path)
                if deadline is not None and time.time() > deadline:
                    pool.terminate()
                    print("deadline reached; the book is saved and a rerun resumes it", flush=True)
                    return book


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python3 -m c4drake.opening_book", description=__doc__.split("\n\n")[0])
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
