"""Delayed take-even's search, compiled with the kernel (see :mod:`c4drake.search.delayed`).

The loser's moves are searched in full, the winner's are the answers into
columns of odd height (on top of the loser's move first), plus, while it has
free moves left, any other column; every position where all columns are even
with the loser to move is decided by :func:`kernel_base.take_even_bound`.
The pure-Python search it replaces spent about 17 microseconds a position;
this one is the same search over the kernel's bit masks, with what it proved
kept in a table of its own (``memo``: two words a slot, the position's key
and ``flags << 2 | 2 | lost``), which outlives the call: a game's later
moves find what its earlier ones proved.
"""
from __future__ import annotations

from c4drake.search.kernel_base import companion

_base = companion(__name__, "kernel_base")
jit, now, CHECK_EVERY, move_outcome = _base.jit, _base.now, _base.CHECK_EVERY, _base.move_outcome
take_even_bound, slot_index = _base.take_even_bound, _base.slot_index
G_ROWS, G_COLS, G_CELLS, G_BOTTOM = _base.G_ROWS, _base.G_COLS, _base.G_CELLS, _base.G_BOTTOM

LOST, NOT_LOST, OUT_OF_TIME, UNKNOWN = 1, 0, -1, -2


@jit
def _slot(T, memo, lose, win, loser, loser_moves, free):
    """The position's key, its slot's index in ``memo`` (a power of two of slot pairs), and
    the flags stored beside the key: which side loses, whether it is to move, free moves left."""
    flags = loser | (loser_moves << 1) | (free << 2)
    key = lose + (lose | win) + T.geo[G_BOTTOM]
    return key, 2 * slot_index(key ^ (flags << 58), (len(memo) >> 1) - 1), flags


@jit
def known(T, memo, lose, win, loser, loser_moves, free):
    """What the table holds of the position (chips ``lose`` of the loser, ``win`` of the
    other side): LOST, NOT_LOST, or UNKNOWN."""
    key, i, flags = _slot(T, memo, lose, win, loser, loser_moves, free)
    if memo[i] == key and (memo[i + 1] >> 1) == (flags << 1) | 1:
        return memo[i + 1] & 1
    return UNKNOWN


@jit
def _remember(T, memo, lose, win, loser, loser_moves, free, lost):
    key, i, flags = _slot(T, memo, lose, win, loser, loser_moves, free)
    memo[i] = key
    memo[i + 1] = (flags << 2) | 2 | lost
    return lost


@jit
def _answers(hts, rows, last, free):
    """The winner's answers in the order they are tried, a column each 4 bits (low first),
    and how many: odd columns (on top of ``last`` first), then, with free moves, even ones."""
    out = 0
    count = 0
    for group in range(4 if free > 0 else 2):
        for c in range(len(hts)):
            if hts[c] >= rows or (hts[c] % 2 == 0) != (group >= 2) or (c == last) != (group % 2 == 0):
                continue
            out |= c << (4 * count)
            count += 1
    return out, count


@jit
def parity_loss(T, memo, cnt, ctrl, lose, win, loser, loser_moves, hts, n, last, free):
    """LOST when the loser (chips ``lose``; ``loser_moves``: 1 if it is to move) is proved
    lost by delayed take-even with ``free`` moves of the winner's choice left, NOT_LOST when
    not, OUT_OF_TIME when ``ctrl[0]`` (the deadline) came first (``cnt[1]`` is set then;
    ``cnt[0]`` counts positions). ``hts`` holds the column heights (mutated and restored),
    ``n`` the chip count, ``last`` the column last played (-1: none). The recursive calls pass
    no literal where the caller passes a variable: numba's cache loads a recursive function
    whose call casts an argument as a crash (numba issue 6713)."""
    seen = known(T, memo, lose, win, loser, loser_moves, free)
    if seen != UNKNOWN:
        return seen
    cnt[0] += 1
    if (cnt[0] & CHECK_EVERY) == 0 and now() > ctrl[0]:
        cnt[1] = 1
    if cnt[1] != 0:
        return OUT_OF_TIME
    R = T.geo[G_ROWS]
    even = True
    for c in range(len(hts)):
        if hts[c] % 2 == 1:
            even = False
    if loser_moves == 1:
        if even:
            lost = take_even_bound(T, lose, win, loser) == -1
            if lost or free == 0:  # take-even decides, unless a free move may still do better
                return _remember(T, memo, lose, win, loser, 1, free, 1 if lost else 0)
        result = LOST
        for c in range(len(hts)):
            if hts[c] >= R:
                continue
            b = c * (R + 1) + hts[c]
            nl = lose | (1 << b)
            outcome = move_outcome(T, loser, nl, win, b)
            if outcome != 0:
                r = LOST if outcome < 0 else NOT_LOST
            elif n + 1 >= T.geo[G_CELLS]:
                r = NOT_LOST  # a draw
            else:
                hts[c] += 1
                r = parity_loss(T, memo, cnt, ctrl, nl, win, loser, loser_moves - 1, hts, n + 1, c, free)
                hts[c] -= 1
            if r == OUT_OF_TIME:
                return r
            if r == NOT_LOST:
                result = NOT_LOST
                break
        return _remember(T, memo, lose, win, loser, 1, free, result)
    result = NOT_LOST
    # an answer that wins without the free moves is found at the cost of the smaller tree
    for spend in range(2 if free > 0 else 1):
        order, count = _answers(hts, R, last, free if spend == 1 else 0)
        for k in range(count):
            c = (order >> (4 * k)) & 15
            b = c * (R + 1) + hts[c]
            nw = win | (1 << b)
            outcome = move_outcome(T, 1 - loser, nw, lose, b)
            if outcome != 0:
                r = LOST if outcome > 0 else NOT_LOST
            elif n + 1 >= T.geo[G_CELLS]:
                r = NOT_LOST
            else:
                left = 0 if spend == 0 else (free - 1 if hts[c] % 2 == 0 else free)
                hts[c] += 1
                r = parity_loss(T, memo, cnt, ctrl, lose, nw, loser, loser_moves + 1, hts, n + 1, c, left)
                hts[c] -= 1
            if r == OUT_OF_TIME:
                return r
            if r == LOST:
                return _remember(T, memo, lose, win, loser, 0, free, LOST)
    return _remember(T, memo, lose, win, loser, 0, free, result)
