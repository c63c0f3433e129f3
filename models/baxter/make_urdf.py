"""Writes models/baxter/baxter.urdf: our own primitive-geometry Baxter.

Kinematics, limits, velocities, efforts and masses are the published ones
(docs/baxter.md); geometry is cylinders (radius 0.06 for the arm) and
boxes so that distance queries stay cheap. Kept as a generator because the two
arms mirror each other and hand-editing 2 x 7 joints invites slips.
Regenerate with ``python models/baxter/make_urdf.py``.
"""
from __future__ import annotations

import math
from pathlib import Path

PI = math.pi
ARM_RADIUS = 0.06

# joint, parent suffix, child suffix, xyz, rpy, lower, upper, velocity, effort, kp, kd
ARM_JOINTS = [
    ("s0", "arm_mount", "upper_shoulder", (0.055695, 0, 0.011038), (0, 0, 0), -1.70168, 1.70168, 1.5, 50, 800, 60),
    ("s1", "upper_shoulder", "lower_shoulder", (0.069, 0, 0.27035), (-PI / 2, 0, 0), -2.147, 1.047, 1.5, 100, 800, 60),
    ("e0", "lower_shoulder", "upper_elbow", (0.102, 0, 0), (PI / 2, 0, PI / 2), -3.05418, 3.05418, 1.5, 50, 500, 30),
    ("e1", "upper_elbow", "lower_elbow", (0.069, 0, 0.26242), (-PI / 2, -PI / 2, 0), -0.05, 2.618, 1.5, 50, 500, 30),
    ("w0", "lower_elbow", "upper_forearm", (0.10359, 0, 0), (PI / 2, 0, PI / 2), -3.059, 3.059, 4.0, 15, 200, 8),
    ("w1", "upper_forearm", "lower_forearm", (0.01, 0, 0.2707), (-PI / 2, -PI / 2, 0), -1.5708, 2.094, 4.0, 15, 200, 8),
    ("w2", "lower_forearm", "wrist", (0.115975, 0, 0), (PI / 2, 0, PI / 2), -3.059, 3.059, 4.0, 15, 100, 4),
]

MASS = {
    "upper_shoulder": 5.70044, "lower_shoulder": 3.22698, "upper_elbow": 4.31272,
    "lower_elbow": 2.07206, "upper_forearm": 2.24665, "lower_forearm": 1.60979,
    "wrist": 0.35093, "hand": 0.19125,
}

# Per link: (shape, size, xyz, rpy). Twist links (s0, e0, w0, w2) are long
# cylinders along their own z; bend links (s1, e1, w1) are a joint housing about
# z plus a short stub along x toward the next twist joint.
ARM_GEOMETRY = {
    "upper_shoulder": [("cylinder", (ARM_RADIUS, 0.2722), (0, 0, 0.1361), (0, 0, 0))],
    "lower_shoulder": [("cylinder", (ARM_RADIUS, 0.12), (0, 0, 0), (0, 0, 0))],
    "upper_elbow": [("cylinder", (ARM_RADIUS, 0.20), (0, 0, 0.10), (0, 0, 0))],
    "lower_elbow": [("cylinder", (ARM_RADIUS, 0.11), (0, 0, 0), (0, 0, 0))],
    "upper_forearm": [("cylinder", (ARM_RADIUS, 0.20), (0, 0, 0.10), (0, 0, 0))],
    "lower_forearm": [("cylinder", (ARM_RADIUS, 0.10), (0, 0, 0), (0, 0, 0))],
    "wrist": [("cylinder", (0.045, 0.07), (0, 0, 0.035), (0, 0, 0))],
    "hand": [("cylinder", (0.04, 0.03), (0, 0, -0.015), (0, 0, 0))],
}

SUCTION_LENGTH = 0.08
SUCTION_RADIUS = 0.02
SUCTION_MASS = 0.3

COLOURS = {"dark": "0.15 0.15 0.15 1", "red": "0.62 0.05 0.05 1", "grey": "0.6 0.6 0.62 1"}


