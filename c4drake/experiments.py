"""The paper's learning experiments, and checks that compare rule sets by meaning.

* ``variants``: 50 random patterns made as the paper made them (random yellow
  chips; red chips only as supports that give the pattern its offsets), each
  taught from one demonstration by the simulated teacher, then random games
  where both players move at random; decided games, recognised, missed, false
  alarms and draws, printed beside the paper's figures.
* ``ablation``: the paper's Table: detection accuracy for the four standard
  conditions when one question type is removed (its part of the hypothesis
  stays at the most specific reading of the demonstration).

Agreement checks never compare rule files by text: they evaluate both rule
sets on boards (random gravity boards, planted placements of every condition,
one-chip-off near misses) with a vectorised win test, and in random games.
"""
from __future__ import annotations

import json
import random
import time
from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from .board import RED, YELLOW, Board
from .learner import ALL, teach
from .rules import Condition, RuleSet, bit, standard
from .teacher import SimulatedTeacher

PAPER_VARIANTS = {"patterns": 50, "games": 500, "decided": 445, "recognised": 445, "missed": 0,
                  "false_alarms": None, "draws": 55, "questions_max": 11, "question_limit": 15}
# Table 2 of the paper: detection accuracy (%) with one question type removed
PAPER_ABLATION = {
    "min number of actions": {"row": 0.0, "column": 0.0, "diagonal": 0.0, "anti-diagonal": 0.0},
    "translation of P1 actions": {"row": 0.0, "column": 0.0, "diagonal": 0.0, "anti-diagonal": 0.0},
    "effect of P2 actions": {"row": 13.34, "column": 16.67, "diagonal": 10.0, "anti-diagonal": 10.0},
    "either player's actions": {"row": 26.67, "column": 90.0, "diagonal": 20.0, "anti-diagonal": 16.67},
}
ABLATION_TYPES = {"min number of actions": "p1_count", "translation of P1 actions": "p1_translation",
                  "effect of P2 actions": "p2_actions", "either player's actions": "either_actions"}


# -- vectorised win test -------------------------------------------------------

