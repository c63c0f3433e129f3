"""Scene figures, each beside its goal: pictures, vision reads (the issue's 500 boards per
condition), simulation speed and whether every dropped chip lands in its cell.

Prints: the time for one picture (the person's and the robot's view of any board, and the
live views of a station with Baxter) and for one board read, wall and CPU time (the
machine may be shared); vision accuracy on N random legal boards (nominal; camera jitter
+-1 cm / +-2 deg with noise; two other lightings with jitter and noise; a box covering
half the board); wall and CPU seconds per simulated second with 0, 21 and 42 chips in
play, free and locked; and the person's drops, which must all land in their cells.

Run: python bench/scene.py [--boards 500] [--games 5] [--no-robot]
"""
from __future__ import annotations

import argparse
import math
import random
import statistics
import sys
import time
from pathlib import Path
from typing import Self

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout's package, not an installed one

import numpy as np  # noqa: E402
from pydrake.math import RigidTransform, RotationMatrix  # noqa: E402

from c4drake.game.board import RED, YELLOW, Board  # noqa: E402
from c4drake.perceive.render import LIGHTING, Renderer, add_noise, jitter_pose, render_state  # noqa: E402
from c4drake.perceive.vision import read_board  # noqa: E402
from c4drake.sim.scenario import load_scenario  # noqa: E402
from c4drake.sim.station import build_station  # noqa: E402

PICTURE_MS = 30.0        # goals (the speed issue)
READ_MS = 10.0
LOCKED_RATE = 1.0        # wall s per simulated s, 42 chips locked
FREE_RATE = 3.0          # wall s per simulated s, 42 chips free


def goal(ok: bool, text: str) -> str:
    return f"(goal {text}: {'met' if ok else 'NOT met'})"


class Timer:
    """Wall and CPU seconds of repeated calls."""

    def __init__(self) -> None:
        self.wall: list[float] = []
        self.cpu: list[float] = []

    def __enter__(self) -> Self:
        self._t, self._c = time.perf_counter(), time.process_time()
        return self

    def __exit__(self, *exc) -> None:
        self.wall.append(time.perf_counter() - self._t)
        self.cpu.append(time.process_time() - self._c)

    def ms(self, goal_ms: float | None = None) -> str:
        wall, cpu = 1000 * statistics.median(self.wall), 1000 * statistics.median(self.cpu)
        text = f"median {wall:.1f} ms wall, {cpu:.1f} ms CPU"
        return text if goal_ms is None else f"{text} {goal(wall <= goal_ms, f'<= {goal_ms:g} ms')}"


def legal_board(rng: random.Random) -> Board:
    board, player = Board(), YELLOW
    for _ in range(rng.randint(0, 42)):
        board.drop(rng.choice(board.legal_moves()), player)
        player = RED if player == YELLOW else YELLOW
    return board


def vision_run(r: Renderer, n: int, seed: int, jitter: bool, noise: bool) -> tuple[int, int, Timer, Timer]:
    """Boards read right (and confident), cells right, and the picture and read timings."""
    rng = random.Random(seed)
    nominal = r.nominal_camera_pose("robot")
    boards_ok = cells_ok = 0
    picture, read = Timer(), Timer()
    for _ in range(n):
        board = legal_board(rng)
        r.set_camera_pose("robot", jitter_pose(nominal, rng) if jitter else None)
        with picture:
            image = r.render(board, "robot")
        if noise:
            image = add_noise(image, rng)
        with read:
            result = read_board(image)
        boards_ok += int(result.confident and np.array_equal(result.board.grid, board.grid))
        cells_ok += int((result.guess == board.grid).sum()) if result.confident else 0
    r.set_camera_pose("robot", None)
    return boards_ok, cells_ok, picture, read


def accuracy(name: str, n: int, ok: int, cells: int) -> str:
    return (f"vision {name:16s}: {ok}/{n} boards, {cells}/{42 * n} cells right ({100 * cells / (42 * n):.2f}%) "
            f"{goal(ok == n, '100%')}")


