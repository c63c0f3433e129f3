"""Writes models/baxter/baxter.urdf and models/baxter/meshes/ from the robot
description Rethink Robotics published for Baxter (baxter_description 1.2.0,
BSD licence, ``LICENSE`` here), so that Drake loads a light, ready model and
nothing is fetched or converted at run time.

From the description: every visual mesh with its colours and its place on the
link, every inertia, and the torso and pedestal collision meshes. The visual
meshes are the DAE files (their own materials: Baxter's red and near-black),
decimated to OBJ + MTL; the torso and pedestal come from their STL twins (same
geometry; the copy we converted from lacked those two, largest, DAE files) in
the description's dark grey. The screen, its display and the sonar ring are
folded into the links they are fixed to (head, torso), masses included, so the
model keeps its own link set; the sensor markers and MoveIt's helper links are
left out.

Ours: link and joint names, damping and PD gains (what the station runs with),
the suction cup, and the collision shapes. Distance queries (IK, the trajectory
check) and contact must stay cheap, so each arm link and each head mesh gets
one convex polytope around it (at most 92 vertices), and the published torso
and pedestal collision meshes are cut into horizontal slabs with one each
(Drake would take a whole OBJ collision mesh as one hull). The hand, which
the description gives no visual, lies inside the wrist's polytope. The kinematics are the published ones; before
writing anything the script checks our joint table against the description
(the constants below say where our limits and efforts differ from it).

Regenerate (needs the description's files, e.g. a clone of the public GitHub
repository RethinkRobotics/baxter_common, and ``pip install trimesh
fast-simplification pycollada scipy networkx``)::

    python models/baxter/make_urdf.py path/to/baxter_common/baxter_description
"""
from __future__ import annotations

import math
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import fast_simplification
import numpy as np
import trimesh
from scipy.spatial import HalfspaceIntersection

PI = math.pi
HERE = Path(__file__).resolve().parent
MESH_DIR = HERE / "meshes"
PACKAGE_URL = "package://c4drake/baxter/meshes"

# joint, parent suffix, child suffix, xyz, rpy, lower, upper, velocity, effort, kp, kd.
# Origins, limits and velocities are the description's; s1's effort is that of its
# urdf/baxter.urdf (the xacro says 50).
ARM_JOINTS = [
    ("s0", "arm_mount", "upper_shoulder", (0.055695, 0, 0.011038), (0, 0, 0), -1.70168, 1.70168, 1.5, 50, 800, 60),
    ("s1", "upper_shoulder", "lower_shoulder", (0.069, 0, 0.27035), (-PI / 2, 0, 0), -2.147, 1.047, 1.5, 100, 800, 60),
    ("e0", "lower_shoulder", "upper_elbow", (0.102, 0, 0), (PI / 2, 0, PI / 2), -3.05418, 3.05418, 1.5, 50, 500, 30),
    ("e1", "upper_elbow", "lower_elbow", (0.069, 0, 0.26242), (-PI / 2, -PI / 2, 0), -0.05, 2.618, 1.5, 50, 500, 30),
    ("w0", "lower_elbow", "upper_forearm", (0.10359, 0, 0), (PI / 2, 0, PI / 2), -3.059, 3.059, 4.0, 15, 200, 8),
    ("w1", "upper_forearm", "lower_forearm", (0.01, 0, 0.2707), (-PI / 2, -PI / 2, 0), -1.5708, 2.094, 4.0, 15, 200, 8),
    ("w2", "lower_forearm", "wrist", (0.115975, 0, 0), (PI / 2, 0, PI / 2), -3.059, 3.059, 4.0, 15, 100, 4),
]
ARM_MOUNT_XYZ, ARM_MOUNT_YAW = (0.024645, 0.219645, 0.118588), 0.7854   # left arm; the right mirrors it
HAND_XYZ = (0, 0, 0.11355)
HAND_CAMERA = ((0.03825, 0.012, 0.015355), (0, 0, -PI / 2))
# xyz, lower, upper, velocity, effort, kp, kd: limits of urdf/baxter.urdf (the xacro has
# +-1.3963); velocity and effort ours (the description's 10000 and 50000 are placeholders).
HEAD_PAN = ((0.06, 0, 0.686), -PI / 2, PI / 2, 1.0, 8, 50, 5)
HEAD_CAMERA = ((0.12839, 0, 0.06368), (1.75057, 0, PI / 2))
DAMPING = 0.1   # ours; the description has 0.7

