"""Delayed take-even: the second player's strategy where it cannot answer on top at once.

After chips in two columns (the opening moves of a match in misère) plain
take-even (:mod:`c4drake.search.take_even`) never applies, but the second
player can wait until the first fills one of the two odd columns and then
fill the other. So the winner answers only into columns of odd height: on
top of the loser's move, or, where that move made an odd column even, into
another odd column, so that every column is even again as often as it can
be, and every position where all columns are even with the loser to move is
decided by take-even. It may also make a few moves of its own choice first
(``free``): with one, every two-chip opening of misère is proved.

The loser's moves are searched in full, the winner's are at most the odd
columns, so the tree stays small (in misère a few thousand positions after
the opening; with one free move up to about a million). The search runs in
the kernel (:mod:`c4drake.search.kernel_parity`) and keeps what it proved in
a table of its own, which an engine keeps from move to move and game to game.
"""
from __future__ import annotations

import time

import numpy as np

from c4drake.game.board import PLAYERS, YELLOW, Board, other
from c4drake.game.rules import RuleSet, bitboards
from c4drake.search import take_even
from c4drake.search.kernel_base import companion
from c4drake.search.results import Solved
from c4drake.search.tables import CompiledRules

FREE_MOVES = 1  # moves of its choice delayed take-even's winner may make before it answers in odd columns
MEMO_BITS = 20  # 2**20 slots of what was proved, 16 MB (the pure-Python copy: 2**16)
_WARM: list[bool] = []  # the compiled search is loaded once per process


