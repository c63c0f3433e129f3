"""Take-even: the second player's strategy, and what it proves.

Misère Connect Four (four in a line loses) is a second-player win (Steele &
Larremore, "Misère Connect Four is Solved", 2024), and the heart of it is
*take-even*: answer every move on top of it, in the same column. From a
position where every column holds an even number of chips (on a board of an
even number of rows), that fixes the colour of every cell still empty (the
side to move, X, gets the rows of even index from the bottom, 0, 2, 4; the
answering side, O, the odd ones), so the final board is known and only the
order in which X fills the column pairs is X's to choose.

Under ways to lose of own cells alone, X loses if

1. the final board holds one of X's ways to lose (someone completes a way to
   lose before the board is full), and
2. for every way to lose of O's on the final board, the pairs X must fill to
   complete it (in each column, every pair up to its top cell) hold one of
   X's ways to lose already, which X completes first (its chip of a pair
   comes before O's).

If some way to lose of O's can be reached without completing one of X's, X
fills just those pairs and O loses; if the final board holds none of X's, the
game is not lost for X by this strategy.

Under ways to win of own and "other" cells (no empty ones: a way to win that
holds once then holds to the end), X loses if the final board holds one of
O's ways to win and none of X's: X never wins, and the game cannot end in a
draw. (With none of either, X merely cannot win: the search uses that bound,
:func:`c4drake.search.kernel_base.take_even_bound`.) "Own, other, other, own
in a row" is such a game: on take-even's final board every row is of one
colour, so the first player cannot win it.

A check of bit masks, no search: it proves losses far beyond an exact solve
(from the second move on in misère), and :func:`proves_loss` finds the
take-even position a few plies away. Where the second player did not answer
on top (two odd columns after the opening), :func:`parity_loss` searches
take-even delayed: the second player answers in an odd column only, until
every column is even again. Rules of any other kind get None.
"""
from __future__ import annotations

import functools
import time

from c4drake.game.board import PLAYERS, RED, YELLOW, Board, other
from c4drake.game.rules import RuleSet, bit, bitboards
from c4drake.search.results import Solved

FREE_MOVES = 1  # moves of its choice delayed take-even's winner may make before it answers in odd columns
PLIES = 2  # how far :func:`solve` looks for a take-even position: one move each, at most 49 checks


# what delayed take-even proved, per loser: the same rules' later calls (a game's next moves) reuse it
Memos = dict[int, dict]
MEMO_CAP = 400_000  # positions kept in all, about 75 MB (:func:`bounded`)
WINS, LOSSES = 1, 2  # the kinds of rules take-even reasons about (kernel tables' geo[take_even])


def kind(rules: RuleSet) -> int:
    """Which kind of rules take-even reasons about these are (on an even number of rows):
    ``WINS``, ways to win of own and "other" cells only; ``LOSSES``, ways to lose of own
    cells only; 0 neither."""
    wins = [pl for pls in rules.placements.values() for _, pl in pls]
    losses = [pl for pls in rules.loss_placements.values() for _, pl in pls]
    if rules.rows % 2 or bool(wins) == bool(losses):
        return 0
    if losses:
        return LOSSES if all(pl.other == 0 and pl.empty == 0 for pl in losses) else 0
    return WINS if all(pl.empty == 0 for pl in wins) else 0


def bounded(memos: Memos) -> Memos:
    """``memos``, emptied first once they hold over ``MEMO_CAP`` positions: an engine keeps them
    from move to move and game to game, and a proof of a million positions must not stay."""
    if sum(map(len, memos.values())) > MEMO_CAP:
        memos.clear()
    return memos


def applies(rules: RuleSet) -> bool:
    """Whether the rules are of a kind take-even reasons about (:func:`kind`)."""
    return kind(rules) != 0


def can_lose(rules: RuleSet, player: int) -> bool:
    """Whether ``player`` can lose at all under rules of take-even's kind: the other side has a
    way to win, or it has a way to lose. Under one side's rules alone (a diagonal of three
    for yellow) the search for the other side's loss would search its whole tree for nothing."""
    return bool(rules.placements[other(player)] or rules.loss_placements[player])


