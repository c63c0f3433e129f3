"""Engine levels, explanations, errors, the `analyze` command and `experiment standard`."""
from __future__ import annotations

import json
import random
import time

import pytest

from c4drake import cli
from c4drake.experiments.standard import report, run_standard
from c4drake.game.board import RED, YELLOW, Board, BoardError
from c4drake.game.rules import Condition, RuleSet, bitboards, play_outcome, standard
from c4drake.search import take_even
from c4drake.search.engine import Engine
from c4drake.search.levels import FIXED_DEPTH, LEVELS, STRONG
from c4drake.search.reference import VARIANTS, random_positions, reference_solve, variant
from c4drake.search.searcher import EngineError


@pytest.fixture(scope="module")
def engine() -> Engine:
    return Engine(standard())


@pytest.fixture(scope="module")
def unbooked() -> Engine:
    """The classic game without the opening book, so perfect's own search is what is tested."""
    eng = Engine(standard())
    eng.book = None
    return eng


def test_every_level_has_one_plan():
    assert set(FIXED_DEPTH) | set(STRONG) == set(LEVELS) and not set(FIXED_DEPTH) & set(STRONG)


@pytest.mark.parametrize("name", VARIANTS)
def test_every_level_plays_a_legal_move(name):
    rules = variant(name)
    eng = Engine(rules)
    for board, player in random_positions(rules, 3, 9, 2):
        for level in LEVELS:
            choice = eng.choose(board, player, level=level, time_limit=0.2, rng=random.Random(1))
            assert board.can_drop(choice.column)
            # a search, or a proof (take-even's is a check of the rules, not the kernel's nodes)
            assert (choice.nodes > 0 or choice.proof is not None) and choice.depth >= 1


@pytest.mark.parametrize("level", ["paper", 2, 3, 4, 5, "perfect"])
def test_takes_a_win_and_says_so(engine, level):
    board = Board.from_moves("010101")  # yellow has three in column 0
    choice = engine.choose(board, YELLOW, level=level, time_limit=0.5)
    assert choice.column == 0
    assert choice.exact and choice.value == 1 and choice.plies == 1
    assert choice.reason == "this completes my column, so I win"


@pytest.mark.parametrize("level", ["paper", 2, 3, 4, 5, "perfect"])
def test_blocks_an_immediate_threat_and_names_it(engine, level):
    board = Board.from_moves("01010")  # yellow threatens the top of column 0
    choice = engine.choose(board, RED, level=level, time_limit=0.5)
    assert choice.column == 0
    assert choice.reason == "I had to block your three in a column"


def test_reason_for_a_double_threat(engine):
    board = Board.from_moves("3344")
    assert engine.reason(board, YELLOW, 5) == "this makes two ways for me to win by row"
    assert engine.reason(board, YELLOW, 0) is None


def test_never_hands_the_opponent_a_capped_row():
    rules = variant("capped", 4, 5)
    board = Board.from_text([".....", ".....", "YY...", "RRR.Y"])
    eng = Engine(rules)
    # a yellow chip in column 3 would complete red's three-plus-yellow-cap
    assert reference_solve(rules, board, YELLOW)[2] == eng.solve(board, YELLOW, 30).best_moves
    assert 3 not in eng.solve(board, YELLOW, 30).best_moves
    for level in ("paper", 2, 3, 4, 5, "perfect"):
        assert eng.choose(board, YELLOW, level=level, time_limit=0.3).column != 3


def test_a_random_move_where_every_move_loses_is_still_one_that_loses_last():
    """Level 2's occasional random move: here every move loses within its horizon,
    and 3 loses at once; over many seeds it must never be the pick."""
    rules = variant("capped", 4, 5)
    board = Board.from_text([".....", ".....", "YY...", "RRR.Y"])
    eng = Engine(rules)
    picks = {eng.choose(board, YELLOW, level=2, time_limit=0.3, rng=random.Random(s)).column for s in range(200)}
    assert 3 not in picks and len(picks) > 1


