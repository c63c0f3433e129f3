"""The learner's questions, and what every kind of them is made from.

A question shows a board made from the demonstration and asks whether it is
a win. Its *form* says which change made it, independently of the filler
chips around it: a question asked again after a surprising answer keeps its
form on another board, and a combined "clean" question's form is what a "no"
to it rules out. The kinds of questions are made in :mod:`~c4drake.learn.plain`
and :mod:`~c4drake.learn.clean`.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable, Sequence

import numpy as np

from c4drake.game.board import EMPTY, NAME, RED, YELLOW, Board
from c4drake.game.gametree import Branch, board_to_branch
from c4drake.learn.composer import Assign, Composer
from c4drake.learn.empties import EmptyCells
from c4drake.learn.hypotheses import Cell, VersionSpace

ALL: tuple[str, ...] = ("p1_count", "p1_translation", "p2_actions", "either_actions", "colour")
Offset = tuple[int, int]


@dataclass(frozen=True)
class ShiftForm:
    """The pattern moved (along its row, its column, or neither) and/or its colours swapped."""

    along_row: bool
    along_column: bool
    swapped: bool


@dataclass(frozen=True)
class CountForm:
    """One demonstrated yellow chip changed into red."""

    chip: Cell


@dataclass(frozen=True)
class RedForm:
    """Demonstrated red chips taken away (or turned yellow under other chips)."""

    reds: tuple[Cell, ...]


@dataclass(frozen=True)
class CleanForm:
    """The pattern moved by ``at``, without the red chips ``reds``, with the empty cells
    ``filled`` filled, on a board where no remaining hypothesis matches anywhere else."""

    filled: frozenset[Cell]
    reds: tuple[Cell, ...]
    at: Offset


Form = ShiftForm | CountForm | RedForm | CleanForm


@dataclass
class Question:
    """One yes/no question: "Is this (hypothetical) board a win for yellow/red?"

    ``kind`` is the main question type (one of ``ALL``), ``kinds`` every type
    the board tests at once; ``calls`` are the game-tree manipulations that
    turn the demonstrated branch into ``branch``, in a person-readable form.
    ``base`` (clean questions): every hypothesis's answer for the pattern where
    it was put; ``expected``: the answer the likeliest general hypothesis gives.
    """

    kind: str
    branch: Branch
    board: Board
    player: int
    calls: list[str]
    text: str
    change: str
    kinds: tuple[str, ...] = ()
    form: Form | None = field(default=None, repr=False)
    base: np.ndarray | None = field(default=None, repr=False, compare=False)
    expected: bool | None = field(default=None, repr=False, compare=False)


@dataclass
class Candidate:
    """A question worth asking and its rank (the lowest score is asked)."""

    score: tuple
    question: Question


class QuestionMaker:
    """What every kind of question is made from: the demonstration, the question types
    that may be asked, what the answers so far say (``vs``, ``empties``) and the composer."""

    def __init__(self, demo: Board, types: Sequence[str], vs: VersionSpace, empties: EmptyCells,
                 composer: Composer) -> None:
        self.demo = demo
        self.rows, self.columns = demo.rows, demo.columns
        self.yellow, self.red = demo.chips(YELLOW), demo.chips(RED)
        self.types = tuple(types)
        self.vs, self.empties, self.composer = vs, empties, composer

    def demo_assign(self) -> Assign:
        return {p: YELLOW for p in self.yellow} | {p: RED for p in self.red}

    def live_chips(self) -> Assign:
        """The demonstrated chips that may still matter (those known not to are left out)."""
        return {p: (YELLOW if i < len(self.yellow) else RED) for i, p in enumerate(self.vs.cells)
                if self.vs.bit_status(i) != "out"}

    def open_red(self) -> list[Cell]:
        """The demonstrated red chips still in doubt."""
        ny = len(self.yellow)
        return [p for i, p in enumerate(self.red) if self.vs.bit_status(ny + i) == "open"]

    def offsets(self, chips: Iterable[Cell], per_kind: int = 3) -> list[Offset]:
        """Translations that keep the chips on the board, nearest first, per direction."""
        chips = list(chips)
        rs = [r for r, _ in chips]
        cs = [c for _, c in chips]
        out: dict[int, list[Offset]] = {0: [], 1: [], 2: []}
        for dr in range(-min(rs), self.rows - max(rs)):
            for dc in range(-min(cs), self.columns - max(cs)):
                if (dr, dc) == (0, 0):
                    continue
                kind = 0 if dr == 0 else 1 if dc == 0 else 2
                out[kind].append((dr, dc))
        chosen = []
        for kind in out:
            out[kind].sort(key=lambda t: (abs(t[0]) + abs(t[1]), t[0] < 0, abs(t[1]), t[1] < 0))
            chosen += out[kind][:per_kind]
        return chosen

    def red_change(self, assign: Assign, reds: Iterable[Cell]) -> tuple[list[Cell], list[Cell]]:
        """Take away the given red chips (or turn them yellow where chips rest on them):
        (those taken away, those turned)."""
        removed, turned = [], []
        for r, c in sorted(reds, reverse=True):
            above = any(assign.get((rr, c), EMPTY) != EMPTY for rr in range(r + 1, self.rows))
            if above:
                assign[(r, c)] = YELLOW
                turned.append((r, c))
            else:
                assign[(r, c)] = EMPTY
                removed.append((r, c))
        return removed, turned

    def question(self, kinds: tuple[str, ...], board: Board, player: int, change: str, form: Form,
                 shift: int = 0) -> Question:
        """The question "is ``board`` a win for ``player``?", made by ``change`` (``shift``:
        the columns the pattern moved along its row, said as a translation)."""
        return Question(kind=kinds[0], branch=board_to_branch(board), board=board, player=player,
                        calls=self.calls(board, shift), text=f"Is this a win for {NAME[player]}?",
                        change=change, kinds=kinds, form=form)

    def calls(self, board: Board, shift: int = 0) -> list[str]:
        """The manipulations that turn the demonstrated branch into ``board``'s, readable."""
        calls: list[str] = []
        stacks = [[int(self.demo.grid[r, c]) for r in range(self.demo.heights[c])] for c in range(self.columns)]
        if shift and all(0 <= c + shift < self.columns for c in range(self.columns) if stacks[c]):
            for p in (YELLOW, RED):
                if self.demo.count(p):
                    calls.append(f"translate({p}, {shift:+d})")
            moved = [[] for _ in range(self.columns)]
            for c in range(self.columns):
                if stacks[c]:
                    moved[c + shift] = stacks[c]
            stacks = moved
        for c in range(self.columns):
            want = [int(board.grid[r, c]) for r in range(board.heights[c])]
            have = stacks[c]
            k = 0
            while k < min(len(want), len(have)) and want[k] == have[k]:
                k += 1
            for v in reversed(have[k:]):
                calls.append(f"remove_action({c}, {v})")
            for v in want[k:]:
                calls.append(f"add_action({c}, {v})")
        return calls
