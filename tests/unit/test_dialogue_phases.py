"""The dialogue's phase machine: every phase, every kind of answer, with a body in pure Python.

The learner and the engine are the real ones; only the body is fake (a board
in memory that its camera reads back and its arm always reaches, with faults to
order), so the whole conversation runs in the unit half, without Drake.
"""
from __future__ import annotations

import re
from pathlib import Path

import pytest
from dialogue_script import COLUMN_TRUTH, CTRL_C, DEMO, EOF, dialogue_at, settings_in, truthful, type_in
from fake_body import FakeBody, MoveReport

from c4drake.game.board import YELLOW, Board
from c4drake.game.gametree import GameTree
from c4drake.game.match import winning_drop
from c4drake.game.rules import RuleSet, standard
from c4drake.game.words import plural
from c4drake.learn.teacher import SimulatedTeacher, same_meaning
from c4drake.search.memory import LossMemory
from c4drake.search.reference import variant
from dialogue.conversation import Phase, Settings
from dialogue.core import Dialogue
from dialogue.person import SimulatedPerson, run_scripted
from dialogue.phases import PHASES
from dialogue.progress import progress_path
from dialogue.teaching import OTHER_GAME_QUESTION, TWO_TAKING_TURNS


def stopped_mid_questions(tmp_path: Path) -> None:
    """A first session that ends (EOF) after two answers: it leaves notes and no rules."""
    d = dialogue_at(Phase.QUESTION, tmp_path)
    while d.asked <= 2:
        d.handle(truthful(d))
    d.eof()
    assert progress_path(d.settings.rules_path).exists() and not d.settings.rules_path.exists()


def games_offered(tmp_path: Path) -> Dialogue:
    """A session of the library of saved games that knows one game: it starts by offering the list."""
    RuleSet(COLUMN_TRUTH.conditions, extra={"name": "columns"}).save(tmp_path / "games" / "columns.json")
    settings = Settings(library=tmp_path / "games", pictures_dir=tmp_path / "pictures", picture_width=16,
                        time_limit=0.05, seed=0)
    d = Dialogue(FakeBody(), settings, lambda _text: None)
    d.start()
    return d


def at(phase: Phase, tmp_path: Path) -> Dialogue:
    """``phase`` reached the way a person gets there; the quit question asked from 'another way?',
    the other-game offer after 'players do not take turns', where-is-the-chip after a first
    demonstration chip the camera could not see."""
    if phase is Phase.GAMES:
        return games_offered(tmp_path)
    if phase is Phase.RESUME:
        stopped_mid_questions(tmp_path)
    if phase is Phase.QUIT_ASK:
        d = dialogue_at(Phase.ANOTHER, tmp_path)
        d.handle("quit")
        return d
    if phase is Phase.OTHER_GAME:
        d = dialogue_at(Phase.TURNS, tmp_path)
        d.handle("n")
        return d
    if phase is Phase.WHERE:
        return dialogue_at(phase, tmp_path, body=FakeBody(hidden={1}))
    if phase is Phase.WHOSE:  # a demonstration with chips of both colours
        d = dialogue_at(Phase.DEMONSTRATE, tmp_path)
        for line in ("r 0", "3", "3", "3", "3", "done", "y"):
            d.handle(line)
        return d
    if phase is Phase.KEEP_ANYWAY:  # every rule stated back refused until nothing is left to ask
        d = dialogue_at(Phase.STATE_BACK, tmp_path)
        for _ in range(100):
            if d.phase is Phase.KEEP_ANYWAY:
                return d
            d.handle({Phase.STATE_BACK: "n", Phase.DEMONSTRATE: "none"}.get(d.phase) or truthful(d))
        raise AssertionError(f"never reached {phase} (stuck in {d.phase})")
    if phase is Phase.IMAGE_BACK:  # a "yes" to every symmetric image
        d = dialogue_at(Phase.IMAGE, tmp_path)
        while d.phase is Phase.IMAGE:
            d.handle("y")
        assert d.phase is phase
        return d
    return dialogue_at(phase, tmp_path)


