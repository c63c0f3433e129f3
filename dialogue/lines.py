"""What a typed line becomes before any phase reads it, and reading lines of bounded length.

A person may paste anything: terminal colour codes, control characters,
digits of another script, a whole file on one line. Every line is cleaned
here once (`clean`), so each phase sees short printable text with ASCII
digits; a line too long to be an answer is cut where it is read
(`LineReader`) and refused by the dialogue in one sentence, in bounded time
and memory.
"""
from __future__ import annotations

import re
import unicodedata
from typing import BinaryIO

MAX_LINE = 1000  # characters: longer than any answer, short enough to read at once
_CHUNK = 1 << 16

# CSI (colours, cursor moves), OSC (titles, links: up to BEL or ESC \), and two-character escapes
_ESCAPES = re.compile(r"\x1b\[[0-?]*[ -/]*[@-~]|\x1b\][^\x07\x1b]*(?:\x07|\x1b\\)?|\x1b[@-_]?|\x9b[0-?]*[ -/]*[@-~]")
_SPACES = re.compile(r"\s+")
_ASCII_CONTROLS = {c: " " for c in [*range(32), 127]}


def too_long(line: str) -> bool:
    return len(line) > MAX_LINE


def _visible(ch: str) -> str:
    """``ch`` as the dialogue reads it: a decimal digit of any script as ASCII, a control character as a space."""
    if ch.isascii():
        return ch if ch.isprintable() else " "
    digit = unicodedata.decimal(ch, None)
    if digit is not None:
        return str(digit)
    category = unicodedata.category(ch)
    return " " if category[0] in "CZ" else ch


def clean(line: str) -> str:
    """Printable text on one line: escape sequences dropped, other scripts' digits as ASCII, spaces collapsed.

    NFKC first, so that full-width letters and digits read as their plain forms."""
    text = _ESCAPES.sub("", line[:MAX_LINE + 1])
    if text.isascii():
        return _SPACES.sub(" ", text.translate(_ASCII_CONTROLS)).strip()
    text = unicodedata.normalize("NFKC", text)
    return _SPACES.sub(" ", "".join(map(_visible, text))).strip()


class LineReader:
    """Lines from a byte stream (a pipe, a redirected file), each cut to ``MAX_LINE + 1`` characters.

    The rest of an over-long line is read and dropped in chunks, so memory stays
    bounded whatever the input; bytes that are not UTF-8 read as U+FFFD."""

    def __init__(self, stream: BinaryIO) -> None:
        self.stream = stream

    def read(self) -> str:
        """The next line without its line break; EOFError at the end of the input."""
        limit = 4 * (MAX_LINE + 1)  # UTF-8 needs at most four bytes a character
        raw = self.stream.readline(limit)
        if not raw:
            raise EOFError
        if len(raw) >= limit and not raw.endswith(b"\n"):  # over-long: the rest of it is dropped
            rest = raw
            while rest and not rest.endswith(b"\n"):
                rest = self.stream.readline(_CHUNK)
        return raw.decode("utf-8", errors="replace").rstrip("\r\n")[:MAX_LINE + 1]
