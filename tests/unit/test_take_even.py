"""Take-even (the second player's strategy): its proofs, in misère games and in games of ways to
win without empty cells, agree with plain minimax, and so do the search's take-even bounds."""
from __future__ import annotations

import random
import time

import pytest

from c4drake.game.board import RED, YELLOW, Board, other
from c4drake.game.rules import Condition, RuleSet
from c4drake.search import take_even
from c4drake.search.delayed import DelayedTakeEven
from c4drake.search.engine import Engine
from c4drake.search.reference import reference_solve, variant


def delayed(rules: RuleSet, pure: bool = False) -> DelayedTakeEven:
    """A fresh delayed take-even search for ``rules`` (nothing proved yet)."""
    searcher = Engine(rules, pure=pure).delayed
    assert searcher is not None
    return searcher


def take_even_games(rules: RuleSet, count: int, empty_at_most: int, seed: int) -> list[tuple[Board, int]]:
    """Unfinished positions of random games in which the second player mostly answers on top of
    the first (so many have every column even), with at most ``empty_at_most`` empty cells."""
    rng = random.Random(seed)
    out: list[tuple[Board, int]] = []
    while len(out) < count:
        board, player = rules.new_board(), YELLOW
        while True:
            last = board.history[-1][1] if board.history else None
            answer = player == RED and last is not None and board.can_drop(last) and rng.random() < 0.85
            board.drop(last if answer else rng.choice(board.legal_moves()), player)
            if rules.outcome_after_move(board) is not None:
                break
            player = other(player)
            if board.rows * board.columns - sum(board.heights) <= empty_at_most:
                out.append((board.copy(), player))
                break
    return out


def even_positions(rules: RuleSet, count: int, empty_at_most: int, seed: int) -> list[Board]:
    """Positions of random games with every column even and at most ``empty_at_most`` empty
    cells (yellow to move): where take-even's final board is fixed."""
    rng = random.Random(seed)
    out: list[Board] = []
    while len(out) < count:
        board, player = rules.new_board(), YELLOW
        while board.legal_moves() and len(out) < count:
            board.drop(rng.choice(board.legal_moves()), player)
            if rules.outcome_after_move(board) is not None:
                break
            player = other(player)
            empty = board.rows * board.columns - sum(board.heights)
            if empty <= empty_at_most and not any(h % 2 for h in board.heights):
                out.append(board.copy())
    return out


def test_the_empty_misere_board_is_lost_for_the_first_player_and_mixed_rules_are_not_its_kind() -> None:
    misere = variant("misere")
    assert take_even.loses_to_take_even(misere, Board(), YELLOW) is True  # Steele & Larremore: a second-player win
    assert take_even.loses_to_take_even(misere, Board.from_moves([3]), RED) is None  # a column is odd
    assert take_even.solve(misere, Board.from_moves([3]), RED).value == 1  # red answers on top: column 3
    assert take_even.solve(misere, Board.from_moves([3]), RED).column == 3
    assert not take_even.applies(variant("mixed")) and not take_even.applies(variant("gap"))  # wins and losses; empty cells
    assert not take_even.applies(variant("misere", 5, 4))  # an odd number of rows: a column's last cell is unanswered
    gap = Engine(variant("gap"))
    assert gap.delayed is None
    with pytest.raises(ValueError, match="take-even's kind"):
        DelayedTakeEven(gap.rules, gap.compiled)
    assert take_even.applies(variant("standard")) and take_even.solve(variant("standard"), Board(), YELLOW) is None
    small = variant("misere", 4, 5)
    drawn = Board.from_moves([4, 3, 3, 3, 3, 4, 2, 2], 4, 5)  # every column even, and a draw
    assert reference_solve(small, drawn, YELLOW)[0] == 0 and take_even.loses_to_take_even(small, drawn, YELLOW) is False
    proved = Engine(misere).prove(Board.from_moves([2, 2]), YELLOW, time_limit=1.0)
    assert proved is not None and proved.value == -1


def test_every_take_even_proof_is_the_value_minimax_gives() -> None:
    fired = {True: 0, False: 0}
    for rows, columns, empty, count in ((4, 5, 12, 40), (6, 7, 12, 12)):
        rules = variant("misere", rows, columns)
        for board, player in take_even_games(rules, count, empty, seed=rows):
            value = reference_solve(rules, board, player)[0]
            check = take_even.loses_to_take_even(rules, board, player)
            if check is not None:
                fired[check] += 1
                assert not check or value == -1, board.to_text()
            solved = take_even.solve(rules, board, player)
            if solved is not None:
                assert solved.value == value, board.to_text()
                if solved.value == 1:  # the named column keeps the win
                    board.drop(solved.column, player)
                    after = rules.outcome_after_move(board)
                    assert after == player or reference_solve(rules, board, other(player))[0] == -1
    assert fired[True] >= 10, fired


