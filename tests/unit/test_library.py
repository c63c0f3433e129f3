"""The library of saved games and truthful saving, through whole sessions with a fake body.

A simulated person (the real teacher, learner and engine) teaches and plays;
only the body is fake. What is checked is what is on disk after each session
and what the robot said about it.
"""
from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from fake_body import FakeBody

from c4drake.cli import main
from c4drake.game.board import Board
from c4drake.game.rules import RuleSet, standard
from c4drake.learn.teacher import SimulatedTeacher, same_meaning
from c4drake.search.memory import LossMemory
from dialogue.conversation import Phase, Settings
from dialogue.core import Dialogue
from dialogue.library import Library, free_file, slug
from dialogue.person import SimulatedPerson, run_scripted
from dialogue.progress import SUFFIX, progress_path

ROW, COLUMN = (RuleSet([c]) for c in standard().conditions[:2])


class Person(SimulatedPerson):
    """A simulated person who, offered the saved games, says ``choose`` (and then as scripted)."""

    def __init__(self, truth: RuleSet, choose: str = "new", games: int = 0,
                 extra: dict[Phase, list[str]] | None = None) -> None:
        super().__init__(SimulatedTeacher(truth, seed=0), truth, games=games, level="1", seed=0)
        self.choose = choose
        self.extra = {phase: list(lines) for phase, lines in (extra or {}).items()}

    def reply(self, d: Dialogue) -> str:
        if self.extra.get(d.phase):
            return self.extra[d.phase].pop(0)
        return self.choose if d.phase is Phase.GAMES else super().reply(d)


def library_settings(data: Path, **kw: object) -> Settings:
    return Settings(library=data / "games", pictures_dir=data / "pictures", picture_width=16, time_limit=0.05,
                    seed=0, terminal_pictures=False, **kw)


def session(settings: Settings, person: SimulatedPerson, rules: RuleSet | None = None) -> Dialogue:
    d = Dialogue(FakeBody(), settings, lambda _text: None, rules=rules)
    assert run_scripted(d, person, echo=lambda _line: None) == 0
    assert d.finished and d.transcript[-1].endswith("Goodbye.")
    return d


def saved(data: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted((data / "games").iterdir())}


def test_two_games_taught_one_played_all_kept_by_name(tmp_path: Path) -> None:
    first = session(library_settings(tmp_path), Person(COLUMN))
    assert not any("which game" in line for line in first.transcript)  # nothing saved yet: teaching at once
    after_a = saved(tmp_path)
    assert list(after_a) == ["four-in-a-column.json"]

    second = session(library_settings(tmp_path), Person(ROW, "new"))
    assert "  1. four in a column (1 way to win)" in second.transcript
    after_b = saved(tmp_path)
    assert after_b["four-in-a-column.json"] == after_a["four-in-a-column.json"]
    assert set(after_b) == {"four-in-a-column.json", "four-in-a-row.json"}

    third = session(library_settings(tmp_path), Person(COLUMN, "1", games=1))
    assert third.games_played == 1 and saved(tmp_path) == after_b
    games = {g.name: g.rules for g in Library(tmp_path / "games").games()}
    assert list(games) == ["four in a column", "four in a row"]
    assert same_meaning(games["four in a column"].conditions[0], COLUMN.conditions[0], 6, 7)
    assert same_meaning(games["four in a row"].conditions[0], ROW.conditions[0], 6, 7)
    assert not any(line.startswith("Baxter: I saved") for line in third.transcript)


def test_a_name_taken_gets_a_number_and_a_game_can_be_renamed(tmp_path: Path) -> None:
    session(library_settings(tmp_path), Person(COLUMN))
    before = saved(tmp_path)
    again = session(library_settings(tmp_path), Person(COLUMN, "new", extra={Phase.PLAY_OFFER: ["call it My Columns!"]}))
    assert saved(tmp_path)["four-in-a-column.json"] == before["four-in-a-column.json"]
    assert "Baxter: I call this game 'My Columns!' from now on." in again.transcript
    renamed = saved(tmp_path)
    named = session(library_settings(tmp_path, game_name="four in a column"), Person(COLUMN, "new"))
    names = sorted(g.name for g in Library(tmp_path / "games").games())
    assert names == ["My Columns!", "four in a column", "four in a column 2"]
    assert named.rules_path is not None and named.rules_path.name not in renamed
    assert {k: v for k, v in saved(tmp_path).items() if k in renamed} == renamed
    assert slug("Ünïcode ✓") == "n-code" and slug("✓✓") == "game"


