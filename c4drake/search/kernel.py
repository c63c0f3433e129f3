"""The inner game-tree search, written once for two back ends.

Loaded normally, every function is compiled by numba (``cache=True``), which
makes exact solving of mid-game positions practical. The engine loads this
same file a second time under the name ``c4drake.search.kernel_pure``: then
nothing is compiled and the code runs on plain Python ints, so boards whose
bit layout does not fit a signed 64-bit word still work, only slower. That is
why the code below uses nothing but indexing, integer arithmetic and calls to
its own functions: it must mean the same thing in both worlds.

Bit layout as in :mod:`c4drake.game.rules`: bit ``c * (rows + 1) + r``.

Scores are from the side to move. A win at absolute chip count ``t`` (the
number of chips on the board once the game is over) scores
``SCALE * (cells + 1 - t)``; a loss is the negation; a draw 0. Heuristic
leaf values stay strictly inside ``(-SCALE, SCALE)``, so every exact score
outranks every guess, and because ``t`` is absolute a score means the same
at whatever depth it is stored or read.
"""
from __future__ import annotations

import os
import time
from collections import namedtuple

PURE = __name__.endswith("_pure") or os.environ.get("C4DRAKE_NO_JIT") == "1"
if not PURE:
    try:
        import numba
    except ImportError:  # no accelerator: run the same code as plain Python
        PURE = True


def jit(func):
    """Compile with numba unless this copy of the module is the pure one."""
    return func if PURE else numba.njit(cache=True)(func)


SCALE = 65536
EXACT_DEPTH = 1000  # "searched to the end": satisfies every depth request
LOWER, UPPER, EXACT = 1, 2, 3
CHECK_EVERY = 1023  # nodes between clock reads (mask)

# Compiled rule set. All int64 arrays (lists of ints in the pure copy).
#   own/oth/emp: masks per placement, player 0 (yellow) first, then player 1
#   pl_lo: [0, n_yellow, n_yellow + n_red] placement index bounds
#   size: own + other cell count per placement
#   weight: evaluation weights: [0..4] a live placement missing that many cells (2+),
#           then a threat cell on the owner's row parity, one off it, a threat
#           above one of the opponent's in its column, and "the side to move can win now"
#   parity: per player, the cells of the rows alternating play leaves to it
#   own_ptr/own_idx: CSR, key p*B + bit -> placements of p with an own cell there
#   oth_ptr/oth_idx: same for "other" cells
#   geo: [rows, columns, B (bits), cells, has_other, has_empty, bottom_all]
#   order: columns, centre first
Tables = namedtuple("Tables", "own oth emp pl_lo size weight parity own_ptr own_idx oth_ptr oth_idx geo order")
# Transposition table: one int64 array, two words per entry, [key, packed] with
# packed = (value + VAL_OFFSET) << 21 | depth << 10 | (move + 1) << 2 | flag, so a
# probe touches one cache line (five separate arrays cost five misses a node).
TT = namedtuple("TT", "slots")
VAL_OFFSET = 1 << 31

if PURE:
    def now():
        return time.perf_counter()
else:
    @numba.njit(cache=True)
    def now():
        with numba.objmode(t="float64"):
            t = time.perf_counter()
        return t


@jit
def popcount(x):
    n = 0
    while x:
        x &= x - 1
        n += 1
    return n


@jit
def _any_placement_holds(T, ptr, idx, key, mine, theirs):
    """Does any placement listed in ``idx[ptr[key]:ptr[key + 1]]`` hold for ``mine``?"""
    occ = mine | theirs
    for k in range(ptr[key], ptr[key + 1]):
        i = idx[k]
        o = T.own[i]
        t = T.oth[i]
        if (mine & o) == o and (theirs & t) == t and (occ & T.emp[i]) == 0:
            return True
    return False


@jit
def wins_own(T, p, mine, theirs, b):
    """Does p (chips ``mine``) satisfy a placement with an own cell at bit b?"""
    return _any_placement_holds(T, T.own_ptr, T.own_idx, p * T.geo[2] + b, mine, theirs)


@jit
def wins_other(T, p, mine, theirs, b):
    """Does p satisfy a placement with an "other" cell at bit b (the opponent just played there)?"""
    return _any_placement_holds(T, T.oth_ptr, T.oth_idx, p * T.geo[2] + b, mine, theirs)


@jit
def threats(T, p, mine, theirs):
    """Empty cells where p, playing there now, would complete one of its placements."""
    occ = mine | theirs
    out = 0
    for i in range(T.pl_lo[p], T.pl_lo[p + 1]):
        o = T.own[i]
        t = T.oth[i]
        if (o & theirs) != 0 or (theirs & t) != t or (occ & T.emp[i]) != 0:
            continue
        need = o & ~mine
        if need != 0 and (need & (need - 1)) == 0:
            out |= need
    return out


