"""A robot body in pure Python, for the dialogue's unit tests (the learner and engine stay real).

It keeps a board in memory that its camera reads back and its arm always
reaches, with faults to order: a wrong camera read, a failed arm move, a chip
that bounces one column right, a chip that misses the board.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from c4drake.game.board import RED, YELLOW, Board, BoardError


@dataclass
class Sight:
    board: Board | None
    confident: bool = True
    reason: str = ""


@dataclass
class MoveReport:
    ok: bool
    landed_column: int | None
    seen_board: Board | None
    message: str = ""


class FakeBody:
    """The robot's body on a board in memory; ``misread`` / ``arm_fails`` / ``bounce`` / ``miss``
    count faults still to come (a wrong camera read, a failed arm move, a chip that bounces
    one column right, a chip that misses the board)."""

    meshcat_url: str | None = None

    def __init__(self, misread: int = 0, arm_fails: int = 0, bounce: int = 0, miss: int = 0) -> None:
        self.board = Board()
        self.misread, self.arm_fails, self.bounce, self.miss = misread, arm_fails, bounce, miss
        self.looks = 0

    def person_drop(self, column: int, colour: int) -> tuple[int, int] | None:
        if not self.board.can_drop(column):
            raise BoardError(f"column {column} is full or not on the board")
        if self.miss:
            self.miss -= 1
            return None
        if self.bounce and self.board.can_drop(column + 1):
            self.bounce -= 1
            column += 1
        return self.board.drop(column, colour), column

    def robot_move(self, column: int, colour: int) -> MoveReport:
        if self.arm_fails:
            self.arm_fails -= 1
            return MoveReport(False, None, None, "the chip slipped off the gripper")
        self.board.drop(column, colour)
        return MoveReport(True, column, self.board.copy())

    def look(self) -> Sight:
        self.looks += 1
        if self.misread:
            self.misread -= 1
            wrong = self.board.copy()
            wrong.drop(0, RED)
            return Sight(wrong)
        return Sight(self.board.copy())

    def clear_board(self) -> None:
        self.board = Board(self.board.rows, self.board.columns)

    def person_picture(self, board: Board | None = None) -> np.ndarray:
        shown = self.board if board is None else board
        colours = {0: (20, 40, 160), YELLOW: (250, 220, 0), RED: (220, 20, 20)}
        image = np.array([[colours[shown[r, c]] for c in range(shown.columns)] for r in reversed(range(shown.rows))],
                         np.uint8)
        return np.kron(image, np.ones((4, 4, 1), np.uint8))
