"""Option types for the command line: every value is checked when it is parsed.

A bad value stops the command at once with argparse's one-line usage error,
instead of failing later (a negative time at the first robot move, a huge
number converted digit by digit).
"""
from __future__ import annotations

import argparse
import math
from pathlib import Path

MAX_DIGITS = 9


def _number_text(text: str) -> str:
    t = text.strip()
    if len(t) > MAX_DIGITS + 2:
        raise argparse.ArgumentTypeError(f"{text[:20]!r}{'...' if len(text) > 20 else ''} is not a sensible number")
    return t


def positive_int(text: str) -> int:
    """A whole number of at least 1."""
    t = _number_text(text)
    try:
        value = int(t)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def count(text: str) -> int:
    """A whole number of at least 0."""
    t = _number_text(text)
    try:
        value = int(t)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be 0 or more, got {value}")
    return value


def seed(text: str) -> int:
    """Any whole number (a random seed)."""
    t = _number_text(text)
    try:
        return int(t)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None


def seconds(text: str) -> float:
    """A time limit: more than 0 and at most an hour."""
    t = _number_text(text)
    try:
        value = float(t)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected seconds, got {text!r}") from None
    if not (math.isfinite(value) and 0 < value <= 3600):
        raise argparse.ArgumentTypeError(f"must be more than 0 and at most 3600 seconds, got {text}")
    return value


def teacher_noise(text: str) -> float:
    """A simulated teacher's chance of a wrong answer, in [0, 0.5): one wrong more often than not could not teach."""
    t = _number_text(text)
    try:
        value = float(t)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a probability, got {text!r}") from None
    if not 0.0 <= value < 0.5:
        raise argparse.ArgumentTypeError(f"noise must be in [0, 0.5), got {text}")
    return value


IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp")


def image_path(text: str) -> Path:
    """Where a picture goes: a file name with an image extension."""
    path = Path(text)
    if path.suffix.lower() not in IMAGE_SUFFIXES:
        raise argparse.ArgumentTypeError(f"{text!r} needs an image extension ({', '.join(IMAGE_SUFFIXES)})")
    return path


def game_name(text: str) -> str:
    """A saved game's name: one printable line of at most 60 characters."""
    from dialogue.library import MAX_NAME, tidy_name

    name = tidy_name(text)
    if name is None or len(text) > 4 * MAX_NAME:
        raise argparse.ArgumentTypeError(f"a game's name is a few words (at most {MAX_NAME} characters)")
    return name


def picture_width(text: str) -> int:
    """A terminal picture's width in characters: 8 to 400."""
    value = count(text)
    if not 8 <= value <= 400:
        raise argparse.ArgumentTypeError(f"must be 8 to 400 characters, got {value}")
    return value
