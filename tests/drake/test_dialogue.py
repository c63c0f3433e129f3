"""The real dialogue, through prompt_toolkit's pipe input and dummy output, with the real
Drake robot (arm, cameras, vision), the real learner and the real engine.

The test plays the person at the keyboard: it types chips, answers every
question truthfully from a truth rule file, and plays a game to its end. Only
the keys come from the test; everything the robot says, sees and does is real.
"""
from __future__ import annotations

import json
import random
import signal
import threading
from pathlib import Path
from typing import Any, Callable

import pytest
from prompt_toolkit.input import create_pipe_input
from prompt_toolkit.output import DummyOutput
from support import random_board

from c4drake.game.board import Board
from c4drake.game.rules import RuleSet, standard
from c4drake.learn.teacher import same_meaning
from dialogue.conversation import Phase, Settings
from dialogue.core import Dialogue
from dialogue.progress import progress_path
from dialogue.shell import Shell
from dialogue.teaching import TWO_TAKING_TURNS

COLUMN_TRUTH = RuleSet([standard().conditions[1]])  # four in a column, both colours


class CountingBody:
    """The real robot, with a count of camera reads (delegates everything)."""

    def __init__(self, robot: Any) -> None:
        self.robot = robot
        self.looks = 0
        self.meshcat_url = getattr(robot, "meshcat_url", None)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.robot, name)

    def look(self) -> Any:
        self.looks += 1
        return self.robot.look()


class CtrlCDuringFirstMove(CountingBody):
    """The real robot; a Ctrl-C (SIGINT) arrives just as the arm starts its first move."""

    fired = False

    def robot_move(self, board: Board, column: int, colour: int) -> Any:
        if not self.fired:
            self.fired = True
            signal.raise_signal(signal.SIGINT)
        return self.robot.robot_move(board, column, colour)


Reply = Callable[[Dialogue], str]


class Keyboard:
    """The person at the terminal: per phase, scripted lines first, then ``fallback``."""

    def __init__(self, pipe: Any, script: dict[Phase, list[str]], fallback: Reply) -> None:
        self.pipe = pipe
        self.script = {k: list(v) for k, v in script.items()}
        self.fallback = fallback
        self.typed: list[tuple[Phase, str]] = []
        self.toolbars: list[str] = []

    def __call__(self, d: Dialogue) -> None:
        queue = self.script.get(d.phase)
        text = queue.pop(0) if queue else self.fallback(d)
        self.typed.append((d.phase, text))
        self.toolbars.append(d.toolbar())
        if text == "<EOF>":
            self.pipe.send_text("\x04")
        elif text == "<C-c>":
            self.pipe.send_text("\x03")
        elif d.expects_yes_no() and text in ("y", "n"):
            self.pipe.send_text(text)  # one key, no Enter: the single-key binding answers
        else:
            self.pipe.send_text(text + "\r")


def run_session(body: Any, settings: Settings, script: dict[Phase, list[str]], fallback: Reply,
                rules: RuleSet | None = None) -> tuple[int, Dialogue, Keyboard]:
    with create_pipe_input() as pipe:
        keyboard = Keyboard(pipe, script, fallback)
        shell = Shell(input=pipe, output=DummyOutput(), before_prompt=keyboard)
        d = Dialogue(body, settings, shell.say, rules=rules)
        # a key the dialogue never accepts would wait forever: closing the input ends it (as EOF)
        watchdog = threading.Timer(420, pipe.close)
        watchdog.start()
        try:
            code = shell.run(d)
        finally:
            watchdog.cancel()
    return code, d, keyboard


def agree(a: RuleSet, b: RuleSet, n: int = 1500, seed: int = 7) -> bool:
    rng = random.Random(seed)
    boards = [random_board(rng) for _ in range(n)] + [Board.from_moves("0101010"), Board.from_moves("1213243")]
    return all(a.is_win(x, p) == b.is_win(x, p) for x in boards for p in (1, 2))


