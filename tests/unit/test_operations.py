"""The tree's manipulations, checked against what they mean on the board's columns."""
from __future__ import annotations

import json
import random
import subprocess
import sys

import pytest

from c4drake.game.board import RED, YELLOW, Board, other
from c4drake.game.gametree import Branch, GameTree, GameTreeError, board_to_branch, branch_to_board
from c4drake.game.operations import (
    Operation,
    add_action,
    apply_operations,
    op,
    parse_operations,
    remove_action,
    translate,
)


def known_columns(branch: Branch) -> list[list[int]]:
    """Each column's known chips, bottom first: what ``depth`` counts."""
    cols: list[list[int]] = [[] for _ in range(branch.columns)]
    for s in branch.steps:
        if s.action is not None:
            cols[s.action].append(s.player)
    return cols


def test_a_chip_added_at_a_depth_goes_under_the_chips_above_it() -> None:
    b = GameTree().branch("33")  # yellow then red in column 3
    b2 = add_action(b, 3, YELLOW, 0)
    assert known_columns(b2)[3] == [YELLOW, YELLOW, RED]
    assert [s.player for s in b2] == [YELLOW, RED, YELLOW, RED]  # turns still alternate
    assert b2.unknown_count() == 1  # red's partner step, placed by the fill policy
    board = branch_to_board(b2)
    assert [int(board.grid[r, 3]) for r in range(3)] == [YELLOW, YELLOW, RED] and board.count(RED) == 2


def test_an_added_chip_reuses_an_unknown_step_that_fits() -> None:
    b = GameTree().branch([3, None, 3])  # red's move unknown
    b2 = add_action(b, 3, RED, 1)  # between the two yellow chips: red's unknown step 2 fits
    assert b2.steps == GameTree().branch("333").steps
    assert b2.unknown_count() == 0


def test_a_chip_removed_at_a_depth_lets_the_chips_above_fall() -> None:
    b = GameTree().branch("3334")  # column 3: Y R Y
    b2 = remove_action(b, 3, RED, 1)
    assert known_columns(b2)[3] == [YELLOW, YELLOW]
    assert b2.steps[1].action is None and len(b2) == len(b)


def test_remove_and_add_refuse_what_is_not_there() -> None:
    b = GameTree().branch("3334")
    with pytest.raises(GameTreeError, match="yellow's, not red's"):
        remove_action(b, 3, RED, 0)
    with pytest.raises(GameTreeError, match="none at depth 3"):
        remove_action(b, 3, YELLOW, 3)
    with pytest.raises(GameTreeError, match="depth must be 0..3"):
        add_action(b, 3, YELLOW, 4)
    with pytest.raises(GameTreeError, match="player must be 1"):
        add_action(b, 3, 3)
    with pytest.raises(GameTreeError, match="off the board"):
        remove_action(b, 9, YELLOW)


def test_recolouring_a_chip_is_a_remove_then_an_add_at_its_depth() -> None:
    b = GameTree().branch("3334")
    b2 = add_action(remove_action(b, 3, YELLOW, 2), 3, RED, 2)
    assert known_columns(b2)[3] == [YELLOW, RED, RED]