def _refuted(engine: Engine, board: Board, player: int, column: int) -> bool:
    """Is ``column`` proven to lose (a null-window search below a draw)?"""
    pos = engine.search.position(board, player)
    engine.clear()
    engine.search.start(60.0)
    lost = engine.search.loses(pos, column)
    assert lost is not None  # not out of time
    return lost


def test_perfect_drops_a_move_it_refutes(unbooked):
    """Five chips: too early to solve, so perfect deepens and then checks its move."""
    board = Board.from_moves("34443")
    # the premise: deep searches prefer 4, and 4 loses (red's refutation takes well under a second)
    assert all(unbooked.deepening_move(board, RED, d) == 4 for d in (15, 17))
    assert _refuted(unbooked, board, RED, 4)
    unbooked.clear()
    assert unbooked.choose(board, RED, level="perfect", time_limit=4.0).column != 4


def test_perfect_still_blocks_when_the_block_only_delays_the_loss(unbooked):
    """Red must block yellow's column, and yellow wins anyway: the refuted block is
    still the move, because every other one loses at once."""
    board = Board.from_moves("3444343")
    assert _refuted(unbooked, board, RED, 3)
    unbooked.clear()
    choice = unbooked.choose(board, RED, level="perfect", time_limit=4.0)
    assert choice.column == 3 and choice.value in (-1, None)


def test_a_move_that_wins_in_few_nodes_is_found_though_the_root_solve_sinks_into_others():
    """From a lost match on "own, other, other, own in a row": red's 1 wins in under
    0.1 M nodes, but 3, searched first, takes more than 20 s, and perfect played 2,
    which loses. The win scan gives every move its share of the time."""
    engine = Engine(RuleSet([Condition("yrry", ((0, 0, "own"), (0, 1, "other"), (0, 2, "other"), (0, 3, "own")))]))
    board = Board.from_moves("330003056")
    s = engine.search
    pos = s.position(board, RED)
    assert pos.legal.index(1) > pos.legal.index(3)  # the premise: 3 comes first
    s.start(60.0)
    assert s.win_scan(pos, time.perf_counter() + 2.0) == 1
    board.drop(1, RED)
    engine.clear()
    assert engine.solve(board, YELLOW, 20.0).value == -1  # 1 wins for red indeed
    board.undo()
    engine.clear()
    choice = engine.choose(board, RED, level="perfect", time_limit=2.0)
    assert (choice.column, choice.value, choice.exact) == (1, 1, True)


def test_perfect_does_not_play_an_opening_move_that_delayed_take_even_refutes():
    """From a lost match on "own, other, other, own in a row": after 0 and 4, perfect played
    5, which delayed take-even refutes in under a second (red's 1, then red answers in odd
    columns) and the search cannot in five."""
    rules = RuleSet([Condition("yrry", ((0, 0, "own"), (0, 1, "other"), (0, 2, "other"), (0, 3, "own")))])
    board = Board.from_moves("04")
    search = Engine(rules).delayed
    refuted = {c for c in board.legal_moves() if search.refutes(board, YELLOW, c, time.perf_counter() + 10)}
    assert 5 in refuted and len(refuted) < 7, refuted
    assert Engine(rules).choose(board, YELLOW, level="perfect", time_limit=4.0).column not in refuted


def test_strong_levels_play_the_win_delayed_take_even_proves_for_the_position():
    """From a lost match on "own, other, other, own in a row": after "4613060" red's 3 wins
    (delayed take-even proves it in a twentieth of a second) and perfect played 6, which
    loses; the search alone finds no proof at 2 s. Asked about the position first, the strong
    levels play the win and say so."""
    rules = RuleSet([Condition("yrry", ((0, 0, "own"), (0, 1, "other"), (0, 2, "other"), (0, 3, "own")))])
    board = Board.from_moves("4613060")
    assert take_even.solve(rules, board, RED) is None  # plain take-even proves nothing here
    for level in (5, "perfect"):
        choice = Engine(rules).choose(board, RED, level=level, time_limit=1.0)
        assert (choice.column, choice.proof) == (3, "win"), (level, choice)


