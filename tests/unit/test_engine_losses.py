"""Ways to lose in the engine (misère and mixed rules), its explanations, and what its levels
say they proved."""
from __future__ import annotations

import json

import pytest

from c4drake import cli
from c4drake.game.board import RED, YELLOW, Board
from c4drake.game.rules import Condition, RuleSet, standard
from c4drake.search import take_even
from c4drake.search.classic import is_classic
from c4drake.search.engine import Engine
from c4drake.search.explain import verdict
from c4drake.search.reference import random_positions, reference_solve, variant
from c4drake.search.searcher import EngineError

ROW3 = ((0, 0, "own"), (0, 1, "own"), (0, 2, "own"))


@pytest.fixture(scope="module")
def misere() -> Engine:
    return Engine(variant("misere"))


def test_analyze_gives_the_reference_value_of_misere_and_mixed_endgames(tmp_path, capsys):
    for name, played in (("misere", 28), ("mixed", 26)):
        rules = variant(name)
        path = tmp_path / f"{name}.json"
        rules.save(path)
        for board, player in random_positions(rules, 2, played, 3):
            moves = "".join(str(c) for _, c in board.history)
            assert cli.main(["analyze", "--moves", moves, "--rules", str(path), "--json"]) == 0
            data = json.loads(capsys.readouterr().out)
            assert data["exact"] and (data["value"], data["plies"], data["best_moves"]) == \
                reference_solve(rules, board, player), (name, moves)


def test_misere_never_completes_its_own_line_when_another_move_is_safe(misere):
    board = Board.from_text([".......", ".......", ".......", ".......", "RRR....", "YYY...."])
    for level in ("paper", 1, 2, 3, 4, 5, "perfect"):
        choice = misere.choose(board, YELLOW, level=level, time_limit=0.3)
        assert choice.column != 3, level  # (0, 3) would complete yellow's losing row


def test_the_gentlest_level_blunders_but_never_completes_its_own_losing_line(misere):
    """Level 1 plays a random move now and then (30%); never the one that loses on the spot."""
    board = Board.from_text([".......", ".......", ".......", ".......", "RRR....", "YYY...."])
    picked = {misere.choose(board, YELLOW, level=1, time_limit=0.3, rng=seed).column for seed in range(200)}
    assert 3 not in picked and len(picked) >= 3, picked  # it still blunders elsewhere


def test_strong_levels_play_and_say_what_take_even_proves(misere):
    """Misère is a second-player win: after yellow's first chip, red's answer on top of it
    wins (take-even), and with both chips in one column yellow is lost whatever it plays."""
    for level in (5, "perfect"):
        red = misere.choose(Board.from_moves("3"), RED, level=level, time_limit=0.3)
        assert (red.column, red.value, red.exact) == (3, 1, True), level
        assert red.proof == "win"
        yellow = misere.choose(Board.from_moves("33"), YELLOW, level=level, time_limit=0.3)
        assert (yellow.value, yellow.exact, yellow.proof) == (-1, True, "loss"), level
    analysis = misere.solve(Board.from_moves("33"), YELLOW, time_limit=0.3)
    assert (analysis.value, analysis.exact, analysis.plies) == (-1, True, None)  # the value, not the plies
    two_columns = Board.from_moves("35")
    assert take_even.solve(misere.rules, two_columns, YELLOW) is None  # plain take-even proves nothing here
    guess = misere.choose(two_columns, YELLOW, level="perfect", time_limit=0.3)
    # delayed take-even may refute every move in time on a fast machine: then a proved loss, never more
    assert (guess.value, guess.exact) in ((None, False), (-1, True))


def test_strong_levels_prove_an_opening_lost_before_they_check_its_moves(misere):
    """After "26" plain take-even proves nothing and refuting yellow's moves one by one does not
    finish in a second, but delayed take-even proves the position lost in about 0.05 s: the
    strong levels say so, and play the lost position for red's mistakes."""
    board = Board.from_moves("26")
    assert take_even.solve(misere.rules, board, YELLOW) is None
    for level in (5, "perfect"):
        choice = misere.choose(board, YELLOW, level=level, time_limit=1.0)
        assert (choice.value, choice.exact, choice.proof) == (-1, True, "loss"), level
        assert choice.column in board.legal_moves()


