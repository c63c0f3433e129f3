"""`c4drake` (no sub-command), `c4drake play` and `c4drake demo`: the dialogue with the robot.

`c4drake` alone, or with only dialogue options (`c4drake --rules FILE`,
`c4drake --meshcat`), means `c4drake play`: the robot offers the games it
was taught before (the library in the data directory, `c4drake games`) or,
knowing none, asks to be taught one; `--game NAME` plays a saved game at
once, `--rules FILE` plays (and extends) one rules file.
"""
from __future__ import annotations

import argparse
import shutil
import signal
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from c4drake.cli.args import count, game_name, picture_width, positive_int, seconds, seed, teacher_noise
from c4drake.game.rules import RuleSet, standard
from c4drake.learn.learner import BUDGET, PLACE_BUDGET
from c4drake.search.levels import LEVEL_NAMES, parse_level


def dialogue_argv(argv: Sequence[str]) -> list[str]:
    """Route `c4drake [dialogue options]` to `c4drake play [dialogue options]`."""
    argv = list(argv)
    if not argv or (argv[0].startswith("-") and argv[0] not in ("-h", "--help")):
        return ["play", *argv]
    return argv


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--meshcat", action="store_true",
                   help="start Drake's Meshcat and print its URL, to watch the arm in a browser")
    p.add_argument("--known-board", action="store_true",
                   help="skip locating the board with the camera (faster start)")
    p.add_argument("--budget", type=positive_int, default=None,
                   help=f"most questions per way to win (default {BUDGET}, and {PLACE_BUDGET} once place questions open)")
    p.add_argument("--level", default="3", choices=LEVEL_NAMES,
                   help="the robot's starting level (default 3)")
    p.add_argument("--time", type=seconds, default=2.0, dest="time_limit",
                   help="seconds the robot may think per move, more than 0 and at most 3600 (default 2)")
    p.add_argument("--no-ponder", action="store_true",
                   help="at level perfect, do not think during your turn (by default the robot studies "
                        "your likely replies on its second core while you think)")
    p.add_argument("--no-pictures", action="store_true",
                   help="show question boards as text instead of rendered pictures")
    p.add_argument("--picture-width", type=picture_width, default=None,
                   help="picture width in characters, 8 to 400 (default: fits the terminal, at most 56)")
    p.add_argument("--pictures-dir", type=Path, default=None,
                   help="where question pictures are saved (default: in the data directory)")


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("play", help="talk with the robot: teach it a game, or play one it knows (the default)",
                       description="The terminal dialogue. The robot offers the games you taught it before "
                                   "(or asks you to teach one); --game or --rules plays at once.")
    which = p.add_mutually_exclusive_group()
    which.add_argument("--game", type=game_name, default=None, metavar="NAME",
                       help="play the saved game called NAME at once (see 'c4drake games')")
    which.add_argument("--rules", type=Path, default=None, metavar="FILE",
                       help="play with the rules in FILE at once (what you teach then goes into FILE too)")
    p.add_argument("--out", type=Path, default=None, metavar="FILE",
                   help="keep what you teach in FILE instead of the library of saved games (never written over)")
    p.add_argument("--name", type=game_name, default=None,
                   help="the name of a game taught in this session (default: its rules in short)")
    p.add_argument("--seed", type=seed, default=None, help="seed for the robot's playing randomness")
    _common(p)
    p.set_defaults(func=play)

    d = sub.add_parser("demo", help="a whole dialogue with a simulated person answering (prints the transcript)")
    d.add_argument("--truth", type=Path, default=None,
                   help="the rules the simulated person holds (default: the standard game)")
    d.add_argument("--seed", type=seed, default=0)
    d.add_argument("--noise", type=teacher_noise, default=0.0,
                   help="chance the simulated person answers wrongly, in [0, 0.5)")
    d.add_argument("--games", type=count, default=1, help="games to play after teaching (default 1)")
    d.add_argument("--no-play", action="store_true", help="stop after teaching")
    d.add_argument("--person-level", default="1", choices=LEVEL_NAMES,
                   help="the simulated person's playing level (default 1)")
    where = d.add_mutually_exclusive_group()
    where.add_argument("--name", type=game_name, default=None,
                       help="save the game taught among the saved games, under NAME (see 'c4drake games')")
    where.add_argument("--out", type=Path, default=None,
                       help="where learned rules are saved (default: demo-rules.json in the data directory, "
                            "or beside it when that file exists)")
    _common(d)
    d.set_defaults(func=demo)


def playable(path: Path) -> RuleSet:
    """The rules in ``path``, if they can be played here; else ValueError, one sentence naming the file."""
    from dialogue.library import fits_the_table

    rules = RuleSet.load(path)
    if not rules.conditions:
        raise ValueError(f"{path}: has no conditions to play with")
    why = fits_the_table(rules)
    if why is not None:
        raise ValueError(f"{path}: cannot be played here: {why}")
    return rules


