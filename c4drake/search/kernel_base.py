"""What every part of the search kernel shares: the two back ends, the compiled
tables' shape, and the tests of a placement on bitboards.

The kernel is a few modules (this one, :mod:`c4drake.search.kernel_eval`,
:mod:`c4drake.search.kernel`), each written once for two back ends. Loaded
normally, every function is compiled by numba (``cache=True``); loaded a
second time under a name ending in ``_pure`` (:func:`pure_copy`), nothing is
compiled and the code runs on plain Python ints, so boards whose bit layout
does not fit a signed 64-bit word still work, only slower. A kernel module
reaches its siblings through :func:`companion`, so a pure copy calls pure
copies and a compiled one compiled ones. That is why the code uses nothing but
indexing, integer arithmetic and calls to kernel functions: it must mean the
same thing in both worlds.

Bit layout as in :mod:`c4drake.game.rules`: bit ``c * (rows + 1) + r``.
"""
from __future__ import annotations

import hashlib
import importlib
import importlib.util
import os
import sys
import time
from collections import namedtuple
from pathlib import Path
from types import ModuleType

PURE = __name__.endswith("_pure") or os.environ.get("C4DRAKE_NO_JIT") == "1"
if not PURE:
    try:
        import numba
    except ImportError:  # no accelerator: run the same code as plain Python
        PURE = True


def drop_stale_cache(folder: Path) -> None:
    """Remove the kernel's compiled functions from numba's cache in ``folder`` once any kernel
    module has changed since they were compiled (the digest in ``kernel-sources.sha256``).

    numba checks a cached function against its own file only, and a kernel function
    inlines the others' (``take_even_bound`` into ``negamax``): after an edit of
    kernel_base alone, kernel.py's cached search would run the old code. This covers
    numba's cache beside the sources; where that folder cannot be written, numba keeps
    its cache in a folder of its own, which a changed install must clear by hand."""
    sources = sorted(Path(__file__).parent.glob("kernel*.py"))
    digest = hashlib.sha256(b"".join(f.read_bytes() for f in sources)).hexdigest()
    stamp = folder / "kernel-sources.sha256"
    try:
        if stamp.read_text() == digest:
            return
    except OSError:
        pass
    try:
        for cached in folder.glob("kernel*.nb[ic]"):
            cached.unlink(missing_ok=True)
        folder.mkdir(exist_ok=True)
        stamp.write_text(digest)
    except OSError:
        return


if not PURE:
    drop_stale_cache(Path(__file__).with_name("__pycache__"))


def jit(func):
    """Compile with numba unless this copy of the module is the pure one."""
    return func if PURE else numba.njit(cache=True, nogil=True)(func)


def pure_copy(module: str) -> ModuleType:
    """The kernel module ``module`` (a file of this package) loaded uncompiled, once per process."""
    full = f"{__package__}.{module}_pure"
    if full not in sys.modules:
        spec = importlib.util.spec_from_file_location(full, Path(__file__).with_name(f"{module}.py"))
        mod = importlib.util.module_from_spec(spec)
        sys.modules[full] = mod
        spec.loader.exec_module(mod)
    return sys.modules[full]


def companion(name: str, module: str) -> ModuleType:
    """The kernel module ``module`` of the same back end as the module named ``name``."""
    if name.endswith("_pure"):
        return pure_copy(module)
    return importlib.import_module(f"{name.rpartition('.')[0]}.{module}")


SCALE = 65536
MIX = 0x2545F4914F6CDD1D  # odd multipliers that spread a table's keys over its slots (slot_index)
MIX2 = 0x5851F42D4C957F2D
LOW63 = (1 << 63) - 1  # numba's int64 products wrap, Python's are exact: both keep these bits
EXACT_DEPTH = 1000  # "searched to the end": satisfies every depth request
CHECK_EVERY = 1023  # nodes between clock reads (mask)
WIN, LOSS = 0, 1  # the two kinds of placement: ways to win, ways to lose

