import random

import numpy as np
import pytest
from support import random_board

from c4drake.game.board import EMPTY, RED, YELLOW, Board, BoardError, other


def test_gravity_stacks_and_fills():
    b = Board()
    assert [b.drop(3, YELLOW) for _ in range(6)] == [0, 1, 2, 3, 4, 5]
    assert not b.can_drop(3) and 3 not in b.legal_moves()
    with pytest.raises(BoardError, match="column 3 is full"):
        b.drop(3, RED)


def test_drop_off_board_and_bad_player():
    b = Board()
    with pytest.raises(BoardError, match="column 7 is off the board"):
        b.drop(7, YELLOW)
    with pytest.raises(BoardError, match="column -1"):
        b.drop(-1, YELLOW)
    with pytest.raises(BoardError, match="player must be"):
        b.drop(0, 3)


def test_undo_restores_exactly():
    rng = random.Random(7)
    for _ in range(50):
        b = random_board(rng)
        before = b.copy()
        col = rng.choice(b.legal_moves()) if b.legal_moves() else None
        if col is None:
            continue
        b.drop(col, YELLOW)
        assert b.undo() == (before.heights[col], col)
        assert b == before and b.heights == before.heights
    with pytest.raises(BoardError, match="nothing to undo"):
        Board().undo()


def test_text_round_trip_and_orientation():
    text = [".......", ".......", "...Y...", "...Y...", "..RY...", "..RY.R."]
    b = Board.from_text(text)
    assert b.to_text() == text
    assert b[0, 2] == RED and b[0, 3] == YELLOW and b[3, 3] == YELLOW and b[0, 5] == RED
    assert b.heights == [0, 0, 2, 4, 0, 1, 0]
    rng = random.Random(3)
    for _ in range(300):
        r = random_board(rng, rng.randint(1, 8), rng.randint(1, 9))
        assert Board.from_text(r.to_text()) == r
        assert Board.from_text(str(r)) == r
        assert Board.from_grid(r.grid) == r


@pytest.mark.parametrize("text, message", [
    ([], "board text is empty"),
    ([".......", "......"], "row 0 .* has 6 columns, expected 7"),
    ([".......", "...X..."], "unknown character 'X' at row 0, column 3"),
    (["...Y...", "......."], "floating chip at row 1, column 3: row 0 below it is empty"),
    (["..Y....", ".......", "..R...."], "floating chip at row 2, column 2: row 1 below it is empty"),
    (["y......"], "unknown character 'y' at row 0, column 0"),
    ([1234567], "board row 0 is not a string"),
])
def test_board_text_errors(text, message):
    with pytest.raises(BoardError, match=message):
        Board.from_text(text)


def test_wrong_number_of_rows():
    with pytest.raises(BoardError, match="has 5 rows, expected 6"):
        Board.from_text(["......."] * 5, rows=6)
    with pytest.raises(BoardError, match="has 8 columns, expected 7"):
        Board.from_text(["........"] * 6, columns=7)


def test_from_moves_and_turns():
    b = Board.from_moves("3344")
    assert b.to_text()[-2:] == ["...RR..", "...YY.."]
    assert b.to_move() == YELLOW and b.fits_alternating_play()
    with pytest.raises(BoardError, match="move 2: 'x' is not a column"):
        Board.from_moves("3x")
    assert other(YELLOW) == RED and other(RED) == YELLOW


def test_renderings_show_every_chip():
    b = Board.from_moves("33425")
    plain = b.pretty()
    assert plain.count("Y") == 3 and plain.count("R") == 2
    assert "0 1 2 3 4 5 6" in plain
    colour = b.ansi()
    assert colour.count("\x1b[1;93m") == 3 and colour.count("\x1b[1;91m") == 2


def test_other_sizes():
    b = Board(4, 5)
    assert b.legal_moves() == [0, 1, 2, 3, 4]
    for _ in range(4):
        b.drop(4, RED)
    assert b.legal_moves() == [0, 1, 2, 3]
    assert np.count_nonzero(b.grid == EMPTY) == 16


def test_holds_copy_is_any_shift_of_the_shape_onto_the_players_chips():
    """Against every shift of the shape over the whole grid, on random boards and shapes."""
    rng = random.Random(3)
    found = 0
    for _ in range(300):
        b = random_board(rng, fill=rng.uniform(0.1, 0.7))
        shape = rng.sample([(r, c) for r in range(3) for c in range(4)], rng.randint(1, 4))
        for player in (YELLOW, RED):
            shifts = [all(0 <= r + dr < 6 and 0 <= c + dc < 7 and b[r + dr, c + dc] == player for r, c in shape)
                      for dr in range(-6, 7) for dc in range(-7, 8)]
            assert b.holds_copy(player, shape) == any(shifts), (b.to_text(), shape, player)
            found += any(shifts)
    assert 50 < found < 550  # both answers are met often
    assert not Board().holds_copy(YELLOW, [(0, 0)]) and not Board().holds_copy(YELLOW, [])
