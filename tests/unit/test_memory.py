"""What a strong level learns from a lost game, checked against plain minimax."""
from __future__ import annotations

import json
import time
from pathlib import Path

import pytest

from c4drake.game.board import YELLOW, Board, other
from c4drake.game.rules import RuleSet
from c4drake.search.engine import Engine
from c4drake.search.memory import Loses, LossMemory
from c4drake.search.reference import random_positions, reference_solve, variant


def _loses(rules: RuleSet, board: Board, player: int, column: int) -> bool:
    after = board.copy()
    after.drop(column, player)
    outcome = rules.outcome_after_move(after)
    if outcome is not None:
        return outcome == other(player)
    return reference_solve(rules, after, other(player))[0] == 1


def _played_out(rules: RuleSet, board: Board, player: int) -> Board:
    """The game from ``board`` on, both sides playing minimax's first best move."""
    game = board.copy()
    while rules.outcome_after_move(game) is None and game.legal_moves():
        game.drop(reference_solve(rules, game, player)[2][0], player)
        player = other(player)
    return game


def test_a_lost_game_teaches_every_move_that_lost_it_and_no_other() -> None:
    """A side that was not lost plays a losing move, then both sides play on best: the memory
    holds that move for its position, with every other move that loses there (the study of
    the earliest lost move's position), and every move it holds loses by minimax; the moves its
    proofs found not to lose do not lose by minimax either."""
    taught = held = 0
    for name in ("standard", "misere", "mixed"):
        rules = variant(name, 4, 5)
        engine = Engine(rules)
        for board, player in random_positions(rules, 20, 9, len(name)):
            if reference_solve(rules, board, player)[0] < 0:
                continue
            losing = [c for c in board.legal_moves() if _loses(rules, board, player, c)]
            if not losing:
                continue
            start = board.copy()
            board.drop(losing[0], player)
            game = _played_out(rules, board, other(player))
            assert rules.outcome_after_move(game) == other(player)
            memory = LossMemory()
            learned = memory.learn(rules, engine.loses, game, player, time.perf_counter() + 30)
            assert losing[0] in memory.losing(start), (name, start.to_text())
            studied: list[frozenset[int]] = []  # the moves learned in each position, in the game's order
            replay = Board(rules.rows, rules.columns)
            for row, column in game.history:
                mover = int(game.grid[row, column])
                if mover == player and held < 12:  # what the walk and the study proved to hold, holds (a sample)
                    assert not any(_loses(rules, replay, player, c) for c in memory.holding(replay))
                    held += len(memory.holding(replay))
                if mover == player and memory.losing(replay):
                    assert all(_loses(rules, replay, player, c) for c in memory.losing(replay))
                    if not studied:  # the earliest: every move that loses there
                        assert memory.losing(replay) == {c for c in replay.legal_moves()
                                                         if _loses(rules, replay, player, c)}
                    studied.append(memory.losing(replay))
                replay.drop(column, mover)
            assert learned == len(memory) == sum(map(len, studied)) >= 1
            taught += 1
    assert taught >= 20 and held >= 5, (taught, held)


def test_the_walk_back_stops_at_a_move_that_did_not_lose() -> None:
    """Red's 1 after yellow's 1 keeps the draw; its 2 after "112" throws away a win (yellow's 3
    then makes an open row of three), its 0 then blocks one end: the last two are learned, with
    every move after "11223" (all lose: the row of three refutes red's 2), and in "112", where
    red first went wrong, every other move that loses there too."""
    rules = variant("standard", 4, 5)
    game = Board.from_moves("1122304", 4, 5)
    red = other(YELLOW)
    assert rules.outcome_after_move(game) == other(red)
    assert reference_solve(rules, Board.from_moves("11", 4, 5), other(red))[0] == 0
    wrong = Board.from_moves("112", 4, 5)
    losing = {c for c in wrong.legal_moves() if _loses(rules, wrong, red, c)}
    assert 2 in losing and len(losing) < len(wrong.legal_moves())
    refuted = Board.from_moves("11223", 4, 5)
    assert all(_loses(rules, refuted, red, c) for c in refuted.legal_moves())
    memory = LossMemory()
    learned = memory.learn(rules, Engine(rules).loses, game, red, time.perf_counter() + 30)
    assert memory.losing(wrong) == losing
    assert memory.losing(refuted) == set(refuted.legal_moves()) and memory.lost(refuted)
    assert learned == len(memory) == len(refuted.legal_moves()) + len(losing)
    assert memory.losing(Board.from_moves("1", 4, 5)) == frozenset()


