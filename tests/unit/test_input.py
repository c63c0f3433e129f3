"""Input that cannot break the dialogue: any line gets a clear answer, every option is checked when parsed.

Lines are cleaned once (`dialogue.lines`), read with bounded length from pipes
and files, and y/n answers are whole words; the command line refuses bad
values at once, and colour codes go only to a terminal.
"""
from __future__ import annotations

import io
import os
import signal
import subprocess
import sys
import threading
import tracemalloc
from pathlib import Path

import pytest
from fake_body import FakeBody
from prompt_toolkit.input import create_pipe_input
from prompt_toolkit.output import DummyOutput

from c4drake.cli import build_parser, main
from c4drake.game.board import RED, YELLOW, Board
from c4drake.game.rules import RuleSet, standard
from c4drake.learn.questions import Lesson
from dialogue.conversation import Phase, Settings
from dialogue.core import Dialogue
from dialogue.lines import MAX_LINE, LineReader, clean
from dialogue.shell import LineShell, Shell
from dialogue.text import wants_colour
from dialogue.usable import check_demonstration
from dialogue.words import colour_named, parse_drop

COLUMN = RuleSet([standard().conditions[1]])
MB = 1 << 20


def settings_in(tmp_path: Path, **kw: object) -> Settings:
    return Settings(**{"rules_path": tmp_path / "rules.json", "pictures": False, "time_limit": 0.05, "seed": 0, **kw})


def started(tmp_path: Path, rules: RuleSet | None = None, body: FakeBody | None = None) -> Dialogue:
    d = Dialogue(body or FakeBody(), settings_in(tmp_path), lambda _text: None, rules=rules)
    d.start()
    return d


@pytest.mark.parametrize("typed, read", [
    ("\x1b[1;31mr 3\x1b[0m", "r 3"), ("\x1b]0;a title\x07done", "done"), ("yes\r", "yes"), ("y\r\n", "y"),
    ("٣", "3"), ("r ३", "r 3"), ("２ players", "2 players"), ("ｙｅｓ", "yes"), ("\x00\x07 n \x7f", "n"),
    ("\u202eno\u200b", "no"), ("\t  I   am\tdone ", "I am done"), ("\x9b2Jshow", "show"), ("é漢字", "é漢字"),
])
def test_lines_are_cleaned_once_for_every_phase(typed: str, read: str) -> None:
    assert clean(typed) == read


def test_numbers_are_bounded_before_conversion(tmp_path: Path) -> None:
    assert parse_drop("9" * 5000) is None and parse_drop("r " + "9" * 7) is None and parse_drop("r 999999") == (RED, 999999)
    assert colour_named("r 3") == RED and colour_named("yellow 2") == YELLOW and colour_named("3") is None
    d = started(tmp_path)
    d.handle("9" * MAX_LINE)
    assert d.phase is Phase.PLAYERS and d.transcript[-1] == "Baxter: Please tell me a number, like 2."
    d.handle("٢")
    assert d.phase is Phase.TURNS


def test_a_megabyte_line_gets_one_sentence_in_bounded_memory(tmp_path: Path) -> None:
    stream = io.BytesIO(b"x" * MB + b"\n2\n" + "é".encode() * MB)
    tracemalloc.start()
    reader = LineReader(stream)
    first, second, third = reader.read(), reader.read(), reader.read()
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert len(first) == MAX_LINE + 1 and second == "2" and len(third) == MAX_LINE + 1
    assert peak < 2 * MB, peak  # the rest of each line is read in chunks and dropped
    with pytest.raises(EOFError):
        reader.read()
    d = started(tmp_path)
    for line in (first, "x" * MB, third):
        d.handle(line)
        assert d.transcript[-1].startswith("Baxter: That is too long for me (more than 1000 characters)")
    assert d.phase is Phase.PLAYERS


