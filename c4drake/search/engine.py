"""The play engine: search over whatever win conditions the robot was taught.

An :class:`Engine` compiles a :class:`~c4drake.game.rules.RuleSet` once into
the search kernel's tables (:mod:`c4drake.search.tables`), then plays it at
any level of :mod:`c4drake.search.levels` (where what each level does is
said) by running the search phases of :mod:`c4drake.search.searcher` within
the move's time limit. In the classic game it also has the opening book and
the classic solver (:mod:`c4drake.search.classic`). It explains its moves
(:mod:`c4drake.search.explain`) and solves positions for ``analyze``.
"""
from __future__ import annotations

import functools
import random
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from c4drake.game.board import Board
from c4drake.game.match import Chooser
from c4drake.game.rules import RuleSet
from c4drake.search import explain, take_even, traps
from c4drake.search.analysis import Analysis, analyze
from c4drake.search.book import OpeningBook, default_book
from c4drake.search.classic import ClassicProver, book_move, is_classic, shared_solver
from c4drake.search.delayed import DelayedTakeEven
from c4drake.search.levels import (
    DRAW_TRAP_SHARE,
    FIXED_DEPTH,
    LOST_COUNT_SHARE,
    PAPER_WEIGHTS,
    REDEEPEN_SHARE,
    SCAN_SHARE,
    SOLVE_EMPTY,
    STRONG,
    TAKE_EVEN_CHECK_SHARE,
    TAKE_EVEN_MOVE_SHARE,
    TAKE_EVEN_SHARE,
    THREAT_SHARE,
    WEIGHTS,
    FixedDepth,
    Level,
    Strong,
    UnknownLevel,
    parse_level,
)
from c4drake.search.memory import LossMemory
from c4drake.search.results import Deepening, Solved
from c4drake.search.searcher import INF, SCALE, EngineError, Position, Searcher
from c4drake.search.tables import compile_rules

# The search table: 2**21 entries (48 MB) for moves of seconds. A search of LONG_SEARCH seconds or
# more (2-3 million nodes a second) would fill it many times over, so it gets 2**24 (400 MB): house's
# (standard plus a 2x2 square) "65" is proved lost for yellow in 478 s with them, not in 700 s without.
TABLE_BITS = 21
LONG_SEARCH = 60.0
LONG_TABLE_BITS = 24


def table_bits(seconds: float) -> int:
    """The size (bits) of the table for an engine whose searches take up to ``seconds`` each."""
    return LONG_TABLE_BITS if seconds >= LONG_SEARCH else TABLE_BITS


Refuter = Callable[[int, float], bool]  # (column, until): is the move proved to lose by then?
Known = tuple[frozenset[int], frozenset[int]] | None  # a position's moves proved to lose, and to hold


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
    plies: int | None = None  # moves until the end with best play, when exact and known
    score: int = 0  # raw search score (heuristic units), for logs and benches
    safe: bool = False  # proved not to lose, though the value itself is not known

    @property
    def proof(self) -> str | None:
        """What the search proved about the move: "win", "draw" or "loss" (with best play on
        both sides), "no loss" (a draw at least), or None: the move is a best guess
        (:func:`c4drake.search.explain.verdict` says it in words)."""
        if self.exact and self.value is not None:
            return {1: "win", 0: "draw", -1: "loss"}[self.value]
        return "no loss" if self.safe else None


