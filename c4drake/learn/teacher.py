"""A simulated teacher: a careful person who holds the true rules in mind.

It answers the robot's pre-win questions, shows a clean demonstration of a
way to win (or, asked for one, of a way to lose) that the robot's learned rules
do not yet cover, with the chips of a player the condition is about (yellow
where it can be), answers "is this a win (a loss) for yellow/red?" (optionally
wrong with probability ``noise``, to test the learner's noise handling) and
confirms or rejects a learned condition stated back to it. Everything is
seeded, so a session can be replayed.
"""
from __future__ import annotations

import random
from dataclasses import dataclass

from c4drake.game.board import RED, YELLOW, Board, other
from c4drake.game.rules import Condition, Placement, RuleSet
from c4drake.learn.hypotheses import MAX_CHIPS
from c4drake.learn.questions import Lesson


@dataclass(frozen=True)
class Demonstration:
    """A board the teacher shows, and what it shows (whose pattern; a way to win or to lose)."""

    board: Board
    lesson: Lesson


def clean_demonstration(cond: Condition, anchor_cells: Placement, rows: int, columns: int,
                        player: int = YELLOW) -> Board | None:
    """The condition's chips at one placement for ``player``, the opponent's chips only where
    gravity needs support.

    Own cells get ``player``'s chips, other cells the opponent's; a cell under a chip
    that the pattern does not fix gets a support of the opponent's colour. None when an
    "empty" cell of the pattern would have to hold a support.
    """
    ar, ac = anchor_cells.anchor
    want: dict[tuple[int, int], int] = {}
    for dr, dc, chip in cond.cells:
        want[(ar + dr, ac + dc)] = {"own": player, "other": other(player), "empty": 0}[chip]
    board = Board(rows, columns)
    for c in range(columns):
        top = max((r for (r, cc), v in want.items() if cc == c and v), default=-1)
        for r in range(top + 1):
            v = want.get((r, c), other(player))
            if v == 0:
                return None
            board.drop(c, v)
    return board


def learnable(board: Board | None) -> bool:
    """Whether the robot can learn from ``board`` as a demonstration: a person it told so (a row
    along the top needs 24 chips) shows the way somewhere else, or not at all."""
    return board is not None and board.count(YELLOW) + board.count(RED) <= MAX_CHIPS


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
    """True when two conditions win (or lose) exactly the same boards for the same players."""
    return (a.is_loss == b.is_loss and set(a.players) == set(b.players)
            and condition_terms(a, rows, columns) == condition_terms(b, rows, columns))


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
        self.shown: tuple[Condition, Lesson] | None = None  # the condition of the last demonstration

    # -- pre-win questions ---------------------------------------------------
    def players(self) -> int:
        """"How many players can play this game?" """
        return 2

    def alternating(self) -> bool:
        """"Is this a type of game in which players take alternative turns?" """
        return True

    # -- demonstrations ----------------------------------------------------------
    def uncovered(self, learned: RuleSet | None, asks: str = "win") -> list[tuple[Condition, Lesson, list[Board]]]:
        """Per true way to win (to lose, with ``asks`` "loss"): what it teaches, shown with the chips
        of yellow where it is about yellow, else red's, and its clean demonstrations that the
        learned rules do not decide that way yet."""
        rows, cols = self.truth.rows, self.truth.columns
        out = []
        for cond in self.truth.conditions:
            if cond.is_loss != (asks == "loss"):
                continue
            lesson = Lesson(YELLOW if YELLOW in cond.players else RED, asks)
            missed = []
            for pl in cond.placements(rows, cols):
                board = clean_demonstration(cond, pl, rows, cols, lesson.player)
                if board is not None and (learned is None or not lesson.holds(learned, board, lesson.player)):
                    missed.append(board)
            if missed:
                out.append((cond, lesson, missed))
        return out

    def show(self, learned: RuleSet | None, asks: str = "win") -> Demonstration | None:
        """"Can you please show me a way to win?" ("... to lose?"): a clean board for the first
        true condition of that kind the learned rules do not cover, or None for "there is no
        (other) way".

        Prefers a placement needing the fewest supporting chips (chosen at random
        among those) where nothing else of the truth holds, so the demonstration
        shows one condition only; none that needs more chips than the robot learns from.
        """
        for cond, lesson, boards in self.uncovered(learned, asks):
            # a person shows a pattern where it needs the fewest supporting chips
            self.rng.shuffle(boards)
            boards.sort(key=lambda b: b.count(YELLOW) + b.count(RED))
            boards = [b for b in boards if learnable(b)]
            if not boards:
                continue
            rest = RuleSet([c for c in self.truth.conditions if c is not cond], self.truth.rows, self.truth.columns)
            opponent = lesson.opponent

            def nothing_else(b: Board) -> bool:
                return not (rest.is_win(b, lesson.player) or rest.is_loss(b, lesson.player)
                            or self.truth.is_win(b, opponent) or self.truth.is_loss(b, opponent))

            def opponent_quiet(b: Board) -> bool:
                return not (self.truth.is_win(b, opponent) or self.truth.is_loss(b, opponent))

            best = next((b for b in boards if nothing_else(b)), None)
            if best is None:
                best = next((b for b in boards if opponent_quiet(b)), boards[0])
            self.shown = (cond, lesson)
            return Demonstration(best, lesson)
        return None

    def show_elsewhere(self, seen: list[frozenset[tuple[int, int]]]) -> Board | None:
        """"Can you show me the same win somewhere else?": the condition last shown, at a
        placement chosen uniformly among those whose own chips are not on a ``seen`` cell set;
        None when there is no other place."""
        if self.shown is None:
            return None
        cond, lesson = self.shown
        rows, cols = self.truth.rows, self.truth.columns
        options = []
        for pl in cond.placements(rows, cols):
            own = frozenset((pl.anchor[0] + dr, pl.anchor[1] + dc) for dr, dc, k in cond.cells if k == "own")
            board = clean_demonstration(cond, pl, rows, cols, lesson.player) if own not in seen else None
            if learnable(board):
                options.append(board)
        return self.rng.choice(options) if options else None

    def demonstrate(self, learned: RuleSet | None) -> Board | None:
        """The board of the next way to win shown (``show``), or None when there is no other."""
        shown = self.show(learned)
        return None if shown is None else shown.board

    # -- yes/no questions ---------------------------------------------------------
    def is_win(self, board: Board, player: int = YELLOW) -> bool:
        """"Is this a win for yellow/red?" (flipped with probability ``noise``)."""
        return self.answer(board, player, "win")

    def answer(self, board: Board, player: int, asks: str) -> bool:
        """"Is this a win (``asks`` "win") / a loss ("loss") for yellow/red?" (flipped with
        probability ``noise``)."""
        self.asked += 1
        answer = self.truth.is_loss(board, player) if asks == "loss" else self.truth.is_win(board, player)
        if self.noise and self.rng.random() < self.noise:
            self.flipped += 1
            return not answer
        return answer

    def confirm(self, condition: Condition, example_board: Board) -> bool:
        """The final check: the stated condition is one of the true ones, and the example is
        decided as it says (a win, or a loss, for the player the condition is about)."""
        rows, cols = self.truth.rows, self.truth.columns
        player = YELLOW if YELLOW in condition.players else RED
        if not Lesson(player, "loss" if condition.is_loss else "win").holds(self.truth, example_board, player):
            return False
        return any(same_meaning(condition, c, rows, cols) for c in self.truth.conditions)


__all__ = ["SimulatedTeacher", "Demonstration", "clean_demonstration", "same_meaning", "condition_terms"]
