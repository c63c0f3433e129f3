"""Play-engine figures: correctness, speed, time limits, and match tables.

Run: python bench/engine.py [--only verify,speed,time,match,nodes,exact,along,families] [--games 100]
                            [--match-time 2.0] [--levels paper,1,2,3,4,5,perfect]
                            [--random-time 0.5] [--opponents paper,random] [--workers 2] [--seed 0]
                            [--families standard,yrry,...] [--positions 50] [--cap 20] [--json-out F]

verify  exact value, plies and best moves against the plain reference search
        (engine_reference) on 5 x 4, 6 x 5 and 4 x 5 boards for every test
        variant, and on standard 6 x 7 positions near the end.
speed   nodes per second and time to the exact value (and to win/draw/loss alone) of standard positions
        with 12, 16, 20 and 24 moves played (positions from level-4 self-play
        after two random moves). Each value is verified by re-solving every
        child with a cold table: value == max over children of -child.
time    how long `choose` takes against its time limit (levels 5 and perfect,
        limits 0.25, 0.5, 1, 2 s, on opening positions that cannot be solved).
match   each level against `paper` and against random play; ``--games`` games
        each, alternating who starts, the first two moves random (the classic game).
nodes   nodes and seconds to the exact value (and how many values were proved without
        the plies to the end, as `analyze` reports them) of ``--positions`` fixed positions per
        family (FAMILIES: variants a person might teach) with 20-26 chips, from a cold
        table, at most ``--cap`` seconds each; the positions come from play that takes a
        win, blocks one and avoids a loss on the spot, else plays at random (no engine),
        so every version of the engine is measured on the same ones (``--json-out``
        writes each position's figures, to compare two versions).
exact   the same positions: time to the exact value, each value checked against
        the plain reference search where it can reach (``REFERENCE_EMPTY`` empty cells).
along   win/draw/loss solves of every position of ``--positions`` // 10 careful games a family
        from 12 chips on, in order, on one table kept from one to the next (as in a game,
        where the cold figures above do not show what one move's search leaves the next).
families  ``c4drake match`` (experiments.matches) of each of ``--levels`` against
        `paper` on every family: ``--games`` games at ``--match-time`` s a move.
"""
from __future__ import annotations

import argparse
import json
import random
import statistics
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # this checkout's package, not an installed one

from c4drake.experiments.matches import play_match as match_levels  # noqa: E402
from c4drake.game.board import RED, YELLOW, Board, other  # noqa: E402
from c4drake.game.match import opening, play_game, random_chooser  # noqa: E402
from c4drake.game.rules import Condition, RuleSet, standard  # noqa: E402
from c4drake.search import kernel  # noqa: E402
from c4drake.search.engine import Engine  # noqa: E402
from c4drake.search.levels import PROVE_TIME, Level, parse_level  # noqa: E402
from c4drake.search.reference import VARIANTS, random_positions, reference_solve, variant  # noqa: E402


def verify() -> None:
    print("== verify: engine vs plain reference search (value, plies, best moves)")
    rng = random.Random(7)
    cases = [(n, 5, 4, 20, 6) for n in VARIANTS] + [(n, 6, 5, 10, 14) for n in VARIANTS] + [
        (n, 4, 5, 10, 4) for n in VARIANTS] + [("standard", 6, 7, 20, 28), ("capped", 6, 7, 10, 24)]
    total = bad = 0
    for name, rows, cols, count, played in cases:
        rules = variant(name, rows, cols)
        engine = Engine(rules)
        t_ref = t_eng = 0.0
        for board, player in random_positions(rules, count, played, rng):
            t = time.perf_counter()
            ref = reference_solve(rules, board, player)
            t_ref += time.perf_counter() - t
            t = time.perf_counter()
            a = engine.solve(board, player, 60)
            t_eng += time.perf_counter() - t
            total += 1
            if (a.value, a.plies, a.best_moves) != ref or not a.exact:
                bad += 1
                print(f"   MISMATCH {name} {rows}x{cols} {''.join(str(c) for _, c in board.history)}: {ref} vs {a}")
        print(f"  {name:12s} {rows}x{cols} {count:3d} positions after {played:2d} moves:"
              f" reference {t_ref:6.2f} s, engine {t_eng:5.2f} s")
    print(f"  {total} positions, {bad} mismatches")


