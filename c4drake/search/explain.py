"""Why the robot plays a move, in one sentence, in the taught conditions' names.

A person who taught the rules hears them back: the move wins by one of
them, blocks one the person was about to complete, or sets one (or more)
up. The sentence is said only when one of those holds; the numbers and
articles are the shared words of :mod:`c4drake.game.words`.
"""
from __future__ import annotations

from collections.abc import Sequence

from c4drake.game.words import article, number_word
from c4drake.search.tables import NamedPlacement


def reason(mover: Sequence[NamedPlacement], opponent: Sequence[NamedPlacement], mine: int, theirs: int,
           move: int) -> str | None:
    """The sentence for the chip ``move`` (a one-bit mask) played by the side with chips ``mine``
    and placements ``mover`` against ``theirs`` and ``opponent``; None when the move does
    none of the things said."""
    after = mine | move
    for pl in mover:
        if pl.own & move and pl.own & after == pl.own and pl.other & theirs == pl.other \
                and not (after | theirs) & pl.empty:
            return f"this completes my {pl.name}, so I win"
    blocked = [(bin(pl.own & theirs).count("1"), pl.name) for pl in opponent
               if pl.own & move and _one_away(pl, theirs, mine) == move]
    if blocked:
        count, name = max(blocked)
        return f"I had to block your {number_word(count)} in {article(name)}"
    made: dict[int, str] = {}
    for pl in mover:
        if pl.own & move:
            need = _one_away(pl, after, theirs)
            if need:
                made.setdefault(need, pl.name)
    if len(made) >= 2:
        names = sorted(set(made.values()))
        return f"this makes {number_word(len(made))} ways for me to win by {' and '.join(names)}"
    if made:
        return f"this sets up a win by {next(iter(made.values()))}"
    return None


def _one_away(pl: NamedPlacement, mine: int, theirs: int) -> int:
    """The one cell ``mine``'s side still needs for this placement, or 0."""
    if pl.own & theirs or pl.other & theirs != pl.other or (mine | theirs) & pl.empty:
        return 0
    need = pl.own & ~mine
    return need if need and not need & (need - 1) else 0
