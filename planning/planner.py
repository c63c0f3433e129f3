"""Column moves, planned once per column and kept: IK poses, the timed
trajectory and its pre-run check (limits, speeds, sampled clearance)."""
from __future__ import annotations

import numpy as np
from pydrake.math import RigidTransform

from planning.ik import PoseCache
from planning.model import PlanningModel, SceneFrames
from planning.trajectory import MovePlan, PlanningError, plan_move


class ColumnPlanner:
    """Plans for one scene (board at one pose); plans are cached and deterministic."""

    def __init__(self, frames: SceneFrames):
        self.frames = frames
        self.model = PlanningModel(frames)
        self.poses = PoseCache(self.model)
        self._plans: dict[int, MovePlan] = {}

    @property
    def home(self) -> np.ndarray:
        return self.poses.home

    def plan(self, column: int) -> MovePlan:
        """The checked move for `column`; raises PlanningError if it is not safe to run."""
        if column not in self._plans:
            plan = plan_move(self.model, self.poses.column(column))
            if not (plan.report["limits_ok"] and plan.report["collision_free"]):
                raise PlanningError(f"column {column}: the planned move fails its check {plan.report}")
            self._plans[column] = plan
        return self._plans[column]

    def slot_line_distance(self, column: int, p_W: np.ndarray) -> float:
        """Distance of a point from the centre line of slot `column` as planned to."""
        return slot_line_distance(self.frames.slot_poses[column], p_W)


def slot_line_distance(X_W_slot: RigidTransform, p_W: np.ndarray) -> float:
    """Horizontal distance of a point from a slot's vertical centre line (the x, y
    offsets in the slot frame)."""
    p = X_W_slot.inverse() @ np.asarray(p_W)
    return float(np.hypot(p[0], p[1]))
