"""The extensive-form game tree: manipulations (the paper's own example) and branch <-> board."""
from __future__ import annotations

import random

import numpy as np
import pytest

from c4drake.game.board import RED, YELLOW, Board, other
from c4drake.game.gametree import (
    Branch,
    GameTree,
    GameTreeError,
    Step,
    board_to_branch,
    branch_to_board,
    is_legal_position,
)
from c4drake.game.operations import add_action, remove_action, translate
from c4drake.game.rules import standard


@pytest.fixture(scope="module")
def column5() -> Branch:
    """The paper's Fig. 2: yellow's column win in column 5, red's moves unknown."""
    return GameTree().branch([5, None, 5, None, 5, None, 5])


def test_paper_example_one_action_moved_is_not_a_win(column5: Branch) -> None:
    b = add_action(remove_action(column5, 5, YELLOW), 3, YELLOW)
    board = branch_to_board(b)
    assert sorted(b.known(YELLOW)) == [3, 5, 5, 5]
    assert board.grid[0, 3] == YELLOW and board.count(YELLOW) == 4
    assert not standard().is_win(board, YELLOW)


def test_paper_example_all_actions_moved_to_column_6_is_a_win(column5: Branch) -> None:
    b = column5
    for _ in range(4):
        b = remove_action(b, 5, YELLOW)
    for _ in range(4):
        b = add_action(b, 6, YELLOW)
    board = branch_to_board(b)
    assert b.known(YELLOW) == [6, 6, 6, 6]
    assert [board.grid[r, 6] for r in range(4)] == [YELLOW] * 4
    assert standard().is_win(board, YELLOW)
    assert branch_to_board(translate(column5, YELLOW, 1)) == board


def test_fill_policy_never_touches_the_protected_players_columns(column5: Branch) -> None:
    board = branch_to_board(column5)
    assert [int(board.grid[r, 5]) for r in range(4)] == [YELLOW] * 4
    assert all(c != 5 and c not in (4, 6) for _, c in board.chips(RED))
    assert board.count(RED) == 3


def test_translate_refuses_to_leave_the_board(column5: Branch) -> None:
    with pytest.raises(GameTreeError, match="off the board"):
        translate(column5, YELLOW, 2)
    assert translate(column5, YELLOW, -5).known(YELLOW) == [0, 0, 0, 0]
    assert translate(column5, RED, 3) == column5  # red has no known action to move


def test_remove_and_add_errors_are_clear(column5: Branch) -> None:
    with pytest.raises(GameTreeError, match="has no action in column 2"):
        remove_action(column5, 2, YELLOW)
    with pytest.raises(GameTreeError, match="off the board"):
        add_action(column5, 7, YELLOW)
    with pytest.raises(GameTreeError, match="alternate"):
        Branch((Step(RED, 1),))


def test_add_action_lands_on_top_and_keeps_turns_alternating() -> None:
    tree = GameTree()
    b = tree.branch([3])
    b = add_action(b, 3, YELLOW)  # needs a red step in between
    assert [s.player for s in b] == [YELLOW, RED, YELLOW]
    b = add_action(b, 3, RED)
    board = branch_to_board(b)
    assert [int(board.grid[r, 3]) for r in range(3)] == [YELLOW, YELLOW, RED]


def test_removing_a_chip_lets_the_chips_above_fall() -> None:
    b = GameTree().branch("3334")  # Y R Y in column 3
    board = branch_to_board(remove_action(b, 3, RED))
    assert int(board.grid[0, 3]) == YELLOW and int(board.grid[1, 3]) == YELLOW


def test_full_column_is_reported() -> None:
    with pytest.raises(GameTreeError, match="already full"):
        branch_to_board(GameTree().branch("0000000"))


def _random_game_board(rng: random.Random, n: int, rows: int = 6, cols: int = 7) -> Board:
    board = Board(rows, cols)
    p = YELLOW
    for _ in range(n):
        moves = board.legal_moves()
        if not moves:
            break
        board.drop(rng.choice(moves), p)
        p = other(p)
    return board


def test_board_branch_round_trips_on_random_positions() -> None:
    rng = random.Random(7)
    for i in range(3000):
        board = _random_game_board(rng, rng.randint(0, 42))
        branch = board_to_branch(board)
        assert branch.unknown_count() == 0
        assert branch_to_board(branch) == board
        if i % 10 == 0:
            small = _random_game_board(rng, rng.randint(0, 20), rows=4, cols=5)
            assert branch_to_board(board_to_branch(small)) == small


def test_random_gravity_boards_either_round_trip_or_explain_why() -> None:
    rng = np.random.default_rng(3)
    explained = legal = 0
    for _ in range(1000):
        heights = rng.integers(0, 7, size=7)
        grid = np.zeros((6, 7), dtype=np.int8)
        for c, h in enumerate(heights):
            grid[:h, c] = rng.integers(1, 3, size=h)
        board = Board.from_grid(grid)
        try:
            branch = board_to_branch(board)
        except GameTreeError as e:
            assert "no alternating game" in str(e)
            explained += 1
            continue
        legal += 1
        assert branch_to_board(branch) == board
    assert legal > 50 and explained > 50
    assert not is_legal_position(Board.from_text(["...", "Y..", "R.."]))  # red under yellow's only chip


def test_padded_demonstration_branch_keeps_every_demonstrated_chip() -> None:
    demo = Board.from_text([".......", ".......", "...Y...", "..YR...", ".YRR...", "YRRR..."])
    with pytest.raises(GameTreeError, match="yellow has 4 chips and red 6"):
        board_to_branch(demo)
    branch = board_to_branch(demo, pad=True)
    board = branch_to_board(branch)
    assert all(board[r, c] == demo[r, c] for r, c in demo.chips())
    assert is_legal_position(board)
