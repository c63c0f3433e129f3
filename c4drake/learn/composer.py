"""Legal boards for requested cells: what every question board is built from.

A request names chips for some cells (0: that cell stays empty) and cells to
keep clear; the composer puts supports under the chips and filler chips
elsewhere, so that the chip counts fit alternating play from an empty board
and the position is legal. Fillers go low and far from the pattern and avoid
same-colour blocks and lines, so that ways to win the learner does not know
of rarely hide on its boards; boards that a known condition already calls a
win are refused. Questions are re-planned after every answer from mostly the
same requests, so what the composer works out is remembered.
"""
from __future__ import annotations

import random
from dataclasses import dataclass, field
from typing import Callable, Iterable, Iterator

import numpy as np

from c4drake.game.board import EMPTY, RED, YELLOW, Board, other
from c4drake.game.gametree import is_legal_stacks
from c4drake.game.rules import RuleSet, bit
from c4drake.learn.hypotheses import Cell

Assign = dict[Cell, int]  # a request: the colour wanted in each cell (EMPTY: keep it empty)


@dataclass(frozen=True)
class Frame:
    """What a request fixes before any filler is placed: its yellow and red chips,
    the supports needed under them, and how many cells fillers can reach."""

    yellow: int
    red: int
    supports: int
    room: int


@dataclass
class _Layout:
    """A remembered filler layout: its board and (once needed) its clutter."""

    board: Board
    clutter: int | None = None


@dataclass
class _RandomLayouts:
    """A request's random layouts so far, and the generator that makes the next ones."""

    rng: random.Random
    made: list[Board | None] = field(default_factory=list)


def column_tops(assign: Assign, rows: int, cols: int) -> list[int] | None:
    """Row of the highest chip asked for in each column (-1: none), or None when a
    cell is off the board: what both the count check and the layout start from."""
    if any(not (0 <= r < rows and 0 <= c < cols) for r, c in assign):
        return None
    tops = [-1] * cols
    for (r, c), v in assign.items():
        if v and r > tops[c]:
            tops[c] = r
    return tops


def request_frame(assign: Assign, keep_clear: list[Cell], rows: int, cols: int) -> Frame | None:
    """The request's ``Frame``, or None when no layout can hold it."""
    tops = column_tops(assign, rows, cols)
    if tops is None:
        return None
    supports = 0
    for c in range(cols):
        for r in range(tops[c]):
            v = assign.get((r, c))
            if v is None:
                supports += 1
            elif v == EMPTY:
                return None
    clear = set(keep_clear) | {p for p, v in assign.items() if v == EMPTY}
    room = 0
    for c in range(cols):
        r = tops[c] + 1
        while r < rows and (r, c) not in clear:
            r += 1
        room += r - tops[c] - 1
    ny = sum(1 for v in assign.values() if v == YELLOW)
    nr = sum(1 for v in assign.values() if v == RED)
    return Frame(ny, nr, supports, room)


def clutter(board: Board, assign: Assign) -> int:
    """How many same-colour 2x2 blocks and lines of three the filler chips take
    part in: a person's unlearned ways to win hide in such shapes."""
    g = board.grid
    rows, cols = board.rows, board.columns
    tops = column_tops(assign, rows, cols)  # a built layout has every requested cell on the board
    assert tops is not None
    count = 0
    for r, c in board.chips():
        if (r, c) in assign or r < tops[c]:
            continue  # the pattern's own chips and their supports are what they must be
        v = g[r, c]
        for r0 in (r - 1, r):
            for c0 in (c - 1, c):
                if 0 <= r0 < rows - 1 and 0 <= c0 < cols - 1 and (g[r0:r0 + 2, c0:c0 + 2] == v).all():
                    count += 1
        for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
            for k in (-2, -1, 0):
                cells = [(r + (k + i) * dr, c + (k + i) * dc) for i in range(3)]
                if all(0 <= rr < rows and 0 <= cc < cols and g[rr, cc] == v for rr, cc in cells):
                    count += 1
    return count


