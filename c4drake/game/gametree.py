"""The extensive-form game behind the board: branches of alternating column actions.

The robot reasons over a game tree, as in Ayub & Wagner (2020): a *branch* is
the sequence of actions (columns) the players took, player 1 (yellow) first.
A demonstration shows the winner's chips but not the order nor, usually, the
opponent's moves, so a step's action may be unknown (``None``). The paper's
three manipulation functions (:mod:`c4drake.game.operations`) turn the
demonstrated branch into hypothetical branches, and ``branch_to_board`` turns
each into the board picture the person is asked about; ``board_to_branch``
goes the other way. docs/gametree.md states these rules for anyone replaying
a question.

Ordering semantics (they matter for gravity): known chips land in step order,
so a later step in a column sits on top of an earlier one.

Unknown-step fill policy (``branch_to_board``): every known step is played
first, in order; then each unknown step, in order, is dropped into the column
farthest from the protected player's chips (distance in columns, capped at 2
so that all "far enough" columns tie), ties broken by the lower stack, then
the leftmost column. Because unknown chips land after all known chips they
never move a known chip, and columns holding a protected chip are used only
when no other column has room.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable, Iterator, Sequence

from c4drake.game.board import RED, YELLOW, Board


class GameTreeError(ValueError):
    """An impossible manipulation or conversion; the message says why."""


@dataclass(frozen=True)
class Step:
    """One move: ``player`` drops into column ``action`` (None = not known)."""

    player: int
    action: int | None

    def __str__(self) -> str:
        return f"P{self.player}:{'?' if self.action is None else self.action}"


@dataclass(frozen=True)
class Branch:
    """An immutable path from the root of the game tree: steps from player 1 on."""

    steps: tuple[Step, ...] = ()
    rows: int = 6
    columns: int = 7
    alternating: bool = True

    def __post_init__(self) -> None:
        if self.alternating:
            for i, s in enumerate(self.steps):
                want = YELLOW if i % 2 == 0 else RED
                if s.player != want:
                    raise GameTreeError(f"step {i + 1} is by player {s.player}, but players alternate from player 1")
        for i, s in enumerate(self.steps):
            if s.action is not None and not 0 <= s.action < self.columns:
                raise GameTreeError(f"step {i + 1}: action {s.action} is not a column 0..{self.columns - 1}")

    def __len__(self) -> int:
        return len(self.steps)

    def __iter__(self) -> Iterator[Step]:
        return iter(self.steps)

    def actions(self, player: int) -> list[int | None]:
        """That player's actions in order (None where unknown)."""
        return [s.action for s in self.steps if s.player == player]

    def known(self, player: int) -> list[int]:
        return [a for a in self.actions(player) if a is not None]

    def unknown_count(self) -> int:
        return sum(1 for s in self.steps if s.action is None)

    def with_steps(self, steps: Sequence[Step]) -> "Branch":
        return Branch(tuple(steps), self.rows, self.columns, self.alternating)

    def __str__(self) -> str:
        return " ".join(str(s) for s in self.steps) or "(root)"


@dataclass(frozen=True)
class GameTree:
    """The skeleton the pre-win questions give: players, turn order, actions."""

    players: int = 2
    alternating: bool = True
    columns: int = 7
    rows: int = 6
    # kept for display: the actions every node offers
    actions: tuple[int, ...] = field(init=False)

    def __post_init__(self) -> None:
        if self.players != 2:
            raise GameTreeError(f"Connect Four variants need 2 players, got {self.players}")
        if self.columns < 1 or self.rows < 1:
            raise GameTreeError(f"board must be at least 1 x 1, got {self.rows} x {self.columns}")
        object.__setattr__(self, "actions", tuple(range(self.columns)))

    def player_at(self, depth: int) -> int:
        """Who moves at ``depth`` (0 = the root) when players alternate from player 1."""
        return YELLOW if depth % 2 == 0 else RED

    def branch(self, moves: Iterable[int | None] | str = ()) -> Branch:
        """A branch from a move string / list, players alternating from player 1."""
        steps = []
        for i, m in enumerate(moves):
            a = None if m is None or m == "?" else int(m)
            steps.append(Step(self.player_at(i), a))
        return Branch(tuple(steps), self.rows, self.columns, self.alternating)

    def to_board(self, branch: Branch, protect: int = YELLOW) -> Board:
        return branch_to_board(branch, protect=protect)

    def from_board(self, board: Board, pad: bool = False) -> Branch:
        return board_to_branch(board, pad=pad)


# -- branch <-> board --------------------------------------------------------

def _fill_column(board: Board, protect: int) -> int:
    """The fill policy's column for one unknown chip (see the module docstring)."""
    protected_cols = {c for _, c in board.chips(protect)}
    best, best_key = -1, None
    for c in board.legal_moves():
        dist = min((abs(c - pc) for pc in protected_cols), default=2)
        key = (c in protected_cols, -min(dist, 2), board.heights[c], c)
        if best_key is None or key < best_key:
            best, best_key = c, key
    if best < 0:
        raise GameTreeError("the board is full: no column left for an unknown action")
    return best


def branch_to_board(branch: Branch, protect: int = YELLOW) -> Board:
    """The board the branch leads to (gravity); unknown actions by the fill policy.

    Raises GameTreeError when a known action hits a full column.
    """
    board = Board(branch.rows, branch.columns)
    for i, s in enumerate(branch.steps):
        if s.action is not None:
            if not board.can_drop(s.action):
                raise GameTreeError(f"step {i + 1}: column {s.action} is already full")
            board.drop(s.action, s.player)
    for s in branch.steps:
        if s.action is None:
            board.drop(_fill_column(board, protect), s.player)
    return board


