"""Whether the robot can learn from a demonstration: said before it asks a single question.

A board where the other colour has already won (or lost) by a rule the robot
knows, or where the other colour's chips show the very arrangement the shown
player's do, cannot tell it what makes the shown way; learning from it anyway
would ask questions about the wrong chips. (A board that a known rule already
decides the shown way is refused by the learner itself.)
"""
from __future__ import annotations

from c4drake.game.board import NAME, Board
from c4drake.game.rules import RuleSet
from c4drake.learn.questions import Lesson


def same_arrangement(demo: Board, lesson: Lesson) -> bool:
    """Whether the opponent's chips hold a shifted copy of all of the shown player's (two chips or more)."""
    own = demo.chips(lesson.player)
    return len(own) >= 2 and demo.holds_copy(lesson.opponent, own)


def check_demonstration(demo: Board, known: RuleSet | None, lesson: Lesson) -> None:
    """ValueError, in words for the person, when ``demo`` cannot be learned from."""
    who, them = NAME[lesson.player], NAME[lesson.opponent]
    way = "lose" if lesson.asks == "loss" else "win"
    if known is not None and known.conditions:
        for decided, verb in ((known.winning_condition, "won"), (known.losing_condition, "lost")):
            cond = decided(demo, lesson.opponent)
            if cond is not None:
                raise ValueError(f"{them} has already {verb} there, by a rule you taught me ('{cond.name}'), "
                                 f"so I cannot tell what makes {who}'s way to {way}")
    if same_arrangement(demo, lesson):
        raise ValueError(f"{them}'s chips show the same arrangement as the {who} ones, so both colours look "
                         f"alike; please show me a board where only {who}'s chips make the way to {way}")
