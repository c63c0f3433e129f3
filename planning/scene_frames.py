"""Reads what the arm needs (slots, pick frame, chip size, obstacle shapes)
from a plant that holds the scene's models, so planning never repeats a
board, table or feeder number.

Works on the station's plant (`c4drake.sim.station.build_station`) or on any plant
loaded from the scenario's directives; model instances and frames are looked up by the names
of the scene contract (docs/scene.md).
"""
from __future__ import annotations

from pydrake.geometry import SceneGraph
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import Context

from c4drake.sim.chips import chip_shape
from c4drake.sim.scenario import ROBOT, STATIC_MODELS
from planning.model import Obstacle, SceneFrames


def obstacles_from_plant(plant: MultibodyPlant, scene_graph: SceneGraph, context: Context) -> tuple[Obstacle, ...]:
    """Every proximity shape on the bodies of the static models (board, table, feeder), posed in the world."""
    inspector = scene_graph.model_inspector()
    out = []
    for kind in STATIC_MODELS:
        instance = plant.GetModelInstanceByName(kind)
        for index in plant.GetBodyIndices(instance):
            body = plant.get_body(index)
            X_WB = plant.EvalBodyPoseInWorld(context, body)
            for gid in plant.GetCollisionGeometriesForBody(body):
                if inspector.GetProximityProperties(gid) is None:
                    continue
                X_BG = inspector.GetPoseInFrame(gid)
                out.append(Obstacle(f"{kind}::{inspector.GetName(gid)}", kind, inspector.GetShape(gid), X_WB @ X_BG))
    return tuple(out)


def board_body_pose(plant: MultibodyPlant, context: Context) -> RigidTransform:
    """World pose of the board's base body (what `board_pose` moves)."""
    board = plant.GetModelInstanceByName("board")
    return plant.EvalBodyPoseInWorld(context, plant.get_body(plant.GetBodyIndices(board)[0]))


def frames_from_plant(plant: MultibodyPlant, scene_graph: SceneGraph, context: Context) -> SceneFrames:
    """The arm's view of the scene as modelled (board at its model pose)."""
    board = plant.GetModelInstanceByName("board")
    feeder = plant.GetModelInstanceByName("feeder")
    baxter = plant.GetModelInstanceByName(ROBOT)
    slots = []
    while plant.HasFrameNamed(f"slot_{len(slots)}", board):
        slots.append(plant.GetFrameByName(f"slot_{len(slots)}", board).CalcPoseInWorld(context))
    if not slots:
        raise ValueError("the board model has no slot_0 frame")
    chip = chip_shape(plant, scene_graph)
    return SceneFrames(
        X_W_base=plant.GetFrameByName("base", baxter).CalcPoseInWorld(context),
        slot_poses=tuple(slots),
        pick=plant.GetFrameByName("pick", feeder).CalcPoseInWorld(context),
        chip_radius=chip.radius(),
        chip_thickness=chip.length(),
        obstacles=obstacles_from_plant(plant, scene_graph, context),
    )
