"""The inner game-tree search: alpha-beta negamax and a threat-space win search.

Written once for two back ends (see :mod:`c4drake.search.kernel_base`); the
placement tests live there and the leaf evaluation in
:mod:`c4drake.search.kernel_eval`, and this module hands both on to its
callers. Bit layout as in :mod:`c4drake.game.rules`: bit ``c * (rows + 1) + r``.

After a node's first move the others are scouted with a null window and
searched again on the full window only when they beat it (principal variation
search); moves that make as many new threats are ordered by their history of
cut-offs (per side and cell, kept beside the table).

Scores are from the side to move. A win at absolute chip count ``t`` (the
number of chips on the board once the game is over) scores
``SCALE * (cells + 1 - t)``; a loss is the negation; a draw 0. Heuristic
leaf values stay strictly inside ``(-SCALE, SCALE)``, so every exact score
outranks every guess, and because ``t`` is absolute a score means the same
at whatever depth it is stored or read.

The search takes one of two paths, fixed by the rule set (``geo[own_only]``).
Where every condition is made of own cells alone, a move at b can only add
the mover's one-cell-short placements through b and end the opponent's on b
itself, so both sides' threat cells (where a chip wins, where it loses) are
carried down the tree and updated in one pass over the placements through b;
with them the search plays a forced block, never plays under an opponent's
winning cell nor into its own losing one, and knows the score bounds two
plies ahead. Otherwise (conditions with "other" or "empty" cells) every
move's outcome is tested at the node, the moves that lose at once are
scored without a search (and ordered last), and a scan of the opponent's
ways to win one cell short keeps the search to the moves that stop them
(kernel_base.safe_moves). The kind's flags are read once per node: compiling
a copy per kind, with the flags as constants, measured no faster.
"""
from __future__ import annotations

from collections import namedtuple

from c4drake.search.kernel_base import companion

_base = companion(__name__, "kernel_base")
_eval = companion(__name__, "kernel_eval")
PURE, jit, now, popcount = _base.PURE, _base.jit, _base.now, _base.popcount
SCALE, EXACT_DEPTH, CHECK_EVERY, Tables = _base.SCALE, _base.EXACT_DEPTH, _base.CHECK_EVERY, _base.Tables
wins_own, wins_other, move_outcome, threats = _base.wins_own, _base.wins_other, _base.move_outcome, _base.threats
loses_own, loses_other = _base.loses_own, _base.loses_other
one_away, one_away_through, safe_moves = _base.one_away, _base.one_away_through, _base.safe_moves
take_even_bound, slot_index = _base.take_even_bound, _base.slot_index
evaluate = _eval.evaluate
G_ROWS, G_COLS, G_BITS, G_CELLS, G_OTHER = _base.G_ROWS, _base.G_COLS, _base.G_BITS, _base.G_CELLS, _base.G_OTHER
G_BOTTOM, G_LOSS, G_OWN_ONLY, G_TAKE_EVEN = _base.G_BOTTOM, _base.G_LOSS, _base.G_OWN_ONLY, _base.G_TAKE_EVEN

# Transposition table: one int64 array, three words per entry: [key, low, high] with
# low = (lower bound + VAL_OFFSET) << 21 | depth << 10 | (move + 1) << 2 and high = the
# upper bound. A bound the entry does not know is NO_BOUND away. An entry whose search saw the
# end (its depth at least the plies left) is true at any depth, so it answers every later search,
# whatever depth that asks for from whatever root (the next move's searches ask two plies more;
# docs/design.md has the figures); such entries keep every bound a position has been given,
# shallower ones the latest.
# ``history`` holds, per side and cell, how much the search owes to moves there: for each cut-off
# the square of the plies it searched (its depth, or the plies left where it searched to the end),
# which orders the moves that make as many threats (the history heuristic).
TT = namedtuple("TT", "slots history")
HISTORY_CAP = 1 << 30  # a cell's history stops growing here, far below the order score's threat field
VAL_OFFSET = 1 << 31
NO_BOUND = 1 << 30  # beyond every score
MAX_ANSWERS = 2  # threat_win: the answers a forcing move may leave the opponent
STRIDE = 4  # words of the move buffer per move: column, order score, and the mover's new
#   winning and losing cells through the move (own-only rules)


