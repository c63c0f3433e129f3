"""Whole games in the Drake simulation: the robot (engine) plays by its arm
against a scripted opponent, the camera reads the board after every move and
the game goes on from what it saw, and the announced outcome is checked against
the rules on the move list; the simulator's own record of the chips checks the
camera at the end."""
from __future__ import annotations

import json

from pydrake.math import RigidTransform

from c4drake.game.board import YELLOW, Board
from c4drake.game.match import scripted_chooser, win_or_block
from c4drake.game.rules import RuleSet, play_outcome, standard
from c4drake.game_runner import play_game
from c4drake.learn.session import teach
from c4drake.learn.teacher import SimulatedTeacher
from c4drake.search.engine import engine_chooser
from planning.planner import ColumnPlanner

# A house variant, taught to the learner by the simulated teacher:
# three in a column wins, or four in a row (and nothing else).
VARIANT = {
    "format": "c4drake.rules/1",
    "board": {"rows": 6, "columns": 7},
    "conditions": [
        {"name": "column of three", "winners": [1, 2], "anchors": "any",
         "cells": [[0, 0, "own"], [1, 0, "own"], [2, 0, "own"]]},
        {"name": "row", "winners": [1, 2], "anchors": "any",
         "cells": [[0, 0, "own"], [0, 1, "own"], [0, 2, "own"], [0, 3, "own"]]},
    ],
}


def _check_game(rules: RuleSet, result, robot_colour: int, robot) -> None:
    assert any(m.by_robot and m.player == robot_colour for m in result.moves)
    assert result.outcome is not None, "the game did not finish"
    played = Board()
    for move in result.moves:
        played.drop(move.column, move.player)
        assert move.seen == played, f"move {move.number}: the game went on from another board than the camera's"
        assert move.as_chosen, f"move {move.number}: aimed at {move.chosen}, landed in {move.column}"
        if move.by_robot:
            assert move.message == "", move.message
    board, outcome = play_outcome(rules, [int(c) for c in result.columns])
    assert board == result.board == played
    assert outcome == result.outcome
    assert robot.station.chips.read_board(robot.context) == result.board  # the camera was right


def test_full_standard_game_engine_against_scripted_opponent(robot):
    rules = standard()
    opponent = win_or_block(rules, scripted_chooser([3, 2, 4, 1, 5, 0, 6, 3, 2, 4, 1, 5]))
    result = play_game(robot, rules, engine_chooser(rules), opponent, robot_colour=YELLOW)
    _check_game(rules, result, YELLOW, robot)
    assert len(result.moves) >= 9        # the opponent blocks, so this is no three-move game


def test_full_game_under_a_learned_variant(robot, tmp_path):
    truth = RuleSet.from_dict(json.loads(json.dumps(VARIANT)))
    path = tmp_path / "learned.json"
    teach(SimulatedTeacher(truth, seed=0)).rules.save(path)
    rules = RuleSet.load(path)
    assert len(rules.conditions) == 2
    opponent = win_or_block(rules, scripted_chooser([0, 0, 6, 6, 1, 5, 0, 6, 2, 4]))
    result = play_game(robot, rules, engine_chooser(rules), opponent, robot_colour=YELLOW)
    _check_game(rules, result, YELLOW, robot)
    assert result.outcome in (1, 2)
    winning = truth.winning_condition(result.board, result.outcome)
    assert winning is not None and winning.name in ("column of three", "row")


def test_a_missed_column_is_reported_with_what_the_camera_saw(robot):
    """Plan to a board believed one column pitch toward -y: the chip aimed at
    column 3 lands in column 2, and the robot says so instead of claiming success."""
    robot.clear_board()
    geometry = robot.station.geometry
    X_WB = robot.fix.X_WB if robot.fix is not None else geometry.X_WB
    X_wrong = X_WB @ RigidTransform([0, -geometry.column_pitch, 0])
    honest_planner = robot.planner
    robot.planner = ColumnPlanner(honest_planner.frames.with_board_pose(X_wrong, X_WB))
    try:
        report = robot.robot_move(Board(), 3, YELLOW)
    finally:
        robot.planner = honest_planner
    assert not report.ok
    assert report.landed_column == 2
    assert "landed in column 2" in report.message
    assert report.seen_board == Board.from_moves([2]) == robot.station.chips.read_board(robot.context)
