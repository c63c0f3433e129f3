"""The saved games: every game a person taught, one rules file each, in a folder of the data directory.

A game is kept under the name the person gives it (by default its rules in
short, "four in a column"); the name is written in the rules file (the
top-level key ``name``, kept by every reader as the format promises) and the
file is named after it. Nothing here ever overwrites or moves a file: a new
game, or a name already taken, gets a number added; a file that cannot be
read is listed as unreadable, with the reason, and left as it is. Notes of a
teaching that stopped mid-questions (`dialogue.progress`) lie beside the
game they extend, or, for a game not saved yet, in a file of their own.
"""
from __future__ import annotations

import os
import re
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from c4drake.game.board import Board
from c4drake.game.rules import RuleSet
from c4drake.game.storage import why_unwritten
from c4drake.game.words import article, line_name, number_word
from c4drake.search.memory import SUFFIX as MEMORY

from .lines import clean
from .progress import SUFFIX, Progress, progress_path

MAX_NAME = 60
NEW_NOTES = "unfinished-"


@dataclass(frozen=True)
class SavedGame:
    """One file of the library: its game, or why it cannot be read."""

    name: str
    path: Path
    rules: RuleSet | None
    error: str = ""

    def to_json(self) -> dict[str, Any]:
        if self.rules is None:
            return {"name": self.name, "file": str(self.path), "error": self.error}
        return {"name": self.name, "file": str(self.path), "conditions": len(self.rules.conditions)}


@dataclass(frozen=True)
class Unfinished:
    """Notes of a teaching that stopped mid-questions: of a saved game (``game``), or of a new one."""

    path: Path
    progress: Progress
    game: SavedGame | None

    @property
    def answered(self) -> int:
        return len(self.progress.answers)


_READ: dict[Path, tuple[tuple[int, ...], SavedGame]] = {}  # each file parsed once while it stays the same file


def tidy_name(text: str) -> str | None:
    """A game's name as the person typed it, on one line and of a sensible length; None when nothing is left."""
    name = clean(text).strip(" '\"")[:MAX_NAME].strip()
    return name or None


def slug(name: str) -> str:
    """A file name for a game's name: 'Four in a column!' -> 'four-in-a-column'."""
    return "-".join(re.findall(r"[a-z0-9]+", name.lower()))[:40].strip("-") or "game"


def short_name(rules: RuleSet) -> str:
    """The default name of a game: its first way to win in short ("four in a column")."""
    if not rules.conditions:
        return "a game"
    cond = rules.conditions[0]
    own = [(dr, dc) for dr, dc, chip in cond.cells if chip == "own"]
    shape = line_name(own)
    name = f"{number_word(len(own))} in {article(shape)}" if shape else cond.name
    return tidy_name(name + (" and more" if len(rules.conditions) > 1 else "")) or "a game"


def fits_the_table(rules: RuleSet) -> str | None:
    """Why ``rules`` cannot be played on the board on the table (the scene's, 6 x 7); None when they can."""
    table = Board()
    if (rules.rows, rules.columns) == (table.rows, table.columns):
        return None
    return (f"its board is {rules.rows} x {rules.columns}, and the board on the table is "
            f"{table.rows} x {table.columns}")


def _holds(path: Path) -> bool | None:
    """Whether ``path`` holds a file (or a link) already; None when it cannot even be looked at
    (a name too long, a folder closed to us)."""
    try:
        return path.is_file() or path.is_symlink()
    except OSError:
        return None


def occupied(path: Path) -> bool:
    """Whether ``path`` holds a file already (or cannot be looked at, so must not be written either)."""
    return _holds(path) is not False


def is_folder(path: Path) -> bool:
    try:
        return path.is_dir()
    except OSError:
        return False


def free_file(path: Path) -> Path:
    """``path``, or ``stem-2.json``, ``stem-3.json``... beside it: the first that holds no file (nor notes).
    A name that cannot be looked at is returned as it is: no other name beside it can be either,
    and writing it fails and is said."""
    out, k = path, 2
    while True:
        holds = (_holds(out), _holds(progress_path(out)))
        if None in holds or not any(holds):
            return out
        out, k = path.with_name(f"{path.stem}-{k}{path.suffix}"), k + 1


