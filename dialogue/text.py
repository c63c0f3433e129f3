"""Boards as terminal text: coloured letters, and two blocks of text side by side."""
from __future__ import annotations

from collections.abc import Iterable

from c4drake.game.board import Board

_LETTER = {"Y": "\x1b[1;93mY\x1b[0m", "R": "\x1b[1;91mR\x1b[0m",
           "y": "\x1b[1;4;93mY\x1b[0m", "r": "\x1b[1;4;91mR\x1b[0m", "·": "\x1b[2m·\x1b[0m"}


def board_text(board: Board, highlight: Iterable[tuple[int, int]] = ()) -> str:
    """The board as coloured letters (Y yellow, R red, the last chip underlined).

    Letters rather than coloured dots, so the board still reads on a terminal
    without colour (or for a person who cannot tell yellow from red)."""
    lines = board.pretty(colour=False, highlight=highlight).splitlines()
    body = ["".join(_LETTER.get(ch, ch) for ch in line) for line in lines[:-2]]
    return "\n".join(body + lines[-2:])


def side_by_side(left: str, right: str, left_width: int, gap: int = 3) -> str:
    """Two blocks of terminal text next to each other, ``right`` centred on ``left``'s height."""
    a, b = left.splitlines(), right.splitlines()
    top = max(0, (len(a) - len(b)) // 2)
    b = [""] * top + b
    a = a + [" " * left_width] * (len(b) - len(a))
    return "\n".join(la + " " * gap + (b[i] if i < len(b) else "") for i, la in enumerate(a))
