"""Where a pattern counts: sets of rows times sets of columns, learned when the simple readings fail.

The version space (:mod:`~c4drake.learn.hypotheses`) knows four readings of
where a pattern may be placed: only where shown, along its row, along its
column, anywhere. House rules often say more ("only in the three middle
columns", "anywhere but the bottom row", "in the two leftmost or the two
rightmost columns"). A *place* here is a set of rows times a set of columns for
the pattern's anchor, each set a union of at most two contiguous ranges; the
four readings are the simplest of them. Offsets are counted from the
demonstration's placement, so (0, 0) is always allowed, and span every chip
set's: a pattern shown on red chips can stand one row lower without them.

Answers given while only the four readings were known may have been read
wrongly (a "no" that came from the place may have been blamed on a chip), so
the place space holds pairs: which demonstrated chips matter (the chip sets
still nearly consistent with the answers) and the place, weighted by how
plausible the chips are and how simple the place is (simplest first). Every
answer is evidence for both; the simplest pair the answers allow is the
reading.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

Offset = tuple[int, int]
# prior weight of a place by how many ranges its row set and its column set need beyond the
# simplest readings (all values, or the demonstration's own): simplest first
COMPLEXITY_WEIGHT = (1.0, 0.03, 0.001)


def range_sets(values: range) -> list[frozenset[int]]:
    """Every subset of ``values`` that contains 0 and is a union of at most two contiguous
    ranges (one value, a range, all, all but a range, the two ends ...)."""
    vals = list(values)
    n = len(vals)
    out: set[frozenset[int]] = set()
    for a in range(n):
        for b in range(a, n):
            one = frozenset(vals[a:b + 1])
            out.add(one)
            for c in range(b + 2, n):
                for d in range(c, n):
                    out.add(one | frozenset(vals[c:d + 1]))
    return sorted((s for s in out if 0 in s), key=lambda s: (len(s), sorted(s)))


def complexity(s: frozenset[int], values: range) -> int:
    """0 for all values or the demonstration's own, else the number of ranges (1 or 2)."""
    if s == frozenset(values) or s == frozenset({0}):
        return 0
    ordered = sorted(s)
    return 1 + sum(1 for a, b in zip(ordered, ordered[1:]) if b != a + 1)


@dataclass(frozen=True)
class Place:
    """Rows and columns (as offsets from the demonstration's placement) the anchor may take."""

    rows: frozenset[int]
    columns: frozenset[int]

    def allows(self, offset: Offset) -> bool:
        return offset[0] in self.rows and offset[1] in self.columns

    @property
    def size(self) -> int:
        return len(self.rows) * len(self.columns)