def _winning_replies(engine: Engine, board: Board, column: int) -> tuple[int, int]:
    """How many of red's replies to yellow's ``column`` are proved to win for red, of how many."""
    after = board.copy()
    after.drop(column, YELLOW)
    wins = 0
    for reply in after.legal_moves():
        after.drop(reply, RED)
        outcome = engine.rules.outcome_after_move(after)
        if outcome is None:
            proved = engine.prove(after, YELLOW, time_limit=5.0)
            assert proved is not None
            wins += proved.value == -1
        else:
            wins += outcome == RED
        after.undo()
    return wins, len(after.legal_moves())


def test_in_a_lost_position_the_robot_leaves_the_opponent_the_most_ways_to_go_wrong(misere):
    """Yellow is lost here; playing on longest (column 5) leaves red six replies that all win,
    column 4 leaves three of six that throw the win away."""
    board = Board.from_moves("6016250666620413453243")
    choice = misere.choose(board, YELLOW, level="perfect", time_limit=1.0)
    assert choice.proof == "loss"
    shares = {}
    for c in board.legal_moves():
        after = board.copy()
        after.drop(c, YELLOW)
        if misere.rules.outcome_after_move(after) is None:
            wins, replies = _winning_replies(misere, board, c)
            shares[c] = (replies - wins) / replies
    assert shares[5] == 0 and shares[choice.column] == max(shares.values()) > 0, (choice.column, shares)


def test_a_finished_misere_game_is_refused(misere):
    with pytest.raises(EngineError, match="yellow has lost"):
        misere.choose(Board.from_moves("0101010"), RED)


def test_explanations_name_the_ways_to_lose():
    # a row of three loses; red can make yellow's chips complete it through an "other" cell
    rules = RuleSet([Condition.losing("row", ROW3),
                     Condition.losing("capped pair", ((0, 0, "own"), (0, 1, "own"), (0, 2, "other")))])
    eng = Engine(rules)
    board = Board.from_text([".......", ".......", ".......", ".......", ".......", "YY.R..."])
    # red's chip at (0, 2) completes yellow's capped pair: yellow loses
    assert eng.reason(board, RED, 2) == "this completes your capped pair, so you lose"
    board = Board.from_text([".......", ".......", ".......", ".......", "....Y..", "RR..Y.Y"])
    # red must not play (0, 2): it would complete its own row of three
    assert eng.reason(board, RED, 3) == "I must not complete a row"


def test_a_move_that_leaves_only_losing_moves_says_so():
    rules = RuleSet([Condition.losing("pair", ((0, 0, "own"), (0, 1, "own")))], rows=1, columns=4)
    eng = Engine(rules)
    board = Board.from_text(["Y.R."])
    # yellow's chip in column 3 leaves red column 1 alone, beside its own chip
    assert eng.reason(board, YELLOW, 3) == "this makes you complete your pair"
    assert eng.choose(board, YELLOW, level="perfect", time_limit=0.5).column == 3


def test_the_classic_check_refuses_ways_to_lose():
    rules = RuleSet(standard().conditions + [Condition.losing("row", ROW3)])
    assert not is_classic(rules) and not is_classic(variant("misere"))
    assert Engine(rules).book is None


def test_evaluation_counts_a_way_to_lose_against_its_owner(misere):
    evaluate, T = misere.compiled.kernel.evaluate, misere.compiled.tables
    two = (1 << 0) | (1 << 7)  # yellow's chips at (0, 0), (0, 1): two of a losing row
    assert int(evaluate(T, two, 0, 0)) < int(evaluate(T, 0, 0, 0)) < int(evaluate(T, 0, two, 0))


def test_proofs_and_their_words():
    eng = Engine(standard())
    won = eng.choose(Board.from_moves("010101"), YELLOW, level="perfect", time_limit=0.5)
    assert won.proof == "win" and verdict(won.proof) == "I have a forced win."
    opening = Engine(variant("capped")).choose(Board(), YELLOW, level="perfect", time_limit=0.3)
    assert opening.proof in (None, "no loss") and "not found a forced win" in verdict(opening.proof)
    solved = eng.prove(Board.from_moves("533"), RED, 1.0)  # from the opening book
    assert (solved.value, solved.column) == (0, 3)


def test_a_forced_win_by_threats_is_found_and_said_to_be_proved():
    """Four in a row alone: yellow's two in the bottom row with both sides open make an open
    three, a forced win by threats, long before the solve is even tried (39 empty cells)."""
    rules = RuleSet([standard().conditions[0]])
    eng = Engine(rules)
    board = Board.from_moves("3322")
    proved = eng.prove(board, YELLOW, 5.0)
    assert proved is not None and proved.value == 1
    choice = eng.choose(board, YELLOW, level="perfect", time_limit=1.0)
    assert choice.proof == "win" and choice.column in (1, 4)
