"""A simulated teacher: a careful person who holds the true rules in mind.

It answers the robot's pre-win questions, shows a clean demonstration of a
way to win that the robot's learned rules do not yet cover, answers "is this
a win for yellow/red?" (optionally wrong with probability ``noise``, to test
the learner's noise handling) and confirms or rejects a learned condition
stated back to it. Everything is seeded, so a session can be replayed.
"""
from __future__ import annotations

import random

from c4drake.game.board import RED, YELLOW, Board
from c4drake.game.rules import Condition, Placement, RuleSet, bit


def clean_demonstration(cond: Condition, anchor_cells: Placement, rows: int, columns: int) -> Board | None:
    """The condition's chips at one placement, red chips only where gravity needs support.

    Own cells get yellow, other cells red; a cell under a chip that the
    pattern does not fix gets a red support. None when an "empty" cell of the
    pattern would have to hold a support.
    """
    ar, ac = anchor_cells.anchor
    want: dict[tuple[int, int], int] = {}
    for dr, dc, chip in cond.cells:
        want[(ar + dr, ac + dc)] = {"own": YELLOW, "other": RED, "empty": 0}[chip]
    board = Board(rows, columns)
    for c in range(columns):
        top = max((r for (r, cc), v in want.items() if cc == c and v), default=-1)
        for r in range(top + 1):
            v = want.get((r, c), RED)
            if v == 0:
                return None
            board.drop(c, v)
    return board


def condition_terms(cond: Condition, rows: int, columns: int) -> set[tuple[int, int, int]]:
    """The condition's placements as (own, other, empty) bitmasks, without empty
    cells that gravity already implies (an empty cell above a required-empty one)."""
    terms = set()
    for pl in cond.placements(rows, columns):
        empty = pl.empty
        implied = 0
        m = empty
        while m:
            low = m & -m
            b = low.bit_length() - 1
            if b % (rows + 1) > 0 and empty >> (b - 1) & 1:
                implied |= low
            m ^= low
        terms.add((pl.own, pl.other, empty & ~implied))
    return terms


def same_meaning(a: Condition, b: Condition, rows: int, columns: int) -> bool:
    """True when two conditions win exactly the same boards for the same players."""
    return set(a.winners) == set(b.winners) and condition_terms(a, rows, columns) == condition_terms(b, rows, columns)


class SimulatedTeacher:
    """Answers as a careful person who knows ``truth`` would (wrong with probability ``noise``)."""

    def __init__(self, truth: RuleSet, seed: int = 0, noise: float = 0.0) -> None:
        if not 0.0 <= noise < 0.5:
            raise ValueError(f"noise must be in [0, 0.5), got {noise}")
        self.truth = truth
        self.noise = noise
        self.rng = random.Random(seed)
        self.asked = 0
        self.flipped = 0

    # -- pre-win questions ---------------------------------------------------
    def players(self) -> int:
        """"How many players can play this game?" """
        return 2

    def alternating(self) -> bool:
        """"Is this a type of game in which players take alternative turns?" """
        return True

    # -- demonstrations ----------------------------------------------------------
    def uncovered(self, learned: RuleSet | None) -> list[tuple[Condition, list[Board]]]:
        """Per true condition won by yellow: its clean demonstrations the learned rules miss."""
        rows, cols = self.truth.rows, self.truth.columns
        out = []
        for cond in self.truth.conditions:
            if YELLOW not in cond.winners:
                continue
            missed = []
            for pl in cond.placements(rows, cols):
                board = clean_demonstration(cond, pl, rows, cols)
                if board is not None and (learned is None or not learned.is_win(board, YELLOW)):
                    missed.append(board)
            if missed:
                out.append((cond, missed))
        return out

    def demonstrate(self, learned: RuleSet | None) -> Board | None:
        """"Can you please show me a way to win?": a clean board for the first true
        condition the learned rules do not cover, or None for "no other way to win".

        Prefers a placement needing the fewest supporting chips (chosen at random
        among those) where red has no win and no other true condition is
        satisfied, so the demonstration shows one condition only.
        """
        for cond, boards in self.uncovered(learned):
            # a person shows a pattern where it needs the fewest supporting chips
            self.rng.shuffle(boards)
            boards.sort(key=lambda b: b.count(YELLOW) + b.count(RED))
            others = RuleSet([c for c in self.truth.conditions if c is not cond], self.truth.rows, self.truth.columns)
            def clean(b: Board) -> bool:
                return not self.truth.is_win(b, RED) and not others.is_win(b, YELLOW)
            best = next((b for b in boards if clean(b)), None)
            if best is None:
                best = next((b for b in boards if not self.truth.is_win(b, RED)), boards[0])
            return best
        return None

    # -- yes/no questions ---------------------------------------------------------
    def is_win(self, board: Board, player: int = YELLOW) -> bool:
        """"Is this a win for yellow/red?" (flipped with probability ``noise``)."""
        self.asked += 1
        answer = self.truth.is_win(board, player)
        if self.noise and self.rng.random() < self.noise:
            self.flipped += 1
            return not answer
        return answer

    def confirm(self, condition: Condition, example_board: Board) -> bool:
        """The final check: the stated condition is one of the true ones, and the example is a win."""
        rows, cols = self.truth.rows, self.truth.columns
        if not self.truth.is_win(example_board, YELLOW):
            return False
        return any(same_meaning(condition, c, rows, cols) for c in self.truth.conditions)


__all__ = ["SimulatedTeacher", "clean_demonstration", "same_meaning", "condition_terms", "bit"]
