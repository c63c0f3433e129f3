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
on top (two odd columns after the opening), :mod:`c4drake.search.delayed` searches
take-even delayed: the second player answers in an odd column only, until
every column is even again. Rules of any other kind get None.
"""
from __future__ import annotations

import functools

from c4drake.game.board import PLAYERS, Board, other
from c4drake.game.rules import RuleSet, bit, bitboards
from c4drake.search.results import Solved

PLIES = 2  # how far :func:`solve` looks for a take-even position: one move each, at most 49 checks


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


def solve(rules: RuleSet, board: Board, to_move: int, plies: int = PLIES) -> Solved | None:
    """The position's value for ``to_move`` where take-even proves it within ``plies`` moves: a
    loss (every column loses; the first is named), or a win with the column that reaches it
    (delayed take-even, :class:`c4drake.search.delayed.DelayedTakeEven`, proves more)."""
    if not applies(rules):
        return None
    board = board.copy()
    if proves_loss(rules, board, to_move, to_move, plies):
        return Solved(-1, board.legal_moves()[0])
    for column in board.legal_moves():
        if _lost_after(rules, board, column, to_move, other(to_move), plies - 1):
            return Solved(1, column)
    return None
