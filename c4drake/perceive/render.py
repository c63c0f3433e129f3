"""Pictures of boards: the person's or the robot's camera view of any `Board`, no physics.

The robot asks its questions with pictures of hypothetical boards, so one
`Renderer` builds the scene diagram once and then only poses chips in their
cells and evaluates a camera port (tens of milliseconds per picture).
"""
from __future__ import annotations

import math
import random
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from pydrake.geometry import LightParameter, Rgba
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.systems.framework import Context

from c4drake.game.board import Board
from c4drake.sim.errors import StationError
from c4drake.sim.scenario import PERSON_CAMERA, ROBOT_CAMERA, Scenario, load_scenario
from c4drake.sim.station import Station, build_station

VIEWS = {"person": PERSON_CAMERA, "robot": ROBOT_CAMERA}

# Other rooms than the default camera headlight, for robustness checks of the vision.
LIGHTING: dict[str, list[LightParameter]] = {
    "dim_warm": [LightParameter(type="directional", color=Rgba(1.0, 0.88, 0.72), intensity=0.6,
                                direction=[0.8, -0.3, -0.5], frame="world")],
    "bright_cool_side": [
        LightParameter(type="directional", color=Rgba(0.85, 0.92, 1.0), intensity=1.3,
                       direction=[0.6, 0.8, -0.3], frame="world"),
        LightParameter(type="point", color=Rgba(1, 1, 1), intensity=0.4, position=[0.3, 0.3, 1.4],
                       frame="world", attenuation_values=[1, 0, 0])],
}


def lit_scenario(lighting: str | None = None) -> Scenario:
    """The scene's scenario with its renderers lit by one of LIGHTING (None: as the scenario says)."""
    if lighting is not None and lighting not in LIGHTING:
        raise StationError(f"unknown lighting {lighting!r}; choose from {', '.join(sorted(LIGHTING))}")
    scenario = load_scenario()
    if lighting is not None:
        for params in scenario.renderers.values():
            params.lights = LIGHTING[lighting]
    return scenario


def jitter_pose(X: RigidTransform, rng: random.Random, metres: float = 0.01, degrees: float = 2.0) -> RigidTransform:
    """X moved by up to +-metres along and turned up to +-degrees about each of its axes."""
    dR = RollPitchYaw(*[math.radians(rng.uniform(-degrees, degrees)) for _ in range(3)]).ToRotationMatrix()
    dp = np.array([rng.uniform(-metres, metres) for _ in range(3)])
    return RigidTransform(X.rotation() @ dR, X.translation() + dp)


def add_noise(image_rgb: np.ndarray, rng: random.Random, sigma: float = 6.0) -> np.ndarray:
    """Sensor noise (Gaussian, sigma in 0..255 units) and an exposure change (gain, offset)."""
    g = np.random.default_rng(rng.randrange(1 << 30))
    gain, offset = rng.uniform(0.85, 1.15), rng.uniform(-12, 12)
    out = image_rgb.astype(np.float32) * gain + offset + g.normal(0, sigma, image_rgb.shape)
    return np.clip(out, 0, 255).astype(np.uint8)


def _camera_name(view: str) -> str:
    try:
        return VIEWS[view]
    except KeyError:
        raise StationError(f"unknown view {view!r}; use person or robot") from None


def render_state(station: Station, root_context: Context, view: str = "robot") -> np.ndarray:
    """The (H, W, 3) uint8 RGB picture a station camera sees in a live simulation state."""
    image = station.diagram.GetOutputPort(f"{_camera_name(view)}.rgb_image").Eval(root_context)
    return np.array(image.data[:, :, :3], copy=True)