# what y and n do in each phase (a free-text phase reads them as junk and stays)
YES_NO = {
    Phase.TURNS: (Phase.DEMONSTRATE, Phase.OTHER_GAME),
    Phase.OTHER_GAME: (Phase.DEMONSTRATE, Phase.DONE),
    Phase.SEEN: (Phase.QUESTION, Phase.DEMONSTRATE),
    Phase.WHOSE: (Phase.QUESTION, Phase.QUESTION),
    Phase.QUESTION: (Phase.QUESTION, Phase.QUESTION),  # the next question (or the rule stated back)
    # a yes: the symmetric images; a no: a question about the part that may be wrong, or "show me elsewhere"
    Phase.STATE_BACK: (Phase.IMAGE, (Phase.QUESTION, Phase.DEMONSTRATE)),
    Phase.KEEP_ANYWAY: (Phase.IMAGE, Phase.DEMONSTRATE),
    Phase.IMAGE: ((Phase.IMAGE, Phase.IMAGE_BACK, Phase.ANOTHER), (Phase.IMAGE, Phase.ANOTHER)),
    Phase.IMAGE_BACK: ((Phase.IMAGE_BACK, Phase.ANOTHER), (Phase.IMAGE_BACK, Phase.ANOTHER)),
    Phase.ANOTHER: (Phase.DEMONSTRATE, Phase.LOSE_OFFER),
    Phase.LOSE_OFFER: (Phase.DEMONSTRATE, Phase.PLAY_OFFER),
    Phase.PLAY_OFFER: (Phase.LEVEL, Phase.DONE),
    Phase.AGAIN: (Phase.LEVEL, Phase.DONE),
    Phase.RESUME: (Phase.QUESTION, Phase.PLAYERS),
    Phase.QUIT_ASK: (Phase.DONE, Phase.ANOTHER),
}
TAUGHT = {Phase.IMAGE, Phase.IMAGE_BACK, Phase.ANOTHER, Phase.LOSE_OFFER, Phase.PLAY_OFFER, Phase.LEVEL, Phase.STARTER, Phase.MOVE, Phase.AGAIN, Phase.QUIT_ASK}
MID_QUESTIONS = {Phase.QUESTION, Phase.STATE_BACK, Phase.KEEP_ANYWAY, Phase.RESUME}
KINDS = {"yes": ["y"], "no": ["n"], "junk": ["blah"], "empty": [""], "help": ["help"],
         "quit, stop": ["quit", "y"], "quit, go on": ["quit", "n"], "ctrl-c, go on": [CTRL_C, "n"],
         "ctrl-c twice": [CTRL_C, CTRL_C], "eof": [EOF], "why": ["why"]}
ASKING = [p for p in Phase if p is not Phase.DONE]


def expected_after(phase: Phase, kind: str) -> Phase | tuple[Phase, ...]:
    if phase is Phase.QUIT_ASK:  # only y or n is read here; a Ctrl-C or the end of input stops
        return {"yes": Phase.DONE, "no": Phase.ANOTHER, "quit, stop": Phase.DONE, "quit, go on": Phase.ANOTHER,
                "ctrl-c, go on": Phase.DONE, "ctrl-c twice": Phase.DONE, "eof": Phase.DONE}.get(kind, phase)
    if kind in ("quit, stop", "ctrl-c twice", "eof"):
        return Phase.DONE
    if kind in ("yes", "no") and phase in YES_NO:
        return YES_NO[phase][kind == "no"]
    if kind == "no" and phase is Phase.DEMONSTRATE:  # "no" to "show me a way to win": there is none
        return Phase.LOSE_OFFER
    if kind == "empty" and phase is Phase.LEVEL:  # Enter keeps the level shown
        return Phase.STARTER
    return phase


