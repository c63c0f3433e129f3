"""Question boards for requested cells, each made by the tree's operations.

A request names chips for demonstrated cells (0: that cell stays empty), how
far to move them, and cells to keep clear; :mod:`~c4drake.learn.hypothetical`
turns the demonstration's branch into the request's by the paper's operations,
and the composer makes the choices those leave open: the colour of support
chips (by default the player not asked about, so they add to no pattern of
theirs) and where filler chips go (low, far from the pattern, away from chips
of their colour, so that ways to win the learner does not know of rarely hide
on its boards). It tries a few such choices and keeps the least cluttered
board; boards that a known condition already calls a win are refused.
Questions are re-planned after every answer from mostly the same requests, so
what the composer works out is remembered.
"""
from __future__ import annotations

import random
from dataclasses import dataclass, field
from typing import Callable, Iterable, Iterator

import numpy as np

from c4drake.game.board import EMPTY, RED, YELLOW, Board, other
from c4drake.game.gametree import Branch
from c4drake.game.rules import RuleSet, bit
from c4drake.learn.hypotheses import Cell
from c4drake.learn.hypothetical import Assign, Hypothetical, Offset, Working, build, column_tops, on_top_columns

Support = Callable[[], int]


def moved(base: Assign, at: Offset) -> Assign:
    """The request's cells where the move puts them."""
    dr, dc = at
    return {(r + dr, c + dc): v for (r, c), v in base.items()}


@dataclass
class _Layout:
    """A remembered layout: its hypothetical and (once needed) its clutter."""

    hypothetical: Hypothetical
    clutter: int | None = None


