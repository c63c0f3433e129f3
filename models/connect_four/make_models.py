"""Generate the Connect Four SDF models (board, chips, table, feeder) from a few numbers.

The board is many boxes (walls, ribs, window frame, chamfers) and there are 42
chips: writing them by hand would duplicate numbers in hundreds of places, so
this script is the single source and the SDF files it writes are committed.
Everything else (station, vision, planning) reads sizes back from the models'
frames, never from here. Run: ``python models/connect_four/make_models.py``.
"""
from __future__ import annotations

import math
from pathlib import Path

HERE = Path(__file__).resolve().parent

# --- hardware numbers (metres, kg) ------------------------------------------
ROWS, COLUMNS = 6, 7
CHIP_RADIUS = 0.0165
CHIP_THICKNESS = 0.0065
CHIP_MASS = 0.005
CHIPS_PER_COLOUR = 21
SLOT_GAP = CHIP_THICKNESS + 0.004      # docs/drake.md: thickness + 4 mm lands every chip
WALL = 0.005                           # front/back wall thickness (x)
COLUMN_PITCH = 0.040
ROW_PITCH = 2 * CHIP_RADIUS            # chips stack rim on rim
RIB = 0.005                            # divider between columns (inner width 35 mm)
SHELF_Z = 0.030                        # top of the bottom shelf above the board base
RIM_MARGIN = 0.004                     # rim above a full column's top chip
WINDOW = 0.026                         # square window in each face, per cell
FACE_HALF_WIDTH = COLUMNS * COLUMN_PITCH / 2 + 0.015
FACE_BOTTOM = 0.008
FOOT_H = 0.006
CHAMFER_LEN, CHAMFER_T, CHAMFER_DEG = 0.014, 0.003, 40.0

# Contact: 5 g chips sink with the default penetration allowance (docs/drake.md).
CHIP_CONTACT = dict(stiffness=2.0e4, dissipation=1.0, mu_static=0.4, mu_dynamic=0.3)
BOARD_CONTACT = dict(stiffness=2.0e4, dissipation=1.0, mu_static=0.4, mu_dynamic=0.3)

BLUE = (0.06, 0.22, 0.78, 1.0)         # the face vision segments; nothing else is this blue
GREY = (0.22, 0.22, 0.25, 1.0)
YELLOW = (0.98, 0.82, 0.05, 1.0)
RED = (0.85, 0.06, 0.06, 1.0)
TABLE = (0.62, 0.62, 0.60, 1.0)        # low saturation: seen through empty cells

GRID_HALF = COLUMNS * COLUMN_PITCH / 2
TOP_Z = SHELF_Z + ROWS * ROW_PITCH
RIM_Z = TOP_Z + RIM_MARGIN


def _f(v: float) -> str:
    return f"{v:.6g}"


def _pose(x: float, y: float, z: float, roll: float = 0.0, pitch: float = 0.0, yaw: float = 0.0) -> str:
    return f"<pose>{' '.join(_f(v) for v in (x, y, z, roll, pitch, yaw))}</pose>"


def _contact(c: dict) -> str:
    return ("<drake:proximity_properties>"
            f"<drake:point_contact_stiffness>{_f(c['stiffness'])}</drake:point_contact_stiffness>"
            f"<drake:hunt_crossley_dissipation>{_f(c['dissipation'])}</drake:hunt_crossley_dissipation>"
            f"<drake:mu_static>{_f(c['mu_static'])}</drake:mu_static>"
            f"<drake:mu_dynamic>{_f(c['mu_dynamic'])}</drake:mu_dynamic>"
            "</drake:proximity_properties>")


def _box(kind: str, name: str, centre: tuple[float, float, float], size: tuple[float, float, float],
         rgba: tuple[float, ...] | None = None, rpy: tuple[float, float, float] = (0, 0, 0),
         contact: dict | None = None) -> str:
    body = f"<geometry><box><size>{' '.join(_f(s) for s in size)}</size></box></geometry>"
    extra = ""
    if kind == "visual":
        extra = f"<material><diffuse>{' '.join(_f(c) for c in rgba)}</diffuse></material>"
    elif contact:
        extra = _contact(contact)
    return f'<{kind} name="{name}">{_pose(*centre, *rpy)}{body}{extra}</{kind}>'


