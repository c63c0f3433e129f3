"""Joint trajectories for one column move, and their checks before they run.

A move visits home, the pick, the lift, the hover, the release, the hover again
(retreat) and home. The arm stops at home, at the pick and at the release, and
rests there for DWELL_S so the suction acts on a still arm; it passes through the
via points (lift, hover, retreat) without stopping. Each stretch between two stops
is a geometric path: straight joint-space lines between its waypoints, each corner
at a via point rounded by a quadratic blend tangent to both lines, so the path's
direction never jumps. Drake's TOPPRA (time-optimal path parameterization by
reachability analysis) then times each path as fast as the limits allow: Baxter's
published joint velocity limits and effort limits (fractions of them, for tracking
headroom) and the acceleration limits of ACCELERATION_LIMITS, which we chose (Baxter
publishes none; docs/drake.md says why these). The timed move is held in one
`PiecewisePolynomial.CubicHermite` through the path's exact positions and velocities
at TOPPRA's grid times. The whole trajectory is then sampled and every sample's
distance to the board, table and feeder (and the arm's to the rest of the robot) is
asked from SceneGraph before it may run; blends that cut a corner too close shrink,
then go (the arm then stops at every waypoint).
"""
from __future__ import annotations

import logging
from dataclasses import dataclass, field
from itertools import pairwise

import numpy as np
from pydrake.multibody.optimization import CalcGridPointsOptions, Toppra
from pydrake.trajectories import PiecewisePolynomial

from planning.ik import ColumnPoses
from planning.model import RIGHT_ARM, PlanningModel

VELOCITY_FRACTION = 0.95    # of each joint's published velocity limit
EFFORT_FRACTION = 0.6       # of each motor's published effort limit, for the feedforward alone
# rad/s^2 per right-arm joint (s0, s1, e0, e1, w0, w1, w2): shoulder and elbow as the
# PD actuators track within a fraction of a millimetre at the cup, the light wrist twice that.
ACCELERATION_LIMITS = np.array([20.0, 20.0, 20.0, 20.0, 40.0, 40.0, 40.0])
DWELL_S = 0.04              # rest at pick and release; the suction switches halfway through
SAMPLE_S = 0.01
CHECK_CLEARANCE = 0.01      # m, required away from the pick and the release
VIA_POINTS = ("lift", "hover", "retreat")
# Blend radius at a via point, as a fraction of half the shorter line at that corner, tried in turn.
BLEND_FRACTIONS = (0.9, 0.45, 0.0)
GRID = CalcGridPointsOptions(max_err=1e-3, max_iter=100, max_seg_length=0.02, min_points=40)
ACCELERATION_TOLERANCE = 1.01   # checked peak over ACCELERATION_LIMITS a plan may reach
KNOT_SIDE = 1e-4            # path length (rad) between a curvature jump and the grid points beside it


class PlanningError(RuntimeError):
    """A move cannot be timed, or fails its check before running (collision, limits)."""


@dataclass(frozen=True)
class Waypoint:
    name: str
    q: np.ndarray
    contact: bool = False    # lines ending or starting here may touch (pick, release)

    @property
    def via(self) -> bool:
        return self.name in VIA_POINTS


@dataclass
class MovePlan:
    column: int
    trajectory: PiecewisePolynomial          # right-arm joints over [0, duration]
    grasp_time: float                        # suction on, halfway through the rest at the pick
    release_time: float                      # suction off, halfway through the rest at the release
    segments: list[tuple[str, float, float, bool]]   # name, t0, t1, contact-exempt
    report: dict = field(default_factory=dict)

    @property
    def duration(self) -> float:
        return self.trajectory.end_time()


def move_waypoints(poses: ColumnPoses) -> list[Waypoint]:
    return [
        Waypoint("home", poses.home),
        Waypoint("pick", poses.pick, contact=True),
        Waypoint("lift", poses.lift),
        Waypoint("hover", poses.hover),
        Waypoint("release", poses.release, contact=True),
        Waypoint("retreat", poses.hover),
        Waypoint("home", poses.home),
    ]


@dataclass(frozen=True)
class Piece:
    """One stretch of a geometric path over path length [s0, s1]: a line or a corner's blend."""
    name: str
    s0: float
    s1: float
    contact: bool


@dataclass(frozen=True)
class Path:
    """A stop-to-stop joint-space path q(s), s in [0, length], |dq/ds| = 1 on its lines."""
    q: PiecewisePolynomial       # all plant positions
    pieces: list[Piece]

    @property
    def length(self) -> float:
        return self.q.end_time()


