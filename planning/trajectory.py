"""Joint trajectories for one column move, and their checks before they run.

A move is a chain of rest-to-rest cubic segments (Drake's
`PiecewisePolynomial.CubicHermite` with zero knot velocities) through the IK
waypoints: the arm stops exactly at the pick and the release, which is what
makes the release accurate, and each segment's duration is the shortest that
keeps every joint under a fraction of its velocity limit and under an
acceleration bound the PD actuators track well. The whole trajectory is then
sampled and every sample's distance to the board, table and feeder is asked
from SceneGraph.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pydrake.trajectories import PiecewisePolynomial

from planning.ik import ColumnPoses
from planning.model import PlanningModel

VELOCITY_FRACTION = 0.8     # of each joint's published velocity limit
ACCELERATION_LIMIT = 6.0    # rad/s^2, every joint
MIN_SEGMENT_S = 0.12
DWELL_S = 0.04              # rest at pick and release so the suction acts on a still arm
SAMPLE_S = 0.01
CHECK_CLEARANCE = 0.01      # m, required away from the pick and the release


@dataclass(frozen=True)
class Waypoint:
    name: str
    q: np.ndarray
    contact: bool = False    # segments ending or starting here may touch (pick, release)


@dataclass
class MovePlan:
    column: int
    trajectory: PiecewisePolynomial          # right-arm joints over [0, duration]
    grasp_time: float
    release_time: float
    segments: list[tuple[str, float, float, bool]]   # name, t0, t1, contact-exempt
    report: dict = field(default_factory=dict)

    @property
    def duration(self) -> float:
        return self.trajectory.end_time()


def segment_duration(q0: np.ndarray, q1: np.ndarray, velocity_limits: np.ndarray) -> float:
    """Shortest rest-to-rest cubic time: peak speed 1.5 dq/T, peak acceleration 6 dq/T^2."""
    dq = np.abs(np.asarray(q1) - np.asarray(q0))
    t_vel = np.max(1.5 * dq / (VELOCITY_FRACTION * velocity_limits))
    t_acc = np.max(np.sqrt(6 * dq / ACCELERATION_LIMIT))
    return float(max(MIN_SEGMENT_S, t_vel, t_acc))


def move_waypoints(poses: ColumnPoses) -> list[Waypoint]:
    return [
        Waypoint("home", poses.home),
        Waypoint("pick", poses.pick, contact=True),
        Waypoint("pick_dwell", poses.pick, contact=True),
        Waypoint("lift", poses.lift),
        Waypoint("hover", poses.hover),
        Waypoint("release", poses.release, contact=True),
        Waypoint("release_dwell", poses.release, contact=True),
        Waypoint("retreat", poses.hover),
        Waypoint("home", poses.home),
    ]


def plan_move(model: PlanningModel, poses: ColumnPoses) -> MovePlan:
    """Times the waypoints into one trajectory and checks it (see `check_move`)."""
    points = move_waypoints(poses)
    times = [0.0]
    segments = []
    for a, b in zip(points, points[1:]):
        dwell = a.name + "_dwell" == b.name
        dt = DWELL_S if dwell else segment_duration(a.q, b.q, model.velocity_limits)
        segments.append((f"{a.name}->{b.name}", times[-1], times[-1] + dt, a.contact or b.contact))
        times.append(times[-1] + dt)
    samples = np.column_stack([p.q for p in points])
    traj = PiecewisePolynomial.CubicHermite(np.array(times), samples, np.zeros_like(samples))
    names = [p.name for p in points]
    plan = MovePlan(poses.column, traj, grasp_time=times[names.index("pick_dwell")],
                    release_time=times[names.index("release_dwell")], segments=segments)
    plan.report = check_move(model, plan)
    return plan


def check_move(model: PlanningModel, plan: MovePlan) -> dict:
    """Samples the trajectory: joint-limit margin, peak speed ratio, and the
    minimum clearance away from contact (pick/release) and during contact."""
    traj = plan.trajectory
    vel = traj.derivative(1)
    free_min = {"board": np.inf, "table": np.inf, "feeder": np.inf, "self": np.inf}
    contact_min = dict(free_min)
    limit_margin = np.inf
    speed_ratio = 0.0
    for name, t0, t1, contact in plan.segments:
        n = max(2, int(np.ceil((t1 - t0) / SAMPLE_S)) + 1)
        for t in np.linspace(t0, t1, n):
            q = traj.value(t).ravel()
            limit_margin = min(limit_margin, float(np.min(q - model.lower)), float(np.min(model.upper - q)))
            speed_ratio = max(speed_ratio, float(np.max(np.abs(vel.value(t).ravel()) / model.velocity_limits)))
            target = contact_min if contact else free_min
            for k, d in model.clearances(q).items():
                target[k] = min(target[k], d)
    free_clearance = min(free_min["board"], free_min["table"], free_min["feeder"])
    contact_clearance = min(contact_min["board"], contact_min["table"])
    return {
        "limits_ok": limit_margin >= 0.0,
        "limit_margin_rad": limit_margin,
        "peak_speed_ratio": speed_ratio,
        "min_clearance_m": free_clearance,
        "min_self_clearance_m": min(free_min["self"], contact_min["self"]),
        "contact_clearance_m": contact_clearance,
        "collision_free": (free_clearance >= CHECK_CLEARANCE and contact_clearance >= -1e-3
                           and min(free_min["self"], contact_min["self"]) > 0.0),
    }
