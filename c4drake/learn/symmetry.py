"""Symmetric images of a learned shape: asked about together, each "yes" a new condition.

The paper needs four demonstrations for the standard game although three are
turns of the first. Once a condition is confirmed, the robot proposes the
shape's images that it does not know yet: the left-right mirror, the quarter
turns and their mirrors where they differ, and, for a straight line of chips,
the other three line directions. Several images share one board where they fit
("Does this shape win too?"): a "no" settles them all, a "yes" is split into
questions about each. Winners (or losers) and places carry over: "anywhere"
stays anywhere, a fixed place is mirrored; a place that a turn cannot carry (a
row, a column or a fixed cell under a quarter turn) is not offered, so nothing
is claimed that was not asked.

Every board shown is made, like every other question, from the demonstration's
branch by the game tree's operations (:class:`~c4drake.learn.composer.Composer`).
"""
from __future__ import annotations

from collections.abc import Callable, Generator, Sequence
from dataclasses import dataclass, field

from c4drake.game.board import EMPTY, Board
from c4drake.game.rules import Condition, RuleSet
from c4drake.game.words import LINES, article, line_name
from c4drake.learn.composer import Composer
from c4drake.learn.hypotheses import ANY, BOTH, ONLY, SHOWN
from c4drake.learn.hypothetical import Assign
from c4drake.learn.questions import Lesson, Question, question
from c4drake.learn.wording import describe, shape_name

Cells = tuple[tuple[int, int, str], ...]
# (row, column) offset -> its image; the mirror first, then the turns and their mirrors
TRANSFORMS: tuple[tuple[str, Callable[[int, int], tuple[int, int]]], ...] = (
    ("mirrored", lambda r, c: (r, -c)),
    ("turned a quarter", lambda r, c: (c, -r)),
    ("turned half round", lambda r, c: (-r, -c)),
    ("turned three quarters", lambda r, c: (-c, r)),
    ("upside down", lambda r, c: (-r, c)),
    ("mirrored and turned a quarter", lambda r, c: (c, r)),
    ("mirrored and turned three quarters", lambda r, c: (-c, -r)),
)


def normalised(cells: Cells) -> Cells:
    """The cells shifted so the lowest row and the leftmost column are 0, in order."""
    r0 = min(r for r, _, _ in cells)
    c0 = min(c for _, c, _ in cells)
    return tuple(sorted((r - r0, c - c0, k) for r, c, k in cells))


@dataclass(frozen=True)
class Image:
    """One symmetric image of a condition: its cells and where it may be placed."""

    how: str
    cells: Cells
    anchors: str | tuple[tuple[int, int], ...]

    def placements(self, rows: int, columns: int) -> list[tuple[int, int]]:
        if self.anchors != "any":
            return list(self.anchors)
        rs = [r for r, _, _ in self.cells]
        cs = [c for _, c, _ in self.cells]
        return [(r, c) for r in range(-min(rs), rows - max(rs)) for c in range(-min(cs), columns - max(cs))]


def images(cond: Condition, columns: int) -> list[Image]:
    """The condition's symmetric images with a place that carries over, each shape once,
    the condition's own shape left out."""
    own = [(r, c) for r, c, k in cond.cells if k == "own"]
    line = line_name(own) if len(own) == len(cond.cells) else None
    found: dict[Cells, Image] = {normalised(cond.cells): Image("itself", cond.cells, cond.anchors)}
    if line is not None and cond.anchors == "any":
        for step, name in LINES:
            cells = tuple((k * step[0], k * step[1], "own") for k in range(len(own)))
            found.setdefault(normalised(cells), Image(f"as {article(name)}", normalised(cells), "any"))
    for how, move in TRANSFORMS:
        cells = tuple((*move(r, c), k) for r, c, k in cond.cells)
        if cond.anchors == "any":
            found.setdefault(normalised(cells), Image(how, normalised(cells), "any"))
        elif how == "mirrored":  # a fixed place is mirrored across the board's middle column
            anchors = tuple((r, columns - 1 - c) for r, c in cond.anchors)
            found.setdefault(normalised(cells), Image(how, cells, anchors))
    return [img for key, img in found.items() if img.how != "itself"]


@dataclass
class SymmetryQuestion:
    """A board showing ``images`` (each at one of its places), and the question about it."""

    images: tuple[Image, ...]
    question: Question


@dataclass
class Symmetry:
    """The proposals after one confirmed condition: which images were asked, and the answers."""

    source: Condition
    lesson: Lesson
    asked: list[tuple[SymmetryQuestion, bool]] = field(default_factory=list)
    found: list[Condition] = field(default_factory=list)
    examples: list[Board] = field(default_factory=list)  # per condition found, a board that shows it

    def add(self, img: Image, board: Board) -> None:
        self.found.append(image_condition(img, self.source, self.lesson))
        self.examples.append(board)


def _assign(img: Image, anchor: tuple[int, int], lesson: Lesson) -> Assign:
    ar, ac = anchor
    colour = {"own": lesson.player, "other": lesson.opponent, "empty": EMPTY}
    return {(ar + dr, ac + dc): colour[k] for dr, dc, k in img.cells}


