"""Helpers shared by both halves of the suite: random gravity-consistent boards, transcript replay."""
from __future__ import annotations

import random

from c4drake.game.board import RED, YELLOW, Board
from c4drake.game.gametree import board_to_branch, branch_to_board
from c4drake.game.operations import apply_operations, parse_operations
from c4drake.learn.questions import TRANSCRIPT_TYPES


def random_board(rng: random.Random, rows: int = 6, columns: int = 7, fill: float | None = None) -> Board:
    """A gravity-consistent board with arbitrary chip colours (counts need not alternate)."""
    board = Board(rows, columns)
    n = rng.randint(0, rows * columns) if fill is None else int(fill * rows * columns)
    for _ in range(n):
        col = rng.choice(board.legal_moves())
        board.drop(col, rng.choice((YELLOW, RED)))
    return board


def replay_transcript(transcript: dict) -> set[str]:
    """Every question's operations, applied to its demonstration's branch as `c4drake tree apply`
    does, give exactly its board; returns the kinds of operation used."""
    kinds = set()
    for q in transcript["questions"]:
        demo = Board.from_text(transcript["demonstrations"][q["demonstration"]]["board"])
        ops = parse_operations(q["operations"])
        assert branch_to_board(apply_operations(board_to_branch(demo, pad=True), ops)).to_text() == q["board"], q
        assert q["asks"] in ("win", "loss") and q["type"] in TRANSCRIPT_TYPES.values() and isinstance(q["answer"], bool)
        kinds |= {o.kind for o in ops}
    return kinds