@jit
def evaluate(T, mine, theirs, p):
    """Heuristic for the side to move: its live placements minus the opponent's,
    each weighted by how few cells it still misses.

    A placement one chip short is a threat on its missing cell, counted once per
    cell however many placements share it. Threats are what decides a filled-up
    board (zugzwang): with alternating play the first player ends up with the
    cells of odd rows counted from 1, the second with the even ones, so a threat
    on its own parity is worth far more. A threat above one of the opponent's
    in the same column mostly never comes into play (the lower one is reached
    first), and one the side to move can complete now is a win next ply.
    """
    occ = mine | theirs
    W = T.weight
    cells_count = W[5] != 0 or W[6] != 0  # else a threat is just a placement missing one
    s = 0
    thr0 = 0
    thr1 = 0
    for side in range(2):
        q = p if side == 0 else 1 - p
        a = mine if side == 0 else theirs
        z = theirs if side == 0 else mine
        acc = 0
        thr = 0
        for i in range(T.pl_lo[q], T.pl_lo[q + 1]):
            o = T.own[i]
            t = T.oth[i]
            if (o & z) != 0 or (t & a) != 0 or (occ & T.emp[i]) != 0:
                continue
            missing = T.size[i] - popcount(o & a) - popcount(t & z)
            if missing <= 1:
                need = o & ~a
                if cells_count and missing == 1 and (t & z) == t and need != 0:
                    thr |= need
                    continue
                missing = 1
            if missing < 5:
                acc += W[missing]
        if side == 0:
            thr0 = thr
            s += acc
        else:
            thr1 = thr
            s -= acc
    cells_mask = T.parity[0] | T.parity[1]
    playable = (occ + T.geo[6]) & cells_mask  # the lowest empty cell of each column
    for side in range(2):
        q = p if side == 0 else 1 - p
        thr = thr0 if side == 0 else thr1
        above = ((thr1 if side == 0 else thr0) << 1) & cells_mask
        for r in range(T.geo[0]):  # every cell above one of the opponent's threats
            above = above | ((above << 1) & cells_mask)
        dead = thr & above
        live = thr & ~dead
        good = live & T.parity[q]
        v = W[5] * popcount(good) + W[6] * popcount(live & ~good) + W[7] * popcount(dead)
        if side == 0:
            if (thr & playable) != 0:
                v += W[8]
            s += v
        else:
            s -= v
    if s >= SCALE:
        s = SCALE - 1
    if s <= -SCALE:
        s = 1 - SCALE
    return s


@jit
def tt_index(key, size_mask):
    h = key ^ (key >> 17) ^ (key >> 31) ^ (key >> 43)
    return h & size_mask


@jit
def negamax(T, tt, cnt, ctrl, buf, mine, theirs, p, hts, n, alpha, beta, depth, use_tt):
    """Alpha-beta value of the position for p (chips ``mine``) to move.

    ``hts`` holds column heights (mutated and restored), ``n`` the chip count,
    ``depth`` the plies left before heuristic leaves. ``cnt`` = [nodes, aborted,
    horizon reached]; ``ctrl`` = [deadline]. On abort returns 0 and sets cnt[1].
    """
    thr_mine = 0
    thr_theirs = 0
    if T.geo[4] == 0 and T.geo[5] == 0:
        thr_mine = threats(T, p, mine, theirs)
        thr_theirs = threats(T, 1 - p, theirs, mine)
    return _negamax(T, tt, cnt, ctrl, buf, mine, theirs, thr_mine, thr_theirs, p, hts, n, alpha, beta, depth,
                    use_tt)