def test_an_unreadable_file_is_named_kept_and_left_alone(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    games = tmp_path / "c4drake" / "games"  # as $XDG_DATA_HOME/c4drake has it
    games.mkdir(parents=True)
    (games / "broken.json").write_text("{ not json")
    (games / f"unfinished-x{SUFFIX}").write_text("[]")
    stamp = os.stat(games / "broken.json").st_mtime_ns
    d = session(library_settings(tmp_path / "c4drake"), Person(COLUMN, extra={Phase.GAMES: ["junk", "", "new"]}))
    said = "\n".join(d.transcript)
    assert f"I cannot read {games / 'broken.json'} (not JSON (line 1, column 3" in said
    assert f"I cannot read {games / ('unfinished-x' + SUFFIX)} (notes that cannot be read" in said
    assert said.count("Say 'new' to teach me a new game.") == 3  # junk and an empty line get the list again
    assert (games / "broken.json").read_text() == "{ not json" and os.stat(games / "broken.json").st_mtime_ns == stamp
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path))
    assert main(["games", "--json"]) == 0
    listed = json.loads(capsys.readouterr().out)
    assert listed == [{"name": "broken", "file": str(games / "broken.json"), "error": listed[0]["error"]},
                      {"name": "four in a column", "file": str(games / "four-in-a-column.json"), "conditions": 1}]
    assert listed[0]["error"].startswith("not JSON")


def test_a_stopped_teaching_is_offered_and_goes_on(tmp_path: Path) -> None:
    session(library_settings(tmp_path), Person(COLUMN))
    stop = Person(ROW, "new", extra={Phase.QUESTION: ["y", "n", "quit"], Phase.QUIT_ASK: ["y"]})
    first = session(library_settings(tmp_path), stop)
    notes = [p for p in (tmp_path / "games").iterdir() if p.name.endswith(SUFFIX)]
    assert len(notes) == 1 and f"My notes on the way to win we are working on are in {notes[0]}" in \
        "\n".join(first.transcript)
    d = session(library_settings(tmp_path), Person(ROW, "2", extra={Phase.ANOTHER: ["n"], Phase.PLAY_OFFER: ["n"]}))
    said = "\n".join(d.transcript)
    assert "  2. go on teaching the new game we started on " in said and "I remember your 2 answer(s)" in said
    assert d.body.board == d.demo_board and [drop.column for drop in d.drops] == [c for _, c in d.demo_board.chips()]
    assert not any(p.name.endswith(SUFFIX) for p in (tmp_path / "games").iterdir())
    assert sorted(g.name for g in Library(tmp_path / "games").games()) == ["four in a column", "four in a row"]


@pytest.mark.parametrize("blocked", ["data directory is a file", "rules path is a directory", "read-only"])
def test_where_nothing_can_be_saved_the_robot_says_so_and_goes_on(blocked: str, tmp_path: Path) -> None:
    if blocked == "data directory is a file":
        (tmp_path / "data").write_text("")
        settings = library_settings(tmp_path / "data")
    elif blocked == "rules path is a directory":
        (tmp_path / "rules.json").mkdir()
        settings = Settings(rules_path=tmp_path / "rules.json", pictures=False, time_limit=0.05, seed=0)
    else:
        if os.geteuid() == 0:
            pytest.skip("root writes into read-only folders (the two cases above fail for root too)")
        (tmp_path / "data" / "games").mkdir(parents=True)
        os.chmod(tmp_path / "data" / "games", 0o555)
        settings = library_settings(tmp_path / "data")
    d = session(settings, Person(COLUMN, games=1))
    said = "\n".join(d.transcript)
    assert "I could not save what you taught me (cannot write " in said
    if blocked == "data directory is a file":
        assert f"{tmp_path / 'data'} is a file, not a folder)" in said
    assert "type 'save to FILE' to keep it somewhere else, for example 'save to " in said
    assert "I saved" not in said and "next time I will offer" not in said
    assert "Since I could not save it, what you taught me this time is lost when I stop." in said \
        or d.transcript[-1] == "Baxter: Thank you for playing with me! Goodbye."
    assert d.games_played == 1


def test_saved_elsewhere_when_asked_and_never_over_another_file(tmp_path: Path) -> None:
    (tmp_path / "data").write_text("")
    elsewhere = tmp_path / "kept"
    elsewhere.mkdir()
    (elsewhere / "four-in-a-column.json").write_text("someone else's")
    d = session(library_settings(tmp_path / "data"),
                Person(COLUMN, extra={Phase.ANOTHER: [f"save to {elsewhere}", "n"], Phase.PLAY_OFFER: ["n"]}))
    assert (elsewhere / "four-in-a-column.json").read_text() == "someone else's"
    kept = RuleSet.load(elsewhere / "four-in-a-column-2.json")
    assert same_meaning(kept.conditions[0], COLUMN.conditions[0], 6, 7)
    assert f"Baxter: I saved 1 way to win in {elsewhere / 'four-in-a-column-2.json'}" in d.transcript