def self_play_position(engine: Engine, played: int, rng: random.Random) -> tuple[Board, int] | None:
    rules = engine.rules
    board, player = rules.new_board(), YELLOW
    for i in range(played):
        if i < 2:
            col = rng.choice(board.legal_moves())
        else:
            col = engine.choose(board, player, level=4, rng=rng).column
        board.drop(col, player)
        if rules.outcome_after_move(board) is not None:
            return None
        player = other(player)
    return board, player


def consistent(rules: RuleSet, board: Board, player: int, value: int, plies: int) -> bool:
    """Re-derive the value from every child, each solved by a fresh engine."""
    best = None
    cells = rules.rows * rules.columns
    n = sum(board.heights)
    for c in board.legal_moves():
        board.drop(c, player)
        out = rules.outcome_after_move(board)
        if out is not None:
            s = 0 if out == 0 else (cells - n if out == player else -(cells - n))
        else:
            a = Engine(rules, tt_bits=18).solve(board, other(player), 120)
            s = -(a.value * (cells + 1 - (n + 1 + a.plies))) if a.value else 0
        board.undo()
        best = s if best is None else max(best, s)
    if best > 0:
        return (value, plies) == (1, cells + 1 - best - n)
    if best < 0:
        return (value, plies) == (-1, cells + 1 + best - n)
    return (value, plies) == (0, cells - n)


def speed() -> None:
    print("== speed: exact solving of standard 6 x 7 positions (cold table, one core)")
    rules = standard()
    engine = Engine(rules)
    rng = random.Random(3)
    for played in (24, 20, 16, 12):
        times, rates, ok, wdl_times = [], [], 0, []
        k = 0
        while k < 8:
            found = self_play_position(engine, played, rng)
            if found is None:
                continue
            board, player = found
            k += 1
            engine.clear()
            pos = engine.search.position(board, player)
            t = engine.search.start(60)
            wdl = engine.search.solve_wdl(pos)
            wdl_times.append(time.perf_counter() - t)
            engine.clear()
            a = engine.solve(board, player, 60)
            if not a.exact:
                print(f"   {''.join(str(c) for _, c in board.history):24s} not solved within 60 s")
                times.append(a.seconds)
                continue
            times.append(a.seconds)
            rates.append(a.nodes / max(a.seconds, 1e-6))
            good = a.exact and consistent(rules, board, player, a.value, a.plies) and wdl is not None \
                and wdl.value == a.value
            ok += good
            print(f"   {''.join(str(c) for _, c in board.history):24s} value {a.value:+d} in {a.plies:2d} plies,"
                  f" best {a.best_moves}, {a.nodes:9d} nodes, {a.seconds:6.3f} s (win/draw/loss only"
                  f" {wdl_times[-1]:6.3f} s){'' if good else '  NOT VERIFIED'}")
        print(f"  {played} moves played: exact value+plies+all best moves median {statistics.median(times):.3f} s,"
              f" max {max(times):.3f} s; win/draw/loss median {statistics.median(wdl_times):.3f} s,"
              f" max {max(wdl_times):.3f} s; {statistics.median(rates) / 1e6:.2f} M nodes/s median;"
              f" verified {ok}/{k}")