def fmt(v) -> str:
    return " ".join(f"{x:.6g}" for x in v)


def inertia(shape: str, size, mass: float) -> tuple[float, float, float]:
    """Principal moments of a solid cylinder (about its own axes) or box."""
    if shape == "cylinder":
        r, h = size
        ixx = mass * (3 * r * r + h * h) / 12
        return ixx, ixx, mass * r * r / 2
    x, y, z = size
    return mass * (y * y + z * z) / 12, mass * (x * x + z * z) / 12, mass * (x * x + y * y) / 12


def geometry_xml(shape: str, size) -> str:
    if shape == "cylinder":
        return f'<cylinder radius="{size[0]:.6g}" length="{size[1]:.6g}"/>'
    return f'<box size="{fmt(size)}"/>'


def link(name: str, mass: float, shapes, colour: str) -> str:
    """A link whose inertia is that of its first shape, scaled to the published mass."""
    out = [f'  <link name="{name}">']
    if mass > 0:
        shape, size, xyz, rpy = shapes[0]
        ixx, iyy, izz = inertia(shape, size, mass)
        out.append(f'    <inertial><origin xyz="{fmt(xyz)}" rpy="{fmt(rpy)}"/><mass value="{mass:.6g}"/>'
                   f'<inertia ixx="{ixx:.6g}" ixy="0" ixz="0" iyy="{iyy:.6g}" iyz="0" izz="{izz:.6g}"/></inertial>')
    for i, (shape, size, xyz, rpy) in enumerate(shapes):
        g = geometry_xml(shape, size)
        o = f'<origin xyz="{fmt(xyz)}" rpy="{fmt(rpy)}"/>'
        out.append(f'    <visual name="{name}_visual_{i}">{o}<geometry>{g}</geometry>'
                   f'<material name="{colour}"><color rgba="{COLOURS[colour]}"/></material></visual>')
        out.append(f'    <collision name="{name}_collision_{i}">{o}<geometry>{g}</geometry></collision>')
    out.append("  </link>")
    return "\n".join(out)


def fixed(name: str, parent: str, child: str, xyz, rpy) -> str:
    return (f'  <joint name="{name}" type="fixed"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{fmt(xyz)}" rpy="{fmt(rpy)}"/></joint>')


def revolute(name: str, parent: str, child: str, xyz, rpy, lower, upper, vel, effort, kp, kd) -> str:
    return "\n".join([
        f'  <joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{fmt(xyz)}" rpy="{fmt(rpy)}"/><axis xyz="0 0 1"/>'
        f'<limit lower="{lower}" upper="{upper}" velocity="{vel}" effort="{effort}"/>'
        f'<dynamics damping="0.1"/></joint>',
        f'  <transmission name="{name}_transmission"><type>transmission_interface/SimpleTransmission</type>'
        f'<joint name="{name}"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>'
        f'<actuator name="{name}_motor"><mechanicalReduction>1</mechanicalReduction>'
        f'<drake:controller_gains p="{kp}" d="{kd}"/></actuator></transmission>',
    ])


def arm(side: str) -> list[str]:
    sign = -1 if side == "right" else 1
    parts = [link(f"{side}_arm_mount", 0, [], "dark"),
             fixed(f"{side}_torso_arm_mount", "torso", f"{side}_arm_mount",
                   (0.024645, sign * 0.219645, 0.118588), (0, 0, sign * 0.7854))]
    for joint, parent, child, xyz, rpy, lo, hi, vel, eff, kp, kd in ARM_JOINTS:
        colour = "red" if child in ("upper_shoulder", "upper_elbow", "upper_forearm") else "dark"
        parts.append(link(f"{side}_{child}", MASS[child], ARM_GEOMETRY[child], colour))
        parts.append(revolute(f"{side}_{joint}", f"{side}_{parent}", f"{side}_{child}", xyz, rpy,
                              lo, hi, vel, eff, kp, kd))
    parts.append(link(f"{side}_hand", MASS["hand"], ARM_GEOMETRY["hand"], "dark"))
    parts.append(fixed(f"{side}_hand_joint", f"{side}_wrist", f"{side}_hand", (0, 0, 0.11355), (0, 0, 0)))
    parts.append(link(f"{side}_hand_camera", 0, [], "dark"))
    parts.append(fixed(f"{side}_hand_camera_joint", f"{side}_hand", f"{side}_hand_camera",
                       (0.03825, 0.012, 0.015355), (0, 0, -PI / 2)))
    return parts


