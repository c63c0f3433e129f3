"""The active learner against the simulated teacher: exact rules, few questions, legal boards.

Agreement is checked by meaning (``c4drake.experiments.agreement``): both players'
win tests on random, planted and one-chip-off boards, and in random games.
"""
from __future__ import annotations

import json
import random
import subprocess
import sys
from statistics import mean

import pytest
from support import replay_transcript

from c4drake.experiments.agreement import agreement
from c4drake.experiments.variants import random_pattern
from c4drake.game.board import RED, YELLOW, Board
from c4drake.game.gametree import GameTreeError, board_to_branch, branch_to_board, is_legal_position
from c4drake.game.operations import apply_operations
from c4drake.game.rules import Condition, RuleSet, standard
from c4drake.learn.composer import Composer
from c4drake.learn.empties import EmptyCells
from c4drake.learn.learner import ConditionLearner
from c4drake.learn.questions import ALL, Question
from c4drake.learn.session import learn_condition, teach
from c4drake.learn.teacher import SimulatedTeacher, same_meaning

ROW4 = ((0, 0, "own"), (0, 1, "own"), (0, 2, "own"), (0, 3, "own"))
SQUARE = ((0, 0, "own"), (0, 1, "own"), (1, 0, "own"), (1, 1, "own"))
VARIANTS = {
    "only on one row": RuleSet([Condition("bottom-row", ROW4, tuple((0, c) for c in range(7)))]),
    "only in one column": RuleSet([Condition("col3", ((0, 0, "own"), (1, 0, "own"), (2, 0, "own")),
                                             tuple((r, 3) for r in range(6)))]),
    "only where shown": RuleSet([Condition("corner", SQUARE, ((0, 0),))]),
    "needs red chips": RuleSet([Condition("yrry", ((0, 0, "own"), (0, 1, "other"), (0, 2, "other"), (0, 3, "own")))]),
    "needs an empty cell": RuleSet([Condition("capped", ((0, 0, "own"), (1, 0, "own"), (2, 0, "own"), (3, 0, "empty")))]),
    "needs an empty gap": RuleSet([Condition("gap", ((0, 0, "own"), (0, 1, "own"), (0, 2, "empty"), (0, 3, "own")))]),
    "only yellow wins": RuleSet([Condition("y-diag3", ((0, 0, "own"), (1, 1, "own"), (2, 2, "own")), "any", (YELLOW,))]),
    "shown, with a red chip": RuleSet([Condition("yr", ((0, 0, "own"), (0, 1, "other"), (1, 0, "own")), ((0, 2),))]),
}


def _learn(truth: RuleSet, seed: int = 0, **kw) -> tuple[RuleSet, dict]:
    """A teaching session; every question in its transcript replays to its board."""
    learned, report = teach(SimulatedTeacher(truth, seed=seed), **kw)
    replay_transcript(report["transcript"])
    return learned, report


@pytest.fixture(scope="module")
def standard_alone() -> dict[str, list[tuple[RuleSet, dict]]]:
    """Each standard condition taught alone, from the teacher's demonstrations for seeds 0-2."""
    return {c.name: [_learn(RuleSet([c]), s) for s in range(3)] for c in standard().conditions}


def test_standard_conditions_are_learned_exactly(standard_alone) -> None:
    for cond in standard().conditions:
        for learned, report in standard_alone[cond.name][:1]:
            assert len(learned.conditions) == 1 and report["rejected"] == 0
            assert same_meaning(learned.conditions[0], cond, 6, 7)
            agree = agreement(RuleSet([cond]), learned, boards=10000, games=300, seed=1)
            assert agree.ok, agree.examples


def test_standard_conditions_need_few_questions(standard_alone) -> None:
    # the learner's own questions per condition (the symmetry questions after it are counted apart)
    counts = {name: [r["conditions"][0]["questions"] for _, r in runs] for name, runs in standard_alone.items()}
    assert all(n <= 11 for ns in counts.values() for n in ns), counts
    assert mean(n for ns in counts.values() for n in ns) <= 7.0, counts
    for runs in standard_alone.values():
        for learned, _ in runs[1:]:
            assert agreement(RuleSet([c for c in standard().conditions if c.name == learned.conditions[0].name]),
                             learned, boards=1000, games=20).ok


