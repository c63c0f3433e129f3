"""Arm planning on the real Drake models: URDF, IK, trajectories, and the
trajectory check executed in the station (issue 6 acceptance)."""
from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.plant import MultibodyPlant

from c4drake.sim.scenario import ROBOT, load_scenario, scene_parser
from c4drake.sim.station import build_station
from planning.check import MAX_RELEASE_ERROR_M, check_trajectories
from planning.ik import AXIS_TOLERANCE, POSITION_TOLERANCE, PoseCache, column_targets, pick_targets, solve_tip
from planning.model import PlanningModel
from planning.planner import ColumnPlanner
from planning.scene_frames import frames_from_plant
from planning.trajectory import ACCELERATION_LIMITS, ACCELERATION_TOLERANCE, CHECK_CLEARANCE

# Published values (docs/baxter.md): lower, upper, velocity, effort.
PUBLISHED = {
    "s0": (-1.70168, 1.70168, 1.5, 50), "s1": (-2.147, 1.047, 1.5, 100), "e0": (-3.05418, 3.05418, 1.5, 50),
    "e1": (-0.05, 2.618, 1.5, 50), "w0": (-3.059, 3.059, 4.0, 15), "w1": (-1.5708, 2.094, 4.0, 15),
    "w2": (-3.059, 3.059, 4.0, 15),
}
MASSES = {"upper_shoulder": 5.70044, "lower_shoulder": 3.22698, "upper_elbow": 4.31272, "lower_elbow": 2.07206,
          "upper_forearm": 2.24665, "lower_forearm": 1.60979, "wrist": 0.35093, "hand": 0.19125}


@pytest.fixture(scope="module")
def frames(robot_station):
    context = robot_station.create_context()
    return frames_from_plant(robot_station.plant, robot_station.scene_graph, robot_station.plant_context(context))


@pytest.fixture(scope="module")
def planner(frames):
    return ColumnPlanner(frames)


def test_urdf_has_the_published_kinematics_limits_and_actuators():
    plant = MultibodyPlant(0.001)
    (baxter,) = scene_parser(plant).AddModelsFromUrl(load_scenario().model_url(ROBOT))
    plant.Finalize()
    for side in ("right", "left"):
        for j, (lo, hi, vel, eff) in PUBLISHED.items():
            joint = plant.GetJointByName(f"{side}_{j}", baxter)
            assert joint.position_lower_limits()[0] == pytest.approx(lo)
            assert joint.position_upper_limits()[0] == pytest.approx(hi)
            assert joint.velocity_upper_limits()[0] == pytest.approx(vel)
            actuator = plant.GetJointActuatorByName(f"{side}_{j}_motor", baxter)
            assert actuator.effort_limit() == pytest.approx(eff)
            assert actuator.has_controller() and actuator.get_controller_gains().p > 0
        for link, mass in MASSES.items():
            assert plant.GetBodyByName(f"{side}_{link}", baxter).default_mass() == pytest.approx(mass)
    assert plant.HasJointNamed("head_pan", baxter)
    context = plant.CreateDefaultContext()
    X_hand_tip = plant.CalcRelativeTransform(context, plant.GetFrameByName("right_hand"),
                                             plant.GetFrameByName("right_suction_tip"))
    np.testing.assert_allclose(X_hand_tip.translation(), [0, 0, 0.08], atol=1e-9)
    np.testing.assert_allclose(X_hand_tip.rotation().matrix(), np.eye(3), atol=1e-9)
    # The arm's published reach: all joints zero puts the hand about 1 m from s1's axis, 45 deg out.
    p_s1 = plant.GetFrameByName("right_lower_shoulder").CalcPoseInWorld(context).translation()
    p_hand = plant.GetFrameByName("right_hand").CalcPoseInWorld(context).translation()
    assert 0.9 < np.linalg.norm(p_hand - p_s1) < 1.1
    assert math.degrees(math.atan2(p_hand[1] - p_s1[1], p_hand[0] - p_s1[0])) == pytest.approx(-45, abs=1)


def _assert_reaches(model: PlanningModel, target, q: np.ndarray) -> None:
    X = model.tip_pose(q)
    assert np.max(np.abs(X.translation() - target.p_W)) <= POSITION_TOLERANCE + 1e-5
    angle = math.acos(np.clip(X.rotation().col(2) @ target.axis_W, -1, 1))
    assert angle <= AXIS_TOLERANCE + 2e-5          # solver feasibility tolerance
    assert np.all(q >= model.lower - 1e-6) and np.all(q <= model.upper + 1e-6)
    if target.min_distance is not None:
        c = model.clearances(q)
        assert min(c.values()) >= target.min_distance - 1e-4, c


def test_ik_converges_from_20_random_start_poses_for_every_column(planner):
    model = planner.model
    gaps = {}
    for column in range(model.frames.columns):
        X_release = model.tip_pose(planner.poses.column(column).release)
        slot = model.frames.slot_poses[column]
        gaps[column] = (X_release.translation()[2] - slot.translation()[2] - model.frames.chip_radius)
    rng = np.random.default_rng(6)
    for trial in range(20):
        seed = rng.uniform(model.lower, model.upper)
        for name, target in pick_targets(model).items():
            _assert_reaches(model, target, solve_tip(model, target, seed).q)
        for column in range(model.frames.columns):
            for name, target in column_targets(model, column, gaps[column]).items():
                _assert_reaches(model, target, solve_tip(model, target, seed).q)


