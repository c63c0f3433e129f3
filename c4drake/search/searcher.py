"""The search phases the levels are made of, on one compiled rule set under one clock.

Each phase -- a move's value, the exact score and its best moves, a
win/draw/loss solve, the check that a move loses, an iterative deepening --
runs the kernel until the clock's current deadline. A level (carried out by
:mod:`c4drake.search.engine`) runs several in turn on one time limit: it
starts the clock once and gives each phase its share with :meth:`Searcher.resume`;
the node count covers them all.
"""
from __future__ import annotations

import time
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from c4drake.game.board import RED, YELLOW, Board, BoardError
from c4drake.game.rules import RuleSet, bit, bitboards
from c4drake.search import kernel
from c4drake.search.results import Deepening, Ending, Solved
from c4drake.search.tables import CompiledRules

SCALE = kernel.SCALE
EXACT_DEPTH = kernel.EXACT_DEPTH
INF = SCALE * 1000
_WARM: list[bool] = []  # the compiled kernel is loaded once per process


class EngineError(ValueError):
    """A request the engine cannot serve (finished game, bad level); one-line message."""


@dataclass
class Position:
    """Search state of a board: bitboards for the side to move, heights, chip count."""

    side: int  # the kernel's index of the side to move: 0 yellow, 1 red
    mine: int
    theirs: int
    chips: int
    heights: Any  # the kernel's array; a look-ahead raises an entry and puts it back
    legal: list[int]  # the columns not full, in the search's order

    @classmethod
    def of(cls, board: Board, player: int, compiled: CompiledRules) -> "Position":
        yellow, red = bitboards(board)
        mine, theirs = (yellow, red) if player == YELLOW else (red, yellow)
        return cls(0 if player == YELLOW else 1, mine, theirs, sum(board.heights), compiled.int_array(board.heights),
                   [c for c in compiled.order if board.heights[c] < board.rows])

    def played(self, column: int, rows: int) -> Position:
        """The position after the side to move drops a chip in ``column`` (the opponent to move)."""
        h = self.heights.copy()
        h[column] += 1
        legal = [c for c in self.legal if c != column or int(h[c]) < rows]
        chip = 1 << bit(int(self.heights[column]), column, rows)
        return Position(1 - self.side, self.theirs, self.mine | chip, self.chips + 1, h, legal)


def _every(words: Any, pure: bool) -> Any:
    """Indices that reach every word of one of the kernel's arrays: one by one in the
    pure back end's lists, one slice of a numpy array."""
    return range(len(words)) if pure else (slice(None),)


def in_turn(s: Searcher, moves: list[int], until: float) -> Iterator[int]:
    """Each of ``moves`` in turn, its phase of the search ``s`` given an equal share of the
    time left until ``until`` (what a quick one leaves over goes to those after it); the
    moves left when ``until`` comes are not given."""
    for i, c in enumerate(moves):
        now = time.perf_counter()
        if now >= until:
            return
        s.resume(now + (until - now) / (len(moves) - i))
        yield c


