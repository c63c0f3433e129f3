"""Proofs a few moves deeper than one proof reaches: how a match counts forced losses.

A lost game counts as forced when the engine proves the position after the
opening lost (:mod:`c4drake.experiments.matches`). :meth:`Engine.prove` spends
its whole limit on the root, where its strongest tools (take-even, the threat
search) may need the position a move or two on: under a diagonal of three for
yellow alone, 60 s of proof settle nothing after the opening "34", but after
yellow's 4 red is proved lost in under 5 s; after "01" every red reply to
yellow's 1 is proved within 13 s. So where the root's proof fails, the
positions one move on are proved, each on a short slice, then those two moves
on on a longer one; a position's value is the best of its moves' (the winner
needs one move proved, the loser every one). The engine's own choice is the
likeliest winning move, and the one move a won position needs: its slice is
``FIRST_FACTOR`` times as long (after "25" yellow's 2, the engine's choice,
takes 9.7 s to prove won, past the 5 s every move gets).
"""
from __future__ import annotations

import time

from c4drake.game.board import Board, other
from c4drake.search.engine import Engine

ROOT_SHARE = 0.2  # of the limit, for the proof of the position itself
LEAF_LIMITS = (5.0, 15.0)  # seconds at most for the proof of one position one, then two moves on
FIRST_FACTOR = 3.0  # at the last ply, the slice after the engine's own choice, in the others' slices


def prove_deeper(engine: Engine, board: Board, player: int, time_limit: float) -> int | None:
    """The value (+1 win, 0 draw, -1 loss) of ``board`` for ``player`` to move, proved by
    :meth:`Engine.prove` at the root on ``ROOT_SHARE`` of the limit, else from the values of
    the positions one and then two moves on (``LEAF_LIMITS``); None if the proofs did not
    settle it by ``time_limit``. The engine's own choice is proved first, and on a longer
    slice: it is the likeliest win."""
    deadline = time.perf_counter() + time_limit
    proved = engine.prove(board, player, ROOT_SHARE * time_limit)
    if proved is not None:
        return proved.value
    known: dict[Board, int] = {}  # what a shorter pass proved, by position (however it was reached)
    for plies, leaf in enumerate(LEAF_LIMITS, start=1):
        value = _value(engine, board.copy(), player, plies, deadline, leaf, known)
        if value is not None:
            return value
    return None


def _value(engine: Engine, board: Board, player: int, plies: int, deadline: float, leaf: float,
           known: dict[Board, int]) -> int | None:
    """The value for ``player`` from the proofs ``plies`` moves on (0: this position's own)."""
    if board in known:
        return known[board]
    left = deadline - time.perf_counter()
    if left <= 0:
        return None
    if plies == 0:
        proved = engine.prove(board, player, min(leaf, left))
        value = None if proved is None else proved.value
    else:
        value = _from_moves(engine, board, player, plies, deadline, leaf, known)
    if value is not None:
        known[board.copy()] = value  # a copy: the board itself is played on
    return value


def _from_moves(engine: Engine, board: Board, player: int, plies: int, deadline: float, leaf: float,
                known: dict[Board, int]) -> int | None:
    first = engine.choose(board, player, level=5, time_limit=min(0.5, max(deadline - time.perf_counter(), 0.01)))
    values: list[int | None] = []
    for column in [first.column] + [c for c in board.legal_moves() if c != first.column]:
        board.drop(column, player)
        outcome = engine.rules.outcome_after_move(board)
        if outcome is not None:
            value: int | None = 0 if outcome == 0 else (1 if outcome == player else -1)  # the winner, or 0: a draw
        else:
            slice_ = leaf * FIRST_FACTOR if plies == 1 and column == first.column else leaf
            reply = _value(engine, board, other(player), plies - 1, deadline, slice_, known)
            value = None if reply is None else -reply
        board.undo()
        if value == 1:
            return 1
        values.append(value)
    return None if None in values else max(v for v in values if v is not None)