def blended_path(model: PlanningModel, points: list[Waypoint], fraction: float) -> Path:
    """Lines through `points` (stops at both ends, vias between) with each via's corner
    replaced by a quadratic blend of radius `fraction` times half the shorter line there.

    A cubic Hermite through the knots' exact positions and unit directions reproduces
    both the lines (degree 1) and the blends (degree 2) exactly."""
    qs = [model.full_q(p.q) for p in points]
    lengths = [float(np.linalg.norm(b - a)) for a, b in pairwise(qs)]
    if min(lengths) < 1e-9:
        raise PlanningError(f"waypoints {[p.name for p in points]} repeat a pose")
    dirs = [(b - a) / n for a, b, n in zip(qs, qs[1:], lengths)]
    radii = [0.0] + [fraction * 0.5 * min(lengths[i - 1], lengths[i]) for i in range(1, len(points) - 1)] + [0.0]
    s, knots, slopes, pieces = 0.0, [qs[0]], [dirs[0]], []
    for i, (a, b) in enumerate(pairwise(points)):
        line = lengths[i] - radii[i] - radii[i + 1]
        pieces.append(Piece(f"{a.name}->{b.name}", s, s + line, a.contact or b.contact))
        s += line
        knots.append(qs[i + 1] - radii[i + 1] * dirs[i])
        slopes.append(dirs[i])
        if i + 1 < len(points) - 1:
            pieces.append(Piece(f"{b.name} (blend)", s, s + 2 * radii[i + 1], b.contact))
            s += 2 * radii[i + 1]
            knots.append(qs[i + 1] + radii[i + 1] * dirs[i + 1])
            slopes.append(dirs[i + 1])
    breaks = np.array([0.0] + [p.s1 for p in pieces])
    return Path(PiecewisePolynomial.CubicHermite(breaks, np.column_stack(knots), np.column_stack(slopes)), pieces)


