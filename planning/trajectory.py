"""Joint trajectories for one column move, and their checks before they run.

A move is a chain of straight joint-space segments through the IK waypoints,
each time-optimal rest-to-rest under Baxter's joint velocity limits (a
fraction of them) and an acceleration bound the PD actuators track well. At
the via points (lift, hover, retreat) consecutive segments overlap, which cuts
the corner a little; the arm still stops exactly at the pick and the release,
which is what makes the release accurate. The sum is held exactly in one Drake
`PiecewisePolynomial.CubicHermite`. The whole trajectory is then sampled and
every sample's distance to the board, table and feeder (and the arm's to the
rest of the robot) is asked from SceneGraph before it may run.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pydrake.trajectories import PiecewisePolynomial

from planning.ik import ColumnPoses
from planning.model import PlanningModel

VELOCITY_FRACTION = 0.9     # of each joint's published velocity limit
ACCELERATION_LIMIT = 12.0   # rad/s^2, every joint
MIN_SEGMENT_S = 0.12
DWELL_S = 0.04              # rest at pick and release so the suction acts on a still arm
SAMPLE_S = 0.01
CHECK_CLEARANCE = 0.01      # m, required away from the pick and the release
VIA_POINTS = ("lift", "hover", "retreat")
BLEND_FRACTIONS = (0.8, 0.4, 0.0)   # overlap of consecutive segments at via points, tried in turn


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


def _segment(a: Waypoint, b: Waypoint, velocity_limits: np.ndarray) -> PiecewisePolynomial:
    knots = ([(0.0, a.q, 0 * a.q), (DWELL_S, b.q, 0 * b.q)] if a.name + "_dwell" == b.name
             else segment_knots(a.q, b.q, velocity_limits))
    return PiecewisePolynomial.CubicHermite(np.array([k[0] for k in knots]), np.column_stack([k[1] for k in knots]),
                                            np.column_stack([k[2] for k in knots]))


def _ramp_times(seg: PiecewisePolynomial) -> tuple[float, float]:
    """(acceleration time at the start, deceleration time at the end) of a rest-to-rest segment."""
    breaks = seg.get_segment_times()
    return breaks[1] - breaks[0], breaks[-1] - breaks[-2]


def _superpose(segments: list[PiecewisePolynomial], starts: list[float], q0: np.ndarray) -> PiecewisePolynomial:
    """q(t) = q0 + the sum of every segment's displacement so far.

    Between the union of all segments' (shifted) breaks each displacement is
    a polynomial of degree <= 2, so a cubic Hermite through exact values and
    velocities at those breaks reproduces the sum exactly."""
    breaks = sorted({round(t0 + t, 12) for seg, t0 in zip(segments, starts) for t in seg.get_segment_times()})
    values, slopes = [], []
    for t in breaks:
        q, v = np.array(q0, dtype=float), np.zeros(len(q0))
        for seg, t0 in zip(segments, starts):
            local = min(max(t - t0, 0.0), seg.end_time())
            q += seg.value(local).ravel() - seg.value(0.0).ravel()
            if 0.0 < t - t0 < seg.end_time():
                v += seg.EvalDerivative(local, 1).ravel()
        values.append(q)
        slopes.append(v)
    return PiecewisePolynomial.CubicHermite(np.array(breaks), np.column_stack(values), np.column_stack(slopes))


def _schedule(points: list[Waypoint], segments: list[PiecewisePolynomial], blends: dict[int, float]) -> list[float]:
    """Start time of each segment; segment i+1 starts `blends[i]` of the shorter of
    segment i's deceleration and its own acceleration before segment i ends."""
    starts = [0.0]
    for i in range(len(segments) - 1):
        decel = _ramp_times(segments[i])[1]
        accel = _ramp_times(segments[i + 1])[0]
        starts.append(starts[-1] + segments[i].end_time() - blends.get(i, 0.0) * min(decel, accel))
    return starts


def plan_move(model: PlanningModel, poses: ColumnPoses) -> MovePlan:
    """Times the waypoints into one trajectory and checks it (see `check_move`).

    The arm stops at home, the pick and the release; at the via points (lift,
    hover, retreat) the next segment starts while the last one is still slowing
    down, which cuts the corner a little and saves time. A blend is kept only if
    the checked trajectory stays within the speed limits and clearances;
    otherwise it is halved and finally dropped."""
    points = move_waypoints(poses)
    segments = [_segment(a, b, model.velocity_limits) for a, b in zip(points, points[1:])]
    via = [i for i, p in enumerate(points[1:-1]) if p.name in VIA_POINTS]
    plan = None
    for fraction in BLEND_FRACTIONS:
        blends = {i: fraction for i in via}
        starts = _schedule(points, segments, blends)
        traj = _superpose(segments, starts, points[0].q)
        names = []
        for i, (a, b) in enumerate(zip(points, points[1:])):
            names.append((f"{a.name}->{b.name}", starts[i], starts[i] + segments[i].end_time(),
                          a.contact or b.contact))
        arrival = {b.name: starts[i] + segments[i].end_time() for i, b in reversed(list(enumerate(points[1:])))}
        plan = MovePlan(poses.column, traj, grasp_time=arrival["pick_dwell"],
                        release_time=arrival["release_dwell"], segments=names)
        plan.report = check_move(model, plan)
        plan.report["blend_fraction"] = fraction
        if plan.report["peak_speed_ratio"] <= 1.0 and plan.report["collision_free"]:
            break
    return plan


def contact_windows(segments: list[tuple[str, float, float, bool]]) -> list[tuple[float, float]]:
    """Closed time intervals when only pick/release (contact) segments are under way."""
    out = []
    for i, (_, t0, t1, contact) in enumerate(segments):
        if not contact:
            continue
        lo = max([t0] + [s[2] for s in segments[:i] if not s[3]])
        hi = min([t1] + [s[1] for s in segments[i + 1:] if not s[3]])
        if hi <= lo:
            continue
        if out and lo <= out[-1][1] + 1e-12:
            out[-1] = (out[-1][0], max(out[-1][1], hi))
        else:
            out.append((lo, hi))
    return out


def check_move(model: PlanningModel, plan: MovePlan) -> dict:
    """Samples the trajectory: joint-limit margin, peak speed ratio, and the
    minimum clearance away from contact (pick/release) and during contact."""
    traj = plan.trajectory
    free_min = {"board": np.inf, "table": np.inf, "feeder": np.inf, "self": np.inf}
    contact_min = dict(free_min)
    limit_margin = np.inf
    # Velocity is piecewise linear in time: its extremes are at the breaks.
    speed_ratio = max(float(np.max(np.abs(traj.EvalDerivative(t, 1).ravel()) / model.velocity_limits))
                      for t in traj.get_segment_times())
    windows = contact_windows(plan.segments)
    edges = [t for w in windows for t in w]
    times = np.union1d(np.linspace(0, traj.end_time(), int(np.ceil(traj.end_time() / SAMPLE_S)) + 1), edges)
    for t in times:
        q = traj.value(t).ravel()
        limit_margin = min(limit_margin, float(np.min(q - model.lower)), float(np.min(model.upper - q)))
        target = contact_min if any(lo <= t <= hi for lo, hi in windows) else free_min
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