def test_under_ways_to_win_take_even_proves_what_minimax_gives() -> None:
    fired = 0
    for name, rows, columns, empty, count in (("between", 4, 5, 14, 60), ("capped", 4, 5, 14, 60),
                                              ("between", 6, 5, 14, 30)):
        rules = variant(name, rows, columns)
        for board in even_positions(rules, count, empty, rows + len(name)):
            value = reference_solve(rules, board, YELLOW)[0]
            if take_even.loses_to_take_even(rules, board, YELLOW):
                fired += 1
                assert value == -1, board.to_text()
            solved = take_even.solve(rules, board, YELLOW)
            if solved is not None:
                assert solved.value == value, board.to_text()
    assert fired >= 10, fired


def test_the_first_player_cannot_win_when_every_row_ends_of_one_colour() -> None:
    yrry = RuleSet([Condition("yrry", ((0, 0, "own"), (0, 1, "other"), (0, 2, "other"), (0, 3, "own")))])
    compiled = Engine(yrry).compiled
    assert compiled.kernel.take_even_bound(compiled.tables, 0, 0, 0) == 0  # the empty board: yellow cannot win
    standard = Engine(variant("standard")).compiled
    assert standard.kernel.take_even_bound(standard.tables, 0, 0, 0) == 2  # rows of one colour win there
    between = variant("between", 4, 5)  # own, other, own in a row: take-even leaves rows of one colour
    assert Engine(between).solve(Board(rows=4, columns=5), YELLOW, time_limit=60).value <= 0
    assert reference_solve(between, Board.from_moves([2, 2, 1, 1], 4, 5), YELLOW)[0] <= 0


def test_delayed_take_even_proves_what_minimax_gives() -> None:
    """Where red did not answer on top, plain take-even proves nothing; answering in the other
    odd column later proves more, and every value agrees with minimax."""
    fired = 0
    for name, rows, columns, empty, count in (("misere", 4, 5, 13, 80), ("misere", 6, 5, 12, 20),
                                              ("between", 4, 5, 13, 60)):
        rules = variant(name, rows, columns)
        search = delayed(rules)
        for board, player in take_even_games(rules, count, empty, seed=rows + columns + len(name)):
            if take_even.solve(rules, board, player) is not None:
                continue
            solved = search.solve(board, player, time.perf_counter() + 10)
            if solved is None:
                continue
            fired += 1
            assert solved.value == reference_solve(rules, board, player)[0], board.to_text()
            if solved.value == 1:  # the named column keeps the win
                board.drop(solved.column, player)
                after = rules.outcome_after_move(board)
                assert after == player or reference_solve(rules, board, other(player))[0] == -1
    assert fired >= 10, fired


def test_a_move_delayed_take_even_refutes_loses() -> None:
    """The check of a move lets the reply be any column with the free move still to come:
    every move it refutes is lost by minimax, and it refutes more than the same proof of the
    position after the move, where a reply into an even column spends the free move."""
    refuted = beyond = 0
    for name, rows, columns, empty, count in (("misere", 4, 5, 13, 40), ("between", 4, 5, 13, 40)):
        rules = variant(name, rows, columns)
        search = delayed(rules)
        for board, player in take_even_games(rules, count, empty, seed=rows * columns + len(name)):
            for column in board.legal_moves():
                if not search.refutes(board, player, column, time.perf_counter() + 10):
                    continue
                refuted += 1
                after = board.copy()
                after.drop(column, player)
                if rules.outcome_after_move(after) is not None:  # the move loses on the spot
                    assert rules.outcome_after_move(after) == other(player), (board.to_text(), column)
                    continue
                assert reference_solve(rules, after, other(player))[0] == 1, (board.to_text(), column)
                proved = delayed(rules).solve(after, other(player), time.perf_counter() + 10, losses=False)
                beyond += proved is None
    assert refuted >= 20 and beyond >= 1, (refuted, beyond)
    yrry = RuleSet([Condition("yrry", ((0, 0, "own"), (0, 1, "other"), (0, 2, "other"), (0, 3, "own")))])
    board = Board.from_moves("6306031641")  # from a lost match: yellow played 0
    assert delayed(yrry).refutes(board, YELLOW, 0, time.perf_counter() + 30)
    board.drop(0, YELLOW)
    assert delayed(yrry).solve(board, RED, time.perf_counter() + 30) is None


