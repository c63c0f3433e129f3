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
demonstrated yellow chips matter and red ones are supports. The paper's order
is kept: first a combined placement-and-colour question expected to be "yes"
(the pattern moved diagonally with the colours swapped), then each yellow chip,
then one combined "clean" question (pattern moved, doubtful red chips taken
away, nearby empty cells filled) whose "no" is split into its parts. Boards
that a known condition already calls a win are never asked. Answers that
contradict every remaining hypothesis (a mistaken or noisy teacher), and
surprising "yes" answers (another way to win hiding on the board), are asked
again with another board; filler chips avoid same-colour blocks and lines so
that unlearned ways to win rarely hide there.

Whole sessions (pre-win questions, demonstrations, "is there another way to
win?") are :mod:`c4drake.learn.session`'s.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Iterable, Sequence

import numpy as np

from c4drake.game.board import EMPTY, NAME, RED, YELLOW, Board, other
from c4drake.game.gametree import Branch, GameTree, board_to_branch
from c4drake.game.rules import Condition, RuleSet
from c4drake.learn.composer import Composer
from c4drake.learn.empties import EmptyCells
from c4drake.learn.hypotheses import ANY, BOTH, PRIOR_EMPTY, ROW, SHOWN, Evaluation, VersionSpace
from c4drake.learn.wording import cell_words, describe, noun_at, shape_name, shift_words, unconfirmed

ALL: tuple[str, ...] = ("p1_count", "p1_translation", "p2_actions", "either_actions", "colour")
Cell = tuple[int, int]


@dataclass
class Question:
    """One yes/no question: "Is this (hypothetical) board a win for yellow/red?"

    ``kind`` is the main question type (one of ``ALL``), ``kinds`` every type
    the board tests at once; ``calls`` are the game-tree manipulations that
    turn the demonstrated branch into ``branch``, in a person-readable form.
    """

    kind: str
    branch: Branch
    board: Board
    player: int
    calls: list[str]
    text: str
    change: str
    kinds: tuple[str, ...] = ()
    form: tuple = field(default=(), repr=False)
    evaluation: Evaluation | None = field(default=None, repr=False, compare=False)
    empty_test: frozenset = field(default=frozenset(), repr=False)
    at: tuple[int, int] = field(default=(0, 0), repr=False)
    base: Any = field(default=None, repr=False, compare=False)
    expected: bool | None = field(default=None, repr=False, compare=False)


@dataclass
class _Candidate:
    score: tuple
    question: Question


class ConditionLearner:
    """Learns one win condition from ``demo`` (a yellow win) by asking questions.

    ``known``: rules already learned; no question board is a win by them, so
    every answer is about the new condition. ``budget``: the most questions.
    ``question_types``: the types it may ask (the ablation removes some; a
    removed type leaves its part of the hypothesis at the most specific
    reading of the demonstration).
    """

    def __init__(self, demo: Board, known: RuleSet | None = None, budget: int = 15,
                 question_types: Sequence[str] = ALL) -> None:
        unknown = [t for t in question_types if t not in ALL]
        if unknown:
            raise ValueError(f"unknown question type {unknown[0]!r} (choose from {', '.join(ALL)})")
        if demo.count(YELLOW) == 0:
            raise ValueError("the demonstration has no yellow chip: show me a way for yellow to win")
        if known is not None and known.conditions and known.is_win(demo, YELLOW):
            raise ValueError(f"that board is already a win by '{known.winning_condition(demo, YELLOW).name}'; "
                             "please show me a different way to win")
        self.demo = demo.copy()
        self.rows, self.columns = demo.rows, demo.columns
        self.known = known if known is not None and known.conditions else None
        self.budget = budget
        self.types = tuple(question_types)
        self.tree = GameTree(2, True, self.columns, self.rows)
        self.demo_branch = board_to_branch(demo, pad=True)
        self.yellow = demo.chips(YELLOW)
        self.red = demo.chips(RED)
        self.vs = VersionSpace(self.yellow, self.red, self.rows, self.columns,
                               fix_yellow="p1_count" not in self.types, fix_red="p2_actions" not in self.types,
                               fix_shown="p1_translation" not in self.types, fix_colour="colour" not in self.types)
        self.empties = EmptyCells(demo, asked="either_actions" in self.types)
        self.history: list[tuple[Question, bool]] = []
        self._h1_log: list[tuple] = []
        self._joint: list[tuple] = []
        self._asked_forms: set[tuple[frozenset, frozenset, tuple[int, int] | None]] = set()
        self._contradicted = 0
        self._reask: Question | None = None
        self._pending: Question | None = None
        self._other_matches: dict[tuple, list[np.ndarray]] = {}
        self.composer = Composer(self.rows, self.columns, self.known)

    def _demo_assign(self) -> dict[Cell, int]:
        return {p: YELLOW for p in self.yellow} | {p: RED for p in self.red}

    def _calls(self, board: Board, shift: int = 0) -> list[str]:
        """The manipulations that turn the demonstrated branch into ``board``'s, readable."""
        calls: list[str] = []
        stacks = [[int(self.demo.grid[r, c]) for r in range(self.demo.heights[c])] for c in range(self.columns)]
        if shift and all(0 <= c + shift < self.columns for c in range(self.columns) if stacks[c]):
            for p in (YELLOW, RED):
                if self.demo.count(p):
                    calls.append(f"translate({p}, {shift:+d})")
            moved = [[] for _ in range(self.columns)]
            for c in range(self.columns):
                if stacks[c]:
                    moved[c + shift] = stacks[c]
            stacks = moved
        for c in range(self.columns):
            want = [int(board.grid[r, c]) for r in range(board.heights[c])]
            have = stacks[c]
            k = 0
            while k < min(len(want), len(have)) and want[k] == have[k]:
                k += 1
            for v in reversed(have[k:]):
                calls.append(f"remove_action({c}, {v})")
            for v in want[k:]:
                calls.append(f"add_action({c}, {v})")
        return calls

    def _question(self, kinds: tuple[str, ...], board: Board, player: int, change: str, form: tuple,
                  shift: int = 0, empty_test: Iterable[Cell] = ()) -> Question:
        return Question(kind=kinds[0], branch=board_to_branch(board), board=board, player=player,
                        calls=self._calls(board, shift), text=f"Is this a win for {NAME[player]}?",
                        change=change, kinds=kinds, form=form, empty_test=frozenset(empty_test))

    # -- candidate questions ---------------------------------------------------------
    def _live_chips(self) -> dict[Cell, int]:
        """The demonstrated chips that may still matter (those known not to are left out)."""
        return {p: (YELLOW if i < len(self.yellow) else RED) for i, p in enumerate(self.vs.cells)
                if self.vs.bit_status(i) != "out"}

    def _offsets(self, chips: Iterable[Cell], per_kind: int = 3) -> list[tuple[int, int]]:
        """Translations that keep the chips on the board, nearest first, per direction."""
        chips = list(chips)
        rs = [r for r, _ in chips]
        cs = [c for _, c in chips]
        out: dict[int, list[tuple[int, int]]] = {0: [], 1: [], 2: []}
        for dr in range(-min(rs), self.rows - max(rs)):
            for dc in range(-min(cs), self.columns - max(cs)):
                if (dr, dc) == (0, 0):
                    continue
                kind = 0 if dr == 0 else 1 if dc == 0 else 2
                out[kind].append((dr, dc))
        chosen = []
        for kind in out:
            out[kind].sort(key=lambda t: (abs(t[0]) + abs(t[1]), t[0] < 0, abs(t[1]), t[1] < 0))
            chosen += out[kind][:per_kind]
        return chosen

    def _translation_candidates(self, variant: int) -> Iterable[tuple[Question, int]]:
        parts = self.vs.open_parts()
        can_t = "p1_translation" in self.types and parts["T"]
        can_w = "colour" in self.types and parts["W"]
        if not (can_t or can_w):
            return
        live = self._live_chips()
        ny = len(self.yellow)
        # also the pattern without the red chips still in doubt: moving it where they would
        # fall off the board (or need other supports) asks about them at the same time
        sure = {p: v for p, v in live.items()
                if v == YELLOW or self.vs.bit_status(ny + self.red.index(p)) == "in"}
        plans = [(live, (0, 0))] if can_w else []
        if can_t:
            plans += [(live, t) for t in self._offsets(live)]
            if len(sure) < len(live):
                plans += [(sure, t) for t in self._offsets(sure) if t not in self._offsets(live)]
        def moved(cells: Iterable[Cell], dr: int, dc: int) -> list[Cell]:
            return [(r + dr, c + dc) for r, c in cells if 0 <= r + dr < self.rows and 0 <= c + dc < self.columns]

        for chips, (dr, dc) in plans:
            for swap in ((False, True) if can_w else (False,)):
                if (dr, dc) == (0, 0) and not swap:
                    continue
                assign = {}
                for (r, c), v in chips.items():
                    assign[(r + dr, c + dc)] = other(v) if swap else v
                # the open empty cells travel with the pattern and stay empty, so that the
                # answer says where the pattern may go whatever those cells turn out to need
                if len(moved(self.empties.open, dr, dc)) < len(self.empties.open):
                    continue
                clear = moved(self.empties.required, dr, dc) + moved(self.empties.open, dr, dc)
                if (dr, dc) != (0, 0):
                    clear += [p for p in self.yellow if p not in assign]
                board = self.composer.compose(assign, clear, variant, player=RED if swap else YELLOW)
                if board is None:
                    continue
                kinds: tuple[str, ...] = ()
                words = []
                if (dr, dc) != (0, 0):
                    kinds += ("p1_translation",)
                    what = "the whole pattern" if len(chips) == len(live) else "the pattern without its doubtful red chips"
                    words.append(f"I moved {what} " + shift_words(dr, dc))
                if swap:
                    kinds += ("colour",)
                    words.append("I swapped the colours (red now has yellow's chips)")
                yield self._question(kinds, board, RED if swap else YELLOW, " and ".join(words),
                                     ("shift", dr == 0, dc == 0, swap), shift=dc if dr == 0 else 0), variant

    def _count_candidates(self, variant: int) -> Iterable[tuple[Question, int]]:
        """One yellow chip changed into red. When asking again (after a surprising answer)
        and the pattern is known to go anywhere, the same change on a moved copy, so the
        rest of the board (and any other way to win on it) differs."""
        if "p1_count" not in self.types:
            return
        offsets = [(0, 0)]
        if self._reask is not None and self._reask.kind == "p1_count":
            alive_t = self.vs.alive.any(axis=(1, 2))
            if alive_t[ANY] and alive_t.sum() == 1:
                offsets += self._offsets(self._live_chips(), per_kind=2)
        for i, p in enumerate(self.yellow):
            if self.vs.bit_status(i) != "open":
                continue
            for dr, dc in offsets:
                assign = {(r + dr, c + dc): v for (r, c), v in self._demo_assign().items()}
                assign[(p[0] + dr, p[1] + dc)] = RED
                moved = [(r + dr, c + dc) for r, c in self.empties.cells
                         if 0 <= r + dr < self.rows and 0 <= c + dc < self.columns]
                req = [(r + dr, c + dc) for r, c in self.empties.required]
                if any(not (0 <= r < self.rows and 0 <= c < self.columns) for r, c in assign) or len(req) < len(self.empties.required):
                    continue
                opened = [q for q in moved if (q[0] - dr, q[1] - dc) in self.empties.open]
                board = self.composer.compose(assign, req, variant, soft_clear=opened)
                if board is not None:
                    where = "" if (dr, dc) == (0, 0) else " (on a copy moved " + shift_words(dr, dc) + ")"
                    yield self._question(("p1_count",), board, YELLOW,
                                         f"I changed the yellow chip at {cell_words([p])} into a red one{where}",
                                         ("count", p)), variant

    def _red_candidates(self, variant: int) -> Iterable[tuple[Question, int]]:
        """Red chips taken away (or turned yellow under other chips): all the doubtful ones,
        else two halves that can both be asked (so a "yes" to one leaves an askable rest)."""
        if "p2_actions" not in self.types:
            return
        ny = len(self.yellow)
        open_red = [p for i, p in enumerate(self.red) if self.vs.bit_status(ny + i) == "open"]
        if not open_red:
            return
        built: dict[tuple, Question | None] = {}

        def build(group: Sequence[Cell]) -> Question | None:
            key = tuple(sorted(group))
            if key not in built:
                assign = self._demo_assign()
                removed, turned = self._red_change(assign, group)
                board = self.composer.compose(assign, sorted(self.empties.required), variant, soft_clear=sorted(self.empties.open))
                q = None
                if board is not None:
                    words = []
                    if removed:
                        words.append(f"I took away {noun_at('red chip', removed)}")
                    if turned:
                        words.append(f"I changed {noun_at('red chip', turned)} into yellow")
                    q = self._question(("p2_actions",), board, YELLOW, " and ".join(words), ("red", key))
                built[key] = q
            return built[key]

        whole = build(open_red)
        if whole is not None:
            yield whole, variant
        if len(open_red) < 2:
            return
        half = (len(open_red) + 1) // 2
        splits = [(open_red[:half], open_red[half:]), (open_red[::2], open_red[1::2]),
                  ([p for p in open_red if p[1] % 2 == 0], [p for p in open_red if p[1] % 2]),
                  ([p for p in open_red if p[0] % 2 == 0], [p for p in open_red if p[0] % 2])]
        usable = [(a, b) for a, b in splits if a and b]
        both = [(a, b) for a, b in usable if build(a) is not None and build(b) is not None]
        for a, b in (both[:1] or usable):
            for part in (a, b):
                q = build(part)
                if q is not None:
                    yield q, variant
        if not both and len(open_red) > 2:
            for p in open_red:
                q = build([p])
                if q is not None:
                    yield q, variant

    def _fill_colours(self, fill: set[Cell], v: int) -> dict[Cell, int]:
        """Colours for the filled cells: all red, all yellow, by row or column parity, or
        chosen to balance the chip counts (alternating up each column)."""
        if v < 4:
            return {(r, c): (RED, YELLOW, RED if r % 2 == 0 else YELLOW, RED if c % 2 == 0 else YELLOW)[v]
                    for r, c in fill}
        ny, nr = len(self.yellow), len(self.red)
        out = {}
        for r, c in sorted(fill, key=lambda p: (p[1], p[0])):
            below = out.get((r - 1, c), self.demo[r - 1, c] if r > 0 else 0)
            colour = YELLOW if ny <= nr else RED
            if below == colour and v == 5:
                colour = other(colour)
            out[(r, c)] = colour
            ny, nr = ny + (colour == YELLOW), nr + (colour == RED)
        return out

    def _red_change(self, assign: dict[Cell, int], reds: Iterable[Cell]) -> tuple[list[Cell], list[Cell]]:
        """Take away the given red chips (or turn them yellow where chips rest on them)."""
        removed, turned = [], []
        for r, c in sorted(reds, reverse=True):
            above = any(assign.get((rr, c), EMPTY) != EMPTY for rr in range(r + 1, self.rows))
            if above:
                assign[(r, c)] = YELLOW
                turned.append((r, c))
            else:
                assign[(r, c)] = EMPTY
                removed.append((r, c))
        return removed, turned

    def _clean_plans(self) -> list[tuple[int, frozenset, list[Cell], tuple[int, int], set[Cell]]]:
        """The combined "clean" questions worth building, in the order they are tried:
        (parts, cells filled, red chips taken away, offset, cells filled with gravity).
        ``parts`` (how many question types the board tests at once) ranks them first."""
        tests = self.empties.tests() or [frozenset()]
        ny = len(self.yellow)
        open_red = [p for i, p in enumerate(self.red) if self.vs.bit_status(ny + i) == "open"] \
            if "p2_actions" in self.types else []
        chips = self._live_chips()
        offsets = [(0, 0)]
        if "p1_translation" in self.types and self.vs.open_parts()["T"]:
            by_kind: dict[int, tuple[int, int]] = {}
            for t in self._offsets(chips, per_kind=1):
                by_kind.setdefault(0 if t[0] == 0 else 1 if t[1] == 0 else 2, t)
            offsets = [by_kind[k] for k in (2, 1, 0) if k in by_kind] + offsets
        # a hypothesis that matches inside the pattern itself spoils every such board: skip
        _, inside = self.vs.evaluate_at(self.composer.with_supports(chips), YELLOW, sorted(self.empties.required), (0, 0))
        if (inside[:, None, :] & self.vs.alive).any():
            return []
        plans = []
        for x in tests[:3]:
            for reds in ([open_red, []] if open_red else [[]]):
                for dr, dc in offsets:
                    if not x and not reds and (dr, dc) == (0, 0):
                        continue
                    fill = set(x)
                    for r, c in list(fill):  # gravity: open cells under a filled cell are filled too
                        for rr in range(r):
                            if (rr, c) in self.empties.open:
                                fill.add((rr, c))
                    if any((rr, c) in self.empties.required for r, c in fill for rr in range(r)):
                        continue
                    xs = frozenset(fill)
                    if any(not (0 <= r + dr < self.rows and 0 <= c + dc < self.columns)
                           for r, c in set(self.empties.required) | self.empties.open):
                        continue
                    if any(xs >= fx and frozenset(reds) >= fr and (fo is None or fo == (dr, dc) or (dr, dc) != (0, 0))
                           for fx, fr, fo in self._asked_forms):
                        continue  # holds a combination already answered "no" (only unmoved it may be tried again)
                    parts = int(bool(x)) + int((dr, dc) != (0, 0)) + int(bool(reds))
                    plans.append((parts, xs, reds, (dr, dc), fill))
        return plans

    def _clean_question(self, xs: frozenset, reds: list[Cell], at: tuple[int, int], fill: set[Cell]) -> Question | None:
        """A clean board for one plan: the pattern (maybe moved, maybe without the red chips
        still in doubt) with the cells ``fill`` filled, on a board where no remaining
        hypothesis can match anywhere else. The answer is then "the pattern holds where
        I put it" AND "none of the filled cells had to stay empty"."""
        dr, dc = at
        chips = self._live_chips()
        e_req = tuple(sorted(self.empties.required))
        alive_sets = self.vs.alive_sets()

        def clean(b: Board | np.ndarray) -> bool:
            """No alive hypothesis matches elsewhere (on a sure grid: in every layout)."""
            grid = b.grid if isinstance(b, Board) else b
            key = (grid.tobytes(), e_req, at)
            if key not in self._other_matches:
                self._other_matches[key] = self.vs.other_matches(grid, YELLOW, list(e_req), at)
            return not self.vs.spoiled(self._other_matches[key], alive_sets)

        for v in ((4, 5, 0, 1, 2, 3) if fill else (0,)):
            base = dict(chips)
            removed, turned = self._red_change(base, reds)
            base |= self._fill_colours(fill, v) if fill else {}
            assign = {(r + dr, c + dc): val for (r, c), val in base.items()}
            clear = [(r + dr, c + dc) for r, c in (self.empties.open - fill) | self.empties.required]
            if (dr, dc) != (0, 0):
                clear += [p for p in self.yellow if p not in assign]
            if not clean(self.composer.sure_grid(assign, clear)):
                continue  # the fixed cells alone already match elsewhere: no layout can be clean
            board = self.composer.compose(assign, clear, 0, accept=clean, tries=8 if v == 3 or not fill else 0)
            if board is None:
                continue
            kinds: list[str] = []
            words = []
            if (dr, dc) != (0, 0):
                kinds.append("p1_translation")
                words.append("moved the whole pattern " + shift_words(dr, dc))
            if removed or turned:
                kinds.append("p2_actions")
            if removed:
                words.append(f"took away {noun_at('red chip', removed)}")
            if turned:
                words.append(f"changed {noun_at('red chip', turned)} into yellow")
            if fill:
                kinds.insert(0, "either_actions")
                words.append(f"dropped chips into {noun_at('empty cell', fill)}"
                             + (" (before moving it)" if (dr, dc) != (0, 0) else ""))
            text = "I " + ", ".join(words[:-1]) + (" and " if len(words) > 1 else "") + words[-1]
            q = self._question(tuple(kinds), board, YELLOW, text, ("clean", xs, tuple(reds), (dr, dc)),
                               shift=dc if dr == 0 else 0, empty_test=xs)
            q.at = (dr, dc)
            return q
        return None

    def _candidates(self) -> list[_Candidate]:
        """The questions that split the version space, scored by how evenly they split the
        (prior-weighted) hypotheses; a re-ask prefers the same question in another form.

        Clean combined questions rank before every other kind except in a re-ask, so the
        other kinds are only built when no clean one splits (and a re-ask builds clean
        ones only when nothing else splits): the same question wins, for less work.
        """
        if self._reask is None:
            return self._clean_scored() or self._plain_scored()
        return self._plain_scored() or self._clean_scored()

    def _plain_scored(self) -> list[_Candidate]:
        """Translation/colour, red-chip and yellow-count questions, in the paper's order."""
        out: list[_Candidate] = []
        alive = self.vs.alive
        total = self.vs.mass(alive)
        variants = (0, 1) if self._reask is not None else (0,)
        order = 0
        ymask = 0
        for i in range(len(self.yellow)):
            if self.vs.bit_status(i) != "out":
                ymask |= 1 << i
        full_yellow = alive & ((self.vs.S & ymask) == ymask)[None, None, :]
        guess = self.vs.pick(general=True)
        for variant in variants:
            for gen in (self._translation_candidates, self._red_candidates, self._count_candidates):
                for q, _ in gen(variant):
                    order += 1
                    if self.composer.known_win(q.board, q.player):
                        continue
                    ev = self.empties.evaluate(self.vs, q.board, q.player)
                    # read as if the open empty cells do not matter (the prior); every answer is
                    # read again whenever the empty cells' group tests settle more of them
                    gone_if_yes = alive & ~ev.low
                    gone_if_no = alive & ev.low
                    if not gone_if_yes.any() or not gone_if_no.any():
                        continue
                    q.evaluation = ev
                    q.expected = bool(ev.low[guess])
                    chips = q.board.count(YELLOW) + q.board.count(RED)
                    split = min(self.vs.mass(gone_if_yes), self.vs.mass(gone_if_no)) / total
                    if self._reask is not None:
                        same = q.form == self._reask.form and q.board != self._reask.board
                        klass = 0 if same else 1
                    elif split < 0.02:
                        klass = 4
                    else:  # the paper's order: P1 (placement and colour, then count), P2, either
                        klass = {"p1_translation": 1, "colour": 1, "p1_count": 2}.get(q.kind, 3)
                        if klass == 1 and not ((full_yellow & gone_if_yes).any() and (full_yellow & gone_if_no).any()):
                            klass = 3  # it only settles placements of part of the pattern: count first
                    out.append(_Candidate((klass, -round(split, 9), chips, order), q))
        return out

    def _clean_scored(self) -> list[_Candidate]:
        """Clean combined questions, the most parts and the likeliest "no" (most to learn) first.

        The number of parts is known before a board is built, so plans with fewer parts
        are only built when none with more gives a question that splits: the same
        question wins as when all are built."""
        alive = self.vs.alive
        total = self.vs.mass(alive)
        e_req = sorted(self.empties.required)
        plans = self._clean_plans()
        for level in sorted({plan[0] for plan in plans}, reverse=True):
            out: list[_Candidate] = []
            for order, (parts, x, reds, at, fill) in enumerate(plans):
                if parts != level:
                    continue
                q = self._clean_question(x, reds, at, fill)
                if q is None:
                    continue
                ans, _ = self.vs.evaluate_at(q.board, YELLOW, e_req, at)
                base_no = alive & ~ans
                if base_no.any():
                    if not (alive & ans).any():
                        continue
                    gain = self.vs.mass(base_no) / total
                elif x and self.empties.splits(x):
                    gain = 0.0
                else:
                    continue
                p_no = 1 - (1 - PRIOR_EMPTY) ** len(x & self.empties.open)
                if self.empties.pools or self.empties.recheck is not None:
                    p_no = 0.5
                assert parts == int(bool(x)) + int(at != (0, 0)) + int("p2_actions" in q.kinds)
                q.base = ans
                out.append(_Candidate((0, -parts, -round(gain + p_no, 9), order), q))
            if out:
                return out
        return []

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
        cands = self._candidates()
        if not cands and self._reask is not None:
            self._reask = None
            cands = self._candidates()
        if not cands:
            return None
        best = min(cands, key=lambda c: c.score)
        self._pending = best.question
        return best.question

    def answer(self, question: Question, yes: bool) -> None:
        """Record the person's answer to ``question`` (the one next_question gave)."""
        if question is not self._pending:
            raise ValueError("answer() must be given the question next_question() returned")
        self._pending = None
        yes = bool(yes)
        self.history.append((question, yes))
        before = self.vs.min_miss()
        if question.form and question.form[0] == "clean":
            x = question.empty_test
            base = question.base
            pure_empty = not (self.vs.alive & ~base).any()
            self._h1_log.append(("clean", question.board, question.player, question.at, x, yes))
            if yes:
                self.empties.answer(x, True)
            elif pure_empty and x:
                self.empties.answer(x, False)
            elif x:
                self._joint.append(self._h1_log[-1])  # "no": the pattern failed, or a filled cell mattered
                # where the placement is settled a "no" holds for every offset, else only for this one
                settled = int(self.vs.alive.any(axis=(1, 2)).sum()) == 1
                self._asked_forms.add((question.form[1], frozenset(question.form[2]), None if settled else question.at))
            self._recompute()
            self._resolve_joint()
        else:
            self._h1_log.append(("plain", question.board, question.player, (0, 0), frozenset(), yes))
            self._record(self._h1_log[-1])
        reasked = self._reask is not None
        self._reask = None
        if yes and question.expected is False and not reasked:
            # a surprising "yes" may come from another way to win on that board: check it
            self._reask = question
        if self.vs.min_miss() > before:
            # this answer contradicts every remaining hypothesis: ask it again another way
            self._contradicted += 1
            self._reask = question

    def _record(self, entry: tuple) -> None:
        """Count an answer against the hypotheses it contradicts, reading the empty cells
        as currently known (required ones must be empty, open ones are taken not to matter)."""
        kind, board, player, at, x, yes = entry
        if kind == "plain":
            ev = self.empties.evaluate(self.vs, board, player)
            self.vs.miss += ~ev.low if yes else ev.low
            return
        ans, _ = self.vs.evaluate_at(board, player, sorted(self.empties.required), at)
        if yes:
            self.vs.miss += ~ans
        elif not (x - self.empties.out):
            self.vs.miss += ans  # the filled cells are known not to matter: the pattern itself failed

    def _resolve_joint(self) -> None:
        """A combined "no" whose pattern part is now known to hold blames the filled cells."""
        changed = True
        while changed:
            changed = False
            for entry in list(self._joint):
                _, board, player, at, x, _ = entry
                if not (x - self.empties.out):
                    self._joint.remove(entry)  # _record now counts it against the pattern
                    continue
                ans, _ = self.vs.evaluate_at(board, player, sorted(self.empties.required), at)
                if not (self.vs.alive & ~ans).any():
                    self._joint.remove(entry)
                    self.empties.answer(x, False)
                    self._recompute()
                    changed = True

    def _recompute(self) -> None:
        """Re-read every earlier answer now that more empty cells are settled."""
        self.vs.miss[:] = 0
        for entry in self._h1_log:
            self._record(entry)

    # -- results ----------------------------------------------------------------------------
    def _hypothesis(self) -> tuple[int, int, int]:
        return self.vs.pick(general=False)

    def _result_cells(self) -> tuple[list[tuple[int, int, str]], Cell]:
        t, w, s = self._hypothesis()
        chips = [(p, "own" if i < len(self.yellow) else "other")
                 for i, p in enumerate(self.vs.cells) if (s >> i) & 1]
        empties = sorted(self.empties.required | self.empties.open)
        empty_set = set(empties)
        empties = [p for p in empties if (p[0] - 1, p[1]) not in empty_set]  # gravity implies the rest
        anchor = min(p for p, kind in chips if kind == "own")
        cells = [(r - anchor[0], c - anchor[1], kind) for (r, c), kind in chips]
        cells += [(r - anchor[0], c - anchor[1], "empty") for r, c in empties]
        return cells, anchor

    def result(self) -> Condition:
        """The most specific condition consistent with every answer so far."""
        t, w, _ = self._hypothesis()
        cells, (ar, ac) = self._result_cells()
        if t == ANY:
            anchors: Any = "any"
        elif t == SHOWN:
            anchors = ((ar, ac),)
        elif t == ROW:
            anchors = tuple((ar, c) for c in range(self.columns))
        else:
            anchors = tuple((r, ac) for r in range(self.rows))
        winners = (YELLOW, RED) if w == BOTH else (YELLOW,)
        name = shape_name(cells)
        extra = {"description": self.describe(), "questions": len(self.history),
                 "learned_from": self.demo.to_text()}
        return Condition(name, tuple(cells), anchors, winners, extra)

    def describe(self) -> str:
        """The condition in words, e.g. "four yellow chips in a column, anywhere; red wins the same way"."""
        t, w, _ = self._hypothesis()
        cells, anchor = self._result_cells()
        return describe(cells, anchor, t, w)

    def example_board(self) -> Board:
        """A legal board that the learned condition calls a yellow win (the pattern where shown)."""
        cells, (ar, ac) = self._result_cells()
        assign = {}
        for dr, dc, kind in cells:
            assign[(ar + dr, ac + dc)] = {"own": YELLOW, "other": RED, "empty": EMPTY}[kind]
        for variant in range(4):
            board = self.composer.compose(assign, (), variant)
            if board is not None and not self.composer.known_win(board, YELLOW):
                return board
        return self.demo.copy()

    def unconfirmed(self) -> list[str]:
        """What the questions did not settle (the most specific reading was kept)."""
        return unconfirmed(self.vs, self.empties.open, "either_actions" in self.types)


__all__ = ["ALL", "Question", "ConditionLearner"]
