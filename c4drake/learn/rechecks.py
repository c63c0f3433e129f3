"""Answers asked again: after a rejected statement, the answers the reading rests on, one at a time.

One answer given wrongly makes a chip matter or not, an empty cell needed, a
place or the winners wrong, and every question after it is built on that; so
after the person says the stated rule is wrong (:mod:`c4drake.learn.revision`),
the answers the reading rests on are asked again, the likeliest wrong first.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Protocol

from c4drake.learn.questions import Question

# how often a person's answer is taken to be wrong, only to rank the answers worth asking again
SLIP = 0.05


class Asked(Protocol):
    """What the re-checks need of the learner: the questions it asked, with their answers."""

    history: list[tuple[Question, bool]]


@dataclass(frozen=True)
class AgainForm:
    """An earlier question asked again, the same board: ``index`` is its place in the learner's history."""

    index: int


@dataclass(frozen=True)
class Outlook:
    """What a list of answers makes of the reading: ``key`` (equal keys, the same rule stated),
    how many of the answers it takes to be wrong, and how plausible it is before any answer."""

    key: tuple
    wrong: int
    prior: float


class Rechecks:
    """The answers a reading rests on, asked again one at a time after a rejected statement.

    An answer the reading rests on is one that, given the other way, would change
    it (which chips matter, which empty cells must stay empty, where the pattern
    counts, who wins) or would leave fewer answers contradicted. The likeliest
    one to be wrong is asked first: the one whose other reading is the most
    plausible before any answer (a "yes" that dropped a needed chip, a "no" that
    made an empty cell needed, lead to unlikely readings), each answer that
    reading still contradicts counting as another slip (``SLIP``). When the
    answer asked again differs, the later one stands: the rejected statement
    already says something was wrong, and the first answer explains it (asking
    a third time was measured to cost more than it saves). Every answer is then
    read again from the start, the later one in its place (the learner is
    deterministic); while they agree, the next one is asked.
    """

    def __init__(self, learner: Asked) -> None:
        self.learner = learner
        self.later: dict[int, bool] = {}  # history index -> the answer asked again that stands in its place
        self.checked: set[int] = set()  # history indices asked again
        self.suspects: list[int] = []  # still to ask again, likeliest to be wrong first

    def counted(self) -> list[tuple[Question, bool]]:
        """The answers that count, in order: questions asked again count once, with the later answer."""
        return [(q, self.later.get(i, yes)) for i, (q, yes) in enumerate(self.learner.history)
                if not isinstance(q.form, AgainForm)]

    def start(self, outlook: Callable[[list[tuple[Question, bool]]], Outlook]) -> Question | None:
        """After a rejected statement: rank the answers the reading rests on by what ``outlook``
        makes of the answers with each one the other way; the first one, asked again."""
        indices = [i for i, (q, _) in enumerate(self.learner.history) if not isinstance(q.form, AgainForm)]
        pairs = self.counted()
        now = outlook(pairs)
        ranked = []
        for k, i in enumerate(indices):
            if i in self.checked:
                continue
            q, yes = pairs[k]
            other = outlook(pairs[:k] + [(q, not yes)] + pairs[k + 1:])
            if other.key != now.key or other.wrong < now.wrong:
                ranked.append((-other.prior * (SLIP / (1 - SLIP)) ** other.wrong, i))
        self.suspects = [i for _, i in sorted(ranked)]
        return self.next()

    def next(self) -> Question | None:
        """The next suspect answer's question, asked again (None when none is left)."""
        if not self.suspects:
            return None
        i = self.suspects.pop(0)
        self.checked.add(i)
        q = self.learner.history[i][0]
        return replace(q, change=f"I ask about an earlier board again, to check that answer ({q.change})",
                       form=AgainForm(i))

    def answered(self, q: Question, yes: bool) -> bool:
        """Take an answer to a question asked again; True when it differs from the one that counted."""
        assert isinstance(q.form, AgainForm)
        i = q.form.index
        before = self.later.get(i, self.learner.history[i][1])
        self.later[i] = yes
        if yes == before:
            return False
        self.suspects = []
        return True
