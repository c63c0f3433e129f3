"""Boards as terminal text: coloured letters, two blocks of text side by side, and text without colour.

Everything the robot says may carry colour codes; where they go is decided
once, where the text is written (`wants_colour`, `plain`), by the usual
conventions: colour only on a terminal, never when NO_COLOR is set.
"""
from __future__ import annotations

import os
import re
from collections.abc import Iterable
from typing import TextIO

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


_COLOUR_CODE = re.compile(r"\x1b\[[0-9;]*m")


def plain(text: str) -> str:
    """``text`` without its colour codes."""
    return _COLOUR_CODE.sub("", text)


def wants_colour(stream: TextIO) -> bool:
    """Colour codes only for a terminal, and not when NO_COLOR is set (https://no-color.org)."""
    if os.environ.get("NO_COLOR"):
        return False
    try:
        return stream.isatty()
    except (AttributeError, ValueError):  # a closed or unusual stream
        return False


def side_by_side(left: str, right: str, left_width: int, gap: int = 3) -> str:
    """Two blocks of terminal text next to each other, ``right`` centred on ``left``'s height."""
    a, b = left.splitlines(), right.splitlines()
    top = max(0, (len(a) - len(b)) // 2)
    b = [""] * top + b
    a = a + [" " * left_width] * (len(b) - len(a))
    return "\n".join(la + " " * gap + (b[i] if i < len(b) else "") for i, la in enumerate(a))
