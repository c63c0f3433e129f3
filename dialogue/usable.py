"""Whether the robot can learn from a demonstration: said before it asks a single question.

A board where red has already won by a way to win the robot knows, or where
red's chips show the very arrangement the yellow ones do, cannot tell it what
makes yellow's win; learning from it anyway would ask questions about the
wrong chips. (A board that a known way to win already wins for yellow is
refused by the learner itself.)
"""
from __future__ import annotations

from c4drake.game.board import RED, YELLOW, Board
from c4drake.game.rules import RuleSet


def same_arrangement(demo: Board) -> bool:
    """Whether red's chips hold a shifted copy of all of yellow's (two chips or more)."""
    yellow, red = demo.chips(YELLOW), set(demo.chips(RED))
    if len(yellow) < 2 or len(red) < len(yellow):
        return False
    r0, c0 = min(yellow)
    return any(all((r - r0 + rr, c - c0 + cc) in red for r, c in yellow) for rr, cc in red)


def check_demonstration(demo: Board, known: RuleSet | None) -> None:
    """ValueError, in words for the person, when ``demo`` cannot be learned from."""
    if known is not None and known.conditions and known.is_win(demo, RED):
        cond = known.winning_condition(demo, RED)
        raise ValueError(f"red has already won there, by a way to win you taught me ('{cond.name}'), "
                         "so I cannot tell what makes yellow's win")
    if same_arrangement(demo):
        raise ValueError("red's chips show the same arrangement as the yellow ones, so both colours look "
                         "as if they had won; please show me a board where only yellow's chips make the win")
