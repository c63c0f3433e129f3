"""What ``analyze`` says of a position: its exact value where the search reaches it.

The plies to the end need the exact score; where that is out of reach in the
time given, the value alone may not be (take-even's proof, a forced win by
threats, the win/draw/loss solve), and where nothing is proved a heuristic
search still names a move, marked not exact.
"""
from __future__ import annotations

import time
from dataclasses import asdict, dataclass
from typing import Any

from c4drake.game.board import Board
from c4drake.search.delayed import DelayedTakeEven
from c4drake.search.searcher import Searcher


@dataclass
class Analysis:
    """Result of :meth:`Engine.solve`; ``to_dict`` is the `analyze --json` output. ``exact``:
    the value is proved; then ``plies`` (when the search found them too) are the moves to the
    end with best play and ``best_moves`` every best move, else ``best_moves`` is one move
    that keeps the value. Not exact: ``best_moves`` is a heuristic search's one move."""

    value: int | None
    plies: int | None
    exact: bool
    best_moves: list[int]
    depth: int
    nodes: int
    seconds: float

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def analyze(s: Searcher, delayed: DelayedTakeEven | None, board: Board, player: int,
            time_limit: float = 10.0) -> Analysis:
    """Exact value, plies and every best move if the end is reached in time; otherwise the
    value alone where a proof reaches it, else the deepest heuristic search's best move
    (``exact`` False). ``s`` is the engine's search, ``delayed`` its delayed take-even, where
    the rules are of take-even's kind."""
    pos = s.position(board, player)
    t0 = s.start(time_limit)

    def proved(value: int, best: list[int]) -> Analysis:  # the value alone, without the plies
        return Analysis(value, None, True, best, s.cells - pos.chips, s.nodes, round(time.perf_counter() - t0, 4))

    s.resume(t0 + 0.7 * time_limit)
    score = s.solve_exact(pos)
    best = s.exact_best_moves(pos, score) if score is not None else None
    if score is not None and best is not None:
        ending = s.ending(score, pos.chips)
        return Analysis(ending.value, ending.plies, True, sorted(best), s.cells - pos.chips, s.nodes,
                        round(time.perf_counter() - t0, 4))
    # the plies are out of reach; the value alone may not be: take-even's proof, a forced
    # win by threats beyond any full-width search, or the win/draw/loss solve (the table
    # keeps what the bisection found)
    by_take_even = delayed.solve(board, player, t0 + 0.8 * time_limit, replies=True) if delayed is not None else None
    if by_take_even is not None:
        return proved(by_take_even.value, [by_take_even.column])
    s.resume(t0 + 0.85 * time_limit)
    column = s.threat_win(pos)
    if column is not None:
        return proved(1, [column])
    s.resume(t0 + 0.95 * time_limit)
    wdl = s.solve_wdl(pos)
    if wdl is not None:
        return proved(wdl.value, [wdl.column])
    nodes = s.nodes
    # nothing proved; the rest of the limit names a move by heuristic search
    s.resume(s.deadline)
    found = s.deepen(pos, s.cells)
    ending = s.ending(found.score, pos.chips) if found.exact else None
    return Analysis(ending.value if ending else None, ending.plies if ending else None, found.exact,
                    [found.column], found.depth, nodes + s.nodes, round(time.perf_counter() - t0, 4))
