"""The trajectory check behind `c4drake check trajectories`: every column's
move planned, checked and executed from the home pose in a fresh simulation.

Pass criteria (issue 6): IK solved, joint limits and speeds respected, at
least 1 cm clearance to board, table and feeder away from the pick and the
release, release error under 3 mm from the slot's centre line, and the chip
comes to rest in the intended column (measured in the plant).
"""
from __future__ import annotations

import time
from dataclasses import asdict, dataclass

import numpy as np
from pydrake.math import RigidTransform

from c4drake.perceive.localise import locate
from c4drake.sim.station import build_station
from planning.execute import ArmDriver
from planning.ik import IkError
from planning.planner import ColumnPlanner, slot_line_distance
from planning.scene_frames import board_body_pose, frames_from_plant
from planning.trajectory import CHECK_CLEARANCE, PlanningError, plan_move

MAX_RELEASE_ERROR_M = 0.003


@dataclass
class ColumnCheck:
    column: int
    ik_ok: bool
    limits_ok: bool
    limit_margin_rad: float
    peak_speed_ratio: float
    min_clearance_m: float
    release_error_m: float
    landed_column: int | None
    wall_s: float
    message: str = ""

    @property
    def passed(self) -> bool:
        return (self.ik_ok and self.limits_ok and self.min_clearance_m >= CHECK_CLEARANCE
                and self.release_error_m < MAX_RELEASE_ERROR_M and self.landed_column == self.column)

    def to_json(self) -> dict:
        d = asdict(self)
        d["passed"] = self.passed
        return {k: (None if isinstance(v, float) and not np.isfinite(v) else v) for k, v in d.items()}


def check_trajectories(columns: list[int] | None = None, board_pose: RigidTransform | None = None,
                       locate_board: bool = False, X_WB_prior: RigidTransform | None = None) -> list[ColumnCheck]:
    """Checks the given columns (default all). With `locate_board` the robot finds the
    board with its camera first (from `X_WB_prior`, default the plant's pose) and plans to
    what it saw; otherwise it plans to the board pose in the model."""
    station = build_station(board_pose=board_pose)
    context = station.create_context()
    plant_context = station.plant_context(context)
    frames = frames_from_plant(station.plant, station.scene_graph, plant_context)
    X_WB_plant = board_body_pose(station.plant, plant_context)
    planner = ColumnPlanner(frames)
    if locate_board:
        ArmDriver(station, station.make_simulator(context, pictures=True), planner.model).place(planner.home)
        fix = locate(station, context, X_WB_prior if X_WB_prior is not None else X_WB_plant)
        planner = ColumnPlanner(frames.with_board_pose(fix.X_WB, X_WB_plant))
    columns = list(range(frames.columns)) if columns is None else columns
    for column in columns:
        if not 0 <= column < frames.columns:
            raise ValueError(f"column {column} is not on the board (0..{frames.columns - 1})")
    out = []
    for column in columns:
        out.append(_check_column(station, planner, column, frames.slot_poses[column]))
    return out


def _check_column(station, planner: ColumnPlanner, column: int, X_W_true_slot: RigidTransform) -> ColumnCheck:
    """One column; the release error is measured from the slot where the board
    really is (the plant), not where the robot believed it to be."""
    t0 = time.perf_counter()
    nan = float("nan")
    try:
        poses = planner.poses.column(column)
    except IkError as e:
        return ColumnCheck(column, False, False, nan, nan, nan, nan, None, time.perf_counter() - t0, str(e))
    try:
        plan = plan_move(planner.model, poses)
    except PlanningError as e:
        return ColumnCheck(column, True, False, nan, nan, nan, nan, None, time.perf_counter() - t0, str(e))
    r = plan.report
    limits_ok = bool(r["limits_ok"] and r["peak_speed_ratio"] <= 1.0)
    if not (limits_ok and r["collision_free"]):
        return ColumnCheck(column, True, limits_ok, r["limit_margin_rad"], r["peak_speed_ratio"],
                           r["min_clearance_m"], nan, None, time.perf_counter() - t0,
                           "not executed: the plan fails its pre-run check")
    context = station.create_context()
    simulator = station.make_simulator(context)
    driver = ArmDriver(station, simulator, planner.model)
    driver.place(planner.home)
    chip = station.chips.present(context, 1 + column % 2)
    ex = driver.run(plan, chip, lambda p: slot_line_distance(X_W_true_slot, p))
    return ColumnCheck(column, True, limits_ok, r["limit_margin_rad"], r["peak_speed_ratio"],
                       r["min_clearance_m"], ex.release_error_m, ex.landed_column, time.perf_counter() - t0)
