"""`c4drake` (no sub-command), `c4drake play` and `c4drake demo`: the dialogue with the robot.

`c4drake` alone, or with only dialogue options (`c4drake --rules FILE`,
`c4drake --meshcat`), means `c4drake play`: teach the robot and play it, or,
with `--rules`, play at once with rules learned before.
"""
from __future__ import annotations

import argparse
import shutil
import sys
import time
from pathlib import Path
from typing import Any, Sequence

from c4drake.game.rules import RuleSet, standard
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
    p.add_argument("--budget", type=int, default=15, help="most questions per way to win (default 15)")
    p.add_argument("--level", default="3", choices=LEVEL_NAMES,
                   help="the robot's starting level (default 3)")
    p.add_argument("--time", type=float, default=2.0, dest="time_limit",
                   help="seconds the robot may think per move (default 2)")
    p.add_argument("--no-pictures", action="store_true",
                   help="show question boards as text instead of rendered pictures")
    p.add_argument("--picture-width", type=int, default=None,
                   help="picture width in characters (default: fits the terminal, at most 56)")
    p.add_argument("--pictures-dir", type=Path, default=None,
                   help="where question pictures are saved (default: in the data directory)")


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("play", help="talk with the robot: teach it a game, then play it (the default)",
                       description="The terminal dialogue. Without --rules the robot asks you to teach "
                                   "it a way to win first; with --rules it plays at once.")
    p.add_argument("--rules", type=Path, default=None, help="play with the rules in FILE (skips teaching)")
    p.add_argument("--out", type=Path, default=None,
                   help="where learned rules are saved (default: the data directory, printed)")
    p.add_argument("--seed", type=int, default=None, help="seed for the robot's playing randomness")
    _common(p)
    p.set_defaults(func=play)

    d = sub.add_parser("demo", help="a whole dialogue with a simulated person answering (prints the transcript)")
    d.add_argument("--truth", type=Path, default=None,
                   help="the rules the simulated person holds (default: the standard game)")
    d.add_argument("--seed", type=int, default=0)
    d.add_argument("--noise", type=float, default=0.0, help="chance the simulated person answers wrongly")
    d.add_argument("--games", type=int, default=1, help="games to play after teaching (default 1)")
    d.add_argument("--no-play", action="store_true", help="stop after teaching")
    d.add_argument("--person-level", default="1", choices=LEVEL_NAMES,
                   help="the simulated person's playing level (default 1)")
    d.add_argument("--out", type=Path, default=None,
                   help="where learned rules are saved (default: demo-rules.json in the data directory)")
    _common(d)
    d.set_defaults(func=demo)


def _settings(args: argparse.Namespace, rules_path: Path, pictures: bool) -> Any:
    from dialogue.conversation import Settings
    from dialogue.paths import pictures_dir

    if args.budget < 1:
        raise ValueError(f"--budget must be at least 1, got {args.budget}")
    folder = args.pictures_dir or pictures_dir() / time.strftime("%Y%m%d-%H%M%S")
    # room for the board in letters (18 columns) beside the picture
    width = args.picture_width or max(16, min(56, shutil.get_terminal_size().columns - 20))
    return Settings(rules_path=rules_path, budget=args.budget, pictures=pictures,
                    picture_width=width, pictures_dir=folder,
                    time_limit=args.time_limit, default_level=args.level, seed=args.seed)


def _robot(args: argparse.Namespace, say: Any) -> Any:
    say("Baxter: (starting the simulation, a few seconds...)")
    from c4drake.robot import Robot

    return Robot(rules=None, meshcat=args.meshcat, known_board=args.known_board)


def play(args: argparse.Namespace) -> int:
    """The interactive dialogue on this terminal."""
    from dialogue.core import Dialogue
    from dialogue.paths import default_rules_path
    from dialogue.shell import Shell

    rules = RuleSet.load(args.rules) if args.rules else None
    if rules is not None and not rules.conditions:
        raise ValueError(f"{args.rules}: has no conditions to play with")
    path = args.out or args.rules or default_rules_path()
    path.parent.mkdir(parents=True, exist_ok=True)  # fail now, not after an hour of teaching
    shell = Shell()
    robot = _robot(args, shell.say)
    d = Dialogue(robot, _settings(args, path, not args.no_pictures), shell.say, rules=rules)
    return shell.run(d)


def demo(args: argparse.Namespace) -> int:
    """A whole session with the simulated teacher typing; the transcript goes to stdout."""
    from c4drake.learn.teacher import SimulatedTeacher
    from dialogue.core import Dialogue
    from dialogue.paths import data_dir
    from dialogue.person import SimulatedPerson, run_scripted

    truth = RuleSet.load(args.truth) if args.truth else standard()
    if args.games < 0:
        raise ValueError(f"--games must be 0 or more, got {args.games}")
    path = args.out or data_dir() / "demo-rules.json"
    path.parent.mkdir(parents=True, exist_ok=True)

    def say(text: str) -> None:
        print(text, flush=True)

    robot = _robot(args, say)
    d = Dialogue(robot, _settings(args, path, not args.no_pictures and sys.stdout.isatty()), say)
    teacher = SimulatedTeacher(truth, seed=args.seed, noise=args.noise)
    person = SimulatedPerson(teacher, truth, games=0 if args.no_play else args.games,
                             level=args.level, person_level=parse_level(args.person_level), seed=args.seed)
    started = time.perf_counter()
    code = run_scripted(d, person, echo=say)
    n = len(d.rules.conditions) if d.rules else 0
    print(f"demo: {n} way(s) to win learned and saved to {path}, {d.games_played} game(s) played, "
          f"{time.perf_counter() - started:.1f} s", flush=True)
    return code
