"""The simulated teacher: pre-win answers, clean demonstrations, noisy answers, final check."""
from __future__ import annotations

from c4drake.game.board import RED, YELLOW, Board
from c4drake.game.rules import Condition, RuleSet, standard
from c4drake.learn.teacher import SimulatedTeacher, same_meaning


def test_pre_win_answers() -> None:
    t = SimulatedTeacher(standard())
    assert t.players() == 2 and t.alternating() is True


def test_demonstrations_are_wins_under_the_truth_and_not_under_the_learned_rules() -> None:
    truth = standard()
    for seed in range(5):
        teacher = SimulatedTeacher(truth, seed=seed)
        learned: list[Condition] = []
        shown = []
        while True:
            demo = teacher.demonstrate(RuleSet(learned) if learned else None)
            if demo is None:
                break
            assert truth.is_win(demo, YELLOW)
            assert not truth.is_win(demo, RED)
            if learned:
                assert not RuleSet(learned).is_win(demo, YELLOW)
            cond = truth.winning_condition(demo, YELLOW)
            assert cond is not None and cond.name not in shown
            shown.append(cond.name)
            learned.append(cond)
        assert shown == ["row", "column", "diagonal", "anti-diagonal"]


def test_demonstration_uses_red_only_as_support() -> None:
    teacher = SimulatedTeacher(RuleSet([standard().conditions[2]]), seed=1)
    demo = teacher.demonstrate(None)
    assert demo.count(YELLOW) == 4
    for r, c in demo.chips(RED):
        assert any(demo[rr, c] == YELLOW for rr in range(r + 1, demo.rows))


def test_pattern_with_red_and_empty_cells_is_shown_as_it_is() -> None:
    cond = Condition("yrry", ((0, 0, "own"), (0, 1, "other"), (0, 2, "other"), (0, 3, "own"), (1, 3, "empty")),
                     ((0, 1),), (YELLOW,))
    demo = SimulatedTeacher(RuleSet([cond])).demonstrate(None)
    assert demo == Board.from_text([".......", ".......", ".......", ".......", ".......", ".YRRY.."])


def test_no_other_way_once_everything_is_covered() -> None:
    assert SimulatedTeacher(standard()).demonstrate(standard()) is None


def test_noise_flips_about_that_share_of_answers_reproducibly() -> None:
    board = Board.from_moves("0101010")
    answers = [SimulatedTeacher(standard(), seed=4, noise=0.2).is_win(board) for _ in range(1)]
    t = SimulatedTeacher(standard(), seed=4, noise=0.2)
    flips = sum(not t.is_win(board, YELLOW) for _ in range(2000))
    assert 300 < flips < 500 and t.flipped == flips
    assert answers == [SimulatedTeacher(standard(), seed=4, noise=0.2).is_win(board)]
    assert all(SimulatedTeacher(standard()).is_win(board) for _ in range(50))


def test_confirm_compares_by_meaning() -> None:
    truth = standard()
    t = SimulatedTeacher(truth)
    example = Board.from_moves("0101010")
    col = truth.conditions[1]
    moved = Condition("col", ((1, 0, "own"), (2, 0, "own"), (3, 0, "own"), (0, 0, "own")), "any", (2, 1))
    assert t.confirm(moved, example)
    assert not t.confirm(Condition("c", col.cells, "any", (YELLOW,)), example)
    assert not t.confirm(Condition("c", col.cells[:3], "any", (1, 2)), example)
    assert not t.confirm(col, Board.from_moves("01"))
    low = tuple((r, c) for r in range(4) for c in range(7))
    a = Condition("a", ((0, 0, "own"), (1, 0, "empty")), low, (1,))
    b = Condition("b", ((0, 0, "own"), (1, 0, "empty"), (2, 0, "empty")), low, (1,))
    assert same_meaning(a, b, 6, 7)  # the upper empty cell is implied by gravity
    assert not same_meaning(a, Condition("a", a.cells, "any", (1,)), 6, 7)


def test_a_way_to_win_that_needs_more_chips_than_the_robot_can_learn_from_is_not_shown() -> None:
    """A row that wins only along the top needs 24 chips: the teacher does not show it (the robot
    would refuse it), and a whole session ends with what could be taught instead of an error."""
    from c4drake.learn.hypotheses import MAX_CHIPS
    from c4drake.learn.session import teach

    row = ((0, 0, "own"), (0, 1, "own"), (0, 2, "own"), (0, 3, "own"))
    top = Condition("top", row, tuple((5, c) for c in range(4)))
    low = Condition("low", row, tuple((1, c) for c in range(4)))
    teacher = SimulatedTeacher(RuleSet([top, low]), seed=0)
    shown = teacher.show(None)
    assert shown is not None and shown.board.count(YELLOW) + shown.board.count(RED) <= MAX_CHIPS
    assert RuleSet([low]).is_win(shown.board, YELLOW)
    learned, report = teach(SimulatedTeacher(RuleSet([top]), seed=0))
    assert learned.conditions == [] and report["demonstrations"] == 0
