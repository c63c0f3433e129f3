"""Scene figures: pictures, vision reads (the issue's 500 boards per condition), simulation speed.

Prints: render time per picture, read time per image, vision accuracy on N random legal
boards (nominal; camera jitter +-1 cm / +-2 deg with noise; two other lightings with
jitter and noise; a box covering half the board), wall seconds per simulated second with
0, 21 and 42 chips in play (free, not locked) and with them locked, and the time for one
chip drop to settle.

Run: python bench/scene.py [--boards 500] [--no-robot]
"""
from __future__ import annotations

import argparse
import math
import random
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout's package, not an installed one

import numpy as np  # noqa: E402
from pydrake.math import RigidTransform, RotationMatrix  # noqa: E402

from c4drake.game.board import RED, YELLOW, Board  # noqa: E402
from c4drake.perceive.render import LIGHTING, Renderer, add_noise, jitter_pose  # noqa: E402
from c4drake.perceive.vision import read_board  # noqa: E402
from c4drake.sim.station import build_station  # noqa: E402


def legal_board(rng: random.Random) -> Board:
    board, player = Board(), YELLOW
    for _ in range(rng.randint(0, 42)):
        board.drop(rng.choice(board.legal_moves()), player)
        player = RED if player == YELLOW else YELLOW
    return board


def ms(xs: list[float]) -> str:
    return f"median {1000 * statistics.median(xs):.1f} ms, mean {1000 * statistics.fmean(xs):.1f} ms"


def vision_run(r: Renderer, n: int, seed: int, jitter: bool, noise: bool) -> tuple[int, int, int, list, list]:
    """Boards read right (and confident), cells right, and the timings."""
    rng = random.Random(seed)
    nominal = r.nominal_camera_pose("robot")
    boards_ok = cells_ok = 0
    t_render, t_read = [], []
    for _ in range(n):
        board = legal_board(rng)
        r.set_camera_pose("robot", jitter_pose(nominal, rng) if jitter else None)
        t0 = time.perf_counter()
        image = r.render(board, "robot")
        t1 = time.perf_counter()
        if noise:
            image = add_noise(image, rng)
        t2 = time.perf_counter()
        result = read_board(image)
        t3 = time.perf_counter()
        t_render.append(t1 - t0)
        t_read.append(t3 - t2)
        boards_ok += int(result.confident and np.array_equal(result.board.grid, board.grid))
        cells_ok += int((result.guess == board.grid).sum()) if result.confident else 0
    r.set_camera_pose("robot", None)
    return boards_ok, cells_ok, n * 42, t_render, t_read


def bench_vision(n: int) -> None:
    t = time.perf_counter()
    r = Renderer()
    print(f"renderer built in {time.perf_counter() - t:.2f} s (once; reused for every picture)")
    r.render(Board(), "robot")
    r.render(Board(), "person")
    board = Board.from_moves("33445521")
    person = []
    for _ in range(50):
        t0 = time.perf_counter()
        r.render(board, "person")
        person.append(time.perf_counter() - t0)
    print(f"render person view 640x480: {ms(person)}")
    for name, jitter, noise in (("nominal", False, False), ("jitter+noise", True, True)):
        ok, cells, total, tr, td = vision_run(r, n, seed=len(name), jitter=jitter, noise=noise)
        print(f"vision {name:13s}: {ok}/{n} boards, {cells}/{total} cells right "
              f"({100 * cells / total:.2f}%); render robot view {ms(tr)}; read {ms(td)}")
    for lighting in sorted(LIGHTING):
        lr = Renderer(lighting=lighting)
        ok, cells, total, _, td = vision_run(lr, n, seed=len(lighting), jitter=True, noise=True)
        print(f"vision {lighting:13s}: {ok}/{n} boards, {cells}/{total} cells right "
              f"({100 * cells / total:.2f}%) (with jitter+noise); read {ms(td)}")
    g = r.station.geometry
    rng = random.Random(9)
    not_sure = wrong = 0
    trials = 0
    for dy, z, roll in ((0.085, 0.12, 0.0), (-0.085, 0.12, 0.0), (0.0, 0.06, math.pi / 2)):
        r.place_occluder(RigidTransform(RotationMatrix.MakeXRotation(roll), g.X_WB @ np.array([-0.09, dy, z])))
        for _ in range(max(1, n // 10)):
            board = legal_board(rng)
            result = read_board(r.render(board, "robot"))
            trials += 1
            not_sure += int(not result.confident)
            wrong += int(result.confident and not np.array_equal(result.board.grid, board.grid))
    r.place_occluder(None)
    print(f"half the board behind a box (left/right/bottom): 'not sure' {not_sure}/{trials}, wrong reads {wrong}")


def sim_rate(station, sim, seconds: float = 1.0) -> float:
    ctx = sim.get_mutable_context()
    t = time.perf_counter()
    sim.AdvanceTo(ctx.get_time() + seconds)
    return (time.perf_counter() - t) / seconds


def bench_sim(with_robot: bool) -> None:
    label = "with Baxter" if with_robot else "no robot"
    st = build_station(with_robot=with_robot)
    sim = st.make_simulator()
    ctx = sim.get_mutable_context()
    print(f"sim ({label}), 0 chips in play: {sim_rate(st, sim):.2f} wall s per simulated s")
    drops_wall, drops_sim = [], []
    rng = random.Random(3)
    expected, player = Board(), YELLOW
    for target in (21, 42):
        while expected.count(YELLOW) + expected.count(RED) < target:
            c = rng.choice(expected.legal_moves())
            row = expected.drop(c, player)
            t0, s0 = time.perf_counter(), ctx.get_time()
            cell = st.chips.drop(sim, c, player)
            drops_wall.append(time.perf_counter() - t0)
            drops_sim.append(ctx.get_time() - s0)
            assert cell == (row, c), f"chip landed in {cell}, expected {(row, c)}"
            player = RED if player == YELLOW else YELLOW
        locked = sim_rate(st, sim)
        st.chips.unlock(ctx, [chip.index for chip in st.chips if not st.chips.is_parked(ctx, chip.index)])
        free = sim_rate(st, sim)
        st.chips.lock_settled(ctx)
        right = np.array_equal(st.chips.read_board(ctx).grid, expected.grid)
        print(f"sim ({label}), {target} chips in play: {free:.2f} wall s per simulated s free, "
              f"{locked:.2f} locked; board still exact: {right}")
    print(f"chip drop to settle ({label}, {len(drops_wall)} drops): wall {ms(drops_wall)}, "
          f"max {max(drops_wall):.2f} s; simulated median {statistics.median(drops_sim):.2f} s")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--boards", type=int, default=500, help="random legal boards per vision condition")
    ap.add_argument("--no-robot", action="store_true", help="simulate without Baxter only")
    args = ap.parse_args()
    bench_vision(args.boards)
    bench_sim(with_robot=False)
    if not args.no_robot:
        bench_sim(with_robot=True)


if __name__ == "__main__":
    main()
