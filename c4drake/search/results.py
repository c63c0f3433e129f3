"""What the search's parts hand each other.

A proven value with a column that keeps it comes from three places (the
engine's win/draw/loss solve, the classic solver and the opening book), and
an iterative deepening's finding goes from the search to the levels that
play it; each is one small record here. The engine's public answers are
``Choice`` in :mod:`c4drake.search.engine` and ``Analysis`` in :mod:`c4drake.search.analysis`.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Solved:
    """A position's value for the side to move (+1 win, 0 draw, -1 loss) and a column that keeps it.

    In a lost position every column loses: the solvers name the first in their
    order, the opening book a fixed-depth search's column (None only while the
    book's builder has yet to fill it in)."""

    value: int
    column: int | None


@dataclass(frozen=True)
class Ending:
    """An exact score read as the end of the game: who wins (+1 / 0 / -1 for the
    side to move) and in how many plies with best play."""

    value: int
    plies: int


@dataclass(frozen=True)
class Deepening:
    """The last finished iteration of an iterative deepening."""

    column: int
    score: int  # in the kernel's units: a win or loss seen is an exact score (see kernel)
    depth: int
    exact: bool  # the search saw the end of every line: ``score`` is the position's true value
