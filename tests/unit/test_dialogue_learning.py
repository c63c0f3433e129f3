"""The dialogue teaches beyond the paper: symmetric images, red's ways, ways to lose, revisions.

Each session is the real dialogue, learner and teacher, typed by the simulated
person (`dialogue.person.SimulatedPerson`) on the pure-Python body: what is
checked is what a person at the terminal would get, and what is saved.
"""
from __future__ import annotations

from pathlib import Path

from fake_body import FakeBody

from c4drake.game.board import RED, YELLOW
from c4drake.game.rules import Condition, RuleSet, standard
from c4drake.learn.teacher import SimulatedTeacher, same_meaning
from dialogue.conversation import Phase, Settings
from dialogue.core import Dialogue
from dialogue.person import SimulatedPerson, run_scripted
from dialogue.progress import Progress, progress_path

ROW, COLUMN, DIAGONAL = standard().conditions[:3]
THREE_UP = ((0, 0, "own"), (1, 0, "own"), (2, 0, "own"))
# four in a column counts only in the three columns on the left
LEFT_COLUMNS = Condition("left column", COLUMN.cells, tuple((r, c) for c in range(3) for r in range(3)),
                         (YELLOW, RED))


def session(truth: RuleSet, tmp_path: Path, pictures: bool = False) -> tuple[Dialogue, RuleSet]:
    settings = Settings(rules_path=tmp_path / "rules.json", pictures=pictures, pictures_dir=tmp_path / "pictures",
                        picture_width=16, time_limit=0.05, seed=0)
    d = Dialogue(FakeBody(), settings, lambda _text: None)
    person = SimulatedPerson(SimulatedTeacher(truth, seed=0), truth, games=0, seed=0)
    assert run_scripted(d, person, echo=lambda _line: None) == 0
    return d, RuleSet.load(tmp_path / "rules.json")


def means_the_same(learned: RuleSet, truth: RuleSet) -> bool:
    """Every learned rule is a true one and every true one was learned."""
    rows, cols = truth.rows, truth.columns
    return (all(any(same_meaning(c, t, rows, cols) for t in truth.conditions) for c in learned.conditions)
            and all(any(same_meaning(c, t, rows, cols) for c in learned.conditions) for t in truth.conditions))


def test_the_standard_game_from_one_demonstration_with_pictures_of_its_images(tmp_path: Path) -> None:
    d, learned = session(standard(), tmp_path, pictures=True)
    said = "\n".join(d.transcript)
    assert means_the_same(learned, standard()) and len(learned.conditions) == 4
    assert said.count("Can you please show me a way to win?") == 1
    assert "Shapes like yours, mirrored or turned, might count too." in said
    assert any(p.name.endswith(".png") and "-shape-" in p.name for p in (tmp_path / "pictures").iterdir())
    assert sum(bool(c.extra.get("from_symmetry")) for c in learned.conditions) == 3


def test_a_way_for_red_alone_is_learned_as_reds(tmp_path: Path) -> None:
    truth = RuleSet([Condition("red row", ROW.cells, "any", (RED,))])
    d, learned = session(truth, tmp_path)
    assert means_the_same(learned, truth) and learned.conditions[0].players == (RED,)
    assert any(t.endswith("Is this a win for red?") for t in d.transcript)


def test_whose_way_is_asked_when_both_colours_are_shown(tmp_path: Path) -> None:
    settings = Settings(rules_path=tmp_path / "rules.json", pictures=False, time_limit=0.05, seed=0)
    d = Dialogue(FakeBody(), settings, lambda _text: None)
    d.start()
    for line in ("2", "y", "0", "r 1", "r 1", "r 1", "r 1", "done", "y"):
        d.handle(line)
    assert d.phase is Phase.WHOSE and d.transcript[-1] == "Baxter: Is this a way for yellow to win? (n: it is red's)"
    d.handle("n")
    assert d.lesson is not None and d.lesson.player == RED and d.phase is Phase.QUESTION
    assert d.learner is not None and d.seen is not None and d.learner.own == d.seen.chips(RED)


