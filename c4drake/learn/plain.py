"""Plain questions: one change to the demonstration, read over every placement.

The pattern moved or its colours swapped (where it may go, and whether the
opponent wins, or loses, the same way), one of the player's chips turned into
the opponent's (which of them are needed), doubtful chips of the opponent taken
away (which of them matter). They are ranked in the paper's order: placement
and colour first, then the player's chips, then the opponent's, each by how
evenly its answer splits the
remaining (prior-weighted) hypotheses.
"""
from __future__ import annotations

from itertools import chain
from typing import Iterable, Iterator, Sequence

from c4drake.game.board import NAME, RED, YELLOW, other
from c4drake.learn.hypotheses import ANY, Cell
from c4drake.learn.questions import Candidate, CountForm, Question, QuestionMaker, RedForm, ShiftForm
from c4drake.learn.wording import cell_words, noun_at, shift_words


class PlainQuestions(QuestionMaker):
    """The plain questions worth asking now, scored."""

    def scored(self, reask: Question | None) -> list[Candidate]:
        """Translation/colour, opponent-chip and player-count questions, in the paper's order."""
        out: list[Candidate] = []
        alive = self.vs.alive
        total = self.vs.mass(alive)
        variants = (0, 1) if reask is not None else (0,)
        order = 0
        ymask = 0
        for i in range(len(self.own)):
            if self.vs.bit_status(i) != "out":
                ymask |= 1 << i
        full_own = alive & ((self.vs.S & ymask) == ymask)[None, None, :]
        guess = self.vs.pick(general=True)
        for variant in variants:
            for q in chain(self._translations(variant), self._reds(variant), self._counts(variant, reask)):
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
                q.expected = bool(ev.low[guess])
                chips = q.board.count(YELLOW) + q.board.count(RED)
                split = min(self.vs.mass(gone_if_yes), self.vs.mass(gone_if_no)) / total
                if reask is not None:
                    same = q.form == reask.form and q.board != reask.board
                    klass = 0 if same else 1
                elif split < 0.02:
                    klass = 4
                else:  # the paper's order: P1 (placement and colour, then count), P2, either
                    klass = {"p1_translation": 1, "colour": 1, "p1_count": 2}.get(q.kind, 3)
                    if klass == 1 and not ((full_own & gone_if_yes).any() and (full_own & gone_if_no).any()):
                        klass = 3  # it only settles placements of part of the pattern: count first
                out.append(Candidate((klass, -round(split, 9), chips, order), q))
        return out

    def _translations(self, variant: int) -> Iterator[Question]:
        """The pattern moved (with or without the opponent's doubtful chips) and/or its colours swapped."""
        parts = self.vs.open_parts()
        can_t = "p1_translation" in self.types and parts["T"]
        can_w = "colour" in self.types and parts["W"]
        if not (can_t or can_w):
            return
        live = self.live_chips()
        ny = len(self.own)
        # also the pattern without the opponent's chips still in doubt: moving it where they would
        # fall off the board (or need other supports) asks about them at the same time
        sure = {p: v for p, v in live.items()
                if v == self.player or self.vs.bit_status(ny + self.others.index(p)) == "in"}
        plans = [(live, (0, 0))] if can_w else []
        if can_t:
            plans += [(live, t) for t in self.offsets(live)]
            if len(sure) < len(live):
                plans += [(sure, t) for t in self.offsets(sure) if t not in self.offsets(live)]

        def moved(cells: Iterable[Cell], dr: int, dc: int) -> list[Cell]:
            return [(r + dr, c + dc) for r, c in cells if 0 <= r + dr < self.rows and 0 <= c + dc < self.columns]

        for chips, (dr, dc) in plans:
            for swap in ((False, True) if can_w else (False,)):
                if (dr, dc) == (0, 0) and not swap:
                    continue
                base = {cell: other(v) if swap else v for cell, v in chips.items()}
                # the open empty cells travel with the pattern and stay empty, so that the
                # answer says where the pattern may go whatever those cells turn out to need
                if len(moved(self.empties.open, dr, dc)) < len(self.empties.open):
                    continue
                clear = moved(self.empties.required, dr, dc) + moved(self.empties.open, dr, dc)
                if (dr, dc) != (0, 0):
                    landed = {(r + dr, c + dc) for r, c in base}
                    clear += [p for p in self.own if p not in landed]
                asked = self.opponent if swap else self.player
                made = self.composer.compose(base, (dr, dc), clear, variant, player=asked)
                if made is None:
                    continue
                kinds: tuple[str, ...] = ()
                words = []
                if (dr, dc) != (0, 0):
                    kinds += ("p1_translation",)
                    what = ("the whole pattern" if len(chips) == len(live)
                            else f"the pattern without its doubtful {NAME[self.opponent]} chips")
                    words.append(f"I moved {what} " + shift_words(dr, dc))
                if swap:
                    kinds += ("colour",)
                    words.append(f"I swapped the colours ({NAME[self.opponent]} now has "
                                 f"{NAME[self.player]}'s chips)")
                change = " and ".join(words)
                if made.board.holds_copy(other(asked), self.own):
                    # the chips under a moved pattern can make it again for the other player (a row
                    # moved up stands on a row): said, or a person takes that game as over already
                    change += (f". {NAME[other(asked)].capitalize()}'s chips still make your pattern too: "
                               f"I am asking about {NAME[asked]}'s")
                yield self.question(kinds, made, asked, change, ShiftForm(dr == 0, dc == 0, swap))

    def _counts(self, variant: int, reask: Question | None) -> Iterator[Question]:
        """One of the player's chips changed into the opponent's. When asking again (after a surprising answer)
        and the pattern is known to go anywhere, the same change on a moved copy, so the
        rest of the board (and any other way to win on it) differs."""
        if "p1_count" not in self.types:
            return
        offsets = [(0, 0)]
        if reask is not None and reask.kind == "p1_count":
            alive_t = self.vs.alive.any(axis=(1, 2))
            if alive_t[ANY] and alive_t.sum() == 1:
                offsets += self.offsets(self.live_chips(), per_kind=2)
        for i, p in enumerate(self.own):
            if self.vs.bit_status(i) != "open":
                continue
            for dr, dc in offsets:
                base = self.demo_assign()
                base[p] = self.opponent
                moved_empties = [(r + dr, c + dc) for r, c in self.empties.cells
                                 if 0 <= r + dr < self.rows and 0 <= c + dc < self.columns]
                req = [(r + dr, c + dc) for r, c in self.empties.required]
                if (any(not (0 <= r + dr < self.rows and 0 <= c + dc < self.columns) for r, c in base)
                        or len(req) < len(self.empties.required)):
                    continue
                opened = [q for q in moved_empties if (q[0] - dr, q[1] - dc) in self.empties.open]
                made = self.composer.compose(base, (dr, dc), req, variant, soft_clear=opened)
                if made is not None:
                    where = "" if (dr, dc) == (0, 0) else " (on a copy moved " + shift_words(dr, dc) + ")"
                    yield self.question(("p1_count",), made, self.player,
                                        f"I changed the {NAME[self.player]} chip at {cell_words([p])} into a "
                                        f"{NAME[self.opponent]} one{where}",
                                        CountForm(p))

    def _reds(self, variant: int) -> Iterator[Question]:
        """The opponent's chips taken away (or turned into the player's under other chips): all the doubtful ones,
        else two halves that can both be asked (so a "yes" to one leaves an askable rest)."""
        if "p2_actions" not in self.types:
            return
        open_red = self.open_red()
        if not open_red:
            return
        built: dict[tuple, Question | None] = {}

        def build(group: Sequence[Cell]) -> Question | None:
            key = tuple(sorted(group))
            if key not in built:
                base = self.demo_assign()
                removed, turned = self.red_change(base, group)
                made = self.composer.compose(base, (0, 0), sorted(self.empties.required), variant,
                                             soft_clear=sorted(self.empties.open))
                q = None
                if made is not None:
                    words = []
                    if removed:
                        words.append(f"I took away {noun_at(NAME[self.opponent] + ' chip', removed)}")
                    if turned:
                        words.append(f"I changed {noun_at(NAME[self.opponent] + ' chip', turned)} into "
                                     f"{NAME[self.player]}")
                    q = self.question(("p2_actions",), made, self.player, " and ".join(words), RedForm(key))
                built[key] = q
            return built[key]

        whole = build(open_red)
        if whole is not None:
            yield whole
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
                    yield q
        if not both and len(open_red) > 2:
            for p in open_red:
                q = build([p])
                if q is not None:
                    yield q
