"""Start-up and the robot's arm moves, each figure beside its goal (the speed issue).

Prints: the cold start (a fresh `c4drake demo` process to its first question) and the
robot's start-up (station, IK, camera localisation); the limits the moves are timed
within; wall, CPU and simulated seconds per robot move for each column, with the release
error and the chip's speed when the suction lets go; then a full standard game (engine
against a blocking scripted opponent) in total. Wall and CPU time both: the machine may
be shared.

Run: python bench/moves.py [--games N]
"""
from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # this checkout's package, not an installed one

from c4drake.game.board import NAME, YELLOW, Board
from c4drake.game.match import scripted_chooser, win_or_block
from c4drake.game.rules import standard
from c4drake.game_runner import play_game
from c4drake.robot import Robot
from c4drake.search.engine import engine_chooser
from planning.trajectory import ACCELERATION_LIMITS, EFFORT_FRACTION, VELOCITY_FRACTION

START_S = 2.0            # goals (the speed issue)
MOVE_S = 1.5
RELEASE_MM = 1.0
GAME_S = 25.0


def goal(ok: bool, text: str) -> str:
    return f"(goal {text}: {'met' if ok else 'NOT met'})"


def cold_start(timeout_s: float = 120.0) -> float:
    """Seconds from starting `python -m c4drake demo` to its first question on stdout."""
    t0 = time.perf_counter()
    process = subprocess.Popen([sys.executable, "-u", "-m", "c4drake", "demo", "--no-play", "--no-pictures"],
                               cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        for line in process.stdout:
            if line.rstrip().endswith("?"):
                return time.perf_counter() - t0
            if time.perf_counter() - t0 > timeout_s:
                break
    finally:
        process.kill()
        process.wait()
    raise RuntimeError(f"the demo asked no question within {timeout_s:.0f} s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--games", type=int, default=1)
    args = parser.parse_args()

    cold = cold_start()
    print(f"cold start (a fresh 'c4drake demo' to its first question): {cold:.2f} s wall "
          f"{goal(cold < START_S, f'< {START_S:g} s')}")
    t0, c0 = time.perf_counter(), time.process_time()
    robot = Robot()
    wall = time.perf_counter() - t0
    print(f"robot start-up (station, IK, camera localisation): {wall:.2f} s wall, "
          f"{time.process_time() - c0:.2f} s CPU {goal(wall < START_S, f'< {START_S:g} s')}; board found "
          f"{1000 * robot.fix.shift_m:.1f} mm / {robot.fix.turn_rad * 57.2958:.2f} deg from the model")
    print(f"moves timed by TOPPRA within {VELOCITY_FRACTION:.0%} of Baxter's velocity limits, {EFFORT_FRACTION:.0%} "
          f"of its effort limits and accelerations of {', '.join(f'{a:g}' for a in ACCELERATION_LIMITS)} rad/s^2 "
          f"(s0 ... w2)")

    walls, cpus, sims, errors = [], [], [], []
    board = Board(robot.station.geometry.rows, robot.station.geometry.columns)
    for column in range(board.columns):
        c0 = time.process_time()
        report = robot.robot_move(board, column, YELLOW)
        if report.landed_column is not None:
            board.drop(report.landed_column, YELLOW)
        ex, grasp = report.executions[-1], report.grasps[-1]
        walls.append(report.wall_s)
        cpus.append(time.process_time() - c0)
        sims.append(ex.sim_s)
        errors.append(ex.release_error_m)
        print(f"robot move column {column} (planned on first use): {report.wall_s:.2f} s wall ({cpus[-1]:.2f} s CPU, "
              f"{ex.sim_s:.2f} s simulated), cup on the chip at the pick {1000 * grasp.sideways_m:.2f} mm sideways, "
              f"{1000 * grasp.depth_m:.2f} mm deep, release error {1000 * ex.release_error_m:.2f} mm at "
              f"{1000 * ex.release_speed_m_s:.0f} mm/s, {'ok' if report.ok else 'FAILED: ' + report.message}")
    median = statistics.median(walls)
    print(f"robot move: median {median:.2f} s wall ({statistics.median(cpus):.2f} s CPU), max {max(walls):.2f} s, "
          f"{statistics.median(sims):.2f} s simulated {goal(median <= MOVE_S, f'<= {MOVE_S:g} s')}")
    print(f"release error: max {1000 * max(errors):.2f} mm over the columns "
          f"{goal(max(errors) < RELEASE_MM / 1000, f'< {RELEASE_MM:g} mm, every column')}")

    rules = standard()
    for game in range(args.games):
        c0 = time.process_time()
        opponent = win_or_block(rules, scripted_chooser([3, 2, 4, 1, 5, 0, 6, 3, 2, 4, 1, 5]))
        result = play_game(robot, rules, engine_chooser(rules, seed=game), opponent,
                           robot_colour=YELLOW)
        robot_moves = [m.wall_s for m in result.moves if m.by_robot]
        person_moves = [m.wall_s for m in result.moves if not m.by_robot]
        print(f"game {game + 1}: {len(result.moves)} moves ({result.columns}), {result.announce()}, "
              f"every chip landed where it was aimed, as the camera saw it: {result.all_as_chosen}")
        print(f"  robot moves {statistics.mean(robot_moves):.2f} s wall each (incl. engine + camera), "
              f"person drops {statistics.mean(person_moves):.2f} s each")
        print(f"  whole game: {result.wall_s:.1f} s wall, {time.process_time() - c0:.1f} s CPU "
              f"{goal(result.wall_s < GAME_S, f'< {GAME_S:g} s')}")
    print(f"(robot plays {NAME[YELLOW]})")


if __name__ == "__main__":
    main()
