"""The active learner: one demonstration plus yes/no questions give a win condition.

``ConditionLearner`` is an incremental, UI-agnostic session: ask it for the
next question, show the person the board, feed back the yes/no answer, repeat
until it returns None, then read ``result()`` / ``describe()``. Questions are
made the paper's way: the demonstrated branch of the game tree is manipulated
(``translate``, ``add_action``, ``remove_action``) and turned back into a
board; every question board is a legal position (gravity, and chip counts
that alternating play from an empty board can reach).

What is learned (see ``hypotheses``): which demonstrated chips matter (yellow
= own, red = other), which nearby empty cells must stay empty, where the
pattern may be placed and whether red wins the same way. The version space of
hypotheses consistent with the answers is kept exactly (chips, placement and
winners explicitly; empty cells by group tests, and every earlier answer is
read again whenever those settle more cells); a question is only asked when
some remaining hypotheses say yes and others no, weighted by a prior that
demonstrated yellow chips matter and red ones are supports. Every question's board is the image of a branch made from the
demonstration's branch by the game tree's operations
(:mod:`~c4drake.learn.hypothetical`). The paper's order
is kept: first a combined placement-and-colour question expected to be "yes"
(the pattern moved diagonally with the colours swapped), then each yellow chip,
then one combined "clean" question (pattern moved, doubtful red chips taken
away, nearby empty cells filled) whose "no" is split into its parts. Boards
that a known condition already calls a win are never asked. Answers that
contradict every remaining hypothesis (a mistaken or noisy teacher), and
surprising "yes" answers (another way to win hiding on the board), are asked
again with another board; filler chips avoid same-colour blocks and lines so
that unlearned ways to win rarely hide there.

The parts: :mod:`~c4drake.learn.hypotheses` (the version space),
:mod:`~c4drake.learn.empties` (the empty cells' group tests),
:mod:`~c4drake.learn.composer` (legal boards for requested cells),
:mod:`~c4drake.learn.plain` and :mod:`~c4drake.learn.clean` (the questions
and how they are scored), :mod:`~c4drake.learn.answers` (the answers, read
again as more is known) and :mod:`~c4drake.learn.wording` (the phrases).
Whole sessions (pre-win questions, demonstrations, "is there another way to
win?") are :mod:`c4drake.learn.session`'s.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

from c4drake.game.board import EMPTY, NAME, RED, YELLOW, Board
from c4drake.game.gametree import GameTree
from c4drake.game.rules import Condition, RuleSet
from c4drake.learn.answers import AnswerLog
from c4drake.learn.clean import CleanQuestions
from c4drake.learn.composer import Composer
from c4drake.learn.empties import EmptyCells
from c4drake.learn.hypotheses import ANY, BOTH, ROW, SHOWN, Cell, VersionSpace
from c4drake.learn.plain import PlainQuestions
from c4drake.learn.questions import ALL, Candidate, Lesson, Question
from c4drake.learn.revision import Revision, place_anchors
from c4drake.learn.wording import describe, place_words, shape_name, unconfirmed

# the most questions per condition (the paper's limit), and the most once place questions
# open (a rule that counts only in some rows or columns has more to find out)
BUDGET, PLACE_BUDGET = 15, 20


@dataclass(frozen=True)
class Reading:
    """The most specific hypothesis still standing, as a condition's parts: ``cells``
    relative to ``anchor`` (where the demonstration has them), and the hypothesis's
    placement (T) and winners (W) classes."""

    cells: tuple[tuple[int, int, str], ...]
    anchor: Cell
    placement: int
    winners: int


class ConditionLearner:
    """Learns one condition from ``demo`` by asking questions: by default a way to win
    shown with yellow chips; ``lesson`` says whose chips show it and whether it wins or loses.

    ``known``: rules already learned; no question board is a win by them, so
    every answer is about the new condition. ``budget``: the most questions.
    ``question_types``: the types it may ask (the ablation removes some; a
    removed type leaves its part of the hypothesis at the most specific
    reading of the demonstration).
    """

    def __init__(self, demo: Board, known: RuleSet | None = None, budget: int = BUDGET,
                 question_types: Sequence[str] = ALL, tree: GameTree | None = None,
                 lesson: Lesson = Lesson(), place_budget: int | None = PLACE_BUDGET) -> None:
        """``tree``: the game the pre-win answers set up (default: two players taking turns on
        ``demo``'s board); the demonstration becomes a branch of it. ``place_budget``: the
        budget once place questions open (None: keep ``budget``)."""
        unknown = [t for t in question_types if t not in ALL]
        if unknown:
            raise ValueError(f"unknown question type {unknown[0]!r} (choose from {', '.join(ALL)})")
        who, way = NAME[lesson.player], "lose" if lesson.asks == "loss" else "win"
        if demo.count(lesson.player) == 0:
            raise ValueError(f"the demonstration has no {who} chip: show me a way for {who} to {way}")
        if known is not None and known.conditions and lesson.holds(known, demo, lesson.player):
            found = (known.losing_condition if lesson.asks == "loss" else known.winning_condition)(demo, lesson.player)
            raise ValueError(f"that board is already a {lesson.asks} by '{found.name}'; please show me a different "
                             f"way to {way}")
        self.demo = demo.copy()
        self.rows, self.columns = demo.rows, demo.columns
        self.known = known if known is not None and known.conditions else None
        self.budget = budget
        self.types = tuple(question_types)
        self.tree = tree or GameTree(2, True, self.columns, self.rows)
        if (self.tree.rows, self.tree.columns) != (self.rows, self.columns):
            raise ValueError(f"the demonstration is {self.rows} x {self.columns}, the game's board "
                             f"{self.tree.rows} x {self.tree.columns}")
        self.demo_branch = self.tree.from_board(demo, pad=True)
        self.lesson = lesson
        self.own = demo.chips(lesson.player)
        self.others = demo.chips(lesson.opponent)
        self.vs = VersionSpace(self.own, self.others, self.rows, self.columns, subject=lesson.player,
                               fix_own="p1_count" not in self.types, fix_other="p2_actions" not in self.types,
                               fix_shown="p1_translation" not in self.types, fix_colour="colour" not in self.types)
        self.empties = EmptyCells(demo, asked="either_actions" in self.types)
        self.composer = Composer(self.demo, self.demo_branch, self.known, lesson.asks)
        self.answers = AnswerLog(self.vs, self.empties)
        self.plain = PlainQuestions(self.demo, lesson, self.types, self.vs, self.empties, self.composer)
        self.clean = CleanQuestions(self.demo, lesson, self.types, self.vs, self.empties, self.composer, self.answers)
        self.history: list[tuple[Question, bool]] = []
        self._contradicted = 0
        self._reask: Question | None = None
        self._pending: Question | None = None
        self.revision = Revision(self, place_budget)

    @property
    def contradictions(self) -> int:
        """Answers that contradicted every remaining hypothesis or an earlier group test."""
        return self._contradicted + self.empties.contradictions

    # -- the session ---------------------------------------------------------------------
    def next_question(self) -> Question | None:
        """The next question to ask, or None when done (or the budget is spent)."""
        if self._pending is not None:
            return self._pending
        if len(self.history) >= self.budget:
            return None
        if (revised := self.revision.next_question()) is not None:
            self._pending = revised
            return revised
        cands = self._candidates()
        if not cands and self._reask is not None:
            self._reask = None
            cands = self._candidates()
        if not cands:
            return None
        best = min(cands, key=lambda c: c.score)
        self._pending = best.question
        return best.question

    def _candidates(self) -> list[Candidate]:
        """The questions that split the version space, scored by how evenly they split the
        (prior-weighted) hypotheses; a re-ask prefers the same question in another form.

        Clean combined questions rank before every other kind except in a re-ask, so the
        other kinds are only built when no clean one splits (and a re-ask builds clean
        ones only when nothing else splits): the same question wins, for less work.
        """
        if self._reask is None:
            return self.clean.scored() or self.plain.scored(None)
        return self.plain.scored(self._reask) or self.clean.scored()

    def answer(self, question: Question, yes: bool) -> None:
        """Record the person's answer to ``question`` (the one next_question gave)."""
        if question is not self._pending:
            raise ValueError("answer() must be given the question next_question() returned")
        self._pending = None
        yes = bool(yes)
        self.history.append((question, yes))
        if self.revision.answered(question, yes):
            return
        before = self.vs.min_miss()
        self.answers.add(question, yes)
        reasked = self._reask is not None
        self._reask = None
        if yes and question.expected is False and not reasked:
            # a surprising "yes" may come from another way to win on that board: check it
            self._reask = question
        if self.vs.min_miss() > before:
            # this answer contradicts every remaining hypothesis: ask it again another way
            self._contradicted += 1
            self._reask = question
        self.revision.read()

    def reject(self) -> bool:
        """The person said the rule stated back is wrong: the next questions look for the wrong
        part (see ``revision``); False when nothing is left to try."""
        return self.revision.reject()

    @property
    def wants_another_place(self) -> bool:
        """Whether the robot would like to see the pattern somewhere else where it counts."""
        return self.revision.wants_place

    def shown_elsewhere(self, board: Board) -> bool:
        """The person's answer to "Can you show me the same win somewhere else?"."""
        return self.revision.shown_elsewhere(board)

    def no_other_place(self) -> None:
        """The person's "no" to "Can you show me the same win somewhere else?": ask about places instead."""
        self.revision.wants_place = False

    # -- results ----------------------------------------------------------------------------
    def _reading(self) -> Reading:
        t, w, s = self.vs.pick(general=False)
        s = self.revision.chip_set()
        chips = [(p, "own" if i < len(self.own) else "other")
                 for i, p in enumerate(self.vs.cells) if (s >> i) & 1]
        empties = sorted(self.empties.required | self.empties.open)
        empty_set = set(empties)
        empties = [p for p in empties if (p[0] - 1, p[1]) not in empty_set]  # gravity implies the rest
        anchor = min(p for p, kind in chips if kind == "own")
        cells = [(r - anchor[0], c - anchor[1], kind) for (r, c), kind in chips]
        cells += [(r - anchor[0], c - anchor[1], "empty") for r, c in empties]
        return Reading(tuple(cells), anchor, t, w)

    def result(self) -> Condition:
        """The most specific condition consistent with every answer so far."""
        reading = self._reading()
        ar, ac = reading.anchor
        if reading.placement == ANY:
            anchors: Any = "any"
        elif reading.placement == SHOWN:
            anchors = ((ar, ac),)
        elif reading.placement == ROW:
            anchors = tuple((ar, c) for c in range(self.columns))
        else:
            anchors = tuple((r, ac) for r in range(self.rows))
        if (place := self.revision.place()) is not None:
            anchors = place_anchors(place, reading.anchor, *self.revision.offset_ranges())
        players = (YELLOW, RED) if reading.winners == BOTH else (self.lesson.player,)
        extra = {"description": self.describe(), "questions": len(self.history),
                 "learned_from": self.demo.to_text()}
        if self.lesson.asks == "loss":
            return Condition.losing(shape_name(reading.cells), reading.cells, anchors, players, extra)
        return Condition(shape_name(reading.cells), reading.cells, anchors, players, extra)

    def describe(self) -> str:
        """The condition in words, e.g. "four yellow chips in a column, anywhere; red wins the same way"."""
        reading = self._reading()
        where = None
        if (place := self.revision.place()) is not None:
            rows, cols = self.revision.offset_ranges()
            ar, ac = reading.anchor
            where = place_words([ar + r for r in sorted(place.rows) if r in rows],
                                [ac + c for c in sorted(place.columns) if c in cols],
                                [ar + r for r in rows], [ac + c for c in cols])
        return describe(reading.cells, reading.anchor, reading.placement, reading.winners, self.lesson.player,
                        self.lesson.asks, where)

    def example_board(self) -> Board:
        """A legal board that the learned condition decides as shown: the pattern where the
        reading allows it and no answer has tried it yet (``revision``), else where shown."""
        if (far := self.revision.example()) is not None:
            return far
        reading = self._reading()
        ar, ac = reading.anchor
        assign = {(ar + dr, ac + dc): {"own": self.lesson.player, "other": self.lesson.opponent, "empty": EMPTY}[kind]
                  for dr, dc, kind in reading.cells}
        for variant in range(4):
            made = self.composer.compose(assign, (0, 0), (), variant)
            if made is not None and not self.composer.known_win(made.board, self.lesson.player):
                return made.board
        return self.demo.copy()

    def unconfirmed(self) -> list[str]:
        """What the questions did not settle (the most specific reading was kept)."""
        out = unconfirmed(self.vs, self.empties.open, self.empties.asked, self.lesson.player, self.lesson.asks)
        if self.revision.places is not None and not self.revision.places.settled():
            out.append("exactly where the pattern counts")
        return out


__all__ = ["ConditionLearner"]
