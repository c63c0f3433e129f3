"""Helpers shared by both halves of the suite: random gravity-consistent boards."""
from __future__ import annotations

import random

from c4drake.game.board import RED, YELLOW, Board


def random_board(rng: random.Random, rows: int = 6, columns: int = 7, fill: float | None = None) -> Board:
    """A gravity-consistent board with arbitrary chip colours (counts need not alternate)."""
    board = Board(rows, columns)
    n = rng.randint(0, rows * columns) if fill is None else int(fill * rows * columns)
    for _ in range(n):
        col = rng.choice(board.legal_moves())
        board.drop(col, rng.choice((YELLOW, RED)))
    return board