def _fits(placed: Assign, more: Assign) -> bool:
    """``more`` shares no cell with ``placed`` and keeps a cell's distance from its chips."""
    for r, c in more:
        for dr in (-1, 0, 1):
            for dc in (-1, 0, 1):
                if (r + dr, c + dc) in placed:
                    return False
    return True


def board_for(group: Sequence[Image], composer: Composer, lesson: Lesson, rows: int, columns: int
              ) -> Question | None:
    """One board showing every image of ``group`` apart from the others (low, left to right),
    made by the tree's operations from the demonstration's branch; None when they do not fit."""
    placed: Assign = {}
    for img in group:
        for anchor in sorted(img.placements(rows, columns)):
            more = _assign(img, anchor, lesson)
            if all(0 <= r < rows and 0 <= c < columns for r, c in more) and _fits(placed, more):
                placed |= more
                break
        else:
            return None
    made = composer.compose(placed, (0, 0), (), 0, player=lesson.player, tries=4)
    if made is None:
        return None
    shapes = " and ".join(img.how for img in group)
    verb = "loses" if lesson.asks == "loss" else "wins"
    change = (f"I drew your shape {shapes}, each on its own, to see whether one of them {verb} too" if len(group) > 1
              else f"I drew your shape {shapes}, to see whether it {verb} too")
    return question(lesson, ("symmetry",), made, lesson.player, change, None)


def image_condition(img: Image, source: Condition, lesson: Lesson) -> Condition:
    """The image as a condition of its own: the source's winners (or losers), the image's place."""
    placement = ANY if img.anchors == "any" else SHOWN
    anchor = (0, 0) if img.anchors == "any" else img.anchors[0]
    who = BOTH if len(source.players) == 2 else ONLY
    extra = {"description": describe(img.cells, anchor, placement, who, lesson.player, lesson.asks),
             "from_symmetry": source.name}
    name = shape_name(img.cells)
    if source.is_loss:
        return Condition.losing(name, img.cells, img.anchors, source.players, extra)
    return Condition(name, img.cells, img.anchors, source.players, extra)


def proposing(source: Condition, lesson: Lesson, demo: Board, composer_for: Callable[[RuleSet], Composer],
              known: RuleSet) -> Generator[Question, bool, Symmetry]:
    """The questions about ``source``'s images (module docstring), one at a time: each is
    yielded and the person's answer sent back; the images confirmed come back as conditions.
    ``known`` holds every rule known so far, ``source`` too; ``composer_for(rules)`` makes
    boards that none of ``rules`` already decides."""
    rows, columns = demo.rows, demo.columns
    out = Symmetry(source, lesson)
    pending = [img for img in images(source, columns)
               if not any(_same_shape(img, c) for c in known.conditions)]

    def settle(group: list[Image]) -> Generator[Question, bool, None]:
        if not group:
            return
        rules = RuleSet(known.conditions + out.found, rows, columns)
        q = board_for(group, composer_for(rules), lesson, rows, columns)
        if q is None:  # they do not fit on one board: two smaller groups
            if len(group) > 1:
                half = (len(group) + 1) // 2
                yield from settle(group[:half])
                yield from settle(group[half:])
            return
        yes = yield q
        out.asked.append((SymmetryQuestion(tuple(group), q), yes))
        if not yes:
            return  # a "no" settles every image on the board
        if len(group) == 1:
            out.add(group[0], q.board)
            return
        before = len(out.found)
        for img in group[:-1]:
            yield from settle([img])
        if len(out.found) == before:  # none of the others won, so the "yes" was for the last one
            out.add(group[-1], q.board)
        else:
            yield from settle(group[-1:])

    yield from settle(pending)
    return out


class Proposal:
    """The proposals after one confirmed condition, asked one at a time (the dialogue waits for
    each answer): ``question`` is the one to ask, None once ``result`` is known."""

    def __init__(self, steps: Generator[Question, bool, Symmetry]) -> None:
        self._steps = steps
        self.question: Question | None = None
        self.result: Symmetry | None = None
        self._advance(lambda: next(self._steps))

    def answer(self, yes: bool) -> None:
        """The person's answer to ``question``."""
        if self.question is None:
            raise ValueError("no symmetry question is waiting for an answer")
        self._advance(lambda: self._steps.send(bool(yes)))

    def _advance(self, step: Callable[[], Question]) -> None:
        try:
            self.question = step()
        except StopIteration as done:
            self.question, self.result = None, done.value


def propose(source: Condition, lesson: Lesson, demo: Board, composer_for: Callable[[RuleSet], Composer],
            known: RuleSet, ask: Callable[[Question], bool]) -> Symmetry:
    """Every question of :func:`proposing` asked at once with ``ask``."""
    proposal = Proposal(proposing(source, lesson, demo, composer_for, known))
    while proposal.question is not None:
        proposal.answer(ask(proposal.question))
    assert proposal.result is not None
    return proposal.result


def _same_shape(img: Image, cond: Condition) -> bool:
    return normalised(img.cells) == normalised(cond.cells) and (img.anchors == "any") == (cond.anchors == "any")
