"""What the dialogue needs from the robot's body, as a small protocol.

The dialogue never imports Drake: it talks to anything with these methods.
In the product (and in the tests) that is `c4drake.robot.Robot`, the real
Drake station with its arm, cameras and vision; keeping the protocol small
means the conversation logic can be read and changed without the simulator.
"""
from __future__ import annotations

from typing import Any, Protocol

import numpy as np

from c4drake.board import Board


class Body(Protocol):
    """The robot as the dialogue sees it (satisfied by `c4drake.robot.Robot`)."""

    meshcat_url: str | None

    def person_drop(self, column: int, colour: int) -> Any:
        """The person drops a chip of ``colour`` (1 yellow, 2 red) into ``column``."""

    def robot_move(self, column: int, colour: int) -> Any:
        """The arm picks a chip and drops it in ``column``; returns a MoveReport."""

    def look(self) -> Any:
        """Read the board through the robot's camera; returns a VisionResult."""

    def clear_board(self) -> None:
        """Empty the board (every chip back to storage)."""

    def person_picture(self, board: Board | None = None) -> np.ndarray:
        """RGB image of ``board`` (or the real one) from the person's side."""
