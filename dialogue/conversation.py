"""What every part of the dialogue shares: its phases, its settings, what it knows and how it speaks.

`Conversation` is the state of one talk with the person (the phase, the
rules taught so far, the demonstration and questions under way, the game
being played) with the robot's voice, eyes and hands as both halves use them:
teaching (`dialogue.teaching`) and playing (`dialogue.playing`) are functions
over a Conversation, the phase table (`dialogue.phases`) names them, and
`dialogue.core.Dialogue` is the Conversation that runs that table. The state
lives here, below all of them, so that each can name its type without an
import cycle.
"""
from __future__ import annotations

import abc
import enum
import os
import random
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from c4drake.game.board import NAME, Board
from c4drake.game.gametree import GameTree
from c4drake.game.rules import Condition, RuleSet
from c4drake.game.storage import write_text
from c4drake.game_runner import seen_drop
from c4drake.learn.learner import ConditionLearner, Question
from c4drake.learn.questions import Lesson
from c4drake.learn.symmetry import Proposal
from c4drake.search.engine import Choice, Engine
from c4drake.search.levels import Level, parse_level
from c4drake.search.ponder import Ponderer

from .body import Body
from .library import Library, SavedGame, Unfinished, free_file, is_folder, occupied, short_name, slug, tidy_name
from .pictures import Pictures
from .progress import Progress, forget, progress_path
from .recall import keep
from .text import board_text
from .words import Drop, condition_words, ways_to_win

Say = Callable[[str], None]


class Phase(enum.Enum):
    """Where the conversation is; the value is how the toolbar names it."""

    PLAYERS = "players"
    TURNS = "turns"
    OTHER_GAME = "a game I can learn?"
    DEMONSTRATE = "show me a way to win"
    SEEN = "check what I saw"
    WHOSE = "whose way is it?"
    QUESTION = "questions"
    STATE_BACK = "check what I learned"
    KEEP_ANYWAY = "keep it anyway?"
    IMAGE = "other shapes too?"
    IMAGE_BACK = "check another shape"
    ANOTHER = "another way?"
    LOSE_OFFER = "a way to lose?"
    PLAY_OFFER = "shall we play?"
    LEVEL = "choose a level"
    STARTER = "who starts"
    MOVE = "playing"
    WHERE = "where is the chip?"
    AGAIN = "again?"
    RESUME = "go on from last time?"
    GAMES = "which game?"
    QUIT_ASK = "quit?"
    DONE = "goodbye"


@dataclass
class Settings:
    """Choices made at start-up (command-line flags).

    Where what is taught goes: ``library``, the folder of saved games (a new
    game gets a file of its own there; ``rules_path`` then names the game to
    play at once, if any), or, without a library, the one rules file
    ``rules_path`` to play or extend."""

    rules_path: Path | None = None
    library: Path | None = None
    game_name: str | None = None  # what a new game is called (default: its rules in short)
    offer_games: bool = True  # False: teach a new game at once, without the list of saved games (the demo)
    budget: int | None = None  # most questions per way (None: the learner's BUDGET, PLACE_BUDGET once places open)
    pictures: bool = True
    terminal_pictures: bool = True  # pictures drawn in the terminal; False: the board in letters beside the PNG
    picture_width: int = 56
    pictures_dir: Path | None = None
    time_limit: float = 2.0
    default_level: str = "3"
    seed: int | None = None  # the robot's playing randomness (low levels), for replayable games
    ponder: bool = False  # at level perfect, think during the person's turn (c4drake.search.ponder; the CLI turns it on)

    def __post_init__(self) -> None:
        if self.rules_path is None and self.library is None:
            raise ValueError("the dialogue needs a rules file or a library of saved games")


@dataclass
class Game:
    """One game being played: the logical board is the referee's record."""

    board: Board
    person: int
    robot: int
    level: Level
    engine: Engine
    moves: list[int] = field(default_factory=list)
    last: Choice | None = None  # the robot's last move and what its search knew about it
    ponder: Ponderer | None = None  # thinks during the person's turn (level perfect)
    verdict: str | None = None  # what the robot last said it knows about its moves (strong levels)


