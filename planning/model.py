"""The robot-only planning model: Baxter plus static copies of the board, table
and feeder collision geometry.

Why a separate plant: inverse kinematics on the full 42-chip station plant is
slow and fails (docs/drake.md), while the arm only needs to know where the static
obstacles are. Obstacle shapes are copied from the station's SceneGraph, so no
board or table dimension is written twice; the board can be placed at a
*measured* pose (board localisation) instead of its modelled one.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pydrake.geometry import Cylinder, ProximityProperties, Shape
from pydrake.math import RigidTransform
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, MultibodyPlant
from pydrake.multibody.tree import ModelInstanceIndex, MultibodyForces, SpatialInertia
from pydrake.systems.framework import Context, Diagram, DiagramBuilder

from c4drake.sim.hand import TIP_FRAME, held_chip_offset
from c4drake.sim.scenario import ROBOT, STATIC_MODELS, load_scenario, scene_parser

RIGHT_ARM = tuple(f"right_{j}" for j in ("s0", "s1", "e0", "e1", "w0", "w1", "w2"))
LEFT_ARM = tuple(f"left_{j}" for j in ("s0", "s1", "e0", "e1", "w0", "w1", "w2"))
HEAD = ("head_pan",)

# The maker's "untucked" right arm: the IK posture the arm prefers (a cost pulls
# solutions toward it, which keeps them unique and reproducible).
RIGHT_UNTUCKED = np.array([0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.50])
# Left arm swung out to the robot's left and raised, away from the board and out
# of the robot camera's view; held there for the whole game.
LEFT_PARKED = np.array([0.9, -0.6, -1.19, 1.94, 0.67, 1.03, -0.50])
HEAD_PAN = np.array([0.0])


@dataclass(frozen=True)
class Obstacle:
    """One static collision shape of the scene, posed in the world."""
    name: str
    kind: str  # one of STATIC_MODELS: "board", "table" or "feeder"
    shape: Shape
    X_WG: RigidTransform


@dataclass(frozen=True)
class SceneFrames:
    """What the arm needs from the scene, all read from the station's plant.

    slot_poses[c]: world pose of `slot_c` (top opening of column c; x axis
    toward the person = the chip axis in the board). pick: `feeder::pick`.
    """
    X_W_base: RigidTransform
    slot_poses: tuple[RigidTransform, ...]
    pick: RigidTransform
    chip_radius: float
    chip_thickness: float
    obstacles: tuple[Obstacle, ...] = field(default_factory=tuple)

    @property
    def columns(self) -> int:
        return len(self.slot_poses)

    def held_chip_offset(self) -> float:
        """Distance from the cup tip to a held chip's centre along the tip z (the contract)."""
        return held_chip_offset(self.chip_thickness)

    def with_board_pose(self, X_W_board_measured: RigidTransform, X_W_board_model: RigidTransform) -> SceneFrames:
        """The same scene with the board (its slots and obstacle shapes) moved from
        its modelled pose to a measured one."""
        X_move = X_W_board_measured @ X_W_board_model.inverse()
        obstacles = tuple(Obstacle(o.name, o.kind, o.shape, X_move @ o.X_WG) if o.kind == "board" else o
                          for o in self.obstacles)
        return SceneFrames(self.X_W_base, tuple(X_move @ X for X in self.slot_poses), self.pick,
                           self.chip_radius, self.chip_thickness, obstacles)


def add_baxter(plant: MultibodyPlant, X_W_base: RigidTransform) -> ModelInstanceIndex:
    """Parses the scenario's Baxter model into `plant` and welds its base at `X_W_base`."""
    (baxter,) = scene_parser(plant).AddModelsFromUrl(load_scenario().model_url(ROBOT))
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base", baxter), X_W_base)
    return baxter


