"""Pictures of boards as the person would see them: rendered by the body, kept as PNGs, drawn in the terminal.

The robot asks about hypothetical boards; a picture from the person's side of
the table reads more like the real thing than letters do, so each one is
shown as half-block characters (with the board in letters beside it) and
saved, numbered, for a closer look. A picture that cannot be saved (a full
or read-only disk) is only shown; the conversation never stops for it.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from c4drake.game.board import Board
from c4drake.game.storage import why_unwritten

from .body import Body
from .text import board_text, side_by_side


def to_halfblocks(image_rgb: np.ndarray, width: int = 64) -> str:
    """Terminal text: each character '▀' shows two pixels (24-bit ANSI fg top, bg bottom)."""
    img = np.asarray(image_rgb)
    if img.ndim != 3 or img.shape[2] < 3 or img.shape[0] < 2:
        raise ValueError("to_halfblocks needs an (H, W, 3) RGB image")
    img = np.ascontiguousarray(img[:, :, :3], dtype=np.uint8)
    h, w = img.shape[:2]
    width = max(4, int(width))
    rows = max(1, round(h * width / w / 2))
    small = cv2.resize(img, (width, 2 * rows), interpolation=cv2.INTER_AREA)
    lines = []
    for y in range(0, 2 * rows, 2):
        parts = []
        for x in range(width):
            (r1, g1, b1), (r2, g2, b2) = small[y, x], small[y + 1, x]
            parts.append(f"\x1b[38;2;{r1};{g1};{b1}m\x1b[48;2;{r2};{g2};{b2}m\u2580")
        lines.append("".join(parts) + "\x1b[0m")
    return "\n".join(lines)


@dataclass
class Picture:
    """One picture: the image itself (RGB), and where its PNG is (None, and why, when it could not be saved)."""

    stem: str
    image: np.ndarray
    path: Path | None
    error: str = ""


def write_png(path: Path, image_rgb: np.ndarray) -> None:
    """Save an RGB image as PNG; OSError, naming the file, when it cannot be written."""
    ok, data = cv2.imencode(".png", cv2.cvtColor(np.ascontiguousarray(image_rgb), cv2.COLOR_RGB2BGR))
    if not ok:
        raise OSError(f"cannot write {path}: the image could not be encoded as PNG")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(data.tobytes())
    except OSError as e:
        raise OSError(e.errno, f"cannot write {path}: {why_unwritten(e, path.parent)}") from None


class Pictures:
    """The person's view of boards, numbered in the order shown (``001-question-01.png``, ...)."""

    def __init__(self, body: Body, folder: Path, width: int) -> None:
        self.body = body
        self.folder = folder
        self.width = width
        self.count = 0
        self.last: Picture | None = None

    def take(self, board: Board | None, stem: str, reuse: bool = False) -> Picture:
        """Render ``board`` (None: the live scene) and save it; ``reuse`` keeps the last one of ``stem``.

        Asking a question again shows the same picture rather than a new file."""
        if reuse and self.last is not None and self.last.stem == stem:
            return self.last
        image = self.body.person_picture(board)
        self.count += 1
        path = self.folder / f"{self.count:03d}-{stem}.png"
        try:
            write_png(path, image)
            self.last = Picture(stem, image, path)
        except OSError as e:
            self.last = Picture(stem, image, None, e.strerror or str(e))
        return self.last

    def beside(self, picture: Picture, board: Board) -> str:
        """The picture as half-blocks with ``board`` in letters beside it."""
        return side_by_side(to_halfblocks(picture.image, self.width), board_text(board), self.width)
