"""Runs planned moves on the station's PD-actuated Baxter.

The station's discrete plant has PD actuators (gains in our URDF) whose
desired-state input we feed from the trajectory at a control rate, together
with inverse-dynamics feedforward torques from the robot-only planning plant
(same URDF, gravity off as in the station), so the arm tracks the plan closely
and is at rest when the suction engages and releases.
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from pydrake.systems.analysis import Simulator

from planning.model import HEAD, HEAD_PAN, LEFT_ARM, LEFT_PARKED, RIGHT_ARM, PlanningModel
from planning.trajectory import MovePlan

CONTROL_DT = 0.005       # s between desired-state updates
SETTLE_MAX_S = 1.5       # s allowed for a dropped chip to come to rest after the move


@dataclass(frozen=True)
class Execution:
    """What happened when a plan ran, measured in the station's plant."""
    column: int
    chip: int
    release_error_m: float        # held chip centre to the slot's centre line, at release
    release_speed_m_s: float      # the held chip's speed when the suction lets go
    landed_cell: tuple[int, int] | None
    max_tracking_error_rad: float
    sim_s: float
    wall_s: float

    @property
    def landed_column(self) -> int | None:
        return None if self.landed_cell is None else self.landed_cell[1]


class ArmDriver:
    """Feeds one station simulator with joint targets and suction commands."""

    def __init__(self, station, simulator: Simulator, model: PlanningModel):
        self.station = station
        self.simulator = simulator
        self.model = model
        plant = station.plant
        self.root = simulator.get_mutable_context()
        self.plant_context = station.plant_context(self.root)
        names = [plant.get_joint_actuator(i).joint().name() for i in plant.GetJointActuatorIndices(station.baxter)]
        self.n = len(names)
        self.right_slots = np.array([names.index(j) for j in RIGHT_ARM])
        self.desired = np.zeros(2 * self.n)
        for j, q in zip(LEFT_ARM + HEAD, np.concatenate([LEFT_PARKED, HEAD_PAN])):
            self.desired[names.index(j)] = q
        self.feedforward = np.zeros(self.n)
        diagram = station.diagram
        self._desired_port = diagram.get_input_port(station.ports["baxter.desired_state"])
        self._actuation_port = diagram.get_input_port(station.ports["baxter.actuation"])
        self._joints = [plant.GetJointByName(j, station.baxter) for j in names]
        self._right_q = np.array([plant.GetJointByName(j, station.baxter).position_start() for j in RIGHT_ARM])

    def _command(self, q: np.ndarray, v: np.ndarray, tau: np.ndarray) -> None:
        self.desired[self.right_slots] = q
        self.desired[self.n + self.right_slots] = v
        self.feedforward[self.right_slots] = tau
        self._desired_port.FixValue(self.root, self.desired)
        self._actuation_port.FixValue(self.root, self.feedforward)

    def right_positions(self) -> np.ndarray:
        return self.station.plant.GetPositions(self.plant_context)[self._right_q]

    def place(self, q_right: np.ndarray) -> None:
        """Put the arm at rest at `q_right` (a fresh simulation's start) and hold it there."""
        for k, joint in enumerate(self._joints):
            joint.set_angle(self.plant_context, self.desired[k])
            joint.set_angular_rate(self.plant_context, 0.0)
        for slot, q in zip(self.right_slots, q_right):
            self._joints[slot].set_angle(self.plant_context, q)
        self._command(np.asarray(q_right), np.zeros(len(q_right)), np.zeros(len(q_right)))

    def _at_rest(self, chip: int, speed: float = 0.003, spin: float = 0.3) -> bool:
        V = self.station.plant.EvalBodySpatialVelocityInWorld(self.plant_context, self.station.chips[chip].body)
        return bool(np.linalg.norm(V.translational()) < speed and np.linalg.norm(V.rotational()) < spin)

    def run(self, plan: MovePlan, chip: int, slot_line) -> Execution:
        """Executes `plan` carrying station chip `chip`; `slot_line(p_W) -> metres` gives a
        point's distance from the intended slot's centre line (for the release error)."""
        wall0 = time.perf_counter()
        traj = plan.trajectory
        ticks = np.arange(int(np.ceil(plan.duration / CONTROL_DT)) + 1)
        # Each tick's command is the plan half a tick ahead; the tracking error is taken a tick on.
        t_command = np.minimum((ticks + 0.5) * CONTROL_DT, plan.duration)
        q_cmd, v_cmd, a_cmd = (traj.vector_values(t_command), traj.derivative(1).vector_values(t_command),
                               traj.derivative(2).vector_values(t_command))
        q_ref = traj.vector_values(np.minimum((ticks + 1) * CONTROL_DT, plan.duration))
        t0 = self.root.get_time()
        grasped = released = False
        release_error = release_speed = float("nan")
        worst = 0.0
        for k in ticks:
            q, v = q_cmd[:, k], v_cmd[:, k]
            self._command(q, v, self.model.inverse_dynamics(q, v, a_cmd[:, k]))
            t_now = k * CONTROL_DT
            if not grasped and t_now >= plan.grasp_time:
                self.station.hand.grasp(self.root, chip)
                grasped = True
            if not released and t_now >= plan.release_time:
                release_error = float(slot_line(self.station.chips.pose(self.root, chip).translation()))
                release_speed = float(np.linalg.norm(self.station.plant.EvalBodySpatialVelocityInWorld(
                    self.plant_context, self.station.chips[chip].body).translational()))
                self.station.hand.release(self.root)
                released = True
            self.simulator.AdvanceTo(t0 + (k + 1) * CONTROL_DT)
            worst = max(worst, float(np.max(np.abs(self.right_positions() - q_ref[:, k]))))
        self._command(traj.value(plan.duration).ravel(), np.zeros(7), np.zeros(7))
        if not self._at_rest(chip):   # it fell while the arm went home; usually settled by now
            self.station.chips.settle(self.simulator, [chip], max_time=SETTLE_MAX_S)
        body_joint = self.station.chips[chip].joint
        if not body_joint.is_locked(self.plant_context):
            body_joint.Lock(self.plant_context)
        return Execution(plan.column, chip, release_error, release_speed, self.station.chips.cell_of(self.root, chip),
                         worst, self.root.get_time() - t0, time.perf_counter() - wall0)
