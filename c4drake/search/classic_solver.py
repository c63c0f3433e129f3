"""A fast win/draw/loss solver for the classic game only: 7 columns, 6 rows,
four in a line in any direction.

The engine (:mod:`c4drake.search.kernel`) is compiled from any rule set and
so tests wins placement by placement. That generality costs a factor of ten
or more in the opening, where one proof of the classic game takes minutes.
This module trades it away: wins are found with the shift tricks of
Pascal Pons' solver (github.com/PascalPons/connect4), moves are ordered by
the threats they make, moves that hand the opponent a win are never tried,
and the score bounds of Pons' weak solve prune the rest. It is used to build
the opening book (:mod:`c4drake.search.book`), by the engine at level
``perfect`` in the classic game (its win/draw/loss solve and the check of its
move, to the move's deadline), and is cross-checked against the engine in
the tests.

Bit layout (Pons'): bit ``c * 7 + r`` for column ``c``, row ``r`` (0 at the
bottom); bit 6 of each column is a sentinel that stays empty. A position is
``(cur, mask)``: the side to move's chips and all chips. ``cur + mask`` is a
unique key.

Scores are Pons': a win for the side to move scores
``(43 - chips after its winning move) // 2``, a draw 0, a loss the negation.
Only their signs leave this module.
"""
from __future__ import annotations

import numpy as np

from c4drake.search.kernel_base import jit, now, popcount
from c4drake.search.results import Solved

W, H = 7, 6
CELLS = W * H
BOTTOM = sum(1 << (c * (H + 1)) for c in range(W))
BOARD = BOTTOM * ((1 << H) - 1)
ORDER = (3, 2, 4, 1, 5, 0, 6)  # centre first
CHECK_EVERY = 4095  # nodes between clock reads (mask)
TT_SIZE = 67108859  # a prime (keys differ mostly in high bits, a prime spreads them); 600 MB


@jit
def _winning_cells(pos, mask):
    """Empty cells that would complete four in a line for the owner of ``pos``."""
    r = (pos << 1) & (pos << 2) & (pos << 3)
    for s in (7, 6, 8):  # horizontal, one diagonal, the other
        p = (pos << s) & (pos << (2 * s))
        r |= p & (pos << (3 * s))
        r |= p & (pos >> s)
        p = (pos >> s) & (pos >> (2 * s))
        r |= p & (pos << s)
        r |= p & (pos >> (3 * s))
    return r & (BOARD ^ mask)


