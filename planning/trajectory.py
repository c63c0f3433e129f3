"""Joint trajectories for one column move, and their checks before they run.

A move is a chain of rest-to-rest straight joint-space segments through the
IK waypoints, each time-optimal under Baxter's joint velocity limits (a
fraction of them) and an acceleration bound the PD actuators track well, held
in one Drake `PiecewisePolynomial.CubicHermite`. The arm stops exactly at the
pick and the release, which is what makes the release accurate. The whole trajectory is then
sampled and every sample's distance to the board, table and feeder is asked
from SceneGraph.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pydrake.trajectories import PiecewisePolynomial

from planning.ik import ColumnPoses
from planning.model import PlanningModel

VELOCITY_FRACTION = 0.9     # of each joint's published velocity limit
ACCELERATION_LIMIT = 8.0    # rad/s^2, every joint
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


def segment_knots(q0: np.ndarray, q1: np.ndarray, velocity_limits: np.ndarray) -> list[tuple[float, np.ndarray, np.ndarray]]:
    """Rest-to-rest straight joint-space segment, time-optimal under per-joint
    velocity limits and a common acceleration bound: a trapezoidal (or
    triangular) speed profile, returned as (time, q, qdot) knots from 0.

    Between these knots the motion is a quadratic or linear in time, which a
    cubic Hermite reproduces exactly, so the knots feed
    `PiecewisePolynomial.CubicHermite` without approximation."""
    dq = np.asarray(q1, dtype=float) - np.asarray(q0, dtype=float)
    span = np.abs(dq)
    if np.max(span) < 1e-9:
        return [(0.0, q0, 0 * dq), (MIN_SEGMENT_S, q1, 0 * dq)]
    moving = span > 1e-9
    sv = float(np.min(VELOCITY_FRACTION * velocity_limits[moving] / span[moving]))   # path speed limit
    sa = float(np.min(ACCELERATION_LIMIT / span[moving]))                             # path acceleration limit
    if sv * sv / sa >= 1.0:   # never reaches cruise speed
        ta = float(np.sqrt(1.0 / sa))
        t_end = max(2 * ta, MIN_SEGMENT_S)
        ta = t_end / 2
        peak = 2.0 / t_end
        return [(0.0, q0, 0 * dq), (ta, q0 + 0.5 * dq, peak * dq), (t_end, q1, 0 * dq)]
    ta = sv / sa
    t_end = max(1.0 / sv + ta, MIN_SEGMENT_S)
    s_a = 0.5 * sa * ta * ta
    return [(0.0, q0, 0 * dq), (ta, q0 + s_a * dq, sv * dq), (t_end - ta, q1 - s_a * dq, sv * dq),
            (t_end, q1, 0 * dq)]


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
    t = 0.0
    knots: list[tuple[float, np.ndarray, np.ndarray]] = [(0.0, points[0].q, np.zeros(len(points[0].q)))]
    segments = []
    arrival: dict[str, float] = {}
    for a, b in zip(points, points[1:]):
        if a.name + "_dwell" == b.name:
            seg = [(0.0, a.q, 0 * a.q), (DWELL_S, b.q, 0 * b.q)]
        else:
            seg = segment_knots(a.q, b.q, model.velocity_limits)
        knots += [(t + dt, q, v) for dt, q, v in seg[1:]]
        segments.append((f"{a.name}->{b.name}", t, t + seg[-1][0], a.contact or b.contact))
        t += seg[-1][0]
        arrival.setdefault(b.name, t)
    traj = PiecewisePolynomial.CubicHermite(np.array([k[0] for k in knots]), np.column_stack([k[1] for k in knots]),
                                            np.column_stack([k[2] for k in knots]))
    plan = MovePlan(poses.column, traj, grasp_time=arrival["pick_dwell"], release_time=arrival["release_dwell"],
                    segments=segments)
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
