"""The classic-game solver behind the opening book, the book itself, and its use at level perfect."""
from __future__ import annotations

import json
import random
import time

import pytest

from c4drake.game.board import RED, YELLOW, Board, BoardError
from c4drake.game.rules import STANDARD, RuleSet, bitboards, play_outcome, standard
from c4drake.search.book import BOOK_PATH, OpeningBook, canonical, default_book, mirror, position
from c4drake.search.classic import is_classic
from c4drake.search.classic_solver import ClassicSolver
from c4drake.search.engine import Engine
from c4drake.search.reference import random_positions, variant
from c4drake.search.results import Solved
from tools.build_opening_book import targets


@pytest.fixture(scope="module")
def solver() -> ClassicSolver:
    return ClassicSolver(tt_size=1_000_003)  # 9 MB: the default 600 MB is for building the book


def _unfinished_sequences(count: int, rng: random.Random) -> list[str]:
    out: list[str] = []
    while len(out) < count:
        seq: list[int] = []
        for _ in range(rng.choice((14, 16, 18, 20))):
            seq.append(rng.choice([c for c in range(7) if seq.count(c) < 6]))
        try:
            over = play_outcome(standard(), seq)[1] is not None
        except BoardError:  # won before the last move
            over = True
        if not over:
            out.append("".join(map(str, seq)))
    return out


def test_solver_agrees_with_the_engine_on_mid_game_positions(solver):
    """The engine's exact values are checked against a plain reference search elsewhere."""
    eng = Engine(standard())
    values = set()
    for seq in _unfinished_sequences(30, random.Random(7)):
        board = Board.from_moves(seq)
        truth = eng.solve(board, board.to_move(), time_limit=60.0)
        assert truth.exact
        solved = solver.best(seq)
        value, column = solved.value, solved.column
        assert value == truth.value, seq
        if value >= 0:  # the column it names keeps the value (the engine lists only the fastest wins)
            child = board.copy()
            child.drop(column, board.to_move())
            if standard().outcome_after_move(child) is None:
                assert eng.solve(child, child.to_move(), time_limit=60.0).value == -value, seq
            else:
                assert value == 1, seq
        values.add(value)
    assert values == {-1, 0, 1}  # the sample covers all three outcomes


def test_solver_sees_wins_and_full_columns(solver):
    assert solver.best("010101") == Solved(1, 0)  # yellow's column of three
    with pytest.raises(ValueError, match="full"):
        solver.position("0000000")
    with pytest.raises(ValueError, match="over"):
        solver.best("0101010")


def test_solver_checks_one_move_and_stops_on_time(solver):
    """The check perfect runs on its move in the classic game, and the deadline it keeps."""
    cur, mask, n = solver.position("34443")
    assert solver.move_loses(cur, mask, n, 4) is True  # deep searches prefer 4 (see test_engine)
    assert solver.move_loses(cur, mask, n, 3) is False
    assert solver.move_loses(*solver.position("01010"), 2) is True  # yellow's column is left open
    t = time.perf_counter()
    assert solver.best("33", until=t + 0.05) is None
    assert time.perf_counter() - t < 0.5


def test_bitboards_match_the_rules_layout_and_mirror():
    board = Board.from_moves("3340")
    yellow, red = bitboards(board)
    cur, mask = position("3340")
    assert (cur, mask) == (yellow, yellow | red)  # four chips: yellow is to move
    m_cur, m_mask = position("3326")
    assert (mirror(cur), mirror(mask)) == (m_cur, m_mask)
    assert canonical("3340") == canonical("3326")


def test_classic_rules_are_recognised_by_meaning():
    assert is_classic(standard())
    redundant = json.loads(json.dumps(STANDARD))
    redundant["conditions"].append({"name": "five", "winners": [1, 2], "anchors": "any",
                                    "cells": [[0, c, "own"] for c in range(5)]})
    assert is_classic(RuleSet.from_dict(redundant))  # five in a row holds only where four do
    fewer = json.loads(json.dumps(STANDARD))
    fewer["conditions"] = fewer["conditions"][:3]
    assert not is_classic(RuleSet.from_dict(fewer))
    assert not is_classic(variant("standard", 5, 4))
    assert not is_classic(variant("capped"))


def test_the_shipped_book_covers_the_first_two_robot_moves_and_its_own_lines():
    book = OpeningBook.load(BOOK_PATH)
    assert targets(book, 6) == []  # every position after two and three chips, the book's lines to six
    for moves, entry in book.entries.items():
        value, column = entry.value, entry.column
        board, outcome = play_outcome(standard(), [int(c) for c in moves])
        assert outcome is None and sum(board.heights) == len(moves)
        assert value in (-1, 0, 1)
        assert column is not None and board.can_drop(column)


def test_the_book_agrees_with_the_positions_below_it():
    """A book value must be the minimax of its children's book values where all are in it,
    and the book's column must be a child that gives that value."""
    book = default_book()
    checked = 0
    for moves, entry in book.entries.items():
        value, column = entry.value, entry.column
        children = {c: book.lookup_bits(*position(moves + str(c))) for c in range(7) if moves.count(str(c)) < 6}
        if any(e is None for e in children.values()):
            continue
        assert value == max(-e.value for e in children.values()), moves
        assert value < 0 or -children[column].value == value, moves
        checked += 1
    assert checked >= 25  # at least every position after two chips


def test_the_book_knows_the_two_openings_perfect_lost():
    """Both were proven by the engine's own win/draw/loss solve (112 s and 142 s):
    after 533 red draws only with 3; after 6113 yellow draws only with 4."""
    book = default_book()
    assert book.lookup(Board.from_moves("533"), RED) == Solved(0, 3)
    assert book.lookup(Board.from_moves("6113"), YELLOW) == Solved(0, 4)
    assert book.lookup(Board.from_moves("133"), RED) == Solved(0, 3)  # the mirror image of 533


def test_perfect_plays_from_the_book_and_only_for_the_classic_game():
    eng = Engine(standard())
    choice = eng.choose(Board.from_moves("6113"), YELLOW, level="perfect", time_limit=2.0)
    assert (choice.column, choice.value, choice.exact, choice.nodes) == (4, 0, True, 0)
    assert eng.choose(Board.from_moves("6113"), YELLOW, level=5, time_limit=0.3).nodes > 0
    capped = Engine(variant("capped"))
    assert capped.book is None
    board, player = random_positions(variant("capped"), 1, 3, 1)[0]
    assert capped.choose(board, player, level="perfect", time_limit=0.3).nodes > 0


def test_book_round_trip_and_format_check(tmp_path):
    book = OpeningBook({"33": Solved(1, 3), "00": Solved(-1, 2)})
    path = tmp_path / "book.json"
    book.save(path)
    again = OpeningBook.load(path)
    assert again.entries == book.entries
    assert again.lookup(Board.from_moves("66"), YELLOW) == Solved(-1, 4)  # mirror of 00
    path.write_text(json.dumps({"format": "other/1", "entries": {}}))
    with pytest.raises(ValueError, match="not an opening book"):
        OpeningBook.load(path)
