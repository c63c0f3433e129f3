"""The robot's playing levels: their names, and the plan each one searches by.

One list and one parser, so the dialogue, the command line, the experiments
and the engine agree on what a level is; and one table of plans, which the
engine (:mod:`c4drake.search.engine`) carries out:

* ``"paper"`` -- what Ayub & Wagner's robot did: minimax to depth 2 (its own
  move and the person's reply), leaves scored by the heuristic below, wins and
  losses inside those two plies seen exactly. No transposition table, no
  extra look-ahead; equal moves are broken by ``rng`` (centre first without).
  The paper names no evaluation function; this one is ours.
* ``1`` .. ``5`` -- gentle to strong: fixed depths 1, 2, 4 and 8, with random
  noise on the move values (and, at 1 and 2, an occasional random move) so a
  child is not beaten the same way twice; 5 is perfect's search with less of
  the limit for the win/draw/loss solve (40% rather than 50%).
* ``"perfect"`` -- in the classic game's opening, the move of a solved book
  (:mod:`c4drake.search.book`: every position after two and three chips,
  then the book's own lines), because there one proof takes minutes; later
  in the classic game the solve and the check below are the classic
  solver's (:mod:`c4drake.search.classic_solver`, several times faster). In
  any other game it first spends ``THREAT_SHARE`` of the limit looking for a
  forced win by threats (moves that leave the opponent one or two answers:
  :func:`c4drake.search.kernel.threat_win`), which proves wins far past the
  deepening's horizon. Then, with at most ``SOLVE_EMPTY`` empty cells, each move
  in turn gets an equal share of ``SCAN_SHARE`` of the limit to be proved a win
  (:meth:`c4drake.search.searcher.Searcher.win_scan`: the root solve can spend
  all its time on a hard first move while a later one wins in a few thousand
  nodes). Then a win/draw/loss solve on 40% of the limit (half in the classic game; a proven
  win or draw is kept, and the rest of the limit finds the fastest win, or
  in a draw, on ``DRAW_TRAP_SHARE`` of it, a drawing move after which the
  replies a ``TRAP_DEPTH``-ply look ahead likes best lose:
  :func:`c4drake.search.traps.drawing_trap`). In
  a lost position with at most ``SOLVE_EMPTY`` empty cells it sets the
  opponent traps (:mod:`c4drake.search.traps`): it asks, for each move,
  whether the replies a ``TRAP_DEPTH``-ply look ahead likes best still win,
  and where no move sets a trap, how many of all replies still win
  (``LOST_COUNT_SHARE`` of the time left; in the classic game the classic
  solver answers); of the moves that leave the largest share not winning,
  the deepest iterative-deepening search in the rest of the limit picks the
  one that loses last. Where the solve does not finish (and from
  the start with more than ``SOLVE_EMPTY`` empty cells) it deepens on 70% of
  what is left (40% in the classic game, whose solver checks faster: see
  ``Strong.classic_shares``), then
  spends the rest trying to prove that the move found loses (in rules of
  take-even's kind outside the classic game, delayed take-even is asked
  first, on ``TAKE_EVEN_CHECK_SHARE`` of that time); a refuted move is
  dropped and the search repeats over the others; once every move is
  refuted, the position is proved lost and played as above in the time left.
  In rules of take-even's kind outside the classic game delayed take-even
  first gets ``TAKE_EVEN_MOVE_SHARE`` of the limit to prove the position itself
  won or lost, with what it proved at the game's earlier moves kept
  (:class:`c4drake.search.delayed.DelayedTakeEven`). Under ways to lose (misère)
  checking the moves one by one in a lost position refuted the deepening's
  best moves and then played whichever move's check ran out of time, often
  one the heuristic ranked far lower, where a position proved lost is played
  for the opponent's mistakes as above (figures in the README). Under ways to win it proves
  the second player's wins that the search cannot see: on "own, other, other,
  own in a row" red's only winning move after "4613060" in a twentieth of a
  second, where `perfect` had played a losing one.
  Level 5 does the same without the book, the classic solver and the traps
  in a proven draw, and without learning from its lost games
  (:mod:`c4drake.search.memory`): outside the classic game `perfect` is level 5
  and those two. In the dialogue `perfect` also thinks in the person's turn
  (:mod:`c4drake.search.ponder`), and what it proves there joins that memory.

Every choice says what was proved about it (``Choice.proof``: a win, a
draw, a loss, "no loss" -- the move was proved not to lose -- or nothing,
a best guess), and :func:`c4drake.search.explain.verdict` says it in words.

The heuristic (:mod:`c4drake.search.kernel_eval`) is read off the rules: for
each side, the placements still open (no cell spoiled by the wrong chip),
weighted by how few cells each one still misses, its ways to win counted for
it and its ways to lose against it; a placement one cell short is a threat on
that cell, of the side it makes win, worth most where alternating play will
make the right player fill it (its owner for its own cells, the opponent for
the "other" cells of a win and the own cells of a loss: the zugzwang that
decides filled-up boards), less above an opponent's threat, and a win next
ply for the side to move where it can be played now. ``paper`` leaves
threats out (``PAPER_WEIGHTS``).
"""
from __future__ import annotations

from dataclasses import dataclass

Level = str | int
LEVELS: tuple[Level, ...] = ("paper", 1, 2, 3, 4, 5, "perfect")
LEVEL_NAMES: tuple[str, ...] = tuple(str(level) for level in LEVELS)