def test_a_redirected_file_runs_the_whole_session_line_by_line(tmp_path: Path) -> None:
    answers = tmp_path / "answers.txt"
    answers.write_bytes(b"\xef\xbb\xbf2\r\nyes\r\n" + b"3\n" * 4 + b"done\ny\n" + b"\x1b[32mn\x1b[0m\n" * 30)
    out = io.StringIO()
    with answers.open("rb") as stdin:
        shell = LineShell(stdin, out)
        code = shell.run(Dialogue(FakeBody(), settings_in(tmp_path), shell.say))
    text = out.getvalue()
    assert code == 0 and "\x1b" not in text  # no colour codes where the output is no terminal
    assert "you> 2\n" in text and "you (y/n)> yes\n" in text and "Is this a win for" in text
    assert text.count("you (y/n)> ") == text.count("you (y/n)>")  # each prompt printed once
    assert text.rstrip().endswith("Goodbye.")


def test_colour_only_for_a_terminal_without_no_color(monkeypatch: pytest.MonkeyPatch) -> None:
    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    monkeypatch.delenv("NO_COLOR", raising=False)
    assert wants_colour(Terminal()) and not wants_colour(io.StringIO())
    monkeypatch.setenv("NO_COLOR", "1")
    assert not wants_colour(Terminal())
    shell = LineShell(io.BytesIO(b""), Terminal())
    shell.say("\x1b[1;93mY\x1b[0m")
    assert shell.out.getvalue() == "Y\n"


class Typist:
    """Types at the prompt_toolkit prompt: for each prompt the next chunk of keys (no Enter added)."""

    def __init__(self, pipe: object, chunks: list[str]) -> None:
        self.pipe, self.chunks = pipe, list(chunks)

    def __call__(self, d: Dialogue) -> None:
        self.pipe.send_text(self.chunks.pop(0) if self.chunks else "\x04")  # then Ctrl-D


def test_yes_and_no_are_read_as_whole_words_and_leak_nothing(tmp_path: Path) -> None:
    chunks = ["2\r", "nah\r", "yes!\r", "3\r", "3\r", "3\r", "3\r", "done\r", "y", "es\r", "yup\r"]
    with create_pipe_input() as pipe:
        shell = Shell(input=pipe, output=DummyOutput(), before_prompt=Typist(pipe, chunks))
        d = Dialogue(FakeBody(), settings_in(tmp_path), shell.say)
        watchdog = threading.Timer(60, pipe.close)
        watchdog.start()
        try:
            assert shell.run(d) == 0
        finally:
            watchdog.cancel()
    said = "\n".join(d.transcript)
    assert "This board is made for two players who take turns" in said  # 'nah' was a no, read whole
    assert "Good: two players, taking turns." in said  # 'yes!' a yes
    assert "Please answer y" not in said  # 'es' (typed after a lone 'y' had answered) was no answer of its own
    assert d.asked == 2  # 'y' answered the camera's question, 'yup' the first question


