"""A simulated person who types into the dialogue: the learner's simulated teacher, plus play.

`c4drake demo` uses it to run a whole session with nobody at the terminal:
the same `Dialogue`, the same robot, only the lines come from here. The
teacher (`c4drake.learn.teacher.SimulatedTeacher`) holds the truth rules, so every
answer is what an honest person holding those rules would give.
"""
from __future__ import annotations

import random
from collections.abc import Callable

from c4drake.game.board import RED, YELLOW, Board
from c4drake.game.rules import RuleSet
from c4drake.learn.teacher import SimulatedTeacher
from c4drake.search.engine import Engine
from c4drake.search.levels import Level

from .conversation import Phase
from .core import Dialogue


def drop_lines(board: Board) -> list[str]:
    """The lines a person types to build ``board``: bottom-up, so gravity holds."""
    return [f"{c}" if board[r, c] != RED else f"r {c}" for r, c in board.chips()]


class SimulatedPerson:
    """Answers every robot question from a `SimulatedTeacher` and plays with a search of the truth."""

    def __init__(self, teacher: SimulatedTeacher, truth: RuleSet, games: int = 1, level: str = "3",
                 person_level: Level = 1, seed: int = 0) -> None:
        self.teacher = teacher
        self.truth = truth
        self.games = games
        self.level = level
        self.person_level = person_level
        self.rng = random.Random(seed)
        self.queue: list[str] = []
        self.demo: Board | None = None
        self.elsewhere: Board | None = None  # the board shown for "the same way somewhere else"
        self.starts = 0
        self.looked_again = False  # asked where a chip is: looking again first, then the column typed
        self._engine: Engine | None = None

    def _demonstrate(self, d: Dialogue) -> Board | None:
        """The board of the next way (to win or to lose, as the robot asks) the teacher shows, or the same
        way somewhere else when the robot asks for that."""
        if d.elsewhere:
            assert d.learner is not None
            return self.teacher.show_elsewhere(d.learner.revision.seen_cells())
        shown = self.teacher.show(d.rules, d.asks)
        return None if shown is None else shown.board

    def reply(self, d: Dialogue) -> str:
        p = d.phase
        if p is Phase.PLAYERS:
            return str(self.teacher.players())
        if p is Phase.TURNS:
            return "y" if self.teacher.alternating() else "n"
        if p is Phase.OTHER_GAME:
            return "n"  # the teacher's game is not one this board supports
        if p is Phase.WHERE:
            assert d.pending is not None
            self.looked_again = not self.looked_again
            return "again" if self.looked_again else str(d.pending.column)
        if p is Phase.DEMONSTRATE:
            if not self.queue:
                if d.elsewhere and self.elsewhere is None:
                    self.elsewhere = self._demonstrate(d)
                    if self.elsewhere is None:
                        return "none"
                elif not d.elsewhere and self.demo is None:
                    self.demo = self._demonstrate(d)
                board = self.elsewhere if d.elsewhere else self.demo
                if board is None:
                    return "there is none"
                self.queue = ([] if d.demo_board.is_empty() else ["clear"]) + drop_lines(board) + ["done"]
            return self.queue.pop(0)
        if p is Phase.SEEN:
            seen_ok = d.seen == (self.elsewhere if d.elsewhere else self.demo)
            if seen_ok and d.elsewhere:
                self.elsewhere = None  # shown: another "somewhere else" is a new board
            return "y" if seen_ok else "n"
        if p is Phase.WHOSE:
            assert self.teacher.shown is not None
            return "y" if self.teacher.shown[1].player == YELLOW else "n"
        if p in (Phase.QUESTION, Phase.IMAGE):
            q = d.question
            assert q is not None
            return "y" if self.teacher.answer(q.board, q.player, q.asks) else "n"
        if p is Phase.STATE_BACK:
            assert d.condition is not None and d.example is not None
            ok = self.teacher.confirm(d.condition, d.example)
            self.demo = None
            return "y" if ok else "n"
        if p is Phase.KEEP_ANYWAY:
            return "y"  # nothing is lost: the most likely reading is kept, as the session does
        if p is Phase.IMAGE_BACK:
            cond, board = d.images[0]
            return "y" if self.teacher.confirm(cond, board) else "n"
        if p in (Phase.ANOTHER, Phase.LOSE_OFFER):
            asks = "loss" if p is Phase.LOSE_OFFER else d.asks
            shown = self.teacher.show(d.rules, asks)
            self.demo = None if shown is None else shown.board
            return "y" if self.demo is not None else "n"
        if p is Phase.PLAY_OFFER:
            return "y" if self.games > 0 else "n"
        if p is Phase.LEVEL:
            return self.level
        if p is Phase.STARTER:
            self.starts += 1
            return "me" if self.starts % 2 == 1 else "you"
        if p is Phase.MOVE:
            return str(self._move(d))
        if p is Phase.AGAIN:
            return "y" if d.games_played < self.games else "n"
        if p is Phase.QUIT_ASK:
            return "y"
        if p is Phase.RESUME:
            return "n"  # a demo starts afresh
        if p is Phase.GAMES:
            return "new"  # a demo teaches a game of its own
        return "quit"

    def _move(self, d: Dialogue) -> int:
        g = d.game
        assert g is not None
        if self._engine is None:
            self._engine = Engine(self.truth)
        choice = self._engine.choose(g.board, g.person, level=self.person_level, time_limit=0.5, rng=self.rng)
        return int(choice.column)


def run_scripted(d: Dialogue, person: SimulatedPerson, echo: Callable[[str], None],
                 max_lines: int = 5000) -> int:
    """Drive ``d`` with ``person``'s lines until it ends; each line is echoed as typed."""
    d.start()
    try:
        for _ in range(max_lines):
            if d.finished:
                return d.exit_code
            line = person.reply(d)
            echo(f"{d.prompt()}{line}")
            d.handle(line)
    finally:
        d.stop_thinking()
    raise RuntimeError(f"the demo did not finish within {max_lines} lines (phase: {d.phase.value})")


__all__ = ["SimulatedPerson", "drop_lines", "run_scripted"]