def _settings(args: argparse.Namespace, terminal_pictures: bool, pictures: bool = True, **where: Any) -> Any:
    from dialogue.conversation import Settings
    from dialogue.paths import pictures_dir

    folder = args.pictures_dir or pictures_dir() / time.strftime("%Y%m%d-%H%M%S")
    # room for the board in letters (18 columns) beside the picture
    width = args.picture_width or max(16, min(56, shutil.get_terminal_size().columns - 20))
    return Settings(**where, budget=args.budget, pictures=pictures and not args.no_pictures,
                    terminal_pictures=terminal_pictures, picture_width=width, pictures_dir=folder,
                    time_limit=args.time_limit, default_level=args.level, seed=args.seed,
                    ponder=not args.no_ponder)


def watch(robot: Any) -> None:
    """Meshcat opens on the arm and the board, seen from above the person's right (the stored chips
    lie under the table, out of sight), rather than on the whole floor."""
    import numpy as np

    g = robot.station.geometry
    cells = np.array([g.X_WCell(r, c).translation() for r in range(g.rows) for c in range(g.columns)])
    board = cells.mean(axis=0)
    target = np.array([0.6 * board[0], board[1], board[2] + 0.15])  # between the arm's shoulder and the board
    robot.meshcat.SetCameraPose(target + np.array([1.1, 1.1, 0.7]), target)
    robot.station.diagram.ForcedPublish(robot.context)  # the arm as it stands, before its first move


def _robot(args: argparse.Namespace, say: Any) -> Any:
    """The simulated robot. A Ctrl-C while it starts stops the command once the step under way is done:
    interrupting Drake inside its own start-up makes it print a stack of its own (a second Ctrl-C stops at once)."""
    say("Baxter: (starting the simulation, a few seconds...)")
    stopped: list[bool] = []

    def interrupted(signum: int, frame: object) -> None:
        stopped.append(True)
        if len(stopped) > 1:
            raise KeyboardInterrupt

    previous = signal.signal(signal.SIGINT, interrupted)
    try:
        from c4drake.robot import Robot

        if stopped:
            raise KeyboardInterrupt
        robot = Robot(rules=None, meshcat=args.meshcat, known_board=args.known_board)
        if args.meshcat:
            watch(robot)
    finally:
        signal.signal(signal.SIGINT, previous)
    if stopped:
        raise KeyboardInterrupt
    return robot


def play(args: argparse.Namespace) -> int:
    """The interactive dialogue on this terminal (or on lines from a pipe or a file)."""
    from dialogue.core import Dialogue
    from dialogue.library import Library
    from dialogue.paths import games_dir
    from dialogue.shell import terminal_shell

    rules, where = None, {}
    if args.rules:
        rules = playable(args.rules)
        where = {"rules_path": args.out or args.rules}
    elif args.game:
        game = Library(games_dir()).find(args.game)
        if game is None:
            raise ValueError(f"no saved game is called '{args.game}' (in {games_dir()}; 'c4drake games' lists them)")
        if game.rules is None:
            raise ValueError(f"{game.path}: cannot be read ({game.error})")
        rules = playable(game.path)
        where = {"rules_path": game.path, "library": games_dir()}
    elif args.out:
        where = {"rules_path": args.out}
    else:
        where = {"library": games_dir()}
    shell = terminal_shell()
    robot = _robot(args, shell.say)
    settings = _settings(args, shell.colour, game_name=args.name, **where)
    return shell.run(Dialogue(robot, settings, shell.say, rules=rules))


def demo(args: argparse.Namespace) -> int:
    """A whole session with the simulated teacher typing; the transcript goes to stdout."""
    from c4drake.learn.teacher import SimulatedTeacher
    from dialogue.core import Dialogue
    from dialogue.paths import data_dir, games_dir
    from dialogue.person import SimulatedPerson, run_scripted
    from dialogue.text import plain, wants_colour

    truth = RuleSet.load(args.truth) if args.truth else standard()
    colour = wants_colour(sys.stdout)

    def say(text: str) -> None:
        print(text if colour else plain(text), flush=True)

    robot = _robot(args, say)
    if args.name:
        where = {"library": games_dir(), "game_name": args.name, "offer_games": False}
    else:
        where = {"rules_path": args.out or data_dir() / "demo-rules.json"}
    d = Dialogue(robot, _settings(args, colour, pictures=colour, **where), say)
    teacher = SimulatedTeacher(truth, seed=args.seed, noise=args.noise)
    person = SimulatedPerson(teacher, truth, games=0 if args.no_play else args.games,
                             level=args.level, person_level=parse_level(args.person_level), seed=args.seed)
    started = time.perf_counter()
    code = run_scripted(d, person, echo=say)
    n = len(d.rules.conditions) if d.rules else 0
    kept = f"saved to {d.saved_to}" if d.saved_to is not None and not d.unsaved() else "not saved"
    print(f"demo: {n} way(s) to win learned and {kept}, {d.games_played} game(s) played, "
          f"{time.perf_counter() - started:.1f} s", flush=True)
    return code
