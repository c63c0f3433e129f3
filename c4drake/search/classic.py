"""The classic game, recognised by meaning, and what the engine has for it alone.

When the taught rules mean the classic game (however the conditions are
written), level ``perfect`` opens from the solved book
(:mod:`c4drake.search.book`) and asks the classic solver
(:mod:`c4drake.search.classic_solver`, several times faster than the general
kernel) for its win/draw/loss solve and for the check of its move.
"""
from __future__ import annotations

import time
from functools import lru_cache
from typing import Any

from c4drake.game.board import RED, YELLOW
from c4drake.game.rules import RuleSet, standard
from c4drake.search.book import OpeningBook
from c4drake.search.classic_solver import ClassicSolver
from c4drake.search.results import Solved
from c4drake.search.searcher import Position, Searcher

CLASSIC_TT = 4194301  # entries (a prime) of the classic solver's table at play time: 38 MB


def _minimal_placements(rules: RuleSet, player: int) -> frozenset[tuple[int, int, int]]:
    """The placements that decide a win: one that holds whenever another does adds nothing."""
    pls = {(pl.own, pl.other, pl.empty) for _, pl in rules.placements[player]}

    def implied_by(a: tuple[int, int, int], b: tuple[int, int, int]) -> bool:
        return all(x & y == x for x, y in zip(a, b))  # b's cells include a's: b holding makes a hold

    return frozenset(a for a in pls if not any(b != a and implied_by(b, a) for b in pls))


@lru_cache(maxsize=1)
def _classic_placements() -> frozenset[tuple[int, int, int]]:
    return _minimal_placements(standard(), YELLOW)


def is_classic(rules: RuleSet) -> bool:
    """Whether ``rules`` mean the classic game (same wins and no way to lose, however the
    conditions are written)."""
    if (rules.rows, rules.columns) != (6, 7) or any(rules.loss_placements[p] for p in (YELLOW, RED)):
        return False
    classic = _classic_placements()
    return all(_minimal_placements(rules, p) == classic for p in (YELLOW, RED))


@lru_cache(maxsize=1)
def shared_solver() -> ClassicSolver:
    """One classic solver per process, shared by every classic engine (positions mean the
    same to all of them), loaded before any clock starts."""
    solver = ClassicSolver(CLASSIC_TT)
    solver.best("3", until=time.perf_counter() + 0.01)  # compiles or loads the cached code
    return solver


def book_move(book: OpeningBook, pos: Position) -> Solved | None:
    """The book's value and move for ``pos``, or None where the book has no playable move."""
    entry = book.lookup_bits(pos.mine, pos.mine | pos.theirs)
    return entry if entry is not None and entry.column in pos.legal else None


class ClassicProver:
    """The classic solver asked the general search's questions (:meth:`Searcher.solve_wdl`,
    :meth:`Searcher.loses`, :meth:`Searcher.winning_replies`), to that search's deadline, its
    nodes counted as that search's."""

    def __init__(self, solver: ClassicSolver, search: Searcher) -> None:
        self.solver, self.search = solver, search

    def clear(self) -> None:
        self.solver.clear()

    def solve_wdl(self, pos: Position) -> Solved | None:
        return self._run(self.solver.best_position, pos)

    def loses(self, pos: Position, column: int) -> bool | None:
        return self._run(self.solver.move_loses, pos, column)

    def winning_replies(self, pos: Position, column: int,
                        replies: list[int] | None = None) -> tuple[int, int] | None:
        return self._run(self.solver.winning_replies, pos, column, replies)

    def _run(self, method: Any, pos: Position, *args: Any) -> Any:
        before = int(self.solver.cnt[0])
        result = method(pos.mine, pos.mine | pos.theirs, pos.chips, *args, until=self.search.phase_deadline)
        self.search.count(int(self.solver.cnt[0]) - before)
        return result
