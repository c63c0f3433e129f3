"""When the person says the rule stated back is wrong: find the wrong part, and revise that part only.

The stated-back example shows the pattern where no answer has tried it yet
(as far from the demonstration as the reading allows), so a reading that is
too wide about *where* the pattern counts shows itself there. After a "no" to
the statement the robot tests its conclusions one at a time, with boards that
each test one ("Is this one a win too?"): first the place (the place space
opens, :mod:`~c4drake.learn.places`; every earlier board is read again as
evidence about places, the robot may ask to see the pattern somewhere else
where it counts, and place questions follow until one place is left: each
shows the pattern at a placement not tried yet, or the pattern of a likely
smaller chip set with the reading's other chips turned the other colour,
which tells a chip that matters from a place that does not count); then
the answers the rest of the reading rests on, asked again (:class:`~c4drake.learn.rechecks.Rechecks`:
one answer given wrongly makes a chip matter or not, an empty cell needed,
a place or the winners wrong, and every question after it is built on that);
then whether the other colour wins the same way (last: its board is the
reading's pattern with the colours swapped, which only tests the winners once
the pattern is right). It revises what an answer refutes and states the rule
again. A rejected statement grows the budget to the place budget: its "no"
says the questions so far were not enough, whichever part turns out wrong.
"""
from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from c4drake.game.board import NAME, Board
from c4drake.learn.answers import AnswerLog
from c4drake.learn.composer import Composer
from c4drake.learn.empties import EmptyCells
from c4drake.learn.hypotheses import ANY, BOTH, COLUMN, PRIOR_EMPTY, ROW, SHOWN, VersionSpace
from c4drake.learn.places import Offset, Place, PlaceSpace
from c4drake.learn.questions import Lesson, Question, ShiftForm, question
from c4drake.learn.rechecks import AgainForm, Outlook, Rechecks
from c4drake.learn.wording import cell_words, shift_words

# chip sets kept beside the places: those at most CHIP_SLACK mismatches from the best, at most
# MAX_CHIP_SETS of them (answers read with only four places in mind may have blamed a chip)
CHIP_SLACK, MAX_CHIP_SETS = 2, 48
# place questions may also show the pattern of the likeliest other chip sets still standing (the
# reading's chips outside them turned to the other colour): this many, by weight
OTHER_CHIP_SETS = 3


class Reading(Protocol):
    """What a revision needs of the learner whose reading it revises (kept apart so neither imports the other)."""

    budget: int
    rows: int
    columns: int
    types: tuple[str, ...]
    lesson: Lesson
    own: list[tuple[int, int]]
    vs: VersionSpace
    empties: EmptyCells
    answers: AnswerLog
    composer: Composer
    history: list[tuple[Question, bool]]


@dataclass(frozen=True)
class PlaceForm:
    """A board with the reading's pattern at ``offsets`` only (from the demonstration's placement)."""

    offsets: frozenset[Offset]


