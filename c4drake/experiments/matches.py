"""Matches between two playing levels on any rule set (`c4drake match`).

How strong is the robot on a game somebody taught it? Level A plays level B,
yellow in games 0, 2, 4, ... and red in the others, each game from two
opening moves drawn uniformly at random (from the seed), so that two
deterministic levels do not replay one game. A lost game counts as *forced*
when the engine proves that the position after the opening moves was already
lost for A's side: no level could have saved it. `perfect` learns from each
game it loses (:mod:`c4drake.search.memory`): the moves proved to have lost it,
and the other losing moves found in its positions, are not played again there,
so a win found against it is not repeated.
"""
from __future__ import annotations

import random
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field

from c4drake.game.board import RED, YELLOW, Board, other
from c4drake.game.match import opening, play_game
from c4drake.game.rules import RuleSet
from c4drake.search.deeper import prove_deeper
from c4drake.search.engine import Engine, table_bits
from c4drake.search.levels import PROVE_TIME, Level, learns

OPENING_PLIES = 2
LEARN_TIME = 60.0  # seconds, after a game `perfect` lost, to prove which of its moves lost it (memory)


@dataclass
class MatchResult:
    """Level A's results against level B (the `--json` line: wins, losses, draws, games, forced)."""

    wins: int = 0
    losses: int = 0
    draws: int = 0
    games: int = 0
    forced: int = 0
    lost: list[str] = field(default_factory=list)  # "yellow: 3344..." per lost game, for reading
    learned: int = 0  # losing moves A learned from its lost games, in their positions (levels that learn)

    def to_json(self) -> dict[str, int]:
        d = asdict(self)
        d.pop("lost")
        d.pop("learned")
        return d


def _level_chooser(engine: Engine, level: Level, time_limit: float, rng: random.Random):
    def choose(board: Board, player: int) -> int:
        return int(engine.choose(board, player, level=level, time_limit=time_limit, rng=rng).column)
    return choose


def lost_from_the_start(engine: Engine, board: Board, side: int, prove_time: float) -> bool:
    """Whether the engine proves, within ``prove_time``, that ``side`` cannot avoid losing from
    ``board`` (yellow to move after the opening moves), by the strongest proof it has
    (:meth:`Engine.prove`: the opening book and the classic solver in the classic game), at the
    position or a move or two on (:func:`c4drake.search.deeper.prove_deeper`)."""
    to_move = board.to_move()
    return prove_deeper(engine, board, to_move, prove_time) == (-1 if to_move == side else 1)


def play_match(rules: RuleSet, level_a: Level, level_b: Level, games: int = 20, time_limit: float = 1.0,
               seed: int = 0, prove_time: float = PROVE_TIME,
               progress: Callable[[MatchResult], None] | None = None) -> MatchResult:
    """``games`` games of ``level_a`` against ``level_b`` (see the module docstring), each lost game's
    opening given ``prove_time`` seconds to be proved lost; ``progress`` is given the result so far
    after each game (a match at 2 s a move takes many minutes)."""
    openings = random.Random(seed)
    engines = {"a": Engine(rules), "b": Engine(rules)}
    prover: Engine | None = None  # for the proofs of lost openings, with a table for minutes (made at the first)
    noise = {"a": random.Random(seed * 2 + 1), "b": random.Random(seed * 2 + 2)}
    result = MatchResult()
    for g in range(games):
        side_a = YELLOW if g % 2 == 0 else RED
        a = _level_chooser(engines["a"], level_a, time_limit, noise["a"])
        b = _level_chooser(engines["b"], level_b, time_limit, noise["b"])
        played = play_game(rules, {side_a: opening(openings, OPENING_PLIES, a),
                                   other(side_a): opening(openings, OPENING_PLIES, b)})
        result.games += 1
        if played.outcome == 0 or played.outcome is None:
            result.draws += 1
        elif played.outcome == side_a:
            result.wins += 1
        else:
            result.losses += 1
            result.lost.append(f"{'yellow' if side_a == YELLOW else 'red'}: {played.moves}")
            start = Board.from_moves(played.moves[:OPENING_PLIES], rules.rows, rules.columns)
            # decided by the random opening itself, or lost from the position after it
            if len(played.moves) <= OPENING_PLIES:
                result.forced += 1
            else:
                prover = prover or Engine(rules, table_bits(prove_time))
                result.forced += lost_from_the_start(prover, start, side_a, prove_time)
        for side, key, level in ((side_a, "a", level_a), (other(side_a), "b", level_b)):
            if played.outcome == other(side) and learns(level):
                engine = engines[key]
                learned = engine.memory.learn(rules, engine.loses, played.board, side, time.perf_counter() + LEARN_TIME)
                result.learned += learned if key == "a" else 0
        if progress is not None:
            progress(result)
    return result