def collision_filters() -> str:
    """Each arm's links ignore one another (their housings overlap at every joint by
    design of the primitive shapes); the shoulders also ignore the torso they are
    bolted to. Arm vs torso/head/other arm/pedestal and everything vs the world stay on."""
    out = []
    for side in ("right", "left"):
        members = [f"{side}_{c[2]}" for c in ARM_JOINTS] + [f"{side}_hand"]
        if side == "right":
            members.append("right_suction_cup")
        out.append(f'  <drake:collision_filter_group name="{side}_arm">'
                   + "".join(f'<drake:member link="{m}"/>' for m in members)
                   + f'<drake:ignored_collision_filter_group name="{side}_arm"/></drake:collision_filter_group>')
        out.append(f'  <drake:collision_filter_group name="{side}_shoulder_torso">'
                   f'<drake:member link="{side}_upper_shoulder"/><drake:member link="{side}_lower_shoulder"/>'
                   f'<drake:member link="torso"/>'
                   f'<drake:ignored_collision_filter_group name="{side}_shoulder_torso"/>'
                   f'</drake:collision_filter_group>')
    return "\n".join(out)


def urdf() -> str:
    parts = ['<?xml version="1.0"?>',
             "<!-- Generated by models/baxter/make_urdf.py; edit that file, not this one. -->",
             '<robot name="baxter" xmlns:drake="http://drake.mit.edu">']
    parts.append(link("base", 0, [], "dark"))
    parts.append(link("pedestal", 60.0, [("cylinder", (0.16, 0.83), (0, 0, -0.515), (0, 0, 0))], "dark"))
    parts.append(fixed("pedestal_fixed", "base", "pedestal", (0, 0, 0), (0, 0, 0)))
    parts.append(link("torso", 35.336, [("box", (0.26, 0.25, 0.62), (-0.06, 0, 0.31), (0, 0, 0))], "dark"))
    parts.append(fixed("torso_t0", "base", "torso", (0, 0, 0), (0, 0, 0)))
    parts.append(link("head", 0.5, [("box", (0.14, 0.24, 0.18), (0.02, 0, 0.05), (0, 0, 0))], "red"))
    parts.append(revolute("head_pan", "torso", "head", (0.06, 0, 0.686), (0, 0, 0),
                          -PI / 2, PI / 2, 1.0, 8, 50, 5))
    parts.append(link("head_camera", 0, [], "dark"))
    parts.append(fixed("head_camera_joint", "head", "head_camera", (0.12839, 0, 0.06368), (1.75057, 0, PI / 2)))
    parts += arm("right")
    parts += arm("left")
    parts.append(link("right_suction_cup", SUCTION_MASS,
                      [("cylinder", (SUCTION_RADIUS, SUCTION_LENGTH), (0, 0, SUCTION_LENGTH / 2), (0, 0, 0))],
                      "grey"))
    parts.append(fixed("right_suction_cup_joint", "right_hand", "right_suction_cup", (0, 0, 0), (0, 0, 0)))
    parts.append(f'  <frame name="right_suction_tip" link="right_suction_cup" xyz="0 0 {SUCTION_LENGTH}" rpy="0 0 0"/>')
    parts.append(collision_filters())
    parts.append("</robot>")
    return "\n".join(parts) + "\n"


if __name__ == "__main__":
    out = Path(__file__).with_name("baxter.urdf")
    out.write_text(urdf())
    print(f"wrote {out}")
