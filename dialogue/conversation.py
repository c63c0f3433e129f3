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
import random
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from c4drake.game.board import NAME, Board
from c4drake.game.gametree import GameTree
from c4drake.game.rules import Condition, RuleSet
from c4drake.game_runner import seen_drop
from c4drake.learn.learner import ConditionLearner, Question
from c4drake.learn.questions import Lesson
from c4drake.learn.symmetry import Proposal
from c4drake.search.engine import Engine
from c4drake.search.levels import Level, parse_level

from .body import Body
from .pictures import Pictures
from .progress import Progress, progress_path
from .text import board_text
from .words import Drop, ways_to_win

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
    QUIT_ASK = "quit?"
    DONE = "goodbye"


@dataclass
class Settings:
    """Choices made at start-up (command-line flags)."""

    rules_path: Path
    budget: int = 15
    pictures: bool = True
    picture_width: int = 56
    pictures_dir: Path | None = None
    time_limit: float = 2.0
    default_level: str = "3"
    seed: int | None = None  # the robot's playing randomness (low levels), for replayable games


@dataclass
class Game:
    """One game being played: the logical board is the referee's record."""

    board: Board
    person: int
    robot: int
    level: Level
    engine: Engine
    moves: list[int] = field(default_factory=list)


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
        self.saved_to: Path | None = None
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
        self.progress_file = progress_path(settings.rules_path)
        self.progress: Progress | None = None
        # playing
        self.level: Level = parse_level(settings.default_level)
        self.game: Game | None = None
        self.games_played = 0
        self.rng = random.Random(settings.seed)
        # a chip the camera could not place (phase WHERE)
        self.pending: Pending | None = None
        self.pictures = Pictures(body, settings.pictures_dir or settings.rules_path.parent / "pictures",
                                 settings.picture_width)

    @abc.abstractmethod
    def begin(self, phase: Phase) -> None:
        """Go to ``phase`` and ask what it waits for (as the phase table says)."""

    # -- speaking ------------------------------------------------------------
    def say(self, text: str) -> None:
        self.transcript.append(text)
        self._say(text)

    def robot(self, text: str) -> None:
        self.say(f"Baxter: {text}")

    def show_board(self, board: Board) -> None:
        self.say(board_text(board))

    def show_picture(self, board: Board | None, stem: str, beside_it: Board, reuse: bool = False) -> None:
        """The person's view (rendered by the body) as half-blocks, the board in letters beside it, the PNG path."""
        picture = self.pictures.take(board, stem, reuse)
        self.say(self.pictures.beside(picture, beside_it))
        self.robot(f"(picture saved to {picture.path})")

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
    def save(self) -> Path | None:
        """Write every confirmed condition (atomically); say where. Nothing to save: say so."""
        if self.progress is not None and self.progress_file.exists():
            self.robot(f"My notes on the way to win we are working on are in {self.progress_file}; "
                       "next time I will offer to go on from there.")
        if self.rules is None or not self.rules.conditions:
            if self.progress is None:
                self.robot("I haven't learned a way to win yet, so there is nothing to save.")
            return None
        path = self.settings.rules_path
        try:
            if self.saved_to is None and self.loaded is None and path.exists():
                backup = path.with_name(path.name + ".bak")
                backup.write_bytes(path.read_bytes())
            self.rules.save(path)
        except OSError as e:
            self.robot(f"I could not save to {path} ({e.strerror or e}); what I learned is still in my memory.")
            return None
        self.saved_to = path
        self.robot(f"I saved {ways_to_win(len(self.rules.conditions))} in {path}")
        return path
