"""Inverse kinematics for the suction cup, and the arm's poses for each column.

Every pose is solved with Drake's `InverseKinematics` on the robot-only
planning plant: cup-tip position, cup axis (tip z) along the chip axis the
target needs, joint limits (with a margin), and a minimum distance to the board, table and
feeder (plus the robot itself). SNOPT first, IPOPT as a fallback. A quadratic
cost toward a fixed posture makes the answer unique, so solutions are
reproducible and can be cached per column.
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.solvers import IpoptSolver, SnoptSolver, SolverOptions

from planning.model import RIGHT_UNTUCKED, PlanningModel

POSITION_TOLERANCE = 2e-4   # m, tip position box half-width
AXIS_TOLERANCE = 0.01       # rad, cup axis vs target chip axis
CLEARANCE = 0.015           # m, IK lower bound on distance (checks ask for 0.01 along the path)
CONTACT_CLEARANCE = 0.002   # m, cup and chip above the board at the release
DISTANCE_INFLUENCE = 0.05   # m, pairs farther than this do not enter the constraint
LIMIT_MARGIN = 0.05         # rad kept from every joint limit (tracking room, and no pose on a stop)

PRE_PICK_BACK = 0.05        # m the cup waits behind the presented chip ...
PRE_PICK_UP = 0.01          # m ... and above it, clear of the cradle
LIFT_UP = 0.05              # m the chip is raised out of the feeder
# m between the held chip's lowest point and the slot's top rim: starts here and
# rises until the cup clears the board's funnel (see PoseCache._release_poses).
RELEASE_GAP_START = 0.003
RELEASE_GAP_ITERATIONS = 12
HOVER_UP = 0.04             # m above the release point ...
HOVER_BACK = 0.08           # m ... and behind it, so the carry never crosses the board's rim


class IkError(RuntimeError):
    """No pose satisfies the constraints (with any solver, from the given seed)."""


@dataclass(frozen=True)
class IkSolution:
    q: np.ndarray            # right-arm joints
    solver: str
    solve_ms: float


@dataclass(frozen=True)
class TipTarget:
    """Where the cup tip must be and which way the cup (tip z) must point."""
    name: str
    p_W: np.ndarray
    axis_W: np.ndarray
    min_distance: float | None = CLEARANCE   # None: no distance constraint (the pick, where
                                             # the phantom held chip is the feeder's real chip)


def _program(model: PlanningModel, target: TipTarget, posture: np.ndarray, with_distance: bool):
    plant = model.plant
    ik = InverseKinematics(plant, model.plant_context, with_joint_limits=False)
    q = ik.q()
    prog = ik.get_mutable_prog()
    prog.AddBoundingBoxConstraint(model.lower + LIMIT_MARGIN, model.upper - LIMIT_MARGIN, q[model.right_index])
    tol = np.full(3, POSITION_TOLERANCE)
    ik.AddPositionConstraint(model.tip, np.zeros(3), plant.world_frame(), target.p_W - tol, target.p_W + tol)
    ik.AddAngleBetweenVectorsConstraint(plant.world_frame(), target.axis_W, model.tip, np.array([0.0, 0, 1]),
                                        0.0, AXIS_TOLERANCE)
    if with_distance and target.min_distance is not None:
        ik.AddMinimumDistanceLowerBoundConstraint(target.min_distance, DISTANCE_INFLUENCE)
    prog.AddBoundingBoxConstraint(model.q_fixed, model.q_fixed, q[model.fixed_index])
    prog.AddQuadraticErrorCost(np.eye(len(posture)), posture, q[model.right_index])
    return prog, q


def _options() -> SolverOptions:
    """Iteration caps: a solve that converges does so in a few dozen iterations; a
    stalled one otherwise burns a second before giving up, and we have restarts."""
    options = SolverOptions()
    options.SetOption(SnoptSolver.id(), "Major iterations limit", 120)
    options.SetOption(IpoptSolver.id(), "max_iter", 150)
    return options


def _solve(model: PlanningModel, prog, q, seed_q: np.ndarray, solvers) -> tuple[np.ndarray, str] | None:
    prog.SetInitialGuess(q, model.full_q(seed_q))
    for solver in solvers:
        result = solver.Solve(prog, None, _options())
        if result.is_success():
            return result.GetSolution(q)[model.right_index], solver.solver_id().name()
    return None


def solve_tip(model: PlanningModel, target: TipTarget, seed: np.ndarray,
              posture: np.ndarray = RIGHT_UNTUCKED, fallback: bool = True) -> IkSolution:
    """Right-arm joints that put the cup tip on `target`, near `posture`.

    SNOPT from `seed`. A start far from any
    solution (arm tangled in the obstacles, joints near their limits) can stall
    a local solver (about 5% of uniformly random starts did), so when the
    direct solve fails: a solve without the distance constraint untangles the
    arm and seeds the full problem; failing that, the start moves halfway and
    then all the way to `posture` (a homotopy from wherever the arm is); IPOPT
    is the last resort. Without `fallback`, only the direct SNOPT solve."""
    t0 = time.perf_counter()
    snopt, ipopt = (SnoptSolver(),), (IpoptSolver(),)
    full, q = _program(model, target, posture, with_distance=True)
    found = _solve(model, full, q, seed, snopt)
    if fallback:
        free = _program(model, target, posture, with_distance=False) if target.min_distance is not None else None
        for start in (np.asarray(seed), 0.5 * (np.asarray(seed) + posture), np.asarray(posture)):
            if found is not None:
                break
            untangled = _solve(model, free[0], free[1], start, snopt) if free is not None else None
            found = _solve(model, full, q, untangled[0] if untangled is not None else start, snopt)
        for start in (seed, posture):
            if found is None:
                found = _solve(model, full, q, start, ipopt)
    if found is None:
        raise IkError(f"no IK solution for {target.name} at {np.round(target.p_W, 4).tolist()}")
    return IkSolution(found[0], found[1], 1e3 * (time.perf_counter() - t0))


def _up(X: RigidTransform) -> np.ndarray:
    return X.rotation().col(2)


def pick_targets(model: PlanningModel) -> dict[str, TipTarget]:
    """Pre-pick (behind the presented chip), pick (cup on its back face) and lift."""
    f = model.frames
    X = f.pick
    axis = X.rotation().col(0)
    p_pick = X.translation() - f.held_chip_offset() * axis
    return {
        "pre_pick": TipTarget("pre_pick", p_pick - PRE_PICK_BACK * axis + PRE_PICK_UP * _up(X), axis),
        "pick": TipTarget("pick", p_pick, axis, None),
        "lift": TipTarget("lift", p_pick + LIFT_UP * _up(X), axis),
    }


def column_targets(model: PlanningModel, column: int, gap: float) -> dict[str, TipTarget]:
    """Release (held chip just above slot `column`, its axis along the board's
    x), `gap` above the rim, and hover (above and behind the release point, on
    the robot's side)."""
    f = model.frames
    X = f.slot_poses[column]
    axis = X.rotation().col(0)
    chip_centre = X.translation() + (f.chip_radius + gap) * _up(X)
    p_release = chip_centre - f.held_chip_offset() * axis
    return {
        "hover": TipTarget(f"hover_{column}", p_release + HOVER_UP * _up(X) - HOVER_BACK * axis, axis),
        "release": TipTarget(f"release_{column}", p_release, axis, CONTACT_CLEARANCE),
    }


@dataclass(frozen=True)
class ColumnPoses:
    """Joint configurations of one column's move, in the order the arm visits them."""
    column: int
    home: np.ndarray
    pick: np.ndarray
    lift: np.ndarray
    hover: np.ndarray
    release: np.ndarray
    solve_ms: float
    solvers: tuple[str, ...]


class PoseCache:
    """Solves the shared pick poses once and each column's poses on first use.

    Seeds are fixed (the home pose, then the previous waypoint), so the same
    model always gives the same joint values. The pick poses prefer the arm
    shape that hovers over the middle column: the carry to any column then
    needs less shoulder travel (measured: 1.52 instead of 1.77 s for the carry
    and the return, the two longest segments of a move).
    """

    def __init__(self, model: PlanningModel):
        self.model = model
        t = pick_targets(model)
        middle = column_targets(model, model.frames.columns // 2, RELEASE_GAP_START)["hover"]
        carry_shape = solve_tip(model, middle, RIGHT_UNTUCKED)
        pre = solve_tip(model, t["pre_pick"], carry_shape.q, posture=carry_shape.q)
        pick = solve_tip(model, t["pick"], pre.q, posture=pre.q)
        lift = solve_tip(model, t["lift"], pick.q, posture=pick.q)
        self.home, self.pick, self.lift = pre.q, pick.q, lift.q
        self._pick_ms = carry_shape.solve_ms + pre.solve_ms + pick.solve_ms + lift.solve_ms
        self._pick_solvers = (pre.solver, pick.solver, lift.solver)
        self._columns: dict[int, ColumnPoses] = {}

    def column(self, column: int) -> ColumnPoses:
        if not 0 <= column < self.model.frames.columns:
            raise ValueError(f"column {column} is not on the board (0..{self.model.frames.columns - 1})")
        if column not in self._columns:
            hover, release = self._release_poses(column)
            self._columns[column] = ColumnPoses(
                column, self.home, self.pick, self.lift, hover.q, release.q,
                self._pick_ms + hover.solve_ms + release.solve_ms,
                self._pick_solvers + (hover.solver, release.solver))
        return self._columns[column]

    def _release_poses(self, column: int) -> tuple[IkSolution, IkSolution]:
        """Hover and release at the lowest release gap at which the cup and the
        held chip clear the board (its funnel) by CONTACT_CLEARANCE.

        The cup, hand and chip are symmetric about the cup axis, so their
        clearance depends only on the tip target: a fast IK without distance
        constraints finds a configuration, SceneGraph measures the clearance, and
        the gap rises until it is enough; the final poses then get the full
        distance constraint."""
        gap = RELEASE_GAP_START
        for _ in range(RELEASE_GAP_ITERATIONS):
            t = column_targets(self.model, column, gap)
            probe = TipTarget(t["release"].name, t["release"].p_W, t["release"].axis_W, None)
            q = solve_tip(self.model, probe, self.lift).q
            clearance = self.model.clearances(q)["board"]
            if clearance >= CONTACT_CLEARANCE + 2e-4:
                break
            gap += CONTACT_CLEARANCE + 5e-4 - clearance
        hover = solve_tip(self.model, t["hover"], self.lift)
        release = solve_tip(self.model, t["release"], hover.q, posture=hover.q)
        return hover, release