def test_every_option_is_checked_when_parsed(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    parser = build_parser()
    for argv in (["play", "--time", "-1"], ["play", "--time", "nan"], ["play", "--time", "inf"], ["play", "--time", "0"],
                 ["play", "--budget", "0"], ["play", "--picture-width", "3"], ["play", "--seed", "9" * 40],
                 ["play", "--name", "x" * 500], ["play", "--name", "\x1b[0m"], ["demo", "--games", "-1"],
                 ["demo", "--noise", "0.7"], ["render", "b.txt", "--out", "b.txt"]):
        with pytest.raises(SystemExit) as stop:
            parser.parse_args(argv)
        assert stop.value.code == 2, argv
        err = capsys.readouterr().err.strip().splitlines()
        assert err[-1].startswith("c4drake ") and "error: argument" in err[-1], argv
    assert parser.parse_args(["play", "--time", "0.5", "--name", "My game"]).time_limit == 0.5


def test_the_robot_ponders_unless_told_not_to(tmp_path: Path) -> None:
    """`perfect` thinks in the person's turn in the dialogue and the demo; --no-ponder turns it off."""
    from c4drake.cli.dialogue import _settings

    parser = build_parser()
    for command in ("play", "demo"):
        on = _settings(parser.parse_args([command]), False, rules_path=tmp_path / "r.json")
        off = _settings(parser.parse_args([command, "--no-ponder"]), False, rules_path=tmp_path / "r.json")
        assert on.ponder and not off.ponder, command


def test_a_ctrl_c_before_the_dialogue_starts_says_one_line(monkeypatch: pytest.MonkeyPatch,
                                                           capsys: pytest.CaptureFixture[str]) -> None:
    def interrupted() -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr("c4drake.cli.build_parser", interrupted)
    assert main(["games"]) == 130 and capsys.readouterr().err == "interrupted\n"


# the robot's start-up held at its beginning until the Ctrl-C has come (the rest of it then runs as
# always): with --known-board the start takes 1.5 s, and a test that sent its signal after the
# first line could come too late on a loaded machine, when the dialogue rightly asks whether to stop
HELD_START = """
import signal, sys, time
from c4drake import robot
from c4drake.cli import main

build = robot.Robot.__init__

def held(self, *args, **kwargs):
    came = []
    handler = signal.getsignal(signal.SIGINT)

    def noted(signum, frame):
        came.append(True)
        handler(signum, frame)

    signal.signal(signal.SIGINT, noted)
    print("building the robot", flush=True)
    for _ in range(1200):
        if came:
            break
        time.sleep(0.05)
    signal.signal(signal.SIGINT, handler)
    build(self, *args, **kwargs)

robot.Robot.__init__ = held
sys.exit(main(["play", "--known-board"]))
"""


@pytest.mark.drake
def test_a_ctrl_c_while_the_robot_starts_says_one_line(tmp_path: Path) -> None:
    """A real Ctrl-C (SIGINT) while the simulated robot is built: no traceback, exit 130."""
    env = {**os.environ, "XDG_DATA_HOME": str(tmp_path)}
    p = subprocess.Popen([sys.executable, "-c", HELD_START], stdin=subprocess.PIPE,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, text=True)
    assert "starting the simulation" in p.stdout.readline()
    assert p.stdout.readline() == "building the robot\n"
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 130 and err == "interrupted\n", err
    assert "Baxter:" not in out  # stopped before the dialogue began


def test_the_robot_speaks_up_about_what_it_cannot_use(tmp_path: Path) -> None:
    both = Board.from_text(["......."] * 2 + ["...YR.."] * 4)
    d = started(tmp_path)
    for line in ("2", "y", *[x for _ in range(4) for x in ("3", "r 4")], "done", "y", "y"):  # seen; yellow's
        d.handle(line)
    assert d.phase is Phase.DEMONSTRATE and d.demo_board == both
    assert "red's chips show the same arrangement as the yellow ones" in d.transcript[-2]
    known = started(tmp_path / "known", rules=COLUMN)
    known.handle("")
    known.handle("me")
    known.handle("r 3")
    assert known.game is not None and known.game.board.is_empty()
    assert known.transcript[-1] == "Baxter: You play yellow; the red chips are mine. Type just the column for your " \
                                   "chip, e.g. '3'."
    red_wins = Board.from_text(["......."] * 2 + ["Y..R..."] + ["YY.R..."] * 3)
    with pytest.raises(ValueError, match="red has already won there, by a rule you taught me"):
        check_demonstration(red_wins, COLUMN, Lesson())
    check_demonstration(Board.from_text(["......."] * 2 + ["...Y..."] * 4), None, Lesson())
    with pytest.raises(ValueError, match="yellow has already won there"):  # shown as red's way
        check_demonstration(Board.from_text(["......."] * 2 + ["R..Y..."] + ["RR.Y..."] * 3), COLUMN, Lesson(RED))
