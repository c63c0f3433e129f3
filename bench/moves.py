"""Wall time of the robot's arm moves and of whole simulated games.

Prints: start-up (station + IK + board localisation), wall and simulated
seconds per robot move for each column, then a full standard game (engine
against a blocking scripted opponent) move by move and in total, and the same CPU
time (the machine may be shared). Aims (issue 6): a robot move under 3 s of
wall, a full game under 2 minutes.

Run: python bench/moves.py [--games N]
"""
from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout's package, not an installed one

from c4drake.game.board import NAME, YELLOW, Board  # noqa: E402
from c4drake.game.match import scripted_chooser, win_or_block  # noqa: E402
from c4drake.game.rules import standard  # noqa: E402
from c4drake.game_runner import play_game  # noqa: E402
from c4drake.robot import Robot  # noqa: E402
from c4drake.search.engine import engine_chooser  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--games", type=int, default=1)
    args = parser.parse_args()

    t0, c0 = time.perf_counter(), time.process_time()
    robot = Robot()
    print(f"start-up (station, IK, camera localisation): {time.perf_counter() - t0:.2f} s wall, "
          f"{time.process_time() - c0:.2f} s CPU; board found {1000 * robot.fix.shift_m:.1f} mm / "
          f"{robot.fix.turn_rad * 57.2958:.2f} deg from the model")

    walls, sims = [], []
    board = Board(robot.station.geometry.rows, robot.station.geometry.columns)
    for column in range(board.columns):
        c0 = time.process_time()
        report = robot.robot_move(board, column, YELLOW)
        if report.landed_column is not None:
            board.drop(report.landed_column, YELLOW)
        ex, grasp = report.executions[-1], report.grasps[-1]
        walls.append(report.wall_s)
        sims.append(ex.sim_s)
        print(f"robot move column {column}: {report.wall_s:.2f} s wall ({time.process_time() - c0:.2f} s CPU, "
              f"{ex.sim_s:.2f} s simulated), cup on the chip at the pick {1000 * grasp.sideways_m:.2f} mm sideways, "
              f"{1000 * grasp.depth_m:.2f} mm deep, release error {1000 * ex.release_error_m:.2f} mm, "
              f"{'ok' if report.ok else 'FAILED: ' + report.message}")
    print(f"robot move: median {statistics.median(walls):.2f} s wall, max {max(walls):.2f} s, "
          f"{statistics.median(sims):.2f} s simulated")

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
        print(f"  whole game: {result.wall_s:.1f} s wall, {time.process_time() - c0:.1f} s CPU")
    print(f"(robot plays {NAME[YELLOW]})")


if __name__ == "__main__":
    main()