@functools.cache
def _columns(rows: int, columns: int) -> tuple[tuple[int, ...], int]:
    """Each column's cell bits, and the bits of every cell with an even row index."""
    cells = tuple(((1 << rows) - 1) << bit(0, c, rows) for c in range(columns))
    even = sum(1 << bit(r, c, rows) for c in range(columns) for r in range(0, rows, 2))
    return cells, even


def _empty_cells(heights: list[int], rows: int) -> tuple[int, int]:
    """The bits of every empty cell, and of those with an even row index."""
    cells, even = _columns(rows, len(heights))
    empty = 0
    for c, height in enumerate(heights):
        empty |= cells[c] & ~(((1 << height) - 1) << bit(0, c, rows))
    return empty, empty & even


def _chips(board: Board) -> dict[int, int]:
    """Each player's chip bits, by player."""
    return dict(zip(PLAYERS, bitboards(board)))


def loses_to_take_even(rules: RuleSet, board: Board, to_move: int) -> bool | None:
    """True when ``to_move`` loses against take-even from ``board`` (see the module docstring);
    False when this strategy proves nothing here; None when the rules are not of its kind or a
    column holds an odd number of chips."""
    if not applies(rules) or any(h % 2 for h in board.heights):
        return None
    return _loses(rules, _chips(board), board.heights, to_move)


def _loses(rules: RuleSet, chips: dict[int, int], heights: list[int], x: int) -> bool:
    """:func:`loses_to_take_even` for rules of its kind and a position (each player's chip bits,
    the column heights) whose columns are all even."""
    o = other(x)
    empty, even = _empty_cells(heights, rules.rows)
    final = {x: chips[x] | even, o: chips[o] | (empty & ~even)}
    if not any(rules.loss_placements.values()):
        def holds(player: int) -> bool:
            return any(pl.own & final[player] == pl.own and pl.other & final[other(player)] == pl.other
                       for _, pl in rules.placements[player])
        return holds(o) and not holds(x)
    x_losses = [pl.own for _, pl in rules.loss_placements[x]]

    def x_loses_within(x_cells: int) -> bool:
        return any(own & x_cells == own for own in x_losses)

    if not x_loses_within(final[x]):
        return False
    columns = _columns(rules.rows, rules.columns)[0]
    for _, pl in rules.loss_placements[o]:
        if pl.own & final[o] != pl.own:
            continue
        needed = pl.own & empty
        filled = 0
        for column_cells in columns:
            top = needed & column_cells
            if top:
                filled |= ((1 << top.bit_length()) - 1) & column_cells & empty  # every cell up to the top one
        if not x_loses_within(chips[x] | (filled & even)):
            return False
    return True


def _lost_after(rules: RuleSet, board: Board, column: int, mover: int, loser: int, plies: int) -> bool:
    """Whether ``loser`` is proved lost once ``mover`` has played ``column``: by the game's end,
    or within ``plies`` more moves (:func:`proves_loss`)."""
    board.drop(column, mover)
    outcome = rules.outcome_after_move(board)
    lost = outcome == other(loser) if outcome is not None else \
        proves_loss(rules, board, loser, other(mover), plies)
    board.undo()
    return lost


def proves_loss(rules: RuleSet, board: Board, loser: int, to_move: int, plies: int) -> bool:
    """Whether ``loser`` is proved lost from ``board`` (``to_move`` to move) within ``plies`` moves
    of reaching a position where it loses to take-even: each of its moves, and some move of the
    other side, keep the proof (for rules of take-even's kind: see :func:`applies`)."""
    if to_move == loser and not any(h % 2 for h in board.heights) and \
            _loses(rules, _chips(board), board.heights, loser):
        return True
    moves = board.legal_moves()
    if plies == 0 or not moves:
        return False
    after = (_lost_after(rules, board, c, to_move, loser, plies - 1) for c in moves)
    return all(after) if to_move == loser else any(after)


