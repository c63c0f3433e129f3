"""The suction cup takes hold only where it meets a chip's face squarely, so a pick
plan that misses shows: the robot says so, plans the pick again and tries again,
and after three misses leaves the chip in the feeder's cradle for the person."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from pydrake.math import RigidTransform

from c4drake.game.board import YELLOW, Board
from c4drake.robot import GRASP_TRIES
from c4drake.sim.hand import GRASP_REACH, held_chip_offset
from planning.planner import ColumnPlanner

OFF = RigidTransform([0, 0, 0.02])  # 2 cm up in the feeder's pick frame: across the chip's face


@pytest.fixture
def robot_at_home(robot):
    """The shared robot, board empty and arm at home before and after the test, its plans its own."""
    robot.clear_board()
    yield robot
    robot.station.hand.release(robot.context)
    robot.clear_board()
    robot.plan_afresh()


def cradle_pose(robot) -> RigidTransform:
    st = robot.station
    return st.plant.GetFrameByName("pick", st.plant.GetModelInstanceByName("feeder")).CalcPoseInWorld(
        st.plant_context(robot.context))


def test_suction_takes_hold_only_where_the_cup_meets_the_chip_face(robot_at_home):
    robot = robot_at_home
    st, ctx = robot.station, robot.context
    chip = st.chips.present(ctx, YELLOW)
    far = st.hand.grasp(ctx, chip)  # the arm at home: behind and above the chip
    assert not far.held and far.sideways_m > GRASP_REACH and far.depth_m < -0.04
    assert st.hand.held_chip() is None and st.chips[chip].joint.is_locked(st.plant_context(ctx))

    robot.driver.place(robot.planner.poses.pick)
    near = st.hand.grasp(ctx, chip)
    assert near.held and near.sideways_m < 1e-3 and abs(near.depth_m) < 1e-3 and near.tilt_rad < 0.02
    assert st.hand.held_chip() == chip
    robot.driver.place(robot.planner.poses.lift)
    robot.simulator.AdvanceTo(ctx.get_time() + 0.3)
    X_WTip = st.plant.GetFrameByName("right_suction_tip", st.baxter).CalcPoseInWorld(st.plant_context(ctx))
    X_TipChip = X_WTip.inverse() @ st.chips.pose(ctx, chip)
    assert np.allclose(X_TipChip.translation(), [0, 0, held_chip_offset(st.geometry.chip_thickness)], atol=2e-3)
    assert st.hand.release(ctx) == chip and st.hand.held_chip() is None
    z0 = st.chips.pose(ctx, chip).translation()[2]
    robot.simulator.AdvanceTo(ctx.get_time() + 0.2)
    assert st.chips.pose(ctx, chip).translation()[2] < z0 - 0.03  # it falls (into the cradle) once released


def test_a_pick_planned_2_cm_off_fails_is_said_planned_again_and_lands(robot_at_home):
    robot = robot_at_home
    frames = robot.planner.frames
    robot.planner = ColumnPlanner(replace(frames, pick=frames.pick @ OFF))
    robot.driver.place(robot.planner.home)
    report = robot.robot_move(Board(), 3, YELLOW)
    first, second = report.grasps
    assert not first.held and abs(first.sideways_m - 0.02) < 0.002
    assert second.held and second.sideways_m < 1e-3
    assert len(report.retried) == 1 and "did not take hold of my chip in the feeder" in report.retried[0]
    assert f"{1000 * first.sideways_m:.1f} mm sideways" in report.retried[0]
    assert "so I planned the pick again" in report.retried[0]
    assert report.ok and report.landed_column == 3 and report.message == ""
    assert [e.chip for e in report.executions] == [first.chip] * 2  # the chip left in the cradle, picked again
    expected = Board.from_moves([3])
    assert report.seen_board == expected == robot.station.chips.read_board(robot.context)


def test_three_missed_grasps_leave_the_chip_in_the_cradle_and_the_next_move_takes_it(robot_at_home,
                                                                                      monkeypatch):
    robot = robot_at_home
    known = robot.scene()
    monkeypatch.setattr(robot, "scene", lambda: replace(known, pick=known.pick @ OFF))  # the feeder misplaced
    robot.plan_afresh()
    report = robot.robot_move(Board(), 2, YELLOW)
    assert not report.ok and report.landed_column is None and len(report.grasps) == GRASP_TRIES
    assert not any(g.held for g in report.grasps) and len(report.retried) == GRASP_TRIES - 1
    assert report.message.startswith(f"I could not take hold of my yellow chip in the feeder in {GRASP_TRIES} tries")
    assert report.message.endswith("please put it back in the feeder's cradle")
    assert report.seen_board == Board()  # the camera sees the board as it was
    chip = report.grasps[0].chip
    assert np.allclose(robot.station.chips.pose(robot.context, chip).translation(), cradle_pose(robot).translation(),
                       atol=1e-4)

    monkeypatch.undo()  # the feeder where the robot knows it again
    robot.plan_afresh()
    report = robot.robot_move(Board(), 2, YELLOW)
    assert report.ok and [g.chip for g in report.grasps] == [chip]
    assert report.seen_board == Board.from_moves([2]) == robot.station.chips.read_board(robot.context)
