"""The play engine: search over whatever win conditions the robot was taught.

An :class:`Engine` compiles a :class:`~c4drake.game.rules.RuleSet` once into
bitmask tables (one own/other/empty triple per placement of every condition,
plus per-cell lists for incremental win tests) and hands them to the search
kernel in :mod:`c4drake.search.kernel` (numba-compiled; a pure-Python copy
serves boards too big for one 64-bit word). Nothing in the search knows about
rows or diagonals, so every taught variant is played the same way.

Levels (``Engine.choose(level=...)``):

* ``"paper"`` -- what Ayub & Wagner's robot did: minimax to depth 2 (its own
  move and the person's reply), leaves scored by the heuristic below, wins and
  losses inside those two plies seen exactly. No transposition table, no
  extra look-ahead; equal moves are broken by ``rng`` (centre first without).
  The paper names no evaluation function; this one is ours.
* ``1`` .. ``5`` -- gentle to strong: fixed depths 1, 2, 4 and 8, with random
  noise on the move values (and, at 1 and 2, an occasional random move) so a
  child is not beaten the same way twice; 5 is perfect's search with less of
  the limit for the win/draw/loss solve (40% rather than 50%) and for the
  check that its move does not lose (30% rather than 60% of the rest).
* ``"perfect"`` -- in the classic game's opening, the move of a solved book
  (:mod:`c4drake.search.book`: every position after two and three chips,
  then the book's own lines), because there one proof takes minutes; later
  in the classic game the solve and the check below are the classic
  solver's (:mod:`c4drake.search.classic_solver`, several times faster). Else
  a win/draw/loss solve on half the limit (a proven win or
  draw is kept, and the rest of the limit finds the fastest win); in a lost
  position the deepest iterative-deepening search in the limit picks the move.
  Where the solve does not finish (and from the start with over 34 empty
  cells) it deepens on 40% of what is left, then spends the rest trying to
  prove that the move found loses; a refuted move is dropped and the search
  repeats over the others.

The heuristic counts, for each side, the placements still open (no cell
spoiled by the wrong chip), weighted by how few cells each one still misses;
a placement one chip short is a threat on its cell, worth most on the rows
that alternating play leaves its owner (the zugzwang that decides filled-up
boards), less above an opponent's threat, and a win next ply for the side to
move where it can be played now. ``paper`` leaves threats out (``PAPER_WEIGHTS``).
"""
from __future__ import annotations

import importlib.util
import random
import time
from dataclasses import asdict, dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from c4drake.game.board import RED, YELLOW, Board, BoardError
from c4drake.game.match import Chooser
from c4drake.game.rules import RuleSet, bitboards, standard
from c4drake.game.words import article, number_word
from c4drake.search import kernel as _jit_kernel
from c4drake.search.book import OpeningBook, default_book
from c4drake.search.classic_solver import ClassicSolver
from c4drake.search.levels import UnknownLevel, parse_level

SCALE = _jit_kernel.SCALE
EXACT_DEPTH = _jit_kernel.EXACT_DEPTH
INF = SCALE * 1000
# evaluation weights (search_kernel.Tables.weight): an open placement missing 1-4 cells,
# then a threat cell on / off its owner's row parity, above an opponent's threat, playable now.
# Chosen by depth-8 matches against `paper`, 600 games each, losses of 600: plain counts
# (200, 20, 2) 103; parity 600/150 41; 400/100 with threats above the opponent's at 100: 31;
# and the playable-threat bonus 1000: 22 (500: 27, 3000: 27)
WEIGHTS = (0, 200, 20, 2, 0, 400, 100, 100, 1000)
# the `paper` level's evaluation stays the plain count of open placements, so
# improving the robot's own evaluation never makes the baseline it is measured against stronger
PAPER_WEIGHTS = (0, 200, 20, 2, 0, 0, 0, 0, 0)
# levels 5 and perfect: (share of the limit for the root win/draw/loss solve, tried with up to
# 34 empty cells; share of what is left that the deepening gets before the move it found is checked)
STRONG_PLAN: dict[str | int, tuple[float, float]] = {5: (0.4, 0.7), "perfect": (0.5, 0.4)}
MAX_JIT_BITS = 62  # keys stay below 2**63 in numba's int64
CLASSIC_TT = 4194301  # entries (a prime) of the classic solver's table at play time: 38 MB

