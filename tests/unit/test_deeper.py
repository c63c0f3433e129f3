"""Proofs a move or two deeper (how matches count forced losses) against plain minimax."""
from __future__ import annotations

import time

from c4drake.search.deeper import _value, prove_deeper
from c4drake.search.engine import Engine
from c4drake.search.reference import random_positions, reference_solve, variant


def test_values_from_the_moves_one_and_two_on_are_the_minimax_values() -> None:
    """Each position is valued from its moves' proofs (plies 1 and 2, the root's own proof left
    out), and by the whole of prove_deeper; every value found is the reference's."""
    found = 0
    for name, rows, columns, played in (("standard", 4, 5, 8), ("misere", 4, 5, 7), ("mixed", 4, 5, 8)):
        rules = variant(name, rows, columns)
        engine = Engine(rules)
        for board, player in random_positions(rules, 4, played, 11):
            expected = reference_solve(rules, board, player)[0]
            moves = [c for _, c in board.history]
            for plies in (1, 2):
                value = _value(engine, board.copy(), player, plies, time.perf_counter() + 30, 5.0, {})
                found += value is not None
                assert value in (None, expected), (name, board.to_text(), plies)
            assert prove_deeper(engine, board, player, 30) == expected, (name, board.to_text())
            assert [c for _, c in board.history] == moves  # the proofs play on copies
    assert found >= 16, found