def joint_limits(model: PlanningModel) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(velocity, acceleration, effort) bounds for every plant joint, as TOPPRA takes them;
    the joints that do not move keep their published velocity and effort limits."""
    velocity = VELOCITY_FRACTION * model.plant.GetVelocityUpperLimits()
    acceleration = np.full(model.plant.num_velocities(), float(np.max(ACCELERATION_LIMITS)))
    acceleration[model.right_v_index] = ACCELERATION_LIMITS
    return velocity, acceleration, EFFORT_FRACTION * model.effort_limits


def time_path(model: PlanningModel, path: Path) -> PiecewisePolynomial:
    """s(t): the fastest rest-to-rest traversal of `path` within `joint_limits`.

    TOPPRA's forward pass is numerically fragile where the path's curvature jumps (a line
    meets a blend): the grid first holds those knots, so the limits hold exactly across
    them; when that fails, grid points just beside them; then its own grid alone (where
    the limits may be exceeded within a blend, which `check_move` reports)."""
    knots = np.array(path.q.get_segment_times())[1:-1]
    grid = Toppra.CalcGridPoints(path.q, GRID)
    beside = np.concatenate([knots - KNOT_SIDE, knots + KNOT_SIDE])
    velocity, acceleration, effort = joint_limits(model)
    drake_log = logging.getLogger("drake")
    level = drake_log.level
    drake_log.setLevel(logging.CRITICAL)   # a failed attempt logs an error; the next grid follows
    try:
        for points in (np.union1d(grid, knots), np.union1d(grid, beside), grid):
            toppra = Toppra(path.q, model.plant, points)
            toppra.AddJointVelocityLimit(-velocity, velocity)
            toppra.AddJointAccelerationLimit(-acceleration, acceleration)
            toppra.AddJointTorqueLimit(-effort, effort)
            s = toppra.SolvePathParameterization()
            if s is not None:
                return s
    finally:
        drake_log.setLevel(level)
    raise PlanningError(f"TOPPRA found no timing for the path {path.pieces[0].name} ... {path.pieces[-1].name}")


def _runs(points: list[Waypoint], fraction: float) -> list[list[Waypoint]]:
    """The waypoints split at the stops (every waypoint is a stop when nothing blends)."""
    runs, run = [], [points[0]]
    for p in points[1:]:
        run.append(p)
        if not (p.via and fraction > 0.0) or p is points[-1]:
            runs.append(run)
            run = [p]
    return runs


def timed_move(model: PlanningModel, points: list[Waypoint], fraction: float) -> tuple[
        PiecewisePolynomial, list[tuple[str, float, float, bool]], dict[str, float]]:
    """The move through `points`: each run between stops timed by TOPPRA, a dwell after
    each contact stop; returns the right-arm trajectory, its timed pieces and the middle
    of each contact stop's dwell (when the suction switches: the arm has stopped and
    does not move again before the next control step)."""
    times, values, slopes = [0.0], [points[0].q], [np.zeros(len(RIGHT_ARM))]
    segments, dwell_middles = [], {}
    t0 = 0.0
    for run in _runs(points, fraction):
        path = blended_path(model, run, fraction)
        s = time_path(model, path)
        ts = s.get_segment_times()
        s_of_t = np.clip(s.vector_values(ts)[0], 0.0, path.length)
        sdot = s.derivative(1).vector_values(ts)[0]
        q = path.q.vector_values(s_of_t)[model.right_index]
        qdot = path.q.derivative(1).vector_values(s_of_t)[model.right_index] * sdot
        for k in range(1, len(ts) - 1):
            times.append(t0 + ts[k])
            values.append(q[:, k])
            slopes.append(qdot[:, k])
        t_end = t0 + ts[-1]
        for piece in path.pieces:
            segments.append((piece.name, t0 + float(np.interp(piece.s0, s_of_t, ts)),
                             t0 + float(np.interp(piece.s1, s_of_t, ts)), piece.contact))
        stop = run[-1]
        times.append(t_end)
        values.append(stop.q)
        slopes.append(np.zeros(len(RIGHT_ARM)))
        if stop.contact:
            segments.append((f"{stop.name} (dwell)", t_end, t_end + DWELL_S, True))
            t_end += DWELL_S
            times.append(t_end)
            values.append(stop.q)
            slopes.append(np.zeros(len(RIGHT_ARM)))
            dwell_middles[stop.name] = t_end - DWELL_S / 2
        t0 = t_end
    traj = PiecewisePolynomial.CubicHermite(np.array(times), np.column_stack(values), np.column_stack(slopes))
    return traj, segments, dwell_middles


def plan_move(model: PlanningModel, poses: ColumnPoses) -> MovePlan:
    """Times the waypoints into one trajectory and checks it (see `check_move`).

    Blends are tried largest first; one is kept only if TOPPRA times it and the checked
    trajectory stays within the speed and acceleration limits and the clearances;
    otherwise they shrink and finally go. Raises PlanningError when not even the
    unblended move can be timed."""
    points = move_waypoints(poses)
    plan, failure = None, None
    for fraction in BLEND_FRACTIONS:
        try:
            traj, segments, switches = timed_move(model, points, fraction)
        except PlanningError as e:
            failure = e
            continue
        plan = MovePlan(poses.column, traj, grasp_time=switches["pick"], release_time=switches["release"],
                        segments=segments)
        plan.report = check_move(model, plan)
        plan.report["blend_fraction"] = fraction
        if within_limits(plan.report) and plan.report["collision_free"]:
            break
    if plan is None:
        raise PlanningError(f"column {poses.column}: {failure}")
    return plan


def within_limits(report: dict) -> bool:
    """The checked speeds within the published limits, accelerations within ours (up to
    the cubic's rounding between TOPPRA's grid times)."""
    return report["peak_speed_ratio"] <= 1.0 and report["peak_acceleration_ratio"] <= ACCELERATION_TOLERANCE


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
    """Samples the trajectory: joint-limit margin, peak speed and acceleration ratios,
    and the minimum clearance away from contact (pick/release) and during contact."""
    traj = plan.trajectory
    free_min = {"board": np.inf, "table": np.inf, "feeder": np.inf, "self": np.inf}
    contact_min = dict(free_min)
    windows = contact_windows(plan.segments)
    edges = [t for w in windows for t in w]
    times = np.union1d(np.linspace(0, traj.end_time(), int(np.ceil(traj.end_time() / SAMPLE_S)) + 1), edges)
    # Between knots the speed is a quadratic in time: its knots and midpoints bound it closely.
    knots = np.array(traj.get_segment_times())
    dense = np.union1d(times, np.concatenate([knots, 0.5 * (knots[1:] + knots[:-1])]))
    speed_ratio = float(np.max(np.abs(traj.derivative(1).vector_values(dense)) / model.velocity_limits[:, None]))
    accel_ratio = float(np.max(np.abs(traj.derivative(2).vector_values(dense)) / ACCELERATION_LIMITS[:, None]))
    qs = traj.vector_values(times)
    limit_margin = float(min(np.min(qs - model.lower[:, None]), np.min(model.upper[:, None] - qs)))
    for t, q in zip(times, qs.T):
        target = contact_min if any(lo <= t <= hi for lo, hi in windows) else free_min
        for k, d in model.clearances(q).items():
            target[k] = min(target[k], d)
    free_clearance = min(free_min["board"], free_min["table"], free_min["feeder"])
    contact_clearance = min(contact_min["board"], contact_min["table"])
    return {
        "limits_ok": limit_margin >= 0.0,
        "limit_margin_rad": limit_margin,
        "peak_speed_ratio": speed_ratio,
        "peak_acceleration_ratio": accel_ratio,
        "min_clearance_m": free_clearance,
        "min_self_clearance_m": min(free_min["self"], contact_min["self"]),
        "contact_clearance_m": contact_clearance,
        "collision_free": (free_clearance >= CHECK_CLEARANCE and contact_clearance >= -1e-3
                           and min(free_min["self"], contact_min["self"]) > 0.0),
    }