# level -> (fixed depth or None for "until the time runs out", noise sigma, chance of a random move)
_LEVEL_PLAN: dict[int, tuple[int | None, float, float]] = {
    1: (1, 80.0, 0.30), 2: (2, 30.0, 0.10), 3: (4, 4.0, 0.0), 4: (8, 0.0, 0.0), 5: (None, 0.0, 0.0)}


class EngineError(ValueError):
    """A request the engine cannot serve (finished game, bad level); one-line message."""


@dataclass
class Choice:
    """The engine's move and what it knows about it."""

    column: int
    value: int | None  # +1 / 0 / -1 for the player who moves, when exact
    exact: bool
    depth: int
    nodes: int
    seconds: float
    best_moves: list[int] = field(default_factory=list)
    reason: str | None = None
    plies: int | None = None  # moves until the end with best play, when exact
    score: int = 0  # raw search score (heuristic units), for logs and benches


@dataclass
class Analysis:
    """Result of :meth:`Engine.solve`; ``to_dict`` is the `analyze --json` output."""

    value: int | None
    plies: int | None
    exact: bool
    best_moves: list[int]
    depth: int
    nodes: int
    seconds: float

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def _pure_kernel():
    """The kernel module loaded a second time, uncompiled (see search_kernel's docstring)."""
    spec = importlib.util.spec_from_file_location("c4drake.search.kernel_pure", Path(_jit_kernel.__file__))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


_PURE = None
_WARM: list[bool] = []


def _kernel_for(bits: int):
    global _PURE
    if bits <= MAX_JIT_BITS and not _jit_kernel.PURE:
        return _jit_kernel
    if _PURE is None:
        _PURE = _pure_kernel()
    return _PURE


def _rng(rng: Any) -> Any:
    if rng is None or isinstance(rng, (int, np.integer)):
        return random.Random(None if rng is None else int(rng))
    return rng


def _uniform(rng: Any) -> float:
    return float(rng.random())


def _gauss(rng: Any, sigma: float) -> float:
    if hasattr(rng, "gauss"):
        return float(rng.gauss(0.0, sigma))
    return float(rng.normal(0.0, sigma))


def _pick(rng: Any, items: list[int]) -> int:
    return items[int(_uniform(rng) * len(items)) % len(items)]


class _Position:
    """Search state of a board: bitboards for the side to move, heights, chip count."""

    def __init__(self, engine: "Engine", board: Board, player: int) -> None:
        y, r = bitboards(board)
        self.p = 0 if player == YELLOW else 1
        self.mine, self.theirs = (y, r) if player == YELLOW else (r, y)
        self.n = sum(board.heights)
        self.hts = engine._int_array(board.heights)
        self.legal = [c for c in engine.order if board.heights[c] < board.rows]


