"""`c4drake check trajectories [--json]`: plan and run every column's arm move
in a fresh simulation and print one row per column (exit 0 only when all pass).

Drake is imported only when the command runs, so `c4drake --help` stays fast.
"""
from __future__ import annotations

import argparse
import json
import math


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("check", help="check the robot's arm moves in simulation")
    cs = p.add_subparsers(dest="check_command", metavar="WHAT", required=True)
    t = cs.add_parser("trajectories", help="plan and execute every column's move from the home pose")
    t.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    t.add_argument("--columns", type=str, default=None, help="comma-separated columns (default: all)")
    t.add_argument("--board-shift", type=float, default=0.0, metavar="M",
                   help="move the board sideways (world y) by M metres; the robot then locates it by camera")
    t.add_argument("--board-turn", type=float, default=0.0, metavar="DEG",
                   help="turn the board about the vertical by DEG degrees; the robot then locates it by camera")
    t.set_defaults(func=_trajectories)


def _columns(text: str | None) -> list[int] | None:
    if text is None:
        return None
    try:
        return [int(c) for c in text.split(",") if c.strip()]
    except ValueError:
        raise ValueError(f"--columns takes comma-separated column numbers, got {text!r}") from None


def _trajectories(args: argparse.Namespace) -> int:
    from pydrake.math import RigidTransform, RollPitchYaw

    from c4drake.sim.scenario import load_scenario
    from planning.check import check_trajectories

    columns = _columns(args.columns)
    moved = bool(args.board_shift or args.board_turn)
    X_nominal = load_scenario().nominal_board_pose()
    board_pose = None
    if moved:
        turn = RollPitchYaw(0, 0, math.radians(args.board_turn))
        board_pose = RigidTransform(turn, X_nominal.translation() + [0, args.board_shift, 0]) \
            @ RigidTransform(X_nominal.rotation())
    rows = check_trajectories(columns, board_pose=board_pose, locate_board=moved, X_WB_prior=X_nominal)
    if args.json:
        print(json.dumps({"columns": [r.to_json() for r in rows]}, indent=1))
    else:
        print(f"{'col':>3} {'ik':>3} {'limits':>6} {'margin':>7} {'speed':>6} {'clear mm':>8} "
              f"{'release mm':>10} {'landed':>6} {'wall s':>6}  result")
        for r in rows:
            def mm(v: float) -> str:
                return "-" if not math.isfinite(v) else f"{1000 * v:.1f}"
            print(f"{r.column:>3} {'yes' if r.ik_ok else 'NO':>3} {'ok' if r.limits_ok else 'NO':>6} "
                  f"{r.limit_margin_rad:>7.3f} {r.peak_speed_ratio:>6.2f} {mm(r.min_clearance_m):>8} "
                  f"{mm(r.release_error_m):>10} {str(r.landed_column):>6} {r.wall_s:>6.2f}  "
                  f"{'pass' if r.passed else 'FAIL'}{'  ' + r.message if r.message else ''}")
    return 0 if rows and all(r.passed for r in rows) else 1