def test_whole_standard_game_is_taught_in_one_session() -> None:
    learned, report = _learn(standard())
    assert [c["name"] for c in report["conditions"]] == ["row", "column", "diagonal", "anti-diagonal"]
    assert all(c["questions"] <= 11 and c["confirmed"] for c in report["conditions"])
    assert report["questions_total"] == sum(c["questions"] + c["symmetry_questions"] for c in report["conditions"])
    assert agreement(standard(), learned, boards=10000, games=300, seed=2).ok


@pytest.mark.parametrize("kind", list(VARIANTS))
def test_variant_kinds_are_learned_exactly(kind: str) -> None:
    truth = VARIANTS[kind]
    learned, report = _learn(truth)
    assert report["rejected"] == 0
    assert all(c["questions"] <= 11 for c in report["conditions"]), report["conditions"]
    agree = agreement(truth, learned, boards=10000, games=300, seed=3)
    assert agree.ok, (report["conditions"], agree.examples)


def test_standard_plus_a_house_rule() -> None:
    """The house rule (a 2x2 square) is unknown while the diagonals are taught, so some
    question boards are wins by it; the stated-back check catches the resulting mistakes."""
    truth = RuleSet(standard().conditions + [Condition("square", SQUARE)])
    learned, report = _learn(truth)
    assert agreement(truth, learned, boards=10000, games=300, seed=4).ok
    assert all(c["questions"] <= 11 for c in report["conditions"])
    assert len(learned.conditions) == 5


def test_fifty_random_patterns_are_learned_exactly() -> None:
    """Fewer boards per pattern here (1,000 + 30 games); bench/learner.py checks 10,000 + 300."""
    rng = random.Random(11)
    counts = []
    for i in range(50):
        truth = RuleSet([random_pattern(rng, f"p{i}")])
        learned, report = _learn(truth, seed=i)
        counts += [c["questions"] for c in report["conditions"]]
        agree = agreement(truth, learned, boards=1000, games=30, seed=i)
        assert agree.ok, (i, truth.conditions[0].cells, report["conditions"])
    assert max(counts) <= 11, counts


# -- the session interface -----------------------------------------------------------

def test_every_question_is_a_legal_board_built_from_the_demonstration() -> None:
    truth = RuleSet([standard().conditions[2]])
    demo = SimulatedTeacher(truth, seed=5).demonstrate(None)
    learner = ConditionLearner(demo)
    seen = 0
    while (q := learner.next_question()) is not None:
        assert isinstance(q, Question) and q.kind in ALL and set(q.kinds) <= set(ALL)
        assert is_legal_position(q.board) and q.board.fits_alternating_play()
        assert branch_to_board(q.branch) == q.board
        assert q.text == f"Is this a win for {'yellow' if q.player == YELLOW else 'red'}?"
        assert q.change.startswith("I ") and q.operations and q.calls == [str(o) for o in q.operations]
        replayed = apply_operations(board_to_branch(demo, pad=True), q.operations)  # what `tree apply` does
        assert replayed == q.branch and branch_to_board(replayed) == q.board
        learner.answer(q, truth.is_win(q.board, q.player))
        seen += 1
    assert seen >= 4 and learner.unconfirmed() == []


def test_a_moved_pattern_standing_on_the_other_colours_copy_says_which_colour_it_asks_about() -> None:
    """A row moved up (and its colours swapped) stands on the demonstrated row: the question says
    that the other colour's chips still make the pattern and which colour it asks about."""
    truth = RuleSet([standard().conditions[0]])
    demo = SimulatedTeacher(truth, seed=0).demonstrate(None)
    learner = ConditionLearner(demo)
    said = 0
    while (q := learner.next_question()) is not None:
        asked, other_colour = ("yellow", RED) if q.player == YELLOW else ("red", YELLOW)
        moved = {"p1_translation", "colour"} & set(q.kinds)
        if moved and truth.is_win(q.board, other_colour):
            assert q.change.endswith(f"still make your pattern too: I am asking about {asked}'s"), q.change
            said += 1
        elif moved:
            assert "still make your pattern" not in q.change, q.change
        learner.answer(q, truth.is_win(q.board, q.player))
    assert said >= 1