def truthful(truth: RuleSet) -> Reply:
    """Answers from the truth rule file, confirms only a rule that agrees with it, plays one game."""

    def reply(d: Dialogue) -> str:
        if d.phase in (Phase.QUESTION, Phase.IMAGE):
            return "y" if truth.is_win(d.question.board, d.question.player) else "n"
        if d.phase is Phase.IMAGE_BACK:
            return "y" if any(same_meaning(d.images[0][0], c, truth.rows, truth.columns)
                              for c in truth.conditions) else "n"
        if d.phase is Phase.SEEN:
            return "y" if d.seen == d.demo_board else "n"
        if d.phase is Phase.STATE_BACK:
            return "y" if any(same_meaning(d.condition, c, truth.rows, truth.columns)
                              for c in truth.conditions) else "n"
        if d.phase is Phase.MOVE:  # a beginner: stacks chips in the leftmost open column
            return str(d.game.board.legal_moves()[0])
        if d.phase is Phase.WHERE:  # where the chip was dropped
            return str(d.pending.column)
        return {Phase.PLAYERS: "2", Phase.TURNS: "y", Phase.OTHER_GAME: "y", Phase.ANOTHER: "n", Phase.PLAY_OFFER: "y",
                Phase.LOSE_OFFER: "n", Phase.WHOSE: "y", Phase.KEEP_ANYWAY: "y",
                Phase.LEVEL: "1", Phase.STARTER: "me", Phase.AGAIN: "n", Phase.QUIT_ASK: "n",
                Phase.RESUME: "y"}.get(d.phase, "<EOF>")

    return reply


def test_teach_the_column_win_then_play_a_full_game_in_drake(robot: Any, tmp_path: Path) -> None:
    body = CountingBody(robot)
    rules_path = tmp_path / "data" / "rules.json"
    # level 1 (gentle, seeded) against a person stacking the leftmost column: a short game
    settings = Settings(rules_path=rules_path, pictures_dir=tmp_path / "pictures", time_limit=0.5, seed=0)
    script = {Phase.DEMONSTRATE: ["3", "3", "3", "3", "I am done"]}
    code, d, keyboard = run_session(body, settings, script, truthful(COLUMN_TRUTH))
    said = "\n".join(d.transcript)

    assert code == 0 and d.finished
    for line in ("How many players can play this game?",
                 "Is this a type of game in which players take alternative turns?",
                 "Can you please show me a way to win?", "Is this a win for", "Is there another way to win?",
                 "Shall we play?", "Again?"):
        assert line in said, line
    # the robot read the demonstration with its camera and got it right
    assert d.seen == Board.from_text(["......."] * 2 + ["...Y..."] * 4)
    # one question per picture, each saved as a PNG
    asked = sum(1 for phase, _ in keyboard.typed if phase is Phase.QUESTION)
    assert 1 <= asked <= 15
    assert len(list((tmp_path / "pictures").glob("*question*.png"))) == asked
    assert "▀" in said  # each picture drawn in the terminal as half-blocks
    assert "phase: questions | question 1 of 15" in keyboard.toolbars[
        next(i for i, (phase, _) in enumerate(keyboard.typed) if phase is Phase.QUESTION)]
    # the rule was saved as soon as it was confirmed and means what the truth means
    assert agree(RuleSet.load(rules_path), COLUMN_TRUTH)
    # a whole game was played in the simulation, read by the camera after every move
    g = d.game
    assert d.games_played == 1 and g is not None
    outcome = COLUMN_TRUTH.outcome_after_move(g.board, incremental=False)
    assert outcome is not None
    assert body.looks >= 5 + sum(1 for phase, _ in keyboard.typed if phase is Phase.MOVE)  # and each demo chip
    assert not any(phase is Phase.WHERE for phase, _ in keyboard.typed)  # the camera could always tell
    assert "I saw a yellow chip land in column 3." in said and "I saw your yellow chip land in column" in said
    expected = {0: "it's a draw", g.person: "You win: four", g.robot: "I win: four"}[outcome]
    assert expected in said
    assert robot.look().board == g.board == robot.station.chips.read_board(robot.context)


