"""A whole game in the Drake simulation: the robot's chips placed by its arm,
the opponent's dropped into the slots, the board read by the robot's camera
after every move, the outcome decided by the rule set in play.

The robot's moves come from any `choose(board, player) -> column` callable
(the engine through `engine_chooser`, or anything else), the opponent's from
another one (`scripted_chooser` for tests and benchmarks).
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Callable, Sequence

from c4drake.board import NAME, YELLOW, Board, other
from c4drake.rules import RuleSet

Chooser = Callable[[Board, int], int]


class GameError(RuntimeError):
    """The game could not go on (a robot move that the camera could not confirm)."""


def engine_chooser(rules: RuleSet, level: str | int = 3, time_limit: float = 0.5, seed: int | None = 0) -> Chooser:
    """The play engine as a chooser (imported lazily: it compiles its kernel on first use).

    `seed` makes the engine's move noise reproducible (None: a fresh game each time)."""
    import random

    from c4drake.engine import Engine

    engine = Engine(rules)
    rng = random.Random(seed) if seed is not None else None

    def choose(board: Board, player: int) -> int:
        return int(engine.choose(board, player, level=level, time_limit=time_limit, rng=rng).column)

    return choose


def scripted_chooser(columns: Sequence[int]) -> Chooser:
    """Plays the first still-open column of `columns` not yet used up, in order;
    when the script runs out, the leftmost open column."""
    queue = list(columns)

    def choose(board: Board, player: int) -> int:
        while queue:
            c = queue.pop(0)
            if board.can_drop(c):
                return c
        return board.legal_moves()[0]

    return choose


def blocking_chooser(rules: RuleSet, columns: Sequence[int]) -> Chooser:
    """A simple opponent: wins at once when it can, blocks the other side's
    immediate win, otherwise plays like `scripted_chooser(columns)`."""
    scripted = scripted_chooser(columns)

    def winning_drop(board: Board, player: int) -> int | None:
        for c in board.legal_moves():
            trial = board.copy()
            trial.drop(c, player)
            if rules.is_win(trial, player):
                return c
        return None

    def choose(board: Board, player: int) -> int:
        for who in (player, other(player)):
            c = winning_drop(board, who)
            if c is not None:
                return c
        return scripted(board, player)

    return choose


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
    player = first
    limit = max_moves if max_moves is not None else rules.rows * rules.columns
    for number in range(1, limit + 1):
        tm = time.perf_counter()
        if player == robot_colour:
            column = robot_choose(robot.board.copy(), player)
            report = robot.robot_move(column, player)
            if not report.ok and report.landed_column is None:
                result.moves.append(MoveRecord(number, player, column, True, False, report.seen_board,
                                               time.perf_counter() - tm, report.message))
                raise GameError(f"move {number}: {report.message}")
            column = report.landed_column
            message = report.message
            seen = report.seen_board          # robot_move read the board after the move
        else:
            column = opponent_choose(robot.board.copy(), player)
            robot.person_drop(column, player)
            message = ""
            seen = robot.look().board
        result.moves.append(MoveRecord(number, player, column, player == robot_colour, seen == robot.board, seen,
                                       time.perf_counter() - tm, message))
        result.outcome = rules.outcome_after_move(robot.board)
        if result.outcome is not None:
            break
        player = other(player)
    result.board = robot.board.copy()
    result.wall_s = time.perf_counter() - t0
    return result
