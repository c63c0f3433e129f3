"""The paper's three manipulations of a branch, and their exact meaning on the board.

Ayub & Wagner's robot makes every hypothetical board it asks about by
manipulating the demonstrated branch of the game tree: ``Translate(Tree, p, l)``,
``AddAction(x, p)``, ``RemoveAction(x, p)``. These are those functions, made
precise enough that anyone can replay a question from its list of operations
(``c4drake tree apply``; docs/gametree.md states the same rules in prose):

* **Known chips count from the bottom.** A branch's board plays every known
  step in order, so in each column the known chips sit at rows 0, 1, ... in
  step order; the chips of unknown steps come after all of them (see
  :func:`c4drake.game.gametree.branch_to_board`). ``depth`` always counts known
  chips of that column from the bottom: depth 0 is the bottom, depth k the row
  just above the column's first k known chips.
* ``translate(player, offset)``: every known action of ``player`` moves
  ``offset`` columns (positive: to the right as the person sees the board).
  Refused when any would leave the board.
* ``remove_action(column, player[, depth])``: ``player``'s known chip in
  ``column`` (the topmost one, or the one at ``depth``) is taken out: its step
  becomes unknown, so turns still alternate; the chips above it fall one row,
  and the unknown step's chip is placed later by the fill policy unless an
  ``add_action`` takes the step again.
* ``add_action(column, player[, depth])``: ``player`` gets a chip in
  ``column`` at ``depth`` (default: on top of the column's known chips); the
  known chips at and above that row rise one row. It reuses ``player``'s first
  unknown step that comes after the known chip below that row and before the
  one at it (so the chip lands there); else it inserts a new step there,
  together with one unknown step of the other player so that turns keep
  alternating (a step added at the end of the branch needs no partner unless
  the other player is to move).
* An operation that names a column off the board, a player other than 1 or 2,
  a depth outside ``0..known chips of the column`` or a chip that is not there
  is refused with a :class:`~c4drake.game.gametree.GameTreeError` saying which;
  a branch whose known actions overfill a column has no board (the error comes
  when the board is made).

In JSON (the teaching transcript, ``tree apply --ops``) an operation is a list:
``["translate", player, offset]``, ``["remove_action", column, player]`` or
``["remove_action", column, player, depth]``, ``["add_action", column, player]``
or ``["add_action", column, player, depth]``.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Iterable, Sequence

from c4drake.game.board import NAME, RED, YELLOW, other
from c4drake.game.gametree import Branch, GameTreeError, Step

KINDS = ("translate", "remove_action", "add_action")


def _name(player: int) -> str:
    return NAME.get(player, str(player))


def _check_player(player: int, call: str) -> None:
    if player not in (YELLOW, RED):
        raise GameTreeError(f"{call}: player must be 1 (yellow) or 2 (red), got {player!r}")


def _check_column(branch: Branch, column: int, call: str) -> None:
    if not 0 <= column < branch.columns:
        raise GameTreeError(f"{call}: column {column} is off the board (0..{branch.columns - 1})")


def _known_in_column(branch: Branch, column: int) -> list[int]:
    """Indices of the known steps in ``column``, bottom chip first."""
    return [i for i, s in enumerate(branch.steps) if s.action == column]


def translate(branch: Branch, player: int, offset: int) -> Branch:
    """Shift every known action of ``player`` by ``offset`` columns (refused off the board)."""
    call = f"translate({player}, {offset:+d})"
    _check_player(player, call)
    steps = []
    for i, s in enumerate(branch.steps):
        if s.player == player and s.action is not None:
            a = s.action + offset
            if not 0 <= a < branch.columns:
                raise GameTreeError(f"{call} moves {_name(player)}'s action {s.action} (step {i + 1}) to column "
                                    f"{a}, off the board (0..{branch.columns - 1})")
            steps.append(Step(player, a))
        else:
            steps.append(s)
    return branch.with_steps(steps)


def remove_action(branch: Branch, action: int, player: int, depth: int | None = None) -> Branch:
    """Make ``player``'s known chip in column ``action`` (its topmost, or the one at ``depth``)
    unknown; its step stays, so turns still alternate."""
    call = f"remove_action({action}, {player}{'' if depth is None else f', {depth}'})"
    _check_player(player, call)
    _check_column(branch, action, call)
    known = _known_in_column(branch, action)
    if depth is None:
        mine = [i for i in known if branch.steps[i].player == player]
        if not mine:
            raise GameTreeError(f"{call}: {_name(player)} has no action in column {action}")
        index = mine[-1]
    else:
        if not 0 <= depth < len(known):
            raise GameTreeError(f"{call}: column {action} has {len(known)} known chip(s), none at depth {depth}")
        index = known[depth]
        if branch.steps[index].player != player:
            raise GameTreeError(f"{call}: the chip at depth {depth} of column {action} is "
                                f"{_name(branch.steps[index].player)}'s, not {_name(player)}'s")
    steps = list(branch.steps)
    steps[index] = Step(player, None)
    return branch.with_steps(steps)


def add_action(branch: Branch, action: int, player: int, depth: int | None = None) -> Branch:
    """Give ``player`` a chip in column ``action`` at ``depth`` known chips from the bottom
    (default: on top), reusing an unknown step of theirs where one fits (module docstring)."""
    call = f"add_action({action}, {player}{'' if depth is None else f', {depth}'})"
    _check_player(player, call)
    _check_column(branch, action, call)
    known = _known_in_column(branch, action)
    if depth is None:
        depth = len(known)
    if not 0 <= depth <= len(known):
        raise GameTreeError(f"{call}: column {action} has {len(known)} known chip(s); depth must be 0..{len(known)}")
    lo = known[depth - 1] + 1 if depth > 0 else 0            # first step index the chip may take ...
    hi = known[depth] if depth < len(known) else len(branch.steps)  # ... and the first it may not
    steps = list(branch.steps)
    for i in range(lo, hi):
        if steps[i].player == player and steps[i].action is None:
            steps[i] = Step(player, action)
            return branch.with_steps(steps)
    if not branch.alternating:
        steps.insert(lo, Step(player, action))
        return branch.with_steps(steps)
    mover = YELLOW if lo % 2 == 0 else RED
    if lo == len(steps):  # at the end nothing follows, so only a missing turn needs filling
        steps += ([] if mover == player else [Step(mover, None)]) + [Step(player, action)]
    elif mover == player:
        steps[lo:lo] = [Step(player, action), Step(other(player), None)]
    else:
        steps[lo:lo] = [Step(mover, None), Step(player, action)]
    return branch.with_steps(steps)


@dataclass(frozen=True)
class Operation:
    """One manipulation, as the transcript stores it: ``kind`` and its arguments in the
    functions' order (translate: player, offset; the others: column, player[, depth])."""

    kind: str
    args: tuple[int, ...]

    def apply(self, branch: Branch) -> Branch:
        return {"translate": translate, "remove_action": remove_action, "add_action": add_action}[self.kind](
            branch, *self.args)

    def to_json(self) -> list[Any]:
        return [self.kind, *self.args]

    def __str__(self) -> str:
        return f"{self.kind}({', '.join(map(str, self.args))})"