def test_describe_result_and_example_board() -> None:
    truth = RuleSet([standard().conditions[1]])
    demo = SimulatedTeacher(truth, seed=0).demonstrate(None)
    cond, history = learn_condition(demo, truth.is_win)
    learner = ConditionLearner(demo)
    for q, a in history:
        assert learner.next_question().board == q.board
        learner.answer(learner._pending, a)
    assert learner.next_question() is None
    assert learner.describe() == "four yellow chips in a column, anywhere; red wins the same way"
    example = learner.example_board()
    assert is_legal_position(example) and truth.is_win(example, YELLOW)
    assert json.loads(json.dumps(cond.to_dict()))["anchors"] == "any"


def test_result_is_usable_mid_way_and_the_budget_is_honoured() -> None:
    truth = RuleSet([standard().conditions[0]])
    demo = SimulatedTeacher(truth).demonstrate(None)
    learner = ConditionLearner(demo, budget=2)
    mid = learner.result()
    assert RuleSet([mid]).is_win(demo, YELLOW)  # most specific reading still covers the demo
    assert mid.anchors != "any" and mid.winners == (YELLOW,)
    asked = 0
    while (q := learner.next_question()) is not None:
        learner.answer(q, truth.is_win(q.board, q.player))
        asked += 1
    assert asked == 2 and learner.unconfirmed()


def test_known_conditions_never_answer_a_question() -> None:
    truth = standard()
    known = RuleSet(truth.conditions[:2])
    demo = SimulatedTeacher(truth, seed=1).demonstrate(known)
    learner = ConditionLearner(demo, known)
    while (q := learner.next_question()) is not None:
        assert not known.is_win(q.board, q.player)
        learner.answer(q, truth.is_win(q.board, q.player))
    assert same_meaning(learner.result(), truth.conditions[2], 6, 7)
    with pytest.raises(ValueError, match="already a win"):
        ConditionLearner(Board.from_text(["......."] * 5 + ["YYYY..."]), known)


def test_bad_demonstrations_and_answers_are_refused() -> None:
    with pytest.raises(ValueError, match="no yellow chip"):
        ConditionLearner(Board())
    with pytest.raises(ValueError, match="unknown question type"):
        ConditionLearner(Board.from_moves("0"), question_types=("colour", "magic"))
    learner = ConditionLearner(Board.from_text(["......."] * 5 + ["YYYY..."]))
    learner.next_question()
    with pytest.raises(ValueError, match="next_question"):
        learner.answer(Question("colour", "win", board_to_branch(Board()), Board(), 1, (), "", ""), True)


def test_removed_question_types_keep_the_most_specific_reading() -> None:
    truth = RuleSet([standard().conditions[2]])
    demo = SimulatedTeacher(truth, seed=0).demonstrate(None)
    for removed in ("p1_translation", "p2_actions", "either_actions", "p1_count"):
        types = tuple(t for t in ALL if t != removed)
        cond, history = learn_condition(demo, truth.is_win, question_types=types)
        assert all(removed not in q.kinds for q, _ in history)
        kinds = [k for *_, k in cond.cells]
        if removed == "p1_translation":
            assert len(cond.anchors) == 1
        if removed == "p2_actions":
            assert kinds.count("other") == demo.count(RED)
        if removed == "either_actions":
            assert "empty" in kinds
        if removed == "p1_count":
            assert kinds.count("own") == 4