def test_every_phase_but_the_end_has_a_table_entry() -> None:
    assert set(PHASES) == set(ASKING)
    assert {p for p, step in PHASES.items() if step.yes_no} == set(YES_NO)


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("phase", ASKING, ids=lambda p: p.name)
def test_every_kind_of_answer_in_every_phase(phase: Phase, kind: str, tmp_path: Path) -> None:
    d = at(phase, tmp_path)
    assert d.expects_yes_no() is (phase in YES_NO)
    assert d.prompt() == "you (y/n)> " if phase in YES_NO else d.prompt().startswith("you")
    assert f"phase: {phase.value}" in d.toolbar()
    asked = d.asked
    for line in KINDS[kind]:
        said = len(d.transcript)
        type_in(d, line)
        assert d.finished or len(d.transcript) > said, f"no answer to {line!r}"
    after = expected_after(phase, kind)
    if phase is Phase.QUESTION and d.phase is Phase.STATE_BACK:
        after = Phase.STATE_BACK  # that was the last question
    assert d.phase in after if isinstance(after, tuple) else d.phase is after
    text = "\n".join(d.transcript)
    if kind == "help":
        assert "'help' shows this, 'quit' stops" in text or phase is Phase.QUIT_ASK
    if kind == "junk" and phase in YES_NO:
        assert d.transcript[-1].startswith("Baxter: Please answer y")
    if kind in ("quit, go on", "ctrl-c, go on") and phase is not Phase.QUIT_ASK:
        going_on = d.transcript.index("Baxter: Let's go on.")
        assert len(d.transcript) > going_on + 1  # and the question again
    if phase is Phase.QUESTION and kind in ("yes", "no"):
        assert d.asked == asked + 1 or d.phase is Phase.STATE_BACK
    if phase is Phase.QUESTION and kind == "why":
        assert d.asked == asked and d.question is not None and d.learner is not None
        assert f"Baxter: Your demonstration is this branch of the game tree: {d.learner.demo_branch}" in text
        assert all(f"  {call}" in d.transcript for call in d.question.calls)
    if kind in ("quit, stop", "ctrl-c twice", "eof"):
        check_kept(d, phase)


def check_kept(d: Dialogue, phase: Phase) -> None:
    """What a session that ends in ``phase`` leaves on disk: the confirmed rule, or the notes to go on from."""
    if phase is Phase.GAMES:  # nothing taught yet: the saved game as it was
        assert RuleSet.load(d.settings.library / "columns.json").conditions == COLUMN_TRUTH.conditions
        assert "Baxter: I haven't learned a way to win yet, so there is nothing to save." in d.transcript
        return
    rules_path = d.settings.rules_path
    notes = progress_path(rules_path)
    if phase in TAUGHT:
        kept = RuleSet.load(rules_path)
        assert len(kept.conditions) == 1 and same_meaning(kept.conditions[0], COLUMN_TRUTH.conditions[0], 6, 7)
        assert not notes.exists()
        assert f"Baxter: I saved 1 way to win in {rules_path}" in d.transcript
    elif phase in MID_QUESTIONS:
        assert notes.exists() and not rules_path.exists()
        assert any(line.startswith("Baxter: My notes on the way to win") for line in d.transcript)
    else:
        assert not notes.exists() and not rules_path.exists()
        assert "Baxter: I haven't learned a way to win yet, so there is nothing to save." in d.transcript


def test_teaching_pictures_and_what_is_saved(tmp_path: Path) -> None:
    d = dialogue_at(Phase.ANOTHER, tmp_path)
    assert d.learner is not None
    asked, shapes = len(d.learner.history), d.asked - len(d.learner.history)
    assert shapes >= 1  # the column's images (a row, the diagonals) were proposed and refused
    pictures = sorted(p.name for p in (tmp_path / "pictures").glob("*.png"))
    assert pictures == ([f"{i:03d}-question-{i:02d}.png" for i in range(1, asked + 1)] + [f"{asked + 1:03d}-example.png"]
                        + [f"{i + 1:03d}-shape-{i:02d}.png" for i in range(asked + 1, asked + shapes + 1)])
    assert "▀" in "\n".join(d.transcript)  # each picture drawn as half-blocks
    assert d.seen == DEMO and d.example is not None and COLUMN_TRUTH.is_win(d.example, YELLOW)
    kept = RuleSet.load(tmp_path / "rules.json")
    assert [c.extra["description"] for c in kept.conditions] == [d.rules.conditions[0].extra["description"]]
    assert not progress_path(tmp_path / "rules.json").exists()


def test_going_on_from_last_time_replays_the_answers(tmp_path: Path) -> None:
    stopped_mid_questions(tmp_path)
    d = dialogue_at(Phase.RESUME, tmp_path)
    d.handle("yes")
    said = "\n".join(d.transcript)
    assert "I remember your 2 answer(s). Let's go on." in said and "Question 3:" in said
    assert d.phase is Phase.QUESTION and d.asked == 3
    while d.phase is not Phase.ANOTHER:
        d.handle(truthful(d))
    assert len(RuleSet.load(tmp_path / "rules.json").conditions) == 1


