"""Record what the learner asks and what the fixed-depth levels play, to compare two versions.

Run: python bench/record_behaviour.py OUT.json [--seeds 3] [--compare OLD.json]

Writes, for every family of ``bench/learner.py`` and teacher seeds 0..seeds-1,
each teaching session as the simulated teacher saw it (every demonstration,
every question board with its player and answer, every stated-back rule and
the learned rules file), and, for levels ``paper`` and 1-4, self-play games
from two random opening moves per seed (the moves only; those levels search to
a fixed depth, so a generous time limit makes them independent of the
machine's speed). ``--compare`` prints where a recording differs from an older
one and exits 1 when anything does: a restructuring must ask the same
questions and play the same moves.
"""
from __future__ import annotations

import argparse
import json
import random
import sys
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from learner import families  # noqa: E402  (bench/learner.py: the families the tests teach)

from c4drake.game.board import Board, other  # noqa: E402
from c4drake.game.rules import RuleSet, standard  # noqa: E402
from c4drake.learn.session import teach  # noqa: E402
from c4drake.learn.teacher import Demonstration, SimulatedTeacher  # noqa: E402
from c4drake.search.engine import Engine  # noqa: E402

FIXED_LEVELS = ("paper", 1, 2, 3, 4)


class RecordingTeacher(SimulatedTeacher):
    """The simulated teacher, writing down everything the robot shows it."""

    def __init__(self, truth: RuleSet, seed: int) -> None:
        super().__init__(truth, seed=seed)
        self.log: list[Any] = []

    def show(self, learned: RuleSet | None, asks: str = "win") -> Demonstration | None:
        shown = super().show(learned, asks)
        self.log.append(["demonstrate", None if shown is None else shown.board.to_text()])
        return shown

    def answer(self, board: Board, player: int, asks: str) -> bool:
        answer = super().answer(board, player, asks)
        self.log.append(["question", board.to_text(), player, answer] + ([] if asks == "win" else [asks]))
        return answer

    def confirm(self, condition: Any, example_board: Board) -> bool:
        ok = super().confirm(condition, example_board)
        self.log.append(["confirm", condition.to_dict(), example_board.to_text(), ok])
        return ok


def record_learning(seeds: int) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for family, truths in families(quick=False).items():
        for i, truth in enumerate(truths):
            for seed in range(seeds):
                teacher = RecordingTeacher(truth, seed)
                learned, _ = teach(teacher)
                out[f"{family} #{i} seed {seed}"] = {"log": teacher.log, "learned": learned.to_dict()}
    return out


def record_play(seeds: int) -> dict[str, Any]:
    rules = standard()
    engine = Engine(rules)
    out: dict[str, Any] = {}
    for level in FIXED_LEVELS:
        for seed in range(seeds):
            rng = random.Random(seed)
            board = rules.new_board()
            player, moves = 1, []
            for _ in range(2):
                c = rng.choice(board.legal_moves())
                board.drop(c, player)
                moves.append(c)
                player = other(player)
            while rules.outcome_after_move(board) is None:
                c = engine.choose(board, player, level=level, time_limit=60.0, rng=rng).column
                board.drop(c, player)
                moves.append(c)
                player = other(player)
            out[f"level {level} seed {seed}"] = "".join(map(str, moves))
    return out


def compare(old: dict[str, Any], new: dict[str, Any]) -> int:
    diffs = 0
    for part in ("learning", "play"):
        for key in sorted(set(old[part]) | set(new[part])):
            if old[part].get(key) != new[part].get(key):
                diffs += 1
                print(f"differs: {part}: {key}")
    n = sum(len(old[p]) for p in ("learning", "play"))
    print(f"{n} recordings compared, {diffs} differ")
    return 1 if diffs else 0


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("out", type=Path)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--compare", type=Path, help="an older recording to compare with")
    args = ap.parse_args()
    rec = {"learning": record_learning(args.seeds), "play": record_play(args.seeds)}
    args.out.write_text(json.dumps(rec) + "\n")
    print(f"wrote {args.out}")
    if args.compare:
        return compare(json.loads(args.compare.read_text()), rec)
    return 0


if __name__ == "__main__":
    sys.exit(main())
