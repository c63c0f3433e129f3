"""The engine's exact values, plies and best moves against a plain reference search.

Positions come from random play on small boards (5 x 4, 6 x 5, 4 x 5) and from
standard 6 x 7 games close to their end, for the standard rules and for
variants with an ``other`` cell, an explicit anchor list, an ``empty`` cell,
a one-sided winner list, and one that take-even's bounds cut (``between``).
"""
from __future__ import annotations

import random

import pytest

from c4drake.game.board import YELLOW, Board, other
from c4drake.game.rules import bitboards
from c4drake.search.engine import Engine
from c4drake.search.reference import VARIANTS, random_positions, reference_solve, variant
from c4drake.search.searcher import SCALE

CASES = [(name, 5, 4, 8, 7) for name in VARIANTS] + [
    ("standard", 6, 5, 6, 14), ("capped", 6, 5, 5, 14), ("corners", 4, 5, 6, 6), ("gap", 6, 5, 5, 14),
    ("between", 4, 5, 6, 6), ("between", 6, 5, 5, 12), ("misere", 4, 5, 6, 6), ("misere", 6, 5, 5, 12),
    ("standard", 6, 7, 8, 30)]


@pytest.mark.parametrize("name,rows,columns,count,played", CASES)
def test_exact_values_match_reference(name, rows, columns, count, played):
    rules = variant(name, rows, columns)
    engine = Engine(rules)
    for board, player in random_positions(rules, count, played, len(name) * 100 + rows * 10 + columns):
        analysis = engine.solve(board, player, time_limit=60)
        assert analysis.exact
        got = (analysis.value, analysis.plies, analysis.best_moves)
        assert got == reference_solve(rules, board, player), (name, board.history, player)


@pytest.mark.parametrize("name", VARIANTS)
def test_one_table_solves_every_position_along_a_game_as_the_reference_does(name):
    """The table is kept from move to move, as in a game: a position the last move's search to
    the end stored is asked again from a later root, for a depth of its own, and must be answered
    truly (and a search that ends on such entries must still count as one that saw the end)."""
    rules = variant(name, 5, 4)
    engine = Engine(rules)
    rng = random.Random(len(name))
    for _ in range(2):
        board, player = rules.new_board(), YELLOW
        while not board.history or (rules.outcome_after_move(board) is None and not board.is_full()):
            if len(board.history) >= 6:
                analysis = engine.solve(board, player, time_limit=60)
                got = (analysis.value, analysis.plies, analysis.best_moves)
                assert got == reference_solve(rules, board, player), (name, board.history, player)
                deepened = engine.search.deepen(engine.search.position(board, player), 3)
                if deepened.exact:
                    assert engine.search.ending(deepened.score, len(board.history)).value == analysis.value
            board.drop(rng.choice(board.legal_moves()), player)
            player = other(player)


def test_pure_kernel_agrees_with_compiled_kernel():
    rules = variant("capped", 5, 4)
    fast, slow = Engine(rules), Engine(rules, pure=True)
    assert slow.compiled.pure
    for board, player in random_positions(rules, 5, 8, 3):
        a, b = fast.solve(board, player, 60), slow.solve(board, player, 60)
        assert (a.value, a.plies, a.best_moves) == (b.value, b.plies, b.best_moves)


def _deepening(engine: Engine, board: Board, player: int, depth: int) -> tuple[int, int, int]:
    """(column, score, nodes) of an iterative deepening to ``depth``."""
    s = engine.search
    pos = s.position(board, player)
    s.start(600.0)
    found = s.deepen(pos, depth)
    return found.column, found.score, s.nodes


@pytest.mark.parametrize("name", ["mixed", "misere"])
def test_pure_kernel_deepens_as_the_compiled_kernel(name):
    """Short of the end the search orders moves by its history and scouts with null windows:
    both back ends must keep the same history, searching the same nodes to the same move."""
    rules = variant(name, 6, 5)
    fast, slow = Engine(rules), Engine(rules, pure=True)
    for board, player in random_positions(rules, 3, 6, 11):
        assert _deepening(fast, board, player, 6) == _deepening(slow, board, player, 6)