@jit
def negamax(T, tt, cnt, ctrl, buf, mine, theirs, p, hts, n, alpha, beta, depth, use_tt):
    """Alpha-beta value of the position for p (chips ``mine``) to move.

    ``hts`` holds column heights (mutated and restored), ``n`` the chip count,
    ``depth`` the plies left before heuristic leaves. ``cnt`` = [nodes, aborted,
    horizon reached]; ``ctrl`` = [deadline]. On abort returns 0 and sets cnt[1].
    """
    wm = 0
    wt = 0
    lm = 0
    lt = 0
    if T.geo[G_OWN_ONLY] != 0:
        wm = one_away(T, p, mine, theirs)
        wt = one_away(T, 1 - p, theirs, mine)
        if T.geo[G_LOSS] != 0:
            lm = one_away(T, 2 + p, mine, theirs)
            lt = one_away(T, 3 - p, theirs, mine)
    return _negamax(T, tt, cnt, ctrl, buf, mine, theirs, wm, wt, lm, lt, p, hts, n, alpha, beta, depth, use_tt)


@jit
def _store(tt, idx, key, depth, best, alpha0, beta, best_c, left):
    """Record ``best``, found in the window (alpha0, beta) at ``depth``, as the bound it is.
    Two searches at least as deep as the ``left`` plies to the end both saw it: their bounds are
    both true."""
    slots = tt.slots
    lo = -NO_BOUND
    hi = NO_BOUND
    if depth >= left and slots[idx] == key and ((slots[idx + 1] >> 10) & 2047) >= left:
        lo = (slots[idx + 1] >> 21) - VAL_OFFSET
        hi = slots[idx + 2]
    if best <= alpha0:
        if best < hi:
            hi = best
    elif best >= beta:
        if best > lo:
            lo = best
    else:
        lo = best
        hi = best
    slots[idx] = key
    slots[idx + 1] = ((lo + VAL_OFFSET) << 21) | (min(depth, 2047) << 10) | ((best_c + 1) << 2)
    slots[idx + 2] = hi


