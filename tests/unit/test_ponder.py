"""Pondering: what the robot proves in the person's turn is true, joins its memory, and is used.

The proofs are checked against the plain reference minimax on small boards,
including studies stopped part-way (a check cut short must never count as a
proof); the engine is shown to play a move known to hold where its own check
runs out of time; the dialogue ponders only at `perfect`, only in the
person's turn, and never past the session.
"""
from __future__ import annotations

import random
from pathlib import Path

import pytest
from dialogue_script import truthful
from fake_body import FakeBody

from c4drake.game.board import YELLOW, Board, other
from c4drake.game.rules import RuleSet
from c4drake.search.engine import Engine
from c4drake.search.memory import LossMemory
from c4drake.search.ponder import Ponderer
from c4drake.search.reference import random_positions, reference_solve, variant
from dialogue.conversation import Phase, Settings
from dialogue.core import Dialogue


def move_value(rules: RuleSet, board: Board, player: int, column: int) -> int:
    """+1, 0 or -1 for ``player`` after dropping into ``column``, by the plain minimax."""
    after = board.copy()
    after.drop(column, player)
    outcome = rules.outcome_after_move(after)
    if outcome is not None:
        return 0 if outcome == 0 else (1 if outcome == player else -1)
    return -reference_solve(rules, after, other(player))[0]


def facts(memory: LossMemory, board: Board, person: int) -> list[tuple[Board, int, bool]]:
    """(position after a reply, robot's column, proved to lose?) for everything ``memory`` knows there."""
    out = []
    for reply in board.legal_moves():
        after = board.copy()
        after.drop(reply, person)
        out += [(after, c, True) for c in memory.losing(after)] + [(after, c, False) for c in memory.holding(after)]
    return out


@pytest.mark.parametrize("name", ["standard", "capped", "misere", "mixed"])
def test_what_pondering_proves_is_what_a_plain_minimax_says(name: str) -> None:
    rules = variant(name, 5, 4)
    engine = Engine(rules)
    ponderer = Ponderer(engine)
    checked = 0
    for k, (board, person) in enumerate(random_positions(rules, 6, 5, random.Random(11))):
        robot = other(person)
        ponderer.start(board, robot)
        ponderer.wait(0.05 if k % 2 else 30.0)  # every other study stopped part-way
        ponderer.stop()
        assert not ponderer.thinking and ponderer.error is None
        for after, column, loses in facts(engine.memory, board, person):
            value = move_value(rules, after, robot, column)
            assert (value == -1) == loses, (name, after.to_text(), column, loses, value)
            checked += 1
    assert checked >= 6, "the studies proved almost nothing: the test would check little"


def test_the_engine_plays_a_move_known_to_hold_where_its_own_check_runs_out() -> None:
    """At the empty board no check ends in 0.1 s, so the deepening's centre move is a guess; told
    that column 1 holds (the memory here stands in for what pondering proved), `perfect` plays it,
    and says it is proved not to lose. Level 5 does not use the memory: its move stays a guess."""
    rules = variant("gap")
    engine = Engine(rules)
    board = Board()
    guess = engine.choose(board, YELLOW, level="perfect", time_limit=0.1)
    assert guess.column != 1 and guess.proof is None
    engine.memory.hold(board, 1)
    held = engine.choose(board, YELLOW, level="perfect", time_limit=0.1)
    assert held.column == 1 and held.proof == "no loss"
    assert engine.choose(board, YELLOW, level=5, time_limit=0.1).proof is None  # it plays its own guess


def test_a_stopped_study_leaves_its_engine_searching_normally() -> None:
    rules = variant("gap")
    ponderer = Ponderer(Engine(rules))
    board = Board.from_moves("33", rules.rows, rules.columns)
    robot = other(board.to_move())
    ponderer.start(board, robot)
    studying = ponderer._thread
    ponderer.start(board.copy(), robot)  # the same position: the study goes on
    assert ponderer._thread is studying and ponderer.thinking
    for _ in range(3):
        ponderer.start(board, other(board.to_move()))
        assert ponderer.thinking
        ponderer.wait(0.3)
        ponderer.stop()
        assert not ponderer.thinking and ponderer.error is None
    # the interrupts set only the clocks: a search started afterwards runs to its own deadline
    choice = ponderer.helper.choose(board, board.to_move(), level=5, time_limit=0.3)
    assert choice.depth >= 4


def dialogue(tmp_path: Path, ponder: bool) -> Dialogue:
    settings = Settings(rules_path=tmp_path / "rules.json", pictures=False, time_limit=0.1, seed=0, ponder=ponder)
    d = Dialogue(FakeBody(), settings, lambda _text: None, rules=variant("gap"))
    d.start()
    while d.phase is not Phase.LEVEL:
        d.handle(truthful(d))
    return d


def test_the_dialogue_ponders_at_perfect_in_the_persons_turn_only(tmp_path: Path) -> None:
    d = dialogue(tmp_path, ponder=True)
    d.handle("perfect")
    d.handle("me")
    assert d.game is not None and d.game.ponder is not None
    ponder = d.game.ponder
    assert ponder.thinking  # the person's first move
    d.handle("3")
    assert d.game.moves[:1] == [3] and len(d.game.moves) == 2 and ponder.thinking  # the person's turn again
    assert ponder.studying == (d.game.board, d.game.robot)
    d.handle("resign")
    assert not ponder.thinking  # the game is over
    d.handle("y")
    d.handle("5")
    d.handle("me")
    assert not ponder.thinking  # level 5 does not ponder
    d.handle("quit")
    assert not ponder.thinking


def test_no_pondering_when_it_is_turned_off(tmp_path: Path) -> None:
    d = dialogue(tmp_path, ponder=False)
    d.handle("perfect")
    d.handle("me")
    assert d.game is not None and d.game.ponder is None


def test_a_study_that_fails_is_said_once_and_the_game_goes_on(tmp_path: Path) -> None:
    d = dialogue(tmp_path, ponder=True)
    d.handle("perfect")
    d.handle("me")
    assert d.game is not None and d.game.ponder is not None

    def broken(board: Board, robot: int) -> None:  # a fault inside the study (fault injection)
        raise MemoryError("no room for the second table")

    d.game.ponder.stop()
    d.game.ponder._rounds = broken  # type: ignore[method-assign]
    d.game.ponder.start(d.game.board.copy(), d.game.robot)  # the person's turn, studied again
    d.game.ponder.wait(5.0)
    d.handle("3")
    said = [line for line in d.transcript if "could not think" in line]
    assert said == [("Baxter: (I could not think during your turn, so I stop trying in this game: "
                     "MemoryError: no room for the second table.)")]
    assert d.game.ponder is None and len(d.game.moves) == 2 and d.phase is Phase.MOVE
    d.handle("2")
    assert len(d.game.moves) == 4 and len([line for line in d.transcript if "could not think" in line]) == 1