def grids_to_bits(grids: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(yellow, red) bitboards (uint64) of a stack of (n, rows, cols) grids."""
    n, rows, cols = grids.shape
    weights = np.zeros((rows, cols), dtype=np.uint64)
    for r in range(rows):
        for c in range(cols):
            weights[r, c] = np.uint64(1) << np.uint64(bit(r, c, rows))
    y = np.bitwise_or.reduce(np.where(grids == YELLOW, weights, np.uint64(0)).reshape(n, -1), axis=1)
    r_ = np.bitwise_or.reduce(np.where(grids == RED, weights, np.uint64(0)).reshape(n, -1), axis=1)
    return y, r_


def wins(rules: RuleSet, yellow: np.ndarray, red: np.ndarray, player: int) -> np.ndarray:
    """Vectorised ``rules.is_win`` over many bitboards."""
    pls = [pl for _, pl in rules.placements[player]]
    out = np.zeros(yellow.shape, dtype=bool)
    if not pls:
        return out
    mine, theirs = (yellow, red) if player == YELLOW else (red, yellow)
    own = np.array([pl.own for pl in pls], dtype=np.uint64)
    oth = np.array([pl.other for pl in pls], dtype=np.uint64)
    emp = np.array([pl.empty for pl in pls], dtype=np.uint64)
    for start in range(0, len(yellow), 2048):
        m = mine[start:start + 2048, None]
        t = theirs[start:start + 2048, None]
        ok = ((m & own) == own) & ((t & oth) == oth) & (((m | t) & emp) == 0)
        out[start:start + 2048] = ok.any(axis=1)
    return out


# -- test boards -------------------------------------------------------------------

def random_grids(rng: np.random.Generator, n: int, rows: int = 6, cols: int = 7) -> np.ndarray:
    """Random gravity-consistent boards (any chip counts)."""
    heights = rng.integers(0, rows + 1, size=(n, 1, cols))
    r = np.arange(rows)[None, :, None]
    colours = rng.integers(1, 3, size=(n, rows, cols)).astype(np.int8)
    return np.where(r < heights, colours, 0).astype(np.int8)


def _settle(grid: np.ndarray, fixed: dict[tuple[int, int], int], rng: np.random.Generator) -> np.ndarray:
    """Put ``fixed`` cells (0 = must stay empty) on a random board and repair gravity:
    random chips under fixed chips, nothing at or above a fixed empty cell."""
    rows, cols = grid.shape
    g = grid.copy()
    for c in range(cols):
        col_fixed = {r: v for (r, cc), v in fixed.items() if cc == c}
        cap = min((r for r, v in col_fixed.items() if v == 0), default=rows)
        top = max((r for r, v in col_fixed.items() if v), default=-1)
        if top >= cap:
            continue  # a chip over a required empty cell cannot stand: leave this column random
        g[cap:, c] = 0
        for r in range(top + 1):
            g[r, c] = col_fixed.get(r) or g[r, c] or rng.integers(1, 3)
    return g


def planted_grids(rules_list: Sequence[RuleSet], rng: np.random.Generator, n: int,
                  near_miss: bool = False) -> np.ndarray:
    """Boards holding a placement of some condition (for some winner), optionally one chip off."""
    conds = [(rs, c) for rs in rules_list for c in rs.conditions]
    rows, cols = rules_list[0].rows, rules_list[0].columns
    base = random_grids(rng, n, rows, cols)
    out = np.zeros_like(base)
    for i in range(n):
        rs, cond = conds[rng.integers(len(conds))]
        pls = cond.placements(rows, cols)
        if not pls:
            out[i] = base[i]
            continue
        pl = pls[rng.integers(len(pls))]
        p = cond.winners[rng.integers(len(cond.winners))]
        ar, ac = pl.anchor
        fixed = {(ar + dr, ac + dc): {"own": p, "other": 3 - p, "empty": 0}[k] for dr, dc, k in cond.cells}
        if near_miss:
            cell = list(fixed)[rng.integers(len(fixed))]
            choices = [v for v in (0, 1, 2) if v != fixed[cell]]
            fixed[cell] = int(choices[rng.integers(len(choices))])
        out[i] = _settle(base[i], fixed, rng)
    return out


@dataclass
class Agreement:
    boards: int = 0
    board_disagreements: int = 0
    games: int = 0
    game_disagreements: int = 0
    examples: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return self.board_disagreements == 0 and self.game_disagreements == 0


def compare_on_boards(truth: RuleSet, learned: RuleSet, n: int = 10000, seed: int = 0) -> Agreement:
    """Both players' win tests on random, planted and near-miss boards (a third each)."""
    rng = np.random.default_rng(seed)
    k = n // 3
    grids = np.concatenate([random_grids(rng, n - 2 * k, truth.rows, truth.columns),
                            planted_grids([truth, learned], rng, k),
                            planted_grids([truth, learned], rng, k, near_miss=True)])
    y, r = grids_to_bits(grids)
    agree = Agreement(boards=len(grids))
    for p in (YELLOW, RED):
        diff = wins(truth, y, r, p) != wins(learned, y, r, p)
        agree.board_disagreements += int(diff.sum())
        for i in np.nonzero(diff)[0][:2]:
            agree.examples.append(f"player {p}: " + " / ".join(Board.from_grid(grids[i]).to_text()))
    return agree


def compare_in_games(truth: RuleSet, learned: RuleSet, games: int = 300, seed: int = 0,
                     agree: Agreement | None = None) -> Agreement:
    """Random games to the end of the board; both players' wins compared after every move."""
    rng = random.Random(seed)
    agree = agree or Agreement()
    for _ in range(games):
        board = truth.new_board()
        player = YELLOW
        grids = []
        while board.legal_moves():
            board.drop(rng.choice(board.legal_moves()), player)
            grids.append(board.grid.copy())
            player = 3 - player
        y, r = grids_to_bits(np.array(grids))
        bad = any((wins(truth, y, r, p) != wins(learned, y, r, p)).any() for p in (YELLOW, RED))
        agree.games += 1
        agree.game_disagreements += int(bad)
    return agree


def agreement(truth: RuleSet, learned: RuleSet, boards: int = 10000, games: int = 300, seed: int = 0) -> Agreement:
    return compare_in_games(truth, learned, games, seed, compare_on_boards(truth, learned, boards, seed))


# -- random games as the paper played them ------------------------------------------------

def game_outcomes(truth: RuleSet, learned: RuleSet, rng: random.Random) -> tuple[tuple[int, int | None], tuple[int, int | None]]:
    """One random game played until the truth ends it: (move, outcome) for the truth and the
    first (move, outcome) at which the learned rules would have ended it."""
    board = truth.new_board()
    player = YELLOW
    learned_end: tuple[int, int | None] | None = None
    move = 0
    while True:
        board.drop(rng.choice(board.legal_moves()), player)
        move += 1
        t = truth.outcome_after_move(board, incremental=False)
        l_out = learned.outcome_after_move(board, incremental=False)
        if learned_end is None and l_out is not None:
            learned_end = (move, l_out)
        if t is not None:
            return (move, t), learned_end or (move, None)
        player = 3 - player


# -- random patterns ------------------------------------------------------------------------

def random_pattern(rng: random.Random, name: str, chips: int = 4, box: int = 4) -> Condition:
    """A pattern as the paper made them: ``chips`` yellow chips at random cells of a
    ``box`` x ``box`` square (red chips, added by the demonstration, only give it its offsets)."""
    while True:
        cells = rng.sample([(r, c) for r in range(box) for c in range(box)], chips)
        r0 = min(r for r, _ in cells)
        c0 = min(c for _, c in cells)
        cells = sorted((r - r0, c - c0) for r, c in cells)
        return Condition(name, tuple((r, c, "own") for r, c in cells), "any", (YELLOW, RED))


def run_variants(patterns: int = 50, games: int = 10, seed: int = 0, budget: int = 15) -> dict[str, Any]:
    """The paper's second experiment; returns our figures (and the paper's)."""
    rng = random.Random(seed)
    totals = {"patterns": patterns, "games": 0, "decided": 0, "recognised": 0, "missed": 0,
              "false_alarms": 0, "draws": 0, "exact": 0}
    questions: list[int] = []
    cpu: list[float] = []
    for i in range(patterns):
        cond = random_pattern(rng, f"pattern-{i + 1}")
        truth = RuleSet([cond])
        teacher = SimulatedTeacher(truth, seed=seed * 1000 + i)
        t0 = time.process_time()
        learned, report = teach(teacher, budget=budget)
        cpu.append(time.process_time() - t0)
        questions += [c["questions"] for c in report["conditions"]]
        agree = compare_on_boards(truth, learned, 600, seed + i)
        totals["exact"] += int(agree.board_disagreements == 0)
        for _ in range(games):
            (tm, tout), (lm, lout) = game_outcomes(truth, learned, rng)
            totals["games"] += 1
            if lm < tm and lout is not None:
                totals["false_alarms"] += 1
            if tout == 0:
                totals["draws"] += 1
                continue
            totals["decided"] += 1
            if (lm, lout) == (tm, tout):
                totals["recognised"] += 1
            else:
                totals["missed"] += 1
    totals["questions_mean"] = round(float(np.mean(questions)), 2) if questions else 0.0
    totals["questions_max"] = max(questions, default=0)
    totals["cpu_seconds_per_pattern"] = round(sum(cpu) / max(patterns, 1), 3)
    totals["cpu_seconds_max"] = round(max(cpu, default=0.0), 3)
    return {"ours": totals, "paper": PAPER_VARIANTS}


def detection_accuracy(truth: RuleSet, learned: RuleSet, games: int, rng: random.Random) -> float:
    """Share of random games whose end (move and winner, or draw) the learned rules detect."""
    hits = 0
    for _ in range(games):
        t, l_ = game_outcomes(truth, learned, rng)
        hits += int(t == l_)
    return 100.0 * hits / max(games, 1)


def run_ablation(games: int = 30, seed: int = 0, budget: int = 15) -> dict[str, Any]:
    """The paper's Table: detection accuracy per removed question type and condition."""
    rng = random.Random(seed)
    ours: dict[str, dict[str, float]] = {}
    questions: dict[str, dict[str, int]] = {}
    rows = {"none removed": None, **ABLATION_TYPES}
    for label, removed in rows.items():
        ours[label], questions[label] = {}, {}
        types = tuple(t for t in ALL if t != removed)
        for cond in standard().conditions:
            truth = RuleSet([cond])
            learned, report = teach(SimulatedTeacher(truth, seed=seed), budget=budget, question_types=types,
                                    max_conditions=1)
            ours[label][cond.name] = round(detection_accuracy(truth, learned, games, rng), 2)
            questions[label][cond.name] = report["questions_total"]
    return {"ours": ours, "questions": questions, "paper": PAPER_ABLATION, "games": games}


# -- printing -----------------------------------------------------------------------------------

def format_variants(res: dict[str, Any]) -> str:
    o, p = res["ours"], res["paper"]
    lines = [f"{'':24}{'ours':>10}{'paper':>10}"]
    for key, label in (("patterns", "patterns"), ("games", "games"), ("decided", "decided games"),
                       ("recognised", "recognised"), ("missed", "missed"), ("false_alarms", "false alarms"),
                       ("draws", "draws"), ("questions_mean", "questions mean"), ("questions_max", "questions max")):
        pv = p.get(key)
        lines.append(f"{label:24}{o[key]!s:>10}{('-' if pv is None else str(pv)):>10}")
    dec = max(o["decided"], 1)
    lines.append(f"{'recognition':24}{100.0 * o['recognised'] / dec:>9.1f}%{100.0:>9.1f}%")
    lines.append(f"{'exact (by meaning)':24}{o['exact']:>10}{'-':>10}")
    lines.append(f"{'CPU s / pattern':24}{o['cpu_seconds_per_pattern']:>10}{'-':>10}")
    lines.append(f"{'CPU s, slowest pattern':24}{o['cpu_seconds_max']:>10}{'-':>10}")
    return "\n".join(lines)


def format_ablation(res: dict[str, Any]) -> str:
    names = [c.name for c in standard().conditions]
    head = f"{'question type removed':28}" + "".join(f"{n:>22}" for n in names)
    lines = [f"detection accuracy (%), ours / paper, {res['games']} random games each", head]
    for label, row in res["ours"].items():
        paper = res["paper"].get(label)
        cells = []
        for n in names:
            pv = "-" if paper is None else f"{paper[n]:g}"
            cells.append(f"{row[n]:>12g} / {pv:>6}")
        lines.append(f"{label:28}" + "".join(f"{c:>22}" for c in cells))
    lines.append("questions asked: " + "; ".join(f"{k}: " + ",".join(str(v) for v in q.values())
                                                 for k, q in res["questions"].items()))
    return "\n".join(lines)


def dumps(res: dict[str, Any]) -> str:
    return json.dumps(res, indent=1)
