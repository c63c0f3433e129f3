"""The suction cup on Baxter's right hand: a weld per chip, switched on to grasp.

A discrete plant's weld constraints are fixed when the plant is built and switched
on and off per context (``docs/drake.md``), so every chip gets its own weld at the
held-chip pose: its face against the cup tip, its centre `held_chip_offset` beyond it
along the tip's z axis (``docs/scene.md``).
"""
from __future__ import annotations

from typing import Any

from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import ModelInstanceIndex
from pydrake.systems.framework import Context

from c4drake.sim.chips import Chips
from c4drake.sim.errors import StationError

TIP_FRAME = "right_suction_tip"   # the robot's tool frame; the cup's axis is its z
SUCTION_CLEARANCE = 0.0005        # m between the cup tip and a held chip's face


def held_chip_offset(chip_thickness: float) -> float:
    """Distance from the cup tip to a held chip's centre along the tip's z axis."""
    return chip_thickness / 2 + SUCTION_CLEARANCE


def add_suction_welds(plant: MultibodyPlant, robot: ModelInstanceIndex, bodies: list[Any],
                      chip_thickness: float) -> list[Any]:
    """One weld constraint from the cup to each chip body, at the held-chip pose (before Finalize)."""
    tip = plant.GetFrameByName(TIP_FRAME, robot)
    X_CupChip = tip.GetFixedPoseInBodyFrame() @ RigidTransform([0, 0, held_chip_offset(chip_thickness)])
    return [plant.AddWeldConstraint(tip.body(), X_CupChip, body, RigidTransform()) for body in bodies]


class Hand:
    """Grasp and release chips by suction; `welds[i]` holds chip i (none without a robot)."""

    def __init__(self, plant: MultibodyPlant, chips: Chips, welds: list[Any]) -> None:
        self.plant = plant
        self.chips = chips
        self.welds = welds

    def switch_off(self, root_context: Context) -> None:
        """Every weld off in this context (the plant builds them on)."""
        pc = self.plant.GetMyMutableContextFromRoot(root_context)
        for weld in self.welds:
            self.plant.SetConstraintActiveStatus(pc, weld, False)

    def grasp(self, root_context: Context, chip_index: int) -> None:
        """Switch on the suction weld for this chip (the cup must be at it) and free its joint."""
        if not self.welds:
            raise StationError("this station has no robot, so nothing can grasp a chip")
        self.release(root_context)
        self.chips.take(root_context, chip_index)
        self.plant.SetConstraintActiveStatus(self.plant.GetMyMutableContextFromRoot(root_context),
                                             self.welds[chip_index], True)

    def release(self, root_context: Context) -> int | None:
        """Switch off suction; returns the chip that was held, if any."""
        held = self.chips.held
        if held is not None:
            self.plant.SetConstraintActiveStatus(self.plant.GetMyMutableContextFromRoot(root_context),
                                                 self.welds[held], False)
            self.chips.held = None
        return held

    def held_chip(self) -> int | None:
        return self.chips.held
