"""Teaching more with less: symmetric images of a learned shape, wins for red, ways to lose.

Every session is against the simulated teacher holding a true rule file; every
learned file is compared with the truth by meaning (10,000 boards and 300
random games), and every question in its transcript replays to its board.
"""
from __future__ import annotations

import pytest
from support import replay_transcript

from c4drake.experiments.agreement import agreement
from c4drake.game.board import RED, YELLOW
from c4drake.game.rules import Condition, RuleSet, standard
from c4drake.learn.session import teach
from c4drake.learn.symmetry import TRANSFORMS, images, normalised
from c4drake.learn.teacher import SimulatedTeacher

L = ((0, 0, "own"), (1, 0, "own"), (2, 0, "own"), (0, 1, "own"))
ALL_L = RuleSet([Condition(f"L{i}", normalised(tuple((*move(r, c), k) for r, c, k in L)))
                 for i, (_, move) in enumerate(TRANSFORMS)] + [Condition("L", L)])
MISERE = RuleSet([Condition.losing(c.name, c.cells) for c in standard().conditions])


def _session(truth: RuleSet, seed: int = 0) -> tuple[RuleSet, dict]:
    learned, report = teach(SimulatedTeacher(truth, seed=seed))
    agree = agreement(truth, learned, boards=10000, games=300, seed=seed)
    assert agree.ok, (agree.examples, [c.to_dict() for c in learned.conditions])
    replay_transcript(report["transcript"])
    return learned, report


def test_the_standard_game_from_one_demonstration_in_at_most_twelve_questions() -> None:
    for seed in range(3):
        learned, report = _session(standard(), seed)
        assert report["demonstrations"] == 1 and report["questions_total"] <= 12, report["conditions"]
        assert sorted(c.name for c in learned.conditions) == ["anti-diagonal", "column", "diagonal", "row"]
        first = report["conditions"][0]
        assert first["symmetry_questions"] > 0
        assert report["questions_total"] == sum(c["questions"] + c["symmetry_questions"] for c in report["conditions"])


def test_an_l_in_all_eight_orientations_from_one_demonstration() -> None:
    assert len(ALL_L.conditions) == 8 and len({normalised(c.cells) for c in ALL_L.conditions}) == 8
    learned, report = _session(ALL_L)
    assert report["demonstrations"] == 1 and len(learned.conditions) == 8


def test_an_l_in_one_orientation_is_learned_as_exactly_that() -> None:
    learned, report = _session(RuleSet([Condition("L", L)]))
    assert len(learned.conditions) == 1 and report["conditions"][0]["symmetry_questions"] > 0


def test_a_line_proposes_the_other_three_directions_and_a_fixed_place_only_its_mirror() -> None:
    row = standard().conditions[0]
    assert sorted(img.how for img in images(row, 7)) == ["as a column", "as a diagonal", "as an anti-diagonal"]
    fixed = Condition("corner-L", L, ((0, 0),))
    (mirror,) = images(fixed, 7)
    assert mirror.how == "mirrored" and mirror.anchors == ((0, 6),)
    assert {(r, c) for r, c, _ in mirror.cells} == {(0, 0), (1, 0), (2, 0), (0, -1)}


def test_a_way_to_win_for_red_only_is_shown_and_learned_in_red() -> None:
    truth = RuleSet([Condition("red-row", standard().conditions[0].cells, "any", (RED,))])
    learned, report = _session(truth)
    (demo,) = report["transcript"]["demonstrations"]
    assert demo["winner"] == RED and demo["player"] == RED and demo["kind"] == "win"
    assert learned.conditions[0].winners == (RED,)
    assert all(q["player"] in (RED, YELLOW) for q in report["transcript"]["questions"])


def test_the_misere_game_is_learned_as_ways_to_lose() -> None:
    learned, report = _session(MISERE)
    assert all(c.is_loss and set(c.losers) == {YELLOW, RED} for c in learned.conditions)
    assert report["demonstrations"] == 1 and len(learned.conditions) == 4
    demo = report["transcript"]["demonstrations"][0]
    assert demo["kind"] == "loss" and demo["winner"] == RED and demo["player"] == YELLOW
    assert {q["asks"] for q in report["transcript"]["questions"]} == {"loss"}


@pytest.mark.parametrize("seed", [0, 1])
def test_a_row_that_wins_and_a_shape_that_loses(seed: int) -> None:
    truth = RuleSet([standard().conditions[0], Condition.losing("L", L)])
    learned, report = _session(truth, seed)
    assert sorted((c.is_loss, c.name) for c in learned.conditions) == [(False, "row"), (True, "pattern")]
    assert [d["kind"] for d in report["transcript"]["demonstrations"]] == ["win", "loss"]


def test_a_game_with_no_way_to_win_and_none_to_lose_teaches_nothing() -> None:
    learned, report = teach(SimulatedTeacher(RuleSet([])))
    assert learned.conditions == [] and report["demonstrations"] == 0 and report["questions_total"] == 0