def test_noisy_teacher_is_caught_and_the_rule_still_recovered() -> None:
    recovered = 0
    flipped = 0
    for seed in range(6):
        truth = RuleSet([standard().conditions[seed % 4]])
        teacher = SimulatedTeacher(truth, seed=seed, noise=0.1)
        learned, report = teach(teacher)
        flipped += teacher.flipped
        recovered += agreement(truth, learned, boards=1500, games=20, seed=seed).ok
    assert flipped > 0 and recovered >= 5


def test_the_transcript_replays_with_the_tree_apply_command_and_uses_every_operation(tmp_path) -> None:
    kinds = set()
    for truth in (standard(), VARIANTS["needs red chips"], VARIANTS["only where shown"]):
        kinds |= replay_transcript(_learn(truth)[1]["transcript"])
    assert kinds == {"translate", "add_action", "remove_action"}
    learned, report = _learn(RuleSet([standard().conditions[2]]), seed=1)
    transcript = report["transcript"]
    demo = tmp_path / "demo.json"
    demo.write_text(json.dumps(transcript["demonstrations"][0]["board"]))
    for i, q in enumerate(transcript["questions"][:4]):
        ops = tmp_path / f"q{i}.json"
        ops.write_text(json.dumps(q))
        out = subprocess.run([sys.executable, "-m", "c4drake", "tree", "apply", "--board", str(demo), "--ops",
                              str(ops), "--json"], capture_output=True, text=True)
        assert out.returncode == 0, out.stderr
        assert json.loads(out.stdout.splitlines()[-1])["board"] == q["board"]