class Searcher:
    """Negamax with alpha-beta, iterative deepening, a transposition table and exact solving."""

    def __init__(self, rules: RuleSet, compiled: CompiledRules, tt_bits: int) -> None:
        self.rules, self.compiled = rules, compiled
        self.kernel, self.tables = compiled.kernel, compiled.tables
        self.cells = rules.rows * rules.columns
        self.deadline = 0.0  # of the whole search: set by start
        n_tt = 1 << (min(tt_bits, 16) if compiled.pure else tt_bits)
        buf_size = (self.cells + 2) * kernel.STRIDE * rules.columns
        n_history = 2 * int(self.tables.geo[kernel.G_BITS])  # per side, per bit of the layout
        if compiled.pure:
            self.tt = self.kernel.TT([0] * (3 * n_tt), [0] * n_history)
            self.buf = [0] * buf_size
            self.cnt = [0, 0, 0]
            self.ctrl = [0.0]
        else:
            # np.full touches every page now, so the first timed search pays no page faults
            self.tt = self.kernel.TT(np.full(3 * n_tt, 0, np.int64), np.zeros(n_history, np.int64))
            self.buf = np.zeros(buf_size, np.int64)
            self.cnt = np.zeros(3, np.int64)  # nodes, aborted, horizon reached (see kernel.negamax)
            self.ctrl = np.zeros(1, np.float64)  # the current phase's deadline

    def warm_up(self) -> None:
        """Load (or compile) the kernel before any clock starts, once per process."""
        if self.compiled.pure or _WARM:
            return
        k, T = self.kernel, self.tables
        pos = Position.of(Board(self.rules.rows, self.rules.columns), YELLOW, self.compiled)
        self.start(60.0)
        k.now()  # the clock read inside the search is an objmode call: load it too
        k.threats(T, 0, 0, 0)
        k.wins_other(T, 0, 0, 0, 0)
        self.deepen(pos, 2)
        self.threat_win(pos, 3)
        _WARM.append(True)

    def clear(self) -> None:
        """Forget the transposition table and the move history."""
        for words in self.tt:
            for i in _every(words, self.compiled.pure):
                words[i] = 0

    # -- positions and the clock ------------------------------------------------
    def position(self, board: Board, player: int) -> Position:
        """The search state of ``board`` with ``player`` to move; errors for a finished
        game, a board of another size or no such player."""
        rules = self.rules
        if (board.rows, board.columns) != (rules.rows, rules.columns):
            raise BoardError(f"board is {board.rows} x {board.columns}, rules are for {rules.rows} x {rules.columns}")
        if player not in (YELLOW, RED):
            raise EngineError(f"player must be 1 (yellow) or 2 (red), got {player!r}")
        for p in (YELLOW, RED):
            name = "yellow" if p == YELLOW else "red"
            if rules.is_win(board, p):
                raise EngineError(f"the game is already over: {name} has won")
            if rules.is_loss(board, p):
                raise EngineError(f"the game is already over: {name} has lost")
        if board.is_full():
            raise EngineError("the game is already over: the board is full")
        return Position.of(board, player, self.compiled)

    def cell(self, pos: Position, column: int) -> int:
        """The bit of the cell a chip dropped in ``column`` lands on."""
        return bit(int(pos.heights[column]), column, self.rules.rows)

    def start(self, time_limit: float) -> float:
        """Start the clock of a search that must end within ``time_limit`` seconds; its start time."""
        if not time_limit > 0:
            raise EngineError(f"time limit must be positive, got {time_limit}")
        t0 = time.perf_counter()
        # a small margin for the work done after the search stops (root bookkeeping, reason)
        self.deadline = t0 + time_limit - min(0.03 * time_limit, 0.02)
        self.ctrl[0] = self.deadline
        self.cnt[0] = self.cnt[1] = self.cnt[2] = 0
        history = self.tt.history  # halved: what ordered the last move's search counts less in this one
        for i in _every(history, self.compiled.pure):
            history[i] >>= 1
        return t0

    def resume(self, until: float) -> None:
        """Start the next phase of a search: it stops at ``until``, and an earlier
        phase's running out of time no longer counts."""
        self.ctrl[0] = until
        self.cnt[1] = 0

    def aborted(self) -> bool:
        """Whether the current phase ran out of time."""
        return bool(self.cnt[1])

    @property
    def phase_deadline(self) -> float:
        """When the current phase stops."""
        return float(self.ctrl[0])

    @property
    def nodes(self) -> int:
        """Nodes searched since the clock started."""
        return int(self.cnt[0])

    def count(self, nodes: int) -> None:
        """Add nodes searched elsewhere (the classic solver) to this search's count."""
        self.cnt[0] += nodes

    def ending(self, score: int, chips: int) -> Ending:
        """The ending an exact score means at ``chips`` chips on the board."""
        s = score // SCALE
        if s > 0:
            return Ending(1, self.cells + 1 - s - chips)
        if s < 0:
            return Ending(-1, self.cells + 1 + s - chips)
        return Ending(0, self.cells - chips)

    # -- the phases ---------------------------------------------------------
    def move_value(self, pos: Position, c: int, depth: int, alpha: int, beta: int, use_tt: bool = True,
                   tables: Any = None) -> int:
        """Score of playing column c for the side to move (spec outcome order first);
        ``tables`` the compiled tables to search with (the robot's own by default)."""
        k = self.kernel
        T = self.tables if tables is None else tables
        h = int(pos.heights[c])
        b = self.cell(pos, c)
        nm = pos.mine | (1 << b)
        empty = self.cells - pos.chips
        outcome = int(k.move_outcome(T, pos.side, nm, pos.theirs, b))
        if outcome:
            return outcome * SCALE * empty
        if pos.chips + 1 >= self.cells:
            return 0
        pos.heights[c] = h + 1
        try:
            return -int(k.negamax(T, self.tt, self.cnt, self.ctrl, self.buf, pos.theirs, nm, 1 - pos.side,
                                  pos.heights, pos.chips + 1, -beta, -alpha, depth - 1, use_tt))
        finally:
            pos.heights[c] = h

    def _null_window(self, pos: Position, a: int) -> int:
        """The kernel's score of the position against the window ``(a, a + 1)``, to the end."""
        return int(self.kernel.negamax(self.tables, self.tt, self.cnt, self.ctrl, self.buf, pos.mine, pos.theirs,
                                       pos.side, pos.heights, pos.chips, a, a + 1, EXACT_DEPTH, True))

    def solve_exact(self, pos: Position) -> int | None:
        """Exact score by null-window bisection; None if the deadline struck first."""
        lo, hi = -(self.cells - pos.chips), self.cells - pos.chips
        while lo < hi:
            med = (lo + hi) // 2
            a = med * SCALE
            r = self._null_window(pos, a)
            if self.aborted():
                return None
            if r <= a:
                hi = med
            else:
                lo = med + 1
        return lo * SCALE

    def exact_best_moves(self, pos: Position, score: int) -> list[int] | None:
        """Every column that keeps the exact ``score``; None if the deadline struck first."""
        best = []
        for c in pos.legal:
            v = self.move_value(pos, c, EXACT_DEPTH, score - 1, score)
            if self.aborted():
                return None
            if v >= score:
                best.append(c)
        return best

    def solve_wdl(self, pos: Position) -> Solved | None:
        """Win/draw/loss only (two null-window searches, far cheaper than exact plies),
        with one column that keeps it (the loss case: the first column); None on timeout."""
        value = None
        for a, v in ((0, 1), (-1, 0)):
            r = self._null_window(pos, a)
            if self.aborted():
                return None
            if r > a:
                value = v
                break
        if value is None:
            return Solved(-1, pos.legal[0])
        a = 0 if value == 1 else -1
        for c in pos.legal:
            v = self.move_value(pos, c, EXACT_DEPTH, a, a + 1)
            if self.aborted():  # a check cut short says nothing about the column
                return None
            if v > a:
                return Solved(value, c)
        raise AssertionError("no move keeps the value the search proved")

    def loses(self, pos: Position, column: int) -> bool | None:
        """Is ``column`` proven to lose (None: the deadline came first)? A null-window search below a draw."""
        v = self.move_value(pos, column, EXACT_DEPTH, -1, 0)
        return None if self.aborted() else v <= -1

    def winning_replies(self, pos: Position, column: int,
                        replies: list[int] | None = None) -> tuple[int, int] | None:
        """After ``column`` (which must not end the game), how many of the opponent's
        ``replies`` (default: all it has) are proved to win for it, of how many; None if the
        deadline came first (:mod:`c4drake.search.traps` plays lost positions by them)."""
        after = pos.played(column, self.rules.rows)
        replies = after.legal if replies is None else replies
        wins = 0
        for c in replies:
            v = self.move_value(after, c, EXACT_DEPTH, 0, 1)
            if self.aborted():
                return None
            wins += v > 0
        return wins, len(replies)

    def ends_game(self, pos: Position, column: int) -> bool:
        """Whether playing ``column`` ends the game at once (a way to win or lose, a full board)."""
        b = self.cell(pos, column)
        return bool(self.kernel.move_outcome(self.tables, pos.side, pos.mine | (1 << b), pos.theirs, b)) or \
            pos.chips + 1 >= self.cells

    def win_scan(self, pos: Position, until: float) -> int | None:
        """A column proved to win by a null-window solve of each move in turn, each given an
        equal share of the time left until ``until`` (what a quick one leaves over goes to
        those after it); None if none was proved.

        The root solve can sink its whole limit into the first hard move while a later one
        wins in a few thousand nodes; sharing the time finds that one (the table keeps what
        the others learnt for the searches after)."""
        for c in in_turn(self, pos.legal, until):
            v = self.move_value(pos, c, EXACT_DEPTH, 0, 1)
            if not self.aborted() and v > 0:
                return c
        return None

    def threat_win(self, pos: Position, depth: int | None = None) -> int | None:
        """A column that starts a forced win by continuous threats (kernel.threat_win), searched
        ever deeper until the phase's deadline; None if none was found."""
        k, T = self.kernel, self.tables
        remaining = self.cells - pos.chips
        top = remaining if depth is None else min(depth, remaining)
        for d in range(3, top + 1, 2):
            c = int(k.threat_win(T, self.cnt, self.ctrl, pos.mine, pos.theirs, pos.side, pos.heights, pos.chips, d))
            if self.aborted():
                return None
            if c >= 0:
                return c
        return None

    def root_values(self, pos: Position, depth: int, use_tt: bool, tables: Any = None) -> dict[int, int] | None:
        """Full-window value of every move (for levels that add noise); None on abort."""
        vals = {}
        for c in pos.legal:
            vals[c] = self.move_value(pos, c, depth, -INF, INF, use_tt, tables)
            if self.aborted():
                return None
        return vals

    def deepen(self, pos: Position, max_depth: int, moves: list[int] | None = None) -> Deepening:
        """Iterative deepening until the deadline over ``moves`` (default every legal
        one): the last finished iteration, or depth 0 and the first move if not even
        depth 1 finished."""
        moves = pos.legal if moves is None else moves
        result = Deepening(moves[0], 0, 0, False)
        remaining = self.cells - pos.chips
        deadline = self.phase_deadline
        for d in range(1, min(max_depth, remaining) + 1):
            t_it = time.perf_counter()
            self.cnt[2] = 0
            # depths 1 and 2 (a millisecond) always finish, so a win or a block is never missed
            self.ctrl[0] = t_it + 3600.0 if d <= 2 else deadline
            alpha, cur_c, cur_v = -INF, None, -INF
            for c in [result.column] + [m for m in moves if m != result.column]:
                if cur_c is None:
                    v = self.move_value(pos, c, d, alpha, INF)
                else:  # a null window first: most moves need only be shown no better
                    v = self.move_value(pos, c, d, alpha, alpha + 1)
                    if v > alpha and not self.aborted():
                        v = self.move_value(pos, c, d, alpha, INF)
                if self.aborted():
                    break
                if v > cur_v:
                    cur_c, cur_v = c, v
                    alpha = max(alpha, v)
            if self.aborted():
                break
            exact = abs(cur_v) >= SCALE or not self.cnt[2] or d >= remaining
            result = Deepening(cur_c, cur_v, d, exact)
            if exact:
                break
            now = time.perf_counter()
            if (now - t_it) * 2.5 > deadline - now:  # the next iteration would not finish
                break
        self.ctrl[0] = deadline
        return result
