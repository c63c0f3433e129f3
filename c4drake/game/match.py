"""One game loop for every kind of game: pure ones (experiments, benches, `c4drake
match`) and those played in the Drake scene (the game runner).

A *chooser* picks a column for the player to move; the loop asks the chooser
of the player to move, makes the move (by default a drop on the board; the
game runner passes an ``act`` that moves the arm or the person's hand and
returns the board its camera reads), and stops when the rules end the game.
The simple opponents the experiments and the tests use live here too, so no
opponent is written twice.
"""
from __future__ import annotations

import random
from dataclasses import dataclass
from typing import Callable, Mapping, Sequence

from c4drake.game.board import YELLOW, Board, other
from c4drake.game.rules import RuleSet

Chooser = Callable[[Board, int], int]
# Makes ``player``'s move in ``column`` and returns the board after it; the last drop in its
# history must be the move made (the rules read the outcome from it).
Act = Callable[[Board, int, int], Board]


@dataclass
class Played:
    """A finished (or stopped) game: the final board and the outcome (winner, 0 draw, None unfinished)."""

    board: Board
    outcome: int | None

    @property
    def moves(self) -> str:
        return "".join(str(c) for _, c in self.board.history)


def play_game(rules: RuleSet, choosers: Mapping[int, Chooser], first: int = YELLOW,
              act: Act | None = None, max_moves: int | None = None) -> Played:
    """Play from an empty board until the rules end the game (or ``max_moves`` moves)."""
    board = rules.new_board()
    player, outcome = first, None
    limit = rules.rows * rules.columns if max_moves is None else max_moves
    for _ in range(limit):
        column = choosers[player](board.copy(), player)
        if act is None:
            board.drop(column, player)
        else:
            board = act(board, player, column)
        outcome = rules.outcome_after_move(board)
        if outcome is not None:
            break
        player = other(player)
    return Played(board, outcome)


def random_chooser(rng: random.Random) -> Chooser:
    """Any open column, uniformly."""
    return lambda board, player: rng.choice(board.legal_moves())


def opening(rng: random.Random, plies: int, then: Chooser) -> Chooser:
    """Random moves while fewer than ``plies`` chips are on the board, then ``then``'s
    (matches start from random openings so that two engines do not replay one game)."""
    def choose(board: Board, player: int) -> int:
        if sum(board.heights) < plies:
            return rng.choice(board.legal_moves())
        return then(board, player)
    return choose


def scripted_chooser(columns: Sequence[int]) -> Chooser:
    """Plays the first still-open column of ``columns`` not yet used up, in order;
    when the script runs out, the leftmost open column."""
    queue = list(columns)

    def choose(board: Board, player: int) -> int:
        while queue:
            c = queue.pop(0)
            if board.can_drop(c):
                return c
        return board.legal_moves()[0]

    return choose


def centre_biased_chooser(rng: random.Random) -> Chooser:
    """A random column, the centre a little more often (how a casual player drops)."""
    def choose(board: Board, player: int) -> int:
        legal = board.legal_moves()
        centre = (board.columns - 1) / 2
        weights = [1.0 + 1.0 / (1.0 + abs(c - centre)) for c in legal]
        return rng.choices(legal, weights)[0]
    return choose


def winning_drop(rules: RuleSet, board: Board, player: int) -> int | None:
    """A column where ``player``'s drop wins at once, or None."""
    for c in board.legal_moves():
        board.drop(c, player)
        won = rules.is_win(board, player)
        board.undo()
        if won:
            return c
    return None


def win_or_block(rules: RuleSet, otherwise: Chooser) -> Chooser:
    """Wins at once when it can, else blocks the other side's immediate win, else ``otherwise``."""
    def choose(board: Board, player: int) -> int:
        for who in (player, other(player)):
            c = winning_drop(rules, board, who)
            if c is not None:
                return c
        return otherwise(board, player)
    return choose