class Revision:
    """The place questions and re-checks of one learner (see the module docstring)."""

    def __init__(self, learner: Reading, place_budget: int | None) -> None:
        self.learner = learner
        self.place_budget = place_budget
        self.places: PlaceSpace | None = None
        self.queued: list[Question] = []
        self.wants_place = False  # ask to be shown the pattern somewhere else where it counts
        self.rejections = 0
        self.colour_checked = False
        self.elsewhere: list[Board] = []  # boards shown where the pattern also counts
        # after an answer asked again came out the other way, no place question until the rule
        # read again is stated and refused: the corrected answer may be all that was wrong
        self.places_wait = False
        self.checks = Rechecks(learner)

    # -- what the reading's pattern is, and where it stands on a board ------------------------
    def chip_set(self) -> int:
        """Which demonstrated chips matter (a bitmask): the place space's reading once it is
        open, else the version space's."""
        if self.places is not None:
            return self.places.reading()[0]
        return self.learner.vs.pick(general=False)[2]

    def pattern(self, s: int | None = None) -> tuple[dict[tuple[int, int], int], list[tuple[int, int]], int]:
        """The chips of chip set ``s`` (default: the reading's; demonstrated cells -> colour), the
        reading's empty cells, and ``s``."""
        lr = self.learner
        s = self.chip_set() if s is None else s
        chips = {p: (lr.lesson.player if i < len(lr.own) else lr.lesson.opponent)
                 for i, p in enumerate(lr.vs.cells) if (s >> i) & 1}
        return chips, sorted(lr.empties.required | lr.empties.open), s

    def where(self, board: Board, player: int, s: int | None = None) -> set[Offset]:
        """The offsets at which chip set ``s`` (default: the reading's) stands on ``board`` for
        ``player``: the placements the board shows."""
        if player != self.learner.lesson.player:
            return set()
        _, empties, s = self.pattern(s)
        return self.learner.vs.offsets_matching(board, player, s, empties)

    def where_each(self, board: Board, player: int) -> list[set[Offset]]:
        """``where`` for each chip set of the place space, the board read once for all."""
        sets = self.places.chip_sets if self.places is not None else []
        if player != self.learner.lesson.player:
            return [set() for _ in sets]
        return self.learner.vs.offsets_matching_each(board, player, sets, self.pattern()[1])

    def offset_ranges(self, s: int | None = None) -> tuple[range, range]:
        """Row and column offsets that keep chip set ``s``'s pattern (default: the reading's) and
        the reading's empty cells on the board."""
        chips, empties, _ = self.pattern(s)
        cells = list(chips) + empties
        rows, cols = self.learner.rows, self.learner.columns
        return (range(-min(r for r, _ in cells), rows - max(r for r, _ in cells)),
                range(-min(c for _, c in cells), cols - max(c for _, c in cells)))

    def allowed(self) -> list[Offset]:
        """The offsets the current reading allows."""
        rows, cols = self.offset_ranges()
        if self.places is not None:
            place = self.places.reading()[1]
            return [(r, c) for r in rows for c in cols if place.allows((r, c))]
        t = self.learner.vs.pick(general=False)[0]
        return [(r, c) for r in rows for c in cols
                if t == ANY or (t == ROW and r == 0) or (t == COLUMN and c == 0) or (t == SHOWN and (r, c) == (0, 0))]

    def tried(self) -> set[Offset]:
        """Every offset at which a board shown so far had the reading's pattern."""
        out = {(0, 0)}
        for q, _ in self.learner.history:
            out |= self.where(q.board, q.player)
        return out

    # -- boards -----------------------------------------------------------------------------
    def board_at(self, offset: Offset) -> Board | None:
        """A board with the reading's pattern at ``offset`` and nowhere else, or None."""
        made = self._made_at(offset)
        return None if made is None else made.board

    def _made_at(self, offset: Offset, s: int | None = None):
        """The board of ``board_at``; with chip set ``s``, the pattern of ``s`` with the reading's
        other chips turned to the other colour (which tells a place from a chip)."""
        lr = self.learner
        chips, empties, _ = self.pattern()
        if s is not None:
            kept = self.pattern(s)[0]
            turned = {lr.lesson.player: lr.lesson.opponent, lr.lesson.opponent: lr.lesson.player}
            chips = {p: kept.get(p, turned[v]) for p, v in chips.items()} | kept
        dr, dc = offset
        clear = [(r + dr, c + dc) for r, c in empties]
        for variant in range(4):
            made = lr.composer.compose(chips, offset, clear, variant, player=lr.lesson.player)
            if made is not None and self.where(made.board, lr.lesson.player, s) == {offset}:
                return made
        return None

    def example(self) -> Board | None:
        """The stated-back example: the pattern where the reading allows it and no answer has
        tried it yet, as far from the tried placements as it can be (low rows first)."""
        tried = self.tried()

        def far(o: Offset) -> tuple:
            return (-min(abs(o[0] - t[0]) + abs(o[1] - t[1]) for t in tried), o[0], abs(o[1]), o[1])

        for offset in sorted(self.allowed(), key=far):
            board = self.board_at(offset)
            if board is not None:
                return board
        return None

    # -- after a rejected statement --------------------------------------------------------
    def reject(self) -> bool:
        """The person said the stated rule is wrong: test its conclusions one at a time, the place
        first (the place questions), then the answers the rest rests on (``Rechecks``), then
        whether the other colour wins the same way; False when nothing is left to try (the budget
        is spent, or every conclusion has been tested)."""
        lr = self.learner
        self.rejections += 1
        self.places_wait = False
        if self.place_budget is not None:
            lr.budget = max(lr.budget, self.place_budget)
        rows, cols = self.offset_ranges()
        if self.places is None and (len(rows) > 1 or len(cols) > 1):
            self.open_places()
            if not self.places.settled() and len(lr.history) < lr.budget:
                return True
        if len(lr.history) >= lr.budget:
            return False
        if (again := self.checks.start(lambda answers: outlook(self, answers))) is not None:
            self.queued.append(again)
            return True
        if not self.colour_checked:
            self.colour_checked = True
            return self._queue_colour_check()
        return False

    def _queue_colour_check(self) -> bool:
        lr = self.learner
        if lr.vs.pick(general=False)[1] != BOTH or "colour" not in lr.types:
            return False
        chips, empties, _ = self.pattern()
        swapped = {p: (lr.lesson.opponent if v == lr.lesson.player else lr.lesson.player) for p, v in chips.items()}
        made = lr.composer.compose(swapped, (0, 0), empties, 0, player=lr.lesson.opponent)
        if made is None:
            return False
        self.queued.append(question(lr.lesson, ("colour",), made, lr.lesson.opponent,
                                    "I swapped the colours, to check the other colour's way", ShiftForm(True, True, True)))
        return True

    def answered(self, q: Question, yes: bool) -> bool:
        """Take a place answer or an answer to a question asked again; False when ``q`` was
        neither (the learner reads it)."""
        if isinstance(q.form, AgainForm):
            if self.checks.answered(q, yes):
                self._read_again()
            elif (again := self.checks.next()) is not None:
                self.queued.append(again)
            return True
        if self.places is None or not isinstance(q.form, PlaceForm):
            return False
        self._record(q.board, q.player, yes)
        return True

    def read(self) -> None:
        """The learner has read an answer to one of its own questions: while the place space is
        open, it reads every answer again (the pattern, and so where it can stand, may have changed)."""
        if self.places is not None:
            self._open()

    def _place_evidence(self, q: Question, yes: bool) -> bool:
        """Whether an answer tells the place space something: the other colour's do not, nor a
        combined "no" that may blame a filled cell."""
        return q.player == self.learner.lesson.player and not (getattr(q.form, "filled", None) and not yes)

    def _read_again(self) -> None:
        """An answer asked again came out the other way: every answer is read again with the
        later one in its place (the place space too, where it is open)."""
        lr = self.learner
        lr.answers.replay([(q, yes) for q, yes in self.checks.counted() if not isinstance(q.form, PlaceForm)])
        if self.places is not None:
            self._open()
            self.places_wait = True

    def _record(self, board: Board, player: int, yes: bool) -> None:
        assert self.places is not None
        self.places.record(self.where_each(board, player), yes, self.where(board, player))

    def open_places(self) -> None:
        """The place space (see ``_open``); the budget grows, and the robot would like to see
        the pattern somewhere else where it counts."""
        self._open()
        if self.place_budget is not None:
            self.learner.budget = max(self.learner.budget, self.place_budget)
        self.wants_place = True

    def _open(self) -> None:
        """The place space: the chip sets still (nearly) consistent with the answers times every
        place, with every board asked so far read again as evidence about both."""
        lr = self.learner
        self.places = None  # the offsets and the pattern are the version space's
        vs = lr.vs
        m = np.where(vs.allowed, vs.miss, np.iinfo(np.int16).max).min(axis=(0, 1))
        weight = vs.weight.max(axis=(0, 1))
        # the chip sets nearly consistent with the answers, and the demonstration's own chips (with
        # and without the other colour's): a place the four readings missed may have been blamed on them
        whole = {vs.own_mask, vs.full} & {int(s) for s in vs.S[vs.allowed.any(axis=(0, 1))]}
        near = {int(i) for i in np.nonzero(m <= m.min() + CHIP_SLACK)[0]} | whole  # S[i] == i
        order = sorted(near, key=lambda i: (i not in whole, m[i], -weight[i], i))[:MAX_CHIP_SETS]
        chip_sets = [int(vs.S[i]) for i in order]
        # each chip set's own offsets: one with fewer chips goes where one with more would leave the
        # board (a row over red chips can also stand on the bottom row, where the row alone may not count)
        fits = [self.offset_ranges(c) for c in chip_sets]
        rows = range(min(r.start for r, _ in fits), max(r.stop for r, _ in fits))
        cols = range(min(c.start for _, c in fits), max(c.stop for _, c in fits))
        self.places = PlaceSpace(rows, cols, chip_sets, [float(weight[i]) for i in order], fits)
        for q, yes in self.checks.counted():
            if self._place_evidence(q, yes):
                self._record(q.board, q.player, yes)
        for board in self.elsewhere:
            self._record(board, lr.lesson.player, True)

    def next_question(self) -> Question | None:
        """A queued check, or the place question that splits the pairs still standing most evenly."""
        if self.queued:
            return self.queued.pop(0)
        if self.places is None or self.places.settled() or self.places_wait:
            return None
        lr, places = self.learner, self.places
        best, best_key = None, None

        def consider(offset: Offset, s: int | None) -> None:
            nonlocal best, best_key
            made = self._made_at(offset, s)
            if made is None:
                return
            split = places.split(self.where_each(made.board, lr.lesson.player))
            if split <= 1e-12:
                return
            far = min(abs(offset[0] - t[0]) + abs(offset[1] - t[1]) for t in places.seen)
            key = (-round(split, 9), s is not None, -far, offset)
            if best_key is None or key < best_key:
                best, best_key = (offset, s, made), key

        rows, cols = self.offset_ranges()  # where the reading's own pattern stays on the board
        for offset in places.offsets:
            if offset not in places.seen and offset[0] in rows and offset[1] in cols:
                consider(offset, None)
        # the other chip sets' boards: built only for the few that would split best if the board
        # showed their pattern and nothing else (a board for every chip set and offset would cost seconds)
        patterns = {c: self.pattern(c)[0] for c in places.chip_sets}
        for offset, s in likely_others(places, self.chip_set(), patterns):
            consider(offset, s)
        if best is None:
            return None
        offset, s, made = best
        words = f"I moved your pattern {shift_words(*offset) or 'back where you showed it'}"
        if s is not None:
            words += turned_words(self.pattern()[0], patterns[s], offset, lr.lesson)
        return question(lr.lesson, ("p1_translation",), made, lr.lesson.player, words, PlaceForm(frozenset({offset})))

    def shown_elsewhere(self, board: Board) -> bool:
        """The person showed the pattern somewhere else where it counts: that placement is allowed.
        False when the board does not show the reading's pattern at one new placement."""
        self.wants_place = False
        found = self.where(board, self.learner.lesson.player)
        if self.places is None or len(found) != 1 or found <= self.places.seen:
            return False
        self._record(board, self.learner.lesson.player, True)
        self.elsewhere.append(board.copy())
        return True

    def seen_cells(self) -> list[frozenset[tuple[int, int]]]:
        """The cells of the pattern's own chips at every placement seen so far (for "show me
        the same win somewhere else", which asks for one not among them)."""
        chips, _, _ = self.pattern()
        own = [p for p, v in chips.items() if v == self.learner.lesson.player]
        seen = self.places.seen if self.places is not None else self.tried()
        return [frozenset((r + dr, c + dc) for r, c in own) for dr, dc in seen]

    def place(self) -> Place | None:
        """The place the answers allow, once the place space is open."""
        return None if self.places is None else self.places.reading()[1]


