"""What a strong level learned from the games it lost: its moves proved to lose, by position.

With more than a few chips on the board a strong level's move is a
deepening's guess, checked for a loss in what is left of the move's limit;
some losing moves take far longer to refute than that, and the engine would
play them again in the same position, so a person (or a match's opponent) who
found a win could repeat it. Under the standard rules plus a 2x2 square
`perfect` lost two games of a match as yellow after "0133" by playing 1; the
walk back from the end of the first proves that 1 lost in under 60 s (in 30 s
it gets as far as yellow's 4 after "013311"). After a lost game
:meth:`LossMemory.learn` proves, from the robot's last move back, which of its
moves lost; each one proved is refuted at once the next time the position is
met (the strong levels' check before they play a move). Knowing that 1 lost
is not knowing what holds: the next game played 5, which lost as well (only 3
holds). So at each of the robot's moves the walk studies the other moves in
the position the opponent's reply reached, and remembers those proved lost;
where every move there is, the position is lost, and so is the move that led
to it (the reply refuted it), often far sooner than a proof of that move
alone: in house's "65335512253535" (yellow lost) no 30 s check settles
yellow's 5 after "6533", while every yellow move after "653355" is proved
lost in under 6 s. How far the walk gets depends on the clock: one 60 s
run ended knowing 1, 2, 5 and 6 lost after "0133" (the next game plays 3,
the one move that holds), and 0, 1, 4 and 5 after "6533"; later runs on the
same machine, slower, needed 90 s for the first, and in 60 s learned neither
"0133"'s 1 nor "6533"'s 5 (the walk without the study learned "0133"'s 1 in
those 60 s, and then played 5 there, which loses as well).

What was learned is kept beside the game's rules file (:data:`SUFFIX`), so
that it outlives the session: a file of its own, since the rules file holds
only what the person taught (the spec's format). It names the rules it was
proved under, and is used only with those. The memory also holds the moves
proved not to lose (by the walk, the study, and pondering:
:mod:`c4drake.search.ponder`), for the session only: a proof that a move holds
is used where the move's own check runs out of time, which is rare enough that
a file is not worth it.
"""
from __future__ import annotations

import json
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from c4drake.game.board import Board, BoardError, other
from c4drake.game.rules import RuleSet
from c4drake.game.storage import write_json

FORMAT = "c4drake.memory/1"
SUFFIX = ".memory.json"  # beside the rules file: game.json's memory is game.memory.json
MAX_BYTES = 8 << 20

# (board, player to move, column, seconds): is the move proved to lose? None: not settled (Engine.loses)
Loses = Callable[[Board, int, int, float], bool | None]


