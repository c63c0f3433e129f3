"""A proven draw played for the opponent's mistakes: the move keeps the draw (by the plain
reference search) and the replies a two-ply look ahead likes best lose after it."""
from __future__ import annotations

import time

import pytest

from c4drake.game.board import Board, other
from c4drake.game.rules import RuleSet
from c4drake.search import traps
from c4drake.search.engine import Engine
from c4drake.search.reference import random_positions, reference_solve, variant


def _after(board: Board, column: int, player: int) -> Board:
    board = board.copy()
    board.drop(column, player)
    return board


def _robot_wins_after(rules: RuleSet, board: Board, player: int, reply: int) -> bool:
    """Whether ``player``, to move on ``board`` after the opponent's ``reply``, wins by reference."""
    after = _after(board, reply, other(player))
    outcome = rules.outcome_after_move(after)
    if outcome is not None:
        return outcome == player
    return reference_solve(rules, after, player)[0] == 1


def _trap_shares(engine: Engine, rules: RuleSet, board: Board, player: int) -> dict[int, float]:
    """For every move that keeps the draw (by reference), the share of its natural replies
    after which ``player`` wins (by reference)."""
    s = engine.search
    pos = s.position(board, player)
    s.start(60.0)
    shares = {}
    for c in pos.legal:
        after = _after(board, c, player)
        if rules.outcome_after_move(after) is not None or reference_solve(rules, after, other(player))[0] != 0:
            continue
        replies = traps.natural_replies(s, pos, c)
        assert replies
        shares[c] = sum(_robot_wins_after(rules, after, player, r) for r in replies) / len(replies)
    return shares


@pytest.mark.parametrize("name", ["standard", "mixed", "misere"])
def test_a_drawn_position_is_played_for_the_trap_that_catches_most_natural_replies(name):
    rules = variant(name, 5, 4)
    engine = Engine(rules)
    draws = trapped = 0
    for board, player in random_positions(rules, 40, 6, 3):
        if reference_solve(rules, board, player)[0] != 0:
            continue
        draws += 1
        shares = _trap_shares(engine, rules, board, player)
        s = engine.search
        pos = s.position(board, player)
        s.start(60.0)
        column = traps.drawing_trap(s, pos)
        if max(shares.values()) == 0:
            assert column is None, (board.history, column)
            continue
        trapped += 1
        assert column in shares and shares[column] == max(shares.values()), (board.history, column, shares)
    assert draws >= 5
    assert trapped >= 1 or name == "misere"


def test_perfect_sets_the_trap_in_a_proven_draw_and_level_5_keeps_the_draw():
    """After "123222" on 5 x 4 (a draw by reference) every move but one lets the natural
    replies hold the draw; after column 1 the best-liked reply, 1, loses."""
    rules = variant("standard", 5, 4)
    board = Board.from_moves("123222", rules.rows, rules.columns)
    player = board.to_move()
    assert reference_solve(rules, board, player)[0] == 0
    shares = _trap_shares(Engine(rules), rules, board, player)
    assert [c for c, share in shares.items() if share > 0] == [1]
    perfect = Engine(rules).choose(board, player, level="perfect", time_limit=2.0)
    assert (perfect.column, perfect.proof) == (1, "draw")
    level_5 = Engine(rules).choose(board, player, level=5, time_limit=2.0)
    assert level_5.proof == "draw" and level_5.column in shares


def test_out_of_time_the_search_for_a_trap_gives_no_move_rather_than_an_unproved_one():
    rules = variant("standard", 5, 4)
    board = Board.from_moves("123222", rules.rows, rules.columns)
    engine = Engine(rules)
    s = engine.search
    pos = s.position(board, board.to_move())
    s.start(60.0)
    s.resume(time.perf_counter())  # the phase is over before it starts
    assert traps.drawing_trap(s, pos) is None
    s.resume(time.perf_counter() + 60.0)
    assert traps.drawing_trap(s, pos) == 1
