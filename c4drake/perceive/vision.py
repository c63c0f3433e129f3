"""Reading the board from a camera picture with OpenCV.

The board's face is the only saturated blue in the scene, with one square
window per cell. We segment that blue, take the outline's four corners,
rectify the face with a homography into board-frame millimetres, and classify
each window (yellow / red / empty) by HSV. Every cell must also be framed by
blue bars where the model says they are: a covered, cut or mis-found board
fails that check, and the reader says "not sure" instead of guessing.
The robot sees the board's back, so its picture is mirrored; the corner
correspondence (`BoardGeometry.face_corners(view)`) undoes that.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import cv2
import numpy as np

from c4drake.game.board import EMPTY, RED, YELLOW, Board, BoardError

MM = 1000.0  # rectified image: one pixel per millimetre of the face

# HSV (OpenCV: H 0..180, S and V 0..255) classes.
BLUE_H = (95, 135)
FACE_SATURATION = 100     # saturation above which a blue pixel is the board's face
YELLOW_H = (14, 42)
RED_H_LOW, RED_H_HIGH = 9, 166


@dataclass
class VisionResult:
    """What the camera says about the board.

    board: the board read (person's coordinates), or None when not sure.
    confident: True when every cell was read clearly and the outline is intact.
    reason: a short human-readable explanation when not confident ("" otherwise).
    cells: (rows, columns) confidence per cell in 0..1 (0 where unread).
    guess: (rows, columns) int8 best guess per cell (0/1/2), even when not confident.
    corners: (4, 2) image corners found (person's top-left, top-right, bottom-right,
    bottom-left), or None.
    """
    board: Board | None
    confident: bool
    reason: str
    cells: np.ndarray
    guess: np.ndarray
    corners: np.ndarray | None = None
    timings: dict = field(default_factory=dict)

    def to_json(self) -> dict:
        return {"board": self.board.to_text() if self.board is not None else None,
                "confident": self.confident, "reason": self.reason,
                "cells": np.round(self.cells, 3).tolist()}


@lru_cache(maxsize=1)
def default_geometry():
    """Board geometry of the scene's board model (built once, without robot or cameras)."""
    from c4drake.sim.station import read_board_geometry
    return read_board_geometry()


def _hsv_classes(hsv: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    h, s, v = hsv[..., 0], hsv[..., 1], hsv[..., 2]
    yellow = (h >= YELLOW_H[0]) & (h <= YELLOW_H[1]) & (s >= 110) & (v >= 50)
    red = ((h <= RED_H_LOW) | (h >= RED_H_HIGH)) & (s >= 120) & (v >= 35)
    blue = (h >= BLUE_H[0]) & (h <= BLUE_H[1]) & (s >= FACE_SATURATION) & (v >= 25)
    return yellow, red, blue


def _order_image_corners(quad: np.ndarray) -> np.ndarray:
    """Image order: top-left, top-right, bottom-right, bottom-left."""
    q = quad.reshape(4, 2).astype(np.float64)
    centre = q.mean(axis=0)
    ang = np.arctan2(q[:, 1] - centre[1], q[:, 0] - centre[0])
    q = q[np.argsort(ang)]              # clockwise in image coordinates (y down), from -pi
    start = int(np.argmin(q.sum(axis=1)))  # top-left has the smallest x + y
    return np.roll(q, -start, axis=0)


def _refine_corners(contour: np.ndarray, quad: np.ndarray) -> np.ndarray:
    """Fit a line to the outline points along each side and intersect neighbours."""
    pts = contour.reshape(-1, 2).astype(np.float64)
    lines = []
    for i in range(4):
        a, b = quad[i], quad[(i + 1) % 4]
        d = b - a
        length = np.linalg.norm(d)
        if length < 1:
            return quad
        n = np.array([-d[1], d[0]]) / length
        t = (pts - a) @ d / length ** 2
        near = (np.abs((pts - a) @ n) < 3.0) & (t > 0.1) & (t < 0.9)
        if near.sum() < 5:
            return quad
        vx, vy, x0, y0 = cv2.fitLine(pts[near].astype(np.float32), cv2.DIST_HUBER, 0, 0.01, 0.01).ravel()
        lines.append((np.array([x0, y0]), np.array([vx, vy])))
    out = []
    for i in range(4):
        (p1, d1), (p2, d2) = lines[i - 1], lines[i]
        A = np.column_stack([d1, -d2])
        if abs(np.linalg.det(A)) < 1e-9:
            return quad
        s = np.linalg.solve(A, p2 - p1)
        out.append(p1 + s[0] * d1)
    return np.array(out)


def detect_board_corners(image_rgb: np.ndarray, view: str = "robot") -> np.ndarray | None:
    """(4, 2) pixel corners of the board's blue face, or None when no clean outline is found.

    Order: the person's top-left, top-right, bottom-right, bottom-left (left = column 0,
    the -y side of the board), matching `BoardGeometry.face_corners(view)` point for point;
    for view="robot" (the back face, mirrored) that is image top-right, top-left,
    bottom-left, bottom-right. Pixel (x, y) = (column, row), sub-pixel from line fits.
    """
    img = _check_image(image_rgb)
    hsv = cv2.cvtColor(img, cv2.COLOR_RGB2HSV)
    _, _, blue = _hsv_classes(hsv)
    mask = cv2.morphologyEx(blue.astype(np.uint8) * 255, cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
    contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    if not contours:
        return None
    contour = max(contours, key=cv2.contourArea)
    area = cv2.contourArea(contour)
    if area < 0.005 * img.shape[0] * img.shape[1]:
        return None
    hull = cv2.convexHull(contour)
    peri = cv2.arcLength(hull, True)
    quad = None
    for eps in (0.01, 0.02, 0.03, 0.045):
        approx = cv2.approxPolyDP(hull, eps * peri, True)
        if len(approx) == 4:
            quad = approx
            break
    if quad is None or not cv2.isContourConvex(quad):
        return None
    if area / max(cv2.contourArea(quad), 1.0) < 0.9:   # a bite out of the outline
        return None
    corners = _refine_corners(contour, _order_image_corners(quad))
    if view == "robot":
        corners = corners[[1, 0, 3, 2]]
    return corners


def _check_image(image_rgb: np.ndarray) -> np.ndarray:
    img = np.asarray(image_rgb)
    if img.ndim != 3 or img.shape[2] < 3:
        raise ValueError(f"expected an (H, W, 3) RGB image, got shape {img.shape}")
    return np.ascontiguousarray(img[:, :, :3], dtype=np.uint8)


def _face_mm(geometry, view: str) -> tuple[np.ndarray, float, float]:
    """Face corners in rectified-image coordinates (u right = +y, v down = -z), and size."""
    yz = geometry.face_corners(view)[:, 1:]
    y0, z_top = yz[:, 0].min(), yz[:, 1].max()
    uv = np.column_stack([(yz[:, 0] - y0) * MM, (z_top - yz[:, 1]) * MM])
    return uv.astype(np.float32), y0, z_top


def read_board(image_rgb: np.ndarray, rows: int = 6, columns: int = 7, view: str = "robot",
               geometry=None) -> VisionResult:
    """Read a picture of the board into a `Board` (person's coordinates) or say "not sure".

    view: "robot" (back face, mirrored; the default) or "person" (front face).
    geometry: a `BoardGeometry`; default: the scene board's, read from the model.
    """
    g = geometry or default_geometry()
    if (rows, columns) != (g.rows, g.columns):
        raise ValueError(f"the board model is {g.rows} x {g.columns}, asked to read {rows} x {columns}")
    img = _check_image(image_rgb)
    zeros = np.zeros((rows, columns))
    none = np.zeros((rows, columns), dtype=np.int8)
    corners = detect_board_corners(img, view)
    if corners is None:
        return VisionResult(None, False, "no board found (no clean blue board outline in the picture)", zeros, none)
    face_uv, y0, z_top = _face_mm(g, view)
    H = cv2.getPerspectiveTransform(corners.astype(np.float32), face_uv)
    size = (int(np.ceil(face_uv[:, 0].max())) + 1, int(np.ceil(face_uv[:, 1].max())) + 1)
    face = cv2.warpPerspective(img, H, size, flags=cv2.INTER_LINEAR)
    face = cv2.GaussianBlur(face, (3, 3), 0)
    yellow, red, blue = _hsv_classes(cv2.cvtColor(face, cv2.COLOR_RGB2HSV))

    cell_yz = g.cell_yz()
    half = 0.24 * min(g.column_pitch, g.row_pitch) * MM       # window patch half-size
    bar = 0.06 * g.row_pitch * MM                             # bar patch half-size

    def frac(mask: np.ndarray, u: float, v: float, h: float) -> float:
        a, b = int(round(v - h)), int(round(v + h)) + 1
        c, d = int(round(u - h)), int(round(u + h)) + 1
        if a < 0 or c < 0 or b > mask.shape[0] or d > mask.shape[1]:
            return 0.0
        return float(mask[a:b, c:d].mean())

    conf = np.zeros((rows, columns))
    guess = np.zeros((rows, columns), dtype=np.int8)
    unclear = []
    for r in range(rows):
        for c in range(columns):
            y, z = cell_yz[r, c]
            u, v = (y - y0) * MM, (z_top - z) * MM
            fy, fr, fb = frac(yellow, u, v, half), frac(red, u, v, half), frac(blue, u, v, half)
            du, dv = g.column_pitch * MM / 2, g.row_pitch * MM / 2
            framed = min(frac(blue, u - du, v, bar), frac(blue, u + du, v, bar),
                         frac(blue, u, v - dv, bar), frac(blue, u, v + dv, bar))
            if fy >= 0.6:
                guess[r, c], k = YELLOW, fy
            elif fr >= 0.6:
                guess[r, c], k = RED, fr
            elif fy + fr <= 0.1:
                guess[r, c], k = EMPTY, 1.0 - (fy + fr)
            else:
                guess[r, c], k = (YELLOW if fy > fr else RED), 0.5 * max(fy, fr)
            # A window shows a chip or what lies beyond the board, never the face's blue:
            # blue there means the outline found is not the whole face.
            conf[r, c] = min(k, framed / 0.7, 1.0, 2.0 * (1.0 - fb))
            if conf[r, c] < 0.6:
                unclear.append((r, c))
    if unclear:
        cells = ", ".join(f"({r},{c})" for r, c in unclear[:6]) + (" ..." if len(unclear) > 6 else "")
        return VisionResult(None, False, f"not sure: {len(unclear)} cell(s) unclear or covered: {cells}",
                            conf, guess, corners)
    try:
        board = Board.from_grid(guess)
    except BoardError as e:
        return VisionResult(None, False, f"not sure: the read board is impossible ({e})", conf, guess, corners)
    return VisionResult(board, True, "", conf, guess, corners)


def locate_board(image_rgb: np.ndarray, K: np.ndarray, X_WC, geometry=None, view: str = "robot"):
    """Estimate the board base's world pose (RigidTransform X_WB) from one picture.

    K: 3 x 3 intrinsics; X_WC: the camera's world pose (z forward, x right, y down, as
    Drake's RgbdSensor and OpenCV agree). Uses the four face corners and cv2.solvePnP
    (IPPE, planar). Returns None when the board outline is not found.
    """
    from pydrake.math import RigidTransform, RotationMatrix
    g = geometry or default_geometry()
    corners = detect_board_corners(image_rgb, view)
    if corners is None:
        return None
    obj = g.face_corners(view).astype(np.float64)
    ok, rvec, tvec = cv2.solvePnP(obj, corners.astype(np.float64), np.asarray(K, dtype=np.float64), None,
                                  flags=cv2.SOLVEPNP_IPPE)
    if not ok:
        return None
    R, _ = cv2.Rodrigues(rvec)
    X_CB = RigidTransform(RotationMatrix(R), tvec.ravel())
    return X_WC @ X_CB
