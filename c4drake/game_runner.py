"""A whole game in the Drake simulation: the robot's chips placed by its arm,
the opponent's dropped into the slots, and the board the game goes on from
read by the robot's camera after every move, the outcome decided by the rule
set in play.

The robot's moves come from any chooser (`c4drake.game.match`: the engine
through `c4drake.search.engine.engine_chooser`, or anything else), the
opponent's from another one; the loop is the one every game uses
(`c4drake.game.match.play_game`), with the moves made in the scene. A drop is
read by comparing the camera's board with the board before it (`seen_drop`):
exactly one new chip of the dropper's colour is a clean read; anything else
stops the game (`GameError`), since no person is there to ask.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from c4drake.game import match
from c4drake.game.board import NAME, YELLOW, Board, other
from c4drake.game.match import Chooser
from c4drake.game.rules import RuleSet


class GameError(RuntimeError):
    """The game could not go on: the camera could not tell where a chip went."""


@dataclass(frozen=True)
class SeenDrop:
    """What a camera read says about one drop: the column of the new chip, or why it cannot tell."""

    column: int | None
    problem: str = ""


def seen_drop(before: Board, seen: Board | None, colour: int) -> SeenDrop:
    """Where one chip of ``colour`` dropped onto ``before`` went, by the camera's board ``seen``
    (None: the camera is not sure what it sees)."""
    if seen is None:
        return SeenDrop(None, "my camera is not sure what it sees")
    changed = [(int(r), int(c)) for r, c in zip(*np.nonzero(seen.grid != before.grid))]
    if not changed:
        return SeenDrop(None, "I see no new chip on the board")
    if len(changed) == 1 and before[changed[0]] == 0:   # both boards obey gravity: it is on top
        (r, c), = changed
        if seen[r, c] == colour:
            return SeenDrop(c)
        return SeenDrop(None, f"the new chip in column {c} looks {NAME[seen[r, c]]}, not {NAME[colour]}")
    return SeenDrop(None, f"the board changed in {len(changed)} places, which one {NAME[colour]} chip cannot do")


@dataclass
class MoveRecord:
    number: int
    player: int
    chosen: int                # the column the player's chooser picked
    column: int                # where the camera saw the chip (the move made)
    by_robot: bool
    seen: Board                # the camera's board after the move (the game went on from it)
    wall_s: float
    message: str = ""

    @property
    def as_chosen(self) -> bool:
        return self.column == self.chosen


@dataclass
class GameResult:
    moves: list[MoveRecord] = field(default_factory=list)
    outcome: int | None = None   # winner (1, 2), 0 draw, None unfinished
    board: Board | None = None
    wall_s: float = 0.0

    @property
    def columns(self) -> str:
        return "".join(str(m.column) for m in self.moves)

    @property
    def all_as_chosen(self) -> bool:
        return all(m.as_chosen for m in self.moves)

    def announce(self) -> str:
        if self.outcome is None:
            return "the game did not finish"
        return "a draw" if self.outcome == 0 else f"{NAME[self.outcome]} wins"


def play_game(robot, rules: RuleSet, robot_choose: Chooser, opponent_choose: Chooser,
              robot_colour: int = YELLOW, first: int = YELLOW, max_moves: int | None = None) -> GameResult:
    """Plays from an empty board until the rules end the game (or `max_moves`).

    `robot` is a `c4drake.robot.Robot` (or anything with its methods). After every
    move the robot camera reads the board, and the game goes on from what it saw;
    where the arm could not get its chip onto the board, the opponent drops it for
    the robot. The outcome is `rules.outcome_after_move` on the camera's board."""
    t0 = time.perf_counter()
    robot.clear_board()
    result = GameResult()

    def act(board: Board, player: int, column: int) -> Board:
        tm = time.perf_counter()
        number = len(result.moves) + 1
        message = ""
        if player == robot_colour:
            report = robot.robot_move(board, column, player)
            message, seen = report.message, report.seen_board
            if report.landed_column is None and seen == board:   # the chip never reached the board
                robot.person_drop(column, player)
                seen = robot.look().board
                message += f" (the opponent dropped the robot's chip into column {column} for it)"
        else:
            robot.person_drop(column, player)
            seen = robot.look().board
        drop = seen_drop(board, seen, player)
        if drop.column is None:
            raise GameError(f"move {number} ({NAME[player]} into column {column}): {drop.problem}")
        after = board.copy()
        after.drop(drop.column, player)
        result.moves.append(MoveRecord(number, player, column, drop.column, player == robot_colour, seen,
                                       time.perf_counter() - tm, message))
        return after

    choosers = {robot_colour: robot_choose, other(robot_colour): opponent_choose}
    played = match.play_game(rules, choosers, first=first, act=act, max_moves=max_moves)
    result.outcome, result.board = played.outcome, played.board
    result.wall_s = time.perf_counter() - t0
    return result