def test_garbage_ctrl_c_and_eof_at_each_phase_end_cleanly(robot: Any, tmp_path: Path) -> None:
    rules_path = tmp_path / "rules.json"
    settings = Settings(rules_path=rules_path, pictures=False, pictures_dir=tmp_path / "pictures",
                        time_limit=0.3)
    reply = truthful(COLUMN_TRUTH)
    garbage = ["", "blah", "<C-c>"]  # Ctrl-C asks to quit; the fallback answers "n" (go on)

    # 1. teaching, with garbage, full and off-board columns and Ctrl-C in every phase; EOF at the end
    script = {
        Phase.PLAYERS: garbage + ["two"],
        Phase.TURNS: garbage + ["n"],
        Phase.OTHER_GAME: garbage + ["y"],
        Phase.DEMONSTRATE: garbage + ["9", "r -1", "done", "0", "0", "0", "0", "0", "0", "0", "clear",
                                      "undo", "3", "r 3", "undo", "3", "3", "3", "show", "done"],
        Phase.SEEN: garbage + ["y"],
        Phase.QUESTION: garbage,
        Phase.STATE_BACK: garbage,
        Phase.ANOTHER: garbage + ["<EOF>"],
    }
    code, d, _ = run_session(robot, settings, script, reply)
    said = "\n".join(d.transcript)
    assert code == 0 and d.finished
    assert "Column 0 is full" in said and "Column 9 is off the board" in said
    assert TWO_TAKING_TURNS in said
    assert said.count("Do you want to stop now?") >= 8
    first = rules_path.read_bytes()
    assert agree(RuleSet.load(rules_path), COLUMN_TRUTH, n=300)

    # 2. play from the saved file: garbage and Ctrl-C at level, starter and moves; Ctrl-C twice quits
    script = {
        Phase.LEVEL: ["blah", "<C-c>", "9", "1"],  # (an empty line here means "keep the level")
        Phase.STARTER: garbage + ["maybe", "me"],
        Phase.MOVE: ["", "blah", "7", "-3", "undo", "<C-c>", "2", "<C-c>"],
        Phase.QUIT_ASK: ["n", "n", "n", "n", "<C-c>"],  # go on after each Ctrl-C; the last one, twice, quits
    }
    body = CtrlCDuringFirstMove(robot)
    code, d, _ = run_session(body, settings, script, reply, rules=RuleSet.load(rules_path))
    said = "\n".join(d.transcript)
    assert code == 0 and d.finished and d.games_played == 0
    assert "Column 7 is off the board" in said
    # Ctrl-C during the arm's move: the move finished (camera-checked), then the robot asked
    assert body.fired and "let me finish this first" in said
    assert d.game is not None and d.game.board.count(d.game.robot) == 1 == d.game.board.count(d.game.person)
    assert robot.look().board == d.game.board
    assert agree(RuleSet.load(rules_path), COLUMN_TRUTH, n=300)
    assert RuleSet.load(rules_path).to_dict() == RuleSet.from_dict(json.loads(first)).to_dict()

    # 3. EOF straight away in each early phase: nothing learned, the old file untouched
    for phase, before in ((Phase.PLAYERS, []), (Phase.TURNS, ["2"]), (Phase.DEMONSTRATE, ["2", "y", "4"]),
                          (Phase.SEEN, ["2", "y", "4", "done"])):
        lines = iter(before + ["<EOF>"])
        code, d, _ = run_session(robot, settings, {}, lambda _d: next(lines))
        assert code == 0 and d.finished, phase
        assert rules_path.read_bytes() == first, phase


def test_demo_command_teaches_with_the_simulated_teacher(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                         monkeypatch: pytest.MonkeyPatch) -> None:
    from c4drake.cli import main

    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    truth = tmp_path / "truth.json"
    COLUMN_TRUTH.save(truth)
    out = tmp_path / "learned.json"
    code = main(["demo", "--known-board", "--no-play", "--no-pictures", "--truth", str(truth), "--out", str(out)])
    printed = capsys.readouterr().out
    assert code == 0
    assert "Can you please show me a way to win?" in printed and "Is this a win for" in printed
    assert "demo: 1 way(s) to win learned" in printed
    assert agree(RuleSet.load(out), COLUMN_TRUTH)


def test_stopping_mid_questions_loses_nothing(robot: Any, tmp_path: Path) -> None:
    rules_path = tmp_path / "rules.json"
    settings = Settings(rules_path=rules_path, pictures=False, pictures_dir=tmp_path / "pictures")
    truth = truthful(COLUMN_TRUTH)

    def two_answers_then_eof(d: Dialogue) -> str:
        return "<EOF>" if d.phase is Phase.QUESTION and d.asked > 2 else truth(d)

    script = {Phase.DEMONSTRATE: ["3", "3", "3", "3", "done"]}
    code, first, _ = run_session(robot, settings, script, two_answers_then_eof)
    assert code == 0 and first.asked == 3 and not rules_path.exists()
    assert progress_path(rules_path).exists()

    code, d, keyboard = run_session(robot, settings, {Phase.ANOTHER: ["n"], Phase.PLAY_OFFER: ["n"]}, truth)
    said = "\n".join(d.transcript)
    assert code == 0 and d.finished
    assert "Last time we stopped while I was learning a way to win" in said
    assert "I remember your 2 answer(s)" in said and "Question 3:" in said and "Question 1:" not in said
    assert not any(phase is Phase.DEMONSTRATE for phase, _ in keyboard.typed)  # no second demonstration
    assert agree(RuleSet.load(rules_path), COLUMN_TRUTH)
    assert not progress_path(rules_path).exists()