def test_the_demonstration_board_refuses_what_cannot_be_dropped(tmp_path: Path) -> None:
    d = dialogue_at(Phase.DEMONSTRATE, tmp_path, pictures=False)
    for line in ("done", "9", "r -1", "undo", "r 3", "undo", "show", "clear", *["0"] * 7, "clear", "y 2", "red 2",
                 "undo", "what?"):
        d.handle(line)
        assert d.phase is Phase.DEMONSTRATE, line
    said = "\n".join(re.sub(r"\x1b\[[0-9;]*m", "", line) for line in d.transcript)
    for words in ("The board is empty: please drop some chips", "Column 9 is off the board",
                  "Column -1 is off the board", "There is nothing to undo", "I took back the red chip in column 3",
                  "I emptied the board.", "Column 0 is full; pick another one.", "I don't understand 'what?'"):
        assert words in said, words
    assert d.demo_board == Board.from_text(["......."] * 5 + ["..Y...."]) == d.body.board


def test_other_games_are_told_what_this_board_supports_and_offered_a_way_on(tmp_path: Path) -> None:
    d = dialogue_at(Phase.PLAYERS, tmp_path)
    d.handle("3 players")
    assert d.phase is Phase.OTHER_GAME and d.tree is None
    assert d.transcript[-2:] == [f"Baxter: {TWO_TAKING_TURNS}", f"Baxter: {OTHER_GAME_QUESTION}"]
    d.handle("y")
    assert d.phase is Phase.DEMONSTRATE and d.tree == GameTree(2, True, 7, 6)
    while d.phase is not Phase.QUESTION:
        d.handle(truthful(d))
    assert d.learner is not None and d.learner.tree is d.tree

    d = dialogue_at(Phase.TURNS, tmp_path / "again")
    d.handle("n")
    assert d.phase is Phase.OTHER_GAME and d.tree is None
    d.handle("n")
    assert d.finished and "this board is for two players taking turns" in d.transcript[-1]


def test_a_game_is_refereed_to_its_end_and_again(tmp_path: Path) -> None:
    d = dialogue_at(Phase.MOVE, tmp_path)
    for line in ("show", "undo", "7", "r 2x"):
        d.handle(line)
        assert d.phase is Phase.MOVE
    while d.phase is Phase.MOVE:
        d.handle(truthful(d))
    assert d.phase is Phase.AGAIN and d.games_played == 1
    g = d.game
    assert g is not None and g.board == d.body.board
    outcome = COLUMN_TRUTH.outcome_after_move(g.board, incremental=False)
    said = "\n".join(d.transcript)
    assert {0: "it's a draw", g.person: "You win: four", g.robot: "I win: four"}[outcome] in said
    d.handle("y")
    d.handle("paper")
    d.handle("you")  # the robot starts
    assert d.phase is Phase.MOVE and d.game.level == "paper" and d.game.board.count(YELLOW) == 1
    d.handle("resign")
    assert d.phase is Phase.AGAIN and d.games_played == 2
    d.handle("n")
    assert d.finished and d.transcript[-1] == "Baxter: Thank you for playing with me! Goodbye."


def test_a_strong_robot_says_what_it_has_proved_when_it_changes(tmp_path: Path) -> None:
    """Misère: red answering on top of yellow's first chip has a forced win (take-even); the
    robot says so once, and again when asked, and a low level says it does not prove moves."""
    d = dialogue_at(Phase.LEVEL, tmp_path, rules=variant("misere"))
    d.handle("perfect")
    d.handle("me")
    d.handle("3")
    assert d.game is not None and d.game.moves == [3, 3]
    assert d.transcript.count("Baxter: I have a forced win.") == 1
    d.handle("sure?")
    assert d.transcript[-1] == "Baxter: I have a forced win."
    d.handle("why")
    assert d.transcript[-1].startswith("Baxter: It makes or blocks nothing I can name") \
        and d.transcript[-1].endswith("I have a forced win.")
    d.handle("2")
    assert d.transcript.count("Baxter: I have a forced win.") == 2  # the answers, not a second telling
    d.handle("resign")
    d.handle("y")
    d.handle("1")
    d.handle("me")
    d.handle("how sure are you?")
    assert d.transcript[-1].startswith("Baxter: At level 1 I play by a short look ahead")
    d.handle("why")
    assert d.transcript[-1] == "Baxter: I have not moved yet in this game."