def test_low_levels_vary_strong_levels_are_repeatable(engine):
    empty = Board()
    gentle = {engine.choose(empty, YELLOW, level=1, rng=random.Random(s)).column for s in range(20)}
    assert len(gentle) > 2
    board = Board.from_moves("33443")
    firm = {engine.choose(board, RED, level="paper").column for _ in range(3)}
    assert len(firm) == 1


def test_errors(engine):
    with pytest.raises(EngineError, match="already over"):
        engine.choose(Board.from_moves("0101010"), RED)
    with pytest.raises(EngineError, match="unknown level"):
        engine.choose(Board(), YELLOW, level=9)
    with pytest.raises(BoardError, match="rules are for 6 x 7"):
        engine.choose(Board(5, 4), YELLOW)
    with pytest.raises(EngineError, match="time limit"):
        engine.solve(Board(), YELLOW, 0)
    with pytest.raises(EngineError, match="weights needs 9 numbers"):
        Engine(standard(), weights=(0, 200, 20, 2, 0))


def test_unsolved_search_still_names_a_move(engine):
    analysis = engine.solve(Board(), YELLOW, time_limit=0.3)
    assert not analysis.exact and analysis.value is None and analysis.plies is None
    assert len(analysis.best_moves) == 1 and 0 <= analysis.best_moves[0] < 7


def _analyze(capsys, *argv):
    rc = cli.main(["analyze", *argv])
    out = capsys.readouterr()
    return rc, out.out, out.err


def test_analyze_json_matches_reference(capsys):
    rules = standard()
    board, player = random_positions(rules, 1, 28, 8)[0]
    moves = "".join(str(c) for _, c in board.history)
    rc, out, _ = _analyze(capsys, "--moves", moves, "--json")
    assert rc == 0
    data = json.loads(out)
    assert set(data) == {"value", "plies", "exact", "best_moves", "depth", "nodes", "seconds"}
    assert data["exact"] is True
    assert (data["value"], data["plies"], data["best_moves"]) == reference_solve(rules, board, player)


def test_analyze_with_a_rules_file(tmp_path, capsys):
    rules = variant("corners", 5, 4)
    path = tmp_path / "corners.json"
    rules.save(path)
    board, player = random_positions(rules, 1, 8, 4)[0]
    moves = "".join(str(c) for _, c in board.history)
    rc, out, _ = _analyze(capsys, "--moves", moves, "--rules", str(path), "--json")
    data = json.loads(out)
    assert rc == 0 and (data["value"], data["plies"], data["best_moves"]) == reference_solve(rules, board, player)
    rc, out, _ = _analyze(capsys, "--moves", moves, "--rules", str(path))
    assert rc == 0 and "best moves:" in out


@pytest.mark.parametrize("moves,message", [
    ("39", "move 2 (9): column 9 is off the board"),
    ("0101010", "the game is already over after move 7: yellow has won"),
    ("01010101", "moves after it cannot be played"),
    ("3a", "'a' is not a column digit"),
    ("0000000", "move 7 (0): column 0 is full"),
])
def test_analyze_rejects_bad_sequences(capsys, moves, message):
    rc, _, err = _analyze(capsys, "--moves", moves)
    assert rc == 2 and message in err and err.startswith("c4drake: error:")


def test_experiment_standard_runs_and_its_log_replays():
    res = run_standard(games=2, seed=3, rules=standard(), strong_time=0.05)
    assert res["paper_reported"]["wins"] == 7
    names = {c.name for c in standard().conditions}
    for key in ("paper_level", "strong_level"):
        s = res[key]
        assert s["wins"] + s["losses"] + s["draws"] == 2
        for g in s["games"]:
            _, result = play_outcome(standard(), [int(c) for c in g["moves"]])
            robot = YELLOW if g["robot"] == "yellow" else RED
            expect = "draw" if result == 0 else ("win" if result == robot else "loss")
            assert g["result"] == expect and g["recognised"]
            assert (g["condition"] in names) if result else g["condition"] is None