# Compiled rule set. All int64 arrays (lists of ints in the pure copy).
#   own/oth/emp: masks per placement: yellow's ways to win, red's, yellow's ways to lose, red's
#   pl_lo: the placement index bounds of those four groups (5 entries): group kind * 2 + player
#   size: own + other cell count per placement
#   weight: evaluation weights (see kernel_eval.evaluate)
#   parity: per player, the cells of the rows alternating play leaves to it
#   own_ptr/own_idx: CSR, key (kind * 2 + p) * B + bit -> placements of that group with an own cell there
#   oth_ptr/oth_idx: same for "other" cells
#   geo: [rows, columns, B (bits), cells, has_other, has_empty, bottom_all, has_loss, own_only,
#         take_even (take_even.kind: 1 ways to win, 2 ways to lose, 0 neither)]
#   order: columns, centre first
Tables = namedtuple("Tables", "own oth emp pl_lo size weight parity own_ptr own_idx oth_ptr oth_idx geo order")
G_ROWS, G_COLS, G_BITS, G_CELLS, G_OTHER, G_EMPTY, G_BOTTOM, G_LOSS, G_OWN_ONLY, G_TAKE_EVEN = range(10)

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
def slot_index(key, size_mask):
    """A table slot for ``key`` (``size_mask``: the slot count less one, a power of two less
    one). Keys of nearby positions differ in a few high bits, which xor-shifts alone left
    in few slots (20,430 positions of a six-ply tree in 16,953 of 2**21 slots, where a
    uniform spread fills 20,331); two multiply-xorshift rounds fill 20,316. The search's
    table took 2-34% fewer nodes to the exact values of the bench families with them (yrry 34%,
    misère 18%, five 12%)."""
    h = (key * MIX) & LOW63
    h = ((h ^ (h >> 29)) * MIX2) & LOW63
    return (h ^ (h >> 32)) & size_mask


@jit
def popcount(x):
    n = 0
    while x:
        x &= x - 1
        n += 1
    return n


@jit
def _any_placement_holds(T, ptr, idx, key, mine, theirs):
    """Does any placement listed in ``idx[ptr[key]:ptr[key + 1]]`` hold for ``mine``? (All are
    tested, without branches: see :func:`_one_short`.)"""
    occ = mine | theirs
    hold = False
    for k in range(ptr[key], ptr[key + 1]):
        i = idx[k]
        o = T.own[i]
        t = T.oth[i]
        hold |= ((mine & o) == o) & ((theirs & t) == t) & ((occ & T.emp[i]) == 0)
    return hold


@jit
def wins_own(T, p, mine, theirs, b):
    """Does p (chips ``mine``) satisfy a way to win with an own cell at bit b?"""
    return _any_placement_holds(T, T.own_ptr, T.own_idx, p * T.geo[G_BITS] + b, mine, theirs)


@jit
def wins_other(T, p, mine, theirs, b):
    """Does p satisfy a way to win with an "other" cell at bit b (the opponent just played there)?"""
    return _any_placement_holds(T, T.oth_ptr, T.oth_idx, p * T.geo[G_BITS] + b, mine, theirs)


@jit
def loses_own(T, p, mine, theirs, b):
    """Does p satisfy a way to lose with an own cell at bit b?"""
    return _any_placement_holds(T, T.own_ptr, T.own_idx, (2 + p) * T.geo[G_BITS] + b, mine, theirs)


@jit
def loses_other(T, p, mine, theirs, b):
    """Does p satisfy a way to lose with an "other" cell at bit b?"""
    return _any_placement_holds(T, T.oth_ptr, T.oth_idx, (2 + p) * T.geo[G_BITS] + b, mine, theirs)


@jit
def move_outcome(T, p, mine, theirs, b):
    """After p's chip landed on bit b (``mine`` holds it): +1 p has won, -1 p has lost, 0 neither.

    The outcome order of docs/rules-format.md: p's win, p's loss, the
    opponent's win (through its "other" cells), the opponent's loss; only the
    placements through b can have changed. (The search's inner loop spells
    these tests out: a call that passes the tables costs more than the tests.)
    """
    if wins_own(T, p, mine, theirs, b):
        return 1
    if T.geo[G_LOSS] != 0 and loses_own(T, p, mine, theirs, b):
        return -1
    if T.geo[G_OTHER] != 0:
        if wins_other(T, 1 - p, theirs, mine, b):
            return -1
        if T.geo[G_LOSS] != 0 and loses_other(T, 1 - p, theirs, mine, b):
            return 1
    return 0


@jit
def one_away(T, group, mine, theirs):
    """Empty cells where the owner of placement ``group`` (chips ``mine``), playing there now,
    would complete one of the group's placements (its wins, or its losses)."""
    occ = mine | theirs
    out = 0
    for i in range(T.pl_lo[group], T.pl_lo[group + 1]):
        out |= _one_short(T, i, mine, theirs, occ)
    return out