@dataclass
class Pending:
    """A chip the camera could not place: the board it was dropped onto, its colour, the column
    it was dropped (or aimed) into, and the phase that goes on once its place is known
    (DEMONSTRATE or MOVE)."""

    before: Board
    colour: int
    column: int
    back: Phase


class Conversation(abc.ABC):
    """The state of the talk and the robot's voice, eyes and hands; `dialogue.core.Dialogue` runs it."""

    def __init__(self, body: Body, settings: Settings, say: Say, rules: RuleSet | None = None) -> None:
        self.body = body
        self.settings = settings
        self._say = say
        self.transcript: list[str] = []
        self.loaded = rules
        self.rules: RuleSet | None = rules
        self.phase = Phase.PLAYERS
        self.paused: Phase | None = None  # the phase the quit question interrupted
        self.exit_code = 0
        # saving: where the rules go, which file is this session's own (loaded or written), what it holds
        self.library = Library(settings.library) if settings.library is not None else None
        self.rules_path: Path | None = settings.rules_path
        self.saved_to: Path | None = settings.rules_path if rules is not None else None
        self.saved_text: str | None = rules.dumps() + "\n" if rules is not None else None
        self.game_name = settings.game_name
        self.new_notes = self.library.new_notes() if self.library is not None else None
        self.choices: list[SavedGame | Unfinished] = []  # the saved games as last listed, by number
        # teaching
        self.tree: GameTree | None = None  # the game the pre-win answers set up
        self.asks = "win"  # the ways being taught: to win, then to lose
        self.lesson: Lesson | None = None  # what the demonstration under way shows (whose way, win or loss)
        self.elsewhere = False  # the demonstration asked for shows the same way somewhere else
        self.proposal: Proposal | None = None  # the symmetric images being asked about
        self.images: list[tuple[Condition, Board]] = []  # images the person said win, to confirm one by one
        self.drops: list[Drop] = []
        self.demo_board = Board()
        self.seen: Board | None = None
        self.learner: ConditionLearner | None = None
        self.question: Question | None = None
        self.asked = 0
        self.condition: Condition | None = None
        self.example: Board | None = None
        self.progress: Progress | None = None
        # playing
        self.level: Level = parse_level(settings.default_level)
        self.game: Game | None = None
        self.games_played = 0
        self.rng = random.Random(settings.seed)
        # a chip the camera could not place (phase WHERE)
        self.pending: Pending | None = None
        home = settings.rules_path.parent if settings.rules_path is not None else settings.library.parent
        self.pictures = Pictures(body, settings.pictures_dir or home / "pictures", settings.picture_width)
        self.pictures_failed = False

    @abc.abstractmethod
    def begin(self, phase: Phase) -> None:
        """Go to ``phase`` and ask what it waits for (as the phase table says)."""

    @property
    def progress_file(self) -> Path:
        """Where the notes of the way to win under way are kept: beside the game's file, or this session's own."""
        if self.rules_path is not None:
            return progress_path(self.rules_path)
        assert self.new_notes is not None  # no rules file: a library session, which has its own notes file
        return self.new_notes

    # -- speaking ------------------------------------------------------------
    def say(self, text: str) -> None:
        self.transcript.append(text)
        self._say(text)

    def robot(self, text: str) -> None:
        self.say(f"Baxter: {text}")

    def show_board(self, board: Board) -> None:
        self.say(board_text(board))

    def show_picture(self, board: Board | None, stem: str, beside_it: Board, reuse: bool = False) -> None:
        """The person's view (rendered by the body) as half-blocks, the board in letters beside it, the PNG path.

        Without pictures in the terminal (output to a file or pipe), the board in letters only."""
        picture = self.pictures.take(board, stem, reuse)
        if self.settings.terminal_pictures:
            self.say(self.pictures.beside(picture, beside_it))
        else:
            self.show_board(beside_it)
        if picture.path is not None:
            self.robot(f"(picture saved to {picture.path})")
        elif not self.pictures_failed:
            self.pictures_failed = True
            self.robot(f"(I could not save the picture: {picture.error}; I will only show pictures here.)")

    def recite(self, rules: RuleSet, source: object) -> None:
        """Say the ways to win of ``rules`` and where they come from."""
        self.robot(f"I know {ways_to_win(len(rules.conditions))} from {source}:")
        for c in rules.conditions:
            self.say(f"  - {condition_words(c)}")

    def show_question(self, q: Question, stem: str, again: bool = False) -> None:
        """A question's board (a picture when pictures are on), what changed from the demonstration, the question."""
        if self.settings.pictures:
            self.show_picture(q.board, f"{stem}-{self.asked:02d}", q.board, reuse=again)
        else:
            self.show_board(q.board)
        if q.change and not again:
            self.robot(f"Question {self.asked}: {q.change}.".replace("..", "."))
        self.robot(q.text)

    def finish(self, words: str) -> None:
        self.robot(words)
        self.phase = Phase.DONE

    # -- eyes and hands ----------------------------------------------------------
    def look(self) -> Board | None:
        """The board as the robot's camera reads it; the reason is said when unsure."""
        result = self.body.look()
        if not result.confident:
            self.robot(f"I am not sure about what I see: {result.reason or 'no reason given'}.")
        return result.board

    def column_ok(self, board: Board, column: int) -> bool:
        """Whether the person may drop into ``column``; why not, said."""
        if not 0 <= column < board.columns:
            self.robot(f"Column {column} is off the board: columns are 0 to {board.columns - 1}.")
            return False
        if not board.can_drop(column):
            self.robot(f"Column {column} is full; pick another one.")
            return False
        return True

    def person_drops(self, pending: Pending) -> int | None:
        """The person drops the chip of ``pending`` in the simulation; where the camera saw it
        go (None: the robot asks where, see ``find_chip``)."""
        self.body.person_drop(pending.column, pending.colour)
        return self.find_chip(pending)

    def find_chip(self, pending: Pending) -> int | None:
        """Where the chip of ``pending`` went, by the camera: its column when the camera sees exactly
        one new chip of its colour; otherwise the robot says why not, asks the person (phase WHERE)
        and returns None."""
        sight = self.body.look()
        seen = seen_drop(pending.before, sight.board if sight.confident else None, pending.colour)
        if seen.column is not None:
            self.pending = None
            return seen.column
        reason = f" ({sight.reason})" if not sight.confident and sight.reason else ""
        self.ask_where(pending, seen.problem + reason)
        return None

    def ask_where(self, pending: Pending, problem: str) -> None:
        """Say why the camera cannot place the chip of ``pending`` and ask the person where it is."""
        self.robot(f"I can't tell where the {NAME[pending.colour]} chip went: {problem}.")
        self.pending = pending
        self.begin(Phase.WHERE)

    # -- saving ---------------------------------------------------------------
    def save(self, offer: bool = True) -> Path | None:
        """Keep the notes of the way to win under way and every confirmed condition, atomically and checked.

        What was kept where is said, and only that; a failure is said with another
        place to save to (``offer``: the person can still answer)."""
        self._keep_notes()
        rules = self.rules
        if rules is None or not rules.conditions:
            if self.progress is None:
                self.robot("I haven't learned a way to win yet, so there is nothing to save.")
            return None
        path = self.rules_path
        if path is not None and path == self.saved_to and self.saved_text == rules.dumps() + "\n" and occupied(path):
            n = len(rules.conditions)
            self.robot(f"Nothing new to save: {ways_to_win(n)} {'is' if n == 1 else 'are'} in {path}.")
            return path
        return self._write(self._target(), offer)

    def save_elsewhere(self, place: str) -> Path | None:
        """'save to FILE' (or a folder): save there from now on, never over another file."""
        if self.rules is None or not self.rules.conditions:
            self.robot("I haven't learned a way to win yet, so there is nothing to save.")
            return None
        try:
            path = Path(place).expanduser()
        except RuntimeError as e:  # an unknown ~user
            self.robot(f"I cannot save to {place}: {e}.")
            return None
        if is_folder(path):
            path = path / f"{slug(self._name())}.json"
        if path != self.saved_to and occupied(path):
            self.robot(f"({path} exists already, so I will not write over it.)")
            path = free_file(path)
        return self._write(path, offer=True)

    def rename(self, text: str) -> None:
        """'call it NAME': the game's name from now on (in the file too, once it is saved)."""
        name = tidy_name(text)
        if name is None:
            self.robot("Please say the name after 'call it', e.g. 'call it my game'.")
            return
        if self.library is not None:
            name = self.library.free_name(name, own=self.saved_to)
        self.game_name = name
        if self.rules is None or not self.rules.conditions:
            self.robot(f"I will call this game '{name}' when I save it.")
            return
        self.rules.extra["name"] = name
        self.robot(f"I call this game '{name}' from now on.")
        if self.saved_to is not None:
            self._write(self.saved_to, offer=True)

    def unsaved(self) -> bool:
        """Whether something taught is only in memory (its last save failed, or was never made)."""
        return bool(self.rules and self.rules.conditions) and self.saved_text != self.rules.dumps() + "\n"

    def _name(self) -> str:
        """The game's name: the one given, else its rules in short."""
        if self.game_name:
            return self.game_name
        return short_name(self.rules) if self.rules is not None else "game"

    def _target(self) -> Path:
        """The file to write: the session's own, a new one in the library, never someone else's."""
        path = self.rules_path
        if path is None:
            assert self.library is not None and self.rules is not None
            name = self.library.free_name(self._name())
            self.game_name = self.rules.extra["name"] = name
            return self.library.new_path(name)
        if path != self.saved_to and occupied(path):
            self.robot(f"({path} holds rules from before, so I will not write over it.)")
            return free_file(path)
        return path

    def _write(self, path: Path, offer: bool) -> Path | None:
        assert self.rules is not None
        first = self.saved_to is None
        notes = self.progress_file
        text = self.rules.dumps() + "\n"
        try:
            write_text(path, text)
        except OSError as e:
            self.robot(f"I could not save what you taught me ({e.strerror or e}).")
            if offer:
                self.robot(f"It is only in my memory for now: type 'save to FILE' to keep it somewhere else, "
                           f"for example 'save to {self._elsewhere(path)}'.")
            return None
        self.rules_path = self.saved_to = path
        self.saved_text = text
        self.robot(f"I saved {ways_to_win(len(self.rules.conditions))} in {path}")
        self.keep_memory()
        if self.progress_file != notes:  # the game's file moved (first save, 'save to'): its notes go with it
            if self._notes_current():
                self._move_notes(notes)
            else:
                forget(notes)  # notes of the way to win just saved
        if first and self.library is not None and path.parent == self.library.folder:
            self.robot(f"I keep it among my games as '{self.game_name}'; "
                       "to call it something else, type 'call it' and the name.")
        return path

    def keep_memory(self) -> None:
        """Keep what the robot learned from lost games of these rules beside their file, once the
        file holds these rules (:mod:`dialogue.recall`); a failure is said."""
        g = self.game
        if (g is None or g.engine.rules is not self.rules or not g.engine.memory or self.saved_to is None
                or self.unsaved()):
            return
        assert self.rules is not None
        failure = keep(g.engine.memory, self.rules, self.saved_to)
        if failure is not None:
            self.robot(failure)

    def _elsewhere(self, failed: Path) -> Path:
        """A file in the first folder that looks writable (home, here, the temporary folder), for the offer."""
        name = f"c4drake-{slug(self._name())}.json"
        for folder in (Path.home(), Path.cwd(), Path(tempfile.gettempdir())):
            if folder != failed.parent and os.access(folder, os.W_OK):
                return free_file(folder / name)
        return Path.home() / name

    def _notes_current(self) -> bool:
        """Notes are kept only for a way to win still being taught (not for one already among the rules)."""
        if self.progress is None:
            return False
        return not (self.rules and any(c is self.condition for c in self.rules.conditions))

    def _keep_notes(self) -> None:
        if not self._notes_current():
            return
        assert self.progress is not None
        try:
            self.progress.save(self.progress_file)
        except OSError as e:
            self.robot(f"I could not keep my notes on the way to win we are working on ({e.strerror or e}), "
                       "so next time we would start that one again.")
            return
        self.robot(f"My notes on the way to win we are working on are in {self.progress_file}; "
                   "next time I will offer to go on from there.")

    def _move_notes(self, old: Path) -> None:
        assert self.progress is not None
        try:
            self.progress.save(self.progress_file)
        except OSError as e:
            self.robot(f"(I could not keep my notes in {self.progress_file}: {e.strerror or e}; "
                       f"they stay in {old}.)")
            return
        forget(old)