def test_ways_to_lose_follow_the_ways_to_win(tmp_path: Path) -> None:
    truth = RuleSet([ROW, Condition.losing("three up", THREE_UP, "any", (YELLOW, RED))])
    d, learned = session(truth, tmp_path)
    said = "\n".join(d.transcript)
    assert means_the_same(learned, truth)
    assert [c.is_loss for c in learned.conditions].count(True) >= 1
    assert "Baxter: Is there a way to lose?" in said and "Can you please show me a way to lose?" in said
    assert "a loss for yellow?" in said or "a loss for red?" in said


def test_a_refused_rule_is_revised_where_it_is_wrong_not_taught_again(tmp_path: Path) -> None:
    truth = RuleSet([LEFT_COLUMNS])
    d, learned = session(truth, tmp_path)
    said = "\n".join(d.transcript)
    assert means_the_same(learned, truth)
    assert "Then part of what I learned is wrong. Let me find which part." in said
    assert "Can you show me the same way to win somewhere else on the board?" in said
    assert said.count("Can you please show me a way to win?") == 1  # never started over


def test_stopping_during_a_revision_loses_nothing(tmp_path: Path) -> None:
    truth = RuleSet([LEFT_COLUMNS])
    settings = Settings(rules_path=tmp_path / "rules.json", pictures=False, time_limit=0.05, seed=0)
    d = Dialogue(FakeBody(), settings, lambda _text: None)
    person = SimulatedPerson(SimulatedTeacher(truth, seed=0), truth, games=0, seed=0)
    d.start()
    while not (d.phase is Phase.QUESTION and d.learner is not None and d.learner.revision.places is not None):
        d.handle(person.reply(d))
    d.handle(person.reply(d))  # one place question answered, then the end of input
    d.eof()
    notes = Progress.load(progress_path(settings.rules_path))
    assert notes is not None and {"rejected", "elsewhere"} <= {a.kind for a in notes.answers}

    again = Dialogue(FakeBody(), settings, lambda _text: None)
    again.start()
    assert again.phase is Phase.RESUME
    again.handle("y")
    assert again.phase is Phase.QUESTION and again.learner is not None
    assert again.learner.revision.places is not None  # the revision is back where it was
    later = SimulatedPerson(SimulatedTeacher(truth, seed=0), truth, games=0, seed=0)
    while not again.finished:
        again.handle(later.reply(again))
    assert means_the_same(RuleSet.load(settings.rules_path), truth)


def test_a_game_with_no_way_to_win_is_taught_by_its_ways_to_lose(tmp_path: Path) -> None:
    misere = RuleSet([Condition.losing(c.name, c.cells, c.anchors, c.players) for c in standard().conditions])
    d, learned = session(misere, tmp_path)
    said = "\n".join(d.transcript)
    assert "Baxter: All right: there is no way to win." in said
    assert means_the_same(learned, misere) and all(c.is_loss for c in learned.conditions)
    assert said.count("Can you please show me a way to lose?") == 1  # the other three lines by symmetry


def test_a_game_lost_by_a_way_to_lose_is_announced_so(tmp_path: Path) -> None:
    rules = RuleSet([ROW, Condition.losing("three up", THREE_UP, "any", (YELLOW, RED))])
    settings = Settings(rules_path=tmp_path / "rules.json", pictures=False, time_limit=0.05, seed=0)
    d = Dialogue(FakeBody(), settings, lambda _text: None, rules=rules)
    d.start()
    for line in ("1", "me"):
        d.handle(line)
    while d.phase is Phase.MOVE:  # the person stacks the leftmost open column, so makes three up soon
        assert d.game is not None
        d.handle(str(d.game.board.legal_moves()[0]))
    assert d.phase is Phase.AGAIN
    assert "Baxter: I win: three yellow chips in a column, a way to lose." in d.transcript