def time_limits() -> None:
    print("== time: choose() wall time against its limit")
    engine = Engine(standard())
    rng = random.Random(5)
    for level in (5, "perfect"):
        for limit in (0.25, 0.5, 1.0, 2.0):
            ratios = []
            for _ in range(4):
                board = Board()
                for m in range(rng.randint(0, 4)):
                    board.drop(rng.randint(2, 4), YELLOW if m % 2 == 0 else RED)
                player = YELLOW if sum(board.heights) % 2 == 0 else RED
                t = time.perf_counter()
                engine.choose(board, player, level=level, time_limit=limit)
                ratios.append((time.perf_counter() - t) / limit)
            print(f"  level {str(level):7s} limit {limit:4.2f} s: wall/limit max {max(ratios):.3f},"
                  f" mean {statistics.mean(ratios):.3f}")


@dataclass(frozen=True)
class MatchJob:
    """``games`` games of ``level`` against ``opponent`` ('paper' or 'random'), the robot
    yellow in the first when ``first`` is even, then alternating."""

    level: Level
    opponent: str
    games: int
    seed: int
    limit: float  # seconds per robot move
    first: int


@dataclass(frozen=True)
class MatchResult:
    wins: int
    losses: int
    draws: int
    mean_seconds: float  # per robot move
    worst: float  # the largest wall time / limit of a robot move
    moves: int  # robot moves played
    lost: list[str]  # the lost games as "colour: moves"


def play_match(job: MatchJob) -> MatchResult:
    """Play one job's games (in a worker process)."""
    level, opponent, games, seed, limit, first = job.level, job.opponent, job.games, job.seed, job.limit, job.first
    rules = standard()
    engine = Engine(rules)
    rng = random.Random(seed)
    w = l_ = d = 0
    secs, worst, lost = [], 0.0, []

    def robot_move(board: Board, player: int) -> int:
        nonlocal worst
        t = time.perf_counter()
        col = engine.choose(board, player, level=level, time_limit=limit, rng=rng).column
        dt = time.perf_counter() - t
        secs.append(dt)
        worst = max(worst, dt / limit)
        return col

    def paper_move(board: Board, player: int) -> int:
        return engine.choose(board, player, level="paper", rng=rng).column

    other_move = random_chooser(rng) if opponent == "random" else paper_move
    for g in range(games):
        robot = YELLOW if (first + g) % 2 == 0 else RED
        played = play_game(rules, {robot: opening(rng, 2, robot_move), other(robot): opening(rng, 2, other_move)})
        result = played.outcome
        if result == 0:
            d += 1
        elif result == robot:
            w += 1
        else:
            l_ += 1
            lost.append(f"{'yellow' if robot == YELLOW else 'red'}: {played.moves}")
    return MatchResult(w, l_, d, statistics.mean(secs) if secs else 0.0, worst, len(secs), lost)


def match(levels: list[Level], opponents: list[str], games: int, limit: float, random_limit: float,
          workers: int, seed: int = 0) -> None:
    print(f"== match: {games} games per cell, alternating colours, two random opening moves; levels 5 and"
          f" perfect get {limit:g} s per move against paper, {random_limit:g} s against random")
    jobs: list[MatchJob] = []
    for level in levels:
        for opp in opponents:
            lim = (limit if opp == "paper" else random_limit) if level in (5, "perfect") else 2.0
            per = -(-games // workers)
            for first in range(0, games, per):
                jobs.append(MatchJob(level, opp, min(per, games - first), 7919 * len(jobs) + 1 + 104729 * seed,
                                     lim, first))
    results: dict[tuple[Level, str], list[MatchResult]] = {}
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=workers) as pool:
        for job, res in zip(jobs, pool.map(play_match, jobs)):
            results.setdefault((job.level, job.opponent), []).append(res)
    print(f"  {'level':8s}" + "".join(f"{'vs ' + o:>24s}" for o in opponents) + "   s/move  worst wall/limit")
    for level in levels:
        row, spm, worst = f"  {str(level):8s}", [], 0.0
        for opp in opponents:
            rs = results[(level, opp)]
            w, l_, d = sum(r.wins for r in rs), sum(r.losses for r in rs), sum(r.draws for r in rs)
            row += f"{f'W {w:3d} L {l_:3d} D {d:3d}':>24s}"
            moves = sum(r.moves for r in rs)
            spm.append(sum(r.mean_seconds * r.moves for r in rs) / max(moves, 1))
            worst = max([worst] + [r.worst for r in rs])
        print(row + f"   {max(spm):6.3f}  {worst:.3f}")
    for level in (x for x in levels if x in (5, "perfect")):  # the levels meant never to lose
        for opp in opponents:
            for game in (g for r in results[(level, opp)] for g in r.lost):
                print(f"  lost: {level} vs {opp} as {game}")
    print(f"  ({time.perf_counter() - t0:.0f} s wall)")



