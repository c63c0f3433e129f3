"""Comparing rule sets by meaning: on boards and in random games, never by text.

Both rule sets are evaluated on boards (random gravity boards, planted
placements of every condition, one-chip-off near misses) with a vectorised
win test, and in random games; the paper's experiments and the tests use the
same checks.
"""
from __future__ import annotations

import random
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from c4drake.game.board import RED, YELLOW, Board, other
from c4drake.game.rules import RuleSet, bit

# -- vectorised win test -------------------------------------------------------

def grids_to_bits(grids: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(yellow, red) bitboards (uint64) of a stack of (n, rows, cols) grids."""
    n, rows, cols = grids.shape
    weights = np.zeros((rows, cols), dtype=np.uint64)
    for r in range(rows):
        for c in range(cols):
            weights[r, c] = np.uint64(1) << np.uint64(bit(r, c, rows))
    y = np.bitwise_or.reduce(np.where(grids == YELLOW, weights, np.uint64(0)).reshape(n, -1), axis=1)
    r_ = np.bitwise_or.reduce(np.where(grids == RED, weights, np.uint64(0)).reshape(n, -1), axis=1)
    return y, r_


def wins(rules: RuleSet, yellow: np.ndarray, red: np.ndarray, player: int, losses: bool = False) -> np.ndarray:
    """Vectorised ``rules.is_win`` (``rules.is_loss`` with ``losses``) over many bitboards."""
    pls = [pl for _, pl in (rules.loss_placements if losses else rules.placements)[player]]
    out = np.zeros(yellow.shape, dtype=bool)
    if not pls:
        return out
    mine, theirs = (yellow, red) if player == YELLOW else (red, yellow)
    own = np.array([pl.own for pl in pls], dtype=np.uint64)
    oth = np.array([pl.other for pl in pls], dtype=np.uint64)
    emp = np.array([pl.empty for pl in pls], dtype=np.uint64)
    for start in range(0, len(yellow), 2048):
        m = mine[start:start + 2048, None]
        t = theirs[start:start + 2048, None]
        ok = ((m & own) == own) & ((t & oth) == oth) & (((m | t) & emp) == 0)
        out[start:start + 2048] = ok.any(axis=1)
    return out


# -- test boards -------------------------------------------------------------------

def random_grids(rng: np.random.Generator, n: int, rows: int = 6, cols: int = 7) -> np.ndarray:
    """Random gravity-consistent boards (any chip counts)."""
    heights = rng.integers(0, rows + 1, size=(n, 1, cols))
    r = np.arange(rows)[None, :, None]
    colours = rng.integers(1, 3, size=(n, rows, cols)).astype(np.int8)
    return np.where(r < heights, colours, 0).astype(np.int8)


def _settle(grid: np.ndarray, fixed: dict[tuple[int, int], int], rng: np.random.Generator) -> np.ndarray:
    """Put ``fixed`` cells (0 = must stay empty) on a random board and repair gravity:
    random chips under fixed chips, nothing at or above a fixed empty cell."""
    rows, cols = grid.shape
    g = grid.copy()
    for c in range(cols):
        col_fixed = {r: v for (r, cc), v in fixed.items() if cc == c}
        cap = min((r for r, v in col_fixed.items() if v == 0), default=rows)
        top = max((r for r, v in col_fixed.items() if v), default=-1)
        if top >= cap:
            continue  # a chip over a required empty cell cannot stand: leave this column random
        g[cap:, c] = 0
        for r in range(top + 1):
            g[r, c] = col_fixed.get(r) or g[r, c] or rng.integers(1, 3)
    return g


def planted_grids(rules_list: Sequence[RuleSet], rng: np.random.Generator, n: int,
                  near_miss: bool = False) -> np.ndarray:
    """Boards holding a placement of some condition (for some winner), optionally one chip off."""
    conds = [(rs, c) for rs in rules_list for c in rs.conditions]
    rows, cols = rules_list[0].rows, rules_list[0].columns
    base = random_grids(rng, n, rows, cols)
    out = np.zeros_like(base)
    for i in range(n):
        rs, cond = conds[rng.integers(len(conds))]
        pls = cond.placements(rows, cols)
        if not pls:
            out[i] = base[i]
            continue
        pl = pls[rng.integers(len(pls))]
        p = cond.players[rng.integers(len(cond.players))]
        ar, ac = pl.anchor
        fixed = {(ar + dr, ac + dc): {"own": p, "other": other(p), "empty": 0}[k] for dr, dc, k in cond.cells}
        if near_miss:
            cell = list(fixed)[rng.integers(len(fixed))]
            choices = [v for v in (0, 1, 2) if v != fixed[cell]]
            fixed[cell] = int(choices[rng.integers(len(choices))])
        out[i] = _settle(base[i], fixed, rng)
    return out


@dataclass
class Agreement:
    boards: int = 0
    board_disagreements: int = 0
    games: int = 0
    game_disagreements: int = 0
    examples: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return self.board_disagreements == 0 and self.game_disagreements == 0


def _tests(truth: RuleSet, learned: RuleSet) -> tuple[tuple[int, bool], ...]:
    """(player, losses) pairs to compare: both players' wins, and their losses where either has any."""
    losses = (False, True) if truth.has_losses or learned.has_losses else (False,)
    return tuple((p, loss) for p in (YELLOW, RED) for loss in losses)


def compare_on_boards(truth: RuleSet, learned: RuleSet, n: int = 10000, seed: int = 0) -> Agreement:
    """Both players' win (and loss) tests on random, planted and near-miss boards (a third each)."""
    rng = np.random.default_rng(seed)
    k = n // 3
    grids = np.concatenate([random_grids(rng, n - 2 * k, truth.rows, truth.columns),
                            planted_grids([truth, learned], rng, k),
                            planted_grids([truth, learned], rng, k, near_miss=True)])
    y, r = grids_to_bits(grids)
    agree = Agreement(boards=len(grids))
    for p, loss in _tests(truth, learned):
        diff = wins(truth, y, r, p, loss) != wins(learned, y, r, p, loss)
        agree.board_disagreements += int(diff.sum())
        for i in np.nonzero(diff)[0][:2]:
            agree.examples.append(f"player {p}{' loses' if loss else ''}: "
                                  + " / ".join(Board.from_grid(grids[i]).to_text()))
    return agree


def compare_in_games(truth: RuleSet, learned: RuleSet, games: int = 300, seed: int = 0,
                     agree: Agreement | None = None) -> Agreement:
    """Random games to the end of the board; both players' wins (and losses) compared after every move."""
    rng = random.Random(seed)
    agree = agree or Agreement()
    for _ in range(games):
        board = truth.new_board()
        player = YELLOW
        grids = []
        while board.legal_moves():
            board.drop(rng.choice(board.legal_moves()), player)
            grids.append(board.grid.copy())
            player = other(player)
        y, r = grids_to_bits(np.array(grids))
        bad = any((wins(truth, y, r, p, loss) != wins(learned, y, r, p, loss)).any() for p, loss in _tests(truth, learned))
        agree.games += 1
        agree.game_disagreements += int(bad)
    return agree


def agreement(truth: RuleSet, learned: RuleSet, boards: int = 10000, games: int = 300, seed: int = 0) -> Agreement:
    return compare_in_games(truth, learned, games, seed, compare_on_boards(truth, learned, boards, seed))


# -- random games as the paper played them ------------------------------------------------

def game_outcomes(truth: RuleSet, learned: RuleSet, rng: random.Random) -> tuple[tuple[int, int | None], tuple[int, int | None]]:
    """One random game played until the truth ends it: (move, outcome) for the truth and the
    first (move, outcome) at which the learned rules would have ended it."""
    board = truth.new_board()
    player = YELLOW
    learned_end: tuple[int, int | None] | None = None
    move = 0
    while True:
        board.drop(rng.choice(board.legal_moves()), player)
        move += 1
        t = truth.outcome_after_move(board, incremental=False)
        l_out = learned.outcome_after_move(board, incremental=False)
        if learned_end is None and l_out is not None:
            learned_end = (move, l_out)
        if t is not None:
            return (move, t), learned_end or (move, None)
        player = other(player)
