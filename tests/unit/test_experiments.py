"""The paper's experiments and the by-meaning comparison they rest on."""
from __future__ import annotations

import random
import subprocess
import sys

import numpy as np

from c4drake.experiments.ablation import PAPER_ABLATION, format_ablation, run_ablation
from c4drake.experiments.agreement import (
    agreement,
    compare_on_boards,
    game_outcomes,
    grids_to_bits,
    planted_grids,
    random_grids,
    wins,
)
from c4drake.experiments.variants import format_variants, random_pattern, run_variants
from c4drake.game.board import RED, YELLOW, Board
from c4drake.game.rules import Condition, RuleSet, standard


def test_vectorised_win_test_matches_the_rule_set() -> None:
    rng = np.random.default_rng(0)
    odd = RuleSet([Condition("odd", ((0, 0, "own"), (0, 1, "other"), (1, 0, "empty")), ((0, 2), (3, 4)), (RED,)),
                   standard().conditions[2]])
    grids = np.concatenate([random_grids(rng, 300), planted_grids([odd], rng, 300),
                            planted_grids([odd], rng, 300, near_miss=True)])
    y, r = grids_to_bits(grids)
    for rules in (standard(), odd):
        for p in (YELLOW, RED):
            ref = np.array([rules.is_win(Board.from_grid(g), p) for g in grids])
            assert np.array_equal(wins(rules, y, r, p), ref)
            assert ref.any() and not ref.all()


def test_agreement_compares_ways_to_lose_too() -> None:
    col = standard().conditions[1]
    misere = RuleSet([Condition.losing("column", col.cells)])
    assert agreement(misere, misere, boards=3000, games=30).ok
    red_only = RuleSet([Condition.losing("column", col.cells, losers=(RED,))])
    as_win = RuleSet([col])
    for other_rules in (red_only, as_win):
        found = agreement(misere, other_rules, boards=3000, games=30)
        assert found.board_disagreements > 0 and found.game_disagreements > 0
    rng = np.random.default_rng(4)
    grids = planted_grids([misere], rng, 400)
    y, r = grids_to_bits(grids)
    ref = np.array([misere.is_loss(Board.from_grid(g), YELLOW) for g in grids])
    assert np.array_equal(wins(misere, y, r, YELLOW, losses=True), ref) and ref.any() and not ref.all()
    assert not wins(misere, y, r, YELLOW).any()


def test_agreement_finds_a_one_cell_difference() -> None:
    col = standard().conditions[1]
    truth = RuleSet([col])
    assert agreement(truth, truth, boards=3000, games=30).ok
    shorter = RuleSet([Condition("c3", col.cells[:3])])
    only_yellow = RuleSet([Condition("cy", col.cells, "any", (YELLOW,))])
    capped = RuleSet([Condition("cc", col.cells + ((4, 0, "empty"),))])
    for other in (shorter, only_yellow, capped):
        assert compare_on_boards(truth, other, 3000).board_disagreements > 0


def test_random_patterns_are_four_yellow_chips_in_a_small_box() -> None:
    rng = random.Random(1)
    for i in range(30):
        cond = random_pattern(rng, f"p{i}")
        assert len(cond.cells) == 4 and all(k == "own" for *_, k in cond.cells)
        assert all(0 <= dr < 4 and 0 <= dc < 4 for dr, dc, _ in cond.cells)
        assert cond.anchors == "any" and cond.winners == (YELLOW, RED)


def test_game_outcomes_report_where_each_rule_set_ends_the_game() -> None:
    rng = random.Random(3)
    st = standard()
    for _ in range(20):
        t, l_ = game_outcomes(st, st, rng)
        assert t == l_ and t[1] in (0, 1, 2)
    t, l_ = game_outcomes(st, RuleSet([st.conditions[0]]), random.Random(5))
    assert l_[0] >= t[0] or l_[1] is not None


def test_variants_experiment_small_run() -> None:
    res = run_variants(patterns=6, games=5, seed=2)
    ours = res["ours"]
    assert ours["games"] == 30 and ours["decided"] + ours["draws"] == 30
    assert ours["recognised"] == ours["decided"] and ours["missed"] == 0 and ours["false_alarms"] == 0
    assert ours["exact"] == 6 and ours["questions_max"] <= 11
    text = format_variants(res)
    assert "445" in text and "false alarms" in text


def test_ablation_experiment_small_run() -> None:
    res = run_ablation(games=4, seed=1)
    assert set(res["ours"]) == {"none removed", *PAPER_ABLATION}
    assert all(v == 100.0 for v in res["ours"]["none removed"].values())
    assert res["ours"]["translation of P1 actions"]["row"] < 100.0
    text = format_ablation(res)
    assert "26.67" in text and "either player's actions" in text


def test_experiment_commands_run() -> None:
    out = subprocess.run([sys.executable, "-m", "c4drake.cli", "experiment", "variants", "--patterns", "2",
                          "--games", "2", "--json"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert '"recognised"' in out.stdout
    help_ = subprocess.run([sys.executable, "-m", "c4drake.cli", "experiment", "--help"], capture_output=True, text=True)
    assert "variants" in help_.stdout and "ablation" in help_.stdout