# Description links folded into the link they are fixed to (visuals and mass).
FOLDED = {"display": "screen", "screen": "head", "sonar_ring": "torso"}
PLACEHOLDER_MASS = 1e-4   # kg, what the description gives its massless links; not folded
# Faces each visual mesh aims at (the originals have 3.5k-75k): about 4 MB of OBJ in all.
VISUAL_FACES = {"S0": 4000, "S1": 2500, "E0": 3000, "E1": 2500, "W0": 3500, "W1": 2500, "W2": 2000,
                "H0": 2000, "H1": 1500, "base_link": 7000, "PEDESTAL": 3000}
SMALL_PIECE_FACES = 120
# Heights (link z, m) where the torso and pedestal collision meshes are cut into slabs:
# the torso's base ring, shoulder mounts, chest and neck; the pedestal's feet and post.
SLAB_CUTS = {"torso": (0.025, 0.26, 0.62), "pedestal": (-0.64,)}
# Axes and an icosphere's vertices: a polytope of at most 92 vertices, at most a few cm
# beyond the exact hull at its corners.
HULL_DIRECTIONS = np.vstack([np.eye(3), -np.eye(3), trimesh.creation.icosphere(subdivisions=1).vertices])
CONVEX_LINKS = ("upper_shoulder", "lower_shoulder", "upper_elbow", "lower_elbow", "upper_forearm",
                "lower_forearm", "wrist")

SUCTION_LENGTH = 0.08
SUCTION_RADIUS = 0.02
SUCTION_MASS = 0.3
SUCTION_RGBA = (0.6, 0.6, 0.62, 1)


def fmt(v, digits: int = 6) -> str:
    return " ".join(f"{x + 0.0:.{digits}g}" for x in v)


