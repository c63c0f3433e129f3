"""A whole game in the Drake simulation: the robot's chips placed by its arm,
the opponent's dropped into the slots, the board read by the robot's camera
after every move, the outcome decided by the rule set in play.

The robot's moves come from any chooser (`c4drake.game.match`: the engine
through `c4drake.search.engine.engine_chooser`, or anything else), the
opponent's from another one; the loop is the one every game uses
(`c4drake.game.match.play_game`), with the moves made in the scene.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

from c4drake.game import match
from c4drake.game.board import NAME, YELLOW, Board, other
from c4drake.game.match import Chooser
from c4drake.game.rules import RuleSet


class GameError(RuntimeError):
    """The game could not go on (a robot move that the camera could not confirm)."""


@dataclass
class MoveRecord:
    number: int
    player: int
    column: int
    by_robot: bool
    camera_ok: bool            # the camera's board equals the logical board after the move
    seen: Board | None
    wall_s: float
    message: str = ""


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
    def camera_always_ok(self) -> bool:
        return all(m.camera_ok for m in self.moves)

    def announce(self) -> str:
        if self.outcome is None:
            return "the game did not finish"
        return "a draw" if self.outcome == 0 else f"{NAME[self.outcome]} wins"


def play_game(robot, rules: RuleSet, robot_choose: Chooser, opponent_choose: Chooser,
              robot_colour: int = YELLOW, first: int = YELLOW, max_moves: int | None = None) -> GameResult:
    """Plays from an empty board until the rules end the game (or `max_moves`).

    `robot` is a `c4drake.robot.Robot` (or anything with its methods). After every
    move the robot camera reads the board; the outcome is `rules.outcome_after_move`
    on the logical board, which the camera confirms move by move."""
    t0 = time.perf_counter()
    robot.clear_board()
    result = GameResult()

    def act(board: Board, player: int, column: int) -> Board:
        tm = time.perf_counter()
        number = len(result.moves) + 1
        if player == robot_colour:
            report = robot.robot_move(column, player)
            if not report.ok and report.landed_column is None:
                result.moves.append(MoveRecord(number, player, column, True, False, report.seen_board,
                                               time.perf_counter() - tm, report.message))
                raise GameError(f"move {number}: {report.message}")
            column, message, seen = report.landed_column, report.message, report.seen_board
        else:
            robot.person_drop(column, player)
            message, seen = "", robot.look().board
        result.moves.append(MoveRecord(number, player, column, player == robot_colour, seen == robot.board, seen,
                                       time.perf_counter() - tm, message))
        return robot.board.copy()

    choosers = {robot_colour: robot_choose, other(robot_colour): opponent_choose}
    played = match.play_game(rules, choosers, first=first, act=act, max_moves=max_moves)
    result.outcome, result.board = played.outcome, played.board
    result.wall_s = time.perf_counter() - t0
    return result