class Engine:
    """Negamax with alpha-beta, iterative deepening, a transposition table and
    exact solving, compiled from one rule set."""

    def __init__(self, rules: RuleSet, tt_bits: int = 21, pure: bool = False,
                 weights: tuple[int, ...] = WEIGHTS) -> None:
        """``pure`` forces the uncompiled kernel (tests compare the two back ends);
        ``weights`` replaces the evaluation weights (benches tune them)."""
        if len(weights) != len(WEIGHTS):
            raise EngineError(f"weights needs {len(WEIGHTS)} numbers (see WEIGHTS), got {len(weights)}")
        self.rules = rules
        self.weights = tuple(int(w) for w in weights)
        self.rows, self.columns = rules.rows, rules.columns
        R, C = self.rows, self.columns
        self.bits = C * (R + 1)
        self.cells = R * C
        self.k = _kernel_for(10 ** 6 if pure else self.bits)
        self.pure = self.k is not _jit_kernel
        centre = (C - 1) / 2
        self.order = sorted(range(C), key=lambda c: (abs(c - centre), c))
        self._compile(tt_bits)
        # the classic game at level perfect: the first moves from a solved book, the
        # win/draw/loss solve by the classic solver (3-7x faster than the general kernel)
        classic = is_classic(rules)
        self.book: OpeningBook | None = default_book() if classic else None
        self.classic: ClassicSolver | None = _classic_solver() if classic and not self.pure else None
        self._warm_up()

    def _warm_up(self) -> None:
        """Load (or compile) the kernel before any clock starts, once per process."""
        if self.pure or _WARM:
            return
        pos = _Position(self, Board(self.rows, self.columns), YELLOW)
        self._start(60.0)
        self.k.now()  # the clock read inside the search is an objmode call: load it too
        self.k.threats(self.T, 0, 0, 0)
        self.k.wins_other(self.T, 0, 0, 0, 0)
        self._deepen(pos, 2)
        _WARM.append(True)

    # -- compilation ------------------------------------------------------
    def _int_array(self, values: Any) -> Any:
        return [int(v) for v in values] if self.pure else np.array(values, dtype=np.int64)

    def _compile(self, tt_bits: int) -> None:
        rules, R, C, B = self.rules, self.rows, self.columns, self.bits
        own, oth, emp, size, lo = [], [], [], [], [0]
        self.placement_names: list[list[tuple[str, int, int, int]]] = [[], []]
        own_lists: list[list[int]] = [[] for _ in range(2 * B)]
        oth_lists: list[list[int]] = [[] for _ in range(2 * B)]
        has_other = has_empty = 0
        for q, player in enumerate((YELLOW, RED)):
            for ci, pl in rules.placements[player]:
                i = len(own)
                own.append(pl.own)
                oth.append(pl.other)
                emp.append(pl.empty)
                size.append(bin(pl.own | pl.other).count("1"))
                has_other |= int(pl.other != 0)
                has_empty |= int(pl.empty != 0)
                self.placement_names[q].append((rules.conditions[ci].name, pl.own, pl.other, pl.empty))
                for mask, lists in ((pl.own, own_lists), (pl.other, oth_lists)):
                    m = mask
                    while m:
                        low = m & -m
                        lists[q * B + low.bit_length() - 1].append(i)
                        m ^= low
            lo.append(len(own))

        def csr(lists: list[list[int]]) -> tuple[list[int], list[int]]:
            ptr, idx = [0], []
            for lst in lists:
                idx.extend(lst)
                ptr.append(len(idx))
            return ptr, idx + [0]  # never empty: numba needs a typed array

        own_ptr, own_idx = csr(own_lists)
        oth_ptr, oth_idx = csr(oth_lists)
        bottom = sum(1 << (c * (R + 1)) for c in range(C))
        self.has_other, self.has_empty = has_other, has_empty
        # alternating play gives the first player the odd rows counted from 1 (r = 0, 2, ...)
        parity = [sum(1 << (c * (R + 1) + r) for c in range(C) for r in range(R) if r % 2 == q) for q in (0, 1)]
        arr = self._int_array
        self.T = self.k.Tables(arr(own or [0]), arr(oth or [0]), arr(emp or [0]), arr(lo), arr(size or [0]),
                               arr(self.weights), arr(parity), arr(own_ptr), arr(own_idx), arr(oth_ptr),
                               arr(oth_idx), arr([R, C, B, self.cells, has_other, has_empty, bottom]),
                               arr(self.order))
        self.T_paper = self.T._replace(weight=arr(PAPER_WEIGHTS))  # the same rule tables, paper's weights
        n_tt = 1 << (min(tt_bits, 16) if self.pure else tt_bits)
        if self.pure:
            self.tt = self.k.TT([0] * (2 * n_tt))
            self.buf = [0] * ((self.cells + 2) * 3 * C)
            self.cnt = [0, 0, 0]
            self.ctrl = [0.0]
        else:
            # np.full touches every page now, so the first timed search pays no page faults
            self.tt = self.k.TT(np.full(2 * n_tt, 0, np.int64))
            self.buf = np.zeros((self.cells + 2) * 3 * C, np.int64)
            self.cnt = np.zeros(3, np.int64)
            self.ctrl = np.zeros(1, np.float64)

    def clear(self) -> None:
        """Forget the transposition tables (benches use it for cold timings)."""
        slots = self.tt.slots
        for i in range(len(slots)) if self.pure else [slice(None)]:
            slots[i] = 0
        if self.classic is not None:
            self.classic.clear()

    # -- position handling --------------------------------------------------
    def _position(self, board: Board, player: int) -> _Position:
        if (board.rows, board.columns) != (self.rows, self.columns):
            raise BoardError(f"board is {board.rows} x {board.columns}, rules are for {self.rows} x {self.columns}")
        if player not in (YELLOW, RED):
            raise EngineError(f"player must be 1 (yellow) or 2 (red), got {player!r}")
        for p in (YELLOW, RED):
            if self.rules.is_win(board, p):
                raise EngineError(f"the game is already over: {'yellow' if p == YELLOW else 'red'} has won")
        if board.is_full():
            raise EngineError("the game is already over: the board is full")
        return _Position(self, board, player)

    def _start(self, time_limit: float) -> float:
        if not time_limit > 0:
            raise EngineError(f"time limit must be positive, got {time_limit}")
        t0 = time.perf_counter()
        # a small margin for the work done after the search stops (root bookkeeping, reason)
        self.deadline = t0 + time_limit - min(0.03 * time_limit, 0.02)
        self.ctrl[0] = self.deadline
        self.cnt[0] = self.cnt[1] = self.cnt[2] = 0
        return t0

    def _aborted(self) -> bool:
        return bool(self.cnt[1])

    def _resume(self, until: float) -> None:
        """Start the next phase of a search: it stops at ``until``, and an earlier
        phase's running out of time no longer counts."""
        self.ctrl[0] = until
        self.cnt[1] = 0

    def _move_value(self, pos: _Position, c: int, depth: int, alpha: int, beta: int, use_tt: bool = True,
                    T: Any = None) -> int:
        """Score of playing column c for the side to move (spec outcome order first);
        ``T`` the compiled tables to search with (the robot's own by default)."""
        k, R = self.k, self.rows
        T = self.T if T is None else T
        h = int(pos.hts[c])
        b = c * (R + 1) + h
        nm = pos.mine | (1 << b)
        if k.wins_own(T, pos.p, nm, pos.theirs, b):
            return SCALE * (self.cells - pos.n)
        if self.has_other and k.wins_other(T, 1 - pos.p, pos.theirs, nm, b):
            return -SCALE * (self.cells - pos.n)
        if pos.n + 1 >= self.cells:
            return 0
        pos.hts[c] = h + 1
        try:
            return -int(k.negamax(T, self.tt, self.cnt, self.ctrl, self.buf, pos.theirs, nm, 1 - pos.p, pos.hts,
                                  pos.n + 1, -beta, -alpha, depth - 1, use_tt))
        finally:
            pos.hts[c] = h

    def _exact_from_score(self, score: int, n: int) -> tuple[int, int]:
        """(value, plies) of an exact score at chip count n."""
        s = score // SCALE
        if s > 0:
            return 1, self.cells + 1 - s - n
        if s < 0:
            return -1, self.cells + 1 + s - n
        return 0, self.cells - n

    # -- exact solving ------------------------------------------------------
    def _solve_exact(self, pos: _Position) -> int | None:
        """Exact score by null-window bisection; None if the deadline struck first."""
        lo, hi = -(self.cells - pos.n), self.cells - pos.n
        while lo < hi:
            med = (lo + hi) // 2
            a = med * SCALE
            r = int(self.k.negamax(self.T, self.tt, self.cnt, self.ctrl, self.buf, pos.mine, pos.theirs, pos.p,
                                   pos.hts, pos.n, a, a + 1, EXACT_DEPTH, True))
            if self._aborted():
                return None
            if r <= a:
                hi = med
            else:
                lo = med + 1
        return lo * SCALE

    def _solve_wdl(self, pos: _Position) -> tuple[int, int] | None:
        """Win/draw/loss only (two null-window searches, far cheaper than exact plies),
        with one column that keeps it (the loss case: the first column); None on timeout."""
        k = self.k
        value = None
        for a, v in ((0, 1), (-1, 0)):
            r = int(k.negamax(self.T, self.tt, self.cnt, self.ctrl, self.buf, pos.mine, pos.theirs, pos.p,
                              pos.hts, pos.n, a, a + 1, EXACT_DEPTH, True))
            if self._aborted():
                return None
            if r > a:
                value = v
                break
        if value is None:
            return -1, pos.legal[0]
        a = 0 if value == 1 else -1
        for c in pos.legal:
            if self._move_value(pos, c, EXACT_DEPTH, a, a + 1) > a:
                return value, c
            if self._aborted():
                return None
        raise AssertionError("no move keeps the value the search proved")

    def _loses(self, pos: _Position, column: int, classic: ClassicSolver | None) -> bool | None:
        """Is ``column`` proven to lose (None: the deadline came first)? A null-window
        search below a draw, by the classic solver where there is one."""
        if classic is not None:
            return self._classic(classic, classic.move_loses, pos, column)
        v = self._move_value(pos, column, EXACT_DEPTH, -1, 0)
        return None if self._aborted() else v <= -1

    def _classic(self, classic: ClassicSolver, method: Any, pos: _Position, *args: int) -> Any:
        """A classic solver call on ``pos`` to the engine's current deadline, its nodes counted as ours."""
        before = int(classic.cnt[0])
        result = method(pos.mine, pos.mine | pos.theirs, pos.n, *args, until=float(self.ctrl[0]))
        self.cnt[0] += int(classic.cnt[0]) - before
        return result

    def _exact_best_moves(self, pos: _Position, score: int) -> list[int] | None:
        best = []
        for c in pos.legal:
            v = self._move_value(pos, c, EXACT_DEPTH, score - 1, score)
            if self._aborted():
                return None
            if v >= score:
                best.append(c)
        return best

    # -- heuristic search ---------------------------------------------------
    def _root_values(self, pos: _Position, depth: int, use_tt: bool, T: Any = None) -> dict[int, int] | None:
        """Full-window value of every move (for levels that add noise); None on abort."""
        vals = {}
        for c in pos.legal:
            vals[c] = self._move_value(pos, c, depth, -INF, INF, use_tt, T)
            if self._aborted():
                return None
        return vals

    def _deepen(self, pos: _Position, max_depth: int, moves: list[int] | None = None
                ) -> tuple[int, int, int, bool] | None:
        """Iterative deepening until the deadline over ``moves`` (default every legal
        one): (column, score, depth, exact) of the last finished iteration, or None
        if not even depth 1 finished."""
        result = None
        moves = pos.legal if moves is None else moves
        best_c = moves[0]
        remaining = self.cells - pos.n
        deadline = float(self.ctrl[0])
        for d in range(1, min(max_depth, remaining) + 1):
            t_it = time.perf_counter()
            self.cnt[2] = 0
            # depths 1 and 2 (a millisecond) always finish, so a win or a block is never missed
            self.ctrl[0] = t_it + 3600.0 if d <= 2 else deadline
            alpha, cur_c, cur_v = -INF, None, -INF
            for c in [best_c] + [m for m in moves if m != best_c]:
                v = self._move_value(pos, c, d, alpha, INF)
                if self._aborted():
                    break
                if v > cur_v:
                    cur_c, cur_v = c, v
                    alpha = max(alpha, v)
            if self._aborted():
                break
            best_c = cur_c
            exact = abs(cur_v) >= SCALE or not self.cnt[2] or d >= remaining
            result = (cur_c, cur_v, d, exact)
            if exact:
                break
            now = time.perf_counter()
            if (now - t_it) * 2.5 > deadline - now:  # the next iteration would not finish
                break
        self.ctrl[0] = deadline
        return result

    # -- public API ---------------------------------------------------------
    def choose(self, board: Board, player: int, level: str | int = 5, time_limit: float = 2.0,
               rng: Any = None) -> Choice:
        """Pick a column for ``player`` at a difficulty ``level`` (see the module docstring)."""
        level = _normal_level(level)
        pos = self._position(board, player)
        t0 = self._start(time_limit)
        seeded = rng is not None
        rng = _rng(rng)
        if level == "paper":
            vals = self._root_values(pos, 2, use_tt=False, T=self.T_paper)
            choice = self._from_values(pos, vals, 2, 0.0, 0.0, rng if seeded else None, t0, self.T_paper)
        elif level in (1, 2, 3, 4):
            depth, sigma, p_random = _LEVEL_PLAN[level]
            vals = self._root_values(pos, depth, use_tt=True)
            choice = self._from_values(pos, vals, depth, sigma, p_random, rng, t0)
        else:
            choice = self._strong(pos, t0, rng if seeded else None, level)
        choice.reason = self.reason(board, player, choice.column)
        return choice

    def _from_values(self, pos: _Position, vals: dict[int, int] | None, depth: int, sigma: float,
                     p_random: float, rng: Any, t0: float, T: Any = None) -> Choice:
        if vals is None:  # out of time even at this depth: fall back to a shallower look
            self._resume(time.perf_counter() + 3600)
            vals = self._root_values(pos, 1, use_tt=False, T=T)
            depth = 1
        top = max(vals.values())
        best = [c for c in pos.legal if vals[c] == top]
        # level 1 may blunder anywhere; level 2 only when it sees no forced win, and never
        # into a loss it sees (so it still blocks a threat on the board)
        if p_random and (depth == 1 or top < SCALE) and _uniform(rng) < p_random:
            safe = [c for c in pos.legal if depth == 1 or vals[c] > -SCALE]
            col = _pick(rng, safe or best)  # every move loses: still the one that loses last
        elif sigma:
            noisy = {c: v + _gauss(rng, sigma) for c, v in vals.items()}
            col = max(pos.legal, key=lambda c: noisy[c])
        else:
            col = _pick(rng, best) if rng is not None else best[0]
        v = vals[col]
        exact = abs(top) >= SCALE  # a win or loss inside the horizon is the position's true value
        value, plies = self._exact_from_score(top, pos.n) if exact else (None, None)
        return Choice(col, value, exact, depth, int(self.cnt[0]), time.perf_counter() - t0, best, None, plies, v)

    def _strong(self, pos: _Position, t0: float, rng: Any, level: str | int) -> Choice:
        """Levels 5 and perfect: a win/draw/loss solve, then a checked deepening.

        A proven win or draw is kept with a move that keeps it (any such move
        does: the game is finite). In a proven loss the deepening's move is
        played, which gives a weaker opponent the most chances to go wrong.
        Where the solve does not finish (and from the start with over 34 empty
        cells, where it rarely would) the deepening's move is played unless it
        is proven to lose (:meth:`_guarded`). The two levels differ in how the
        limit is shared (``STRONG_PLAN``): level 5 solves less and checks less.
        """
        deadline = self.deadline
        solve_share, deepen_share = STRONG_PLAN[level]
        for i, c in enumerate(pos.legal):  # a win on the spot needs no search
            if self._move_value(pos, c, 1, -INF, INF) == SCALE * (self.cells - pos.n):
                return Choice(c, 1, True, 1, int(self.cnt[0]) + i + 1, time.perf_counter() - t0, [c], None, 1,
                              SCALE * (self.cells - pos.n))
        classic = self.classic if level == "perfect" else None
        if level == "perfect" and self.book is not None:
            entry = self.book.lookup_bits(pos.mine, pos.mine | pos.theirs)
            if entry is not None and entry[1] in pos.legal:
                value, col = entry
                return Choice(col, value, True, self.cells - pos.n, 0, time.perf_counter() - t0, [col], None,
                              self.cells - pos.n if value == 0 else None, 0)
        if self.cells - pos.n > 34:
            return self._guarded(pos, t0, deepen_share, classic)
        self._resume(t0 + solve_share * (deadline - t0))
        wdl = self._classic(classic, classic.best_position, pos) if classic is not None else self._solve_wdl(pos)
        if wdl is None:
            return self._guarded(pos, t0, deepen_share, classic)
        if wdl[0] == 1:
            # the rest of the limit looks for the fastest win, so the robot does not dawdle
            self.ctrl[0] = deadline
            score = self._solve_exact(pos)
            best = self._exact_best_moves(pos, score) if score is not None else None
            if best:
                value, plies = self._exact_from_score(score, pos.n)
                return Choice(_pick(rng, best) if rng is not None else best[0], value, True, self.cells - pos.n,
                              int(self.cnt[0]), time.perf_counter() - t0, best, None, plies, score)
        if wdl[0] >= 0:
            plies = self.cells - pos.n if wdl[0] == 0 else None
            return Choice(wdl[1], wdl[0], True, self.cells - pos.n, int(self.cnt[0]), time.perf_counter() - t0,
                          [wdl[1]], None, plies, 0)
        self._resume(deadline)
        choice = self._from_deepening(pos, self._deepen(pos, self.cells), t0)
        if not choice.exact:
            choice.value, choice.exact = -1, True
        return choice

    def _guarded(self, pos: _Position, t0: float, deepen_share: float, classic: ClassicSolver | None) -> Choice:
        """Deepen, then try to prove the chosen move loses; if it does, drop it and repeat.

        Refuting a bad move is far cheaper than proving a good one: the
        opponent's winning line needs one reply per ply, and the threat
        ordering finds it early. With 5-8 chips played a losing move is
        refuted in 0.04-1.8 s, where proving the move that holds takes 2-9 s.
        So the limit goes to the one question that decides the game against a
        weaker player: does the move about to be played lose? A move proven
        to draw or better is played at once; one whose check runs out of time
        is played as the deepening chose it. After a refutation the search
        over the moves left gets 40% of what time remains, the check the rest.
        The check is the classic solver's where there is one (``classic``).
        """
        deadline = self.deadline
        moves = list(pos.legal)
        now = time.perf_counter()
        self._resume(now + deepen_share * (deadline - now))
        first = found = self._deepen(pos, self.cells)
        while True:
            if found is not None and found[3]:  # the deepening reached the end: nothing to check
                if found[1] < 0 and len(moves) < len(pos.legal):
                    moves = []  # the moves left lose as well as those refuted: every move does
                else:
                    break
            else:
                col = found[0] if found is not None else moves[0]
                self._resume(deadline)
                loses = self._loses(pos, col, classic)
                if loses is None:  # out of time
                    break
                if not loses:  # proven: at least a draw
                    choice = self._from_deepening(pos, found, t0)
                    choice.column, choice.best_moves = col, [col]
                    return choice
                moves.remove(col)
            if not moves:
                # every move loses: the first deepening's choice, made over all of them, which
                # puts the loss as far off as that search could see
                choice = self._from_deepening(pos, first, t0)
                choice.value, choice.exact = -1, True
                return choice
            now = time.perf_counter()
            self._resume(now + 0.4 * (deadline - now))
            found = self._deepen(pos, self.cells, moves)
        return self._from_deepening(pos, found if found is not None else (moves[0], 0, 0, False), t0)

    def _from_deepening(self, pos: _Position, found: tuple[int, int, int, bool] | None, t0: float) -> Choice:
        col, v, d, exact = found if found is not None else (pos.legal[0], 0, 0, False)
        value, plies = self._exact_from_score(v, pos.n) if exact else (None, None)
        return Choice(col, value, exact, d, int(self.cnt[0]), time.perf_counter() - t0, [col], None, plies, v)

    def solve(self, board: Board, player: int, time_limit: float = 10.0) -> Analysis:
        """Exact value, plies and every best move if the end is reached in time;
        otherwise the deepest heuristic search's best move (``exact`` False)."""
        pos = self._position(board, player)
        t0 = self._start(time_limit)
        self.ctrl[0] = t0 + 0.8 * time_limit
        score = self._solve_exact(pos)
        best = self._exact_best_moves(pos, score) if score is not None else None
        if score is not None and best is not None:
            value, plies = self._exact_from_score(score, pos.n)
            return Analysis(value, plies, True, sorted(best), self.cells - pos.n, int(self.cnt[0]),
                            round(time.perf_counter() - t0, 4))
        nodes = int(self.cnt[0])
        # the exact attempt ran out; the rest of the limit names a move by heuristic search
        self._resume(self.deadline)
        found = self._deepen(pos, self.cells)
        col, v, d, exact = found if found is not None else (pos.legal[0], 0, 0, False)
        value, plies = self._exact_from_score(v, pos.n) if exact else (None, None)
        return Analysis(value, plies, exact, [col], d, nodes + int(self.cnt[0]), round(time.perf_counter() - t0, 4))

    def deepening_move(self, board: Board, player: int, depth: int) -> int:
        """The move of an iterative deepening to ``depth`` from an empty table: the
        same board always gets the same move (the opening book uses it in lost positions)."""
        pos = self._position(board, player)
        self.clear()
        self._start(3600.0)
        found = self._deepen(pos, depth)
        return found[0] if found is not None else pos.legal[0]

    # -- explanations ---------------------------------------------------------
    def reason(self, board: Board, player: int, column: int) -> str | None:
        """A short sentence, in the taught conditions' names, when ``column`` wins,
        blocks an immediate threat, or sets up threats; else None."""
        R = self.rows
        pos = _Position(self, board, player)
        h = int(pos.hts[column])
        b = 1 << (column * (R + 1) + h)
        mine, theirs = pos.mine | b, pos.theirs
        q = pos.p
        for name, own, oth, emp in self.placement_names[q]:
            if own & b and own & mine == own and oth & theirs == oth and not (mine | theirs) & emp:
                return f"this completes my {name}, so I win"
        blocked = []
        for name, own, oth, emp in self.placement_names[1 - q]:
            if own & b and _one_away(own, oth, emp, pos.theirs, pos.mine) == b:
                blocked.append((bin(own & pos.theirs).count("1"), name))
        if blocked:
            count, name = max(blocked)
            return f"I had to block your {number_word(count)} in {article(name)}"
        made: dict[int, str] = {}
        for name, own, oth, emp in self.placement_names[q]:
            if own & b:
                need = _one_away(own, oth, emp, mine, theirs)
                if need:
                    made.setdefault(need, name)
        if len(made) >= 2:
            names = sorted(set(made.values()))
            return f"this makes {number_word(len(made))} ways for me to win by {' and '.join(names)}"
        if made:
            return f"this sets up a win by {next(iter(made.values()))}"
        return None


