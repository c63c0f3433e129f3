"""The suction cup on Baxter's right hand: a weld per chip, switched on to grasp.

A discrete plant's weld constraints are fixed when the plant is built and switched
on and off per context (``docs/drake.md``), so every chip gets its own weld at the
held-chip pose: its face against the cup tip, its centre `held_chip_offset` beyond it
along the tip's z axis (``docs/scene.md``).

The weld only takes hold where a real cup would seal: the cup's centre within
`GRASP_REACH` of the centre of the chip face it presses on (sideways and in depth)
and its axis within `GRASP_TILT` of that face's normal. Anywhere else the grasp
fails and the chip stays where it is, so a pick plan that misses shows.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import ModelInstanceIndex
from pydrake.systems.framework import Context

from c4drake.sim.chips import Chips
from c4drake.sim.errors import StationError

TIP_FRAME = "right_suction_tip"   # the robot's tool frame; the cup's axis is its z
SUCTION_CLEARANCE = 0.0005        # m between the cup tip and a held chip's face
GRASP_REACH = 0.003               # m, cup centre to the face's centre, sideways and in depth
GRASP_TILT = math.radians(5.0)    # cup axis to the face's normal


def held_chip_offset(chip_thickness: float) -> float:
    """Distance from the cup tip to a held chip's centre along the tip's z axis."""
    return chip_thickness / 2 + SUCTION_CLEARANCE


def add_suction_welds(plant: MultibodyPlant, robot: ModelInstanceIndex, bodies: list[Any],
                      chip_thickness: float) -> list[Any]:
    """One weld constraint from the cup to each chip body, at the held-chip pose (before Finalize)."""
    tip = plant.GetFrameByName(TIP_FRAME, robot)
    X_CupChip = tip.GetFixedPoseInBodyFrame() @ RigidTransform([0, 0, held_chip_offset(chip_thickness)])
    return [plant.AddWeldConstraint(tip.body(), X_CupChip, body, RigidTransform()) for body in bodies]


@dataclass(frozen=True)
class Grasp:
    """Where the cup was on a chip when the suction came on, measured in the plant.

    sideways_m / depth_m: the cup centre's offset from the centre of the face it
    presses on, across the face and along its normal (negative: short of the face);
    tilt_rad: the cup axis to the face's normal."""

    chip: int
    sideways_m: float
    depth_m: float
    tilt_rad: float

    @property
    def held(self) -> bool:
        return abs(self.sideways_m) <= GRASP_REACH and abs(self.depth_m) <= GRASP_REACH and self.tilt_rad <= GRASP_TILT

    def __str__(self) -> str:
        return (f"the cup was {1000 * self.sideways_m:.1f} mm sideways and {1000 * abs(self.depth_m):.1f} mm "
                f"{'short of' if self.depth_m < 0 else 'into'} the chip face's centre, "
                f"{math.degrees(self.tilt_rad):.1f} degrees off its axis")


class Hand:
    """Grasp and release chips by suction; `welds[i]` holds chip i (none without a robot).

    `last_grasp` is what the cup's vacuum sensor told at the last grasp: where the cup
    was on the chip, and so whether it holds it."""

    def __init__(self, plant: MultibodyPlant, chips: Chips, welds: list[Any]) -> None:
        self.plant = plant
        self.chips = chips
        self.welds = welds
        self.tip = plant.GetFrameByName(TIP_FRAME) if welds else None
        self.last_grasp: Grasp | None = None

    def switch_off(self, root_context: Context) -> None:
        """Every weld off in this context (the plant builds them on)."""
        pc = self.plant.GetMyMutableContextFromRoot(root_context)
        for weld in self.welds:
            self.plant.SetConstraintActiveStatus(pc, weld, False)

    def measure(self, root_context: Context, chip_index: int) -> Grasp:
        """Where the cup is on this chip's nearer face (see `Grasp`)."""
        if self.tip is None:
            raise StationError("this station has no robot, so nothing can grasp a chip")
        pc = self.plant.GetMyMutableContextFromRoot(root_context)
        X_WTip = self.tip.CalcPoseInWorld(pc)
        X_WChip = self.chips.pose(root_context, chip_index)
        axis = X_WChip.rotation().col(2)
        to_centre = X_WChip.translation() - X_WTip.translation()
        normal = axis if to_centre @ axis > 0 else -axis   # into the chip, through the face the cup is at
        face = X_WChip.translation() - self.chips.geometry.chip_thickness / 2 * normal
        offset = X_WTip.translation() - face
        depth = float(offset @ normal)
        tilt = math.acos(float(np.clip(X_WTip.rotation().col(2) @ normal, -1.0, 1.0)))
        return Grasp(chip_index, float(np.linalg.norm(offset - depth * normal)), depth, tilt)

    def grasp(self, root_context: Context, chip_index: int) -> Grasp:
        """Switch on the suction: the weld for this chip takes hold (and frees its joint) only
        where the cup seals on it (`Grasp.held`); otherwise the chip stays as it was."""
        grasp = self.measure(root_context, chip_index)
        self.release(root_context)
        self.last_grasp = grasp
        if grasp.held:
            self.chips.take(root_context, chip_index)
            self.plant.SetConstraintActiveStatus(self.plant.GetMyMutableContextFromRoot(root_context),
                                                 self.welds[chip_index], True)
        return grasp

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