def _line(n: int, dr: int, dc: int) -> tuple[tuple[int, int, str], ...]:
    start = 0 if dr >= 0 else n - 1
    return tuple((start + dr * i if dr >= 0 else start - i, dc * i, "own") for i in range(n))


def _lines(n: int, losers: bool = False) -> list[Condition]:
    shapes = {"row": (0, 1), "column": (1, 0), "diagonal": (1, 1), "anti-diagonal": (-1, 1)}
    if losers:
        return [Condition.losing(name, _line(n, dr, dc)) for name, (dr, dc) in shapes.items()]
    return [Condition(name, _line(n, dr, dc)) for name, (dr, dc) in shapes.items()]


SQUARE = ((0, 0, "own"), (0, 1, "own"), (1, 0, "own"), (1, 1, "own"))
# variants a person might teach, one per kind of rule (on the standard 6 x 7 board)
FAMILIES: dict[str, RuleSet] = {
    "standard": standard(),
    "yrry": RuleSet([Condition("yrry", ((0, 0, "own"), (0, 1, "other"), (0, 2, "other"), (0, 3, "own")))]),
    "gap": RuleSet([Condition("gap", ((0, 0, "own"), (0, 1, "own"), (0, 2, "empty"), (0, 3, "own")))]
                   + _lines(4)[1:2]),
    "y-diag3": RuleSet([Condition("y-diag3", ((0, 0, "own"), (1, 1, "own"), (2, 2, "own")), "any", (YELLOW,))]),
    "five": RuleSet(_lines(5)),
    "house": RuleSet(standard().conditions + [Condition("square", SQUARE)]),
    "misere": RuleSet(_lines(4, losers=True)),
}
NAME_WIDTH = max(map(len, FAMILIES)) + 1  # a family's name column in the tables, with a space after
REFERENCE_EMPTY = 17  # the plain reference search takes seconds up to about this many empty cells


def _after(rules: RuleSet, board: Board, column: int, player: int) -> int | None:
    board.drop(column, player)
    outcome = rules.outcome_after_move(board)
    board.undo()
    return outcome


def careful_move(rules: RuleSet, board: Board, player: int, rng: random.Random) -> int:
    """A win on the spot, else a block of one, else any move that leaves the opponent no win
    on the spot (no engine: two plies of the rules)."""
    legal = board.legal_moves()
    wins = [c for c in legal if _after(rules, board, c, player) == player]
    if wins:
        return rng.choice(wins)
    safe = [c for c in legal if _after(rules, board, c, player) is None]
    blocks = [c for c in safe if _after(rules, board, c, other(player)) == other(player)]
    if blocks:
        return rng.choice(blocks)
    quiet = []
    for c in safe:
        board.drop(c, player)
        if not any(_after(rules, board, r, other(player)) == other(player) for r in board.legal_moves()):
            quiet.append(c)
        board.undo()
    return rng.choice(quiet or safe or legal)


def careful_play(rules: RuleSet, rng: random.Random, moves: int) -> tuple[Board, int, bool]:
    """Up to ``moves`` moves of careful play from the empty board: the board, the player to move,
    and whether the game is over."""
    board, player = rules.new_board(), YELLOW
    for _ in range(moves):
        if board.is_full():
            break
        board.drop(careful_move(rules, board, player, rng), player)
        if rules.outcome_after_move(board) is not None:
            return board, player, True
        player = other(player)
    return board, player, board.is_full()