# -- frames ----------------------------------------------------------------------------------
def rpy_matrix(rpy) -> np.ndarray:
    """URDF rpy: roll about x, then pitch about y, then yaw about z, all fixed axes."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def matrix_rpy(R: np.ndarray) -> tuple[float, float, float]:
    return (math.atan2(R[2, 1], R[2, 2]), math.atan2(-R[2, 0], math.hypot(R[2, 1], R[2, 2])),
            math.atan2(R[1, 0], R[0, 0]))


def pose(xyz, rpy) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = rpy_matrix(rpy), xyz
    return T


def origin_of(element: ET.Element | None) -> np.ndarray:
    o = element.find("origin") if element is not None else None
    if o is None:
        return np.eye(4)
    return pose([float(x) for x in o.get("xyz", "0 0 0").split()], [float(x) for x in o.get("rpy", "0 0 0").split()])


def origin_xml(T: np.ndarray) -> str:
    return f'<origin xyz="{fmt(np.round(T[:3, 3], 9), 9)}" rpy="{fmt(np.round(matrix_rpy(T[:3, :3]), 9), 9)}"/>'


# -- the description ---------------------------------------------------------------------------
@dataclass
class Inertial:
    mass: float
    com: np.ndarray          # in the link frame
    inertia: np.ndarray      # 3x3 about the com, link-frame axes


@dataclass
class Visual:
    T: np.ndarray            # in the link frame
    mesh: str | None         # description path below meshes/, or None for a primitive
    primitive: str = ""      # URDF geometry element for a primitive
    rgba: tuple = (0.2, 0.2, 0.2, 1)


@dataclass
class Link:
    inertials: list[Inertial] = field(default_factory=list)
    visuals: list[Visual] = field(default_factory=list)
    collision_mesh: str | None = None


def read_description(root: Path) -> tuple[dict[str, Link], dict[str, ET.Element]]:
    """Links (folded) and joints of baxter_base.urdf.xacro + pedestal.xacro."""
    elements = []
    for name in ("baxter_base/baxter_base.urdf.xacro", "pedestal/pedestal.xacro"):
        elements += list(ET.parse(root / "urdf" / name).getroot())
    joints = {e.get("name"): e for e in elements if e.tag == "joint"}
    parent_of = {j.find("child").get("link"): j for j in joints.values()}
    links: dict[str, Link] = {}
    for e in elements:
        if e.tag != "link":
            continue
        link = Link()
        i = e.find("inertial")
        if i is not None:
            t = i.find("inertia")
            I = np.array([[float(t.get("i" + a + b) or t.get("i" + b + a)) for b in "xyz"] for a in "xyz"])
            T = origin_of(i)
            R = T[:3, :3]
            link.inertials.append(Inertial(float(i.find("mass").get("value")), T[:3, 3], R @ I @ R.T))
        for v in e.findall("visual"):
            g = v.find("geometry")[0]
            colour = v.find("material/color")
            rgba = tuple(float(x) for x in colour.get("rgba").split()) if colour is not None else (0.2, 0.2, 0.2, 1)
            if g.tag == "mesh":
                link.visuals.append(Visual(origin_of(v), g.get("filename").split("meshes/")[1], rgba=rgba))
            else:
                link.visuals.append(Visual(origin_of(v), None, ET.tostring(g, encoding="unicode").strip(), rgba))
        c = e.find("collision/geometry/mesh")
        link.collision_mesh = c.get("filename").split("meshes/")[1] if c is not None else None
        links[e.get("name")] = link
    for child in FOLDED:     # in order: a folded link's own children are folded first
        T = origin_of(parent_of[child])
        folded, target = links.pop(child), links[FOLDED[child]]
        target.visuals += [Visual(T @ v.T, v.mesh, v.primitive, v.rgba) for v in folded.visuals]
        target.inertials += [Inertial(i.mass, T[:3, :3] @ i.com + T[:3, 3], T[:3, :3] @ i.inertia @ T[:3, :3].T)
                             for i in folded.inertials if i.mass > PLACEHOLDER_MASS]
    return links, joints


def combined(inertials: list[Inertial]) -> Inertial:
    """One rigid body's inertia from its parts (parallel-axis theorem)."""
    mass = sum(i.mass for i in inertials)
    com = sum(i.mass * i.com for i in inertials) / mass
    inertia = sum(i.inertia + i.mass * (np.dot(i.com - com, i.com - com) * np.eye(3)
                                        - np.outer(i.com - com, i.com - com)) for i in inertials)
    return Inertial(mass, com, inertia)


def check_joint_table(joints: dict[str, ET.Element]) -> None:
    """Our arm, mount, hand, head and camera origins must be the published ones."""
    ours = {f"right_{j}": (xyz, rpy) for j, _, _, xyz, rpy, *_ in ARM_JOINTS}
    x, y, z = ARM_MOUNT_XYZ
    ours["right_torso_arm_mount"] = ((x, -y, z), (0, 0, -ARM_MOUNT_YAW))
    ours["left_torso_arm_mount"] = (ARM_MOUNT_XYZ, (0, 0, ARM_MOUNT_YAW))
    ours["right_hand"] = (HAND_XYZ, (0, 0, 0))
    ours["right_hand_camera"] = HAND_CAMERA
    ours["head_pan"] = (HEAD_PAN[0], (0, 0, 0))
    ours["head_camera"] = HEAD_CAMERA
    for name, (xyz, rpy) in ours.items():
        theirs = origin_of(joints[name])
        if not np.allclose(theirs, pose(xyz, rpy), atol=5e-5):
            raise SystemExit(f"joint {name}: ours {xyz} {rpy} differs from the description")
        axis = joints[name].find("axis")
        if axis is not None and joints[name].get("type") == "revolute" and axis.get("xyz").split() != ["0", "0", "1"]:
            raise SystemExit(f"joint {name}: the description turns about {axis.get('xyz')}")