class Engine:
    """One rule set, compiled once, played at any level and solved on request."""

    def __init__(self, rules: RuleSet, tt_bits: int = TABLE_BITS, pure: bool = False,
                 weights: tuple[int, ...] = WEIGHTS) -> None:
        """``pure`` forces the uncompiled kernel (tests compare the two back ends);
        ``weights`` replaces the evaluation weights (benches tune them)."""
        if len(weights) != len(WEIGHTS):
            raise EngineError(f"weights needs {len(WEIGHTS)} numbers (see WEIGHTS), got {len(weights)}")
        self.rules = rules
        self.compiled = compile_rules(rules, weights, pure)
        self.paper_tables = self.compiled.reweighted(PAPER_WEIGHTS)  # the same rule tables, paper's weights
        self.search = Searcher(rules, self.compiled, tt_bits)
        # the classic game at level perfect: the first moves from a solved book, the
        # win/draw/loss solve by the classic solver (3-7x faster than the general kernel)
        classic = is_classic(rules)
        # delayed take-even proves the strong levels' positions and checks their moves (not in the
        # classic game: it has its solver; `analyze` asks it there too); what it proved is kept
        # for the game's later moves
        self.delayed = DelayedTakeEven(rules, self.compiled) if take_even.applies(rules) else None
        self.take_even = not classic and self.delayed is not None
        self.book: OpeningBook | None = default_book() if classic else None
        self.classic: ClassicProver | None = (ClassicProver(shared_solver(), self.search)
                                              if classic and not self.compiled.pure else None)
        self.memory = LossMemory()  # what `perfect` learned from its lost games (matches, the dialogue)
        self.search.warm_up()
        if self.delayed is not None:
            self.delayed.warm_up()

    def clear(self) -> None:
        """Forget the transposition tables and take-even's proofs (benches use it for cold timings)."""
        self.search.clear()
        if self.delayed is not None:
            self.delayed.clear()
        if self.classic is not None:
            self.classic.clear()

    def interrupt(self) -> None:
        """Cut short the search running now (pondering's stop, from another thread): only the
        clocks are set past, so the cut search reads as out of time, never as a result."""
        self.search.ctrl[0] = 0.0
        if self.delayed is not None:
            self.delayed.ctrl[0] = 0.0

    # -- playing ------------------------------------------------------------
    def choose(self, board: Board, player: int, level: Level = 5, time_limit: float = 2.0, rng: Any = None) -> Choice:
        """Pick a column for ``player`` at a difficulty ``level`` (see :mod:`c4drake.search.levels`)."""
        level = _normal_level(level)
        pos = self.search.position(board, player)
        t0 = self.search.start(time_limit)
        seeded = rng is not None
        rng = _rng(rng)
        if level in FIXED_DEPTH:
            plan = FIXED_DEPTH[level]
            choice = self._fixed_depth(pos, plan, rng if seeded or not plan.paper else None, t0)
        else:
            delayed = self.delayed if self.take_even else None
            refutes = functools.partial(delayed.refutes, board, player) if delayed is not None else None
            proved = delayed.solve(board, player, t0 + TAKE_EVEN_MOVE_SHARE * time_limit) \
                if delayed is not None else take_even.solve(self.rules, board, player)
            plan = STRONG[level]
            known = (self.memory.losing(board), self.memory.holding(board)) if plan.learns else None
            choice = self._strong(pos, plan, rng if seeded else None, t0, proved, refutes, known)
        choice.reason = self.reason(board, player, choice.column)
        return choice

    def _fixed_depth(self, pos: Position, plan: FixedDepth, rng: Any, t0: float) -> Choice:
        """Every move valued by a search to the plan's depth; the best one, or the plan's noise's pick."""
        s = self.search
        tables = self.paper_tables if plan.paper else self.compiled.tables
        depth = plan.depth
        vals = s.root_values(pos, depth, use_tt=not plan.paper, tables=tables)
        if vals is None:  # out of time even at this depth: fall back to a shallower look
            s.resume(time.perf_counter() + 3600)
            vals = s.root_values(pos, 1, use_tt=False, tables=tables)
            depth = 1
        top = max(vals.values())
        best = [c for c in pos.legal if vals[c] == top]
        # level 1 may blunder anywhere but into a loss by its own move (a way to lose it
        # completes: all that depth 1 sees); level 2 only when it sees no forced win, and never
        # into a loss it sees (so it still blocks a threat on the board)
        if plan.p_random and (depth == 1 or top < SCALE) and _uniform(rng) < plan.p_random:
            safe = [c for c in pos.legal if vals[c] > -SCALE]
            col = _pick(rng, safe or best)  # every move loses: still the one that loses last
        elif plan.sigma:
            noisy = {c: v + _gauss(rng, plan.sigma) for c, v in vals.items()}
            col = max(pos.legal, key=lambda c: noisy[c])
        else:
            col = _pick(rng, best) if rng is not None else best[0]
        # a win or loss inside the horizon is the position's true value
        choice = self._scored(pos, col, top, abs(top) >= SCALE, depth, t0, best)
        choice.score = vals[col]  # the move's own score, which the noise may have picked below the best
        return choice

    def _strong(self, pos: Position, plan: Strong, rng: Any, t0: float, by_take_even: Solved | None,
                refutes: Refuter | None, known: Known = None) -> Choice:
        """Levels 5 and perfect: a win/draw/loss solve, then a checked deepening.

        A proven win or draw is kept with a move that keeps it (any such move
        does: the game is finite); at ``plan.draw_traps`` a drawn one with a move
        that also sets the opponent a trap, where one is found
        (:func:`c4drake.search.traps.drawing_trap`). In a proven loss the move
        that gives a weaker opponent the most chances to go wrong is played (:meth:`_lost`).
        Where the solve does not finish (and from the start with over
        ``SOLVE_EMPTY`` empty cells, where it rarely would) the deepening's move
        is played unless it is proven to lose (:meth:`_guarded`). The two levels
        differ in how the limit is shared and in the classic game's help (``STRONG``).
        ``by_take_even`` is the take-even proof of the position, where there is one
        (:mod:`c4drake.search.take_even`): its win is played, its loss deepened at once;
        ``refutes`` asks delayed take-even whether a move loses, before the search is asked;
        ``known``: the moves proved to lose here and those proved to hold (:mod:`c4drake.search.memory`).
        """
        s = self.search
        deadline = s.deadline
        empty = s.cells - pos.chips
        for i, c in enumerate(pos.legal):  # a win on the spot needs no search
            if s.move_value(pos, c, 1, -INF, INF) == SCALE * empty:
                return Choice(c, 1, True, 1, s.nodes + i + 1, time.perf_counter() - t0, [c], None, 1, SCALE * empty)
        if by_take_even is not None:
            return _proven(empty, by_take_even, 0, t0) if by_take_even.value == 1 else self._lost(pos, t0)
        if plan.classic and self.book is not None:
            entry = book_move(self.book, pos)
            if entry is not None:
                return _proven(empty, entry, 0, t0)
        prover = self.classic if plan.classic and self.classic is not None else s
        shares = plan.shares if prover is s or plan.classic_shares is None else plan.classic_shares
        if prover is s:  # a forced win by threats is proved long before the solve could see it
            s.resume(t0 + THREAT_SHARE * (deadline - t0))
            column = s.threat_win(pos)
            if column is not None:
                return _proven(empty, Solved(1, column), s.nodes, t0)
        if empty > SOLVE_EMPTY:
            return self._guarded(pos, t0, shares.deepen, prover, refutes, known)
        solve_end = t0 + shares.solve * (deadline - t0)
        wdl = None
        if prover is s:  # a move that wins in few nodes, which the root solve may not reach in time
            column = s.win_scan(pos, min(time.perf_counter() + SCAN_SHARE * (deadline - t0), solve_end))
            wdl = Solved(1, column) if column is not None else None
        if wdl is None:
            s.resume(solve_end)
            wdl = prover.solve_wdl(pos)
        if wdl is None:
            return self._guarded(pos, t0, shares.deepen, prover, refutes, known)
        if wdl.value == 1:
            # the rest of the limit looks for the fastest win, so the robot does not dawdle
            s.resume(deadline)
            score = s.solve_exact(pos)
            best = s.exact_best_moves(pos, score) if score is not None else None
            if best:
                return self._scored(pos, _pick(rng, best) if rng is not None else best[0], score, True, empty, t0,
                                    best)
        if wdl.value == 0 and plan.draw_traps:
            s.resume(deadline)
            now = time.perf_counter()
            column = traps.drawing_trap(s, pos, prover, now + DRAW_TRAP_SHARE * (deadline - now))
            wdl = Solved(0, column) if column is not None else wdl
        if wdl.value >= 0:
            return _proven(empty, wdl, s.nodes, t0)
        return self._lost(pos, t0, prover)

    def _lost(self, pos: Position, t0: float, prover: traps.Prover | None = None,
              deepened: Deepening | None = None) -> Choice:
        """The move in a proven loss that gives a weaker opponent the most chances to go wrong:
        of those that set it a trap, else of those that leave it the largest share of replies that
        do not win (:mod:`c4drake.search.traps`, answered by ``prover``: the classic solver where it
        helps), the deepening's over the rest of the limit, which puts the loss furthest off.
        Where the counts single out no move, ``deepened``, a deepening over every move already
        made, is played if given."""
        s = self.search
        now = time.perf_counter()
        s.resume(now + LOST_COUNT_SHARE * (s.deadline - now))
        moves = traps.hardest_moves(s, pos, prover)
        s.resume(s.deadline)
        found = deepened if deepened is not None and len(moves) == len(pos.legal) else s.deepen(pos, s.cells, moves)
        choice = self._from_deepening(pos, found, t0)
        if not choice.exact:
            choice.value, choice.exact = -1, True
        return choice

    def _guarded(self, pos: Position, t0: float, deepen_share: float, prover: Searcher | ClassicProver,
                 refutes: Refuter | None, known: Known = None) -> Choice:
        """Deepen, then try to prove the chosen move loses; if it does, drop it and repeat.

        Refuting a bad move is far cheaper than proving a good one: the
        opponent's winning line needs one reply per ply, and the threat
        ordering finds it early. With 5-8 chips played a losing move is
        refuted in 0.04-1.8 s, where proving the move that holds takes 2-9 s.
        So the limit goes to the one question that decides the game against a
        weaker player: does the move about to be played lose? A move proven
        to draw or better is played at once; one whose check runs out of time
        is played as the deepening chose it. After a refutation the search
        over the moves left gets ``REDEEPEN_SHARE`` of what time remains, the
        check the rest. The check is ``prover``'s: the classic solver's where
        there is one, else the general search's; where ``refutes`` is given,
        delayed take-even is asked first, on ``TAKE_EVEN_CHECK_SHARE`` of the time left. ``known``:
        moves proved to lose (in an earlier game, by pondering) are dropped from the start; one proved
        to hold needs no check, and is played where the check of the deepening's move runs out of time.
        """
        s = self.search
        deadline = s.deadline
        learned, held = known or (frozenset(), frozenset())
        moves = [c for c in pos.legal if c not in learned] or list(pos.legal)
        now = time.perf_counter()
        s.resume(now + deepen_share * (deadline - now))
        first = found = s.deepen(pos, s.cells, moves)
        while True:
            if found.exact:  # the deepening reached the end: nothing to check
                if found.score < 0 and len(moves) < len(pos.legal):
                    moves = []  # the moves left lose as well as those refuted: every move does
                else:
                    break
            else:
                s.resume(deadline)
                loses = found.column not in held and _move_loses(prover, pos, found.column, refutes, deadline)
                spare = [c for c in moves if c in held]
                if loses is None and spare:  # out of time: a move proved to hold rather than a guess
                    found = Deepening(spare[0], found.score, found.depth, False)  # the score: of the guess
                    loses = False
                if loses is None:  # out of time
                    break
                if not loses:  # proven: at least a draw
                    choice = self._from_deepening(pos, found, t0)
                    choice.safe = True
                    return choice
                moves.remove(found.column)
            if not moves:
                # every move loses: played for the opponent's mistakes in the time left, else the
                # first deepening's choice, made over all of them, which puts the loss as far off
                # as that search could see
                return self._lost(pos, t0, prover, first)
            now = time.perf_counter()
            s.resume(now + REDEEPEN_SHARE * (deadline - now))
            found = s.deepen(pos, s.cells, moves)
        return self._from_deepening(pos, found, t0)

    def _from_deepening(self, pos: Position, found: Deepening, t0: float) -> Choice:
        return self._scored(pos, found.column, found.score, found.exact, found.depth, t0, [found.column])

    def _scored(self, pos: Position, column: int, score: int, exact: bool, depth: int, t0: float,
                best: list[int]) -> Choice:
        """The choice of ``column`` after a search that scored the position ``score``;
        its value and plies are read off the score where it is exact."""
        ending = self.search.ending(score, pos.chips) if exact else None
        return Choice(column, ending.value if ending else None, exact, depth, self.search.nodes,
                      time.perf_counter() - t0, best, None, ending.plies if ending else None, score)

    # -- proofs -----------------------------------------------------------------
    def prove(self, board: Board, player: int, time_limit: float = 10.0) -> Solved | None:
        """The value of the position for ``player`` to move and a column that keeps it, by the
        strongest proof the engine has: the opening book and the classic solver in the classic
        game; in games of take-even's kind, the second player's take-even strategy, plain and
        delayed (:mod:`c4drake.search.take_even`, :mod:`c4drake.search.delayed`, a loss also
        where it refutes every move), on ``TAKE_EVEN_SHARE`` of the limit, which proves misère
        positions from the first moves; else a forced win by threats, then the win/draw/loss
        solve; None if none finished in time (`c4drake match` counts forced losses by it)."""
        s = self.search
        pos = s.position(board, player)
        t0 = s.start(time_limit)
        entry = book_move(self.book, pos) if self.book is not None else None
        if entry is not None:
            return entry
        if self.classic is not None:
            return self.classic.solve_wdl(pos)
        by_take_even = self.delayed.solve(board, player, t0 + TAKE_EVEN_SHARE * time_limit, replies=True) \
            if self.delayed is not None else None
        if by_take_even is not None:
            return by_take_even
        s.resume(time.perf_counter() + THREAT_SHARE * time_limit)
        column = s.threat_win(pos)
        if column is not None:
            return Solved(1, column)
        s.resume(s.deadline)
        return s.solve_wdl(pos)

    def loses(self, board: Board, player: int, column: int, time_limit: float) -> bool | None:
        """Whether ``column`` is proved to lose (None: not settled in time), by the strong levels'
        check of a move (cheaper than :meth:`prove`'s value): delayed take-even's, then the search's."""
        s = self.search
        s.start(time_limit)
        # as in play: delayed take-even not in the classic game, where the classic solver checks
        refutes = functools.partial(self.delayed.refutes, board, player) if self.take_even else None
        return _move_loses(self.classic or s, s.position(board, player), column, refutes, s.deadline)

    # -- analysis -------------------------------------------------------------
    def solve(self, board: Board, player: int, time_limit: float = 10.0) -> Analysis:
        """What ``analyze`` says of the position (:func:`c4drake.search.analysis.analyze`)."""
        return analyze(self.search, self.delayed, board, player, time_limit)

    def deepening_move(self, board: Board, player: int, depth: int) -> int:
        """The move of an iterative deepening to ``depth`` from an empty table: the
        same board always gets the same move (the opening book uses it in lost positions)."""
        pos = self.search.position(board, player)
        self.clear()
        self.search.start(3600.0)
        return self.search.deepen(pos, depth).column

    def reason(self, board: Board, player: int, column: int) -> str | None:
        """A short sentence, in the taught conditions' names, when ``column`` wins,
        blocks an immediate threat, or sets up threats; else None (see :mod:`c4drake.search.explain`)."""
        return explain.move_reason(self.compiled, board, player, column)