def test_experiment_standard_says_what_teaching_took_beside_the_papers_four_demonstrations():
    res = run_standard(games=1, seed=0, strong_time=0.05)
    t = res["teaching"]
    assert t["demonstrations"] == 1 and 0 < t["symmetry_questions"] < t["questions"] <= 12
    assert (f"taught from 1 demonstration and {t['questions']} questions ({t['symmetry_questions']} of them "
            "about symmetric images") in report(res)
    assert "paper: 4 demonstrations, one per condition, at most 11 questions each" in report(res)


def test_experiment_standard_registers_under_an_experiment_parser(capsys, monkeypatch):
    # the learner's own tests cover teaching; here only the command's wiring is under test
    monkeypatch.setattr("c4drake.experiments.standard.learned_rules", lambda seed=0: (standard(), "standard", None))
    args = cli.build_parser().parse_args(["experiment", "standard", "--games", "1", "--strong-time", "0.05",
                                          "--json"])
    assert args.func(args) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["paper_level"]["wins"] + data["paper_level"]["losses"] + data["paper_level"]["draws"] == 1


def _chips(rows: int, cells: list[tuple[int, int]]) -> int:
    return sum(1 << (c * (rows + 1) + r) for r, c in cells)


@pytest.mark.parametrize("row,good", [(2, True), (1, False)])
def test_threat_counts_by_the_row_parity_alternating_play_leaves_its_owner(row, good):
    """Yellow (first to move) keeps the odd rows counted from 1; red the even ones."""
    weights = (0, 0, 0, 0, 0, 400, 100, 7, 0)  # threat terms only
    eng = Engine(standard(), weights=weights)
    evaluate, T = eng.compiled.kernel.evaluate, eng.compiled.tables
    three = _chips(6, [(row, 0), (row, 1), (row, 2)])  # threat at (row, 3), not playable
    yellow_value = 400 if good else 100
    assert int(evaluate(T, three, 0, 0)) == yellow_value  # yellow's chips, yellow to move
    assert int(evaluate(T, 0, three, 1)) == -yellow_value  # the same, red to move
    # red's own parity is the other one
    assert int(evaluate(T, three, 0, 1)) == (100 if good else 400)


def test_threat_above_an_opponent_threat_and_a_playable_threat():
    weights = (0, 0, 0, 0, 0, 400, 100, 7, 1000)
    eng = Engine(standard(), weights=weights)
    evaluate, T = eng.compiled.kernel.evaluate, eng.compiled.tables
    yellow = _chips(6, [(2, 0), (2, 1), (2, 2)])  # threat at (2, 3)
    red = _chips(6, [(1, 4), (1, 5), (1, 6)])  # threat at (1, 3), right below yellow's
    # yellow's threat sits above red's: worth the "dead" weight; red's on its own parity
    assert int(evaluate(T, yellow, red, 0)) == 7 - 400
    low = _chips(6, [(0, 0), (0, 1), (0, 2)])  # threat at (0, 3): yellow can play it now
    assert int(evaluate(T, low, 0, 0)) == 400 + 1000
    assert int(evaluate(T, low, 0, 1)) == 100 + 1000  # red's, off its parity
    assert int(evaluate(T, 0, low, 1)) == -400  # only the side to move wins next ply


def test_paper_level_evaluation_is_the_plain_count_of_open_placements():
    """The baseline does not get stronger when the robot's own evaluation does."""
    rules = standard()
    eng = Engine(rules)
    weights = (0, 200, 20, 2, 0)
    rng = random.Random(4)
    for _ in range(200):
        board = Board()
        for _ in range(rng.randint(0, 20)):
            legal = board.legal_moves()
            board.drop(rng.choice(legal), YELLOW if sum(board.heights) % 2 == 0 else RED)
        y, r = bitboards(board)
        expect = 0
        for q, (a, z) in enumerate(((y, r), (r, y))):
            for _, pl in rules.placements[YELLOW if q == 0 else RED]:
                if pl.own & z:
                    continue
                expect += (1 if q == 0 else -1) * weights[max(1, bin(pl.own & ~a).count("1"))]
        assert int(eng.compiled.kernel.evaluate(eng.paper_tables, y, r, 0)) == expect