class _OutOfTime(Exception):
    """The deadline of :func:`parity_loss` came first."""


def parity_loss(rules: RuleSet, board: Board, loser: int, to_move: int, deadline: float,
                memo: dict | None = None, free: int = 0) -> bool | None:
    """Whether ``loser`` is proved lost when the other side, after ``free`` moves of its
    choice, only ever plays into a column of odd height: on top of the loser's move, or, where
    that move made an odd column even, into another odd column, so that every column is even
    again as often as it can be. Every position where all columns are even with the loser to
    move is decided by take-even (:func:`loses_to_take_even`).

    This is take-even delayed: after chips in two columns (the opening moves of a match in
    misère) plain take-even never applies, but the second player can wait until the first
    fills one of the two odd columns and then fill the other. The loser's moves are searched
    in full, the winner's are at most the odd columns, so the tree stays small (in misère a
    few thousand positions after the opening; with one free move, which proves every
    two-chip opening there, up to about a million, 9 s). None when ``deadline`` (of ``time.perf_counter``) came first; ``memo`` keeps
    what was proved for a later call with the same loser."""
    if not applies(rules):
        return None
    if not can_lose(rules, loser):
        return False
    try:
        return _parity(rules, _Play(board), loser, to_move, {} if memo is None else memo, deadline, free)
    except _OutOfTime:
        return None


class _Play:
    """A position as the delayed take-even search plays it: chip bits per player, heights, and
    the columns played (the board's last move first, where it has one)."""

    def __init__(self, board: Board) -> None:
        self.rows, self.cells = board.rows, board.rows * board.columns
        self.chips = _chips(board)
        self.heights = list(board.heights)
        self.count = sum(board.heights)
        self.moves = [board.history[-1][1]] if board.history else []

    def drop(self, column: int, player: int, rules: RuleSet) -> int | None:
        """Play ``column``; the game's outcome after it (:meth:`RuleSet.outcome_of`)."""
        b = bit(self.heights[column], column, self.rows)
        self.chips[player] |= 1 << b
        self.heights[column] += 1
        self.count += 1
        self.moves.append(column)
        return rules.outcome_of(self.chips[YELLOW], self.chips[RED], player, b, self.count >= self.cells)

    def undo(self, player: int) -> None:
        column = self.moves.pop()
        self.heights[column] -= 1
        self.count -= 1
        self.chips[player] &= ~(1 << bit(self.heights[column], column, self.rows))


def _key(chips: dict[int, int], to_move: int, free: int) -> tuple[int, int, int, int]:
    """What :func:`_parity` remembers a position by (the loser is the memo's own)."""
    return chips[YELLOW], chips[RED], to_move, free


def _remembered(rules: RuleSet, board: Board, to_move: int, losing: dict, winning: dict) -> Solved | None:
    """The value of ``board`` where earlier calls already proved it (``losing``: ``to_move``
    lost, with any number of free moves) or proved a move of it to win (``winning``); a lookup,
    so a game's later moves are answered even when the proof itself would not be in time."""
    def proved(memo: dict, mover: int) -> bool:
        chips = _chips(board)
        return any(memo.get(_key(chips, mover, free)) for free in range(FREE_MOVES + 1))

    if proved(losing, to_move):
        return Solved(-1, board.legal_moves()[0])
    for column in board.legal_moves():
        board.drop(column, to_move)
        won = rules.outcome_after_move(board) is None and proved(winning, other(to_move))
        board.undo()
        if won:
            return Solved(1, column)
    return None