def _both(name: str, centre, size, rgba, rpy=(0, 0, 0), contact=None) -> list[str]:
    return [_box("collision", name, centre, size, rpy=rpy, contact=contact),
            _box("visual", name, centre, size, rgba, rpy=rpy)]


def board_sdf() -> str:
    """Board frame: origin on the slot mid-plane, centred in y, at the base; x to the person."""
    g = []
    c = BOARD_CONTACT
    half_gap = SLOT_GAP / 2
    # Base block the board stands on, and the shelf the bottom chips rest on.
    # The base is no deeper than the board and the feet (beyond the faces' ends) are lower
    # than the faces' bottom edge, so from above neither hides a face's outline.
    depth = SLOT_GAP + 2 * WALL - 0.002   # a hair inside the faces: no z-fighting with their blue
    g += _both("base", (0, 0, SHELF_Z / 2), (depth, 2 * FACE_HALF_WIDTH, SHELF_Z), GREY, contact=c)
    for side, sy in (("left", -1), ("right", 1)):
        g += _both(f"foot_{side}", (0, sy * (FACE_HALF_WIDTH + 0.008), FOOT_H / 2), (0.12, 0.016, FOOT_H), GREY,
                   contact=c)
    # Front (+x) and back (-x) walls: one solid plate each for contact.
    for side, sx in (("front", 1), ("back", -1)):
        xc = sx * (half_gap + WALL / 2)
        g.append(_box("collision", f"{side}_wall", (xc, 0, RIM_Z / 2), (WALL, 2 * FACE_HALF_WIDTH, RIM_Z), contact=c))
        # Chamfers above the rim lean outwards and funnel a chip into the gap.
        a = math.radians(CHAMFER_DEG)
        cx = sx * (half_gap + CHAMFER_T / 2 + math.sin(a) * CHAMFER_LEN / 2)
        cz = RIM_Z + math.cos(a) * CHAMFER_LEN / 2
        g += _both(f"{side}_chamfer", (cx, 0, cz), (CHAMFER_T, 2 * FACE_HALF_WIDTH, CHAMFER_LEN), GREY,
                   rpy=(0, sx * a, 0), contact=c)
        # Visual face: blue frame with one square window per cell, so chips show through.
        xv = sx * (half_gap + WALL / 2)
        bar_w = COLUMN_PITCH - WINDOW
        for k in range(COLUMNS + 1):
            y = -GRID_HALF + k * COLUMN_PITCH
            y0, y1 = y - bar_w / 2, y + bar_w / 2
            if k == 0:
                y0 = -FACE_HALF_WIDTH
            if k == COLUMNS:
                y1 = FACE_HALF_WIDTH
            g.append(_box("visual", f"{side}_vbar_{k}", (xv, (y0 + y1) / 2, (FACE_BOTTOM + RIM_Z) / 2),
                          (WALL, y1 - y0, RIM_Z - FACE_BOTTOM), BLUE))
        bar_h = ROW_PITCH - WINDOW
        for k in range(ROWS + 1):
            z = SHELF_Z + k * ROW_PITCH
            z0, z1 = z - bar_h / 2, z + bar_h / 2
            if k == 0:
                z0 = FACE_BOTTOM
            if k == ROWS:
                z1 = RIM_Z
            g.append(_box("visual", f"{side}_hbar_{k}", (xv, 0, (z0 + z1) / 2),
                          (WALL, 2 * FACE_HALF_WIDTH, z1 - z0), BLUE))
    # Ribs between columns (and the two end posts) inside the gap, with pointed tops.
    for k in range(COLUMNS + 1):
        y = -GRID_HALF + k * COLUMN_PITCH
        w = RIB if 0 < k < COLUMNS else 2 * (FACE_HALF_WIDTH - GRID_HALF)
        yc = y if 0 < k < COLUMNS else math.copysign(GRID_HALF + w / 2 - RIB / 2, y)
        g += _both(f"rib_{k}", (0, yc, (SHELF_Z + RIM_Z) / 2), (SLOT_GAP + 0.002, w, RIM_Z - SHELF_Z), GREY, contact=c)
        if 0 < k < COLUMNS:
            s = RIB / math.sqrt(2)
            g += _both(f"rib_peak_{k}", (0, y, RIM_Z), (SLOT_GAP + 0.002, s, s), GREY,
                       rpy=(math.pi / 4, 0, 0), contact=c)
    frames = []
    for r in range(ROWS):
        for col in range(COLUMNS):
            y = -GRID_HALF + (col + 0.5) * COLUMN_PITCH
            z = SHELF_Z + CHIP_RADIUS + r * ROW_PITCH
            frames.append(f'<frame name="cell_{r}_{col}" attached_to="board_base">{_pose(0, y, z)}</frame>')
    for col in range(COLUMNS):
        y = -GRID_HALF + (col + 0.5) * COLUMN_PITCH
        frames.append(f'<frame name="slot_{col}" attached_to="board_base">{_pose(0, y, RIM_Z)}</frame>')
    # Corners of the two blue faces (vision / board localisation), person's top-left first.
    for side, sx in (("front", 1), ("back", -1)):
        xf = sx * (half_gap + WALL)
        for name, y, z in (("top_left", -FACE_HALF_WIDTH, RIM_Z), ("top_right", FACE_HALF_WIDTH, RIM_Z),
                           ("bottom_right", FACE_HALF_WIDTH, FACE_BOTTOM),
                           ("bottom_left", -FACE_HALF_WIDTH, FACE_BOTTOM)):
            frames.append(f'<frame name="{side}_face_{name}" attached_to="board_base">{_pose(xf, y, z)}</frame>')
    return _model("board", "board_base", g, frames, mass=1.0,
                  extra=(f"<!-- slot gap {_f(SLOT_GAP)} m, column pitch {_f(COLUMN_PITCH)} m, "
                         f"row pitch {_f(ROW_PITCH)} m, window {_f(WINDOW)} m -->"))


