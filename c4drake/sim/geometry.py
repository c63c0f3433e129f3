"""The board's sizes and poses, read back from the plant (frames and collision shapes),
so nobody repeats the numbers of ``models/connect_four/make_models.py``."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from pydrake.geometry import Cylinder, Shape
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import ModelInstanceIndex

from c4drake.sim.errors import StationError


@dataclass(frozen=True)
class BoardGeometry:
    """Board sizes and world poses, all read from the plant (see `read_geometry`)."""
    rows: int
    columns: int
    column_pitch: float
    row_pitch: float
    chip_radius: float
    chip_thickness: float
    slot_gap: float
    X_WB: RigidTransform                      # board base frame in world
    X_BCell: dict                             # (row, col) -> RigidTransform, in board frame
    X_BSlot: list                             # col -> RigidTransform, in board frame
    face_corners_B: dict                      # "front"/"back" -> (4, 3) array, board frame

    def X_WCell(self, row: int, col: int) -> RigidTransform:
        return self.X_WB @ self.X_BCell[(row, col)]

    def X_WSlot(self, col: int) -> RigidTransform:
        return self.X_WB @ self.X_BSlot[col]

    @property
    def rim_z(self) -> float:
        """Height of the slot openings above the board base."""
        return float(self.X_BSlot[0].translation()[2])

    def face_corners(self, view: str = "robot") -> np.ndarray:
        """(4, 3) board-frame corners of the face `view` sees, person's order:
        top-left, top-right, bottom-right, bottom-left (left = column 0 side, -y)."""
        if view not in ("robot", "person"):
            raise StationError(f"unknown view {view!r}; use person or robot")
        return self.face_corners_B["back" if view == "robot" else "front"].copy()

    def face_corners_W(self, view: str = "robot") -> np.ndarray:
        return np.array([self.X_WB @ p for p in self.face_corners(view)])

    def cell_yz(self) -> np.ndarray:
        """(rows, columns, 2) board-frame (y, z) of each cell centre."""
        out = np.zeros((self.rows, self.columns, 2))
        for (r, c), X in self.X_BCell.items():
            out[r, c] = X.translation()[1:]
        return out


def collision_shape(plant: MultibodyPlant, scene_graph: Any, body: Any, name: str) -> tuple[Shape, RigidTransform]:
    """The collision shape of `body` whose name ends in `name`, and its pose in the body."""
    inspector = scene_graph.model_inspector()
    for gid in plant.GetCollisionGeometriesForBody(body):
        if inspector.GetName(gid).endswith(name):
            return inspector.GetShape(gid), inspector.GetPoseInFrame(gid)
    raise StationError(f"model lacks collision geometry {name!r} on {body.name()}")


def read_geometry(plant: MultibodyPlant, scene_graph: Any, board: ModelInstanceIndex, chip: Cylinder) -> BoardGeometry:
    """The board's cells, slots and faces (a finalized plant) and the size of `chip`."""
    ctx = plant.CreateDefaultContext()
    base = plant.GetBodyByName("board_base", board)
    X_WB = base.EvalPoseInWorld(ctx)
    cells, r = {}, 0
    while plant.HasFrameNamed(f"cell_{r}_0", board):
        c = 0
        while plant.HasFrameNamed(f"cell_{r}_{c}", board):
            cells[(r, c)] = plant.GetFrameByName(f"cell_{r}_{c}", board).GetFixedPoseInBodyFrame()
            c += 1
        r += 1
    rows, columns = r, c
    slots = [plant.GetFrameByName(f"slot_{c}", board).GetFixedPoseInBodyFrame() for c in range(columns)]
    corners = {}
    for side in ("front", "back"):
        corners[side] = np.array([plant.GetFrameByName(f"{side}_face_{n}", board).GetFixedPoseInBodyFrame()
                                  .translation() for n in ("top_left", "top_right", "bottom_right", "bottom_left")])
    front, X_front = collision_shape(plant, scene_graph, base, "front_wall")
    back, X_back = collision_shape(plant, scene_graph, base, "back_wall")
    gap = (X_front.translation()[0] - front.width() / 2) - (X_back.translation()[0] + back.width() / 2)
    return BoardGeometry(
        rows=rows, columns=columns,
        column_pitch=float(cells[(0, 1)].translation()[1] - cells[(0, 0)].translation()[1]),
        row_pitch=float(cells[(1, 0)].translation()[2] - cells[(0, 0)].translation()[2]),
        chip_radius=float(chip.radius()), chip_thickness=float(chip.length()),
        slot_gap=float(gap), X_WB=X_WB, X_BCell=cells, X_BSlot=slots, face_corners_B=corners)
