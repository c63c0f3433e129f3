"""What the dialogue needs from the robot's body, as a small protocol.

The dialogue never imports Drake: it talks to anything with these methods.
In the product (and in the tests) that is `c4drake.robot.Robot`, the real
Drake station with its arm, cameras and vision; keeping the protocol small
means the conversation logic can be read and changed without the simulator.

The body keeps no board: the dialogue does, and learns where every chip went
from `look` alone (`c4drake.game_runner.seen_drop` compares the camera's board
with the one it kept). `person_drop` says nothing about where the chip fell,
and `robot_move` is told the board the dialogue keeps.
"""
from __future__ import annotations

from typing import Protocol

import numpy as np

from c4drake.game.board import Board


class Sight(Protocol):
    """What the camera read (`c4drake.perceive.vision.VisionResult`)."""

    board: Board | None
    confident: bool
    reason: str


class MoveOutcome(Protocol):
    """How an arm move went (`c4drake.robot.MoveReport`): where the camera saw the one new chip
    (None: no such chip), the camera's board (None: not sure), what went wrong in the end and
    what went wrong on the way and was tried again (sentences)."""

    ok: bool
    landed_column: int | None
    seen_board: Board | None
    message: str
    retried: list[str]


class Body(Protocol):
    """The robot as the dialogue sees it (satisfied by `c4drake.robot.Robot`)."""

    @property
    def meshcat_url(self) -> str | None: ...

    def person_drop(self, column: int, colour: int) -> None:
        """The person drops a chip of ``colour`` (1 yellow, 2 red) into ``column``; where it went, `look` tells."""

    def robot_move(self, board: Board, column: int, colour: int) -> MoveOutcome:
        """The arm picks a chip from the feeder and drops it in ``column`` of ``board`` (the board the
        dialogue keeps), checked by camera."""

    def look(self) -> Sight:
        """Read the board through the robot's camera."""

    def clear_board(self) -> None:
        """Empty the board (every chip back to storage)."""

    def person_picture(self, board: Board | None = None) -> np.ndarray:
        """RGB image of ``board`` (or of the live scene) from the person's side."""
