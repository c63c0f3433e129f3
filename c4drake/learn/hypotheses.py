"""The version space of win-condition hypotheses for one demonstration.

A hypothesis says which demonstrated cells matter and what each needs, where
the pattern may be placed, and who wins by it. It is split in two factors so
that it can be kept exactly and evaluated fast:

* **H1** (explicit): ``S`` -- a bitmask over the demonstrated chips (the chips of
  the player whose pattern it is = ``own`` cells, the opponent's = ``other`` cells), with at least one own
  cell; ``T`` -- the translation class (only where shown, along its row, along
  its column, anywhere); ``W`` -- who it is about (only the demonstrated player, or both). All
  ``2^n x 4 x 2`` hypotheses are held in numpy arrays of mismatch counts (how
  many answers each contradicts), so a noisy answer can be outvoted later.
* **E** (group testing): which empty cells near the demonstrated chips must
  stay empty. Only questions whose answer is a clean group test for every
  remaining H1 hypothesis touch this factor (see :mod:`~c4drake.learn.empties`).

A board is evaluated under every H1 hypothesis at once: for every offset
``t`` the set ``M_t`` of demonstrated cells whose shifted cell holds what they
need is a bitmask, and ``S`` matches at ``t`` iff ``S & ~M_t == 0``.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np

from c4drake.game.board import Board, other

SHOWN, ROW, COLUMN, ANY = 0, 1, 2, 3
T_NAMES = ("only where shown", "along its row", "along its column", "anywhere")
ONLY, BOTH = 0, 1
PRIOR_OWN, PRIOR_OTHER = 0.9, 0.05
PRIOR_T = (0.067, 0.067, 0.067, 0.8)
PRIOR_W = (0.15, 0.85)
PRIOR_EMPTY = 0.03
# generality order: higher = more boards are wins
T_GENERALITY = (0, 1, 1, 2)

Cell = tuple[int, int]


@dataclass
class Evaluation:
    """Answers of every H1 hypothesis about one board: ``yes[T, W, S]``.

    ``low``: with only the required empty cells; ``high``: with every empty
    cell not yet ruled out. They agree exactly when the answer does not depend
    on the unresolved empty cells.
    """

    low: np.ndarray
    high: np.ndarray


# the most demonstrated chips a version space holds: it keeps a count for every subset of them (2^n)
MAX_CHIPS = 18


class VersionSpace:
    """Explicit H1 factor: mismatch counts over (T, W, S)."""

    def __init__(self, own: list[Cell], others: list[Cell], rows: int, columns: int, subject: int = 1,
                 fix_own: bool = False, fix_other: bool = False, fix_shown: bool = False,
                 fix_colour: bool = False) -> None:
        self.own, self.others = list(own), list(others)
        self.subject = subject  # the player whose pattern the demonstration shows
        self.cells = self.own + self.others
        self.n = len(self.cells)
        if self.n > MAX_CHIPS:
            raise ValueError(f"the demonstration has {self.n} chips; I can learn from at most {MAX_CHIPS}")
        self.rows, self.columns = rows, columns
        self.n_own = len(self.own)
        self.own_mask = (1 << self.n_own) - 1
        self.full = (1 << self.n) - 1
        self.S = np.arange(1 << self.n, dtype=np.int64)
        allowed = np.zeros((4, 2, 1 << self.n), dtype=bool)
        ok = (self.S & self.own_mask) != 0
        if fix_own:
            ok &= (self.S & self.own_mask) == self.own_mask
        if fix_other:
            ok &= (self.S & ~self.own_mask & self.full) == (self.full & ~self.own_mask)
        allowed[:, :, :] = ok
        if fix_shown:
            allowed[1:] = False
        if fix_colour:
            allowed[:, BOTH] = False
        self.allowed = allowed
        self.miss = np.zeros(allowed.shape, dtype=np.int16)
        # index arrays that read every shifted copy of the demonstrated cells at once
        self._k_rows = 1 + np.arange(2 * rows - 1)[None, :, None]
        self._k_cols = 1 + np.arange(2 * columns - 1)[None, None, :]
        self._shifted = ((np.array([r for r, _ in self.cells])[:, None, None] + self._k_rows) * 3 * columns
                         + np.array([c for _, c in self.cells])[:, None, None] + self._k_cols)
        own_cell = (np.arange(self.n) < self.n_own)[:, None, None]
        self._wants = {p: np.where(own_cell, p, other(p)).astype(np.int8) for p in (1, 2)}
        self._bit_weight = (np.int64(1) << np.arange(self.n, dtype=np.int64))[:, None, None]
        self._alive_key: bytes | None = None
        self._alive = self._alive_s = np.zeros(0)
        # answers of the hypotheses to boards seen before, bounded to about 64 MB
        self._answers: dict[tuple, tuple[np.ndarray, ...]] = {}
        self._answers_cap = max(16, min(4096, (64 << 20) // (16 << self.n)))
        self.popcount = np.array([bin(int(s)).count("1") for s in self.S], dtype=np.int16)
        # prior plausibility, used only to choose questions (never to decide):
        # the demonstrated player's chips usually matter, the opponent's are usually supports,
        # patterns usually go anywhere and both colours usually win (or lose) by them
        ny_in = self.popcount[self.S & self.own_mask]
        nr_in = self.popcount[self.S & ~self.own_mask & self.full]
        nr = self.n - self.n_own
        log_s = (ny_in * np.log(PRIOR_OWN) + (self.n_own - ny_in) * np.log(1 - PRIOR_OWN)
                 + nr_in * np.log(PRIOR_OTHER) + (nr - nr_in) * np.log(1 - PRIOR_OTHER))
        w = np.exp(log_s - log_s.max())
        self.weight = (np.array(PRIOR_T)[:, None, None] * np.array(PRIOR_W)[None, :, None] * w[None, None, :])

    def scratch(self) -> VersionSpace:
        """The same hypotheses with no answer counted yet, sharing the remembered evaluations:
        for reading the answers again another way (what one answer changed would make of them)."""
        other = copy.copy(self)
        other.miss = np.zeros_like(self.miss)
        other._alive_key = None
        return other

    def mass(self, mask: np.ndarray) -> float:
        return float(self.weight[mask].sum())

    # -- state ----------------------------------------------------------------
    @property
    def alive(self) -> np.ndarray:
        """The hypotheses with the fewest mismatches (read-only)."""
        self._refresh()
        return self._alive

    def _refresh(self) -> None:
        """Recompute the alive hypotheses only when ``miss`` changed: the learner reads
        them many times per question."""
        key = self.miss.tobytes()
        if key != self._alive_key:
            m = np.where(self.allowed, self.miss, np.iinfo(np.int16).max)
            alive = self.allowed & (m == m.min())
            alive.flags.writeable = False
            self._alive, self._alive_key = alive, key
            self._alive_s = self.S[np.nonzero(alive.any(axis=(0, 1)))[0]]

    def min_miss(self) -> int:
        return int(self.miss[self.allowed].min())

    def size(self) -> int:
        return int(self.alive.sum())

    def record(self, answers: np.ndarray, yes: bool) -> None:
        """Count the answer against every hypothesis that predicted otherwise."""
        self.miss += (answers != yes)

    def unrecord(self, answers: np.ndarray, yes: bool) -> None:
        self.miss -= (answers != yes)

    def pick(self, general: bool) -> tuple[int, int, int]:
        """(T, W, S) of the most specific (or, for guessing answers, the most plausible
        general) alive hypothesis: general = widest placement and players, all own
        chips, fewest other chips."""
        t_idx, w_idx, s_idx = np.nonzero(self.alive)
        s = self.S[s_idx]
        ycount = self.popcount[s & self.own_mask]
        rcount = self.popcount[s & ~self.own_mask & self.full]
        tg = np.array(T_GENERALITY)[t_idx]
        if general:  # np.lexsort: the last key is the primary one
            key = np.lexsort((s, t_idx, rcount, -ycount, -w_idx, -tg))
        else:
            key = np.lexsort((s, t_idx, w_idx, tg, -(ycount + rcount)))
        i = key[0]
        return int(t_idx[i]), int(w_idx[i]), int(s_idx[i])

    def bit_status(self, i: int) -> str:
        """'in', 'out' or 'open' for demonstrated chip ``i`` over alive hypotheses."""
        self._refresh()
        inside = (self._alive_s >> i) & 1
        if inside.all():
            return "in"
        if not inside.any():
            return "out"
        return "open"

    def open_parts(self) -> dict[str, bool]:
        a = self.alive
        return {"T": int(a.any(axis=(1, 2)).sum()) > 1, "W": int(a.any(axis=(0, 2)).sum()) > 1}

    # -- evaluation ---------------------------------------------------------------
    def _match_masks(self, board: Board | np.ndarray, player: int, empty: list[Cell]) -> np.ndarray:
        """``M[dr + rows - 1, dc + cols - 1]``: bitmask of demonstrated chips whose cell shifted
        by (dr, dc) holds what they need, 0 where a cell of ``empty`` is off the board or filled.
        ``board`` may be a grid in which other values than 0/1/2 mark cells not yet known."""
        rows, cols = self.rows, self.columns
        g = board.grid if isinstance(board, Board) else board

        padded = np.full((3 * rows, 3 * cols), -1, dtype=np.int8)  # -1: off the board
        padded[rows:2 * rows, cols:2 * cols] = g
        # match[i, dr + rows - 1, dc + cols - 1]: demonstrated chip i moved by (dr, dc) finds what it needs
        match = padded.ravel()[self._shifted] == self._wants[player]
        M = (match * self._bit_weight).sum(axis=0)
        if empty:
            er = np.array([r for r, _ in empty])[:, None, None]
            ec = np.array([c for _, c in empty])[:, None, None]
            ok = (padded[er + self._k_rows, ec + self._k_cols] == 0).all(axis=0)
            M = np.where(ok, M, 0)
        return M

    def offsets_matching(self, board: Board, player: int, s: int, empty: list[Cell]) -> set[tuple[int, int]]:
        """The offsets (from the demonstration's placement) at which the chips ``s`` hold what
        they need for ``player`` on ``board``, with the cells ``empty`` empty."""
        return self.offsets_matching_each(board, player, [s], empty)[0]

    def offsets_matching_each(self, board: Board, player: int, sets: list[int],
                              empty: list[Cell]) -> list[set[tuple[int, int]]]:
        """``offsets_matching`` for each chip set of ``sets``, the board read once for all."""
        M = self._match_masks(board, player, empty)
        out = []
        for s in sets:
            ii, jj = np.nonzero((int(s) & ~M) == 0)
            out.append({(int(i) - (self.rows - 1), int(j) - (self.columns - 1)) for i, j in zip(ii, jj)})
        return out

    def _subsets_of_any(self, masks: np.ndarray) -> np.ndarray:
        """[S]: whether chip set S is a subset of one of ``masks`` (those holding an own chip): the
        masks marked, then every bit taken away in turn (n passes over 2^n, whatever the masks)."""
        y = np.zeros(self.S.shape, dtype=bool)
        y[masks[(masks & self.own_mask) != 0]] = True  # S[i] == i
        for b in range(self.n):
            halves = y.reshape(-1, 2, 1 << b)  # [:, 1, :] holds bit b, [:, 0, :] the same sets without it
            halves[:, 0, :] |= halves[:, 1, :]
        return y

    def _remember(self, key: tuple, arrays: tuple[np.ndarray, ...]) -> tuple[np.ndarray, ...]:
        """Keep read-only answers for ``key``: questions are re-planned, and earlier answers
        re-read, after every answer, mostly on the same boards."""
        if len(self._answers) >= self._answers_cap:
            self._answers.clear()
        for a in arrays:
            a.flags.writeable = False
        self._answers[key] = arrays
        return arrays

    def evaluate_at(self, board: Board, player: int, empty: list[Cell], at: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
        """For a board showing the pattern moved by ``at``: (answer[T, W, S] counting only
        that placement, spurious[T, S]: the chips match at another offset class T allows)."""
        key = ("at", board.grid.tobytes(), player, tuple(empty), at)
        if key not in self._answers:
            self._remember(key, self._evaluate_at(board, player, empty, at))
        ans, spurious = self._answers[key]
        return ans, spurious

    def _evaluate_at(self, board: Board, player: int, empty: list[Cell], at: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
        M = self._match_masks(board, player, empty)
        i, j = at[0] + self.rows - 1, at[1] + self.columns - 1
        if not (0 <= i < M.shape[0] and 0 <= j < M.shape[1]):
            raise ValueError(f"offset {at} is off the board")
        here = self._subsets_of_any(M[i:i + 1, j:j + 1])
        rest = M.copy()
        rest[i, j] = 0
        o_r, o_c = self.rows - 1, self.columns - 1
        # spurious[T, S]: the chips also match at another offset that class T allows
        spurious = np.stack([self._subsets_of_any(rest[o_r:o_r + 1, o_c:o_c + 1]),
                             self._subsets_of_any(rest[o_r:o_r + 1, :]),
                             self._subsets_of_any(rest[:, o_c:o_c + 1]),
                             self._subsets_of_any(rest)])
        in_class = np.array([at == (0, 0), at[0] == 0, at[1] == 0, True])
        yes_t = in_class[:, None] & here[None, :]
        ans = np.zeros((4, 2, len(self.S)), dtype=bool)
        ans[:, BOTH] = yes_t
        if player == self.subject:
            ans[:, ONLY] = yes_t
        return ans, spurious

    def other_matches(self, board: Board | np.ndarray, player: int, empty: list[Cell],
                      at: tuple[int, int]) -> list[np.ndarray]:
        """Per placement class T, the distinct match masks (holding an own chip) at the
        offsets T allows other than ``at``: ``evaluate_at``'s spurious[T, S] is "S is a
        subset of one of them". Kept small, so a board's can be remembered and tested
        against each round's alive hypotheses cheaply (see ``spoiled``). On a grid with
        unknown cells (see ``_match_masks``) these are the matches every completion has."""
        M = self._match_masks(board, player, empty)
        i, j = at[0] + self.rows - 1, at[1] + self.columns - 1
        if not (0 <= i < M.shape[0] and 0 <= j < M.shape[1]):
            raise ValueError(f"offset {at} is off the board")
        M[i, j] = 0
        o_r, o_c = self.rows - 1, self.columns - 1
        out = []
        for region in (M[o_r, o_c:o_c + 1], M[o_r, :], M[:, o_c], M.ravel()):
            out.append(np.unique(region[(region & self.own_mask) != 0]))
        return out

    def alive_sets(self) -> list[np.ndarray]:
        """Per placement class T, the chip sets S of the alive hypotheses (either winners)."""
        alive = self.alive.any(axis=1)
        return [self.S[alive[t]] for t in range(alive.shape[0])]

    @staticmethod
    def spoiled(matches: list[np.ndarray], alive_sets: list[np.ndarray]) -> bool:
        """True when some alive hypothesis also matches elsewhere: ``(spurious & alive).any()``."""
        for masks, sets in zip(matches, alive_sets):
            if len(masks) and len(sets) and ((sets[:, None] & ~masks[None, :]) == 0).any():
                return True
        return False

    def evaluate(self, board: Board, player: int, empty_low: list[Cell], empty_high: list[Cell]) -> Evaluation:
        """Every hypothesis's answer to "is ``board`` a win for ``player``?" (any placement)."""
        key = ("any", board.grid.tobytes(), player, tuple(empty_low), tuple(empty_high))
        if key not in self._answers:
            self._remember(key, self._evaluate(board, player, empty_low, empty_high))
        low, high = self._answers[key]
        return Evaluation(low, high)

    def _evaluate(self, board: Board, player: int, empty_low: list[Cell],
                  empty_high: list[Cell]) -> tuple[np.ndarray, np.ndarray]:
        o_r, o_c = self.rows - 1, self.columns - 1
        out = []
        for empty in (empty_low, list(empty_low) + list(empty_high)):
            M = self._match_masks(board, player, empty)
            origin = self._subsets_of_any(M[o_r:o_r + 1, o_c:o_c + 1])
            row, col, rest = M.copy(), M.copy(), M.copy()
            row[:, :] = 0
            row[o_r, :] = M[o_r, :]
            col[:, :] = 0
            col[:, o_c] = M[:, o_c]
            yes_t = np.stack([origin, origin | self._subsets_of_any(row), origin | self._subsets_of_any(col),
                              self._subsets_of_any(rest)])
            ans = np.zeros((4, 2, len(self.S)), dtype=bool)
            ans[:, BOTH] = yes_t
            if player == self.subject:
                ans[:, ONLY] = yes_t
            out.append(ans)
        return out[0], out[1]