class PlanningModel:
    """Robot-only plant + SceneGraph with the obstacles and a phantom held chip.

    The phantom chip sits on the suction cup at the held-chip pose so that the
    carried chip's clearance is part of every distance query (it is there even
    when nothing is held, which only makes checks more conservative).
    """

    def __init__(self, frames: SceneFrames):
        self.frames = frames
        builder = DiagramBuilder()
        self.plant, self.scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
        plant = self.plant
        self.baxter = add_baxter(plant, frames.X_W_base)
        # The station runs the robot without gravity (its PD actuators track
        # better); feedforward torques from this plant must match that.
        plant.set_gravity_enabled(self.baxter, False)
        self.tip = plant.GetFrameByName(TIP_FRAME, self.baxter)
        self.obstacle_ids: dict[str, list] = {kind: [] for kind in STATIC_MODELS}
        obstacles = plant.AddModelInstance("obstacles")
        body = plant.AddRigidBody("static_obstacles", obstacles, SpatialInertia.Zero())
        plant.WeldFrames(plant.world_frame(), body.body_frame(), RigidTransform())
        for o in frames.obstacles:
            gid = plant.RegisterCollisionGeometry(body, o.X_WG, o.shape, o.name, ProximityProperties())
            plant.RegisterVisualGeometry(body, o.X_WG, o.shape, o.name + "_visual", np.array([0.2, 0.3, 0.8, 0.4]))
            self.obstacle_ids[o.kind].append(gid)
        cup = self.tip.body()
        X_cup_chip = self.tip.GetFixedPoseInBodyFrame() @ RigidTransform([0, 0, frames.held_chip_offset()])
        chip = Cylinder(frames.chip_radius, frames.chip_thickness)
        self.held_chip_id = plant.RegisterCollisionGeometry(cup, X_cup_chip, chip, "held_chip", ProximityProperties())
        plant.Finalize()
        self.diagram: Diagram = builder.Build()
        self.context: Context = self.diagram.CreateDefaultContext()
        self.plant_context = plant.GetMyMutableContextFromRoot(self.context)
        self.sg_context = self.scene_graph.GetMyContextFromRoot(self.context)

        self.right_index = np.array([self._q_index(j) for j in RIGHT_ARM])
        self.right_v_index = np.array([plant.GetJointByName(j, self.baxter).velocity_start() for j in RIGHT_ARM])
        self.fixed_index = np.array([self._q_index(j) for j in LEFT_ARM + HEAD])
        self.q_fixed = np.concatenate([LEFT_PARKED, HEAD_PAN])
        self.lower = plant.GetPositionLowerLimits()[self.right_index]
        self.upper = plant.GetPositionUpperLimits()[self.right_index]
        self.velocity_limits = plant.GetVelocityUpperLimits()[self.right_index]
        self._no_forces = MultibodyForces(plant)
        self.effort_limits = np.zeros(plant.num_velocities())   # every joint, in velocity order
        for index in plant.GetJointActuatorIndices(self.baxter):
            actuator = plant.get_joint_actuator(index)
            self.effort_limits[actuator.joint().velocity_start()] = actuator.effort_limit()

    def _q_index(self, joint: str) -> int:
        return self.plant.GetJointByName(joint, self.baxter).position_start()

    def full_q(self, q_right: np.ndarray) -> np.ndarray:
        """Right-arm joints -> all plant positions (left arm and head at their fixed pose)."""
        q = np.zeros(self.plant.num_positions())
        q[self.right_index] = q_right
        q[self.fixed_index] = self.q_fixed
        return q

    def set_right(self, q_right: np.ndarray) -> None:
        self.plant.SetPositions(self.plant_context, self.full_q(q_right))

    def tip_pose(self, q_right: np.ndarray) -> RigidTransform:
        self.set_right(q_right)
        return self.tip.CalcPoseInWorld(self.plant_context)

    def inverse_dynamics(self, q_right: np.ndarray, v_right: np.ndarray, a_right: np.ndarray) -> np.ndarray:
        """Right-arm joint torques that produce acceleration `a_right` (no gravity, as in the station)."""
        self.set_right(q_right)
        v = np.zeros(self.plant.num_velocities())
        a = np.zeros(self.plant.num_velocities())
        v[self.right_v_index] = v_right
        a[self.right_v_index] = a_right
        self.plant.SetVelocities(self.plant_context, v)
        tau = self.plant.CalcInverseDynamics(self.plant_context, a, self._no_forces)
        return tau[self.right_v_index]

    def clearances(self, q_right: np.ndarray, max_distance: float = 0.2) -> dict[str, float]:
        """Smallest signed distance from the robot (with the phantom chip) to each
        obstacle kind, and to itself ("self"), capped at `max_distance`."""
        self.set_right(q_right)
        query = self.scene_graph.get_query_output_port().Eval(self.sg_context)
        out = dict.fromkeys((*STATIC_MODELS, "self"), max_distance)
        kind_of = {g: k for k, ids in self.obstacle_ids.items() for g in ids}
        for pair in query.ComputeSignedDistancePairwiseClosestPoints(max_distance):
            kinds = {kind_of.get(pair.id_A), kind_of.get(pair.id_B)}
            kinds.discard(None)
            key = kinds.pop() if kinds else "self"
            out[key] = min(out[key], pair.distance)
        return out