def _parity(rules: RuleSet, play: _Play, loser: int, to_move: int, memo: dict, deadline: float,
            free: int) -> bool:
    key = _key(play.chips, to_move, free)
    known = memo.get(key)
    if known is not None:
        return known
    if len(memo) % 256 == 0 and time.perf_counter() > deadline:
        raise _OutOfTime
    heights = play.heights
    odd = [c for c, h in enumerate(heights) if h % 2]
    if to_move == loser:
        lost = not odd and _loses(rules, play.chips, heights, loser)
        if lost or (not odd and not free):
            result = lost  # take-even decides, unless a free move may still do better
        else:
            result = all(_parity_after(rules, play, c, to_move, loser, memo, deadline, free)
                         for c in range(len(heights)) if heights[c] < play.rows)
    else:
        last = play.moves[-1] if play.moves else None
        legal = [c for c in range(len(heights)) if heights[c] < play.rows] if free else odd
        # on top of the loser's move first, then the other odd columns, then (if free) the rest
        answers = sorted(legal, key=lambda c: (c not in odd, c != last))
        # an answer that wins without the free moves is found at the cost of the smaller tree
        result = (free > 0 and any(_parity_after(rules, play, c, to_move, loser, memo, deadline, 0) for c in odd)) \
            or any(_parity_after(rules, play, c, to_move, loser, memo, deadline, free - (c not in odd))
                   for c in answers)
    memo[key] = result
    return result


def _parity_after(rules: RuleSet, play: _Play, column: int, mover: int, loser: int, memo: dict,
                  deadline: float, free: int) -> bool:
    outcome = play.drop(column, mover, rules)
    try:
        return outcome == other(loser) if outcome is not None else \
            _parity(rules, play, loser, other(mover), memo, deadline, free)
    finally:
        play.undo(mover)


def solve(rules: RuleSet, board: Board, to_move: int, plies: int = PLIES,
          deadline: float | None = None, losses: bool = True, memos: Memos | None = None) -> Solved | None:
    """The position's value for ``to_move`` where take-even proves it within ``plies`` moves: a
    loss (every column loses; the first is named), or a win with the column that reaches it;
    with a ``deadline``, then also where delayed take-even (:func:`parity_loss`) proves it in
    time (``losses`` False: only its wins are looked for, as when refuting the move before);
    ``memos`` keeps what delayed take-even proved for later calls (:data:`Memos`, :func:`bounded`)."""
    if not applies(rules):
        return None
    board = board.copy()
    if proves_loss(rules, board, to_move, to_move, plies):
        return Solved(-1, board.legal_moves()[0])
    for column in board.legal_moves():
        if _lost_after(rules, board, column, to_move, other(to_move), plies - 1):
            return Solved(1, column)
    if deadline is None:
        return None
    memos = {} if memos is None else bounded(memos)
    losing, winning = memos.setdefault(to_move, {}), memos.setdefault(other(to_move), {})
    known = _remembered(rules, board, to_move, losing, winning)
    if known is not None:
        return known
    for free in range(FREE_MOVES + 1):  # the cheap proof first; what it proved serves the next
        lost = parity_loss(rules, board, to_move, to_move, deadline, losing, free) if losses else False
        if lost is None:
            return None
        if lost:
            return Solved(-1, board.legal_moves()[0])
        # a move into an even column spends a free move; the moves with the fewest left go first
        tries = sorted((free - (board.heights[c] % 2 == 0), c) for c in board.legal_moves())
        for left, column in tries:
            if left < 0:  # out of free moves
                continue
            board.drop(column, to_move)
            outcome = rules.outcome_after_move(board)
            won = outcome == to_move if outcome is not None else \
                parity_loss(rules, board, other(to_move), other(to_move), deadline, winning, left)
            board.undo()
            if won is None:
                return None
            if won:
                return Solved(1, column)
    return None


def refutes(rules: RuleSet, board: Board, player: int, column: int, until: float,
            memos: Memos | None = None) -> bool:
    """Whether delayed take-even proves, by ``until``, that the opponent wins once ``player``
    has played ``column`` (the strong levels' check before they play a move). In "own, other,
    other, own in a row" it refutes in half a second moves of the opening that the search,
    which has to reach take-even's positions first, cannot refute in five."""
    after = board.copy()
    after.drop(column, player)
    if rules.outcome_after_move(after) is not None:
        return False
    proved = solve(rules, after, other(player), deadline=until, losses=False, memos=memos)
    return proved is not None and proved.value == 1
