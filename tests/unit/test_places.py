"""Where a pattern counts: rows and columns as sets, learned after a "no" to the stated rule.

Each truth below allows its pattern only in some rows, some columns or a region; the
learner's four simple readings cannot say that, so the first statement is wrong, and
the "no" leads to place questions (and one "show me somewhere else"), never to a
restart. Every learned file is compared with the truth by meaning.
"""
from __future__ import annotations

import random

import pytest
from support import replay_transcript

from c4drake.experiments.agreement import agreement
from c4drake.game.board import RED, YELLOW, Board
from c4drake.game.rules import Condition, RuleSet
from c4drake.learn.hypotheses import VersionSpace
from c4drake.learn.places import PlaceSpace, complexity, range_sets
from c4drake.learn.session import teach
from c4drake.learn.teacher import SimulatedTeacher

COL3 = ((0, 0, "own"), (1, 0, "own"), (2, 0, "own"))
ROW3 = ((0, 0, "own"), (0, 1, "own"), (0, 2, "own"))
ROW4 = ROW3 + ((0, 3, "own"),)
SQUARE = ((0, 0, "own"), (0, 1, "own"), (1, 0, "own"), (1, 1, "own"))
DIAG3 = ((0, 0, "own"), (1, 1, "own"), (2, 2, "own"))
SKEW = ((0, 0, "own"), (0, 1, "own"), (1, 1, "own"), (1, 2, "own"))  # a random-looking pattern


def anchors(rows: range | list[int], cols: range | list[int]) -> tuple[tuple[int, int], ...]:
    return tuple((r, c) for r in rows for c in cols)


PLACES = {
    "a column of three, middle columns": Condition("mid", COL3, anchors(range(0, 4), range(2, 5))),
    "a square, the two ends": Condition("ends", SQUARE, anchors(range(0, 5), [0, 1, 4, 5])),
    "a row of three, bottom rows": Condition("low", ROW3, anchors(range(0, 2), range(0, 5))),
    "a row of three, top rows": Condition("top", ROW3, anchors(range(3, 6), range(0, 5))),
    "a row of four, all but the bottom row": Condition("up", ROW4, anchors(range(1, 6), range(0, 4))),
    "a diagonal of three, a region": Condition("region", DIAG3, anchors(range(0, 2), range(1, 4))),
    "a pattern, some columns": Condition("skew", SKEW, anchors(range(0, 5), range(0, 3))),
}


@pytest.mark.parametrize("name", list(PLACES))
def test_a_pattern_that_counts_only_in_some_places_is_learned_exactly(name: str) -> None:
    truth = RuleSet([PLACES[name]])
    learned, report = teach(SimulatedTeacher(truth, seed=1))
    agree = agreement(truth, learned, boards=10000, games=300, seed=1)
    assert agree.ok, (agree.examples, learned.conditions[0].to_dict())
    (entry,) = report["conditions"]
    assert entry["confirmed"] and entry["questions"] <= 20, entry
    replay_transcript(report["transcript"])


def test_a_rejected_statement_leads_to_one_revision_not_a_restart() -> None:
    truth = RuleSet([PLACES["a column of three, middle columns"]])
    learned, report = teach(SimulatedTeacher(truth, seed=0))
    (entry,) = report["conditions"]
    assert report["rejected"] == 1 and entry["revisions"] == 1 and entry["confirmed"]
    demos = report["transcript"]["demonstrations"]
    assert len(demos) == report["demonstrations"] == 2 and demos[1].get("elsewhere")  # shown again, not retaught
    assert learned.conditions[0].anchors != "any" and "columns 2 to 4" in entry["description"]
    assert agreement(truth, learned, boards=10000, games=300).ok


def test_when_the_budget_runs_out_the_most_likely_reading_is_kept_and_said() -> None:
    truth = RuleSet([PLACES["a row of three, top rows"]])
    learned, report = teach(SimulatedTeacher(truth, seed=0), budget=8, place_budget=None)
    (entry,) = report["conditions"]
    assert len(learned.conditions) == 1 and not entry["confirmed"] and entry["unconfirmed"]