class LossMemory:
    """The moves proved to lose, by the position they were played in."""

    def __init__(self) -> None:
        self._lost: dict[Board, set[int]] = {}
        self._holds: dict[Board, set[int]] = {}  # moves proved not to lose (not saved)

    def __len__(self) -> int:
        return sum(len(columns) for columns in self._lost.values())

    def losing(self, board: Board) -> frozenset[int]:
        """The columns proved to lose on ``board``."""
        return frozenset(self._lost.get(board, ()))

    def holding(self, board: Board) -> frozenset[int]:
        """The columns proved not to lose on ``board``."""
        return frozenset(self._holds.get(board, ()))

    def update(self, other_memory: LossMemory) -> None:
        """Also know every move ``other_memory`` knows."""
        for mine, theirs in ((self._lost, other_memory._lost), (self._holds, other_memory._holds)):
            for board, columns in theirs.items():
                mine.setdefault(board, set()).update(columns)

    def remember(self, board: Board, column: int) -> None:
        """Note that ``column`` loses on ``board``."""
        self._lost.setdefault(board.copy(), set()).add(column)

    def hold(self, board: Board, column: int) -> None:
        """Note that ``column`` does not lose on ``board``."""
        self._holds.setdefault(board.copy(), set()).add(column)

    def lost(self, board: Board) -> bool:
        """Whether every move on ``board`` is proved to lose: the position itself is lost."""
        moves = board.legal_moves()
        return bool(moves) and self.losing(board).issuperset(moves)

    def learn(self, rules: RuleSet, loses: Loses, game: Board, side: int, until: float) -> int:
        """From the end of the lost ``game`` back, each of ``side``'s moves proved lost is
        remembered, and the walk stops at the first move not proved so, since proofs only get
        harder further back. A move is proved lost in one of two ways: every move in the position
        the reply reached is proved lost (:meth:`study`, on half the time left before ``until``:
        the reply refuted it), or ``loses`` proves it alone (on half of what the study left; the
        game's last move and the first one checked get the whole time left). What time is left
        at the end goes to the study of the earliest position where a move was proved lost.
        Returns how many moves were learned, those of the studies with them."""
        board = game.copy()
        learned = 0
        earliest: Board | None = None  # the earliest position where side's move is proved lost
        while board.history:
            row, column = board.history[-1]
            mine = int(board.grid[row, column]) == side
            outcome = rules.outcome_after_move(board) if mine else None
            board.undo()  # the position the move was played in
            if not mine:
                continue
            left = until - time.perf_counter()
            if left <= 0:
                break
            if outcome is not None:  # the game's last move, which lost it on the spot
                proved = outcome == other(side)
            elif earliest is None:
                proved = self._check(loses, board, side, column, left)
            else:
                # the walk stops at the first move it does not prove, so earliest is the position the
                # reply to this move reached: where every move there loses, so does this one
                learned += self.study(loses, earliest, side, time.perf_counter() + left / 2, whole=True)
                half = (until - time.perf_counter()) / 2
                proved = self.lost(earliest) or self._check(loses, board, side, column, half)
            if not proved:
                break
            self.remember(board, column)
            earliest = board.copy()
            learned += 1
        if earliest is not None:
            learned += self.study(loses, earliest, side, until)
        return learned

    def study(self, loses: Loses, board: Board, side: int, until: float, whole: bool = False) -> int:
        """Check ``side``'s moves on ``board`` not known to lose yet, sharing the time left before
        ``until`` among them; remember those proved lost. With ``whole`` it stops at the first
        move not proved lost: the question is whether the position is lost. Returns how many
        were proved."""
        found = 0
        columns = [c for c in board.legal_moves() if c not in self.losing(board)]
        for k, column in enumerate(columns):
            left = until - time.perf_counter()
            if left <= 0:
                break
            if self._check(loses, board, side, column, left / (len(columns) - k)):
                found += 1
            elif whole:
                break
        return found

    def _check(self, loses: Loses, board: Board, side: int, column: int, seconds: float) -> bool:
        """Whether ``loses`` proves ``column`` lost on ``board``; remembered, and so is a proof that
        it holds (the walk's and the study's are proofs too)."""
        verdict = loses(board, side, column, seconds)
        if verdict:
            self.remember(board, column)
        elif verdict is False:
            self.hold(board, column)
        return bool(verdict)

    # -- the file ---------------------------------------------------------
    def save(self, path: Path, rules: RuleSet) -> None:
        """Atomic and checked (`c4drake.game.storage`): a failure keeps the previous file and names this one."""
        lost = [{"board": board.to_text(), "columns": sorted(columns)} for board, columns in self._lost.items()]
        write_json(path, {"format": FORMAT, "rules": _proved_under(rules), "lost": lost})

    @classmethod
    def read(cls, path: Path, rules: RuleSet) -> LossMemory:
        """The memory in ``path`` if it was learned under ``rules`` (else empty); ValueError saying
        why it cannot be read (OSError when the file cannot)."""
        if path.stat().st_size > MAX_BYTES:
            raise ValueError(f"more than {MAX_BYTES} bytes")
        memory = cls()
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
            if not isinstance(data, dict) or data.get("format") != FORMAT:
                raise ValueError(f"not a {FORMAT} file")
            if data["rules"] != _proved_under(rules):
                return memory
            for entry in data["lost"]:
                board = Board.from_text(entry["board"], rules.rows, rules.columns)
                columns = [int(c) for c in entry["columns"]]
                if not all(board.can_drop(c) for c in columns):
                    raise ValueError(f"a move that cannot be played on {'/'.join(board.to_text())}")
                memory._lost[board] = set(columns)
        except (UnicodeDecodeError, json.JSONDecodeError, RecursionError) as e:
            raise ValueError(f"not JSON ({type(e).__name__})") from None
        except (KeyError, TypeError, AttributeError) as e:
            raise ValueError(f"a part is missing or of the wrong kind ({type(e).__name__}: {e})") from None
        except BoardError as e:
            raise ValueError(f"a board: {e}") from None
        return memory


def _proved_under(rules: RuleSet) -> dict[str, Any]:
    """What a memory's moves were proved under: the board and the conditions (not the game's name)."""
    return {key: value for key, value in rules.to_dict().items() if key in ("board", "conditions")}
