"""Pondering: the robot thinks about its next move while the person thinks about theirs.

A strong level's move is a deepening's guess checked for a loss in what is
left of its limit (:meth:`Engine._guarded`); some losing moves take longer to
refute than that, and proving the move that holds takes longer still. A person
takes seconds, often minutes, over a move, and the robot's second core is idle
all that time. So while the person is to move, a :class:`Ponderer` takes the
person's likely replies in turn and, in the position each one makes, checks the
move the robot's search would pick there: a move proved to lose is dropped and
the next pick checked; a move proved not to lose settles that reply; where the
pick's check runs out of time, the next pick is checked as well, since a move
proved to hold is played where the move's own check of the pick runs out. Each
round gives twice the previous round's time (``SLICES``) to twice as many
replies not yet settled, the likeliest first (by a short search): the person's
best reply gets most of a short think, every reply a share of a long one. When
the person drops a chip, the study stops and what it proved joins the engine's
memory (:mod:`c4drake.search.memory`): the losing moves are not played, and
where the move the search picks is not settled in the move's limit, a move
proved to hold is played instead.

It runs in a thread of its own with an engine of its own (its own tables, so
the robot's search is not disturbed): the search kernel releases the
interpreter lock, so the two run on two cores. Not in the classic game, whose
solver is shared by every engine of a process (and which has its book).
"""
from __future__ import annotations

import threading

from c4drake.game.board import Board, other
from c4drake.search.engine import Engine
from c4drake.search.memory import LossMemory

SLICES = (0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0)  # seconds for one check of one move, round by round
RANK_SHARE = 0.3  # of a slice, for the deepening that picks the robot's move in a position
RANK_TIME = 0.3  # seconds for ranking the person's replies
RANK_DEPTH = 6
GUESSES = 2  # picks in one position whose check may run out of time in one round


class Ponderer:
    """Studies the positions the person's reply may make, on an engine of its own."""

    def __init__(self, engine: Engine) -> None:
        self.engine = engine
        self.helper = Engine(engine.rules)
        self.found = LossMemory()  # what the study in progress proved (joins the engine's at stop)
        self.error: str | None = None  # why the last study stopped early, if it failed (it is only an aid)
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._studying: tuple[Board, int] | None = None  # the position of the study under way

    @staticmethod
    def applies(engine: Engine) -> bool:
        """Whether pondering can run beside ``engine``: compiled kernel, and not the classic game."""
        return engine.classic is None and not engine.compiled.pure

    @property
    def thinking(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    @property
    def studying(self) -> tuple[Board, int] | None:
        """The position (board, the robot) of the study under way or last made."""
        return self._studying

    def start(self, board: Board, robot: int) -> None:
        """Start thinking on ``board``, the person (``robot``'s opponent) to move; a study of the
        same position already under way goes on."""
        if self.thinking and self._studying == (board, robot):
            return
        self.stop()
        self._studying = (board.copy(), robot)
        self.found = LossMemory()
        self.found.update(self.engine.memory)  # what is known is not proved again
        self.error = None
        self._stop.clear()
        self._thread = threading.Thread(target=self._study, args=(board.copy(), robot), name="ponder", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        """Stop thinking; what was proved joins the engine's memory."""
        thread, self._thread = self._thread, None
        if thread is None:
            return
        self._stop.set()
        while thread.is_alive():  # a phase the study started after the last interrupt is cut short too
            self.helper.interrupt()
            thread.join(0.005)
        self.engine.memory.update(self.found)

    def wait(self, timeout: float) -> bool:
        """Wait until the study has settled every reply (True) or ``timeout`` seconds passed."""
        thread = self._thread
        if thread is not None:
            thread.join(timeout)
        return thread is None or not thread.is_alive()

    # -- the study (in the thread) ------------------------------------------------------
    def _study(self, board: Board, robot: int) -> None:
        try:
            self._rounds(board, robot)
        except Exception as e:  # a thread's fault would print a traceback over the dialogue
            self.error = f"{type(e).__name__}: {e}"

    def _rounds(self, board: Board, robot: int) -> None:
        rules = self.helper.rules
        person = other(robot)
        settled: set[int] = set()
        replies = self._ranked(board, person)
        for round_, limit in enumerate(SLICES):
            for reply in replies[:2 ** round_]:
                if self._stop.is_set():
                    return
                if reply in settled:
                    continue
                board.drop(reply, person)
                if rules.outcome_after_move(board) is not None or self._settle(board, robot, limit):
                    settled.add(reply)
                board.undo()
            if len(settled) == len(replies):
                return

    def _ranked(self, board: Board, person: int) -> list[int]:
        """The person's replies, the likeliest (by a short fixed-depth search) first."""
        s = self.helper.search
        s.start(RANK_TIME)
        values = s.root_values(s.position(board, person), RANK_DEPTH, use_tt=True)
        moves = board.legal_moves()
        return sorted(moves, key=lambda c: -values[c]) if values is not None else moves

    def _settle(self, board: Board, robot: int, limit: float) -> bool:
        """Check the robot's picks on ``board`` until one is proved to hold (True), every move is
        proved to lose (True), or ``GUESSES`` checks ran out of ``limit`` (False): after the
        deepening's pick, the next one, which the move plays where its own check of the pick runs
        out (five in a row, "6002444" then red's 6: yellow's pick, 4, is not settled in 30 s,
        while 3 is proved to hold in 5)."""
        s, found = self.helper.search, self.found
        unsettled: set[int] = set()  # picks whose check ran out of time
        while not self._stop.is_set():
            moves = [c for c in board.legal_moves() if c not in found.losing(board)]
            if not moves or found.holding(board) & set(moves):
                return True
            left = [c for c in moves if c not in unsettled]
            if not left or len(unsettled) >= GUESSES:
                return False
            s.start(RANK_SHARE * limit)
            deepened = s.deepen(s.position(board, robot), s.cells, left)
            if deepened.exact:  # the deepening reached the end: the best of the moves left is known
                if deepened.score >= 0:
                    found.hold(board, deepened.column)
                    return True
                for column in left:  # the best of them loses: all of them do
                    found.remember(board, column)
                continue
            loses = self.helper.loses(board, robot, deepened.column, limit)
            if loses is None:
                unsettled.add(deepened.column)
                continue
            if not loses:
                found.hold(board, deepened.column)
                return True
            found.remember(board, deepened.column)
        return False


def timed_study(ponderer: Ponderer, board: Board, robot: int, seconds: float) -> None:
    """Ponder on ``board`` for at most ``seconds`` (benches: a person who thinks that long)."""
    ponderer.start(board, robot)
    ponderer.wait(seconds)
    ponderer.stop()