@jit
def _negamax(T, tt, cnt, ctrl, buf, mine, theirs, wm, wt, lm, lt, p, hts, n, alpha, beta, depth, use_tt):
    """:func:`negamax` with both sides' threat cells carried down the tree (own-only rules;
    otherwise they are 0 and unused): ``wm``/``lm`` where p's chip would win/lose at once,
    ``wt``/``lt`` the same for the opponent."""
    cnt[0] += 1
    if (cnt[0] & CHECK_EVERY) == 0 and now() > ctrl[0]:
        cnt[1] = 1
    if cnt[1] != 0:
        return 0
    R = T.geo[G_ROWS]
    C = T.geo[G_COLS]
    cells = T.geo[G_CELLS]
    has_loss = T.geo[G_LOSS]
    simple = T.geo[G_OWN_ONLY] != 0
    o = 1 - p
    occ = mine | theirs

    if depth <= 0:
        cnt[2] = 1
        return evaluate(T, mine, theirs, p)
    # a move that wins at once is the best there is; those that lose at once need no search
    playable = (occ + T.geo[G_BOTTOM]) & (T.parity[0] | T.parity[1])
    lose_now = 0
    if simple:
        if (wm & playable) != 0:
            return SCALE * (cells - n)
        lose_now = lm & playable
    else:  # move_outcome, spelt out so that it is inlined
        has_other = T.geo[G_OTHER]
        for c in range(C):
            h = hts[c]
            if h < R:
                b = c * (R + 1) + h
                nb = mine | (1 << b)
                if wins_own(T, p, nb, theirs, b):
                    return SCALE * (cells - n)
                if has_loss != 0 and loses_own(T, p, nb, theirs, b):
                    lose_now |= 1 << b
                elif has_other != 0:
                    if wins_other(T, o, theirs, nb, b):
                        lose_now |= 1 << b
                    elif has_loss != 0 and loses_other(T, o, theirs, nb, b):
                        return SCALE * (cells - n)
    if lose_now == playable:
        return -SCALE * (cells - n)

    allowed = playable
    if simple and depth >= 2:
        # (two plies of look-ahead, so only where plain minimax would see as far)
        # with own cells alone a winning cell of the opponent goes only by filling it
        safe = playable & ~lose_now
        forced = wt & playable
        if forced != 0:
            if (forced & (forced - 1)) != 0 or (forced & safe) == 0:
                return -SCALE * (cells - n - 1)
            allowed = forced
        else:
            allowed = safe
        allowed = allowed & ~(wt >> 1)
        if allowed == 0:
            return -SCALE * (cells - n - 1)
        # now the opponent cannot win on its next move; without ways to lose, nor can we lose on ours
        lo_b = cells - n - 2 if has_loss != 0 else cells - n - 3
        if lo_b < 0:
            lo_b = 0
        lo_b = -SCALE * lo_b
        if alpha < lo_b:
            alpha = lo_b
            if alpha >= beta:
                return alpha
    # we cannot win on this move; the opponent's next one can hand us the game only through
    # "other" cells or a way to lose
    hi_b = cells - n - 2 if T.geo[G_OTHER] == 0 and has_loss == 0 else cells - n - 1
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
        key = ((mine + occ + T.geo[G_BOTTOM]) << 1) | p
        idx = 3 * slot_index(key, len(tt.slots) // 3 - 1)
        if tt.slots[idx] == key:
            packed = tt.slots[idx + 1]
            tt_move = ((packed >> 2) & 255) - 1
            d = (packed >> 10) & 2047
            if d >= depth or d >= cells - n:  # deep enough, or it saw the end
                lo = (packed >> 21) - VAL_OFFSET
                hi = tt.slots[idx + 2]
                if d < cells - n and ((lo > -NO_BOUND and -SCALE < lo < SCALE)
                                        or (hi < NO_BOUND and -SCALE < hi < SCALE)):
                    cnt[2] = 1
                if lo == hi or lo >= beta:
                    return lo
                if hi <= alpha:
                    return hi
                if lo > alpha:
                    alpha = lo
                if hi < beta:
                    beta = hi
    if T.geo[G_TAKE_EVEN] != 0 and (n & 1) == 0:
        # take-even's bounds: a loss cuts wherever it is no better than alpha; "p cannot
        # win" only where it cuts, or in a search to the end (a heuristic window would
        # lose the guesses that tell good positions from bad)
        bound = take_even_bound(T, mine, theirs, p)
        if bound == -1:
            if alpha >= -SCALE:
                return -SCALE
            if beta > -SCALE:
                beta = -SCALE
        elif bound == 0:
            if alpha >= 0:
                return 0
            if depth > cells - n and beta > 0:
                beta = 0
    alpha0 = alpha
    if not simple and depth >= 2:
        # any rules (after the table, which answers many nodes without it): what the
        # opponent lacks one cell of, it gets unless the move stops it
        allowed = safe_moves(T, p, mine, theirs, playable) & ~lose_now
        if allowed == 0:
            return -SCALE * (cells - n - 1)

    # the table move first, on its own: it often cuts off before the others are
    # ordered; then the rest by most new threats, then by history (to depth 14 on ten positions
    # of each bench family from a cold table: 1.1 to 7 times fewer nodes; in searches to the end
    # a cut-off counted the search's depth, EXACT_DEPTH, squared, which swamped the rest and
    # cost up to twice the nodes: it counts the plies left now, see TT), centre first. buf holds
    # STRIDE words per move (see STRIDE) per ply.
    base = n * STRIDE * C
    hist = p * T.geo[G_BITS]
    searched = min(depth, cells - n)  # the plies this node's search looks ahead
    m = 0
    # where take-even reasons and one column is odd, the move on top of it (take-even's
    # answer) goes first among the moves that make as many threats: 5-24% fewer nodes to
    # exact values on the bench families, the classic game's included
    answer = 0
    if T.geo[G_TAKE_EVEN] != 0 and (n & 1) != 0:
        answer = playable & T.parity[1]
        if (answer & (answer - 1)) != 0:
            answer = 0
    if tt_move >= 0 and hts[tt_move] < R and (allowed >> (tt_move * (R + 1) + hts[tt_move])) & 1 != 0:
        b = tt_move * (R + 1) + hts[tt_move]
        buf[base] = tt_move
        buf[base + 2] = one_away_through(T, p, mine | (1 << b), theirs, b) if simple else 0
        buf[base + 3] = one_away_through(T, 2 + p, mine | (1 << b), theirs, b) if simple and has_loss != 0 else 0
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
                nb = mine | (1 << b)
                through = one_away_through(T, p, nb, theirs, b)
                lthrough = one_away_through(T, 2 + p, nb, theirs, b) if has_loss != 0 else 0
                # new winning cells first; a move that loses at once last; new losing cells cost
                score = ((popcount(through) * 4 - popcount(lthrough)) << 40) - i
                score += tt.history[hist + b] << 4
                if (lose_now >> b) & 1 != 0:
                    score = -(1 << 60) - i
                elif (answer >> b) & 1 != 0:
                    score += 1 << 39
                k = m
                while k > first and buf[base + STRIDE * (k - 1) + 1] < score:
                    for w in range(STRIDE):
                        buf[base + STRIDE * k + w] = buf[base + STRIDE * (k - 1) + w]
                    k -= 1
                buf[base + STRIDE * k] = c
                buf[base + STRIDE * k + 1] = score
                buf[base + STRIDE * k + 2] = through
                buf[base + STRIDE * k + 3] = lthrough
                m += 1
        cut = False
        while j < m:
            c = buf[base + STRIDE * j]
            through = buf[base + STRIDE * j + 2]
            lthrough = buf[base + STRIDE * j + 3]
            j += 1
            b = c * (R + 1) + hts[c]
            bit = 1 << b
            nm = mine | bit
            if (lose_now & bit) != 0:
                v = -SCALE * (cells - n)
            elif n + 1 >= cells:
                v = 0
            else:
                hts[c] += 1
                # the children's threat cells (one call site: numba's cache cannot load a
                # function that calls itself from two places)
                cwm = 0
                cwt = 0
                clm = 0
                clt = 0
                if simple:
                    cwm = wt & ~bit
                    cwt = (wm & ~bit) | through
                    clm = lt & ~bit
                    clt = (lm & ~bit) | lthrough
                # after the first move, a null window shows a move no better (principal
                # variation search); only a move that beats it is searched again on the full window
                scout = best_c >= 0 and beta - alpha > 1
                while True:
                    top = alpha + 1 if scout else beta
                    v = -_negamax(T, tt, cnt, ctrl, buf, theirs, nm, cwm, cwt, clm, clt, o, hts, n + 1, -top, -alpha,
                                  depth - 1, use_tt)
                    if not (scout and alpha < v < beta and cnt[1] == 0):
                        break
                    scout = False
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
                        if tt.history[hist + b] < HISTORY_CAP:
                            tt.history[hist + b] += searched * searched
                        break
        if cut or ordered:
            break
        ordered = True

    if use_tt:
        _store(tt, idx, key, depth, best, alpha0, beta, best_c, cells - n)
    return best


@jit
def _can_win_now(T, p, mine, theirs, hts):
    """A column where p's chip wins at once, or -1."""
    R = T.geo[G_ROWS]
    for c in range(T.geo[G_COLS]):
        h = hts[c]
        if h < R:
            b = c * (R + 1) + h
            if move_outcome(T, p, mine | (1 << b), theirs, b) > 0:
                return c
    return -1


@jit
def threat_win(T, cnt, ctrl, mine, theirs, p, hts, n, depth):
    """Can p (to move) force a win within ``depth`` plies by moves that leave the opponent at
    most MAX_ANSWERS answers? A column that starts it, -1 if none is found (or the clock
    ran out: cnt[1] is set then).

    An answer is a reply that neither loses at once nor lets p win at once: a move
    that threatens to win leaves only the block, one that leaves the opponent one or
    two safe cells is followed too, and every answer must be refuted in turn. So
    narrow a line of play sees far past an alpha-beta search's horizon, and every
    win it finds is a proof.
    """
    cnt[0] += 1
    if (cnt[0] & CHECK_EVERY) == 0 and now() > ctrl[0]:
        cnt[1] = 1
    if cnt[1] != 0:
        return -1
    win = _can_win_now(T, p, mine, theirs, hts)
    if win >= 0 or depth < 3:
        return win
    R = T.geo[G_ROWS]
    C = T.geo[G_COLS]
    cells = T.geo[G_CELLS]
    o = 1 - p
    for i in range(C):
        c = T.order[i]
        h = hts[c]
        if h >= R or n + 2 >= cells:
            continue
        b = c * (R + 1) + h
        nm = mine | (1 << b)
        if move_outcome(T, p, nm, theirs, b) != 0:
            continue  # a loss (a win was taken above)
        hts[c] += 1
        # the answers that survive, two at most (a bit per column)
        answers = 0
        count = 0
        for c2 in range(C):
            h2 = hts[c2]
            if h2 >= R:
                continue
            b2 = c2 * (R + 1) + h2
            nt = theirs | (1 << b2)
            oc = move_outcome(T, o, nt, nm, b2)
            if oc < 0:
                continue  # the answer loses at once
            if oc > 0:
                count = MAX_ANSWERS + 1  # it wins: nothing forced here
                break
            hts[c2] += 1
            if _can_win_now(T, p, nm, nt, hts) < 0:
                count += 1
                answers |= 1 << c2
            hts[c2] -= 1
            if count > MAX_ANSWERS:
                break
        proved = count <= MAX_ANSWERS
        c2 = 0
        while proved and answers != 0:
            if (answers >> c2) & 1 != 0:
                answers ^= 1 << c2
                b2 = c2 * (R + 1) + hts[c2]
                hts[c2] += 1
                proved = threat_win(T, cnt, ctrl, nm, theirs | (1 << b2), p, hts, n + 2, depth - 2) >= 0
                hts[c2] -= 1
            c2 += 1
        hts[c] -= 1
        if cnt[1] != 0:
            return -1
        if proved:
            return c
    return -1