@jit
def _negamax(cur, mask, n, alpha, beta, keys, vals, order, buf, cnt, until):
    """Pons' negamax: the side to move cannot win at once (the caller checked).

    ``cnt`` = [nodes, aborted]; past the clock time ``until[0]`` every call
    returns 0 at once and nothing more is stored, so the table stays true."""
    cnt[0] += 1
    if cnt[1]:
        return 0
    if (cnt[0] & CHECK_EVERY) == 0 and now() > until[0]:
        cnt[1] = 1
        return 0
    possible = (mask + BOTTOM) & BOARD
    opp_win = _winning_cells(cur ^ mask, mask)
    forced = possible & opp_win
    if forced:
        if forced & (forced - 1):
            return -(CELLS - n) // 2  # two threats: the opponent wins next move
        possible = forced
    possible &= ~(opp_win >> 1)  # never play just below an opponent's winning cell
    if possible == 0:
        return -(CELLS - n) // 2
    if n >= CELLS - 2:
        return 0
    lo = -((CELLS - 2 - n) // 2)  # the opponent cannot win on its next move
    if alpha < lo:
        alpha = lo
        if alpha >= beta:
            return alpha
    hi = (CELLS - 1 - n) // 2  # nor can we on this one
    key = cur + mask
    slot = key % len(keys)
    if keys[slot] == key:
        v = vals[slot]
        if v > 32:  # a lower bound, stored shifted by 64 (scores lie within +-21)
            lo2 = v - 64
            if alpha < lo2:
                alpha = lo2
                if alpha >= beta:
                    return alpha
        else:
            if hi > v:
                hi = v
    if beta > hi:
        beta = hi
        if alpha >= beta:
            return beta
    # order the moves by the threats they make, centre first among equals
    k = 0
    for i in range(W):
        c = order[i]
        mv = possible & (((1 << H) - 1) << (c * (H + 1)))
        if mv:
            sc = popcount(_winning_cells(cur | mv, mask))
            j = k
            while j > 0 and buf[n, j - 1, 1] < sc:
                buf[n, j, 0] = buf[n, j - 1, 0]
                buf[n, j, 1] = buf[n, j - 1, 1]
                j -= 1
            buf[n, j, 0] = mv
            buf[n, j, 1] = sc
            k += 1
    for i in range(k):
        mv = buf[n, i, 0]
        score = -_negamax(cur ^ mask, mask | mv, n + 1, -beta, -alpha, keys, vals, order, buf, cnt, until)
        if cnt[1]:
            return 0
        if score >= beta:
            keys[slot] = key
            vals[slot] = score + 64
            return score
        if score > alpha:
            alpha = score
    keys[slot] = key
    vals[slot] = alpha
    return alpha


def _full(mask: int, column: int) -> bool:
    """Whether ``column``'s top cell is taken."""
    return bool(mask & (1 << (column * (H + 1) + H - 1)))


def _can_win_now(cur: int, mask: int) -> bool:
    """Whether the side to move has a playable winning cell (negamax assumes not)."""
    return bool(_winning_cells(cur, mask) & (mask + BOTTOM) & BOARD)


class ClassicSolver:
    """Win/draw/loss of classic positions; the table is kept between calls, so
    solving the children of one position after another reuses the work."""

    def __init__(self, tt_size: int = TT_SIZE) -> None:
        """``tt_size`` entries of 9 bytes; best a prime. Tests use a small one."""
        self.keys = np.full(tt_size, -1, dtype=np.int64)  # 0 is the empty board's key
        self.vals = np.zeros(tt_size, dtype=np.int8)
        self.order = np.array(ORDER, dtype=np.int64)
        self.buf = np.zeros((CELLS + 1, W, 2), dtype=np.int64)
        self.cnt = np.zeros(2, dtype=np.int64)  # nodes, aborted
        self.until = np.full(1, np.inf)

    def clear(self) -> None:
        """Forget the table."""
        self.keys[:] = -1

    @staticmethod
    def position(moves: str) -> tuple[int, int, int]:
        """``(cur, mask, n)`` after 0-based column digits from the empty board."""
        cur = mask = 0
        for n, ch in enumerate(moves):
            c = int(ch)
            if _full(mask, c):
                raise ValueError(f"column {c} is full at move {n + 1} of {moves!r}")
            cur ^= mask
            mask |= mask + (1 << (c * (H + 1)))
        return cur, mask, len(moves)

    @staticmethod
    def won_by_last(cur: int, mask: int) -> bool:
        """Whether the chips of the side that just moved hold four in a line."""
        p = cur ^ mask
        for s in (1, 7, 6, 8):
            m = p & (p >> s)
            if m & (m >> (2 * s)):
                return True
        return False

    def _null(self, cur: int, mask: int, n: int, lo: int) -> bool | None:
        """Is the score above ``lo``? None once the clock ran out."""
        r = _negamax(cur, mask, n, lo, lo + 1, self.keys, self.vals, self.order, self.buf, self.cnt, self.until)
        return None if self.cnt[1] else r > lo

    def _above_after_move(self, cur: int, mask: int, n: int, lo: int) -> bool | None:
        """Is the score of the side to move above ``lo``, a move having just been played? The
        game's end and a win at once are read off the board, the rest by a null-window search;
        None once the clock ran out."""
        if self.won_by_last(cur, mask):
            return -1 > lo
        if n >= CELLS:
            return 0 > lo
        if _can_win_now(cur, mask):
            return 1 > lo
        return self._null(cur, mask, n, lo)

    def wdl(self, cur: int, mask: int, n: int) -> int | None:
        """1, 0 or -1 for the side to move (the game must not be over); None on timeout."""
        if _can_win_now(cur, mask):
            return 1
        if n >= CELLS:
            return 0
        above_draw = self._null(cur, mask, n, 0)
        if above_draw is None or above_draw:
            return None if above_draw is None else 1
        above_loss = self._null(cur, mask, n, -1)
        return None if above_loss is None else (0 if above_loss else -1)

    @staticmethod
    def after(cur: int, mask: int, n: int, column: int) -> tuple[int, int, int]:
        return cur ^ mask, mask | (mask + (1 << (column * (H + 1)))), n + 1

    def move_loses(self, cur: int, mask: int, n: int, column: int, until: float = np.inf) -> bool | None:
        """Does playing ``column`` lose against best play? None if the clock time ``until`` came first."""
        self.until[0] = until
        self.cnt[1] = 0
        return self._above_after_move(*self.after(cur, mask, n, column), 0)  # is the opponent's score above a draw?

    def winning_replies(self, cur: int, mask: int, n: int, column: int, replies: list[int] | None = None,
                        until: float = np.inf) -> tuple[int, int] | None:
        """After ``column`` (which must not end the game), how many of the opponent's
        ``replies`` (default: all it has) win for it, of how many; None if the clock time
        ``until`` came first."""
        c2, m2, n2 = self.after(cur, mask, n, column)
        if replies is None:
            replies = [r for r in range(W) if not _full(m2, r)]
        self.until[0] = until
        self.cnt[1] = 0
        wins = 0
        for r in replies:
            escapes = self._above_after_move(*self.after(c2, m2, n2, r), -1)  # does the side to move escape the loss?
            if escapes is None:
                return None
            wins += not escapes
        return wins, len(replies)

    def best(self, moves: str, until: float = np.inf) -> Solved | None:
        """:meth:`best_position` after 0-based column digits from the empty board."""
        cur, mask, n = self.position(moves)
        if self.won_by_last(cur, mask) or n >= CELLS:
            raise ValueError(f"{moves!r}: the game is over")
        return self.best_position(cur, mask, n, until)

    def best_position(self, cur: int, mask: int, n: int, until: float = np.inf) -> Solved | None:
        """The value and a column that keeps it for the side to move, or None if the
        ``time.perf_counter()`` time ``until`` came first.

        The position's value comes first (its proof orders the moves by threat
        and fills the table); then each column, in the search's order (threats
        made, then centre first), needs one null-window test, mostly answered
        from the table, to show it keeps that value. A loss names the first
        column in that order."""
        self.until[0] = until
        self.cnt[1] = 0
        legal = [c for c in ORDER if not _full(mask, c)]
        legal.sort(key=lambda c: -popcount(_winning_cells(cur | (mask + (1 << (c * (H + 1)))) & ~mask, mask)))
        value = self.wdl(cur, mask, n)
        if value is None or value < 0:
            return None if value is None else Solved(value, legal[0])
        for c in legal:
            above = self._above_after_move(*self.after(cur, mask, n, c), -value)  # the opponent's score above -value?
            if above is None:
                return None
            if not above:
                return Solved(value, c)
        raise AssertionError(f"no column keeps the value {value}")  # the proofs disagree
