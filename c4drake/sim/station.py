"""The Drake station: one diagram built from the scenario, and its named handles.

`build_station(scenario)` turns ``models/scenario.yaml`` (directives, plant settings,
render engines, cameras) into a discrete MultibodyPlant + SceneGraph + one RgbdSensor
per camera and returns a `Station`: the diagram, its named ports and cameras, the
board's geometry, the chips (`c4drake.sim.chips`) and the suction hand
(`c4drake.sim.hand`). The scene contract (frames, names, units) is ``docs/scene.md``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from pydrake.geometry import MakeRenderEngineVtk
from pydrake.lcm import DrakeLcm
from pydrake.math import RigidTransform
from pydrake.multibody.plant import AddMultibodyPlant, AddMultibodyPlantSceneGraph, MultibodyPlant
from pydrake.multibody.tree import ModelInstanceIndex
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import Context, Diagram, DiagramBuilder
from pydrake.systems.sensors import ApplyCameraConfig, RgbdSensor

from c4drake.sim.chips import Chips, chip_bodies, chip_shape
from c4drake.sim.errors import StationError
from c4drake.sim.geometry import BoardGeometry, read_geometry
from c4drake.sim.hand import Hand, add_suction_welds
from c4drake.sim.scenario import ROBOT, Scenario, add_model_file, add_scene_models, load_scenario

OCCLUDER_STORED = RigidTransform([0.0, 0.0, -10.0])


@dataclass
class Station:
    """The built diagram and its named handles (contract: ``docs/scene.md``)."""
    scenario: Scenario
    diagram: Diagram
    plant: MultibodyPlant
    scene_graph: Any
    baxter: ModelInstanceIndex | None
    board: ModelInstanceIndex
    chips: Chips
    hand: Hand
    ports: dict[str, Any]
    cameras: dict[str, RgbdSensor]
    geometry: BoardGeometry
    meshcat: Any = None
    occluder: Any = None

    def create_context(self) -> Context:
        """A diagram context with every chip parked and locked and every suction weld off."""
        context = self.diagram.CreateDefaultContext()
        self.initialize(context)
        return context

    def initialize(self, root_context: Context) -> None:
        """Switch the suction welds off (the plant builds them on), store the chips and the box."""
        self.hand.switch_off(root_context)
        self.chips.store_all(root_context)
        if self.occluder is not None:
            self.place_occluder(root_context, None)

    def make_simulator(self, context: Context | None = None, *, pictures: bool = False) -> Simulator:
        """A Simulator on an initialized context (see `create_context`).

        Unless `pictures`, the context loses its render engines first: with one, SceneGraph
        pushes every visual geometry's pose to VTK at every plant step (docs/drake.md, Speed,
        has the figures). Pictures of a simulation come from a second context posed like it
        (as `c4drake.robot.Robot` takes them), or from this one with `pictures=True`."""
        context = context or self.create_context()
        if not pictures:
            self.drop_renderers(context)
        simulator = Simulator(self.diagram, context)
        simulator.Initialize()
        return simulator

    def drop_renderers(self, root_context: Context) -> None:
        """Remove the scenario's render engines from one context (see `make_simulator`)."""
        sg_context = self.scene_graph.GetMyMutableContextFromRoot(root_context)
        for name in self.scenario.renderer_names():
            if self.scene_graph.HasRenderer(sg_context, name):
                self.scene_graph.RemoveRenderer(sg_context, name)

    def plant_context(self, root_context: Context) -> Context:
        return self.plant.GetMyMutableContextFromRoot(root_context)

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


def read_board_geometry(board_pose: RigidTransform | None = None) -> BoardGeometry:
    """The board's geometry from the models alone (no robot, cameras or renderer)."""
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
    board = add_scene_models(plant, load_scenario(), with_robot=False, board_pose=board_pose)
    plant.Finalize()
    return read_geometry(plant, scene_graph, board, chip_shape(plant, scene_graph))


def build_station(scenario: Scenario | None = None, *, with_robot: bool = True, meshcat: Any = None,
                  board_pose: RigidTransform | None = None, spare_chips: bool = False,
                  occluder: bool = False) -> Station:
    """Build the scene diagram of `scenario` (default: ``models/scenario.yaml``).

    with_robot: include Baxter (model `baxter`) and one suction weld per chip.
    board_pose: world pose of the board base (default: the directives' nominal pose).
    spare_chips: 21 more chips of each colour, for pictures of arbitrary boards.
    occluder: a free cardboard box (visual only, model `occluder`), stored out of sight;
    `Station.place_occluder` puts it in front of a camera.
    """
    scenario = scenario if scenario is not None else load_scenario()
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(scenario.plant_config, builder)
    board = add_scene_models(plant, scenario, with_robot=with_robot, board_pose=board_pose, spare_chips=spare_chips)
    box = plant.GetBodyByName("occluder", add_model_file(plant, "occluder.sdf")) if occluder else None
    baxter = plant.GetModelInstanceByName(ROBOT) if with_robot else None
    welds = []
    if baxter is not None:
        plant.set_gravity_enabled(baxter, False)
        bodies = [body for same_colour in chip_bodies(plant).values() for body in same_colour]
        welds = add_suction_welds(plant, baxter, bodies, chip_shape(plant, scene_graph).length())
    plant.Finalize()

    geometry = read_geometry(plant, scene_graph, board, chip_shape(plant, scene_graph))
    chips = Chips(plant, scene_graph, geometry)
    if box is not None:
        plant.SetDefaultFloatingBaseBodyPose(box, OCCLUDER_STORED)
    cameras = _add_cameras(builder, scenario, plant, scene_graph)
    ports: dict[str, Any] = {}
    for name, sensor in cameras.items():
        ports[f"{name}.rgb_image"] = builder.ExportOutput(sensor.color_image_output_port(), f"{name}.rgb_image")
        ports[f"{name}.depth_image"] = builder.ExportOutput(sensor.depth_image_32F_output_port(),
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
        from pydrake.visualization import AddDefaultVisualization  # imports matplotlib: 0.4 s, only for Meshcat

        AddDefaultVisualization(builder, meshcat=meshcat)
    diagram = builder.Build()
    diagram.set_name("c4drake_station")
    return Station(scenario=scenario, diagram=diagram, plant=plant, scene_graph=scene_graph, baxter=baxter,
                   board=board, chips=chips, hand=Hand(plant, chips, welds), ports=ports, cameras=cameras,
                   geometry=geometry, meshcat=meshcat, occluder=box)


def _add_cameras(builder: DiagramBuilder, scenario: Scenario, plant: MultibodyPlant,
                 scene_graph: Any) -> dict[str, RgbdSensor]:
    """The scenario's render engines, and one RgbdSensor per camera, by name.

    With no output delay ApplyCameraConfig adds a plain RgbdSensor, which renders only
    when one of its ports is evaluated; a null LCM keeps it from publishing images.
    """
    for name, params in scenario.renderers.items():
        scene_graph.AddRenderer(name, MakeRenderEngineVtk(params))
    no_lcm = DrakeLcm("memq://null")
    cameras = {}
    for name, config in scenario.cameras.items():
        ApplyCameraConfig(config=config, builder=builder, plant=plant, scene_graph=scene_graph, lcm=no_lcm)
        cameras[name] = builder.GetMutableSubsystemByName(f"rgbd_sensor_{config.name}")
    return cameras
