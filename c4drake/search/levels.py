"""The robot's playing levels, by name: what a person, a flag or a bench may ask for.

One list and one parser, so the dialogue, the command line, the experiments
and the engine agree on what a level is (what each level *does* is the
engine's, see :mod:`c4drake.search.engine`).
"""
from __future__ import annotations

Level = str | int
LEVELS: tuple[Level, ...] = ("paper", 1, 2, 3, 4, 5, "perfect")
LEVEL_NAMES: tuple[str, ...] = tuple(str(level) for level in LEVELS)


class UnknownLevel(ValueError):
    """Not one of ``LEVELS``; the message lists them."""


def parse_level(value: Level) -> Level:
    """``"4"`` or ``4`` -> 4, ``"paper"`` -> ``"paper"``; anything else raises UnknownLevel."""
    if isinstance(value, str) and value.isdigit():
        value = int(value)
    if isinstance(value, bool) or value not in LEVELS:
        raise UnknownLevel(f"unknown level {value!r}: use paper, 1, 2, 3, 4, 5 or perfect")
    return value


def read_level(text: str) -> Level | None:
    """A person's words for a level ("level 4", "Perfect", " 2 "), or None when they name none."""
    words = text.strip().lower().removeprefix("level").strip()
    try:
        return parse_level(words)
    except UnknownLevel:
        return None