def test_a_move_no_check_settles_is_learned_from_the_position_the_reply_reached() -> None:
    """Where the check cannot settle red's 2 after "112" (as a 2 s check cannot in a big
    position), it is still learned, since every red move after yellow's reply is proved lost;
    where one of those is not settled either, the walk stops there and learns no move before."""
    rules = variant("standard", 4, 5)
    game = Board.from_moves("1122304", 4, 5)
    red = other(YELLOW)
    wrong, refuted = Board.from_moves("112", 4, 5), Board.from_moves("11223", 4, 5)
    engine = Engine(rules)

    def unsettled(*moves: tuple[Board, int]) -> Loses:
        def loses(board: Board, player: int, column: int, limit: float) -> bool | None:
            return None if (board, column) in moves else engine.loses(board, player, column, limit)
        return loses

    memory = LossMemory()
    memory.learn(rules, unsettled((wrong, 2)), game, red, time.perf_counter() + 30)
    assert 2 in memory.losing(wrong) and memory.lost(refuted)
    memory = LossMemory()
    memory.learn(rules, unsettled((wrong, 2), (refuted, 4)), game, red, time.perf_counter() + 30)
    assert memory.losing(wrong) == frozenset()
    assert memory.losing(refuted) == set(refuted.legal_moves()) - {4}


def test_perfect_does_not_play_a_move_it_learned_loses() -> None:
    rules = variant("capped")  # 42 empty cells: the move is a checked deepening's, not a solve's
    engine = Engine(rules)
    board = Board(rules.rows, rules.columns)
    first = engine.choose(board, board.to_move(), level="perfect", time_limit=0.3).column
    engine.memory.remember(board, first)
    assert engine.choose(board, board.to_move(), level="perfect", time_limit=0.3).column != first
    for column in board.legal_moves():  # every move learned: it still plays one
        engine.memory.remember(board, column)
    assert engine.choose(board, board.to_move(), level="perfect", time_limit=0.3).column in board.legal_moves()


def test_the_memory_file_keeps_every_move_under_the_rules_it_was_proved_under(tmp_path: Path) -> None:
    rules = variant("misere", 4, 5)
    memory = LossMemory()
    for moves, column in (("", 2), ("", 0), ("12", 4), ("1213", 1)):
        memory.remember(Board.from_moves(moves, 4, 5), column)
    path = tmp_path / "game.memory.json"
    memory.save(path, rules)
    back = LossMemory.read(path, RuleSet.from_dict(json.loads(rules.dumps())))  # the same rules, read again
    assert len(back) == len(memory) == 4
    for moves in ("", "12", "1213", "1"):
        board = Board.from_moves(moves, 4, 5)
        assert back.losing(board) == memory.losing(board)
    renamed = RuleSet(rules.conditions, 4, 5, extra={"name": "my misère"})
    assert len(LossMemory.read(path, renamed)) == 4  # the name is not the rules
    assert len(LossMemory.read(path, variant("standard", 4, 5))) == 0
    merged = LossMemory()
    merged.remember(Board.from_moves("3", 4, 5), 3)
    merged.update(back)
    assert len(merged) == 5


@pytest.mark.parametrize(("text", "why"), [
    ("[1, 2", "not JSON"),
    ('{"format": "c4drake.progress/1"}', "not a c4drake.memory/1 file"),
    ("NO_LIST", "missing or of the wrong kind"),
    ("NO_COLUMNS", "missing or of the wrong kind"),
])
def test_a_memory_file_that_cannot_be_read_says_why(tmp_path: Path, text: str, why: str) -> None:
    rules = variant("misere", 4, 5)
    memory = LossMemory()
    memory.remember(Board(4, 5), 1)
    path = tmp_path / "game.memory.json"
    memory.save(path, rules)
    good = json.loads(path.read_text())
    if text == "NO_LIST":
        text = json.dumps({"format": good["format"], "rules": good["rules"]})
    if text == "NO_COLUMNS":
        text = json.dumps({**good, "lost": [{"board": good["lost"][0]["board"]}]})
    path.write_text(text)
    with pytest.raises(ValueError, match=why):
        LossMemory.read(path, rules)


@pytest.mark.parametrize(("board", "columns", "why"), [
    (["Y....", ".....", ".....", "....."], [1], "a board: "),
    ([".....", ".....", ".....", "....."], [7], "a move that cannot be played"),
])
def test_a_memory_file_with_an_impossible_board_or_move_is_refused(tmp_path: Path, board: list[str],
                                                                   columns: list[int], why: str) -> None:
    rules = variant("misere", 4, 5)
    memory = LossMemory()
    memory.remember(Board(4, 5), 1)
    path = tmp_path / "game.memory.json"
    memory.save(path, rules)
    data = json.loads(path.read_text())
    data["lost"] = [{"board": board, "columns": columns}]
    path.write_text(json.dumps(data))
    with pytest.raises(ValueError, match=why):
        LossMemory.read(path, rules)