def writable(folder: Path) -> str | None:
    """Why nothing can be saved in ``folder`` (made if missing); None when a file can be written there."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = folder / f".c4drake-probe-{os.getpid()}"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as e:
        return why_unwritten(e, folder)
    return None


class Library:
    """The games folder (``data_dir()/games``): listing, names and free file names."""

    def __init__(self, folder: Path) -> None:
        self.folder = folder

    def games(self) -> list[SavedGame]:
        """Every rules file in the folder, by name; an unreadable one with its reason."""
        found = [self._game(path) for path in self._files("*.json") if not path.name.endswith((SUFFIX, MEMORY))]
        return sorted(found, key=lambda g: (g.name.casefold(), g.path.name))

    def _game(self, path: Path) -> SavedGame:
        try:
            st = path.stat()
            stamp: tuple[int, ...] = (st.st_ino, st.st_mtime_ns, st.st_size)  # a save replaces the file (a new inode)
        except OSError:
            stamp = ()
        if path in _READ and _READ[path][0] == stamp:
            return _READ[path][1]
        try:
            rules = RuleSet.load(path)
        except ValueError as e:
            game = SavedGame(path.stem, path, None, str(e).removeprefix(f"{path}: "))
        else:
            name = rules.extra.get("name")
            game = SavedGame(tidy_name(name) if isinstance(name, str) and tidy_name(name) else path.stem, path, rules)
        _READ[path] = (stamp, game)
        return game

    def unfinished(self, games: list[SavedGame]) -> tuple[list[Unfinished], list[SavedGame]]:
        """Notes of teachings that stopped (oldest first), and notes that cannot be read (as SavedGames with a reason).

        Notes of a game that cannot be read are left for when the game can be."""
        by_path = {g.path: g for g in games}
        notes, unreadable = [], []
        for path in sorted(self._files("*" + SUFFIX), key=_mtime):
            game = by_path.get(path.with_name(path.name.removesuffix(SUFFIX) + ".json"))
            if game is not None and game.rules is None:
                continue
            try:
                notes.append(Unfinished(path, Progress.read(path), game))
            except (OSError, ValueError) as e:
                unreadable.append(SavedGame(path.name, path, None, f"notes that cannot be read ({e})"))
        return notes, unreadable

    def has_any(self) -> bool:
        """Whether there is anything to offer: a saved game, notes to go on from, or a file that cannot be read."""
        return bool(self._files("*.json"))

    def find(self, name: str) -> SavedGame | None:
        """The game called ``name`` (case does not matter)."""
        wanted = name.casefold()
        return next((g for g in self.games() if g.name.casefold() == wanted), None)

    def free_name(self, name: str, own: Path | None = None) -> str:
        """``name``, or ``name 2``, ``name 3``...: the first that no other game is called."""
        taken = {g.name.casefold() for g in self.games() if g.path != own}
        k, out = 2, name
        while out.casefold() in taken:
            out, k = f"{name[:MAX_NAME - 4]} {k}", k + 1
        return out

    def new_path(self, name: str) -> Path:
        """A file for a new game called ``name`` that no file (or its notes) holds yet."""
        return free_file(self.folder / f"{slug(name)}.json")

    def new_notes(self) -> Path:
        """Where this session keeps its notes on a new game until the game is saved."""
        return self.folder / f"{NEW_NOTES}{time.strftime('%Y%m%d-%H%M%S')}-{os.getpid()}{SUFFIX}"

    def _files(self, pattern: str) -> list[Path]:
        try:
            return [p for p in self.folder.glob(pattern) if not p.name.startswith(".")]
        except OSError:
            return []


def _mtime(path: Path) -> float:
    try:
        return path.stat().st_mtime
    except OSError:
        return 0.0
