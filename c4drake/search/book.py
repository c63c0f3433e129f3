"""An opening book for the classic game, so ``perfect`` starts right.

In the first few moves one proof takes minutes, far over a move's time
limit, and a search cut short can pick a losing move there (two of 500
games against ``paper`` were lost that way: ``533`` and ``6113``). So the
positions the robot meets first are solved ahead of time by
:mod:`c4drake.search.classic_solver` and stored with one move that keeps each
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

This module only reads the book. It is built or extended (entries already in
the file are kept, so a build can be stopped and resumed) by
``python3 tools/build_opening_book.py --plies 6 --jobs 2``; the shipped book
(1758 positions) took about 80 minutes on two cores.
"""
from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path

from c4drake.game.board import YELLOW, Board
from c4drake.game.rules import bitboards
from c4drake.search.classic_solver import ClassicSolver
from c4drake.search.results import Solved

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
    """Solved classic positions, found by ``(cur, mask)`` bitboards and by their mirror images."""

    def __init__(self, entries: dict[str, Solved]) -> None:
        """``entries``: move sequence -> its value for the side to move and a column keeping it
        (when lost, the column a fixed-depth search picks; None until the builder fills it)."""
        self.entries = dict(entries)
        self._table: dict[tuple[int, int], Solved] = {}
        for moves, entry in self.entries.items():
            cur, mask = position(moves)
            self._table[(cur, mask)] = entry
            flipped = None if entry.column is None else W - 1 - entry.column
            self._table.setdefault((mirror(cur), mirror(mask)), Solved(entry.value, flipped))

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
        return cls({m: Solved(int(v), None if c is None else int(c)) for m, (v, c) in d["entries"].items()})

    def save(self, path: str | Path = BOOK_PATH) -> None:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        about = ("classic 7x6 four-in-a-line; moves are 0-based columns from the empty board; [value for the "
                 f"side to move, a column keeping it (when lost: a depth-{LOST_DEPTH} search's column)]")
        lines = [f"  {json.dumps(m)}: {json.dumps([self.entries[m].value, self.entries[m].column])}"
                 for m in sorted(self.entries, key=lambda s: (len(s), s))]
        text = (f'{{"format": {json.dumps(FORMAT)},\n "about": {json.dumps(about)},\n "entries": {{\n'
                + ",\n".join(lines) + "\n}}\n")  # one position a line, so a diff shows what a build added
        tmp = path.with_suffix(".tmp")
        tmp.write_text(text)
        tmp.replace(path)

    def lookup_bits(self, cur: int, mask: int) -> Solved | None:
        return self._table.get((cur, mask))

    def lookup(self, board: Board, player: int) -> Solved | None:
        """The value and column for ``player`` to move on a classic ``board``, or None if not in the book."""
        yellow, red = bitboards(board)
        cur = yellow if player == YELLOW else red
        return self.lookup_bits(cur, yellow | red)


@lru_cache(maxsize=1)
def default_book() -> OpeningBook:
    return OpeningBook.load()