# -- meshes -----------------------------------------------------------------------------------
def load_parts(root: Path, mesh: str, rgba) -> list[tuple[trimesh.Trimesh, tuple]]:
    """(mesh, rgba) per material of a description mesh, in its own frame. A missing DAE is read
    from its STL twin, in the visual's colour."""
    path = root / "meshes" / mesh
    if not path.exists():
        path = path.with_suffix(".STL")
        return [(trimesh.load(path, force="mesh"), rgba)]
    scene = trimesh.load(path, force="scene")
    parts = []
    for node in scene.graph.nodes_geometry:
        T, name = scene.graph[node]
        part = scene.geometry[name].copy()
        part.apply_transform(T)
        colour = tuple(round(c / 255, 3) for c in part.visual.material.main_color[:3]) + (1,)
        parts.append((part, colour))
    return parts


def decimated(part: trimesh.Trimesh, faces: int) -> trimesh.Trimesh:
    """`part` with about `faces` faces, its vertices split where faces meet at a crease.

    The meshes are assemblies of open shells, and a decimation collapses a small
    shell's border (the pedestal's post is two shells of 80-odd faces each), so
    pieces of up to SMALL_PIECE_FACES faces stay whole and the others share the rest."""
    part = trimesh.Trimesh(part.vertices, part.faces)       # merges the DAE's per-face vertices
    if len(part.faces) > faces:
        pieces = part.split(only_watertight=False)
        small = sum(len(p.faces) for p in pieces if len(p.faces) <= SMALL_PIECE_FACES)
        ratio = max(faces - small, faces / 4) / (len(part.faces) - small)
        for k, piece in enumerate(pieces):
            if len(piece.faces) > SMALL_PIECE_FACES:
                keep = max(SMALL_PIECE_FACES, round(ratio * len(piece.faces)))
                v, f = fast_simplification.simplify(piece.vertices, piece.faces, target_count=keep)
                pieces[k] = trimesh.Trimesh(v, f)
        part = trimesh.util.concatenate(pieces)
    return trimesh.graph.smooth_shade(part, angle=math.radians(35))


def write_visual_obj(stem: str, parts: list[tuple[trimesh.Trimesh, tuple]]) -> None:
    """One OBJ with a material per part (normals kept, 0.1 mm precision) and its MTL."""
    total = sum(len(p.faces) for p, _ in parts)
    obj, mtl, offset = [f"# Converted from Rethink Robotics' baxter_description (BSD)\nmtllib {stem}.mtl"], [], 1
    for k, (part, rgba) in enumerate(parts):
        part = decimated(part, max(100, round(VISUAL_FACES[stem] * len(part.faces) / total)))
        mtl.append(f"newmtl m{k}\nKd {fmt(rgba[:3], 4)}\nKa 0 0 0\nKs 0.1 0.1 0.1\nNs 20\nd 1\n")
        obj += [f"v {x:.4f} {y:.4f} {z:.4f}" for x, y, z in part.vertices]
        obj += [f"vn {x:.3f} {y:.3f} {z:.3f}" for x, y, z in part.vertex_normals]
        obj.append(f"usemtl m{k}")
        obj += ["f " + " ".join(f"{i}//{i}" for i in face + offset) for face in part.faces]
        offset += len(part.vertices)
    (MESH_DIR / f"{stem}.obj").write_text("\n".join(obj) + "\n")
    (MESH_DIR / f"{stem}.mtl").write_text("\n".join(mtl))


