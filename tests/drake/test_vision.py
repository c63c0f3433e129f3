"""Vision on real VTK renders of the Drake scene: exact reads, robustness, "not sure", pose.

The issue's 500 boards per condition run in bench/scene.py; here 150 nominal
boards plus 100 jittered/noisy and 2 x 40 under other lights keep the time down.
"""
from __future__ import annotations

import json
import math
import random

import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from c4drake import cli
from c4drake.game.board import RED, YELLOW, Board
from c4drake.perceive.render import LIGHTING, Renderer, add_noise, jitter_pose, load_png, render_state, save_png
from c4drake.perceive.vision import detect_board_corners, locate_board, read_board
from c4drake.sim.station import build_station
from dialogue.pictures import to_halfblocks


def legal_board(rng: random.Random) -> Board:
    """A board reached by alternating play from yellow (win or not), 0..42 chips."""
    board = Board()
    player = YELLOW
    for _ in range(rng.randint(0, 42)):
        board.drop(rng.choice(board.legal_moves()), player)
        player = RED if player == YELLOW else YELLOW
    return board


def _check(result, board: Board) -> None:
    assert result.confident, result.reason
    assert np.array_equal(result.board.grid, board.grid), f"read\n{result.board.pretty()}\nexpected\n{board.pretty()}"


def test_reads_150_random_legal_boards_exactly(renderer):
    rng = random.Random(5)
    for _ in range(150):
        board = legal_board(rng)
        _check(read_board(renderer.render(board, "robot")), board)


def test_reads_under_camera_jitter_and_image_noise(renderer):
    rng = random.Random(6)
    nominal = renderer.nominal_camera_pose("robot")
    try:
        for _ in range(100):
            board = legal_board(rng)
            renderer.set_camera_pose("robot", jitter_pose(nominal, rng))
            _check(read_board(add_noise(renderer.render(board, "robot"), rng)), board)
    finally:
        renderer.set_camera_pose("robot", None)


@pytest.mark.parametrize("lighting", sorted(LIGHTING))
def test_reads_under_other_lighting(lighting):
    r = Renderer(lighting=lighting)
    rng = random.Random(len(lighting))
    nominal = r.nominal_camera_pose("robot")
    for _ in range(40):
        board = legal_board(rng)
        r.set_camera_pose("robot", jitter_pose(nominal, rng))
        _check(read_board(add_noise(r.render(board, "robot"), rng)), board)


def test_the_robot_view_is_mirrored_and_undone(renderer):
    board = Board.from_moves("0")  # one yellow chip in the person's column 0
    image = renderer.render(board, "robot")
    corners = detect_board_corners(image, "robot")
    # The person's top-left corner (column 0 side) appears on the robot's right.
    assert corners[0, 0] > corners[1, 0]
    assert read_board(image).board.grid[0, 0] == YELLOW


def test_reads_the_person_view_too(renderer):
    rng = random.Random(8)
    for _ in range(10):
        board = legal_board(rng)
        _check(read_board(renderer.render(board, "person"), view="person"), board)


@pytest.mark.parametrize("side", ["left", "right", "bottom"])
def test_not_sure_when_a_box_covers_half_the_board(renderer, side):
    """A real occluder body (cardboard box) between the robot camera and the board."""
    g = renderer.station.geometry
    offset = {"left": (0.085, 0.12, 0), "right": (-0.085, 0.12, 0), "bottom": (0, 0.06, math.pi / 2)}[side]
    dy, z, roll = offset
    board = Board.from_moves("3344225566")
    try:
        renderer.place_occluder(RigidTransform(RotationMatrix.MakeXRotation(roll), g.X_WB @ np.array([-0.09, dy, z])))
        image = renderer.render(board, "robot")
    finally:
        renderer.place_occluder(None)
    result = read_board(image)
    assert not result.confident and result.board is None
    assert result.reason
    _check(read_board(renderer.render(board, "robot")), board)  # box gone: reads again


@pytest.mark.parametrize("half", ["top", "left", "right"])
def test_not_sure_when_half_the_board_is_masked_in_the_image(renderer, half):
    """Image-space occlusion: half of the board's outline painted over with a flat colour."""
    board = Board.from_moves("33442255660011")
    image = renderer.render(board, "robot")
    corners = detect_board_corners(image, "robot")
    x0, y0 = corners.min(axis=0).astype(int)
    x1, y1 = corners.max(axis=0).astype(int)
    xm, ym = (x0 + x1) // 2, (y0 + y1) // 2
    box = {"top": (slice(y0 - 20, ym), slice(x0 - 20, x1 + 20)),
           "left": (slice(y0 - 20, y1 + 20), slice(x0 - 20, xm)),
           "right": (slice(y0 - 20, y1 + 20), slice(xm, x1 + 20))}[half]
    masked = image.copy()
    masked[box] = (150, 120, 90)
    result = read_board(masked)
    assert not result.confident and result.board is None