def test_teach_command_writes_rules_and_report(tmp_path) -> None:
    truth = tmp_path / "truth.json"
    RuleSet([standard().conditions[1], Condition("yrry", VARIANTS["needs red chips"].conditions[0].cells)]).save(truth)
    out, rep = tmp_path / "learned.json", tmp_path / "report.json"
    run = subprocess.run([sys.executable, "-m", "c4drake.cli", "teach", "--truth", str(truth), "--out", str(out),
                          "--seed", "3", "--budget", "15", "--report", str(rep)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "Is this a win for" in run.stdout and "Teacher: no" in run.stdout
    report = json.loads(rep.read_text())
    assert [set(c) >= {"name", "questions"} for c in report["conditions"]] == [True, True]
    assert report["questions_total"] == sum(c["questions"] + c["symmetry_questions"] for c in report["conditions"])
    assert agreement(RuleSet.load(truth), RuleSet.load(out), boards=3000, games=50).ok
    bad = subprocess.run([sys.executable, "-m", "c4drake.cli", "teach", "--truth", str(truth), "--out", str(out),
                          "--noise", "0.7"], capture_output=True, text=True)
    assert bad.returncode == 2 and "noise must be in" in bad.stderr


def test_empty_cell_group_tests_halve_a_pool_and_recheck_a_contradiction() -> None:
    """A "no" leaves a pool of cells one of which must stay empty; halving it settles the
    cell, and a "yes" that empties a pool is counted and the pool is asked again."""
    demo = Board.from_text(["......."] * 5 + ["YYY...."])
    empties = EmptyCells(demo)
    assert empties.open == {(0, 3), (1, 0), (1, 1), (1, 2), (1, 3)}
    assert empties.tests()[0] == frozenset(empties.open)
    empties.answer(frozenset({(0, 3), (1, 3)}), False)
    assert empties.tests() == [frozenset({(0, 3)}), frozenset({(1, 3)})]
    empties.answer(frozenset({(1, 3)}), True)
    assert empties.required == {(0, 3)} and (1, 3) in empties.out and not empties.pools
    pool = frozenset({(1, 0), (1, 1)})
    empties.answer(pool, False)
    empties.answer(pool, True)
    assert empties.contradictions == 1 and empties.tests() == [pool]
    empties.answer(pool, False)
    assert empties.recheck is None and empties.pools == [set(pool)] and pool <= empties.open


# -- what keeps the learner fast must not change what it asks ----------------------------

def _forget(learner: ConditionLearner) -> None:
    """Drop everything the learner remembers between questions (layouts, answers, legality)."""
    learner.composer.forget()
    learner.clean.forget()
    learner.vs._answers.clear()
    learner.vs._alive_key = None


@pytest.mark.parametrize("case", ["anti-diagonal, three known", "random pattern", "needs an empty gap",
                                  "shown, with a red chip"])
def test_remembered_work_never_changes_the_questions(case: str) -> None:
    known = None
    if case == "anti-diagonal, three known":
        truth = RuleSet(standard().conditions + [Condition("square", SQUARE)])
        known = RuleSet(standard().conditions[:3])
    elif case == "random pattern":
        truth = RuleSet([random_pattern(random.Random(7), "p")])
    else:
        truth = VARIANTS[case]
    demo = SimulatedTeacher(truth, seed=2).demonstrate(known)
    remembering, forgetting = ConditionLearner(demo, known), ConditionLearner(demo, known)
    asked = 0
    while True:
        q = remembering.next_question()
        _forget(forgetting)
        q2 = forgetting.next_question()
        assert (q is None) == (q2 is None)
        if q is None:
            break
        assert (q.board, q.player, q.kinds, q.change, q.calls) == (q2.board, q2.player, q2.kinds, q2.change, q2.calls)
        yes = truth.is_win(q.board, q.player)
        remembering.answer(q, yes)
        forgetting.answer(q2, yes)
        asked += 1
    assert asked >= 4
    assert remembering.result().to_dict() == forgetting.result().to_dict()


def _random_request(rng: random.Random) -> tuple[dict, list]:
    """Chips (0 = keep empty) low on the board, sometimes one off it, and cells to keep clear."""
    assign = {}
    for _ in range(rng.randint(1, 7)):
        assign[(rng.randint(0, 4), rng.randint(-1 if rng.random() < 0.05 else 0, 6))] = rng.choice((1, 1, 2, 2, 0))
    clear = [(rng.randint(0, 5), rng.randint(0, 6)) for _ in range(rng.randint(0, 8))]
    return assign, clear


def test_every_composed_board_is_the_image_of_its_operations() -> None:
    """Random requests on random demonstrations: the board is the branch the operations make
    from the demonstration's, it holds every requested cell and what ``sure_grid`` says every
    layout holds, and it is a position alternating play reaches."""
    rng = random.Random(3)
    built = 0
    for k in range(120):
        demo = Board()
        for _ in range(rng.randint(1, 8)):
            demo.drop(rng.choice(demo.legal_moves()), rng.choice((YELLOW, RED)))
        demo_branch = board_to_branch(demo, pad=True)
        composer = Composer(demo, demo_branch, None)
        for _ in range(4):
            base, clear = _random_request(rng)
            at = (rng.randint(-1, 1), rng.randint(-2, 2))
            made = composer.compose(base, at, clear, variant=rng.randint(0, 1), tries=2)
            if made is None:
                continue
            built += 1
            assert branch_to_board(apply_operations(demo_branch, made.operations)) == made.board
            assert made.branch == apply_operations(demo_branch, made.operations)
            where = {(r + at[0], c + at[1]): v for (r, c), v in base.items()}
            assert all(made.board[cell] == v for cell, v in where.items()), (base, at)
            sure = composer.sure_grid(where, clear)
            fixed = sure != 3
            assert (made.board.grid[fixed] == sure[fixed]).all(), (base, at, clear)
            assert is_legal_position(made.board) and made.board.fits_alternating_play()
    assert built > 100


def test_remembered_legality_agrees_with_building_the_branch() -> None:
    rng = random.Random(4)
    legal = 0
    for _ in range(400):
        board = Board()
        for _ in range(rng.randint(0, 20)):
            col = rng.choice(board.legal_moves())
            board.drop(col, rng.choice((YELLOW, RED)) if rng.random() < 0.3 else (YELLOW if len(board.history) % 2 == 0 else RED))
        for effort in (150, 20000):
            try:
                board_to_branch(board, effort=effort)
                expected = True
            except GameTreeError:
                expected = False
            assert is_legal_position(board, effort) == expected, (board.to_text(), effort)
            legal += expected
    assert 0 < legal < 800