def fixed_positions(rules: RuleSet, count: int, seed: int, lo: int = 20, hi: int = 26) -> list[tuple[Board, int]]:
    """``count`` unfinished positions with ``lo``-``hi`` chips from careful play (the same on every version)."""
    rng = random.Random(seed)
    out: list[tuple[Board, int]] = []
    while len(out) < count:
        board, player, over = careful_play(rules, rng, rng.randint(lo, hi))
        if not over:
            out.append((board, player))
    return out


def nodes(names: list[str], count: int, chips: tuple[int, int], cap: float, check: bool,
          json_out: str | None) -> None:
    what = "exact values against the reference" if check else "nodes"
    print(f"== {what}: {count} fixed positions per family, {chips[0]}-{chips[1]} chips, cold table,"
          f" at most {cap:g} s each")
    record = {}
    for name in names:
        rules = FAMILIES[name]
        engine = Engine(rules)
        times, node_counts, solved, proved, checked, bad = [], [], 0, 0, 0, 0
        for i, (board, player) in enumerate(fixed_positions(rules, count, 17 + len(name), *chips)):
            moves = "".join(str(c) for _, c in board.history)
            engine.clear()
            a = engine.solve(board, player, cap)
            done = a.exact and a.plies is not None
            solved += done
            proved += a.exact
            times.append(a.seconds if done else cap)
            node_counts.append(a.nodes)
            record[f"{name} {moves}"] = {"nodes": a.nodes, "seconds": a.seconds, "exact": done, "value": a.value}
            if check and done and rules.rows * rules.columns - len(moves) <= REFERENCE_EMPTY:
                checked += 1
                if (a.value, a.plies, a.best_moves) != reference_solve(rules, board, player):
                    bad += 1
                    print(f"   MISMATCH {name} {moves}")
        print(f"  {name:{NAME_WIDTH}s}solved {solved:3d}/{count} (value proved: {proved:3d}): median"
              f" {statistics.median(times):6.3f} s, max {max(times):6.3f} s (unsolved count as {cap:g}),"
              f" {sum(node_counts):11d} nodes in all"
              + (f"; {checked} checked against the reference, {bad} wrong" if check else ""), flush=True)
    if json_out:
        Path(json_out).write_text(json.dumps(record, indent=0) + "\n")


def along(names: list[str], games: int, cap: float, first: int = 12) -> None:
    print(f"== along games: win/draw/loss solves of every position of {games} careful games a family from"
          f" {first} chips, in order, one table kept, at most {cap:g} s each")
    for name in names:
        rules = FAMILIES[name]
        s = Engine(rules).search
        rng = random.Random(29 + len(name))
        seconds, node_count, solved, count = 0.0, 0, 0, 0
        for _ in range(games):
            game, _, _ = careful_play(rules, rng, rules.rows * rules.columns)
            board, player = rules.new_board(), YELLOW
            for k, (_, column) in enumerate(game.history):
                if k >= first:
                    t0 = s.start(cap)
                    done = s.solve_wdl(s.position(board, player)) is not None
                    seconds += time.perf_counter() - t0 if done else cap
                    node_count, solved, count = node_count + s.nodes, solved + done, count + 1
                board.drop(column, player)
                player = other(player)
        print(f"  {name:{NAME_WIDTH}s}solved {solved:4d}/{count}, {seconds:7.2f} s in all (unsolved count as"
              f" {cap:g}), {node_count:11d} nodes", flush=True)


