"""`c4drake match`: level against level on any rule set, with forced losses counted."""
from __future__ import annotations

import json
import os
import pty
import subprocess
import sys

from c4drake.experiments.matches import play_match
from c4drake.game.rules import Condition, RuleSet, standard
from c4drake.search.levels import PROVE_TIME

FIRST_TO_THE_MIDDLE = RuleSet([Condition("middle", ((0, 0, "own"),), ((0, 3),))])


def test_every_loss_decided_by_the_opening_is_counted_as_forced() -> None:
    res = play_match(FIRST_TO_THE_MIDDLE, 3, 3, games=12, time_limit=0.1, seed=5)
    assert res.games == 12 and res.wins + res.losses + res.draws == 12
    assert res.losses > 0 and res.forced == res.losses  # whoever reaches (0, 3) first wins, at once


def test_perfect_learns_from_every_game_it_lost_after_a_move_of_its_own() -> None:
    """Whoever reaches (0, 3) first wins: each lost game in which `perfect` moved ends with a
    move of its that let the opponent in, proved at once; level 3 learns nothing."""
    res = play_match(FIRST_TO_THE_MIDDLE, "perfect", 3, games=12, time_limit=0.1, seed=5)
    moved = sum(len(moves) > (0 if side == "yellow" else 1)
                for side, moves in (line.split(": ") for line in res.lost))
    assert moved >= 1 and res.learned >= moved
    assert play_match(FIRST_TO_THE_MIDDLE, 3, "perfect", games=12, time_limit=0.1, seed=5).learned == 0


def test_the_stronger_level_does_not_lose_unforced_on_a_small_board() -> None:
    small = RuleSet(standard().conditions, rows=4, columns=5)
    res = play_match(small, "perfect", 1, games=6, time_limit=0.2, seed=1)
    assert res.wins + res.losses + res.draws == 6
    assert res.losses == res.forced


def test_match_command_prints_one_json_line_per_rules_file(tmp_path) -> None:
    path = tmp_path / "middle.json"
    FIRST_TO_THE_MIDDLE.save(path)
    cmd = [sys.executable, "-m", "c4drake", "match", "--rules", str(path), "--rules", str(path),
           "--levels", "2,paper", "--games", "2", "--time", "0.1", "--seed", "3", "--json"]
    out = subprocess.run(cmd, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "game 1 of" not in out.stderr  # how far it has got: on a terminal only
    lines = [json.loads(line) for line in out.stdout.strip().splitlines()]
    assert len(lines) == 2 and lines[0] == lines[1]
    assert set(lines[-1]) == {"wins", "losses", "draws", "games", "forced"} and lines[-1]["games"] == 2
    text = subprocess.run(cmd[:-1] + ["--prove", "0.5"], capture_output=True, text=True)
    assert text.returncode == 0 and "middle.json" in text.stdout and "forced" in text.stdout
    usage = subprocess.run([sys.executable, "-m", "c4drake", "match", "--help"], capture_output=True, text=True)
    assert f"(default {PROVE_TIME:g})" in " ".join(usage.stdout.split())  # the help says the match's own
    for bad in (["--levels", "2"], ["--levels", "2,9"], ["--levels", "2,3", "--time", "-1"],
                ["--levels", "2,3", "--games", "0"], ["--levels", "2,3", "--time", "nan"],
                ["--levels", "2,3", "--prove", "0"]):
        err = subprocess.run([sys.executable, "-m", "c4drake", "match", *bad], capture_output=True, text=True)
        assert err.returncode == 2 and "error: argument" in err.stderr and "Traceback" not in err.stderr


def test_a_match_on_a_terminal_says_how_far_it_has_got(tmp_path) -> None:
    path = tmp_path / "middle.json"
    FIRST_TO_THE_MIDDLE.save(path)
    terminal, stderr = pty.openpty()
    cmd = [sys.executable, "-m", "c4drake", "match", "--rules", str(path), "--levels", "2,paper",
           "--games", "3", "--time", "0.1", "--seed", "3", "--json"]
    out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=stderr, text=True, check=False)
    os.close(stderr)
    shown = b""
    while True:
        try:
            chunk = os.read(terminal, 4096)
        except OSError:  # the other end is closed: everything has been read
            break
        if not chunk:
            break
        shown += chunk
    os.close(terminal)
    assert out.returncode == 0 and json.loads(out.stdout.splitlines()[-1])["games"] == 3
    assert all(f"middle.json: game {k} of 3: " in shown.decode() for k in (1, 2, 3)), shown