class Composer:
    """Legal boards of ``rows`` x ``columns`` for requested cells; none is a win by ``known``."""

    def __init__(self, rows: int, columns: int, known: RuleSet | None) -> None:
        self.rows, self.columns = rows, columns
        self.known = known
        # each cell's bitboard bit (rules.bit), to test known conditions without rules.bitboards
        self._cell_bits: np.ndarray | None = None
        if (rows + 1) * columns <= 63:
            self._cell_bits = np.array([[1 << bit(r, c, rows) for c in range(columns)]
                                        for r in range(rows)], dtype=np.int64)
        self._layouts: dict[tuple, _Layout | None] = {}
        self._composed: dict[tuple, Board | None] = {}
        self._frames: dict[tuple, Frame | None] = {}
        self._random: dict[tuple, _RandomLayouts] = {}
        self._known_wins: dict[tuple[bytes, int], bool] = {}
        self._legal: dict[tuple, bool] = {}

    def forget(self) -> None:
        """Drop everything remembered; what it composes next is the same, only slower."""
        for memo in (self._layouts, self._composed, self._frames, self._random, self._known_wins, self._legal):
            memo.clear()

    def compose(self, assign: Assign, keep_clear: Iterable[Cell] = (), variant: int = 0,
                soft_clear: Iterable[Cell] = (), player: int = YELLOW,
                accept: Callable[[Board], bool] | None = None, tries: int = 0) -> Board | None:
        """A legal board with ``assign``'s chips (0 = keep empty), supports under them,
        and filler chips away from them so that the chip counts fit alternating play.

        Supports take the colour of the player not asked about (then alternate,
        then the other), fillers go low and far from the pattern, and the least
        cluttered legal result wins; ``keep_clear`` cells stay empty, ``soft_clear``
        ones only if possible; ``accept`` adds a test (e.g. "clean"), ``tries``
        random layouts after the fixed ones; ``variant`` mirrors filler choices.
        Boards that a known condition already calls a win for ``player`` are refused.
        Without ``accept`` the answer depends on the arguments only, so it is
        remembered: questions are re-planned after every answer from mostly the same pieces.
        """
        keep_clear, soft_clear = list(keep_clear), list(soft_clear)
        assign_key = tuple(sorted(assign.items()))
        memo = None
        if accept is None:
            memo = (assign_key, frozenset(keep_clear), frozenset(soft_clear), variant, player, tries)
            if memo in self._composed:
                board = self._composed[memo]
                return None if board is None else board.copy()
        board = self._compose_uncached(assign, assign_key, keep_clear, soft_clear, variant, player, accept, tries)
        if memo is not None:
            self._composed[memo] = board
        return None if board is None else board.copy()

    def known_win(self, board: Board, player: int) -> bool:
        """Whether a known condition already calls ``board`` a win (remembered per board)."""
        if self.known is None:
            return False
        key = (board.grid.tobytes(), player)
        if key not in self._known_wins:
            if self._cell_bits is None:
                self._known_wins[key] = self.known.is_win(board, player)
            else:
                mine = int(self._cell_bits[board.grid == player].sum())
                theirs = int(self._cell_bits[board.grid == other(player)].sum())
                self._known_wins[key] = self.known.wins_bits(mine, theirs, player)
        return self._known_wins[key]

    def with_supports(self, chips: Assign) -> Board:
        """The chips with supports only (gravity, no turn-order repair): for quick checks."""
        board = Board(self.rows, self.columns)
        for c in range(self.columns):
            top = max((r for (r, cc) in chips if cc == c), default=-1)
            for r in range(top + 1):
                board.drop(c, chips.get((r, c), RED))
        return board

    def sure_grid(self, assign: Assign, keep_clear: Iterable[Cell]) -> np.ndarray:
        """What every layout of ``assign`` has: its chips, and empty cells from the first
        cell kept clear above a column's chips up (fillers never pass it); 3 = not known."""
        rows, cols = self.rows, self.columns
        grid = np.full((rows, cols), 3, dtype=np.int8)
        tops = [-1] * cols
        for (r, c), v in assign.items():
            if v and 0 <= r < rows and 0 <= c < cols:
                grid[r, c] = v
                tops[c] = max(tops[c], r)
        clear = set(keep_clear) | {p for p, v in assign.items() if v == EMPTY}
        for c in range(cols):
            for r in range(tops[c] + 1, rows):
                if (r, c) in clear:
                    grid[r:, c] = EMPTY
                    break
        return grid

    # -- the search ---------------------------------------------------------------------
    def _compose_uncached(self, assign: Assign, assign_key: tuple, keep_clear: list[Cell],
                          soft_clear: list[Cell], variant: int, player: int,
                          accept: Callable[[Board], bool] | None, tries: int) -> Board | None:
        """``compose``'s search; the boards it returns are shared, callers copy them."""
        def good(board: Board | None) -> bool:
            return board is not None and not self.known_win(board, player) and (accept is None or accept(board))

        for clear in ([keep_clear + soft_clear, keep_clear] if soft_clear else [keep_clear]):
            clear_key = tuple(sorted(set(clear)))
            # supports take the colour of the player not asked about, so they add to no pattern of theirs
            them = RED if player == YELLOW else YELLOW
            best, best_clutter = None, None
            for support, most in ((them, 3), (0, 1), (other(them), 1)):
                for pairs in range(most + 1):
                    for lead in (False, True):  # yellow moves first, so one extra yellow can help
                        layout = self._compose_once(assign, assign_key, clear, clear_key, variant, support, pairs, lead)
                        if layout is not None and good(layout.board):
                            if layout.clutter is None:
                                layout.clutter = clutter(layout.board, assign)
                            if layout.clutter == 0:
                                return layout.board
                            if best_clutter is None or layout.clutter < best_clutter:
                                best, best_clutter = layout.board, layout.clutter
            if best is not None:
                return best
        for board in self._random_layouts(assign, assign_key, keep_clear, variant, tries):
            if good(board):
                return board
        return None

    def _random_layouts(self, assign: Assign, assign_key: tuple, keep_clear: list[Cell],
                        variant: int, tries: int) -> Iterator[Board | None]:
        """Layouts with random supports and fillers, seeded by the request (so sessions
        replay exactly); the sequence is remembered and extended as more are wanted."""
        key = (assign_key, frozenset(keep_clear), variant)
        if key not in self._random:
            self._random[key] = _RandomLayouts(random.Random(hash((assign_key, variant)) & 0xFFFFFFFF))
        rng, made = self._random[key].rng, self._random[key].made
        for i in range(tries):
            if i == len(made):
                pairs = rng.randint(0, 2)
                made.append(self._layout(assign, keep_clear, variant, -1, pairs, rng, lead=rng.random() < 0.5))
            yield made[i]

    def _compose_once(self, assign: Assign, assign_key: tuple, keep_clear: list[Cell],
                      clear_key: tuple, variant: int, support: int, pairs: int, lead: bool) -> _Layout | None:
        """One fixed layout (see ``compose``), remembered with what was learned about it."""
        key = (assign_key, clear_key, variant, support, pairs, lead)
        if key in self._layouts:
            return self._layouts[key]
        board = None
        if not self._cannot_lay_out(assign, assign_key, keep_clear, clear_key, support, pairs, lead):
            board = self._layout(assign, keep_clear, variant, support, pairs, None, lead)
        layout = None if board is None else _Layout(board)
        self._layouts[key] = layout
        return layout

    def _cannot_lay_out(self, assign: Assign, assign_key: tuple, keep_clear: list[Cell],
                        clear_key: tuple, support: int, pairs: int, lead: bool) -> bool:
        """True when ``_layout`` (without random choices) is sure to give None: a chip off the
        board or over a cell that must stay empty, an extra leading yellow that breaks the
        chip counts, or more fillers than cells they could reach (a column is closed to
        fillers from its first cell that must stay clear). Most layouts tried fail, and
        this tells without placing a chip."""
        key = (assign_key, clear_key)
        if key not in self._frames:
            self._frames[key] = request_frame(assign, keep_clear, self.rows, self.columns)
        frame = self._frames[key]
        if frame is None:
            return True
        ny, nr = frame.yellow, frame.red
        if support == YELLOW:
            ny += frame.supports
        elif support == RED:
            nr += frame.supports
        else:
            ny, nr = ny + (frame.supports + 1) // 2, nr + frame.supports // 2
        yellow_fill = pairs + max(0, nr - ny)
        red_fill = pairs + max(0, ny - nr - 1)
        if lead:
            if ny + yellow_fill != nr + red_fill:
                return True
            yellow_fill += 1
        return yellow_fill + red_fill > frame.room

    def _layout(self, assign: Assign, keep_clear: Iterable[Cell], variant: int,
                support: int, pairs: int, rng: random.Random | None, lead: bool) -> Board | None:
        """Supports under the chips, then fillers one by one where they form the fewest
        blocks and lines of their colour; None when no legal position comes out.
        Plain lists, not numpy: these boards are tiny and there are thousands of them."""
        rows, cols = self.rows, self.columns
        tops = column_tops(assign, rows, cols)
        if tops is None:
            return None
        k = 0
        stacks: list[list[int]] = []
        for c in range(cols):
            stack = []
            for r in range(tops[c]):
                v = assign.get((r, c))
                if v is None:
                    if support < 0 and rng is not None:
                        v = rng.choice((YELLOW, RED))
                    else:
                        v = support or (YELLOW if k % 2 == 0 else RED)
                    k += 1
                elif v == EMPTY:
                    return None
                stack.append(v)
            if tops[c] >= 0:
                stack.append(assign[(tops[c], c)])
            stacks.append(stack)
        ny = sum(st.count(YELLOW) for st in stacks)
        nr = sum(st.count(RED) for st in stacks)
        fillers = [YELLOW, RED] * pairs + [YELLOW] * max(0, nr - ny) + [RED] * max(0, ny - nr - 1)
        if lead:
            if ny + fillers.count(YELLOW) == nr + fillers.count(RED):
                fillers.append(YELLOW)
            else:
                return None
        clear = set(keep_clear) | {p for p, v in assign.items() if v == EMPTY}
        busy = {c for _, c in assign} | {c for _, c in clear}
        near_busy = [3] * cols  # columns from the pattern, capped at 3
        for b in busy:
            for c in range(max(0, b - 2), min(cols, b + 3)):
                near_busy[c] = min(near_busy[c], abs(c - b))
        far = [-d for d in near_busy]
        for colour in fillers:
            best, best_key = None, None
            for c in range(cols):
                stack = stacks[c]
                h = len(stack)
                if h >= rows or (h, c) in clear:
                    continue
                run = 0
                while run < h and stack[h - 1 - run] == colour:
                    run += 1
                if run >= 3:
                    continue  # never stack four of a colour
                same = run >= 2
                # fillers keep away from chips of their colour, so they form no pattern of their own
                near = 0
                for cc in (c - 1, c, c + 1):
                    if 0 <= cc < cols:
                        beside = stacks[cc]
                        for rr in (h - 1, h, h + 1):
                            if 0 <= rr < len(beside) and beside[rr] == colour:
                                near += 1
                if rng is not None:
                    key = (same, near, h + 3 * rng.random(), far[c], c)
                else:
                    key = (same, near, h, far[c], c if variant % 2 == 0 else -c)
                if best_key is None or key < best_key:
                    best, best_key = c, key
            if best is None:
                return None
            stacks[best].append(colour)
        key = tuple(tuple(st) for st in stacks)
        if key not in self._legal:
            self._legal[key] = is_legal_stacks(key, 150)
        if not self._legal[key]:
            return None
        board = Board(rows, cols)
        for c, stack in enumerate(stacks):
            board.grid[:len(stack), c] = stack
            board.heights[c] = len(stack)
        return board
