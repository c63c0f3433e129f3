"""Words for the game's things, shared by everything that talks to a person.

The learner states rules back, the engine explains its moves and the
dialogue announces wins; they say numbers, shapes and names the same way
because they all say them from here.
"""
from __future__ import annotations

from typing import Iterable

NUMBERS = ("no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven", "twelve")
# the four straight lines, by their step from one chip to the next (row, column)
LINES = (((0, 1), "row"), ((1, 0), "column"), ((1, 1), "diagonal"), ((1, -1), "anti-diagonal"))
LINE_PHRASES = {"row": "in a row", "column": "in a column", "diagonal": "on a diagonal",
                "anti-diagonal": "on an anti-diagonal"}

Cell = tuple[int, int]


def number_word(n: int) -> str:
    """'no', 'one', ... 'twelve'; digits beyond."""
    return NUMBERS[n] if 0 <= n < len(NUMBERS) else str(n)


def read_number(text: str) -> int | None:
    """A count a person typed: '2', 'two', 'Two.' -> 2; None when it is no count."""
    t = text.strip().lower().rstrip(".!")
    if t.isascii() and t.isdigit() and len(t) <= 6:
        return int(t)
    return NUMBERS.index(t) if t in NUMBERS[1:] else None


def line_name(cells: Iterable[Cell]) -> str | None:
    """'row', 'column', 'diagonal' or 'anti-diagonal' when two or more cells are
    consecutive on one straight line; else None."""
    pts = sorted(cells)
    if len(pts) < 2:
        return None
    for step, name in LINES:
        base = pts[0] if step != (1, -1) else max(pts, key=lambda p: (-p[0], p[1]))
        line = [(base[0] + k * step[0], base[1] + k * step[1]) for k in range(len(pts))]
        if sorted(line) == pts:
            return name
    return None


def article(name: str) -> str:
    """'a row', 'an anti-diagonal'."""
    return ("an " if name[:1].lower() in "aeiou" else "a ") + name


def plural(n: int, word: str) -> str:
    """'one chip', 'two chips' (number words)."""
    return f"{number_word(n)} {word}{'' if n == 1 else 's'}"


def unique_name(name: str, taken: Iterable[str]) -> str:
    """'column', 'column-2', ...: the engine explains its moves by condition names,
    so no two conditions of a rule set share one."""
    taken = set(taken)
    k, out = 2, name
    while out in taken:
        out, k = f"{name}-{k}", k + 1
    return out