def board_to_branch(board: Board, pad: bool = False, effort: int = 20000) -> Branch:
    """Some alternating sequence from player 1 that produces exactly ``board``.

    With ``pad`` the sequence may contain unknown steps where a player has no
    chip to play (a demonstration need not be a real game position); the
    branch's board then has those unknown chips added by the fill policy.
    Raises GameTreeError naming why no sequence exists.
    """
    rows, cols = board.rows, board.columns
    stacks = [[int(board.grid[r, c]) for r in range(board.heights[c])] for c in range(cols)]
    ny, nr = board.count(YELLOW), board.count(RED)
    if not pad and not (ny == nr or ny == nr + 1):
        raise GameTreeError(f"no alternating game gives this board: yellow has {ny} chips and red {nr} "
                            f"(yellow moves first, so it must have as many as red or one more)")
    total = ny + nr
    if not pad and total and not any(st and st[0] == YELLOW for st in stacks):
        raise GameTreeError("no alternating game from yellow gives this board: yellow moves first, "
                            "but no column has a yellow chip at the bottom")
    order: list[int | None] | None = None if pad else _earliest_deadline_order(stacks, total)
    if order is None:
        order = _search_order(stacks, total, pad, effort)
    if order is None:
        raise GameTreeError("no alternating game from yellow gives this board: the chips' order in the columns "
                            "cannot alternate (e.g. a red chip under yellow's only chips)")
    steps = [Step(YELLOW if i % 2 == 0 else RED, a) for i, a in enumerate(order)]
    return Branch(tuple(steps), rows, cols, True)


def _earliest_deadline_order(stacks: list[list[int]], total: int) -> list[int | None] | None:
    """Greedy schedule: each turn, the chip of the mover's colour whose column is most pressed.

    A chip's deadline is the last turn of its colour that still leaves room for
    the chips above it; taking the earliest deadline first finds an order
    whenever the column stacks allow one in the cases that matter here, and the
    exhaustive search below backs it up.
    """
    deadlines = []
    for stack in stacks:
        d = [0] * len(stack)
        nxt = total
        for i in range(len(stack) - 1, -1, -1):
            want = 0 if stack[i] == YELLOW else 1
            t = nxt - 1
            if t % 2 != want:
                t -= 1
            if t < 0:
                return None
            d[i] = nxt = t
        deadlines.append(d)
    pos = [0] * len(stacks)
    order: list[int | None] = []
    for t in range(total):
        player = YELLOW if t % 2 == 0 else RED
        best, best_key, best_d = -1, None, total + 1
        for c, stack in enumerate(stacks):
            i = pos[c]
            if i < len(stack) and stack[i] == player:
                # earliest deadline first; on a tie, the column that then offers the opponent a chip
                key = (deadlines[c][i], 0 if i + 1 < len(stack) and stack[i + 1] != player else 1)
                if best_key is None or key < best_key:
                    best, best_key, best_d = c, key, deadlines[c][i]
        if best < 0 or best_d < t:
            return None
        order.append(best)
        pos[best] += 1
    return order


def _search_order(stacks: list[list[int]], total: int, pad: bool, limit: int = 20000) -> list[int | None] | None:
    """Depth-first search for an alternating order (unknown steps allowed with ``pad``)."""
    cols = len(stacks)
    dead: set[tuple[tuple[int, ...], int]] = set()
    order: list[int | None] = []
    budget = [limit]
    order_cols = sorted(range(cols), key=lambda c: -len(stacks[c]))

    def search(pos: list[int], placed: int, pads: int) -> bool:
        if placed == total:
            return True
        key = (tuple(pos), pads)
        if key in dead or budget[0] <= 0:
            return False
        budget[0] -= 1
        player = YELLOW if (placed + pads) % 2 == 0 else RED
        for c in order_cols:
            if pos[c] < len(stacks[c]) and stacks[c][pos[c]] == player:
                pos[c] += 1
                order.append(c)
                if search(pos, placed + 1, pads):
                    return True
                order.pop()
                pos[c] -= 1
        if pad and pads < total + 1:
            order.append(None)
            if search(pos, placed, pads + 1):
                return True
            order.pop()
        dead.add(key)
        return False

    return order if search([0] * cols, 0, 0) else None


def is_legal_position(board: Board, effort: int = 20000) -> bool:
    """True when some alternating game from an empty board reaches ``board``
    (a small ``effort`` answers fast and may miss a few hard-to-order boards)."""
    stacks = tuple(tuple(int(v) for v in board.grid[:board.heights[c], c]) for c in range(board.columns))
    return is_legal_stacks(stacks, effort)


def is_legal_stacks(stacks: Sequence[Sequence[int]], effort: int = 20000) -> bool:
    """``is_legal_position`` for column stacks (bottom chip first), without building a
    board or a branch: the learner checks thousands of candidate layouts."""
    ny = sum(st.count(YELLOW) for st in stacks)
    nr = sum(st.count(RED) for st in stacks)
    if not (ny == nr or ny == nr + 1):
        return False
    total = ny + nr
    if total and not any(st and st[0] == YELLOW for st in stacks):
        return False
    last = YELLOW if total % 2 else RED
    if total and not any(st and st[-1] == last for st in stacks):
        return False  # the last move's chip must lie on top of some column: no search needed
    lists = [list(st) for st in stacks]
    return (_earliest_deadline_order(lists, total) is not None
            or _search_order(lists, total, False, effort) is not None)


__all__ = ["GameTree", "Branch", "Step", "GameTreeError", "branch_to_board", "board_to_branch", "is_legal_position",
           "is_legal_stacks"]