def family_matches(names: list[str], levels: list[Level], games: int, limit: float, workers: int,
                   seed: int, prove_time: float) -> None:
    print(f"== families: each level against paper, {games} games a family at {limit:g} s a move "
          f"(seed {seed}); wins, losses (forced: proved lost from the opening in {prove_time:g} s), draws of"
          " the level")
    jobs = [(name, level, k) for name in names for level in levels for k in range(workers)]
    per = -(-games // workers)
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=workers) as pool:
        futures = {job: pool.submit(match_levels, FAMILIES[job[0]], job[1], "paper",
                                    min(per, games - job[2] * per), limit, seed * 1000 + job[2], prove_time)
                   for job in jobs if games - job[2] * per > 0}
        results = {job: f.result() for job, f in futures.items()}
    print(f"  {'family':{NAME_WIDTH}s}" + "".join(f"{str(level):>22s}" for level in levels))
    for name in names:
        row = f"  {name:{NAME_WIDTH}s}"
        for level in levels:
            rs = [r for job, r in results.items() if job[:2] == (name, level)]
            w, l_, d, f = (sum(getattr(r, k) for r in rs) for k in ("wins", "losses", "draws", "forced"))
            row += f"{f'W {w:3d} L {l_:3d} ({f:2d}) D {d:3d}':>22s}"
        print(row, flush=True)
    for (name, level, _), r in sorted(results.items(), key=lambda kv: str(kv[0])):
        for game in r.lost:
            print(f"  lost: {level} on {name} as {game}")
        if r.learned:
            print(f"  learned: {level} on {name}, {r.learned} losing moves learned")
    print(f"  ({time.perf_counter() - t0:.0f} s wall)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", default="verify,speed,time,match")
    ap.add_argument("--games", type=int, default=100)
    ap.add_argument("--match-time", type=float, default=2.0)
    ap.add_argument("--levels", default="paper,1,2,3,4,5,perfect")
    ap.add_argument("--opponents", default="paper,random")
    ap.add_argument("--random-time", type=float, default=0.5, help="seconds per move against random play")
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--seed", type=int, default=0, help="match seed: another set of random openings and tie-breaks")
    ap.add_argument("--prove-time", type=float, default=PROVE_TIME,
                    help="families: seconds to prove a lost game lost from its opening (c4drake match --prove)")
    ap.add_argument("--families", default=",".join(FAMILIES), help="families for nodes, exact and families")
    ap.add_argument("--positions", type=int, default=50, help="fixed positions per family (nodes, exact)")
    ap.add_argument("--chips", default="20-26", help="chips on the board of the fixed positions (nodes, exact)")
    ap.add_argument("--cap", type=float, default=20.0, help="seconds at most per position (nodes, exact)")
    ap.add_argument("--json-out", help="nodes: write every position's figures to this file")
    args = ap.parse_args()
    # Without numba the same code runs as plain Python, tens of times slower: say so first,
    # since a run of the matches without it plays a much weaker engine.
    print("kernel: plain Python (numba missing or C4DRAKE_NO_JIT=1)" if kernel.PURE else "kernel: compiled by numba")
    parts = args.only.split(",")
    if "verify" in parts:
        verify()
    if "speed" in parts:
        speed()
    if "time" in parts:
        time_limits()
    if "match" in parts:
        levels = [parse_level(x) for x in args.levels.split(",")]
        match(levels, args.opponents.split(","), args.games, args.match_time, args.random_time, args.workers,
              args.seed)
    names = args.families.split(",")
    lo, _, hi = args.chips.partition("-")
    chips = (int(lo), int(hi or lo))
    if "nodes" in parts:
        nodes(names, args.positions, chips, args.cap, False, args.json_out)
    if "exact" in parts:
        nodes(names, args.positions, chips, args.cap, True, None)
    if "along" in parts:
        along(names, max(args.positions // 10, 1), args.cap)
    if "families" in parts:
        family_levels = [parse_level(x) for x in args.levels.split(",")]
        family_matches(names, family_levels, args.games, args.match_time, args.workers, args.seed, args.prove_time)
    sys.stdout.flush()


if __name__ == "__main__":
    main()
