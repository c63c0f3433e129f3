"""Playing for the opponent's mistakes: in a proven loss, and in a proven draw.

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

A proven draw is the same question turned round: any move that keeps the
draw is as good as another against perfect play, but on five in a row a
quarter of `perfect`'s games against `paper` were drawn from a position it
had proved drawn ten moves before the end, playing whichever drawing move
the solve found first. :func:`drawing_trap` looks for a move that keeps the
draw and after which the replies the same model likes best lose.
"""
from __future__ import annotations

from typing import Protocol

from c4drake.search.levels import SOLVE_EMPTY, TRAP_DEPTH
from c4drake.search.searcher import Position, Searcher, in_turn


class Prover(Protocol):
    """What proves the answers: the general search, or the classic solver
    (:class:`c4drake.search.classic.ClassicProver`), several times faster in the classic game."""

    def winning_replies(self, pos: Position, column: int,
                        replies: list[int] | None = None) -> tuple[int, int] | None: ...

    def loses(self, pos: Position, column: int) -> bool | None: ...


def natural_replies(s: Searcher, pos: Position, column: int) -> list[int] | None:
    """The opponent's replies to ``column`` that a ``TRAP_DEPTH``-ply search with the robot's
    evaluation rates best (all of them where they tie); None if the deadline came first."""
    after = pos.played(column, s.rules.rows)
    values = s.root_values(after, TRAP_DEPTH, use_tt=False)
    if values is None:
        return None
    top = max(values.values())
    return [r for r in after.legal if values[r] == top]


def hardest_moves(s: Searcher, pos: Position, prover: Prover | None = None) -> list[int]:
    """The moves that set the opponent a trap, else those after which the largest share of
    its replies do not win, as far as the phase's time allows ``prover`` (``s`` by default)
    to count them; every legal move where none does, or not all were counted (with over
    ``SOLVE_EMPTY`` empty cells they are not tried: the counts would not finish)."""
    prover = s if prover is None else prover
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
            counted = prover.winning_replies(pos, c, replies)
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


def drawing_trap(s: Searcher, pos: Position, prover: Prover | None = None,
                 until: float | None = None) -> int | None:
    """In a proven draw, a move that keeps it and after which the most of the opponent's
    natural replies lose (proved by ``prover``, ``s`` by default); None where no move's
    natural replies were proved to lose, or no such move was proved to keep the draw.

    Until ``until`` (default: the phase's deadline) each move in turn gets an equal share
    of the time left to have its natural replies proved losing (what a quick one leaves
    over goes to those after it: :func:`c4drake.search.searcher.in_turn`); the time after it, to
    the phase's deadline, goes to proving that the best of them keeps the draw."""
    prover = s if prover is None else prover
    end = s.phase_deadline
    until = end if until is None else min(until, end)
    moves = [c for c in pos.legal if not s.ends_game(pos, c)]
    shares: dict[int, float] = {}
    for c in in_turn(s, moves, until):
        replies = natural_replies(s, pos, c)
        if not replies:
            continue
        after = pos.played(c, s.rules.rows)
        losing = [r for r in replies if prover.loses(after, r)]  # a check cut short proves nothing
        if losing:
            shares[c] = len(losing) / len(replies)
    s.resume(end)
    for c in sorted(shares, key=lambda c: -shares[c]):
        loses = prover.loses(pos, c)
        if loses is None:
            return None
        if not loses:
            return c
    return None