def write_hull_obj(name: str, points: np.ndarray) -> str:
    """A convex polytope around `points`: the intersection of their support half-spaces
    in HULL_DIRECTIONS (few vertices, as the support searches of distance queries
    scan them; never inside the points' hull)."""
    hull = trimesh.convex.convex_hull(points)
    if len(hull.vertices) > 2 * len(HULL_DIRECTIONS):
        d = HULL_DIRECTIONS
        h = (hull.vertices @ d.T).max(axis=0)
        polytope = HalfspaceIntersection(np.hstack([d, -h[:, None]]), hull.vertices.mean(axis=0))
        hull = trimesh.convex.convex_hull(polytope.intersections)
    lines = [f"v {x:.5f} {y:.5f} {z:.5f}" for x, y, z in hull.vertices]
    lines += ["f " + " ".join(str(i + 1) for i in face) for face in hull.faces]
    (MESH_DIR / "collision" / f"{name}.obj").write_text("\n".join(lines) + "\n")
    return f"{PACKAGE_URL}/collision/{name}.obj"


def slab_points(mesh: trimesh.Trimesh, cuts) -> list[np.ndarray]:
    """The mesh cut at heights `cuts`: each slab's vertices plus where its edges cross the cuts."""
    v = mesh.vertices
    a, b = v[mesh.edges_unique[:, 0]], v[mesh.edges_unique[:, 1]]
    crossings = []
    for z in cuts:
        crossing = (a[:, 2] - z) * (b[:, 2] - z) < 0
        t = (z - a[crossing, 2]) / (b[crossing, 2] - a[crossing, 2])
        crossings.append(a[crossing] + t[:, None] * (b[crossing] - a[crossing]))
    bounds = [-np.inf, *cuts, np.inf]
    return [np.vstack([v[(v[:, 2] >= bounds[k]) & (v[:, 2] <= bounds[k + 1])],
                       *(crossings[k - 1:k] if k > 0 else []), *crossings[k:k + 1]])
            for k in range(len(bounds) - 1)]


def mesh_stem(mesh: str) -> str:
    return Path(mesh).stem


class MeshWriter:
    """Converts each description mesh once (both arms share theirs) and writes the hulls."""

    def __init__(self, root: Path):
        self.root = root
        self._parts: dict[str, list] = {}

    def parts(self, visual: Visual) -> list[tuple[trimesh.Trimesh, tuple]]:
        if visual.mesh not in self._parts:
            self._parts[visual.mesh] = load_parts(self.root, visual.mesh, visual.rgba)
            write_visual_obj(mesh_stem(visual.mesh), self._parts[visual.mesh])
        return self._parts[visual.mesh]

    def visual_url(self, visual: Visual) -> str:
        self.parts(visual)
        return f"{PACKAGE_URL}/{mesh_stem(visual.mesh)}.obj"

    def points(self, visual: Visual) -> np.ndarray:
        """The visual mesh's vertices in its link's frame."""
        v = np.vstack([p.vertices for p, _ in self.parts(visual)])
        return v @ visual.T[:3, :3].T + visual.T[:3, 3]

    def collision_urls(self, name: str, link: Link) -> list[str]:
        """Convex hulls for one link of ours (`name` without its side)."""
        meshes = [v for v in link.visuals if v.mesh]
        if name in CONVEX_LINKS:
            return [write_hull_obj(name, np.vstack([self.points(v) for v in meshes]))]
        if name == "head":
            return [write_hull_obj(f"head_{k}", self.points(v)) for k, v in enumerate(meshes)]
        if name in SLAB_CUTS:
            mesh = trimesh.load(self.root / "meshes" / Path(link.collision_mesh).with_suffix(".STL"), force="mesh")
            return [write_hull_obj(f"{name}_{k}", p) for k, p in enumerate(slab_points(mesh, SLAB_CUTS[name]))]
        return []