def _lose_as_yellow(d: Dialogue) -> None:
    """Misère with the robot yellow: the person answering every chip on top wins (take-even)."""
    d.handle("you")  # the robot starts
    while d.phase is Phase.MOVE:
        assert d.game is not None
        d.handle(str(d.game.board.history[-1][1]))
    assert d.phase is Phase.AGAIN and d.game is not None and d.rules is not None
    assert d.rules.outcome_after_move(d.game.board) == d.game.person


def test_a_strong_robot_learns_which_of_its_moves_lost_a_game(tmp_path: Path) -> None:
    """Afterwards `perfect` says it learned the moves that lost, and keeps them for the next game;
    level 5 learns nothing."""
    d = dialogue_at(Phase.LEVEL, tmp_path, rules=variant("misere"))
    d.handle("perfect")
    _lose_as_yellow(d)
    g = d.game
    assert g is not None
    learned = len(g.engine.memory)
    assert learned >= 1
    looked = d.transcript.index("Baxter: Let me see where I went wrong.")
    assert d.transcript[looked + 1] == (f"Baxter: I found {plural(learned, 'losing move')} in the positions "
                                        "of this game; I will not play them again there.")
    d.handle("y")
    d.handle("5")  # level 5 does not learn
    _lose_as_yellow(d)
    assert d.game is not g and d.game.engine is g.engine
    assert len(g.engine.memory) == learned


def test_what_the_robot_learned_outlives_the_session(tmp_path: Path) -> None:
    """The moves that lost are kept beside the rules file and read back by the next session; a
    memory file that cannot be read is said, and never written over."""
    rules = variant("misere")
    first = dialogue_at(Phase.LEVEL, tmp_path, rules=rules)
    first.handle("perfect")
    _lose_as_yellow(first)
    assert first.game is not None
    kept = LossMemory.read(tmp_path / "rules.memory.json", rules)
    assert len(kept) == len(first.game.engine.memory) >= 1
    assert len(LossMemory.read(tmp_path / "rules.memory.json", variant("standard"))) == 0  # other rules: none
    second = dialogue_at(Phase.LEVEL, tmp_path, rules=variant("misere"))
    second.handle("perfect")
    second.handle("you")
    assert second.game is not None and len(second.game.engine.memory) == len(kept)
    assert second.game.engine.memory.losing(Board(rules.rows, rules.columns)) == kept.losing(Board(rules.rows, rules.columns))
    assert f"Baxter: I remember {plural(len(kept), 'losing move')} from earlier games of these rules." in second.transcript
    broken = b'{"format": "c4drake.memory/1", "rules": '
    (tmp_path / "rules.memory.json").write_bytes(broken)
    third = dialogue_at(Phase.LEVEL, tmp_path, rules=variant("misere"))
    third.handle("perfect")
    _lose_as_yellow(third)
    assert third.game is not None and len(third.game.engine.memory) >= 1
    assert (f"Baxter: I cannot read what I learned from earlier games in {tmp_path / 'rules.memory.json'} "
            "(not JSON (JSONDecodeError)), so I play without it.") in third.transcript
    assert any(line.startswith("Baxter: I did not keep what I learned:") and line.endswith("so I leave it as it is.")
               for line in third.transcript)
    assert (tmp_path / "rules.memory.json").read_bytes() == broken


def test_what_the_robot_learned_waits_for_a_file_the_rules_can_go_in(tmp_path: Path) -> None:
    """Where the rules' file cannot be written, the lost game's lesson is said to be lost there, and is
    kept beside the file the person then saves the game to."""
    (tmp_path / "data").write_text("")  # a file where the rules' folder should be
    settings = Settings(rules_path=tmp_path / "data" / "rules.json", pictures=False, time_limit=0.05, seed=0)
    rules = variant("misere")
    d = Dialogue(FakeBody(), settings, lambda _text: None, rules=rules)
    d.start()
    while d.phase is not Phase.LEVEL:
        d.handle(truthful(d))
    d.handle("perfect")
    _lose_as_yellow(d)
    assert d.game is not None and len(d.game.engine.memory) >= 1
    assert ("Baxter: I could not keep what I learned from this game (cannot write "
            f"{tmp_path / 'data' / 'rules.memory.json'}: {tmp_path / 'data'} is a file, not a folder).") in d.transcript
    elsewhere = tmp_path / "kept.json"
    d.handle(f"save to {elsewhere}")
    assert RuleSet.load(elsewhere).dumps() == rules.dumps()
    kept = LossMemory.read(tmp_path / "kept.memory.json", rules)
    assert len(kept) == len(d.game.engine.memory)