@jit
def _one_short(T, i, mine, theirs, occ):
    """The one empty cell placement i (of the owner of ``mine``) still needs of its own, or 0 (it
    needs none or more, or cannot hold). Without branches: which placements pass is a coin toss
    to the processor, and the masked value ran three times faster than tests that skip them
    (:func:`one_away_through` on random 14-chip boards: 51 -> 16 ns a call for five in a row,
    42 -> 12 for the standard game; a search to the end, the same nodes, 10-15% sooner)."""
    o = T.own[i]
    t = T.oth[i]
    need = o & ~mine
    return need * (((o & theirs) == 0) & ((theirs & t) == t) & ((occ & T.emp[i]) == 0) & (need != 0)
                   & ((need & (need - 1)) == 0))


@jit
def threats(T, p, mine, theirs):
    """Empty cells where p, playing there now, would complete one of its ways to win."""
    return one_away(T, WIN * 2 + p, mine, theirs)


@jit
def one_away_through(T, group, mine, theirs, b):
    """:func:`one_away` for the placements of ``group`` with an own cell at bit b (what a chip
    just played at b adds)."""
    key = group * T.geo[G_BITS] + b
    occ = mine | theirs
    out = 0
    for k in range(T.own_ptr[key], T.own_ptr[key + 1]):
        out |= _one_short(T, T.own_idx[k], mine, theirs, occ)
    return out


@jit
def safe_moves(T, p, mine, theirs, playable):
    """For p (chips ``mine``) to move: the playable cells after which the opponent cannot win
    on its next move by a way to win that now lacks one own cell.

    Such a placement goes only by filling that cell or one of its empty cells (the
    opponent's chip completing it wins, whatever else it completes): where the cell is
    playable p must do one or the other, and p must never play just below it (no empty
    cell of a placement lies below one of its filled cells: those are left out).
    """
    occ = mine | theirs
    allowed = playable
    for i in range(T.pl_lo[1 - p], T.pl_lo[2 - p]):
        need = _one_short(T, i, theirs, mine, occ)
        # (with no cell needed, need is 0 and this keeps every cell)
        allowed &= (need | T.emp[i]) if (need & playable) != 0 else ~(need >> 1)
    return allowed



@jit
def _holds_on(T, group, own_cells, other_cells):
    """Does a placement of ``group`` lie on a board whose owner's chips are ``own_cells`` and
    whose opponent's are ``other_cells`` (every cell filled: its empty cells are left out)?"""
    for i in range(T.pl_lo[group], T.pl_lo[group + 1]):
        if (own_cells & T.own[i]) == T.own[i] and (other_cells & T.oth[i]) == T.oth[i]:
            return True
    return False


@jit
def take_even_bound(T, mine, theirs, p):
    """What take-even proves for p (chips ``mine``) to move (see :mod:`c4drake.search.take_even`,
    whose two kinds of rules ``geo[take_even]`` names: 1 ways to win of own and "other" cells,
    2 ways to lose of own cells, both on an even number of rows): 2 nothing, 0 p cannot win,
    -1 p loses.

    With every column even, the opponent answering each move on top of it fixes the final
    board: the empty cells of rows 0, 2, 4 ... are p's, the others the opponent's. A way to
    win holds to the end once it holds, so if none of p's holds on that board p never wins,
    and if one of the opponent's does the game cannot end in a draw. Under ways to lose, p
    loses if one of its own holds there and every one of the opponent's needs pairs filled
    (each column up to its top cell) that complete one of p's first."""
    cells_mask = T.parity[0] | T.parity[1]
    occ = mine | theirs
    if ((occ + T.geo[G_BOTTOM]) & T.parity[1]) != 0:
        return 2  # a column holds an odd number of chips
    empty = cells_mask & ~occ
    f_mine = mine | (empty & T.parity[0])
    f_theirs = theirs | (empty & T.parity[1])
    if T.geo[G_TAKE_EVEN] == 2:
        if not _holds_on(T, LOSS * 2 + p, f_mine, f_theirs):
            return 2
        for i in range(T.pl_lo[LOSS * 2 + 1 - p], T.pl_lo[LOSS * 2 + 2 - p]):
            if (f_theirs & T.own[i]) != T.own[i]:
                continue
            filled = T.own[i] & empty
            for r in range(T.geo[G_ROWS]):  # every cell below a needed one, in its column
                filled = filled | ((filled >> 1) & cells_mask)
            if not _holds_on(T, LOSS * 2 + p, mine | (filled & empty & T.parity[0]), f_theirs):
                return 2
        return -1
    if _holds_on(T, WIN * 2 + p, f_mine, f_theirs):
        return 2
    return -1 if _holds_on(T, WIN * 2 + 1 - p, f_theirs, f_mine) else 0