# -- the URDF ---------------------------------------------------------------------------------
def inertial_xml(i: Inertial) -> str:
    I = np.round(i.inertia, 12) + 0.0
    return (f'    <inertial><origin xyz="{fmt(np.round(i.com, 9), 10)}" rpy="0 0 0"/><mass value="{i.mass:.10g}"/>'
            f'<inertia ixx="{I[0, 0]:.10g}" ixy="{I[0, 1]:.10g}" ixz="{I[0, 2]:.10g}" iyy="{I[1, 1]:.10g}" '
            f'iyz="{I[1, 2]:.10g}" izz="{I[2, 2]:.10g}"/></inertial>')


def link_xml(name: str, link: Link | None, meshes: MeshWriter, ours: str | None = None) -> str:
    """Our link `name` from the description's `link` (None: a frame without mass or geometry);
    `ours` is its name without the side, where that differs."""
    out = [f'  <link name="{name}">']
    if link is not None:
        if link.inertials:
            out.append(inertial_xml(combined(link.inertials)))
        for k, v in enumerate(link.visuals):
            if v.mesh:
                geometry, material = f'<mesh filename="{meshes.visual_url(v)}"/>', ""
            else:
                geometry = v.primitive
                material = f'<material name="{name}_{k}"><color rgba="{fmt(v.rgba)}"/></material>'
            out.append(f'    <visual name="{name}_visual_{k}">{origin_xml(v.T)}<geometry>{geometry}</geometry>'
                       f'{material}</visual>')
        for k, url in enumerate(meshes.collision_urls(ours or name, link)):
            out.append(f'    <collision name="{name}_collision_{k}"><origin xyz="0 0 0" rpy="0 0 0"/><geometry>'
                       f'<mesh filename="{url}"><drake:declare_convex/></mesh></geometry></collision>')
    out.append("  </link>")
    return "\n".join(out)


def suction_cup_xml() -> str:
    """Our vacuum cup: a plain cylinder along the hand's z, its tip frame at the end."""
    m, r, h = SUCTION_MASS, SUCTION_RADIUS, SUCTION_LENGTH
    ixx = m * (3 * r * r + h * h) / 12
    o = f'<origin xyz="0 0 {h / 2:.6g}" rpy="0 0 0"/>'
    g = f'<cylinder radius="{r:.6g}" length="{h:.6g}"/>'
    return "\n".join([
        '  <link name="right_suction_cup">',
        (f'    <inertial>{o}<mass value="{m:.6g}"/><inertia ixx="{ixx:.6g}" ixy="0" ixz="0" iyy="{ixx:.6g}" iyz="0" '
         f'izz="{m * r * r / 2:.6g}"/></inertial>'),
        (f'    <visual name="right_suction_cup_visual_0">{o}<geometry>{g}</geometry>'
         f'<material name="grey"><color rgba="{fmt(SUCTION_RGBA)}"/></material></visual>'),
        f'    <collision name="right_suction_cup_collision_0">{o}<geometry>{g}</geometry></collision>',
        "  </link>",
        fixed("right_suction_cup_joint", "right_hand", "right_suction_cup", (0, 0, 0), (0, 0, 0)),
        f'  <frame name="right_suction_tip" link="right_suction_cup" xyz="0 0 {h:.6g}" rpy="0 0 0"/>',
    ])


def fixed(name: str, parent: str, child: str, xyz, rpy) -> str:
    return (f'  <joint name="{name}" type="fixed"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{fmt(xyz)}" rpy="{fmt(rpy)}"/></joint>')


def revolute(name: str, parent: str, child: str, xyz, rpy, lower, upper, vel, effort, kp, kd) -> str:
    return "\n".join([
        (f'  <joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
         f'<origin xyz="{fmt(xyz)}" rpy="{fmt(rpy)}"/><axis xyz="0 0 1"/>'
         f'<limit lower="{lower}" upper="{upper}" velocity="{vel}" effort="{effort}"/>'
         f'<dynamics damping="{DAMPING}"/></joint>'),
        (f'  <transmission name="{name}_transmission"><type>transmission_interface/SimpleTransmission</type>'
         f'<joint name="{name}"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>'
         f'<actuator name="{name}_motor"><mechanicalReduction>1</mechanicalReduction>'
         f'<drake:controller_gains p="{kp}" d="{kd}"/></actuator></transmission>'),
    ])