@lru_cache(maxsize=1)
def _classic_solver() -> ClassicSolver:
    """One classic solver per process, shared by every classic engine (positions mean the
    same to all of them), loaded before any clock starts."""
    solver = ClassicSolver(CLASSIC_TT)
    solver.best("3", until=time.perf_counter() + 0.01)  # compiles or loads the cached code
    return solver


def _minimal_placements(rules: RuleSet, player: int) -> frozenset[tuple[int, int, int]]:
    """The placements that decide a win: one that holds whenever another does adds nothing."""
    pls = {(pl.own, pl.other, pl.empty) for _, pl in rules.placements[player]}

    def implied_by(a: tuple[int, int, int], b: tuple[int, int, int]) -> bool:
        return all(x & y == x for x, y in zip(a, b))  # b's cells include a's: b holding makes a hold

    return frozenset(a for a in pls if not any(b != a and implied_by(b, a) for b in pls))


def is_classic(rules: RuleSet) -> bool:
    """Whether ``rules`` mean the classic game (same wins, however the conditions are written)."""
    if (rules.rows, rules.columns) != (6, 7):
        return False
    classic = _classic_placements()
    return all(_minimal_placements(rules, p) == classic for p in (YELLOW, RED))


@lru_cache(maxsize=1)
def _classic_placements() -> frozenset[tuple[int, int, int]]:
    return _minimal_placements(standard(), YELLOW)


def _one_away(own: int, oth: int, emp: int, mine: int, theirs: int) -> int:
    """The one cell ``mine``'s side still needs for this placement, or 0."""
    if own & theirs or oth & theirs != oth or (mine | theirs) & emp:
        return 0
    need = own & ~mine
    return need if need and not need & (need - 1) else 0


def _normal_level(level: str | int) -> str | int:
    try:
        return parse_level(level)
    except UnknownLevel as e:
        raise EngineError(str(e)) from None


def engine_chooser(rules: RuleSet, level: str | int = 3, time_limit: float = 0.5, seed: int | None = 0) -> Chooser:
    """The engine as a chooser for :func:`c4drake.game.match.play_game`; ``seed`` makes its
    move noise reproducible (None: a fresh game each time)."""
    engine = Engine(rules)
    rng = random.Random(seed) if seed is not None else None

    def choose(board: Board, player: int) -> int:
        return int(engine.choose(board, player, level=level, time_limit=time_limit, rng=rng).column)

    return choose
