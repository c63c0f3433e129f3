"""The scene as data: ``models/scenario.yaml`` loaded into a typed `Scenario`.

As in Drake's examples/hardware_sim, one YAML file names the model directives,
the plant's settings, the render engines and the cameras, each in Drake's own
config type (ModelDirective, MultibodyPlantConfig, RenderEngineVtkParams,
CameraConfig), so a camera or a contact setting changes by an edit of the file.
The names below are those of the scene contract (``docs/scene.md``) that code
looks models, frames and cameras up by.
"""
# No `from __future__ import annotations` here: yaml_load_typed reads the Scenario's
# field types, and they must be types, not strings.
import dataclasses
from pathlib import Path

from pydrake.common.yaml import yaml_load_typed
from pydrake.geometry import RenderEngineVtkParams
from pydrake.math import RigidTransform
from pydrake.multibody.parsing import (
    FlattenModelDirectives,
    ModelDirective,
    ModelDirectives,
    PackageMap,
    Parser,
    ProcessModelDirectives,
)
from pydrake.multibody.plant import MultibodyPlant, MultibodyPlantConfig
from pydrake.multibody.tree import ModelInstanceIndex
from pydrake.systems.sensors import CameraConfig

from c4drake.sim.errors import StationError

ROBOT = "baxter"
ROBOT_CAMERA = "robot_camera"
PERSON_CAMERA = "person_camera"
# The models that never move: the arm's obstacles, and nothing in them touches anything else of them.
STATIC_MODELS = ("board", "table", "feeder")
BOARD_BASE = "board::board_base"   # its weld to the world is the board's pose


def models_dir() -> Path:
    """The repository's ``models/`` folder (holds package.xml for ``package://c4drake``)."""
    return Path(__file__).resolve().parents[2] / "models"


def add_package(package_map: PackageMap) -> None:
    """Make ``package://c4drake/...`` (the files under ``models/``) resolvable."""
    package_map.AddPackageXml(str(models_dir() / "package.xml"))


def scene_parser(plant: MultibodyPlant) -> Parser:
    """A parser into `plant` that finds our models."""
    parser = Parser(plant)
    add_package(parser.package_map())
    return parser


@dataclasses.dataclass
class Scenario:
    """What ``models/scenario.yaml`` holds (see there); cameras and renderers are keyed by name."""
    directives: list[ModelDirective] = dataclasses.field(default_factory=list)
    plant_config: MultibodyPlantConfig = dataclasses.field(default_factory=MultibodyPlantConfig)
    renderers: dict[str, RenderEngineVtkParams] = dataclasses.field(default_factory=dict)
    cameras: dict[str, CameraConfig] = dataclasses.field(default_factory=dict)

    def flat_directives(self) -> list[ModelDirective]:
        """The directives with every included directives file spliced in."""
        package_map = PackageMap()
        add_package(package_map)
        return FlattenModelDirectives(ModelDirectives(directives=self.directives), package_map).directives

    def nominal_board_pose(self) -> RigidTransform:
        """Where the directives put the board (what the robot believes before looking)."""
        for d in self.flat_directives():
            if d.add_weld and d.add_weld.child == BOARD_BASE:
                return d.add_weld.X_PC.GetDeterministicValue()
        raise StationError(f"the scenario has no weld for {BOARD_BASE}")

    def model_url(self, name: str) -> str:
        """The file the directives add model `name` from."""
        for d in self.flat_directives():
            if d.add_model and d.add_model.name == name:
                return d.add_model.file
        raise StationError(f"the scenario adds no model {name!r}")

    def renderer_names(self) -> set[str]:
        """Every render engine the scene has: those declared and those the cameras name."""
        return set(self.renderers) | {camera.renderer_name for camera in self.cameras.values()}


def load_scenario(filename: Path | None = None, data: str | None = None) -> Scenario:
    """The scenario in `filename` (default ``models/scenario.yaml``), then any YAML text
    `data` on top of it (``cameras: {robot_camera: {width: 320}}`` changes one field)."""
    scenario = yaml_load_typed(schema=Scenario, filename=str(filename or models_dir() / "scenario.yaml"),
                               defaults=Scenario())
    if data:
        scenario = yaml_load_typed(schema=Scenario, data=data, defaults=scenario, retain_map_defaults=True)
    for name, camera in scenario.cameras.items():
        camera.name = name
    return scenario


def add_scene_models(plant: MultibodyPlant, scenario: Scenario, *, with_robot: bool = True,
                     board_pose: RigidTransform | None = None, spare_chips: bool = False) -> ModelInstanceIndex:
    """Add the directives' models to `plant` (optionally without the robot) and weld the
    board at `board_pose` (default: where the directives weld it); returns the board."""
    kept = []
    for d in scenario.flat_directives():
        robot_part = (d.add_model and d.add_model.name == ROBOT
                      or d.add_weld and d.add_weld.child.startswith(ROBOT + "::"))
        board_weld = d.add_weld and d.add_weld.child == BOARD_BASE
        if (robot_part and not with_robot) or board_weld:
            continue
        kept.append(d)
    parser = scene_parser(plant)
    ProcessModelDirectives(ModelDirectives(directives=kept), plant, parser)
    if spare_chips:
        add_model_file(plant, "spare_chips.sdf")
    board = plant.GetModelInstanceByName("board")
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("board_base", board),
                     board_pose if board_pose is not None else scenario.nominal_board_pose())
    return board


def add_model_file(plant: MultibodyPlant, sdf_name: str) -> ModelInstanceIndex:
    """Add one model file of ``models/connect_four/`` to the plant (props the directives leave out)."""
    return scene_parser(plant).AddModelsFromUrl(f"package://c4drake/connect_four/{sdf_name}")[0]