def likely_others(places: PlaceSpace, reading: int, patterns: dict[int, dict[tuple[int, int], int]]
                  ) -> list[tuple[Offset, int]]:
    """The boards worth building for the ``OTHER_CHIP_SETS`` heaviest chip sets still standing
    besides the ``reading``'s: the offsets and chip sets whose pattern, shown there alone, would
    split the pairs still standing best (``patterns``: each chip set's chips)."""
    by_weight = sorted({int(k) for k in np.nonzero(places.alive)[0]}, key=lambda k: -float(places.weight[k].max()))
    others = [places.chip_sets[k] for k in by_weight if places.chip_sets[k] != reading][:OTHER_CHIP_SETS]
    ideal = []
    for s in others:
        standing = np.array([patterns[c].items() <= patterns[s].items() for c in places.chip_sets])
        ideal += [(float(v), offset, s) for v, offset in zip(places.splits_at_each_offset(standing), places.offsets)]
    return [(offset, s) for v, offset, s in sorted(ideal, key=lambda t: -t[0])[:OTHER_CHIP_SETS] if v > 1e-12]


def turned_words(chips: dict[tuple[int, int], int], kept: dict[tuple[int, int], int], offset: Offset,
                 lesson: Lesson) -> str:
    """The words for the reading's ``chips`` not in ``kept`` turned the other colour, where the board
    moved by ``offset`` has them (' and changed the red chip at row 2, column 3 into yellow')."""
    words = ""
    for colour, into in ((lesson.player, lesson.opponent), (lesson.opponent, lesson.player)):
        cells = [(r + offset[0], c + offset[1]) for (r, c), v in chips.items() if v == colour and (r, c) not in kept]
        if cells:
            words += f" and changed the {NAME[colour]} chip{'s' if len(cells) > 1 else ''} at {cell_words(cells)} into {NAME[into]}"
    return words


