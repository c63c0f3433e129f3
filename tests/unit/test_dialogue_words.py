"""The dialogue's small parsers and phrasing (pure logic, no Drake)."""
from __future__ import annotations

from c4drake.cli.dialogue import dialogue_argv
from c4drake.game.board import RED, YELLOW, Board
from c4drake.game.rules import Condition, standard
from c4drake.search.levels import read_level as parse_level
from dialogue.person import drop_lines
from dialogue.text import board_text, side_by_side
from dialogue.words import parse_drop, win_words, yes_no


def test_drops_parse_colour_and_column() -> None:
    assert parse_drop("5") == (YELLOW, 5)
    assert parse_drop("r 2") == (RED, 2)
    assert parse_drop("red 0") == (RED, 0)
    assert parse_drop(" y3 ") == (YELLOW, 3)
    assert parse_drop("-1") == (YELLOW, -1)  # parsed, then refused as off the board
    for junk in ("", "r", "five", "3 3", "r r 2", "b 2"):
        assert parse_drop(junk) is None


def test_yes_no_and_levels() -> None:
    assert yes_no("Yes!") is True and yes_no("y") is True and yes_no("n") is False
    assert yes_no("nope.") is False and yes_no("maybe") is None and yes_no("") is None
    assert parse_level("level 4") == 4 and parse_level("paper") == "paper"
    assert parse_level("perfect") == "perfect" and parse_level("6") is None


def test_win_words_name_the_shape_and_colour() -> None:
    words = [win_words(c, RED) for c in standard().conditions]
    assert words == ["four red chips in a row", "four red chips in a column",
                     "four red chips in a diagonal", "four red chips in an anti-diagonal"]
    house = Condition("house", ((0, 0, "own"), (0, 1, "other"), (0, 2, "other"), (0, 3, "own")),
                      anchors=((0, 0),), winners=(YELLOW,))
    assert win_words(house, YELLOW) == "two yellow chips in the 'house' pattern with two red chips where you showed me"


def test_no_sub_command_means_the_dialogue() -> None:
    assert dialogue_argv([]) == ["play"]
    assert dialogue_argv(["--rules", "f.json"]) == ["play", "--rules", "f.json"]
    assert dialogue_argv(["--help"]) == ["--help"]
    assert dialogue_argv(["rules", "standard"]) == ["rules", "standard"]


def test_drop_lines_rebuild_the_board_under_gravity() -> None:
    board = Board.from_text(["......."] * 3 + ["...Y...", "..RY...", "..RYR.."])
    rebuilt = Board()
    for line in drop_lines(board):
        colour, column = parse_drop(line)
        rebuilt.drop(column, colour)
    assert rebuilt == board


def test_board_text_reads_without_colour() -> None:
    import re

    board = Board.from_moves("3344")
    plain = re.sub(r"\x1b\[[0-9;]*m", "", board_text(board, [board.history[-1]]))
    assert plain.splitlines()[-4:-2] == ["|· · · R R · ·|", "|· · · Y Y · ·|"]


def test_side_by_side_centres_the_right_block() -> None:
    joined = side_by_side("aaaa\nbbbb\ncccc\ndddd", "XY\nZW", 4, gap=1).splitlines()
    assert joined == ["aaaa ", "bbbb XY", "cccc ZW", "dddd "]