def _model(name: str, link: str, geometry: list[str], frames: list[str], mass: float, extra: str = "") -> str:
    inertia = _f(mass * 1e-3)
    body = "\n      ".join(geometry)
    fr = "\n    ".join(frames)
    return f"""<?xml version="1.0"?>
<!-- Generated by make_models.py; edit the script, not this file. -->
<sdf version="1.9" xmlns:drake="http://drake.mit.edu">
  <model name="{name}">
    {extra}
    <link name="{link}">
      <inertial><mass>{_f(mass)}</mass><inertia><ixx>{inertia}</ixx><iyy>{inertia}</iyy><izz>{inertia}</izz>
        <ixy>0</ixy><ixz>0</ixz><iyz>0</iyz></inertia></inertial>
      {body}
    </link>
    {fr}
  </model>
</sdf>
"""


def chips_sdf(name: str = "chips", first: int = 0, count: int = CHIPS_PER_COLOUR) -> str:
    """One model of free bodies `chip_y_NN` / `chip_r_NN`; body z = cylinder axis.

    `chips.sdf` holds the game's 21 + 21; `spare_chips.sdf` holds 21 more of each
    colour for pictures of arbitrary (non-alternating) boards only.
    """
    m, r, t = CHIP_MASS, CHIP_RADIUS, CHIP_THICKNESS
    ixx = m * (3 * r * r + t * t) / 12
    izz = m * r * r / 2
    links = []
    for tag, rgba in (("y", YELLOW), ("r", RED)):
        for i in range(first, first + count):
            geom = f"<geometry><cylinder><radius>{_f(r)}</radius><length>{_f(t)}</length></cylinder></geometry>"
            links.append(
                f'<link name="chip_{tag}_{i:02d}"><inertial><mass>{_f(m)}</mass><inertia>'
                f"<ixx>{_f(ixx)}</ixx><iyy>{_f(ixx)}</iyy><izz>{_f(izz)}</izz><ixy>0</ixy><ixz>0</ixz><iyz>0</iyz>"
                f'</inertia></inertial><collision name="collision">{geom}{_contact(CHIP_CONTACT)}</collision>'
                f'<visual name="visual">{geom}<material><diffuse>{" ".join(_f(c) for c in rgba)}</diffuse>'
                f"</material></visual></link>")
    body = "\n    ".join(links)
    return f"""<?xml version="1.0"?>
<!-- Generated by make_models.py; edit the script, not this file. -->
<sdf version="1.9" xmlns:drake="http://drake.mit.edu">
  <model name="{name}">
    {body}
  </model>
</sdf>
"""