def place_anchors(place: Place, anchor: tuple[int, int], rows: range, cols: range) -> str | tuple:
    """A place as a rules file says it, for a pattern that stays on the board at offsets ``rows`` x
    ``cols``: "any" when it allows every such placement, else their anchors."""
    if place.rows >= frozenset(rows) and place.columns >= frozenset(cols):
        return "any"
    ar, ac = anchor
    return tuple((ar + dr, ac + dc) for dr in sorted(place.rows & frozenset(rows))
                 for dc in sorted(place.columns & frozenset(cols)))


def outlook(revision: Revision, answers: list[tuple[Question, bool]]) -> Outlook:
    """What ``answers`` make of the reading, read from the start on scratch copies (with the
    place space and the boards shown elsewhere, where it is open)."""
    lr = revision.learner
    vs, empties = lr.vs.scratch(), lr.empties.blank()
    log = AnswerLog(vs, empties).replay([(q, yes) for q, yes in answers if not isinstance(q.form, PlaceForm)])
    t, w, s = vs.pick(general=False)
    cells = frozenset(empties.required | empties.open)  # as stated; only the required ones are known
    needed = PRIOR_EMPTY ** len(empties.required)
    if revision.places is None:
        return Outlook((t, w, s, cells), vs.min_miss() + empties.contradictions, float(vs.weight[t, w, s]) * needed)
    scratch = copy.copy(lr)  # the learner's reading made again from ``answers``, for a revision of its own
    scratch.vs, scratch.empties, scratch.answers, scratch.history = vs, empties, log, list(answers)
    other = Revision(scratch, None)
    other.elsewhere = revision.elsewhere
    other._open()
    places = other.places
    assert places is not None
    chips, place = places.reading()
    weight = places.weight[places.chip_sets.index(chips), places.places.index(place)]
    return Outlook((chips, place.rows, place.columns, w, cells), int(places.miss.min()) + empties.contradictions,
                   float(weight) * needed)
