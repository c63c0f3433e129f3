"""The Drake scene: Baxter, the Connect Four board, 42 chips, feeder, table and cameras.

`build_station()` turns ``models/scene.dmd.yaml`` into one diagram (discrete
MultibodyPlant + SceneGraph + two RgbdSensors) and returns a `Station` with
named handles and the operations the game needs (drop a chip for the person,
present a chip to the robot, grasp/release it by suction, lock settled chips).
Board sizes are read back from the plant (frames and collision shapes), so
nobody duplicates the numbers of ``models/connect_four/make_models.py``.
The scene contract (frames, names, units) is ``docs/scene.md``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from pydrake.geometry import (
    ClippingRange,
    CollisionFilterDeclaration,
    ColorRenderCamera,
    DepthRange,
    DepthRenderCamera,
    GeometrySet,
    MakeRenderEngineVtk,
    RenderCameraCore,
    RenderEngineVtkParams,
)
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.math import SpatialVelocity
from pydrake.multibody.parsing import LoadModelDirectives, Parser, ProcessModelDirectives
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, MultibodyPlant
from pydrake.multibody.tree import ModelInstanceIndex
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import Context, Diagram, DiagramBuilder
from pydrake.systems.sensors import CameraInfo, RgbdSensor
from pydrake.visualization import AddDefaultVisualization

from c4drake.game.board import NAME, RED, YELLOW, Board

ROBOT_CAMERA = "robot_camera"
PERSON_CAMERA = "person_camera"
RENDERER = "vtk"
# Vertical fields of view: the robot keeps some margin for a moved board; the person looks closer.
FOV_Y_DEG = {ROBOT_CAMERA: 45.0, PERSON_CAMERA: 34.0}
# A held chip's centre sits this far beyond the cup tip, plus half its thickness.
SUCTION_CLEARANCE = 0.0005
# The chip's body z axis is its cylinder axis; in the board and the feeder it lies along board x.
R_CHIP_UPRIGHT = RotationMatrix.MakeYRotation(math.pi / 2)


OCCLUDER_STORED = RigidTransform([0.0, 0.0, -10.0])


class StationError(ValueError):
    """A scene operation that cannot be done (full column, no chip left, no robot)."""


class ColumnFullError(StationError):
    """The measured state shows the column already holds `rows` chips."""


def models_dir() -> Path:
    """The repository's ``models/`` folder (holds package.xml for ``package://c4drake``)."""
    return Path(__file__).resolve().parents[2] / "models"


def _colour(colour: int | str) -> int:
    if isinstance(colour, str):
        key = colour.strip().lower()
        for p, name in NAME.items():
            if key in (name, name[0]):
                return p
        raise StationError(f"unknown chip colour {colour!r}; use yellow or red")
    if colour not in (YELLOW, RED):
        raise StationError(f"unknown chip colour {colour!r}; use 1 (yellow) or 2 (red)")
    return int(colour)


@dataclass(frozen=True)
class ChipHandle:
    """One chip: `index` into Station.chips, its colour (1 yellow, 2 red) and plant handles."""
    index: int
    colour: int
    body: Any
    joint: Any
    constraint_id: Any  # weld to the suction cup, or None without a robot
    parking: RigidTransform

    @property
    def name(self) -> str:
        return self.body.name()


@dataclass(frozen=True)
class BoardGeometry:
    """Board sizes and world poses, all read from the plant (see `Station.board_geometry`)."""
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