def _threatens(board: Board, column: int) -> bool:
    """Whether yellow's chip in ``column`` leaves yellow a win on its next move (standard rules)."""
    rules, after = standard(), board.copy()
    after.drop(column, YELLOW)
    return rules.outcome_after_move(after) is None and winning_drop(rules, after, YELLOW) is not None


def test_why_during_a_game_gives_the_reason_of_the_robots_last_move(tmp_path: Path) -> None:
    d = dialogue_at(Phase.LEVEL, tmp_path, rules=standard())
    d.settings.time_limit = 10.0  # level 4's depth-8 search always finishes: the same moves every run
    d.handle("4")
    d.handle("me")
    d.handle("why")
    assert d.transcript[-1] == "Baxter: I have not moved yet in this game."
    for _ in range(12):  # the person makes a threat where it can: the robot blocks it, or makes its own
        board = d.game.board
        column = next((c for c in board.legal_moves() if _threatens(board, c)), board.legal_moves()[0])
        d.handle(str(column))
        assert d.game is not None and d.game.last is not None
        if d.game.last.reason:
            break
    assert d.game.last.reason, d.transcript[-3:]
    said = [line for line in d.transcript if d.game.last.reason in line.lower()]
    assert len(said) == 1, d.game.last.reason  # told once, as the robot moved
    d.handle("why")
    assert d.transcript[-1] == said[0]
    d.handle("1")
    if d.game.last.reason is None:
        d.handle("why")
        assert d.transcript[-1] == "Baxter: It makes or blocks nothing I can name; it was my search's best move."


def test_playing_with_rules_learned_before(tmp_path: Path) -> None:
    d = dialogue_at(Phase.LEVEL, tmp_path, rules=COLUMN_TRUTH)
    assert f"Baxter: I know 1 way to win from {tmp_path / 'rules.json'}:" in d.transcript
    assert "  - the 'column' pattern" in d.transcript
    d.handle("9")
    assert d.phase is Phase.LEVEL
    d.handle("")
    assert d.phase is Phase.STARTER and d.level == 3
    d.eof()
    assert RuleSet.load(tmp_path / "rules.json").to_dict() == COLUMN_TRUTH.to_dict()  # kept as they were
    assert not (tmp_path / "rules.json.bak").exists()


def test_no_rules_no_game(tmp_path: Path) -> None:
    d = Dialogue(FakeBody(), settings_in(tmp_path), lambda _text: None, rules=RuleSet([]))
    d.start()
    assert "Baxter: I don't know any way to win or to lose yet, so we can't play." in d.transcript
    assert d.phase is Phase.DEMONSTRATE


def test_a_fault_is_said_and_the_question_asked_again(tmp_path: Path) -> None:
    d = dialogue_at(Phase.MOVE, tmp_path)
    d.failure(RuntimeError("the simulator stalled"))
    assert "Baxter: Something went wrong inside me (RuntimeError: the simulator stalled)." in d.transcript
    assert d.phase is Phase.MOVE and len(RuleSet.load(tmp_path / "rules.json").conditions) == 1

    class BrokenArm(FakeBody):
        def robot_move(self, board: Board, column: int, colour: int) -> MoveReport:
            raise RuntimeError("the arm is stuck")

    d = dialogue_at(Phase.STARTER, tmp_path / "again", body=BrokenArm())
    with pytest.raises(RuntimeError):
        d.handle("you")
    d.failure(RuntimeError("the arm is stuck"))
    assert d.finished and d.exit_code == 1 and "so I have to stop" in d.transcript[-1]


def test_the_simulated_person_teaches_the_whole_game_then_plays(tmp_path: Path) -> None:
    truth = standard()
    d = Dialogue(FakeBody(), settings_in(tmp_path), lambda _text: None)
    person = SimulatedPerson(SimulatedTeacher(truth, seed=0), truth, games=2, level="1", seed=0)
    typed: list[str] = []
    assert run_scripted(d, person, echo=typed.append) == 0
    learned = RuleSet.load(tmp_path / "rules.json")
    assert len(learned.conditions) == 4 and d.games_played == 2
    assert all(any(same_meaning(c, t, 6, 7) for t in truth.conditions) for c in learned.conditions)
    assert typed[0] == "you> 2" and typed[-1] == "you (y/n)> n"
