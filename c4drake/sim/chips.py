"""The chips: where each one is (measured in the plant), which are locked, and the
person's side of the game (drop a chip into a column, let it settle, present one in
the feeder, park it, pose a whole board for a picture).

Settled chips are locked (`Joint.Lock`) and their resting contacts filtered out:
free chips on shelves cost several times real time, locked ones almost nothing
(``docs/drake.md``).
"""
from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np
from pydrake.geometry import CollisionFilterDeclaration, Cylinder, GeometrySet
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.math import SpatialVelocity
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import Context

from c4drake.game.board import NAME, RED, YELLOW, Board
from c4drake.sim.errors import ColumnFullError, StationError
from c4drake.sim.geometry import BoardGeometry, collision_shape
from c4drake.sim.scenario import STATIC_MODELS

# The chip's body z axis is its cylinder axis; in the board and the feeder it lies along board x.
R_CHIP_UPRIGHT = RotationMatrix.MakeYRotation(math.pi / 2)


def chip_colour(colour: int | str) -> int:
    """1 (yellow) or 2 (red), from the number or the colour's name or initial."""
    if isinstance(colour, str):
        key = colour.strip().lower()
        for p, name in NAME.items():
            if key in (name, name[0]):
                return p
        raise StationError(f"unknown chip colour {colour!r}; use yellow or red")
    if colour not in (YELLOW, RED):
        raise StationError(f"unknown chip colour {colour!r}; use 1 (yellow) or 2 (red)")
    return int(colour)


def chip_bodies(plant: MultibodyPlant) -> dict[int, list[Any]]:
    """The chips' bodies by colour, yellow first (the chips' index order): chip_y_00, chip_y_01, ...
    for yellow, chip_r_00, ... for red."""
    bodies: dict[int, list[Any]] = {YELLOW: [], RED: []}
    for p, tag in ((YELLOW, "y"), (RED, "r")):
        while plant.HasBodyNamed(name := f"chip_{tag}_{len(bodies[p]):02d}"):
            bodies[p].append(plant.GetBodyByName(name))
    return bodies


def chip_shape(plant: MultibodyPlant, scene_graph: Any) -> Cylinder:
    """The chips' cylinder (all chips are alike), from the first chip's collision shape."""
    return collision_shape(plant, scene_graph, chip_bodies(plant)[YELLOW][0], "collision")[0]