@dataclass
class Station:
    """The built diagram and its named handles (contract: ``docs/scene.md``)."""
    diagram: Diagram
    plant: MultibodyPlant
    scene_graph: Any
    baxter: ModelInstanceIndex | None
    board: ModelInstanceIndex
    chips: list[ChipHandle]
    ports: dict[str, Any]
    cameras: dict[str, RgbdSensor]
    geometry: BoardGeometry
    suction_body: Any = None
    meshcat: Any = None
    occluder: Any = None
    _held: dict = field(default_factory=dict)
    _static_geometry: list = field(default_factory=list)
    _filters: set = field(default_factory=set)

    # -- contexts -----------------------------------------------------------
    def create_context(self) -> Context:
        """A diagram context with every chip parked and locked and every suction weld off."""
        context = self.diagram.CreateDefaultContext()
        self.initialize(context)
        return context

    def initialize(self, root_context: Context) -> None:
        """Park and lock all chips and switch the suction welds off (constraints default on)."""
        pc = self.plant_context(root_context)
        for chip in self.chips:
            if chip.constraint_id is not None:
                self.plant.SetConstraintActiveStatus(pc, chip.constraint_id, False)
            self._place(pc, chip, chip.parking, lock=True)
        if self.occluder is not None:
            self.place_occluder(root_context, None)
        self._refresh_filters(root_context)

    def _refresh_filters(self, root_context: Context) -> None:
        """Exclude contact among locked chips and the static scene (board, table, feeder).

        Locked chips cannot move, yet their resting contacts (cylinder-box, cylinder-cylinder
        via GJK) would still be computed every step; a transient filter in the SceneGraph
        context skips them, while free chips and the robot still touch everything.
        """
        pc = self.plant_context(root_context)
        sg = self.scene_graph.GetMyMutableContextFromRoot(root_context)
        manager = self.scene_graph.collision_filter_manager(sg)
        # Filter ids are unique across contexts: drop the one that is active in this context.
        for old in [f for f in self._filters if manager.IsActive(f)]:
            manager.RemoveDeclaration(old)
            self._filters.discard(old)
        group = list(self._static_geometry)
        for chip in self.chips:
            if chip.joint.is_locked(pc):
                group += self.plant.GetCollisionGeometriesForBody(chip.body)
        self._filters.add(manager.ApplyTransient(CollisionFilterDeclaration().ExcludeWithin(GeometrySet(group))))

    def lock_chip(self, root_context: Context, index: int) -> None:
        """Lock one chip where it is (prefer this to Joint.Lock: it also skips its resting contacts)."""
        pc = self.plant_context(root_context)
        if not self.chips[index].joint.is_locked(pc):
            self.chips[index].joint.Lock(pc)
        self._refresh_filters(root_context)

    def unlock_chips(self, root_context: Context, indices: list[int]) -> None:
        """Free locked chips where they are (they collide again)."""
        pc = self.plant_context(root_context)
        for i in indices:
            if self.chips[i].joint.is_locked(pc):
                self.chips[i].joint.Unlock(pc)
        self._refresh_filters(root_context)

    def place_occluder(self, root_context: Context, X_W: RigidTransform | None) -> None:
        """Put the cardboard box at X_W (None: back in storage, far out of sight); locked."""
        if self.occluder is None:
            raise StationError("this station was built without occluder=True")
        pc = self.plant_context(root_context)
        joint = self.plant.GetJointByName("occluder", self.occluder.model_instance())
        if joint.is_locked(pc):
            joint.Unlock(pc)
        self.plant.SetFreeBodyPose(pc, self.occluder, X_W if X_W is not None else OCCLUDER_STORED)
        joint.Lock(pc)

    def make_simulator(self, context: Context | None = None) -> Simulator:
        """A Simulator on an initialized context (see `create_context`)."""
        simulator = Simulator(self.diagram, context or self.create_context())
        simulator.Initialize()
        return simulator

    def plant_context(self, root_context: Context) -> Context:
        return self.plant.GetMyMutableContextFromRoot(root_context)

    def board_geometry(self) -> BoardGeometry:
        return self.geometry

    # -- chip state, measured in the plant ----------------------------------
    def chip_pose(self, root_context: Context, index: int) -> RigidTransform:
        return self.plant.EvalBodyPoseInWorld(self.plant_context(root_context), self.chips[index].body)

    def chip_in_board(self, root_context: Context, index: int) -> np.ndarray:
        """The chip centre in the board frame."""
        return self.geometry.X_WB.inverse() @ self.chip_pose(root_context, index).translation()

    def is_parked(self, root_context: Context, index: int) -> bool:
        p = self.chip_pose(root_context, index).translation()
        return bool(np.linalg.norm(p - self.chips[index].parking.translation()) < 1e-3)

    def cell_of(self, root_context: Context, index: int, tolerance: float = 0.005) -> tuple[int, int] | None:
        """(row, col) of the cell the chip rests in, or None when it is in no cell."""
        g = self.geometry
        p = self.chip_in_board(root_context, index)
        if abs(p[0]) > g.slot_gap / 2:
            return None
        cells = g.cell_yz()
        d = np.linalg.norm(cells - p[1:], axis=2)
        r, c = np.unravel_index(int(np.argmin(d)), d.shape)
        return (int(r), int(c)) if d[r, c] < tolerance else None

    def chips_in_column(self, root_context: Context, column: int) -> list[int]:
        """Chips whose centre lies inside column `column`'s slot, below the rim (measured)."""
        g = self.geometry
        y_c = g.X_BSlot[column].translation()[1]
        out = []
        for chip in self.chips:
            p = self.chip_in_board(root_context, chip.index)
            if abs(p[0]) < g.slot_gap and abs(p[1] - y_c) < g.column_pitch / 2 and 0 < p[2] < g.rim_z:
                out.append(chip.index)
        return out

    def read_board(self, root_context: Context) -> Board:
        """The board as the plant holds it: every chip resting in a cell (ground truth)."""
        g = self.geometry
        grid = np.zeros((g.rows, g.columns), dtype=np.int8)
        for chip in self.chips:
            cell = self.cell_of(root_context, chip.index)
            if cell is not None:
                grid[cell] = chip.colour
        return Board.from_grid(grid)

    def next_unused_chip(self, root_context: Context, colour: int | str) -> int:
        p = _colour(colour)
        for chip in self.chips:
            if chip.colour == p and self.is_parked(root_context, chip.index) and chip.index not in self._held:
                return chip.index
        raise StationError(f"no {NAME[p]} chip left in storage")

    # -- moving chips -------------------------------------------------------
    def _place(self, plant_context: Context, chip: ChipHandle, X_W: RigidTransform, lock: bool) -> None:
        if chip.joint.is_locked(plant_context):
            chip.joint.Unlock(plant_context)
        self.plant.SetFreeBodyPose(plant_context, chip.body, X_W)
        self.plant.SetFreeBodySpatialVelocity(plant_context, chip.body, SpatialVelocity.Zero())
        if lock:
            chip.joint.Lock(plant_context)

    def park(self, root_context: Context, index: int) -> None:
        """Put a chip back in storage (locked)."""
        self._place(self.plant_context(root_context), self.chips[index], self.chips[index].parking, lock=True)
        self._refresh_filters(root_context)

    def set_board(self, root_context: Context, board: Board) -> None:
        """Pose chips in the cells of `board` (no physics), park the rest; all locked."""
        g = self.geometry
        if (board.rows, board.columns) != (g.rows, g.columns):
            raise StationError(f"the scene's board is {g.rows} x {g.columns}, got {board.rows} x {board.columns}")
        pc = self.plant_context(root_context)
        free = {p: [c for c in self.chips if c.colour == p] for p in (YELLOW, RED)}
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
        for chip in self.chips:
            if chip.index not in used:
                self._place(pc, chip, chip.parking, lock=True)
        self._refresh_filters(root_context)

    def lock_settled(self, root_context: Context, speed: float = 0.03, spin: float = 3.0) -> list[int]:
        """Lock every free, unheld chip that is (nearly) at rest; returns their indices.

        The thresholds sit above the contact chatter (about 1 cm/s, 1-2 rad/s) of resting chips;
        `settle` (position-based) is the surer test before calling this.
        """
        pc = self.plant_context(root_context)
        locked = []
        for chip in self.chips:
            if chip.index in self._held or chip.joint.is_locked(pc):
                continue
            V = self.plant.EvalBodySpatialVelocityInWorld(pc, chip.body)
            if np.linalg.norm(V.translational()) < speed and np.linalg.norm(V.rotational()) < spin:
                chip.joint.Lock(pc)
                locked.append(chip.index)
        if locked:
            self._refresh_filters(root_context)
        return locked

    def drop_chip(self, simulator: Simulator, column: int, colour: int | str, *,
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
        if check_full and len(self.chips_in_column(root, column)) >= g.rows:
            raise ColumnFullError(f"column {column} is full ({g.rows} chips)")
        index = self.next_unused_chip(root, colour)
        chip = self.chips[index]
        pc = self.plant_context(root)
        X_WRelease = g.X_WSlot(column) @ RigidTransform(R_CHIP_UPRIGHT, [0, 0, g.chip_radius + 0.002])
        self._place(pc, chip, X_WRelease, lock=False)
        self._refresh_filters(root)
        self.settle(simulator, [index], max_time=max_time)
        chip.joint.Lock(pc)
        self._refresh_filters(root)
        return self.cell_of(root, index)

    def settle(self, simulator: Simulator, indices: list[int], max_time: float = 3.0,
               motion: float = 2e-4, step: float = 0.02) -> float:
        """Advance until the chips `indices` move less than `motion` (m, and 50x that in rad)
        in each of 3 successive `step`s; returns the simulated seconds it took.

        Position, not velocity: a resting 5 g chip keeps a contact chatter of a few mm/s
        that never goes away but moves it by micrometres.
        """
        root = simulator.get_mutable_context()
        pc = self.plant_context(root)
        t0 = root.get_time()
        self._refresh_filters(root)  # chips may have been locked or freed by hand since

        def poses() -> list[RigidTransform]:
            return [self.plant.EvalBodyPoseInWorld(pc, self.chips[i].body) for i in indices]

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

    def present_chip(self, root_context: Context, colour: int | str) -> int:
        """Move the next stored chip of `colour` into the feeder cradle (locked there until grasped)."""
        index = self.next_unused_chip(root_context, colour)
        X_WPick = self.plant.GetFrameByName("pick", self.plant.GetModelInstanceByName("feeder")).CalcPoseInWorld(
            self.plant_context(root_context))
        self._place(self.plant_context(root_context), self.chips[index],
                    X_WPick @ RigidTransform(R_CHIP_UPRIGHT), lock=True)
        self._refresh_filters(root_context)
        return index

    def grasp(self, root_context: Context, chip_index: int) -> None:
        """Switch on the suction weld for this chip (the cup must be at it) and free its joint."""
        chip = self.chips[chip_index]
        if chip.constraint_id is None:
            raise StationError("this station has no robot, so nothing can grasp a chip")
        self.release(root_context)
        pc = self.plant_context(root_context)
        if chip.joint.is_locked(pc):
            chip.joint.Unlock(pc)
        self.plant.SetConstraintActiveStatus(pc, chip.constraint_id, True)
        self._held[chip_index] = True
        self._refresh_filters(root_context)

    def release(self, root_context: Context) -> int | None:
        """Switch off suction; returns the chip that was held, if any."""
        pc = self.plant_context(root_context)
        held = None
        for i in list(self._held):
            self.plant.SetConstraintActiveStatus(pc, self.chips[i].constraint_id, False)
            held = i
        self._held.clear()
        return held

    def held_chip(self) -> int | None:
        return next(iter(self._held), None)


def _parking_pose(k: int) -> RigidTransform:
    """Storage under the table: a 7 x 6 grid of chips lying flat, apart, one layer per 42."""
    layer, j = divmod(k, 42)
    return RigidTransform([0.55 + 0.05 * (j // 7), -0.45 + 0.06 * (j % 7), 0.30 + 0.06 * layer])


def _collision_shape(inspector: Any, plant: MultibodyPlant, body: Any, name: str) -> tuple[Any, RigidTransform]:
    for gid in plant.GetCollisionGeometriesForBody(body):
        if inspector.GetName(gid).endswith(name):
            return inspector.GetShape(gid), inspector.GetPoseInFrame(gid)
    raise StationError(f"model lacks collision geometry {name!r} on {body.name()}")


def _read_geometry(plant: MultibodyPlant, scene_graph: Any, board: ModelInstanceIndex,
                   chip_body: Any) -> BoardGeometry:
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
    inspector = scene_graph.model_inspector()
    chip_shape, _ = _collision_shape(inspector, plant, chip_body, "collision")
    front, X_front = _collision_shape(inspector, plant, base, "front_wall")
    back, X_back = _collision_shape(inspector, plant, base, "back_wall")
    gap = (X_front.translation()[0] - front.width() / 2) - (X_back.translation()[0] + back.width() / 2)
    return BoardGeometry(
        rows=rows, columns=columns,
        column_pitch=float(cells[(0, 1)].translation()[1] - cells[(0, 0)].translation()[1]),
        row_pitch=float(cells[(1, 0)].translation()[2] - cells[(0, 0)].translation()[2]),
        chip_radius=float(chip_shape.radius()), chip_thickness=float(chip_shape.length()),
        slot_gap=float(gap), X_WB=X_WB, X_BCell=cells, X_BSlot=slots, face_corners_B=corners)


def _camera(builder: DiagramBuilder, scene_graph: Any, name: str, X_WC: RigidTransform,
            width: int, height: int, fov_y: float) -> RgbdSensor:
    core = RenderCameraCore(RENDERER, CameraInfo(width, height, fov_y), ClippingRange(0.05, 6.0), RigidTransform())
    sensor = builder.AddSystem(RgbdSensor(scene_graph.world_frame_id(), X_WC,
                                          ColorRenderCamera(core, False), DepthRenderCamera(core, DepthRange(0.05, 6.0))))
    sensor.set_name(name)
    builder.Connect(scene_graph.get_query_output_port(), sensor.query_object_input_port())
    return sensor


def _load_scene(plant: MultibodyPlant, with_robot: bool, board_pose: RigidTransform | None,
                spare_chips: bool) -> ModelInstanceIndex:
    """Add the directives' models to `plant` (optionally without Baxter) and weld the board."""
    parser = Parser(plant)
    parser.package_map().AddPackageXml(str(models_dir() / "package.xml"))
    directives = LoadModelDirectives(str(models_dir() / "scene.dmd.yaml"))
    kept, nominal_board = [], None
    for d in directives.directives:
        if d.add_model and d.add_model.name == "baxter" or d.add_weld and d.add_weld.child.startswith("baxter::"):
            if not with_robot:
                continue
            if d.add_model and not (models_dir() / "baxter" / "baxter.urdf").exists():
                raise StationError("models/baxter/baxter.urdf is missing; build with with_robot=False")
        if d.add_weld and d.add_weld.child == "board::board_base":
            nominal_board = d.add_weld.X_PC.GetDeterministicValue()
            continue
        kept.append(d)
    directives.directives = kept
    ProcessModelDirectives(directives, plant, parser)
    if spare_chips:
        _add_model_file(plant, "spare_chips.sdf")
    board = plant.GetModelInstanceByName("board")
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("board_base", board),
                     board_pose if board_pose is not None else nominal_board)
    return board


def _add_model_file(plant: MultibodyPlant, sdf_name: str) -> ModelInstanceIndex:
    """Add one model file of models/connect_four/ to the plant."""
    parser = Parser(plant)
    parser.package_map().AddPackageXml(str(models_dir() / "package.xml"))
    return parser.AddModels(str(models_dir() / "connect_four" / sdf_name))[0]


def read_board_geometry(board_pose: RigidTransform | None = None) -> BoardGeometry:
    """The board's geometry from the models alone (no robot, cameras or renderer)."""
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
    board = _load_scene(plant, False, board_pose, False)
    plant.Finalize()
    return _read_geometry(plant, scene_graph, board, plant.GetBodyByName("chip_y_00"))


def build_station(*, with_robot: bool = True, meshcat: Any = None, time_step: float = 1e-3,
                  board_pose: RigidTransform | None = None, spare_chips: bool = False, occluder: bool = False,
                  render_params: RenderEngineVtkParams | None = None,
                  camera_size: tuple[int, int] = (640, 480)) -> Station:
    """Build the scene diagram from ``models/scene.dmd.yaml``.

    with_robot: include Baxter (model `baxter`) and one suction weld per chip.
    board_pose: world pose of the board base (default: the directives' nominal pose).
    spare_chips: 21 more chips of each colour, for pictures of arbitrary boards.
    occluder: a free cardboard box (visual only, model `occluder`), stored out of sight;
    `Station.place_occluder` puts it in front of a camera.
    render_params: VTK renderer settings (lights, background) for the cameras.
    """
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, time_step)
    board = _load_scene(plant, with_robot, board_pose, spare_chips)
    box = None
    if occluder:
        box = plant.GetBodyByName("occluder", _add_model_file(plant, "occluder.sdf"))
    baxter = plant.GetModelInstanceByName("baxter") if with_robot else None
    suction_body, X_CupTip = None, None
    if baxter is not None:
        plant.set_gravity_enabled(baxter, False)
        tip = plant.GetFrameByName("right_suction_tip", baxter)
        suction_body = tip.body()
        X_CupTip = tip.GetFixedPoseInBodyFrame()

    bodies = []
    for tag, p in (("y", YELLOW), ("r", RED)):
        k = 0
        while True:
            name = f"chip_{tag}_{k:02d}"
            if not plant.HasBodyNamed(name):
                break
            bodies.append((p, plant.GetBodyByName(name)))
            k += 1
    chip_t = None
    constraint_ids = []
    for p, body in bodies:
        if suction_body is not None:
            if chip_t is None:
                shape, _ = _collision_shape(scene_graph.model_inspector(), plant, body, "collision")
                chip_t = shape.length()
            X_AP = X_CupTip @ RigidTransform([0, 0, chip_t / 2 + SUCTION_CLEARANCE])
            constraint_ids.append(plant.AddWeldConstraint(suction_body, X_AP, body, RigidTransform()))
        else:
            constraint_ids.append(None)
    plant.Finalize()

    chips = [ChipHandle(index=i, colour=p, body=body, joint=plant.GetJointByName(body.name(), body.model_instance()),
                        constraint_id=constraint_ids[i], parking=_parking_pose(i))
             for i, (p, body) in enumerate(bodies)]
    for chip in chips:
        plant.SetDefaultFloatingBaseBodyPose(chip.body, chip.parking)
    if box is not None:
        plant.SetDefaultFloatingBaseBodyPose(box, OCCLUDER_STORED)
    geometry = _read_geometry(plant, scene_graph, board, bodies[0][1])

    params = render_params or RenderEngineVtkParams(default_clear_color=[0.93, 0.93, 0.92])  # = render.BACKGROUND
    scene_graph.AddRenderer(RENDERER, MakeRenderEngineVtk(params))
    ports: dict[str, Any] = {}
    cameras = {}
    width, height = camera_size
    for name in (ROBOT_CAMERA, PERSON_CAMERA):
        X_WC = plant.GetFrameByName(f"{name}_optical").GetFixedPoseInBodyFrame()
        cameras[name] = _camera(builder, scene_graph, name, X_WC, width, height, math.radians(FOV_Y_DEG[name]))
        ports[f"{name}.rgb_image"] = builder.ExportOutput(cameras[name].color_image_output_port(), f"{name}.rgb_image")
        ports[f"{name}.depth_image"] = builder.ExportOutput(cameras[name].depth_image_32F_output_port(),
                                                            f"{name}.depth_image")
    if baxter is not None:
        ports["baxter.desired_state"] = builder.ExportInput(plant.get_desired_state_input_port(baxter),
                                                            "baxter.desired_state")
        ports["baxter.actuation"] = builder.ExportInput(plant.get_actuation_input_port(baxter), "baxter.actuation")
        ports["baxter.state"] = builder.ExportOutput(plant.get_state_output_port(baxter), "baxter.state")
    ports["plant.state"] = builder.ExportOutput(plant.get_state_output_port(), "plant.state")
    ports["body_poses"] = builder.ExportOutput(plant.get_body_poses_output_port(), "body_poses")
    ports["query_object"] = builder.ExportOutput(scene_graph.get_query_output_port(), "query_object")
    if meshcat is not None:
        AddDefaultVisualization(builder, meshcat=meshcat)
    diagram = builder.Build()
    diagram.set_name("c4drake_station")
    static = []
    for name in ("board", "table", "feeder"):
        for body_index in plant.GetBodyIndices(plant.GetModelInstanceByName(name)):
            static += plant.GetCollisionGeometriesForBody(plant.get_body(body_index))
    return Station(_static_geometry=static, diagram=diagram, plant=plant, scene_graph=scene_graph, baxter=baxter, board=board,
                   chips=chips, ports=ports, cameras=cameras, geometry=geometry,
                   suction_body=suction_body, meshcat=meshcat, occluder=box)
