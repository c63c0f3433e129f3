"""Camera first: the board the robot plays on is the one its camera sees.

The real dialogue, the real Drake robot (arm, camera, vision) and the real
engine; the test types the person's lines and, between a drop and the robot's
look, hides the chip behind a box or moves it, as a hand or a bump could.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Callable

import numpy as np
import pytest
from pydrake.math import RigidTransform

from c4drake.game.board import YELLOW, Board
from c4drake.game.rules import RuleSet, standard
from dialogue.conversation import Phase, Settings
from dialogue.core import Dialogue

COLUMN_TRUTH = RuleSet([standard().conditions[1]])  # four in a column, both colours


class Tampered:
    """The real robot; right after the person's next drop, ``after_drop`` changes the scene (once)."""

    def __init__(self, robot: Any) -> None:
        self.robot = robot
        self.meshcat_url = None
        self.after_drop: Callable[[], None] | None = None
        self.arm_moves = 0

    def __getattr__(self, name: str) -> Any:
        return getattr(self.robot, name)

    def person_drop(self, column: int, colour: int) -> None:
        self.robot.person_drop(column, colour)
        change, self.after_drop = self.after_drop, None
        if change is not None:
            change()

    def robot_move(self, board: Board, column: int, colour: int) -> Any:
        self.arm_moves += 1
        return self.robot.robot_move(board, column, colour)


def a_game(robot: Any, tmp_path: Path) -> tuple[Dialogue, Tampered]:
    """The column rule loaded, level 1, the person (yellow) to move on an empty board."""
    body = Tampered(robot)
    settings = Settings(rules_path=tmp_path / "rules.json", pictures=False, time_limit=0.3, seed=0)
    d = Dialogue(body, settings, lambda _text: None, rules=COLUMN_TRUTH)
    d.start()
    d.handle("1")
    d.handle("me")
    assert d.phase is Phase.MOVE and d.game is not None and d.game.person == YELLOW
    return d, body


def check_boards(d: Dialogue, robot: Any) -> None:
    """The board the game goes on from is the camera's and the simulator's."""
    assert d.game is not None
    assert d.game.board == robot.look().board == robot.station.chips.read_board(robot.context)


@pytest.fixture(scope="module")
def boxed_robot():
    """The robot in a scene with a cardboard box to hide the board behind."""
    from c4drake.robot import Robot

    return Robot(occluder=True)


def test_a_chip_hidden_behind_a_box_is_asked_about_instead_of_played_on(boxed_robot, tmp_path):
    robot = boxed_robot
    st = robot.station
    box = RigidTransform(st.geometry.X_WB @ np.array([-0.09, 0.085, 0.12]))  # covers the left half of the board
    d, body = a_game(robot, tmp_path)
    body.after_drop = lambda: st.place_occluder(robot.context, box)
    d.handle("3")
    said = "\n".join(d.transcript)
    assert "I can't tell where the yellow chip went: my camera is not sure what it sees (" in said
    assert d.phase is Phase.WHERE and body.arm_moves == 0 and d.game.board.is_empty()
    d.handle("again")  # the box is still there
    assert d.phase is Phase.WHERE and body.arm_moves == 0
    st.place_occluder(robot.context, None)
    d.handle("again")
    assert "Baxter: I saw your yellow chip land in column 3." in d.transcript
    assert d.phase is Phase.MOVE and body.arm_moves == 1 and d.game.moves[0] == 3
    check_boards(d, robot)


def test_a_chip_moved_after_it_lands_is_kept_where_the_camera_sees_it(robot, tmp_path):
    d, body = a_game(robot, tmp_path)
    moved = Board.from_moves([5])
    body.after_drop = lambda: robot.station.chips.set_board(robot.context, moved)
    d.handle("3")  # the person says 3; the chip ends up in column 5
    assert "Baxter: I saw your yellow chip land in column 5, not in column 3." in d.transcript
    assert d.game.moves[0] == 5 and d.game.board[0, 5] == YELLOW
    assert body.arm_moves == 1 and d.phase is Phase.MOVE  # the robot played on the board it saw
    check_boards(d, robot)