def test_ik_cache_is_reproducible(frames, planner):
    again = PoseCache(PlanningModel(frames))
    for column in (0, 3, 6):
        a, b = planner.poses.column(column), again.column(column)
        for name in ("home", "pick", "lift", "hover", "release"):
            np.testing.assert_array_equal(getattr(a, name), getattr(b, name))


def test_release_pose_puts_the_held_chip_over_the_slot(planner):
    model = planner.model
    f = model.frames
    for column in range(f.columns):
        X_tip = model.tip_pose(planner.poses.column(column).release)
        chip_centre = X_tip.translation() + f.held_chip_offset() * X_tip.rotation().col(2)
        assert planner.slot_line_distance(column, chip_centre) < 0.5e-3
        assert chip_centre[2] - f.chip_radius > f.slot_poses[column].translation()[2]   # above the rim


def test_planned_moves_respect_limits_and_clearance(planner):
    for column in range(planner.frames.columns):
        plan = planner.plan(column)
        r = plan.report
        assert r["limits_ok"] and r["peak_speed_ratio"] <= 1.0
        assert r["min_clearance_m"] >= CHECK_CLEARANCE
        assert r["contact_clearance_m"] >= -1e-3
        # Independent look at the trajectory: starts and ends at home, at rest.
        traj = plan.trajectory
        np.testing.assert_allclose(traj.value(0).ravel(), planner.home, atol=1e-12)
        np.testing.assert_allclose(traj.value(traj.end_time()).ravel(), planner.home, atol=1e-12)
        v, a = traj.derivative(1), traj.derivative(2)
        assert np.allclose(v.value(plan.grasp_time).ravel(), 0, atol=1e-9)
        assert np.allclose(v.value(plan.release_time).ravel(), 0, atol=1e-9)
        ts = np.linspace(0, traj.end_time(), 400)
        speeds = np.abs(v.vector_values(ts))
        assert np.all(speeds <= planner.model.velocity_limits[:, None] + 1e-9)
        assert np.all(np.abs(a.vector_values(ts)) <= ACCELERATION_TOLERANCE * ACCELERATION_LIMITS[:, None])
        right = planner.model.right_v_index
        for t in ts[::4]:
            tau = planner.model.inverse_dynamics(traj.value(t).ravel(), v.value(t).ravel(), a.value(t).ravel())
            assert np.all(np.abs(tau) <= planner.model.effort_limits[right]), (t, tau)
        # TOPPRA's timing does not stop the arm at the via points (lift, hover, retreat).
        for name, t0, t1, _ in plan.segments:
            if name.endswith("(blend)"):
                assert np.linalg.norm(v.value(0.5 * (t0 + t1)).ravel()) > 0.5, name


def test_trajectory_check_every_column_lands():
    rows = check_trajectories()
    assert [r.column for r in rows] == list(range(7))
    for r in rows:
        assert r.ik_ok and r.limits_ok, r
        assert r.min_clearance_m >= CHECK_CLEARANCE, r
        assert r.release_error_m < MAX_RELEASE_ERROR_M, r
        assert r.landed_column == r.column, r
        assert r.passed


def test_board_shifted_and_turned_is_located_and_every_column_lands():
    X_nominal = load_scenario().nominal_board_pose()
    X_moved = RigidTransform(RollPitchYaw(0, 0, math.radians(3)), X_nominal.translation() + [0, 0.03, 0])
    rows = check_trajectories(board_pose=X_moved, locate_board=True, X_WB_prior=X_nominal)
    for r in rows:
        assert r.passed, r


def test_localisation_finds_a_moved_board():
    from c4drake.perceive.localise import locate
    from planning.execute import ArmDriver

    X_nominal = load_scenario().nominal_board_pose()
    for dy, deg in ((-0.03, -3.0), (0.03, -3.0)):
        X_true = RigidTransform(RollPitchYaw(0, 0, math.radians(deg)), X_nominal.translation() + [0, dy, 0])
        station = build_station(board_pose=X_true)
        context = station.create_context()
        planner = ColumnPlanner(frames_from_plant(station.plant, station.scene_graph, station.plant_context(context)))
        ArmDriver(station, station.make_simulator(context, pictures=True), planner.model).place(planner.home)
        fix = locate(station, context, X_nominal)
        error = X_true.inverse() @ fix.X_WB
        assert np.linalg.norm(error.translation()) < 0.0015
        assert abs(RollPitchYaw(error.rotation()).yaw_angle()) < math.radians(0.2)
        assert fix.shift_m == pytest.approx(abs(dy), abs=0.0015)


def test_cli_check_trajectories_json_contract():
    out = subprocess.run([sys.executable, "-m", "c4drake.cli", "check", "trajectories", "--json", "--columns", "2"],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    (row,) = data["columns"]
    for key in ("column", "ik_ok", "limits_ok", "min_clearance_m", "release_error_m", "landed_column", "wall_s"):
        assert key in row
    assert row["column"] == 2 and row["landed_column"] == 2 and row["ik_ok"] and row["limits_ok"]
    bad = subprocess.run([sys.executable, "-m", "c4drake.cli", "check", "trajectories", "--columns", "9"],
                         capture_output=True, text=True, timeout=300)
    assert bad.returncode == 2 and "column 9 is not on the board" in bad.stderr