def test_a_cleared_engine_deepens_as_a_fresh_one():
    """clear() forgets the move history with the table (the opening book relies on
    deepening_move giving one board one move): after other searches, the same nodes again."""
    rules = variant("standard", 6, 7)
    used, fresh = Engine(rules), Engine(rules)
    positions = random_positions(rules, 4, 8, 21)
    for board, player in positions[1:]:
        _deepening(used, board, player, 9)
    used.clear()
    board, player = positions[0]
    assert _deepening(used, board, player, 9) == _deepening(fresh, board, player, 9)


def test_boards_too_big_for_one_word_use_the_pure_kernel():
    rules = variant("standard", 8, 8)  # 8 * 9 = 72 bits
    engine = Engine(rules)
    assert engine.compiled.pure
    board, player = random_positions(rules, 1, 54, 5)[0]
    analysis = engine.solve(board, player, 60)
    assert (analysis.value, analysis.plies, analysis.best_moves) == reference_solve(rules, board, player)
    assert engine.choose(rules.new_board(), YELLOW, level=3).column in range(8)


def _plain_depth2(engine: Engine, board: Board, player: int) -> dict[int, int]:
    """Depth-2 minimax with the engine's leaf heuristic and nothing else: the paper's robot."""
    rules, k, T = engine.rules, engine.compiled.kernel, engine.paper_tables

    cells = rules.rows * rules.columns

    def leaf(b: Board, p: int) -> int:
        y, r = bitboards(b)
        mine, theirs = (y, r) if p == YELLOW else (r, y)
        return int(k.evaluate(T, mine, theirs, 0 if p == YELLOW else 1))

    def after(b: Board, p: int, depth: int) -> int:
        """Value for p, who just moved, of the position on b."""
        n = sum(b.heights)
        res = rules.outcome_after_move(b)
        if res == p:
            return SCALE * (cells + 1 - n)
        if res == other(p):
            return -SCALE * (cells + 1 - n)
        if res == 0:
            return 0
        if depth == 0:
            return -leaf(b, other(p))
        best = None
        for c in b.legal_moves():
            b.drop(c, other(p))
            v = after(b, other(p), depth - 1)
            b.undo()
            best = v if best is None else max(best, v)
        return -best

    vals = {}
    for c in board.legal_moves():
        board.drop(c, player)
        vals[c] = after(board, player, 1)
        board.undo()
    return vals


@pytest.mark.parametrize("name", ["standard", "capped", "gap"])
def test_paper_level_is_plain_depth_two_minimax(name):
    rules = variant(name)
    engine = Engine(rules)
    for board, player in random_positions(rules, 8, 10, 11):
        vals = _plain_depth2(engine, board.copy(), player)
        top = max(vals.values())
        choice = engine.choose(board, player, level="paper")
        assert choice.score == top
        assert sorted(choice.best_moves) == sorted(c for c, v in vals.items() if v == top)
        assert choice.column in choice.best_moves


@pytest.mark.parametrize("name", ["standard", "capped", "gap"])
def test_perfect_keeps_the_value_of_the_position(name):
    rules = variant(name, 5, 4)
    engine = Engine(rules)
    for board, player in random_positions(rules, 8, 6, 21):
        value, _, _ = reference_solve(rules, board, player)
        choice = engine.choose(board, player, level="perfect", time_limit=5)
        assert choice.exact and choice.value == value
        if value >= 0:  # a win or draw must survive the move
            board.drop(choice.column, player)
            res = rules.outcome_after_move(board)
            after = {None: None, 0: 0}.get(res, 1 if res == player else -1)
            if after is None:
                after = -reference_solve(rules, board, other(player))[0]
            assert after == value, (name, board.history)