class Renderer:
    """Builds a robot-less scene with spare chips once; `render(board, view)` poses and shoots."""

    def __init__(self, *, with_robot: bool = False, lighting: str | None = None,
                 board_pose: RigidTransform | None = None) -> None:
        self.station = build_station(lit_scenario(lighting), with_robot=with_robot, spare_chips=True,
                                     occluder=True, board_pose=board_pose)
        self.context = self.station.create_context()
        self._posed: Board | None = None   # the board the chips stand for now

    def camera_pose(self, view: str = "robot") -> RigidTransform:
        """The camera's current world pose (X_WC; camera z forward, x right, y down)."""
        sensor = self.station.cameras[_camera_name(view)]
        return sensor.GetX_PB(sensor.GetMyContextFromRoot(self.context))

    def nominal_camera_pose(self, view: str = "robot") -> RigidTransform:
        return self.station.cameras[_camera_name(view)].default_X_PB()

    def set_camera_pose(self, view: str, X_WC: RigidTransform | None) -> None:
        """Move a camera (e.g. jitter for tests); None puts it back at the model's pose."""
        sensor = self.station.cameras[_camera_name(view)]
        sensor.SetX_PB(sensor.GetMyMutableContextFromRoot(self.context),
                       X_WC if X_WC is not None else sensor.default_X_PB())

    def intrinsics(self, view: str = "robot") -> np.ndarray:
        """3 x 3 camera matrix K of the view's camera."""
        info = self.station.cameras[_camera_name(view)].default_color_render_camera().core().intrinsics()
        return np.array(info.intrinsic_matrix())

    def board_box(self, view: str = "person", margin: float = 0.12) -> tuple[int, int, int, int]:
        """Pixel box (x0, y0, x1, y1) around the board face as the view's camera sees it."""
        g = self.station.geometry
        K = self.intrinsics(view)
        X_CW = self.camera_pose(view).inverse()
        pts = np.array([K @ (X_CW @ p) for p in g.face_corners_W(view)])
        uv = pts[:, :2] / pts[:, 2:]
        lo, hi = uv.min(axis=0), uv.max(axis=0)
        pad = (hi - lo) * margin
        w, h = self.station.cameras[_camera_name(view)].default_color_render_camera().core().intrinsics().width(), \
            self.station.cameras[_camera_name(view)].default_color_render_camera().core().intrinsics().height()
        x0, y0 = np.maximum(np.floor(lo - pad), 0).astype(int)
        x1, y1 = np.minimum(np.ceil(hi + pad), [w, h]).astype(int)
        return int(x0), int(y0), int(x1), int(y1)

    def place_occluder(self, X_W: RigidTransform | None) -> None:
        """A cardboard box at world pose X_W in the pictures (None removes it)."""
        self.station.place_occluder(self.context, X_W)

    def render(self, board: Board, view: str = "person") -> np.ndarray:
        """(H, W, 3) uint8 RGB picture of `board` from the person's or the robot's camera.

        The chips are posed only for a board other than the last one: posing invalidates
        every camera's picture, and a view of the same scene is then Drake's cached image."""
        if self._posed is None or board != self._posed:
            self.station.chips.set_board(self.context, board)
            self._posed = board.copy()
        return render_state(self.station, self.context, view)


def save_png(image_rgb: np.ndarray, path: str | Path) -> None:
    """Write an RGB picture as PNG (OpenCV wants BGR)."""
    if not cv2.imwrite(str(path), cv2.cvtColor(image_rgb, cv2.COLOR_RGB2BGR)):
        raise OSError(f"could not write {path}")


def load_png(path: str | Path) -> np.ndarray:
    """Read a picture file as RGB uint8; a clear error when it is not an image."""
    bgr = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if bgr is None:
        raise OSError(f"{path}: not a readable image")
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)


def board_picture(board: Board, view: str = "person", renderer: Renderer | None = None) -> np.ndarray:
    """One-off picture (builds a Renderer unless given one; reuse a Renderer for many)."""
    return (renderer or _shared()).render(board, view)


_SHARED: dict[str, Any] = {}


def _shared() -> Renderer:
    if "r" not in _SHARED:
        _SHARED["r"] = Renderer()
    return _SHARED["r"]