def test_where_each_chip_set_stands_is_every_shift_that_holds_its_chips_and_empty_cells() -> None:
    """The place space reads a board once for all its chip sets; each must get exactly the shifts
    at which its chips (own and other colour) and the empty cells hold, checked cell by cell."""
    own, others, empty = [(0, 2), (0, 3), (1, 3)], [(0, 4), (1, 2)], [(2, 3)]
    vs = VersionSpace(own, others, 6, 7)
    cells, rng = own + others, random.Random(3)
    sets = [int(s) for s in rng.sample(range(1, 1 << len(cells)), 12)]
    shown = 0
    for _ in range(60):
        board = Board()
        for _ in range(rng.randrange(4, 30)):
            board.drop(rng.choice(board.legal_moves()), rng.choice((YELLOW, RED)))
        for player in (YELLOW, RED):
            wants = {p: player if p in own else 3 - player for p in cells}

            def holds(r: int, c: int, want: int, board: Board = board) -> bool:
                return 0 <= r < 6 and 0 <= c < 7 and int(board.grid[r, c]) == want

            found = vs.offsets_matching_each(board, player, sets, empty)
            for s, offsets in zip(sets, found):
                chips = [p for i, p in enumerate(cells) if (s >> i) & 1]
                expected = {(dr, dc) for dr in range(-5, 6) for dc in range(-6, 7)
                            if all(holds(r + dr, c + dc, wants[(r, c)]) for r, c in chips)
                            and all(holds(r + dr, c + dc, 0) for r, c in empty)}
                assert offsets == expected == vs.offsets_matching(board, player, s, empty)
                shown += len(offsets)
    assert shown > 100, "the boards seldom showed a chip set: the test would check little"


def test_places_are_rows_times_columns_of_at_most_two_ranges() -> None:
    sets = range_sets(range(-2, 4))
    assert frozenset({0}) in sets and frozenset(range(-2, 4)) in sets
    assert frozenset({-2, -1, 2, 3}) not in sets  # it does not hold 0
    assert frozenset({-2, -1, 0, 3}) in sets and frozenset({-2, 0, 2}) not in sets  # two ranges; three
    assert all(0 in s for s in sets)
    assert [complexity(s, range(-2, 4)) for s in (frozenset(range(-2, 4)), frozenset({0}), frozenset({0, 1}),
                                                  frozenset({-2, 0, 1}))] == [0, 0, 1, 2]
    space = PlaceSpace(range(0, 1), range(-1, 3), [1], [1.0])
    space.record([{(0, 2)}], False, {(0, 2)})
    space.record([{(0, 1)}], True, {(0, 1)})
    _, place = space.reading()
    assert place.allows((0, 1)) and not place.allows((0, 2)) and space.seen == {(0, 0), (0, 1), (0, 2)}


@pytest.mark.parametrize(("name", "seed", "shown"), [
    ("a row of four, all but the bottom row", 9, ["..YYYY.", "..RRRR."]),
    ("a diagonal of three, a region", 10, [".....Y.", "....YR.", "...YRR."])])
def test_a_place_is_told_from_a_chip_that_a_moved_board_left_out(name: str, seed: int, shown: list[str]) -> None:
    """Shown on red chips, the pattern moved onto the bottom row without them is no win: a red chip
    needed, or a row that does not count? Place questions also show the pattern with a chip turned
    the other colour, so that both are tried (these demonstrations were learned wrong after 20
    questions and three "no"s to the stated rule, when the place space held only the offsets of
    the pattern with its red chips)."""
    truth = RuleSet([PLACES[name]])
    learned, report = teach(SimulatedTeacher(truth, seed=seed))
    assert report["transcript"]["demonstrations"][0]["board"][-len(shown):] == shown
    assert agreement(truth, learned, boards=10000, games=300, seed=seed).ok, learned.conditions[0].to_dict()
    (entry,) = report["conditions"]
    assert entry["confirmed"] and entry["questions"] <= 20
