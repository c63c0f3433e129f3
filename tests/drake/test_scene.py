"""The Drake scene on the real diagram: model geometry, dropping chips, feeder, suction, pictures."""
from __future__ import annotations

import math
import random

import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.plant import DiscreteContactApproximation

from c4drake.game.board import RED, YELLOW, Board
from c4drake.sim.errors import ColumnFullError, StationError
from c4drake.sim.scenario import load_scenario, models_dir
from c4drake.sim.station import build_station


def test_models_registered_and_found():
    assert (models_dir() / "package.xml").is_file()
    assert (models_dir() / "scene.dmd.yaml").is_file()
    assert (models_dir() / "scenario.yaml").is_file()


def test_the_scenario_sets_the_plant_and_the_cameras(station):
    assert station.plant.time_step() == 0.001
    assert not station.plant.has_sampled_output_ports()
    assert station.plant.get_discrete_contact_approximation() == DiscreteContactApproximation.kLagged
    for name, fov_y in (("robot_camera", 45), ("person_camera", 34)):
        sensor = station.cameras[name]
        info = sensor.default_color_render_camera().core().intrinsics()
        assert (info.width(), info.height()) == (480, 360)
        assert info.fov_y() == pytest.approx(math.radians(fov_y))
        X_WOptical = station.plant.GetFrameByName(f"{name}_optical").GetFixedPoseInBodyFrame()
        assert sensor.default_X_PB().IsExactlyEqualTo(X_WOptical)


def test_a_camera_changes_by_an_edit_of_the_scenario():
    st = build_station(load_scenario(data="cameras: {robot_camera: {width: 320, height: 240}}"), with_robot=False)
    context = st.create_context()
    assert st.diagram.GetOutputPort("robot_camera.rgb_image").Eval(context).data.shape[:2] == (240, 320)
    assert st.diagram.GetOutputPort("person_camera.rgb_image").Eval(context).data.shape[:2] == (360, 480)


def test_geometry_read_from_the_model_is_to_scale(station):
    g = station.geometry
    assert (g.rows, g.columns) == (6, 7)
    assert 0.037 <= g.column_pitch <= 0.040
    assert g.row_pitch == pytest.approx(2 * g.chip_radius)
    assert g.slot_gap == pytest.approx(g.chip_thickness + 0.004)
    assert 0.033 <= 2 * g.chip_radius <= 0.035
    # Slot mid-plane at x = 0.72; column 0 at the most negative y; slots above their column.
    for c in range(g.columns):
        assert g.X_WSlot(c).translation()[0] == pytest.approx(0.72)
        assert g.X_WSlot(c).translation()[1] == pytest.approx(g.X_WCell(0, c).translation()[1])
        assert g.X_WSlot(c).translation()[2] > g.X_WCell(g.rows - 1, c).translation()[2] + g.chip_radius
    ys = [g.X_WCell(0, c).translation()[1] for c in range(g.columns)]
    assert ys == sorted(ys) and ys[0] < 0 < ys[-1]
    names = sorted(ch.name for ch in station.chips)
    assert names == sorted([f"chip_y_{i:02d}" for i in range(21)] + [f"chip_r_{i:02d}" for i in range(21)])
    assert sum(ch.colour == YELLOW for ch in station.chips) == 21


def test_parked_chips_do_not_touch_and_are_off_board(station):
    ctx = station.create_context()
    pos = np.array([station.chips.pose(ctx, ch.index).translation() for ch in station.chips])
    d = np.linalg.norm(pos[:, None] - pos[None], axis=2) + np.eye(len(pos))
    assert d.min() > 2 * station.geometry.chip_radius + 0.005
    assert station.chips.read_board(ctx).grid.sum() == 0
    assert all(station.chips.is_parked(ctx, ch.index) for ch in station.chips)


def test_every_column_takes_six_chips_then_refuses(station):
    sim = station.make_simulator()
    ctx = sim.get_mutable_context()
    expected = Board()
    for c in range(7):
        for k in range(6):
            colour = YELLOW if (c + k) % 2 == 0 else RED
            cell = station.chips.drop(sim, c, colour)
            assert cell == (expected.drop(c, colour), c)
        assert len(station.chips.in_column(ctx, c)) == 6
        with pytest.raises(ColumnFullError, match=f"column {c} is full"):
            station.chips.drop(sim, c, YELLOW)
    assert np.array_equal(station.chips.read_board(ctx).grid, expected.grid)
    with pytest.raises(StationError, match="no yellow chip left"):
        station.chips.next_unused(ctx, "yellow")


