"""A question's hypothetical branch, made from the demonstration's by the tree's operations.

The robot never draws a question's board directly: it changes the
demonstrated branch with the paper's operations (:mod:`c4drake.game.operations`)
and shows the board that branch leads to, as Ayub & Wagner's robot does. A
*request* names the chips wanted at demonstrated cells (or that a cell stays
empty) and how far to move the whole; the operations are, in this order:

1. **Edit in place.** In each column, the demonstrated chips from the first
   one the request changes up are taken out, top down (``remove_action`` at
   their depth); then, column by column, the chips it wants there are put in,
   bottom up (``add_action`` at their depth), taking the steps the chips taken
   out left where they can; a cell under a requested chip that the request leaves open
   keeps its demonstrated chip or gets a *support* chip. Columns the request
   does not use are emptied.
   A move by rows is made in the same step: the column's cells move up over
   new supports, or down onto its lowest supports, which go.
2. **Move sideways.** ``translate(player, dc)`` for each player with known
   actions.
3. **Fill the unknown steps.** Every step now unknown (the demonstration's
   missing moves, the chips taken out, the partners of chips put in) gets a
   *filler* chip, first step first, on top of a column the caller chooses
   where that step's chip lands on top (``add_action``, which then takes that
   very step). Up to ``pairs`` times the caller may first put a chip of the
   other colour there (an ``add_action`` that brings a new pair of steps), so
   that fillers of one colour do not pile up.

Which colour a support is, where a filler goes and how many extra pairs there
are is the caller's choice (:mod:`c4drake.learn.composer`); everything else
follows from the request. The branch of every step is a real alternating game,
so the board it leads to is always a legal position.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from c4drake.game.board import EMPTY, RED, YELLOW, Board, other
from c4drake.game.gametree import Branch, GameTreeError, branch_to_board
from c4drake.game.operations import Operation
from c4drake.learn.hypotheses import Cell

Assign = dict[Cell, int]  # the colour wanted in each cell (EMPTY: keep it empty)
Offset = tuple[int, int]
# (the branch so far, the unknown step's index, its player, whether a chip of the other colour may go
# first) -> (the filler's column, whether the other colour goes first), or None if no column fits
FillerChoice = Callable[["Working", int, int, bool], "tuple[int, bool] | None"]


@dataclass(frozen=True)
class Hypothetical:
    """A question's branch, the operations that made it from the demonstration's, its board."""

    branch: Branch
    operations: tuple[Operation, ...]
    board: Board


class Working:
    """The branch being changed and the operations applied so far."""

    def __init__(self, branch: Branch) -> None:
        self.branch = branch
        self.operations: list[Operation] = []

    def do(self, kind: str, *args: int) -> None:
        operation = Operation(kind, args)
        self.branch = operation.apply(self.branch)
        self.operations.append(operation)

    def column(self, c: int) -> list[tuple[int, int]]:
        """(step index, player) of the known chips in column ``c``, bottom first."""
        return [(i, s.player) for i, s in enumerate(self.branch.steps) if s.action == c]

    def stacks(self) -> list[list[int]]:
        """Each column's known chips (players), bottom first."""
        out: list[list[int]] = [[] for _ in range(self.branch.columns)]
        for s in self.branch.steps:
            if s.action is not None:
                out[s.action].append(s.player)
        return out

    def first_unknown(self) -> int | None:
        return next((i for i, s in enumerate(self.branch.steps) if s.action is None), None)


def column_tops(assign: Assign, rows: int, cols: int) -> list[int] | None:
    """Row of the highest chip asked for in each column (-1: none), or None when a
    cell is off the board."""
    if any(not (0 <= r < rows and 0 <= c < cols) for r, c in assign):
        return None
    tops = [-1] * cols
    for (r, c), v in assign.items():
        if v and r > tops[c]:
            tops[c] = r
    return tops


def build(demo: Board, demo_branch: Branch, base: Assign, at: Offset, support: Callable[[], int],
          filler: FillerChoice, pairs: int = 0) -> Hypothetical | None:
    """The hypothetical for ``base`` (demonstrated cells -> wanted colour) moved by ``at``
    (module docstring); None when the operations cannot make it (a chip over a cell that
    must stay empty, a move off the board, no column for a filler)."""
    rows, cols = demo.rows, demo.columns
    tops = column_tops(base, rows, cols)
    if tops is None:
        return None
    dr, dc = at
    work = Working(demo_branch)
    targets = []
    try:
        for c in range(cols):
            target = []
            for r in range(tops[c] + 1):
                v = base.get((r, c))
                if v == EMPTY:
                    return None  # a requested chip would float over a cell that must stay empty
                target.append(support() if v is None else v)
            if target and dr > 0:  # moved up: supports under the column
                target = [support() for _ in range(dr)] + target
            elif target and dr < 0:  # moved down: the lowest cells go, and they must be supports
                if any((r, c) in base for r in range(-dr)):
                    return None
                target = target[-dr:]
            targets.append(target)
        # every chip that goes is taken out first, so the chips put in can take the steps it leaves
        have = [[demo[r, c] for r in range(demo.heights[c])] for c in range(cols)]
        keep = [_common_bottom(have[c], targets[c]) for c in range(cols)]
        for c in range(cols):
            for depth in range(len(have[c]) - 1, keep[c] - 1, -1):
                work.do("remove_action", c, have[c][depth], depth)
        for c in range(cols):
            for depth in range(keep[c], len(targets[c])):
                work.do("add_action", c, targets[c][depth], depth)
        if dc:
            for p in (YELLOW, RED):
                if work.branch.known(p):
                    work.do("translate", p, dc)
        breaks = pairs
        while (i := work.first_unknown()) is not None:
            p = work.branch.steps[i].player
            choice = filler(work, i, p, breaks > 0)
            if choice is None:
                return None
            c, other_first = choice
            if other_first:  # a chip of the other colour first, so that p's chips do not pile up
                breaks -= 1
                work.do("add_action", c, other(p))
                continue
            work.do("add_action", c, p)  # it takes that very step: no step is added
        board = branch_to_board(work.branch)
    except GameTreeError:
        return None  # a move off the board or into a full column
    return Hypothetical(work.branch, tuple(work.operations), board)


def _common_bottom(have: list[int], want: list[int]) -> int:
    """How many chips at the bottom of a column stay as they are."""
    k = 0
    while k < min(len(have), len(want)) and have[k] == want[k]:
        k += 1
    return k


def on_top_columns(work: Working, index: int, rows: int) -> list[int]:
    """Columns where a filler for the unknown step ``index`` lands on top of every known
    chip (all of them come earlier in the branch) and there is room."""
    out = []
    for c in range(work.branch.columns):
        chips = work.column(c)
        if len(chips) < rows and all(i < index for i, _ in chips):
            out.append(c)
    return out