def test_every_name_has_notes_of_its_own_and_a_free_name_beside_it(tmp_path: Path) -> None:
    """A name ending in a dot ('b.') numbers as 'b.-2', whose suffix Python reads as '.-2': its notes
    must still be its own, not 'b.json''s (once, every such number shared them and the search never ended)."""
    names = ["b.", "b.-2", "b.json", "rules.json", "x.y.json", ".hidden", "notes"]
    notes = {progress_path(tmp_path / n) for n in names}
    assert len(notes) == len(names) and progress_path(tmp_path / "rules.json") == tmp_path / f"rules{SUFFIX}"
    (tmp_path / "b.").write_text("taken")
    (tmp_path / f"b{SUFFIX}").write_text("b.json's notes")
    free = free_file(tmp_path / "b.")
    assert free == tmp_path / "b.-2" and not free.exists() and not progress_path(free).exists()
    (tmp_path / "b.-2").write_text("taken too")
    assert free_file(tmp_path / "b.") == tmp_path / "b.-3"


def test_a_name_too_long_to_look_at_is_said_and_the_game_kept(tmp_path: Path) -> None:
    too_long = tmp_path / ("x" * 300 + ".json")  # longer than any file name may be: it cannot even be looked at
    d = session(library_settings(tmp_path / "data"),
                Person(COLUMN, extra={Phase.ANOTHER: [f"save to {too_long}", "n"], Phase.PLAY_OFFER: ["n"]}))
    assert any(line.startswith("Baxter: I could not save what you taught me") for line in d.transcript)
    kept = RuleSet.load(d.saved_to)
    assert same_meaning(kept.conditions[0], COLUMN.conditions[0], 6, 7)


def test_one_rules_file_is_extended_never_written_over(tmp_path: Path) -> None:
    path = tmp_path / "rules.json"
    path.write_text(standard().dumps())
    settings = Settings(rules_path=path, pictures=False, time_limit=0.05, seed=0)
    d = session(settings, Person(COLUMN))
    assert path.read_text() == standard().dumps() and not (tmp_path / "rules.json.bak").exists()
    assert d.rules_path == tmp_path / "rules-2.json" and len(RuleSet.load(tmp_path / "rules-2.json").conditions) == 1
    played = session(settings, Person(COLUMN, games=1), rules=RuleSet.load(path))
    assert played.rules_path == path and path.read_text() == standard().dumps()


def test_pictures_that_cannot_be_written_are_only_shown(tmp_path: Path) -> None:
    (tmp_path / "pictures").write_text("")  # a file where the pictures folder should be
    settings = Settings(rules_path=tmp_path / "rules.json", pictures_dir=tmp_path / "pictures", picture_width=16,
                        time_limit=0.05, seed=0)
    d = session(settings, Person(COLUMN))
    said = "\n".join(d.transcript)
    assert said.count("(I could not save the picture: cannot write ") == 1 and "picture saved to" not in said
    assert "▀" in said and RuleSet.load(tmp_path / "rules.json").conditions


def test_play_refuses_rules_for_another_board(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                              monkeypatch: pytest.MonkeyPatch) -> None:
    big = tmp_path / "big.json"
    RuleSet(COLUMN.conditions, rows=8, columns=9).save(big)
    assert main(["play", "--rules", str(big)]) == 2
    assert capsys.readouterr().err == (f"c4drake: error: {big}: cannot be played here: its board is 8 x 9, "
                                       "and the board on the table is 6 x 7\n")
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path))
    assert main(["play", "--game", "nothing"]) == 2
    assert capsys.readouterr().err.startswith("c4drake: error: no saved game is called 'nothing' (in ")
    assert main(["play", "--rules", str(tmp_path / "missing.json")]) == 2
    assert capsys.readouterr().err == f"c4drake: error: {tmp_path / 'missing.json'}: cannot read " \
                                      "(No such file or directory)\n"
    assert Board().rows == 6  # the board on the table, as docs/rules-format.md says


@pytest.mark.drake
def test_the_demo_saves_its_game_by_name_in_the_library(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                        monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path))
    truth = tmp_path / "truth.json"
    COLUMN.save(truth)
    for _ in range(2):
        assert main(["demo", "--known-board", "--no-play", "--no-pictures", "--truth", str(truth),
                     "--name", "Columns"]) == 0
    printed = capsys.readouterr().out
    assert f"demo: 1 way(s) to win learned and saved to {tmp_path / 'c4drake' / 'games' / 'columns.json'}" in printed
    assert main(["games", "--json"]) == 0
    listed = json.loads(capsys.readouterr().out)
    assert [(g["name"], g["conditions"]) for g in listed] == [("Columns", 1), ("Columns 2", 1)]


def test_what_a_game_taught_the_robot_lies_beside_it_and_is_no_game(tmp_path: Path) -> None:
    folder = tmp_path / "games"
    COLUMN.save(folder / "four-in-a-column.json")
    memory = LossMemory()
    memory.remember(Board(), 3)
    memory.save(folder / "four-in-a-column.memory.json", COLUMN)
    assert [g.path.name for g in Library(folder).games()] == ["four-in-a-column.json"]
    assert Library(folder).unfinished(Library(folder).games()) == ([], [])