@jit
def _negamax(T, tt, cnt, ctrl, buf, mine, theirs, thr_mine, thr_theirs, p, hts, n, alpha, beta, depth, use_tt):
    """:func:`negamax` with both sides' threat cells carried down the tree.

    Only for rule sets of own cells alone ("simple"; otherwise the maps are 0
    and unused): there a move at b can only end the opponent's threat on b
    itself, and only adds threats of the mover through b, so each child's maps
    cost one pass over the placements through b instead of a pass over all.
    """
    cnt[0] += 1
    if (cnt[0] & CHECK_EVERY) == 0 and now() > ctrl[0]:
        cnt[1] = 1
    if cnt[1] != 0:
        return 0
    R = T.geo[0]
    C = T.geo[1]
    cells = T.geo[3]
    has_other = T.geo[4]
    simple = T.geo[4] == 0 and T.geo[5] == 0
    o = 1 - p
    occ = mine | theirs

    if depth <= 0:
        cnt[2] = 1
        return evaluate(T, mine, theirs, p)
    # a move that wins at once is the best there is
    playable = (occ + T.geo[6]) & (T.parity[0] | T.parity[1])
    if simple:
        if (thr_mine & playable) != 0:
            return SCALE * (cells - n)
    else:
        for c in range(C):
            h = hts[c]
            if h < R:
                b = c * (R + 1) + h
                if wins_own(T, p, mine | (1 << b), theirs, b):
                    return SCALE * (cells - n)

    allowed = playable
    if simple and depth >= 2:
        # (two plies of look-ahead, so only where plain minimax would see as far)
        # without "other"/"empty" cells a threat can only be removed by filling it
        forced = thr_theirs & playable
        if forced != 0:
            if (forced & (forced - 1)) != 0:
                return -SCALE * (cells - n - 1)
            allowed = forced
        allowed = allowed & ~(thr_theirs >> 1)
        if allowed == 0:
            return -SCALE * (cells - n - 1)
        lo_b = cells - n - 3
        if lo_b < 0:
            lo_b = 0
        lo_b = -SCALE * lo_b
        if alpha < lo_b:
            alpha = lo_b
            if alpha >= beta:
                return alpha
    hi_b = cells - n - 2 if has_other == 0 else cells - n - 1
    if hi_b < 0:
        hi_b = 0
    hi_b = SCALE * hi_b
    if beta > hi_b:
        beta = hi_b
        if alpha >= beta:
            return beta

    tt_move = -1
    key = 0
    idx = 0
    if use_tt:
        key = ((mine + occ + T.geo[6]) << 1) | p
        idx = 2 * tt_index(key, (len(tt.slots) >> 1) - 1)
        if tt.slots[idx] == key:
            packed = tt.slots[idx + 1]
            tt_move = ((packed >> 2) & 255) - 1
            d = (packed >> 10) & 2047
            if d >= depth:
                v = (packed >> 21) - VAL_OFFSET
                f = packed & 3
                if d < EXACT_DEPTH and -SCALE < v < SCALE:
                    cnt[2] = 1
                if f == EXACT:
                    return v
                if f == LOWER and v > alpha:
                    alpha = v
                elif f == UPPER and v < beta:
                    beta = v
                if alpha >= beta:
                    return v
    alpha0 = alpha

    # the table move first, on its own: it often cuts off before the others are
    # ordered; then the rest by most new threats, centre first. buf holds
    # (column, score, the mover's threats through the move) per ply.
    base = n * 3 * C
    m = 0
    if tt_move >= 0 and hts[tt_move] < R and (allowed >> (tt_move * (R + 1) + hts[tt_move])) & 1 != 0:
        b = tt_move * (R + 1) + hts[tt_move]
        buf[base] = tt_move
        buf[base + 2] = threats_through(T, p, mine | (1 << b), theirs, b) if simple else 0
        m = 1
    else:
        tt_move = -1
    best = -SCALE * (cells + 2)
    best_c = -1
    j = 0
    ordered = tt_move < 0
    while True:
        if ordered:
            first = m
            for i in range(C):
                c = T.order[i]
                h = hts[c]
                if h >= R or c == tt_move:
                    continue
                b = c * (R + 1) + h
                if (allowed >> b) & 1 == 0:
                    continue
                through = threats_through(T, p, mine | (1 << b), theirs, b)
                score = (popcount(through) << 8) - i
                k = m
                while k > first and buf[base + 3 * (k - 1) + 1] < score:
                    buf[base + 3 * k] = buf[base + 3 * (k - 1)]
                    buf[base + 3 * k + 1] = buf[base + 3 * (k - 1) + 1]
                    buf[base + 3 * k + 2] = buf[base + 3 * (k - 1) + 2]
                    k -= 1
                buf[base + 3 * k] = c
                buf[base + 3 * k + 1] = score
                buf[base + 3 * k + 2] = through
                m += 1
        cut = False
        while j < m:
            c = buf[base + 3 * j]
            through = buf[base + 3 * j + 2]
            j += 1
            bit = 1 << (c * (R + 1) + hts[c])
            nm = mine | bit
            if has_other != 0 and wins_other(T, o, theirs, nm, c * (R + 1) + hts[c]):
                v = -SCALE * (cells - n)
            elif n + 1 >= cells:
                v = 0
            else:
                nt_mine = 0
                nt_theirs = 0
                if simple:
                    nt_mine = (thr_mine & ~bit) | through
                    nt_theirs = thr_theirs & ~bit
                hts[c] += 1
                v = -_negamax(T, tt, cnt, ctrl, buf, theirs, nm, nt_theirs, nt_mine, o, hts, n + 1, -beta, -alpha,
                              depth - 1, use_tt)
                hts[c] -= 1
                if cnt[1] != 0:
                    return 0
            if v > best:
                best = v
                best_c = c
                if v > alpha:
                    alpha = v
                    if alpha >= beta:
                        cut = True
                        break
        if cut or ordered:
            break
        ordered = True

    if use_tt:
        if best <= alpha0:
            f = UPPER
        elif best >= beta:
            f = LOWER
        else:
            f = EXACT
        tt.slots[idx] = key
        tt.slots[idx + 1] = ((best + VAL_OFFSET) << 21) | (min(depth, 2047) << 10) | ((best_c + 1) << 2) | f
    return best


@jit
def threats_through(T, p, mine, theirs, b):
    """Cells p would win on next, from placements with an own cell at bit b (ordering)."""
    key = p * T.geo[2] + b
    occ = mine | theirs
    out = 0
    for k in range(T.own_ptr[key], T.own_ptr[key + 1]):
        i = T.own_idx[k]
        o = T.own[i]
        t = T.oth[i]
        if (o & theirs) != 0 or (theirs & t) != t or (occ & T.emp[i]) != 0:
            continue
        need = o & ~mine
        if need != 0 and (need & (need - 1)) == 0:
            out |= need
    return out
