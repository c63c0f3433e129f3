"""The Connect Four board as a matrix, with gravity and the spec's board text.

Row 0 is the bottom row and column 0 the left column as the *person* facing
the board sees it (``docs/rules-format.md``). Everything else in the
project -- rules, learner, engine, vision, Drake scene -- speaks in these
coordinates, so this module is the one place where they are defined.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Iterable, Iterator, Sequence

import numpy as np

EMPTY, YELLOW, RED = 0, 1, 2
PLAYERS = (YELLOW, RED)
CHAR = {EMPTY: ".", YELLOW: "Y", RED: "R"}
FROM_CHAR = {v: k for k, v in CHAR.items()}
NAME = {YELLOW: "yellow", RED: "red"}


class BoardError(ValueError):
    """Bad board text or an illegal drop; the message names the cell."""


def other(player: int) -> int:
    """The opponent of ``player`` (1 <-> 2)."""
    return 3 - player


class Board:
    """A ``rows`` x ``columns`` board; ``grid[r, c]`` holds 0, 1 or 2."""

    __slots__ = ("rows", "columns", "grid", "heights", "history")

    def __init__(self, rows: int = 6, columns: int = 7) -> None:
        if rows < 1 or columns < 1:
            raise BoardError(f"a board needs at least one row and one column, got {rows} x {columns}")
        self.rows = rows
        self.columns = columns
        self.grid = np.zeros((rows, columns), dtype=np.int8)
        self.heights = [0] * columns
        self.history: list[tuple[int, int]] = []

    # -- construction -----------------------------------------------------
    @classmethod
    def from_text(cls, lines: Sequence[str] | str, rows: int | None = None,
                  columns: int | None = None) -> "Board":
        """Parse board text (top row first); check size, characters and gravity."""
        if isinstance(lines, str):
            lines = [ln.strip() for ln in lines.strip().splitlines() if ln.strip()]
        lines = list(lines)
        if not lines:
            raise BoardError("board text is empty")
        n_rows = len(lines)
        for i, line in enumerate(lines):
            if not isinstance(line, str):
                raise BoardError(f"board row {n_rows - 1 - i} is not a string: {line!r}")
        if rows is not None and n_rows != rows:
            raise BoardError(f"board text has {n_rows} rows, expected {rows}")
        n_cols = columns if columns is not None else len(lines[0])
        board = cls(n_rows, n_cols)
        for i, line in enumerate(lines):
            r = n_rows - 1 - i
            if len(line) != n_cols:
                raise BoardError(f"board row {r} (text line {i + 1}) has {len(line)} columns, expected {n_cols}")
            for c, ch in enumerate(line):
                if ch not in FROM_CHAR:
                    raise BoardError(f"unknown character {ch!r} at row {r}, column {c} (use '.', 'Y' or 'R')")
                board.grid[r, c] = FROM_CHAR[ch]
        for c in range(n_cols):
            col = board.grid[:, c]
            h = int(np.count_nonzero(col))
            for r in range(h):
                if col[r] == EMPTY:
                    top = max(rr for rr in range(n_rows) if col[rr] != EMPTY)
                    raise BoardError(f"floating chip at row {top}, column {c}: row {r} below it is empty")
            board.heights[c] = h
        return board

    @classmethod
    def load(cls, path: str | Path) -> "Board":
        """Board text from a file: plain lines (top row first), or a JSON list of row strings."""
        try:
            text = Path(path).read_text()
        except OSError as e:
            raise BoardError(f"{path}: cannot read ({e.strerror})") from None
        except UnicodeDecodeError:
            raise BoardError(f"{path}: not a text file") from None
        stripped = text.strip()
        try:
            if not stripped.startswith("["):
                return cls.from_text(stripped)
            rows = json.loads(stripped)
            if not isinstance(rows, list):
                raise BoardError("a JSON board must be a list of row strings")
            return cls.from_text(rows)
        except json.JSONDecodeError as e:
            raise BoardError(f"{path}: bad JSON board ({e.msg})") from None
        except BoardError as e:
            raise BoardError(f"{path}: {e}") from None

    @classmethod
    def from_moves(cls, moves: str | Iterable[int], rows: int = 6, columns: int = 7,
                   first: int = YELLOW) -> "Board":
        """Play a move sequence (0-based column digits), players alternating."""
        board = cls(rows, columns)
        player = first
        for i, m in enumerate(moves):
            try:
                col = int(m)
            except (TypeError, ValueError):
                raise BoardError(f"move {i + 1}: {m!r} is not a column number") from None
            board.drop(col, player)
            player = other(player)
        return board

    @classmethod
    def from_grid(cls, grid: np.ndarray) -> "Board":
        """Wrap a (rows, columns) array of 0/1/2 after checking gravity."""
        grid = np.asarray(grid)
        return cls.from_text(["".join(CHAR[int(v)] for v in grid[r]) for r in range(grid.shape[0] - 1, -1, -1)])

    def copy(self) -> "Board":
        b = Board.__new__(Board)
        b.rows, b.columns = self.rows, self.columns
        b.grid = self.grid.copy()
        b.heights = list(self.heights)
        b.history = list(self.history)
        return b

    # -- moves ------------------------------------------------------------
    def can_drop(self, column: int) -> bool:
        return 0 <= column < self.columns and self.heights[column] < self.rows

    def legal_moves(self) -> list[int]:
        return [c for c in range(self.columns) if self.heights[c] < self.rows]

    def drop(self, column: int, player: int) -> int:
        """Drop ``player``'s chip into ``column``; return the row it lands in."""
        if player not in PLAYERS:
            raise BoardError(f"player must be 1 (yellow) or 2 (red), got {player!r}")
        if not 0 <= column < self.columns:
            raise BoardError(f"column {column} is off the board (0..{self.columns - 1})")
        row = self.heights[column]
        if row >= self.rows:
            raise BoardError(f"column {column} is full")
        self.grid[row, column] = player
        self.heights[column] = row + 1
        self.history.append((row, column))
        return row

    def undo(self) -> tuple[int, int]:
        """Take back the last drop made on this board; return its (row, column)."""
        if not self.history:
            raise BoardError("nothing to undo")
        row, column = self.history.pop()
        self.grid[row, column] = EMPTY
        self.heights[column] = row
        return row, column

    # -- queries ----------------------------------------------------------
    def __getitem__(self, rc: tuple[int, int]) -> int:
        return int(self.grid[rc])

    def is_full(self) -> bool:
        return all(h >= self.rows for h in self.heights)

    def is_empty(self) -> bool:
        return not any(self.heights)

    def count(self, player: int) -> int:
        return int(np.count_nonzero(self.grid == player))

    def chips(self, player: int | None = None) -> list[tuple[int, int]]:
        """(row, column) of every chip (of ``player`` if given), bottom-up, left to right."""
        mask = self.grid != EMPTY if player is None else self.grid == player
        return [(int(r), int(c)) for r, c in zip(*np.nonzero(mask))]

    def holds_copy(self, player: int, cells: Sequence[tuple[int, int]]) -> bool:
        """Whether ``player``'s chips make a shifted copy of the shape ``cells`` somewhere (the
        learner asks whether a board shows the demonstrated shape in the other colour)."""
        theirs = set(self.chips(player))
        if not cells or len(theirs) < len(cells):
            return False
        r0, c0 = min(cells)
        return any(all((r - r0 + rr, c - c0 + cc) in theirs for r, c in cells) for rr, cc in theirs)

    def to_move(self) -> int:
        """Whose turn it is if the board came from alternating play from yellow."""
        return YELLOW if self.count(YELLOW) == self.count(RED) else RED

    def fits_alternating_play(self, first: int = YELLOW) -> bool:
        """True when the chip counts could come from alternating play from empty."""
        f, s = self.count(first), self.count(other(first))
        return f == s or f == s + 1

    def __eq__(self, other_board: object) -> bool:
        return (isinstance(other_board, Board) and self.grid.shape == other_board.grid.shape
                and bool(np.array_equal(self.grid, other_board.grid)))

    def __hash__(self) -> int:
        return hash((self.rows, self.columns, self.grid.tobytes()))

    # -- text -------------------------------------------------------------
    def to_text(self) -> list[str]:
        """Board text per the spec: a list of strings, top row first."""
        return ["".join(CHAR[int(v)] for v in self.grid[r]) for r in range(self.rows - 1, -1, -1)]

    def __str__(self) -> str:
        return "\n".join(self.to_text())

    def __repr__(self) -> str:
        return f"Board.from_text({self.to_text()!r})"

    def __iter__(self) -> Iterator[str]:
        return iter(self.to_text())

    def pretty(self, colour: bool = False, highlight: Iterable[tuple[int, int]] = ()) -> str:
        """A framed rendering with column numbers; ANSI colours when ``colour``."""
        hl = set(highlight)
        glyph = {EMPTY: "·", YELLOW: "Y", RED: "R"}
        ansi = {YELLOW: "\x1b[1;93m", RED: "\x1b[1;91m", EMPTY: "\x1b[2m"}
        out = []
        for r in range(self.rows - 1, -1, -1):
            cells = []
            for c in range(self.columns):
                v = int(self.grid[r, c])
                if colour:
                    g = "●" if v else "·"
                    under = "\x1b[4m" if (r, c) in hl else ""
                    cells.append(f"{ansi[v]}{under}{g}\x1b[0m")
                else:
                    g = glyph[v]
                    cells.append(g.lower() if (r, c) in hl and v else g)
            out.append("|" + " ".join(cells) + "|")
        out.append("+" + "-" * (2 * self.columns - 1) + "+")
        out.append(" " + " ".join(str(c % 10) for c in range(self.columns)))
        return "\n".join(out)

    def ansi(self, highlight: Iterable[tuple[int, int]] = ()) -> str:
        """ANSI-colour rendering for a terminal."""
        return self.pretty(colour=True, highlight=highlight)
