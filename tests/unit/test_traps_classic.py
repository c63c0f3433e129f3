"""A lost classic position played for the opponent's mistakes, with the classic solver
counting the opponent's winning replies (the general search is several times slower there)."""
from __future__ import annotations

import time

import pytest

from c4drake.game.board import Board
from c4drake.game.rules import standard
from c4drake.search import traps
from c4drake.search.engine import Engine

# a game `perfect` lost to `paper` as yellow after the opening "02" (lost for yellow by the book)
LOST_GAME = "022252241465664411010033"


@pytest.fixture(scope="module")
def classic() -> Engine:
    return Engine(standard())


def _position(engine: Engine, moves: str):
    board = Board.from_moves(moves)
    return engine.search.position(board, board.to_move())


@pytest.mark.parametrize("played", [14, 20])
def test_the_classic_solver_counts_winning_replies_as_the_general_search_does(classic, played):
    pos = _position(classic, LOST_GAME[:played])
    classic.search.start(120.0)
    for column in pos.legal:
        by_solver = classic.classic.winning_replies(pos, column)
        assert by_solver is not None and by_solver == classic.search.winning_replies(pos, column), column


def test_a_lost_classic_position_sets_the_opponent_a_trap_where_there_is_one(classic):
    """After "02225224" every yellow move loses; after column 0 the reply a two-ply look
    ahead likes best (0) throws red's win away, after any other move the best-liked replies
    all keep it. `perfect` had played 1 here, after which all seven of red's replies win."""
    pos = _position(classic, LOST_GAME[:8])
    classic.search.start(120.0)
    natural = {c: traps.natural_replies(classic.search, pos, c) for c in pos.legal}
    kept = {c: classic.classic.winning_replies(pos, c, natural[c]) for c in pos.legal}
    assert natural[0] == [0] and kept[0] == (0, 1), kept
    assert all(wins == count for c, (wins, count) in kept.items() if c != 0), kept
    assert classic.classic.winning_replies(pos, 1) == (7, 7)
    assert traps.hardest_moves(classic.search, pos, classic.classic) == [0]


def test_without_a_trap_the_move_leaves_the_fewest_winning_replies(classic):
    """After "0222522414" no move sets a trap; after column 4 one red reply of seven keeps
    the win, after any other move five or six do. `perfect` had played 6 here."""
    pos = _position(classic, LOST_GAME[:10])
    classic.search.start(120.0)
    for c in pos.legal:
        natural = traps.natural_replies(classic.search, pos, c)
        assert classic.classic.winning_replies(pos, c, natural) == (len(natural), len(natural)), c
    counts = {c: classic.classic.winning_replies(pos, c) for c in pos.legal}
    assert counts[4] == (1, 7) and all(wins >= 5 for c, (wins, _) in counts.items() if c != 4), counts
    assert traps.hardest_moves(classic.search, pos, classic.classic) == [4]


def test_the_counts_stop_at_the_deadline(classic):
    pos = _position(classic, LOST_GAME[:8])  # 34 empty cells: counted, given the time
    classic.clear()
    classic.search.start(60.0)
    classic.search.resume(time.perf_counter() + 0.001)  # a count here takes a good part of a second
    assert classic.classic.winning_replies(pos, 3) is None
    assert traps.hardest_moves(classic.search, pos, classic.classic) == pos.legal