def parking_pose(k: int) -> RigidTransform:
    """Storage under the table: a 7 x 6 grid of chips lying flat, apart, one layer per 42."""
    layer, j = divmod(k, 42)
    return RigidTransform([0.55 + 0.05 * (j // 7), -0.45 + 0.06 * (j % 7), 0.30 + 0.06 * layer])


@dataclass(frozen=True)
class ChipHandle:
    """One chip: `index` into the Chips, its colour (1 yellow, 2 red) and plant handles."""
    index: int
    colour: int
    body: Any
    joint: Any
    parking: RigidTransform

    @property
    def name(self) -> str:
        return self.body.name()


class Chips:
    """Every chip of a finalized plant, stored (parked) by default; iterate or index for handles.

    `held` is the chip on the suction cup (the hand sets it): storage and locking leave it alone.
    """

    def __init__(self, plant: MultibodyPlant, scene_graph: Any, geometry: BoardGeometry) -> None:
        self.plant = plant
        self.scene_graph = scene_graph
        self.geometry = geometry
        self.handles: list[ChipHandle] = []
        for p, bodies in chip_bodies(plant).items():
            for body in bodies:
                i = len(self.handles)
                self.handles.append(ChipHandle(index=i, colour=p, body=body, parking=parking_pose(i),
                                               joint=plant.GetJointByName(body.name(), body.model_instance())))
        for chip in self.handles:
            plant.SetDefaultFloatingBaseBodyPose(chip.body, chip.parking)
        self.held: int | None = None
        self._pick = plant.GetFrameByName("pick", plant.GetModelInstanceByName("feeder"))
        self._static_geometry = [gid for name in STATIC_MODELS
                                 for body_index in plant.GetBodyIndices(plant.GetModelInstanceByName(name))
                                 for gid in plant.GetCollisionGeometriesForBody(plant.get_body(body_index))]
        self._filters: dict[Any, frozenset[int]] = {}   # transient filter id -> the locked chips it covers

    def __getitem__(self, index: int) -> ChipHandle:
        return self.handles[index]

    def __iter__(self) -> Iterator[ChipHandle]:
        return iter(self.handles)

    def __len__(self) -> int:
        return len(self.handles)

    def _plant_context(self, root_context: Context) -> Context:
        return self.plant.GetMyMutableContextFromRoot(root_context)

    # -- locking ------------------------------------------------------------
    def refresh_filters(self, root_context: Context) -> None:
        """Exclude contact among locked chips and the static scene (board, table, feeder).

        Locked chips cannot move, yet their resting contacts (cylinder-box, cylinder-cylinder
        via GJK) would still be computed every step; a transient filter in the SceneGraph
        context skips them, while free chips and the robot still touch everything.
        """
        pc = self._plant_context(root_context)
        locked = frozenset(chip.index for chip in self.handles if chip.joint.is_locked(pc))
        sg = self.scene_graph.GetMyMutableContextFromRoot(root_context)
        manager = self.scene_graph.collision_filter_manager(sg)
        # Filter ids are unique across contexts: the one active here, if it already filters
        # these chips, stays; otherwise it goes.
        for old in [f for f in self._filters if manager.IsActive(f)]:
            if self._filters[old] == locked:
                return
            manager.RemoveDeclaration(old)
            del self._filters[old]
        group = list(self._static_geometry)
        for index in sorted(locked):
            group += self.plant.GetCollisionGeometriesForBody(self.handles[index].body)
        declaration = CollisionFilterDeclaration().ExcludeWithin(GeometrySet(group))
        self._filters[manager.ApplyTransient(declaration)] = locked

    def store_all(self, root_context: Context) -> None:
        """Every chip parked and locked."""
        pc = self._plant_context(root_context)
        for chip in self.handles:
            self._place(pc, chip, chip.parking, lock=True)
        self.refresh_filters(root_context)

    def lock(self, root_context: Context, index: int) -> None:
        """Lock one chip where it is (prefer this to Joint.Lock: it also skips its resting contacts)."""
        pc = self._plant_context(root_context)
        if not self.handles[index].joint.is_locked(pc):
            self.handles[index].joint.Lock(pc)
        self.refresh_filters(root_context)

    def unlock(self, root_context: Context, indices: list[int]) -> None:
        """Free locked chips where they are (they collide again)."""
        pc = self._plant_context(root_context)
        for i in indices:
            if self.handles[i].joint.is_locked(pc):
                self.handles[i].joint.Unlock(pc)
        self.refresh_filters(root_context)

    def take(self, root_context: Context, index: int) -> None:
        """The hand takes this chip: free it and leave it out of storage and locking."""
        pc = self._plant_context(root_context)
        if self.handles[index].joint.is_locked(pc):
            self.handles[index].joint.Unlock(pc)
        self.held = index
        self.refresh_filters(root_context)

    def lock_settled(self, root_context: Context, speed: float = 0.03, spin: float = 3.0) -> list[int]:
        """Lock every free, unheld chip that is (nearly) at rest; returns their indices.

        The thresholds sit above the contact chatter (about 1 cm/s, 1-2 rad/s) of resting chips;
        `settle` (position-based) is the surer test before calling this.
        """
        pc = self._plant_context(root_context)
        locked = []
        for chip in self.handles:
            if chip.index == self.held or chip.joint.is_locked(pc):
                continue
            V = self.plant.EvalBodySpatialVelocityInWorld(pc, chip.body)
            if np.linalg.norm(V.translational()) < speed and np.linalg.norm(V.rotational()) < spin:
                chip.joint.Lock(pc)
                locked.append(chip.index)
        if locked:
            self.refresh_filters(root_context)
        return locked

    # -- chip state, measured in the plant ----------------------------------
    def pose(self, root_context: Context, index: int) -> RigidTransform:
        return self.plant.EvalBodyPoseInWorld(self._plant_context(root_context), self.handles[index].body)

    def in_board(self, root_context: Context, index: int) -> np.ndarray:
        """The chip centre in the board frame."""
        return self.geometry.X_WB.inverse() @ self.pose(root_context, index).translation()

    def is_parked(self, root_context: Context, index: int) -> bool:
        p = self.pose(root_context, index).translation()
        return bool(np.linalg.norm(p - self.handles[index].parking.translation()) < 1e-3)

    def cell_of(self, root_context: Context, index: int, tolerance: float = 0.005) -> tuple[int, int] | None:
        """(row, col) of the cell the chip rests in, or None when it is in no cell."""
        g = self.geometry
        p = self.in_board(root_context, index)
        if abs(p[0]) > g.slot_gap / 2:
            return None
        cells = g.cell_yz()
        d = np.linalg.norm(cells - p[1:], axis=2)
        r, c = np.unravel_index(int(np.argmin(d)), d.shape)
        return (int(r), int(c)) if d[r, c] < tolerance else None

    def in_column(self, root_context: Context, column: int) -> list[int]:
        """Chips whose centre lies inside column `column`'s slot, below the rim (measured)."""
        g = self.geometry
        y_c = g.X_BSlot[column].translation()[1]
        out = []
        for chip in self.handles:
            p = self.in_board(root_context, chip.index)
            if abs(p[0]) < g.slot_gap and abs(p[1] - y_c) < g.column_pitch / 2 and 0 < p[2] < g.rim_z:
                out.append(chip.index)
        return out

    def read_board(self, root_context: Context) -> Board:
        """The board as the plant holds it: every chip resting in a cell (ground truth)."""
        g = self.geometry
        grid = np.zeros((g.rows, g.columns), dtype=np.int8)
        for chip in self.handles:
            cell = self.cell_of(root_context, chip.index)
            if cell is not None:
                grid[cell] = chip.colour
        return Board.from_grid(grid)

    def next_unused(self, root_context: Context, colour: int | str) -> int:
        """The first stored chip of `colour` (not on the cup)."""
        p = chip_colour(colour)
        for chip in self.handles:
            if chip.colour == p and self.is_parked(root_context, chip.index) and chip.index != self.held:
                return chip.index
        raise StationError(f"no {NAME[p]} chip left in storage")

    # -- moving chips -------------------------------------------------------
    def _place(self, plant_context: Context, chip: ChipHandle, X_W: RigidTransform, lock: bool) -> None:
        """Put a chip at rest at X_W, locked or free (a locked body's pose can be set as it is)."""
        self.plant.SetFreeBodyPose(plant_context, chip.body, X_W)
        self.plant.SetFreeBodySpatialVelocity(plant_context, chip.body, SpatialVelocity.Zero())
        if lock and not chip.joint.is_locked(plant_context):
            chip.joint.Lock(plant_context)
        elif not lock and chip.joint.is_locked(plant_context):
            chip.joint.Unlock(plant_context)

    def park(self, root_context: Context, index: int) -> None:
        """Put a chip back in storage (locked)."""
        self._place(self._plant_context(root_context), self.handles[index], self.handles[index].parking, lock=True)
        self.refresh_filters(root_context)

    def set_board(self, root_context: Context, board: Board) -> None:
        """Pose chips in the cells of `board` (no physics), park the rest; all locked."""
        g = self.geometry
        if (board.rows, board.columns) != (g.rows, g.columns):
            raise StationError(f"the scene's board is {g.rows} x {g.columns}, got {board.rows} x {board.columns}")
        pc = self._plant_context(root_context)
        free = {p: [c for c in self.handles if c.colour == p] for p in (YELLOW, RED)}
        for p in (YELLOW, RED):
            if board.count(p) > len(free[p]):
                raise StationError(f"the board has {board.count(p)} {NAME[p]} chips, the scene only "
                                   f"{len(free[p])}")
        used = set()
        for r in range(g.rows):
            for c in range(g.columns):
                p = int(board.grid[r, c])
                if p:
                    chip = free[p].pop(0)
                    used.add(chip.index)
                    self._place(pc, chip, g.X_WCell(r, c) @ RigidTransform(R_CHIP_UPRIGHT), lock=True)
        for chip in self.handles:
            if chip.index not in used:
                self._place(pc, chip, chip.parking, lock=True)
        self.refresh_filters(root_context)

    def drop(self, simulator: Simulator, column: int, colour: int | str, *,
             check_full: bool = True, max_time: float = 3.0) -> tuple[int, int] | None:
        """The person drops a chip of `colour` into `column`: release it just above the slot,
        simulate until it rests, lock it and return its (row, col); None if it rests in no cell.

        With `check_full` (default) a column that the plant shows full is refused with
        ColumnFullError before anything moves.
        """
        g = self.geometry
        if not 0 <= column < g.columns:
            raise StationError(f"column {column} is not on the board (0..{g.columns - 1})")
        root = simulator.get_mutable_context()
        if check_full and len(self.in_column(root, column)) >= g.rows:
            raise ColumnFullError(f"column {column} is full ({g.rows} chips)")
        index = self.next_unused(root, colour)
        chip = self.handles[index]
        pc = self._plant_context(root)
        X_WRelease = g.X_WSlot(column) @ RigidTransform(R_CHIP_UPRIGHT, [0, 0, g.chip_radius + 0.002])
        self._place(pc, chip, X_WRelease, lock=False)
        self.refresh_filters(root)
        self.settle(simulator, [index], max_time=max_time)
        chip.joint.Lock(pc)
        self.refresh_filters(root)
        return self.cell_of(root, index)

    def settle(self, simulator: Simulator, indices: list[int], max_time: float = 3.0,
               motion: float = 2e-4, step: float = 0.02) -> float:
        """Advance until the chips `indices` move less than `motion` (m, and 50x that in rad)
        in each of 3 successive `step`s; returns the simulated seconds it took.

        Position, not velocity: a resting 5 g chip keeps a contact chatter of a few mm/s
        that never goes away but moves it by micrometres.
        """
        root = simulator.get_mutable_context()
        pc = self._plant_context(root)
        t0 = root.get_time()
        self.refresh_filters(root)  # chips may have been locked or freed by hand since

        def poses() -> list[RigidTransform]:
            return [self.plant.EvalBodyPoseInWorld(pc, self.handles[i].body) for i in indices]

        before, calm = poses(), 0
        while root.get_time() - t0 < max_time:
            simulator.AdvanceTo(root.get_time() + step)
            now = poses()
            still = all(np.linalg.norm(a.translation() - b.translation()) < motion
                        and a.rotation().inverse().multiply(b.rotation()).ToAngleAxis().angle() < 50 * motion
                        for a, b in zip(before, now))
            before = now
            calm = calm + 1 if still else 0
            if calm >= 3:
                break
        return root.get_time() - t0

    def present(self, root_context: Context, colour: int | str) -> int:
        """Move the next stored chip of `colour` into the feeder cradle (locked there until grasped)."""
        index = self.next_unused(root_context, colour)
        pc = self._plant_context(root_context)
        self._place(pc, self.handles[index], self._pick.CalcPoseInWorld(pc) @ RigidTransform(R_CHIP_UPRIGHT),
                    lock=True)
        self.refresh_filters(root_context)
        return index