@dataclass
class _RandomLayouts:
    """A request's random layouts so far, and the generator that makes the next ones."""

    rng: random.Random
    made: list[Hypothetical | None] = field(default_factory=list)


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
    """Question boards made from the demonstration ``demo`` (its branch ``demo_branch``);
    none is already decided by ``known`` the way the questions ask (``asks``: a win, or a loss)."""

    def __init__(self, demo: Board, demo_branch: Branch, known: RuleSet | None, asks: str = "win") -> None:
        self.demo, self.demo_branch = demo, demo_branch
        self.asks = asks
        self.rows, self.columns = demo.rows, demo.columns
        self.known = known
        # each cell's bitboard bit (rules.bit), to test known conditions without rules.bitboards
        self._cell_bits: np.ndarray | None = None
        if (self.rows + 1) * self.columns <= 63:
            self._cell_bits = np.array([[1 << bit(r, c, self.rows) for c in range(self.columns)]
                                        for r in range(self.rows)], dtype=np.int64)
        self._layouts: dict[tuple, _Layout | None] = {}
        self._composed: dict[tuple, Hypothetical | None] = {}
        self._random: dict[tuple, _RandomLayouts] = {}
        self._known_wins: dict[tuple[bytes, int], bool] = {}

    def forget(self) -> None:
        """Drop everything remembered; what it composes next is the same, only slower."""
        for memo in (self._layouts, self._composed, self._random, self._known_wins):
            memo.clear()

    def compose(self, base: Assign, at: Offset = (0, 0), keep_clear: Iterable[Cell] = (), variant: int = 0,
                soft_clear: Iterable[Cell] = (), player: int = YELLOW,
                accept: Callable[[Board], bool] | None = None, tries: int = 0) -> Hypothetical | None:
        """The hypothetical with ``base``'s chips (demonstrated cells; 0 = keep empty) moved
        by ``at``, supports under them and filler chips for every unknown step.

        The least cluttered of a few layouts wins (support colours, extra filler pairs);
        ``keep_clear`` cells (where the move puts things) stay empty, ``soft_clear`` ones
        only if possible; ``accept`` adds a test (e.g. "clean"), ``tries`` random layouts
        after the fixed ones; ``variant`` mirrors filler choices. Boards that a known
        condition already calls a win for ``player`` are refused. Without ``accept`` the
        answer depends on the arguments only, so it is remembered.
        """
        keep_clear, soft_clear = list(keep_clear), list(soft_clear)
        base_key = (tuple(sorted(base.items())), at)
        memo = None
        if accept is None:
            memo = (base_key, frozenset(keep_clear), frozenset(soft_clear), variant, player, tries)
            if memo in self._composed:
                return _copy(self._composed[memo])
        made = self._compose_uncached(base, at, base_key, keep_clear, soft_clear, variant, player, accept, tries)
        if memo is not None:
            self._composed[memo] = made
        return _copy(made)

    def known_win(self, board: Board, player: int) -> bool:
        """Whether a known condition already calls ``board`` a win for ``player`` (a loss, when the
        questions ask about losses): such a board would teach nothing. Remembered per board."""
        if self.known is None:
            return False
        key = (board.grid.tobytes(), player)
        if key not in self._known_wins:
            loss = self.asks == "loss"
            if self._cell_bits is None:
                self._known_wins[key] = (self.known.is_loss if loss else self.known.is_win)(board, player)
            else:
                mine = int(self._cell_bits[board.grid == player].sum())
                theirs = int(self._cell_bits[board.grid == other(player)].sum())
                self._known_wins[key] = (self.known.loses_bits if loss else self.known.wins_bits)(mine, theirs, player)
        return self._known_wins[key]

    def with_supports(self, chips: Assign) -> Board:
        """The chips with supports only (gravity, no turn-order repair): for quick checks of
        what the hypotheses say about the pattern itself, never shown to the person."""
        board = Board(self.rows, self.columns)
        for c in range(self.columns):
            top = max((r for (r, cc) in chips if cc == c), default=-1)
            for r in range(top + 1):
                board.drop(c, chips.get((r, c), RED))
        return board

    def sure_grid(self, assign: Assign, keep_clear: Iterable[Cell]) -> np.ndarray:
        """What every layout of ``assign`` (cells where they end up) has: its chips, and empty
        cells from the first cell kept clear above a column's chips up (fillers never pass
        it); 3 = not known."""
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
    def _compose_uncached(self, base: Assign, at: Offset, base_key: tuple, keep_clear: list[Cell],
                          soft_clear: list[Cell], variant: int, player: int,
                          accept: Callable[[Board], bool] | None, tries: int) -> Hypothetical | None:
        """``compose``'s search; what it returns is shared, ``compose`` copies it."""
        def good(made: Hypothetical | None) -> bool:
            return made is not None and not self.known_win(made.board, player) \
                and (accept is None or accept(made.board))

        assign = moved(base, at)
        best, best_clutter = None, None
        for clear in ([keep_clear + soft_clear, keep_clear] if soft_clear else [keep_clear]):
            clear_key = tuple(sorted(set(clear)))
            # supports take the colour of the player not asked about, so they add to no pattern of theirs
            them = RED if player == YELLOW else YELLOW
            for support, most in ((them, 2), (0, 1), (other(them), 1)):
                for pairs in range(most + 1):
                    layout = self._compose_once(base, at, base_key, assign, clear, clear_key, variant, support, pairs)
                    if layout is not None and good(layout.hypothetical):
                        if layout.clutter is None:
                            layout.clutter = clutter(layout.hypothetical.board, assign)
                        if layout.clutter == 0:
                            return layout.hypothetical
                        if best_clutter is None or layout.clutter < best_clutter:
                            best, best_clutter = layout.hypothetical, layout.clutter
            # the soft-clear cells are given up only for a board with less clutter
        if best is not None:
            return best
        for made in self._random_layouts(base, at, base_key, assign, keep_clear, variant, tries):
            if good(made):
                return made
        return None

    def _random_layouts(self, base: Assign, at: Offset, base_key: tuple, assign: Assign, keep_clear: list[Cell],
                        variant: int, tries: int) -> Iterator[Hypothetical | None]:
        """Layouts with random supports and fillers, seeded by the request (so sessions
        replay exactly); the sequence is remembered and extended as more are wanted."""
        key = (base_key, frozenset(keep_clear), variant)
        if key not in self._random:
            self._random[key] = _RandomLayouts(random.Random(hash((base_key, variant)) & 0xFFFFFFFF))
        rng, made = self._random[key].rng, self._random[key].made
        for i in range(tries):
            if i == len(made):
                pairs = rng.randint(0, 2)
                made.append(self._layout(base, at, assign, keep_clear, variant, lambda: rng.choice((YELLOW, RED)),
                                         pairs, rng))
            yield made[i]

    def _compose_once(self, base: Assign, at: Offset, base_key: tuple, assign: Assign, keep_clear: list[Cell],
                      clear_key: tuple, variant: int, support: int, pairs: int) -> _Layout | None:
        """One fixed layout (see ``compose``), remembered with what was learned about it;
        ``support``: the supports' colour, or 0 for alternating colours."""
        key = (base_key, clear_key, variant, support, pairs)
        if key not in self._layouts:
            count = [0]

            def colour() -> int:
                count[0] += 1
                return support or (YELLOW if count[0] % 2 == 1 else RED)

            made = self._layout(base, at, assign, keep_clear, variant, colour, pairs, None)
            self._layouts[key] = None if made is None else _Layout(made)
        return self._layouts[key]

    def _layout(self, base: Assign, at: Offset, assign: Assign, keep_clear: Iterable[Cell], variant: int,
                support: Support, pairs: int, rng: random.Random | None) -> Hypothetical | None:
        """The hypothetical with these choices (fillers never go into a cell kept clear), or
        None when the operations cannot make it."""
        rows, cols = self.rows, self.columns
        if column_tops(assign, rows, cols) is None:
            return None
        clear = set(keep_clear) | {p for p, v in assign.items() if v == EMPTY}
        busy = {c for _, c in assign} | {c for _, c in clear}
        near_busy = [3] * cols  # columns from the pattern, capped at 3
        for b in busy:
            for c in range(max(0, b - 2), min(cols, b + 3)):
                near_busy[c] = min(near_busy[c], abs(c - b))

        def filler(work: Working, index: int, colour: int, may_break: bool) -> tuple[int, bool] | None:
            """A filler goes where it forms the fewest blocks and lines of its colour, low
            and far from the pattern; it keeps away from chips of its colour, and where it
            would touch one anyway a chip of the other colour may go there first."""
            stacks = work.stacks()
            best, best_key = None, None
            for c in on_top_columns(work, index, rows):
                stack = stacks[c]
                h = len(stack)
                if (h, c) in clear:
                    continue
                run = 0
                while run < h and stack[h - 1 - run] == colour:
                    run += 1
                if run >= 3:
                    continue  # never stack four of a colour
                near = sum(1 for cc in (c - 1, c, c + 1) if 0 <= cc < cols
                           for rr in (h - 1, h, h + 1) if 0 <= rr < len(stacks[cc]) and stacks[cc][rr] == colour)
                if rng is not None:
                    key = (run >= 2, near, h + 3 * rng.random(), -near_busy[c], c)
                else:
                    key = (run >= 2, near, h, -near_busy[c], c if variant % 2 == 0 else -c)
                if best_key is None or key < best_key:
                    best, best_key = c, key
            if best is None:
                return None
            h = len(stacks[best])
            touching = best_key[0] or best_key[1] > 0
            return best, bool(may_break and touching and h + 1 < rows and (h + 1, best) not in clear)

        made = build(self.demo, self.demo_branch, base, at, support, filler, pairs)
        if made is None:
            return None
        g = made.board.grid  # the operations put every requested chip (and empty cell) where it was asked
        assert all(int(g[r, c]) == v for (r, c), v in assign.items()), (assign, made.operations)
        return made


def _copy(made: Hypothetical | None) -> Hypothetical | None:
    return None if made is None else Hypothetical(made.branch, made.operations, made.board.copy())