def test_a_position_whose_every_move_is_refuted_is_lost() -> None:
    """With ``replies`` a loss is also proved where every move is refuted: each such loss is
    minimax's, and it proves what the proof with the free moves counted from the position
    cannot (red after "122" under a diagonal of three for yellow, from a lost match)."""
    lost = 0
    for name, rows, columns, empty, count in (("misere", 4, 5, 14, 40), ("between", 4, 5, 14, 40)):
        rules = variant(name, rows, columns)
        for board, player in take_even_games(rules, count, empty, seed=rows + columns * len(name)):
            proved = delayed(rules).solve(board, player, time.perf_counter() + 10, replies=True)
            if proved is not None and proved.value == -1:
                lost += 1
                assert reference_solve(rules, board, player)[0] == -1, board.to_text()
    assert lost >= 10, lost
    diagonal = RuleSet([Condition("y-diag3", ((0, 0, "own"), (1, 1, "own"), (2, 2, "own")), "any", (YELLOW,))])
    board = Board.from_moves("122")
    assert delayed(diagonal).solve(board, RED, time.perf_counter() + 30) is None
    proved = delayed(diagonal).solve(board, RED, time.perf_counter() + 30, replies=True)
    assert proved is not None and proved.value == -1


def test_delayed_take_even_proves_misere_after_two_chips_in_two_columns() -> None:
    misere = variant("misere")
    opened = Board.from_moves([3, 5])
    assert take_even.solve(misere, opened, YELLOW) is None  # no column pair to answer on top of
    soon = time.perf_counter() + 30
    assert delayed(misere).loss(opened, YELLOW, YELLOW, time.perf_counter() - 1) is None  # out of time
    search = delayed(misere)
    assert search.loss(opened, YELLOW, YELLOW, soon) is True
    assert search.solve(opened, YELLOW, soon).value == -1
    after = Board.from_moves([3, 5, 0])
    won = search.solve(after, RED, soon)
    assert won.value == 1 and after.heights[won.column] % 2 == 1  # red's answer fills an odd column
    proved = Engine(misere).prove(opened, YELLOW, time_limit=30)
    assert proved is not None and proved.value == -1
    later = Board.from_moves([1, 6])  # red must first play one move of its own choice
    assert search.loss(later, YELLOW, YELLOW, soon) is False
    assert search.loss(later, YELLOW, YELLOW, soon, free=1) is True
    assert delayed(misere).solve(later, YELLOW, soon).value == -1


def test_what_delayed_take_even_proved_serves_a_later_call() -> None:
    """With the memos of an earlier proof, the same position is answered again with no time
    left (out of time without them), and so is the position one move on."""
    misere = variant("misere")
    opened = Board.from_moves([3, 5])
    search = delayed(misere)
    assert search.solve(opened, YELLOW, time.perf_counter() + 30).value == -1
    assert search.positions > 0
    past = time.perf_counter() - 1
    assert delayed(misere).solve(opened, YELLOW, past) is None
    assert search.solve(opened, YELLOW, past).value == -1
    after = Board.from_moves([3, 5, 0])
    assert delayed(misere).solve(after, RED, past) is None
    won = search.solve(after, RED, past)
    assert won is not None and won.value == 1
    search.clear()
    assert search.solve(opened, YELLOW, past) is None  # forgotten


def test_a_side_that_cannot_lose_is_never_searched_for_a_loss() -> None:
    """Under a diagonal of three for yellow alone red cannot win, so delayed take-even answers
    at once that yellow is not lost, even with no time left, and proves red's losses as before."""
    diag3 = RuleSet([Condition("y-diag3", ((0, 0, "own"), (1, 1, "own"), (2, 2, "own")), "any", (YELLOW,))])
    board = Board.from_moves("011110")
    assert not take_even.can_lose(diag3, YELLOW) and take_even.can_lose(diag3, RED)
    search = delayed(diag3)
    assert search.loss(board, YELLOW, YELLOW, time.perf_counter() - 1) is False
    assert search.loss(board, RED, YELLOW, time.perf_counter() - 1, free=2) is None  # out of time
    assert search.loss(board, RED, YELLOW, time.perf_counter() + 30, free=2) is True
    assert all(take_even.can_lose(variant("misere"), player) for player in (YELLOW, RED))


def test_the_compiled_search_proves_what_its_pure_python_copy_proves() -> None:
    """The kernel's delayed take-even and the same file run as plain Python agree, position by
    position, for either loser and with or without a free move."""
    rules = variant("misere", 4, 5)
    compiled, pure = delayed(rules), delayed(rules, pure=True)
    compared = 0
    for board, player in take_even_games(rules, 30, 12, seed=11):
        for loser in (YELLOW, RED):
            for free in (0, 1):
                soon = time.perf_counter() + 10
                fast, slow = compiled.loss(board, loser, player, soon, free), pure.loss(board, loser, player, soon, free)
                if fast is not None and slow is not None:
                    compared += 1
                    assert fast == slow, (board.to_text(), loser, free)
    assert compared >= 100, compared