class DelayedTakeEven:
    """Delayed take-even for one rule set of take-even's kind (:func:`take_even.applies`):
    the compiled search, and what it proved."""

    def __init__(self, rules: RuleSet, compiled: CompiledRules, memo_bits: int = MEMO_BITS) -> None:
        if not take_even.applies(rules):
            raise ValueError("delayed take-even needs rules of take-even's kind")
        self.rules = rules
        self.pure = compiled.pure
        self.tables = compiled.tables
        self.kernel = companion(compiled.kernel.__name__, "kernel_parity")
        slots = 2 << (min(memo_bits, 16) if self.pure else memo_bits)
        if self.pure:
            self.memo: list[int] | np.ndarray = [0] * slots
            self.cnt: list[int] | np.ndarray = [0, 0]
            self.ctrl: list[float] | np.ndarray = [0.0]
        else:
            self.memo = np.zeros(slots, np.int64)
            self.cnt = np.zeros(2, np.int64)  # positions searched (all calls), out of time
            self.ctrl = np.zeros(1, np.float64)  # the deadline

    def warm_up(self) -> None:
        """Load (or compile) the search before any clock starts, once per process."""
        if self.pure or _WARM:
            return
        board = Board(self.rules.rows, self.rules.columns)
        for loser in PLAYERS:  # one side at least can lose: the rules hold a way to win or to lose
            self.loss(board, loser, YELLOW, time.perf_counter() - 1.0)
            self._proved_lost(board, loser)
        self.clear()
        _WARM.append(True)

    @property
    def positions(self) -> int:
        """Positions searched since the engine was made (benches measure by it)."""
        return int(self.cnt[0])

    def clear(self) -> None:
        """Forget what was proved."""
        if self.pure:
            self.memo[:] = [0] * len(self.memo)
        else:
            self.memo.fill(0)

    def _sides(self, board: Board, loser: int) -> tuple[int, int, int]:
        """The loser's chip bits, the other side's, and the loser's index in the kernel."""
        yellow, red = bitboards(board)
        return (yellow, red, 0) if loser == YELLOW else (red, yellow, 1)

    def loss(self, board: Board, loser: int, to_move: int, deadline: float, free: int = 0) -> bool | None:
        """Whether ``loser`` is proved lost when the other side, after ``free`` moves of its
        choice, only ever answers into a column of odd height (see the module docstring);
        None when ``deadline`` (of ``time.perf_counter``) came first."""
        if not take_even.can_lose(self.rules, loser):
            return False
        lose, win, side = self._sides(board, loser)
        heights = list(board.heights) if self.pure else np.array(board.heights, np.int64)
        self.cnt[1] = 0
        self.ctrl[0] = deadline
        last = board.history[-1][1] if board.history else -1
        result = self.kernel.parity_loss(self.tables, self.memo, self.cnt, self.ctrl, lose, win, side,
                                         int(to_move == loser), heights, sum(board.heights), last, free)
        return None if result == self.kernel.OUT_OF_TIME else result == self.kernel.LOST

    def _proved_lost(self, board: Board, loser: int) -> bool:
        """Whether an earlier call proved ``loser``, to move, lost (with any number of free moves)."""
        lose, win, side = self._sides(board, loser)
        return any(self.kernel.known(self.tables, self.memo, lose, win, side, 1, free) == self.kernel.LOST
                   for free in range(FREE_MOVES + 1))

    def _remembered(self, board: Board, to_move: int) -> Solved | None:
        """The value of ``board`` where earlier calls proved it, or proved a move of it to win:
        a lookup, so a game's later moves are answered even when the proof would not be in time."""
        if self._proved_lost(board, to_move):
            return Solved(-1, board.legal_moves()[0])
        for column in board.legal_moves():
            board.drop(column, to_move)
            won = self.rules.outcome_after_move(board) is None and self._proved_lost(board, other(to_move))
            board.undo()
            if won:
                return Solved(1, column)
        return None

    def solve(self, board: Board, to_move: int, deadline: float, losses: bool = True,
              free_first: bool = False, replies: bool = False) -> Solved | None:
        """The position's value for ``to_move`` where plain take-even (:func:`take_even.solve`)
        or, by ``deadline``, delayed take-even proves it: a loss (the first column is named),
        or a win with the column that reaches it (``losses`` False: only wins are looked for,
        as when refuting the move before; ``free_first``: the winning move itself spends no
        free move, so that the reply to a move checked is any column, with ``FREE_MOVES`` after it).
        ``replies``: a loss is also proved where every move is refuted (:meth:`refutes`), which
        gives the winner's first answer for free: under a diagonal of three for yellow, red after
        "122" is proved lost so in under 3 s, where no proof with the free moves counted from the
        position itself finishes in 20 s. Proofs want it; in play each move is checked in turn."""
        plain = take_even.solve(self.rules, board, to_move)
        if plain is not None:
            return plain
        board = board.copy()
        known = self._remembered(board, to_move)
        if known is not None:
            return known
        for free in range(FREE_MOVES + 1):  # the cheap proof first; what it proved serves the next
            lost = self.loss(board, to_move, to_move, deadline, free) if losses else False
            if lost is None:
                return None
            if lost:
                return Solved(-1, board.legal_moves()[0])
            # a move into an even column spends a free move; the moves with the fewest left go first
            tries = sorted((free - (board.heights[c] % 2 == 0 and not free_first), c) for c in board.legal_moves())
            for left, column in tries:
                if left < 0:  # out of free moves
                    continue
                board.drop(column, to_move)
                outcome = self.rules.outcome_after_move(board)
                won = outcome == to_move if outcome is not None else \
                    self.loss(board, other(to_move), other(to_move), deadline, left)
                board.undo()
                if won is None:
                    return None
                if won:
                    return Solved(1, column)
        if losses and replies and all(self.refutes(board, to_move, c, deadline) for c in board.legal_moves()):
            return Solved(-1, board.legal_moves()[0])
        return None

    def refutes(self, board: Board, player: int, column: int, until: float) -> bool:
        """Whether delayed take-even proves, by ``until``, that the opponent wins once ``player``
        has played ``column`` (the strong levels' check before they play a move). In "own, other,
        other, own in a row" it refutes in a tenth of a second moves of the opening that the
        search, which has to reach take-even's positions first, cannot refute in five. The
        reply is any column, with a free move still to come: after "6306031641" yellow's 0 is
        refuted so (red's 3 into an even column, then red's free move) in 0.26 s; counted
        against the free move, nothing refutes it."""
        after = board.copy()
        after.drop(column, player)
        outcome = self.rules.outcome_after_move(after)
        if outcome is not None:  # the move ends the game: refuted where it loses on the spot
            return outcome == other(player)
        proved = self.solve(after, other(player), until, losses=False, free_first=True)
        return proved is not None and proved.value == 1