class PlaceSpace:
    """Pairs (chip set, place) for a pattern whose placements keep it on the board at offsets
    ``row_offsets`` x ``column_offsets``, with mismatch counts against the answers.

    ``chip_sets`` are the candidate sets of demonstrated chips that matter (bitmasks, as in
    the version space) with their prior weights; a board's evidence is, for each chip set, the
    offsets at which it stands on the board (the board's own question, asked of each set).
    """

    def __init__(self, row_offsets: range, column_offsets: range, chip_sets: list[int],
                 chip_weights: list[float], fits: list[tuple[range, range]] | None = None) -> None:
        """``fits``: the offsets at which each chip set stays on the board (default: all)."""
        self.row_offsets, self.column_offsets = row_offsets, column_offsets
        self.fits = fits or [(row_offsets, column_offsets)] * len(chip_sets)
        rows, cols = range_sets(row_offsets), range_sets(column_offsets)
        self.places = [Place(r, c) for r in rows for c in cols]
        self.sizes = np.array([p.size for p in self.places])
        self.offsets = [(r, c) for r in row_offsets for c in column_offsets]
        self.index = {o: i for i, o in enumerate(self.offsets)}
        # allows[p, o]: place p allows offset o (its row set has o's row, its column set o's column)
        in_rows = np.array([[r in s for r in row_offsets] for s in rows], dtype=bool)
        in_cols = np.array([[c in s for c in column_offsets] for s in cols], dtype=bool)
        self.allows = (in_rows[:, None, :, None] & in_cols[None, :, None, :]).reshape(len(self.places), len(self.offsets))
        row_weight = np.array([COMPLEXITY_WEIGHT[min(2, complexity(r, row_offsets))] for r in rows])
        column_weight = np.array([COMPLEXITY_WEIGHT[min(2, complexity(c, column_offsets))] for c in cols])
        place_weight = np.outer(row_weight, column_weight).ravel()  # in the order of ``places``
        self.chip_sets = list(chip_sets)
        self.weight = np.array(chip_weights)[:, None] * place_weight[None, :]
        self.miss = np.zeros(self.weight.shape, dtype=np.int32)
        self._reading: tuple[int, Place] | None = None  # reading()'s answer until the next record
        self._alive: np.ndarray | None = None  # alive's, likewise
        self.seen: set[Offset] = {(0, 0)}  # placements a board has shown, the demonstration's first

    def _allowing(self, found: list[set[Offset]]) -> np.ndarray:
        """[s, p]: whether place p allows an offset where chip set s stands (``found[s]``)."""
        out = np.zeros(self.weight.shape, dtype=bool)
        rows: dict[frozenset[Offset], np.ndarray] = {}  # chip sets often stand at the same offsets
        for k, offsets in enumerate(found):
            key = frozenset(o for o in offsets if o in self.index)
            if key:
                if key not in rows:
                    rows[key] = self.allows[:, [self.index[o] for o in key]].any(axis=1)
                out[k] = rows[key]
        return out

    def record(self, found: list[set[Offset]], yes: bool, shown: set[Offset]) -> None:
        """A board was (``yes``) or was not a win; ``found[s]``: the offsets at which chip set s
        stands on it; ``shown``: where it shows the pattern as the robot reads it now."""
        self.seen |= shown
        self.miss += (self._allowing(found) != yes)
        self._reading = self._alive = None

    @property
    def alive(self) -> np.ndarray:
        """[s, p]: the pairs with the fewest mismatches (read-only)."""
        if self._alive is None:
            self._alive = self.miss == self.miss.min()
            self._alive.flags.writeable = False
        return self._alive

    def reading(self) -> tuple[int, Place]:
        """The chip set and place with the fewest mismatches: the most plausible, then the
        simplest, then the one that allows fewest placements."""
        if self._reading is None:
            alive = self.alive
            heaviest = alive & (self.weight == self.weight[alive].max())
            # the first (chip set, then place order) of the smallest of the heaviest
            k, p = divmod(int(np.argmin(np.where(heaviest, self.sizes[None, :], np.iinfo(np.int64).max))),
                          len(self.places))
            self._reading = self.chip_sets[k], self.places[p]
        return self._reading

    def settled(self) -> bool:
        """Whether every pair still standing has the same chips and allows the same placements of
        them (offsets where those chips would leave the board do not count)."""
        ks, ps = np.nonzero(self.alive)
        if len(set(ks)) != 1:
            return False
        rows, cols = (frozenset(r) for r in self.fits[ks[0]])
        return len({(self.places[p].rows & rows, self.places[p].columns & cols) for p in ps}) == 1

    def splits_at_each_offset(self, standing: np.ndarray) -> np.ndarray:
        """``split`` of a board that shows, at one offset and nowhere else, the pattern of the chip
        sets ``standing`` marks (a bool per chip set): one figure per offset of ``offsets``."""
        alive = self.alive
        total = float(self.weight[alive].sum())
        per_place = np.where(alive & standing[:, None], self.weight, 0.0).sum(axis=0)
        yes = per_place @ self.allows
        return np.minimum(yes, total - yes) / total

    def split(self, found: list[set[Offset]]) -> float:
        """How evenly (by weight, 0 to 0.5) a board on which chip set s stands at ``found[s]``
        splits the pairs still standing between a "yes" and a "no"."""
        alive = self.alive
        total = float(self.weight[alive].sum())
        yes = float(self.weight[alive & self._allowing(found)].sum())
        return min(yes, total - yes) / total