def bench_pictures(n: int) -> None:
    t = time.perf_counter()
    r = Renderer()
    print(f"renderer built in {time.perf_counter() - t:.2f} s (once; reused for every picture)")
    for view in ("person", "robot"):
        r.render(Board(), view)
        timer = Timer()
        for k in range(50):
            board = Board.from_moves("3344552"[: k % 8])
            with timer:
                r.render(board, view)
        print(f"picture of a board, {view} view {r.render(Board(), view).shape[1::-1]}: {timer.ms(PICTURE_MS)}")
    for name, jitter, noise in (("nominal", False, False), ("jitter+noise", True, True)):
        ok, cells, picture, read = vision_run(r, n, seed=len(name), jitter=jitter, noise=noise)
        print(accuracy(name, n, ok, cells))
        print(f"  robot view pictures {picture.ms(PICTURE_MS)}; board reads {read.ms(READ_MS)}")
    for lighting in sorted(LIGHTING):
        ok, cells, _, read = vision_run(Renderer(lighting=lighting), n, seed=len(lighting), jitter=True, noise=True)
        print(accuracy(f"{lighting}", n, ok, cells) + " (with jitter+noise)")
        print(f"  board reads {read.ms(READ_MS)}")
    g = r.station.geometry
    rng = random.Random(9)
    not_sure = wrong = trials = 0
    for dy, z, roll in ((0.085, 0.12, 0.0), (-0.085, 0.12, 0.0), (0.0, 0.06, math.pi / 2)):
        r.place_occluder(RigidTransform(RotationMatrix.MakeXRotation(roll), g.X_WB @ np.array([-0.09, dy, z])))
        for _ in range(max(1, n // 10)):
            board = legal_board(rng)
            result = read_board(r.render(board, "robot"))
            trials += 1
            not_sure += int(not result.confident)
            wrong += int(result.confident and not np.array_equal(result.board.grid, board.grid))
    r.place_occluder(None)
    print(f"half the board behind a box (left/right/bottom): 'not sure' {not_sure}/{trials}, wrong reads {wrong} "
          f"{goal(wrong == 0, 'no wrong read')}")


def bench_live_pictures() -> None:
    """The cameras of a station with Baxter, as the robot's look and the person's view see
    the live scene (posing the bodies makes every shot a fresh render)."""
    st = build_station()
    context = st.create_context()
    plant_context = st.plant_context(context)
    q = st.plant.GetPositions(plant_context)
    for view in ("robot", "person"):
        render_state(st, context, view)
        timer = Timer()
        for _ in range(30):
            st.plant.SetPositions(plant_context, q)
            with timer:
                image = render_state(st, context, view)
        print(f"live picture with Baxter, {view} view {image.shape[1::-1]}: {timer.ms(PICTURE_MS)}")


def sim_rate(sim, seconds: float = 1.0) -> tuple[float, float]:
    """(wall, CPU) seconds per simulated second."""
    ctx = sim.get_mutable_context()
    t, c = time.perf_counter(), time.process_time()
    sim.AdvanceTo(ctx.get_time() + seconds)
    return (time.perf_counter() - t) / seconds, (time.process_time() - c) / seconds


def rate(r: tuple[float, float], goal_rate: float | None = None) -> str:
    text = f"{r[0]:.2f} wall s ({r[1]:.2f} CPU s) per simulated s"
    return text if goal_rate is None else f"{text} {goal(r[0] <= goal_rate, f'<= {goal_rate:g}')}"


def bench_sim(with_robot: bool) -> None:
    """Simulation speed with 0, 21 and 42 chips in play, free and locked, from one random
    game, in a context without the render engine (as the robot simulates; its pictures
    come from a second context)."""
    label = "with Baxter" if with_robot else "no robot"
    st = build_station(with_robot=with_robot)
    ctx = st.create_context()
    sim = st.make_simulator(ctx)
    print(f"sim ({label}), 0 chips in play: {rate(sim_rate(sim))}")
    drops, drops_sim = Timer(), []
    rng = random.Random(3)
    expected, player = Board(), YELLOW
    for target in (21, 42):
        while expected.count(YELLOW) + expected.count(RED) < target:
            c = rng.choice(expected.legal_moves())
            row = expected.drop(c, player)
            s0 = ctx.get_time()
            with drops:
                cell = st.chips.drop(sim, c, player)
            drops_sim.append(ctx.get_time() - s0)
            assert cell == (row, c), f"chip landed in {cell}, expected {(row, c)}"
            player = RED if player == YELLOW else YELLOW
        locked = sim_rate(sim)
        st.chips.unlock(ctx, [chip.index for chip in st.chips if not st.chips.is_parked(ctx, chip.index)])
        free = sim_rate(sim)
        st.chips.lock_settled(ctx)
        right = np.array_equal(st.chips.read_board(ctx).grid, expected.grid)
        last = target == 42
        print(f"sim ({label}), {target} chips in play: locked {rate(locked, LOCKED_RATE if last else None)}; "
              f"free {rate(free, FREE_RATE if last else None)}; board still exact: {right}")
    print(f"chip drop to settle ({label}, {len(drops.wall)} drops): {drops.ms()}, max {max(drops.wall):.2f} s wall; "
          f"simulated median {statistics.median(drops_sim):.2f} s")


def bench_drops(games: int) -> None:
    """Random games of the person's drops (no robot): does every chip land in its cell?"""
    st = build_station(with_robot=False)
    landed = total = 0
    missed = []
    for seed in range(games):
        sim = st.make_simulator()
        rng = random.Random(100 + seed)
        expected, player = Board(), YELLOW
        while expected.legal_moves():
            c = rng.choice(expected.legal_moves())
            row = expected.drop(c, player)
            cell = st.chips.drop(sim, c, player)
            total += 1
            if cell != (row, c):
                missed.append(f"game {seed} column {c} row {row}: {cell}")
                break
            landed += 1
            player = RED if player == YELLOW else YELLOW
    print(f"person's drops in {games} random full games: {landed}/{total} landed in their cell "
          f"{goal(landed == total, 'all')}" + (f"; missed: {'; '.join(missed)}" if missed else ""))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--boards", type=int, default=500, help="random legal boards per vision condition")
    ap.add_argument("--games", type=int, default=5, help="random full games of drops for the landing check")
    ap.add_argument("--no-robot", action="store_true", help="simulate without Baxter only")
    args = ap.parse_args()
    config = load_scenario().plant_config
    print(f"plant: time step {1000 * config.time_step:g} ms, {config.discrete_contact_approximation} contact, "
          f"stiction tolerance {1000 * config.stiction_tolerance:g} mm/s")
    bench_pictures(args.boards)
    if not args.no_robot:
        bench_live_pictures()
    bench_sim(with_robot=False)
    if not args.no_robot:
        bench_sim(with_robot=True)
    bench_drops(args.games)


if __name__ == "__main__":
    main()