# evaluation weights (kernel.Tables.weight): an open placement missing 1-4 cells, then a
# threat cell on / off its owner's row parity, above an opponent's threat, playable now.
# Chosen by depth-8 matches against `paper`, 600 games each, losses of 600: plain counts
# (200, 20, 2) 103; parity 600/150 41; 400/100 with threats above the opponent's at 100: 31;
# and the playable-threat bonus 1000: 22 (500: 27, 3000: 27). Then one chip of a line worth 5,
# not 2, and a line of five with none yet 1, not 0 (other openings, losses of 600 in the
# standard game, of 200 in the families): standard 36 -> 30, misère 29 -> 20, house 25 -> 12,
# five 11 -> 5; yrry 40 -> 46, y-diag3 and gap unchanged (8 and 2 did better on five and
# house, worse on standard and misère). An empty line of four is open to both sides: it cancels
WEIGHTS = (0, 200, 20, 5, 1, 400, 100, 100, 1000)
# the `paper` level's evaluation stays the plain count of open placements, so
# improving the robot's own evaluation never makes the baseline it is measured against stronger
PAPER_WEIGHTS = (0, 200, 20, 2, 0, 0, 0, 0, 0)


@dataclass(frozen=True)
class FixedDepth:
    """A level that values every move by a search to one depth, then may blur its pick."""

    depth: int
    sigma: float = 0.0  # noise on the move values, in heuristic units
    p_random: float = 0.0  # chance of a random move (never one into a loss it sees, past depth 1)
    # the paper's robot: PAPER_WEIGHTS, no transposition table, ties broken at random only with a seed
    paper: bool = False


@dataclass(frozen=True)
class Shares:
    """How a strong level splits its limit."""

    solve: float  # of the limit, for the root win/draw/loss solve
    deepen: float  # of what is left, for the deepening before the move it found is checked


@dataclass(frozen=True)
class Strong:
    """A level that solves what it can in its time limit and checks the move it plays."""

    shares: Shares
    # the shares in the classic game, where the classic solver solves and checks (several times
    # faster: with a deepening on 70% `perfect` lost 1 classic game in 500 to `paper`, as yellow
    # after "66", a won opening for yellow by the book); None: no classic help
    classic_shares: Shares | None = None
    # in a proven draw, the rest of the limit looks for a move that keeps it and sets the opponent
    # a trap (traps.drawing_trap); without, the first move the solve found to keep it is played
    draw_traps: bool = False
    # after a lost game, the moves proved to have lost it are not played again there (memory)
    learns: bool = False

    @property
    def classic(self) -> bool:
        """In the classic game: the opening book's move, and the classic solver's proofs."""
        return self.classic_shares is not None


FIXED_DEPTH: dict[Level, FixedDepth] = {
    "paper": FixedDepth(2, paper=True), 1: FixedDepth(1, 80.0, 0.30), 2: FixedDepth(2, 30.0, 0.10),
    3: FixedDepth(4, 4.0), 4: FixedDepth(8)}
# outside the classic game perfect is level 5 plus the traps in proven draws and the memory of
# lost games, so that it is no weaker by construction; there its root solve had half the limit,
# which 100-game runs could not tell from level 5's 40% (house: 91 and 93 wins against 92 and
# 95; misère: 88 against 84)
STRONG: dict[Level, Strong] = {
    5: Strong(Shares(0.4, 0.7)),
    "perfect": Strong(Shares(0.4, 0.7), classic_shares=Shares(0.5, 0.4), draw_traps=True, learns=True)}
SOLVE_EMPTY = 34  # the root solve is tried with at most this many empty cells: with more it rarely finishes
TAKE_EVEN_CHECK_SHARE = 0.5  # of what is left for the check that a move loses, for delayed take-even first
TAKE_EVEN_MOVE_SHARE = 0.3  # of a move's limit, for delayed take-even's proof of the position
TAKE_EVEN_SHARE = 0.8  # of a proof's limit (Engine.prove), for delayed take-even (delayed.DelayedTakeEven.solve)
THREAT_SHARE = 0.1  # of the limit, for the search for a forced win by threats (kernel.threat_win)
SCAN_SHARE = 0.2  # of the limit, for proving each move a win in turn before the root solve (Searcher.win_scan)
REDEEPEN_SHARE = 0.4  # after a refuted move, the share of the time left for deepening over the moves left
LOST_COUNT_SHARE = 0.6  # in a proven loss, of the time left, for counting each move's winning replies
DRAW_TRAP_SHARE = 0.7  # in a proven draw, of the time left, for finding traps (the rest proves one keeps the draw)
# in a proven loss, how far the opponent is taken to look ahead when the robot sets it traps: two
# plies, as the paper's robot and, roughly, a casual player (traps.natural_replies)
TRAP_DEPTH = 2
# seconds, by default, a match (`c4drake match --prove`) gives the proof that a lost game's opening was
# lost, so that the loss counts as forced; here, beside the levels, so that the command line reads it
# without loading the search kernel
PROVE_TIME = 180.0


def learns(level: Level) -> bool:
    """Whether ``level`` learns from its lost games (:mod:`c4drake.search.memory`)."""
    return level in STRONG and STRONG[level].learns


class UnknownLevel(ValueError):
    """Not one of ``LEVELS``; the message lists them."""


def parse_level(value: Level) -> Level:
    """``"4"`` or ``4`` -> 4, ``"paper"`` -> ``"paper"``; anything else raises UnknownLevel."""
    if isinstance(value, str) and value.isdigit():
        value = int(value)
    if isinstance(value, bool) or value not in LEVELS:
        raise UnknownLevel(f"unknown level {value!r}: use paper, 1, 2, 3, 4, 5 or perfect")
    return value


def read_level(text: str) -> Level | None:
    """A person's words for a level ("level 4", "Perfect", " 2 "), or None when they name none."""
    words = text.strip().lower().removeprefix("level").strip()
    try:
        return parse_level(words)
    except UnknownLevel:
        return None
