"""What to play in a proven loss: the move that asks the most of the opponent.

Against perfect play every move of a lost position loses, but a weaker
opponent may still go wrong, and the move decides how often it can. Playing
on for the longest loss, the plain choice, can leave the opponent a single
natural way on: in misère endgames it often left every reply winning, where
another move let half of them throw the win away. Counting replies alone
treats the opponent as one who picks at random, though, and a weaker player
picks what a short look ahead shows: in the classic game, after the move that
left `paper` one winning reply in seven, that reply was the one its two-ply
search liked best, and it found it (8 classic games of 500 lost that way,
where there had been 1). So the opponent is modelled as a player who looks
``TRAP_DEPTH`` plies ahead with the robot's own evaluation: first the moves
after which the replies that model likes best do not keep the win (traps),
then, where there is none, the moves that leave the largest share of all
replies not winning; the deepening picks among them the one that loses last
(:meth:`c4drake.search.engine.Engine._lost`).
"""
from __future__ import annotations

from typing import Protocol

from c4drake.search.levels import SOLVE_EMPTY, TRAP_DEPTH
from c4drake.search.searcher import Position, Searcher


class ReplyCounter(Protocol):
    """What counts the opponent's winning replies: the general search, or the classic solver
    (:class:`c4drake.search.classic.ClassicProver`), several times faster in the classic game."""

    def winning_replies(self, pos: Position, column: int,
                        replies: list[int] | None = None) -> tuple[int, int] | None: ...


def natural_replies(s: Searcher, pos: Position, column: int) -> list[int] | None:
    """The opponent's replies to ``column`` that a ``TRAP_DEPTH``-ply search with the robot's
    evaluation rates best (all of them where they tie); None if the deadline came first."""
    after = pos.played(column, s.rules.rows)
    values = s.root_values(after, TRAP_DEPTH, use_tt=False)
    if values is None:
        return None
    top = max(values.values())
    return [r for r in after.legal if values[r] == top]


def hardest_moves(s: Searcher, pos: Position, counter: ReplyCounter | None = None) -> list[int]:
    """The moves that set the opponent a trap, else those after which the largest share of
    its replies do not win, as far as the phase's time allows ``counter`` (``s`` by default)
    to count them; every legal move where none does, or not all were counted (with over
    ``SOLVE_EMPTY`` empty cells they are not tried: the counts would not finish)."""
    counter = s if counter is None else counter
    if s.cells - pos.chips > SOLVE_EMPTY:
        return list(pos.legal)
    moves = [c for c in pos.legal if not s.ends_game(pos, c)]  # in a lost position, a loss on the spot

    def most_missed(traps: bool) -> list[int] | None:
        """The moves whose natural replies (``traps``) or all replies miss the win most often;
        [] where none misses it, None if the deadline came first."""
        shares: dict[int, float] = {}
        for c in moves:
            replies = None  # all of them
            if traps:
                replies = natural_replies(s, pos, c)
                if replies is None:
                    return None
            counted = counter.winning_replies(pos, c, replies)
            if counted is None:
                return None
            wins, count = counted
            shares[c] = (count - wins) / count
        top = max(shares.values(), default=0.0)
        return [c for c in moves if shares[c] == top] if top > 0 else []

    for traps in (True, False):
        found = most_missed(traps)
        if found is None:
            return list(pos.legal)
        if found:
            return found
    return list(pos.legal)