def _move_loses(prover: Searcher | ClassicProver, pos: Position, column: int, refutes: Refuter | None,
                deadline: float) -> bool | None:
    """The strong levels' check that a move loses, by ``deadline``: delayed take-even first, on
    ``TAKE_EVEN_CHECK_SHARE`` of the time left (it refutes opening moves whose refutation the
    search cannot reach), then ``prover``; None: out of time."""
    now = time.perf_counter()
    if refutes is not None and refutes(column, now + TAKE_EVEN_CHECK_SHARE * (deadline - now)):
        return True
    return prover.loses(pos, column)


def _proven(empty: int, solved: Solved, nodes: int, t0: float) -> Choice:
    """The choice of a proven win or draw's column with ``empty`` cells left (plies known for a
    draw only)."""
    return Choice(solved.column, solved.value, True, empty, nodes, time.perf_counter() - t0, [solved.column],
                  None, empty if solved.value == 0 else None, 0)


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


def _normal_level(level: Level) -> Level:
    try:
        return parse_level(level)
    except UnknownLevel as e:
        raise EngineError(str(e)) from None


def engine_chooser(rules: RuleSet, level: Level = 3, time_limit: float = 0.5, seed: int | None = 0) -> Chooser:
    """The engine as a chooser for :func:`c4drake.game.match.play_game`; ``seed`` makes its
    move noise reproducible (None: a fresh game each time)."""
    engine = Engine(rules)
    rng = random.Random(seed) if seed is not None else None

    def choose(board: Board, player: int) -> int:
        return int(engine.choose(board, player, level=level, time_limit=time_limit, rng=rng).column)

    return choose