def table_sdf() -> str:
    """Table: top surface at the link origin (z = 0 of the link = top face)."""
    size = (0.60, 1.20, 0.04)
    g = _both("top", (0, 0, -size[2] / 2), size, TABLE, contact=BOARD_CONTACT)
    for i, (x, y) in enumerate([(0.27, 0.57), (0.27, -0.57), (-0.27, 0.57), (-0.27, -0.57)]):
        g.append(_box("visual", f"leg_{i}", (x, y, -0.375), (0.04, 0.04, 0.71), GREY))
    return _model("table", "table_top", g, [], mass=20.0)


def feeder_sdf() -> str:
    """Cradle holding one chip upright (axis along x) in a V-groove with a front lip.

    Nothing stands behind the chip (-x), so the suction cup can reach its back face.
    Link origin on the table surface; frame `pick` = centre of the presented chip.
    """
    c = BOARD_CONTACT
    pedestal = 0.045
    a = math.radians(35)
    groove_w = 0.03
    t = CHIP_THICKNESS
    depth = t + 0.004                      # groove length along x: the chip and the lip's room
    # The chip touches both groove faces: centre height above the groove's apex.
    apex_z = pedestal
    centre_z = apex_z + CHIP_RADIUS / math.cos(a)
    g = _both("pedestal", (0.003, 0, pedestal / 2), (t + 0.006, 0.06, pedestal), GREY, contact=c)
    for side, s in (("left", 1), ("right", -1)):
        # A slab whose upper face passes through the apex at angle a from horizontal.
        cy = s * math.cos(a) * groove_w / 2 - s * math.sin(a) * (-0.003)
        cz = apex_z + math.sin(a) * groove_w / 2 - 0.003 * math.cos(a)
        g += _both(f"groove_{side}", (depth / 2 - t / 2, cy, cz), (depth, groove_w, 0.006), GREY,
                   rpy=(s * a, 0, 0), contact=c)
    lip_x = t / 2 + 0.0015
    g += _both("lip", (lip_x + 0.0015, 0, pedestal + 0.006), (0.003, 0.05, 0.012), GREY, contact=c)
    frames = [f'<frame name="pick" attached_to="cradle">{_pose(0, 0, centre_z)}</frame>']
    return _model("feeder", "cradle", g, frames, mass=1.0)


def occluder_sdf() -> str:
    """A cardboard box (visual only) that tests and pictures put in front of a camera."""
    g = [_box("visual", "box", (0, 0, 0), (0.10, 0.17, 0.26), (0.62, 0.46, 0.30, 1.0))]
    return _model("occluder", "occluder", g, [], mass=0.5)


def main() -> None:
    for name, text in (("board.sdf", board_sdf()), ("chips.sdf", chips_sdf()),
                       ("spare_chips.sdf", chips_sdf("spare_chips", CHIPS_PER_COLOUR)),
                       ("table.sdf", table_sdf()), ("occluder.sdf", occluder_sdf()), ("feeder.sdf", feeder_sdf())):
        (HERE / name).write_text(text)
        print(f"wrote {HERE / name}")


if __name__ == "__main__":
    main()