def arm(side: str, links: dict[str, Link], meshes: MeshWriter) -> list[str]:
    sign = -1 if side == "right" else 1
    x, y, z = ARM_MOUNT_XYZ
    parts = [link_xml(f"{side}_arm_mount", None, meshes),
             fixed(f"{side}_torso_arm_mount", "torso", f"{side}_arm_mount", (x, sign * y, z),
                   (0, 0, sign * ARM_MOUNT_YAW))]
    for joint, parent, child, xyz, rpy, lo, hi, vel, eff, kp, kd in ARM_JOINTS:
        parts.append(link_xml(f"{side}_{child}", links[f"{side}_{child}"], meshes, child))
        parts.append(revolute(f"{side}_{joint}", f"{side}_{parent}", f"{side}_{child}", xyz, rpy,
                              lo, hi, vel, eff, kp, kd))
    hand = links[f"{side}_hand"]
    parts.append(link_xml(f"{side}_hand", Link(inertials=hand.inertials), meshes))
    parts.append(fixed(f"{side}_hand_joint", f"{side}_wrist", f"{side}_hand", HAND_XYZ, (0, 0, 0)))
    parts.append(link_xml(f"{side}_hand_camera", None, meshes))
    parts.append(fixed(f"{side}_hand_camera_joint", f"{side}_hand", f"{side}_hand_camera", *HAND_CAMERA))
    return parts


def collision_filters() -> str:
    """Each arm's links ignore one another (their hulls overlap at every joint by
    design of the housings); the shoulders also ignore the torso they are bolted
    to. Arm vs torso/head/other arm/pedestal and everything vs the world stay on."""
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


def urdf(links: dict[str, Link], meshes: MeshWriter) -> str:
    xyz, lo, hi, vel, eff, kp, kd = HEAD_PAN
    parts = ['<?xml version="1.0"?>',
             ("<!-- Generated by models/baxter/make_urdf.py from Rethink Robotics' baxter_description"
              " (BSD, see LICENSE); edit that file, not this one. -->"),
             '<robot name="baxter" xmlns:drake="http://drake.mit.edu">',
             link_xml("base", None, meshes),
             link_xml("pedestal", links["pedestal"], meshes),
             fixed("pedestal_fixed", "base", "pedestal", (0, 0, 0), (0, 0, 0)),
             link_xml("torso", links["torso"], meshes),
             fixed("torso_t0", "base", "torso", (0, 0, 0), (0, 0, 0)),
             link_xml("head", links["head"], meshes),
             revolute("head_pan", "torso", "head", xyz, (0, 0, 0), lo, hi, vel, eff, kp, kd),
             link_xml("head_camera", None, meshes),
             fixed("head_camera_joint", "head", "head_camera", *HEAD_CAMERA)]
    parts += arm("right", links, meshes)
    parts += arm("left", links, meshes)
    parts += [suction_cup_xml(), collision_filters(), "</robot>"]
    return "\n".join(parts) + "\n"


def main(description: Path) -> None:
    links, joints = read_description(description)
    check_joint_table(joints)
    (MESH_DIR / "collision").mkdir(parents=True, exist_ok=True)
    for old in [*MESH_DIR.glob("*.obj"), *MESH_DIR.glob("*.mtl"), *MESH_DIR.glob("collision/*.obj")]:
        old.unlink()
    out = HERE / "baxter.urdf"
    out.write_text(urdf(links, MeshWriter(description)))
    size = sum(f.stat().st_size for f in MESH_DIR.rglob("*") if f.is_file())
    print(f"wrote {out} and {MESH_DIR} ({size / 1e6:.2f} MB)")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(Path(sys.argv[1]))
