"""Board localisation with the robot's own camera (colour + depth).

Why not plain 4-corner PnP: at this range a planar PnP from four corners is
ambiguous (OpenCV's IPPE picked a pose 25 mm and 2.5 degrees off for one of our
shifted boards), and the face's bottom corners can hide behind the board's
base, which biases them by ~15 px. What is robust here:
- the board's blue back face is a plane; the depth image gives its points, so
  a least-squares vertical plane through them fixes the board's distance and
  its turn (yaw) to a fraction of a millimetre and a degree;
- the two top corners of the face (`c4drake.perceive.vision.detect_board_corners`),
  cast as camera rays onto that plane, fix where the board is sideways.
The board stands upright on the table, so height, roll and pitch come from the
model. The arm then plans to the slots of the measured pose.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from c4drake.perceive.render import render_state
from c4drake.perceive.vision import BLUE_H, FACE_SATURATION, detect_board_corners
from c4drake.sim.scenario import ROBOT_CAMERA

PLANE_INLIER_M = 0.002    # points farther than this from the fitted plane are refitted out
ERODE_PX = 3              # keep off the face's outline, where depth mixes face and background


class LocalisationError(RuntimeError):
    """The camera did not find the board."""


@dataclass(frozen=True)
class BoardFix:
    """A measured board pose and how far it is from the modelled one."""
    X_WB: RigidTransform
    shift_m: float         # horizontal distance from the model's pose
    turn_rad: float        # yaw difference from the model's pose
    plane_rms_m: float     # depth points' RMS distance from the fitted face plane


def camera_model(station) -> tuple[np.ndarray, RigidTransform]:
    """(K, X_WC) of the station's robot camera, from its RgbdSensor."""
    sensor = station.cameras[ROBOT_CAMERA]
    K = sensor.default_color_render_camera().core().intrinsics().intrinsic_matrix()
    return np.asarray(K), sensor.default_X_PB()


def face_points_W(rgb: np.ndarray, depth: np.ndarray, corners: np.ndarray, K: np.ndarray,
                  X_WC: RigidTransform) -> np.ndarray:
    """World points of the blue face pixels inside the face outline (N, 3)."""
    hsv = cv2.cvtColor(np.ascontiguousarray(rgb[:, :, :3]), cv2.COLOR_RGB2HSV)
    blue = (hsv[..., 0] >= BLUE_H[0]) & (hsv[..., 0] <= BLUE_H[1]) & (hsv[..., 1] >= FACE_SATURATION)
    inside = np.zeros(blue.shape, np.uint8)
    cv2.fillConvexPoly(inside, cv2.convexHull(corners.astype(np.int32)), 1)
    mask = cv2.erode((blue & (inside > 0)).astype(np.uint8), np.ones((ERODE_PX, ERODE_PX), np.uint8))
    v, u = np.nonzero(mask & np.isfinite(depth))
    z = depth[v, u].astype(float)
    ok = (z > 0) & np.isfinite(z)
    u, v, z = u[ok], v[ok], z[ok]
    p_C = np.column_stack([(u - K[0, 2]) * z / K[0, 0], (v - K[1, 2]) * z / K[1, 1], z])
    return (X_WC.rotation().matrix() @ p_C.T).T + X_WC.translation()


def fit_vertical_plane(points_W: np.ndarray) -> tuple[np.ndarray, float, float]:
    """Unit horizontal normal n and offset d of the plane n.p = d through the points
    (least squares x = a + b y), and the inliers' RMS distance.

    Blue seen through the windows (the front face's inner side, 1.5 cm farther)
    is a minority, so each refit keeps the points near the *median* residual."""
    keep = np.ones(len(points_W), bool)
    for _ in range(4):
        A = np.column_stack([np.ones(keep.sum()), points_W[keep, 1]])
        a, b = np.linalg.lstsq(A, points_W[keep, 0], rcond=None)[0]
        n = np.array([1.0, -b, 0.0]) / math.hypot(1.0, b)
        d = a / math.hypot(1.0, b)
        dist = points_W @ n - d
        centre = float(np.median(dist[keep]))
        keep = np.abs(dist - centre) < PLANE_INLIER_M
    A = np.column_stack([np.ones(keep.sum()), points_W[keep, 1]])
    a, b = np.linalg.lstsq(A, points_W[keep, 0], rcond=None)[0]
    n = np.array([1.0, -b, 0.0]) / math.hypot(1.0, b)
    d = a / math.hypot(1.0, b)
    dist = points_W @ n - d
    return n, float(d), float(np.sqrt(np.mean(dist[keep] ** 2)))


def ray_on_plane(pixel: np.ndarray, K: np.ndarray, X_WC: RigidTransform, n: np.ndarray, d: float) -> np.ndarray:
    ray_C = np.array([(pixel[0] - K[0, 2]) / K[0, 0], (pixel[1] - K[1, 2]) / K[1, 1], 1.0])
    ray_W = X_WC.rotation().matrix() @ ray_C
    c = X_WC.translation()
    return c + (d - n @ c) / (n @ ray_W) * ray_W


def locate(station, root_context, X_WB_model: RigidTransform) -> BoardFix:
    """Board pose from the robot camera's current pictures (the arm must be out of view)."""
    rgb = render_state(station, root_context, "robot")
    depth = np.asarray(station.diagram.GetOutputPort(f"{ROBOT_CAMERA}.depth_image").Eval(root_context).data)[:, :, 0]
    corners = detect_board_corners(rgb, "robot")
    if corners is None:
        raise LocalisationError("my camera cannot find the board (no clean outline of its face)")
    K, X_WC = camera_model(station)
    points = face_points_W(rgb, depth, corners, K, X_WC)
    if len(points) < 200:
        raise LocalisationError(f"my camera sees too little of the board's face ({len(points)} points)")
    n, d, rms = fit_vertical_plane(points)
    if n[0] < 0:
        n, d = -n, -d
    yaw = math.atan2(n[1], n[0])
    rpy = RollPitchYaw(X_WB_model.rotation())
    R = RotationMatrix(RollPitchYaw(rpy.roll_angle(), rpy.pitch_angle(), yaw))
    face_B = station.geometry.face_corners("robot")       # person's TL, TR, BR, BL
    top_W = [ray_on_plane(corners[i], K, X_WC, n, d) for i in (0, 1)]
    top_mid_B = (face_B[0] + face_B[1]) / 2
    p = (top_W[0] + top_W[1]) / 2 - R.matrix() @ top_mid_B
    p[2] = X_WB_model.translation()[2]
    X = RigidTransform(R, p)
    shift = float(np.hypot(*(p[:2] - X_WB_model.translation()[:2])))
    turn = (yaw - RollPitchYaw(X_WB_model.rotation()).yaw_angle() + math.pi) % (2 * math.pi) - math.pi
    return BoardFix(X, shift, float(turn), rms)