def op(kind: str, *args: int) -> Operation:
    """An operation, checked for shape (not yet against a branch)."""
    return parse_operation([kind, *args], "operation")


def parse_operation(item: Any, where: str = "operation") -> Operation:
    """A JSON operation (see the module docstring), or ValueError saying what is wrong."""
    if not isinstance(item, list) or not item or not isinstance(item[0], str):
        raise ValueError(f"{where}: must be a list starting with one of {', '.join(KINDS)}")
    kind, args = item[0], item[1:]
    if kind not in KINDS:
        raise ValueError(f"{where}: unknown operation {kind!r} (use {', '.join(KINDS)})")
    sizes = (2,) if kind == "translate" else (2, 3)
    if len(args) not in sizes:
        shape = "player, offset" if kind == "translate" else "column, player[, depth]"
        raise ValueError(f"{where}: {kind} takes {shape}, got {len(args)} argument(s)")
    for i, a in enumerate(args):
        if isinstance(a, bool) or not isinstance(a, int):
            raise ValueError(f"{where}: argument {i + 1} of {kind} must be an integer, got {a!r}")
    return Operation(kind, tuple(args))


def parse_operations(items: Any) -> list[Operation]:
    """A JSON list of operations; ValueError naming the first bad one."""
    if not isinstance(items, list):
        raise ValueError("operations: must be a list of operations")
    return [parse_operation(item, f"operation {i + 1}") for i, item in enumerate(items)]


def apply_operations(branch: Branch, operations: Iterable[Operation]) -> Branch:
    """The branch that the operations make, in order, from ``branch``."""
    for i, operation in enumerate(operations):
        try:
            branch = operation.apply(branch)
        except GameTreeError as e:
            raise GameTreeError(f"operation {i + 1} ({operation}): {e}") from None
    return branch


def describe(operations: Sequence[Operation]) -> str:
    """The calls in the paper's notation, for `why` in the dialogue and for logs."""
    return ", ".join(str(o) for o in operations) or "(no change)"