def test_a_seventh_chip_physically_stays_out_of_the_grid(station):
    sim = station.make_simulator()
    ctx = sim.get_mutable_context()
    g = station.geometry
    for k in range(6):
        station.chips.drop(sim, 5, YELLOW if k % 2 else RED)
    seventh = station.chips.next_unused(ctx, YELLOW)
    assert station.chips.drop(sim, 5, YELLOW, check_full=False) is None
    p = station.chips.in_board(ctx, seventh)
    assert p[2] > g.rim_z, "the 7th chip must rest on top, not inside the grid"
    assert abs(p[1] - g.X_BSlot[5].translation()[1]) < g.column_pitch / 2
    assert station.chips.read_board(ctx).heights == [0, 0, 0, 0, 0, 6, 0]


def test_random_thirty_move_game_lands_every_chip_in_its_cell(station):
    rng = random.Random(30)
    sim = station.make_simulator()
    ctx = sim.get_mutable_context()
    g = station.geometry
    expected = Board()
    player = YELLOW
    for _ in range(30):
        c = rng.choice(expected.legal_moves())
        row = expected.drop(c, player)
        assert station.chips.drop(sim, c, player) == (row, c)
        player = RED if player == YELLOW else YELLOW
    # Poses in the plant: every chip of the game near its cell's centre, axis along board x.
    grid = np.zeros((6, 7), dtype=np.int8)
    for ch in station.chips:
        if station.chips.is_parked(ctx, ch.index):
            continue
        r, c = station.chips.cell_of(ctx, ch.index)
        X = station.chips.pose(ctx, ch.index)
        assert np.linalg.norm(X.translation() - g.X_WCell(r, c).translation()) < 0.004
        axis = X.rotation().col(2)
        assert abs(axis @ g.X_WB.rotation().col(0)) > 0.99
        grid[r, c] = ch.colour
    assert np.array_equal(grid, expected.grid)
    in_play = [ch.index for ch in station.chips if not station.chips.is_parked(ctx, ch.index)]
    assert len(in_play) == 30
    # Freed again, the stacks must still stand (their contacts come back), then lock again.
    station.chips.unlock(ctx, in_play)
    station.chips.settle(sim, in_play, max_time=1.0)
    assert sorted(station.chips.lock_settled(ctx)) == sorted(in_play)
    assert np.array_equal(station.chips.read_board(ctx).grid, expected.grid)


def test_moved_board_moves_its_frames_and_drops_follow():
    X = RigidTransform(RollPitchYaw(0, 0, math.radians(3)), [0.75, 0.03, 0.75])
    st = build_station(with_robot=False, board_pose=X)
    g = st.geometry
    assert np.allclose(g.X_WB.GetAsMatrix4(), X.GetAsMatrix4())
    sim = st.make_simulator()
    assert st.chips.drop(sim, 6, RED) == (0, 6)
    ctx = sim.get_context()
    (dropped,) = [ch.index for ch in st.chips if not st.chips.is_parked(ctx, ch.index)]
    assert np.linalg.norm(st.chips.pose(ctx, dropped).translation() - g.X_WCell(0, 6).translation()) < 0.004


def test_bad_requests_are_clear_errors(station):
    sim = station.make_simulator()
    with pytest.raises(StationError, match="column 7 is not on the board"):
        station.chips.drop(sim, 7, YELLOW)
    with pytest.raises(StationError, match="unknown chip colour"):
        station.chips.drop(sim, 0, "green")
    with pytest.raises(StationError, match="no robot"):
        station.hand.grasp(sim.get_mutable_context(), 0)


def test_robot_station_ports_frames_and_feeder(robot_station):
    st = robot_station
    for name in ("baxter.desired_state", "baxter.state", "robot_camera.rgb_image", "person_camera.rgb_image"):
        assert name in st.ports
    assert st.plant.HasFrameNamed("pick", st.plant.GetModelInstanceByName("feeder"))
    ctx = st.create_context()
    i = st.chips.present(ctx, RED)
    assert st.chips[i].colour == RED
    pick = st.plant.GetFrameByName("pick", st.plant.GetModelInstanceByName("feeder")).CalcPoseInWorld(
        st.plant_context(ctx))
    X = st.chips.pose(ctx, i)
    assert np.allclose(X.translation(), pick.translation())
    assert abs(X.rotation().col(2) @ np.array([1.0, 0, 0])) > 0.999
    assert 0.05 <= pick.translation()[2] - 0.75 <= 0.1
    # The presented chip stays put in its cradle when time runs.
    sim = st.make_simulator(ctx)
    sim.AdvanceTo(0.3)
    assert np.linalg.norm(st.chips.pose(ctx, i).translation() - pick.translation()) < 1e-3
