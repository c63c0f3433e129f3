"""Why the robot plays a move, in one sentence, in the taught conditions' names; and what
its search proved about the move.

A person who taught the rules hears them back: the move wins by one of
them (or makes the person complete a way to lose), blocks one the person
was about to complete, leaves the person only moves that lose, sets one (or
more) up, or keeps the robot off a way to lose. The sentence is said only
when one of those holds; the numbers and articles are the shared words of
:mod:`c4drake.game.words`.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from c4drake.game.board import Board
from c4drake.game.rules import bit
from c4drake.game.words import article, number_word
from c4drake.search.searcher import Position
from c4drake.search.tables import CompiledRules, NamedPlacement


@dataclass(frozen=True)
class Side:
    """One player's placements and chips."""

    wins: Sequence[NamedPlacement]
    losses: Sequence[NamedPlacement]
    chips: int


def move_reason(compiled: CompiledRules, board: Board, player: int, column: int) -> str | None:
    """The sentence for ``player``'s chip dropped into ``column`` on ``board`` (see :func:`reason`)."""
    pos = Position.of(board, player, compiled)
    wins, losses = compiled.placements, compiled.losses
    me = Side(wins[pos.side], losses[pos.side], pos.mine)
    you = Side(wins[1 - pos.side], losses[1 - pos.side], pos.theirs)
    move = 1 << bit(int(pos.heights[column]), column, board.rows)
    playable = sum(1 << bit(int(pos.heights[c]), c, board.rows) for c in pos.legal)
    above = move << 1 if board.heights[column] + 1 < board.rows else 0
    return reason(me, you, move, playable, (playable & ~move) | above)


def reason(me: Side, you: Side, move: int, playable: int, playable_after: int) -> str | None:
    """The sentence for the chip ``move`` (a one-bit mask) played by ``me`` against ``you``;
    ``playable`` the cells a chip could land on before the move, ``playable_after`` after it.
    None when the move does none of the things said."""
    mine, theirs = me.chips | move, you.chips
    # what the move completes, in the outcome order: my win, my loss, your win, your loss
    for placements, owner, other, whose, outcome in ((me.wins, mine, theirs, "my", "I win"),
                                                     (me.losses, mine, theirs, "my", "I lose"),
                                                     (you.wins, theirs, mine, "your", "you win"),
                                                     (you.losses, theirs, mine, "your", "you lose")):
        done = _completed(placements, owner, other, move)
        if done:
            return f"this completes {whose} {done}, so {outcome}"
    blocked = [(bin(pl.own & theirs).count("1"), pl.name) for pl in you.wins
               if pl.own & move and _one_away(pl, theirs, me.chips) == move]
    if blocked:
        count, name = max(blocked)
        return f"I had to block your {number_word(count)} in {article(name)}"
    forced = _every_move_loses(you, theirs, mine, playable_after)
    if forced:
        return f"this makes you complete your {forced}"
    made: dict[int, str] = {}
    for pl in me.wins:
        if pl.own & move:
            need = _one_away(pl, mine, theirs)
            if need:
                made.setdefault(need, pl.name)
    if len(made) >= 2:
        names = sorted(set(made.values()))
        return f"this makes {number_word(len(made))} ways for me to win by {' and '.join(names)}"
    if made:
        return f"this sets up a win by {next(iter(made.values()))}"
    avoided = [pl.name for pl in me.losses if _one_away(pl, me.chips, theirs) & playable & ~move]
    if avoided:
        return f"I must not complete {article(min(avoided))}"
    return None


def verdict(proof: str | None) -> str:
    """What the robot can say it knows about its move (``Choice.proof``)."""
    return {"win": "I have a forced win.", "draw": "With best play on both sides this game is a draw.",
            "loss": "You can force a win now, but you will have to find it.",
            "no loss": "I can no longer lose this game, but I have not found a forced win yet.",
            None: "I have not found a forced win yet: this move is my best guess."}[proof]


def _completed(placements: Sequence[NamedPlacement], mine: int, theirs: int, move: int) -> str | None:
    """The name of the first placement that ``move`` (in ``mine`` or ``theirs``) makes hold for ``mine``."""
    for pl in placements:
        if (pl.own | pl.other) & move and pl.own & mine == pl.own and pl.other & theirs == pl.other \
                and not (mine | theirs) & pl.empty:
            return pl.name
    return None


def _every_move_loses(side: Side, mine: int, theirs: int, playable: int) -> str | None:
    """The name of a way to lose that every move of ``side`` (chips ``mine``) onto ``playable``
    completes, where each does and none wins; else None."""
    name = None
    cells = playable
    while cells:
        cell = cells & -cells
        cells ^= cell
        if _completed(side.wins, mine | cell, theirs, cell):
            return None
        lost = _completed(side.losses, mine | cell, theirs, cell)
        if lost is None:
            return None
        name = name or lost
    return name


def _one_away(pl: NamedPlacement, mine: int, theirs: int) -> int:
    """The one own cell ``mine``'s side still needs for this placement, or 0."""
    if pl.own & theirs or pl.other & theirs != pl.other or (mine | theirs) & pl.empty:
        return 0
    need = pl.own & ~mine
    return need if need and not need & (need - 1) else 0