def test_not_sure_when_a_few_cells_are_smudged(renderer):
    """A grey blot over one cell and its frame: that cell is unclear, the whole read is refused."""
    board = Board.from_moves("3344")
    image = renderer.render(board, "robot")
    result = read_board(image)
    corners = result.corners
    centre = corners.mean(axis=0).astype(int)
    image[centre[1] - 25:centre[1] + 25, centre[0] - 25:centre[0] + 25] = 128
    smudged = read_board(image)
    assert not smudged.confident and "unclear" in smudged.reason
    assert (smudged.cells < 0.6).sum() >= 1


def test_no_board_in_the_picture(renderer):
    nominal = renderer.nominal_camera_pose("robot")
    away = RigidTransform(RotationMatrix.MakeZRotation(math.pi) @ nominal.rotation(), nominal.translation())
    try:
        renderer.set_camera_pose("robot", away)  # facing away from the board
        result = read_board(renderer.render(Board.from_moves("33"), "robot"))
    finally:
        renderer.set_camera_pose("robot", None)
    assert not result.confident and result.board is None and "no board" in result.reason
    noise = np.random.default_rng(0).integers(0, 256, (480, 640, 3), dtype=np.uint8)
    assert read_board(noise).board is None
    with pytest.raises(ValueError, match="RGB image"):
        read_board(np.zeros((10, 10)))


def test_corners_are_the_model_corners_projected_in_documented_order(renderer):
    g = renderer.station.geometry
    K = renderer.intrinsics("robot")
    X_CW = renderer.camera_pose("robot").inverse()
    found = detect_board_corners(renderer.render(Board(), "robot"), "robot")
    for view_corner, p_W in zip(found, g.face_corners_W("robot")):
        uvw = K @ (X_CW @ p_W)
        assert np.linalg.norm(view_corner - uvw[:2] / uvw[2]) < 1.5


def test_locate_board_finds_a_moved_board():
    X_true = RigidTransform(RollPitchYaw(0, 0, math.radians(3)), [0.69, -0.03, 0.75])
    r = Renderer(board_pose=X_true)
    image = r.render(Board.from_moves("3"), "robot")
    X = locate_board(image, r.intrinsics("robot"), r.camera_pose("robot"))
    assert np.linalg.norm(X.translation() - X_true.translation()) < 0.004
    dR = X.rotation().inverse() @ X_true.rotation()
    assert math.degrees(dR.ToAngleAxis().angle()) < 1.0
    assert read_board(image).board.grid[0, 3] == YELLOW


def test_reads_a_live_simulation_through_the_robot_camera():
    st = build_station(with_robot=False)
    sim = st.make_simulator(pictures=True)
    for c, colour in ((3, YELLOW), (3, RED), (0, YELLOW), (6, RED), (2, YELLOW)):
        st.chips.drop(sim, c, colour)
    result = read_board(render_state(st, sim.get_context(), "robot"))
    _check(result, st.chips.read_board(sim.get_context()))


def test_halfblocks_are_24_bit_colour_text(renderer):
    image = renderer.render(Board.from_moves("3"), "person")
    text = to_halfblocks(image, width=40)
    lines = text.split("\n")
    assert len(lines) == round(480 * 40 / 640 / 2)
    assert all(line.count("\u2580") == 40 for line in lines)
    assert "\x1b[38;2;" in text and "\x1b[48;2;" in text and text.endswith("\x1b[0m")
    # The yellow chip shows up in the cropped board picture's text.
    x0, y0, x1, y1 = renderer.board_box("person")
    assert "m\u2580" in to_halfblocks(image[y0:y1, x0:x1], width=30)


def test_render_and_read_commands_round_trip(tmp_path, capsys):
    board = Board.from_moves("3344512")
    (tmp_path / "b.txt").write_text("\n".join(board.to_text()) + "\n")
    out = tmp_path / "r.png"
    assert cli.main(["render", str(tmp_path / "b.txt"), "--view", "robot", "--out", str(out)]) == 0
    assert cli.main(["read", str(out), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["confident"] is True and data["board"] == board.to_text()
    assert cli.main(["read", str(out)]) == 0
    assert capsys.readouterr().out.split() == board.to_text()
    save_png(np.full((100, 100, 3), 200, np.uint8), tmp_path / "blank.png")
    assert cli.main(["read", str(tmp_path / "blank.png")]) == 1
    assert "not sure" in capsys.readouterr().err
    (tmp_path / "bad.txt").write_text("YY\n")
    before = load_png(out)
    assert cli.main(["render", str(tmp_path / "bad.txt"), "--out", str(out)]) == 2
    assert np.array_equal(load_png(out), before)   # a failed render leaves the old picture alone