@pytest.mark.parametrize("seed", range(40))
def test_random_operations_do_to_the_columns_what_they_say(seed: int) -> None:
    """Against a plain model of the known chips: add inserts at depth, remove pops the
    named chip, translate moves a player's chips, and turns always alternate."""
    rng = random.Random(seed)
    board, player = Board(), YELLOW
    for _ in range(rng.randint(0, 14)):
        board.drop(rng.choice(board.legal_moves()), player)
        player = other(player)
    branch = board_to_branch(board)
    for _ in range(12):
        cols = known_columns(branch)
        kind = rng.choice(("add", "add_top", "remove", "remove_top", "translate"))
        p, c = rng.choice((YELLOW, RED)), rng.randrange(7)
        expect = [list(col) for col in cols]
        try:
            if kind == "add":
                d = rng.randint(0, len(cols[c]))
                new = add_action(branch, c, p, d)
                expect[c].insert(d, p)
            elif kind == "add_top":
                new = add_action(branch, c, p)
                expect[c].append(p)
            elif kind == "remove":
                if not cols[c]:
                    continue
                d = rng.randrange(len(cols[c]))
                p = cols[c][d]
                new = remove_action(branch, c, p, d)
                expect[c].pop(d)
            elif kind == "remove_top":
                if p not in cols[c]:
                    continue
                new = remove_action(branch, c, p)
                expect[c].pop(len(cols[c]) - 1 - cols[c][::-1].index(p))
            else:
                offset = rng.choice((-1, 1))
                new = translate(branch, p, offset)
                assert sorted(new.known(p)) == sorted(a + offset for a in branch.known(p))
                assert new.known(other(p)) == branch.known(other(p))
                branch = new
                continue
        except GameTreeError as e:
            assert "off the board" in str(e)
            continue
        assert known_columns(new) == expect, (kind, p, c)
        assert [s.player for s in new] == [YELLOW if i % 2 == 0 else RED for i in range(len(new))]
        branch = new


def test_json_operations_round_trip_and_bad_ones_say_why() -> None:
    ops = parse_operations([["translate", 1, -2], ["remove_action", 3, 2], ["add_action", 3, 1, 0],
                            ["add_action", 4, 2]])
    assert [o.to_json() for o in ops] == [["translate", 1, -2], ["remove_action", 3, 2], ["add_action", 3, 1, 0],
                                          ["add_action", 4, 2]]
    assert op("add_action", 2, 1) == Operation("add_action", (2, 1))
    for bad, words in ((["jump", 1, 2], "unknown operation"), (["translate", 1], "takes player, offset"),
                       (["add_action", 1, 2, 3, 4], "takes column, player"), (["add_action", 1, True], "integer"),
                       ("translate", "must be a list"), ([["translate", 1, 0]], "must be a list starting")):
        with pytest.raises(ValueError, match=words):
            parse_operations([bad])
    with pytest.raises(ValueError, match="must be a list of operations"):
        parse_operations({"translate": 1})


def test_apply_names_the_operation_that_fails() -> None:
    b = GameTree().branch([5, None, 5, None, 5, None, 5])
    with pytest.raises(GameTreeError, match=r"operation 2 \(translate\(1, 2\)\)"):
        apply_operations(b, parse_operations([["translate", 1, 1], ["translate", 1, 2]]))


def test_tree_apply_command_replays_a_question(tmp_path) -> None:
    demo = tmp_path / "demo.txt"
    demo.write_text("\n".join([".......", ".......", ".....Y.", ".....Y.", ".....Y.", ".....Y."]))
    ops = tmp_path / "ops.json"
    ops.write_text(json.dumps([["translate", 1, 1]]))
    out = subprocess.run([sys.executable, "-m", "c4drake", "tree", "apply", "--board", str(demo), "--ops", str(ops),
                          "--json"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    board = Board.from_text(json.loads(out.stdout.strip().splitlines()[-1])["board"])
    expected = branch_to_board(translate(board_to_branch(Board.from_text(demo.read_text()), pad=True), YELLOW, 1))
    assert board == expected and [int(board.grid[r, 6]) for r in range(4)] == [YELLOW] * 4
    code = "import c4drake.cli.tree, sys; print('pydrake' in sys.modules, 'cv2' in sys.modules)"
    assert subprocess.run([sys.executable, "-c", code], capture_output=True, text=True).stdout.strip() == "False False"
    ops.write_text(json.dumps([["translate", 1, 3]]))
    bad = subprocess.run([sys.executable, "-m", "c4drake", "tree", "apply", "--board", str(demo), "--ops", str(ops)],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "off the board" in bad.stderr and "Traceback" not in bad.stderr
