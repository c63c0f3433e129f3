"""The conversation with the person, as a state machine free of terminal I/O.

`Dialogue` takes one line of the person's input at a time (`handle`), speaks
through a `say` callback, and tells the shell what to ask next (`prompt`,
`expects_yes_no`, `toolbar`). The prompt_toolkit shell (`dialogue.shell`),
the simulated-teacher demo (`dialogue.person`) and the tests all drive this
same class, so what the tests check is what a person gets.

The flow follows the paper (Ayub & Wagner 2020, sections 4.1-4.2): the two
pre-win questions, "Can you please show me a way to win?", the robot reading
the demonstration with its camera, yes/no questions about pictures of
hypothetical boards, the condition stated back, "Is there another way to
win?", then play.
"""
from __future__ import annotations

import enum
import random
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable

import numpy as np

from c4drake.game.board import NAME, RED, YELLOW, Board, BoardError, other
from c4drake.game.rules import Condition, RuleSet
from c4drake.game.words import article, line_name, number_word, read_number, unique_name
from c4drake.search.levels import read_level

from .body import Body
from .progress import Answer, Progress, forget, progress_path

Say = Callable[[str], None]

YES = {"y", "yes", "yeah", "yep", "yup", "sure", "ok", "okay", "of course", "right", "correct", "true"}
NO = {"n", "no", "nope", "nah", "not really", "wrong", "false"}
DONE_WORDS = {"done", "i am done", "i'm done", "im done", "finished", "that's it", "thats it"}
QUIT_WORDS = {"quit", "exit", "bye", "goodbye", "stop"}


class Phase(enum.Enum):
    PLAYERS = "players"
    TURNS = "turns"
    DEMONSTRATE = "show me a way to win"
    SEEN = "check what I saw"
    QUESTION = "questions"
    STATE_BACK = "check what I learned"
    ANOTHER = "another way to win?"
    PLAY_OFFER = "shall we play?"
    LEVEL = "choose a level"
    STARTER = "who starts"
    MOVE = "playing"
    AGAIN = "again?"
    RESUME = "go on from last time?"
    QUIT_ASK = "quit?"
    DONE = "goodbye"


YES_NO_PHASES = {Phase.RESUME, Phase.TURNS, Phase.SEEN, Phase.QUESTION, Phase.STATE_BACK, Phase.ANOTHER,
                 Phase.PLAY_OFFER, Phase.AGAIN, Phase.QUIT_ASK}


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


def yes_no(text: str) -> bool | None:
    """The person's yes or no, or None when the line is neither."""
    t = re.sub(r"[.!?]+$", "", text.strip().lower())
    if t in YES:
        return True
    if t in NO:
        return False
    return None


def condition_words(cond: Condition) -> str:
    """Words for a condition: the learner's description when it left one, else its name."""
    desc = cond.extra.get("description")
    return str(desc) if desc else f"the '{cond.name}' pattern"


def win_words(cond: Condition, player: int) -> str:
    """How ``player`` won, in a few words: "four red chips in a diagonal"."""
    own = [(dr, dc) for dr, dc, chip in cond.cells if chip == "own"]
    n_other = sum(1 for *_, chip in cond.cells if chip == "other")
    n_empty = sum(1 for *_, chip in cond.cells if chip == "empty")
    count = number_word(len(own))
    shape = line_name(own)
    if shape:
        words = f"{count} {NAME[player]} chips in {article(shape)}"
    else:
        words = f"{count} {NAME[player]} chips in the '{cond.name}' pattern"
    extras = []
    if n_other:
        extras.append(f"{number_word(n_other)} {NAME[other(player)]} chip{'s' if n_other > 1 else ''}")
    if n_empty:
        extras.append(f"{number_word(n_empty)} empty cell{'s' if n_empty > 1 else ''}")
    if extras:
        words += " with " + " and ".join(extras)
    if cond.anchors != "any":
        words += " where you showed me"
    return words


@dataclass
class Game:
    """One game being played: the logical board is the referee's record."""

    board: Board
    person: int
    robot: int
    level: str | int
    engine: Any
    moves: list[int] = field(default_factory=list)


class Dialogue:
    """The robot's side of the conversation; feed it lines, it speaks through ``say``."""

    def __init__(self, body: Body, settings: Settings, say: Say,
                 rules: RuleSet | None = None) -> None:
        self.body = body
        self.settings = settings
        self._say = say
        self.transcript: list[str] = []
        self.loaded = rules
        self.rules: RuleSet | None = rules
        self.phase = Phase.PLAYERS
        self.exit_code = 0
        self.saved_to: Path | None = None
        # teaching state
        self.drops: list[tuple[int, int]] = []
        self.demo_board = Board()
        self.seen: Board | None = None
        self.learner: Any = None
        self.question: Any = None
        self.asked = 0
        self.condition: Condition | None = None
        self.example: Board | None = None
        # play state
        self.level: str | int = settings.default_level if settings.default_level in ("paper", "perfect") \
            else int(settings.default_level)
        self.game: Game | None = None
        self.games_played = 0
        self._resume: Phase | None = None
        self.rng = random.Random(settings.seed)
        self._picture_count = 0
        self._last_picture: tuple[Path, np.ndarray] | None = None
        self.progress_file = progress_path(settings.rules_path)
        self.progress: Progress | None = None

    # -- speaking ------------------------------------------------------------
    def say(self, text: str) -> None:
        self.transcript.append(text)
        self._say(text)

    def robot(self, text: str) -> None:
        self.say(f"Baxter: {text}")

    @property
    def finished(self) -> bool:
        return self.phase is Phase.DONE

    def expects_yes_no(self) -> bool:
        return self.phase in YES_NO_PHASES

    def prompt(self) -> str:
        """The short prompt shown before the cursor (the question itself was said)."""
        if self.expects_yes_no():
            return "you (y/n)> "
        if self.phase is Phase.DEMONSTRATE:
            return "you (column, r column, undo, done)> "
        if self.phase is Phase.MOVE:
            return f"you (column 0-{self.rules.columns - 1 if self.rules else 6})> "
        return "you> "

    def toolbar(self) -> str:
        parts = [f"phase: {self.phase.value}"]
        if self.phase is Phase.QUESTION:
            parts.append(f"question {self.asked} of {self.settings.budget}")
        n = len(self.rules.conditions) if self.rules else 0
        parts.append(f"{n} way{'s' if n != 1 else ''} to win known")
        if self.game and self.phase is Phase.MOVE:
            parts.append(f"you: {NAME[self.game.person]}, level {self.game.level}")
        parts.append(f"rules: {self.settings.rules_path}")
        return " | ".join(parts)

    # -- start ---------------------------------------------------------------
    def start(self) -> None:
        if self.loaded is None:
            self.robot("Hello! I am Baxter. Teach me a game on this Connect Four board, and then we can play it.")
        else:
            self.robot("Hello! I am Baxter. Let's play a game on this Connect Four board.")
        url = self.body.meshcat_url
        if url:
            self.robot(f"You can watch me in your browser: {url}")
        if self.loaded is not None:
            n = len(self.loaded.conditions)
            self.robot(f"I know {n} way{'s' if n != 1 else ''} to win from {self.settings.rules_path}:")
            for c in self.loaded.conditions:
                self.say(f"  - {condition_words(c)}")
            self._ask_level()
            return
        self.robot(f"I will save what you teach me in {self.settings.rules_path}")
        if self.settings.rules_path.exists():
            self.robot(f"(That file exists already; I will keep the old one as "
                       f"{self.settings.rules_path.name}.bak when I first save.)")
        self.robot("You can type 'help' at any time.")
        last = Progress.load(self.progress_file)
        if last is not None:
            self.progress = last
            self._ask_resume()
            return
        self._ask_players()

    # -- going on from a session that stopped mid-questions ----------------------
    def _ask_resume(self) -> None:
        assert self.progress is not None
        self.phase = Phase.RESUME
        n = len(self.progress.answers)
        known = self._saved_rules()
        self.robot(f"Last time we stopped while I was learning a way to win from this board "
                   f"(you had answered {n} question{'s' if n != 1 else ''}):")
        self._show_board(self.progress.demo)
        if known is not None:
            self.robot(f"and you had taught me {len(known.conditions)} other way(s) to win before it.")
        self.robot("Shall we go on from there?")

    def _saved_rules(self) -> RuleSet | None:
        try:
            return RuleSet.load(self.settings.rules_path) if self.settings.rules_path.exists() else None
        except ValueError:
            return None

    def _on_resume(self, text: str) -> None:
        ans = yes_no(text)
        if ans is None:
            self.robot("Please answer y or n: shall we go on from where we stopped?")
            return
        progress, self.progress = self.progress, None
        forget(self.progress_file)
        if not ans or progress is None:
            self.robot("All right, we start afresh.")
            self._ask_players()
            return
        self.rules = self._saved_rules()
        self.saved_to = self.settings.rules_path if self.rules is not None else None  # the same file goes on
        self._resume_learning(progress)

    def _resume_learning(self, progress: Progress) -> None:
        """Replay the saved answers into a new learner (it is deterministic), then ask the next question."""
        demo = progress.demo
        self.demo_board, self.seen, self.drops = demo.copy(), demo.copy(), []
        if not self._make_learner(demo):
            return
        self.progress = Progress(demo.copy())
        for a in progress.answers:
            q = self.learner.next_question()
            if q is None or q.board.to_text() != a.board or q.player != a.player:
                self.robot("I could not replay your answers exactly, so let's do this way to win again.")
                self._start_demonstration()
                return
            self.learner.answer(q, a.yes)
            self.asked += 1
            self.progress.answers.append(a)
        self._keep_progress()
        self.robot(f"I remember your {len(progress.answers)} answer(s). Let's go on.")
        self._next_question()

    def _keep_progress(self) -> None:
        if self.progress is None:
            return
        try:
            self.progress.save(self.progress_file)
        except OSError as e:
            self.robot(f"(I could not keep my notes in {self.progress_file}: {e.strerror or e})")

    # -- the input loop's entry points ---------------------------------------
    def handle(self, line: str) -> None:
        """One line (or one y/n key) from the person."""
        text = line.strip()
        low = text.lower().rstrip(".!")
        if self.phase is Phase.DONE:
            return
        if self.phase is Phase.QUIT_ASK:
            self._on_quit_ask(text)
            return
        if low in QUIT_WORDS:
            self._ask_quit()
            return
        if low in ("help", "?", "h"):
            self._help()
            return
        handler = {
            Phase.PLAYERS: self._on_players, Phase.TURNS: self._on_turns,
            Phase.DEMONSTRATE: self._on_demonstrate, Phase.SEEN: self._on_seen,
            Phase.QUESTION: self._on_question, Phase.STATE_BACK: self._on_state_back,
            Phase.ANOTHER: self._on_another, Phase.PLAY_OFFER: self._on_play_offer,
            Phase.LEVEL: self._on_level, Phase.STARTER: self._on_starter,
            Phase.MOVE: self._on_move, Phase.AGAIN: self._on_again, Phase.RESUME: self._on_resume,
        }[self.phase]
        try:
            handler(text)
        except BoardError as e:
            self.robot(f"I can't do that: {e}.")

    def interrupt(self) -> None:
        """Ctrl-C: save first, then ask whether to quit (a second Ctrl-C quits)."""
        if self.phase is Phase.QUIT_ASK:
            self._finish("Goodbye.")
            return
        self._ask_quit()

    def eof(self) -> None:
        """End of input (Ctrl-D or a closed pipe): save and say goodbye."""
        self.save()
        self._finish("Goodbye.")

    def failure(self, error: Exception) -> None:
        """Something inside the robot failed: say so in one line, keep what was learned, go on."""
        self.robot(f"Something went wrong inside me ({type(error).__name__}: {error}).")
        if self.rules is not None and self.rules.conditions:
            self.save()
        try:
            self._reask()
        except Exception as again:  # the same fault twice: stop cleanly rather than loop
            self.robot(f"It failed again ({again}), so I have to stop.")
            self.exit_code = 1
            self.phase = Phase.DONE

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
        n = len(self.rules.conditions)
        self.robot(f"I saved {n} way{'s' if n != 1 else ''} to win in {path}")
        return path

    def _finish(self, words: str) -> None:
        self.robot(words)
        self.phase = Phase.DONE

    def _ask_quit(self) -> None:
        self.save()
        self._resume = self.phase
        self.phase = Phase.QUIT_ASK
        self.robot("Do you want to stop now?")

    def _on_quit_ask(self, text: str) -> None:
        ans = yes_no(text)
        if ans is None:
            self.robot("Please answer y (stop) or n (go on).")
            return
        if ans:
            self._finish("Goodbye.")
            return
        self.phase = self._resume or Phase.PLAYERS
        self.robot("Let's go on.")
        self._reask()

    def _reask(self) -> None:
        """Say again what the current phase is waiting for."""
        p = self.phase
        if p is Phase.PLAYERS:
            self.robot("How many players can play this game?")
        elif p is Phase.TURNS:
            self.robot("Is this a type of game in which players take alternative turns?")
        elif p is Phase.DEMONSTRATE:
            self._show_demo_board()
            self.robot("Can you please show me a way to win? Say 'done' when you are done.")
        elif p is Phase.SEEN:
            self._show_board(self.seen or self.demo_board)
            self.robot("Is that what is on the board?")
        elif p is Phase.QUESTION:
            self._show_question(self.question, again=True)
        elif p is Phase.STATE_BACK:
            self._state_back()
        elif p is Phase.ANOTHER:
            self.robot("Is there another way to win?")
        elif p is Phase.PLAY_OFFER:
            self.robot("Shall we play?")
        elif p is Phase.LEVEL:
            self._ask_level()
        elif p is Phase.STARTER:
            self._ask_starter()
        elif p is Phase.MOVE and self.game:
            self._show_board(self.game.board)
            if self._robots_turn():
                self._robot_turn()
            else:
                self.robot(f"Your move: which column? (you play {NAME[self.game.person]})")
        elif p is Phase.AGAIN:
            self.robot("Again?")
        elif p is Phase.RESUME:
            self._ask_resume()

    def _help(self) -> None:
        common = "'help' shows this, 'quit' stops (I save first), Ctrl-C asks to stop, Ctrl-D saves and ends."
        p = self.phase
        if p is Phase.DEMONSTRATE:
            self.robot(f"Drop chips to show me a won position: '3' drops a yellow chip in column 3 "
                       f"(columns 0-{self.demo_board.columns - 1}, left to right as you see the board), "
                       "'r 2' drops a red chip in column 2, 'undo' takes the last chip back, "
                       "'clear' empties the board, 'show' shows it, 'done' (or 'I am done') when you are done.")
        elif p is Phase.MOVE:
            self.robot("Type a column number to drop your chip there; 'show' shows the board; "
                       "'resign' gives up this game.")
        elif p is Phase.PLAYERS:
            self.robot("Tell me how many people play this game, as a number (e.g. 2).")
        elif p is Phase.LEVEL:
            self.robot("Levels: 1 (gentle) to 5 (strong), 'paper' (the paper's depth-2 search), "
                       "'perfect' (as strong as I can). Just Enter keeps the level shown.")
        elif p is Phase.STARTER:
            self.robot("Say 'me' if you want to start, 'you' if I should start. Whoever starts plays yellow.")
        elif p is Phase.QUESTION:
            self.robot("Look at the picture and answer y if it is a win for that colour, n if not "
                       "(one key is enough).")
        else:
            self.robot("Answer with y or n." if self.expects_yes_no() else "Answer the question above.")
        self.robot(common)

    # -- pre-win questions ------------------------------------------------------
    def _ask_players(self) -> None:
        self.phase = Phase.PLAYERS
        self.robot("How many players can play this game?")

    def _on_players(self, text: str) -> None:
        t = text.lower().strip().rstrip(".")
        n = read_number(re.sub(r"\s*players?$", "", t))
        if n is None:
            self.robot("Please tell me a number, like 2." if t else
                       "I didn't hear a number: how many players can play this game?")
            return
        if n != 2:
            self.robot("I can only play two-player turn-taking games on this board for now. "
                       "How many players can play this game?")
            return
        self.phase = Phase.TURNS
        self.robot("Is this a type of game in which players take alternative turns?")

    def _on_turns(self, text: str) -> None:
        ans = yes_no(text)
        if ans is None:
            self.robot("Please answer y or n: do players take alternative turns?")
            return
        if not ans:
            self.robot("I can only play two-player turn-taking games on this board for now. "
                       "Is this a type of game in which players take alternative turns?")
            return
        self.robot("Good: two players, taking turns. Yellow moves first.")
        self._start_demonstration()

    # -- demonstration ----------------------------------------------------------
    def _start_demonstration(self) -> None:
        self.phase = Phase.DEMONSTRATE
        self.progress = None
        forget(self.progress_file)
        rows, cols = (self.rules.rows, self.rules.columns) if self.rules else (6, 7)
        self.demo_board = Board(rows, cols)
        self.drops = []
        self.seen = None
        self.body.clear_board()
        self.robot("Can you please show me a way to win?")
        self.robot(f"Drop chips: '3' drops a yellow chip in column 3, 'r 3' a red one; "
                   f"columns are 0 to {cols - 1} from your left. 'undo', 'clear', 'show', 'help'; "
                   "say 'done' (or 'I am done') when you are done.")

    def _on_demonstrate(self, text: str) -> None:
        low = text.lower().rstrip(".!")
        if not low:
            self.robot("Type a column number to drop a yellow chip ('r 2' for red), or 'done'.")
            return
        if low in DONE_WORDS:
            self._demonstration_done()
            return
        if low == "show":
            if self.settings.pictures:
                self._show_picture(None, "board", self.demo_board)
            else:
                self._show_demo_board()
            return
        if low == "clear":
            self.body.clear_board()
            self.demo_board = Board(self.demo_board.rows, self.demo_board.columns)
            self.drops = []
            self.robot("I emptied the board.")
            return
        if low == "undo":
            self._undo_drop()
            return
        drop = parse_drop(low)
        if drop is None:
            self.robot(f"I don't understand '{text}'. Type a column (e.g. 3), 'r 3' for red, "
                       "'undo', 'clear', 'show' or 'done'.")
            return
        colour, column = drop
        if not self._column_ok(self.demo_board, column):
            return
        landed = self._person_drop(column, colour)
        if landed is None:
            return
        row = self.demo_board.drop(landed, colour)
        self.drops.append((landed, colour))
        self.say(board_text(self.demo_board, [(row, landed)]))
        self.robot(f"A {NAME[colour]} chip fell into column {landed}.")

    def _person_drop(self, column: int, colour: int) -> int | None:
        """Drop the person's chip in the simulation; the column it settled in, None if it missed."""
        cell = self.body.person_drop(column, colour)
        if cell is None:
            self.robot(f"That chip did not land in the board (column {column}); please try again.")
            return None
        if cell[1] != column:
            self.robot(f"The chip bounced into column {cell[1]} instead of {column}.")
        return int(cell[1])

    def _column_ok(self, board: Board, column: int) -> bool:
        if not 0 <= column < board.columns:
            self.robot(f"Column {column} is off the board: columns are 0 to {board.columns - 1}.")
            return False
        if not board.can_drop(column):
            self.robot(f"Column {column} is full; pick another one.")
            return False
        return True

    def _undo_drop(self) -> None:
        if not self.drops:
            self.robot("There is nothing to undo: the board is empty.")
            return
        column, colour = self.drops.pop()
        # The simulation has no "lift a chip out": empty the board and drop the rest again.
        self.body.clear_board()
        self.demo_board = Board(self.demo_board.rows, self.demo_board.columns)
        for c, p in self.drops:
            self.body.person_drop(c, p)
            self.demo_board.drop(c, p)
        self.say(board_text(self.demo_board))
        self.robot(f"I took back the {NAME[colour]} chip in column {column}.")

    def _show_demo_board(self) -> None:
        self.say(board_text(self.demo_board))

    def _show_board(self, board: Board) -> None:
        self.say(board_text(board))

    def _demonstration_done(self) -> None:
        if not self.drops:
            self.robot("The board is empty: please drop some chips to show me a way to win.")
            return
        self.robot("Let me look at the board with my camera...")
        seen = self._look()
        if seen is None:
            self.robot("I could not read the board, so I will go by the chips you typed.")
            seen = self.demo_board.copy()
        self.seen = seen
        self.robot("This is what I see, as you see it:")
        self._show_board(seen)
        if seen != self.demo_board:
            self.robot("That is not what I expected from the chips you typed.")
        self.phase = Phase.SEEN
        self.robot("Is that what is on the board?")

    def _look(self) -> Board | None:
        """The board as the robot's camera reads it; the reason is said when unsure."""
        result = self.body.look()
        if not result.confident:
            self.robot(f"I am not sure about what I see: {result.reason or 'no reason given'}.")
        return result.board

    def _on_seen(self, text: str) -> None:
        ans = yes_no(text)
        if ans is None:
            self.robot("Please answer y or n: is that what is on the board?")
            return
        if not ans:
            if self.seen != self.demo_board:
                self.robot("Then my camera got it wrong. I will use the chips you typed instead:")
                self.seen = self.demo_board.copy()
                self._show_board(self.seen)
                self.robot("Is that right?")
                return
            self.phase = Phase.DEMONSTRATE
            self.robot("Please fix the board ('undo', 'clear', or drop more chips) and say 'done' again.")
            return
        self._start_learning(self.seen)

    # -- questions ------------------------------------------------------------
    def _make_learner(self, demo: Board) -> bool:
        from c4drake.learn.learner import ConditionLearner

        known = self.rules if self.rules and self.rules.conditions else None
        try:
            self.learner = ConditionLearner(demo, known=known, budget=self.settings.budget)
        except ValueError as e:
            self.phase = Phase.DEMONSTRATE
            self.robot(f"I can't learn from that board: {e}")
            self.robot("Please change it ('undo', 'clear', drops) and say 'done' again.")
            return False
        self.asked = 0
        return True

    def _start_learning(self, demo: Board) -> None:
        if not self._make_learner(demo):
            return
        self.progress = Progress(demo.copy())
        self._keep_progress()
        self.robot("Thank you. Now I will ask you some questions about other boards.")
        self._next_question()

    def _next_question(self) -> None:
        q = self.learner.next_question()
        if q is None:
            self._state_back()
            return
        self.question = q
        self.asked += 1
        self.phase = Phase.QUESTION
        self._show_question(q)

    def _show_question(self, q: Any, again: bool = False) -> None:
        if self.settings.pictures:
            self._show_picture(q.board, f"question-{self.asked:02d}", q.board, reuse=again)
        else:
            self._show_board(q.board)
        change = q.change
        if change and not again:
            self.robot(f"Question {self.asked}: {change}.".replace("..", "."))
        self.robot(q.text)

    def _picture(self, board: Board | None, stem: str) -> tuple[Path, np.ndarray]:
        """Render the person's view of ``board`` with Drake and save it as a PNG."""
        import cv2

        image = self.body.person_picture(board)
        folder = self.settings.pictures_dir or self.settings.rules_path.parent / "pictures"
        folder.mkdir(parents=True, exist_ok=True)
        self._picture_count += 1
        path = folder / f"{self._picture_count:03d}-{stem}.png"
        cv2.imwrite(str(path), cv2.cvtColor(np.ascontiguousarray(image), cv2.COLOR_RGB2BGR))
        return path, image

    def _show_picture(self, board: Board | None, stem: str, beside_it: Board, reuse: bool = False) -> None:
        """The person's view (Drake render) as half-blocks, the board in letters beside it, the PNG path."""
        if not (reuse and self._last_picture and self._last_picture[0].name.endswith(f"{stem}.png")):
            self._last_picture = self._picture(board, stem)
        path, image = self._last_picture
        self.say(side_by_side(self._halfblocks(image), board_text(beside_it), self.settings.picture_width))
        self.robot(f"(picture saved to {path})")

    def _halfblocks(self, image: np.ndarray) -> str:
        from c4drake.perceive.render import to_halfblocks

        return to_halfblocks(image, self.settings.picture_width)

    def _on_question(self, text: str) -> None:
        ans = yes_no(text)
        if ans is None:
            self.robot(f"Please answer y or n: {self.question.text}")
            return
        self.learner.answer(self.question, ans)
        if self.progress is not None:
            self.progress.answers.append(Answer(self.question.board.to_text(), self.question.player, ans))
            self._keep_progress()
        self._next_question()

    def _state_back(self) -> None:
        self.condition = self.learner.result()
        self.phase = Phase.STATE_BACK
        self.robot(f"I think I've got it: {self.learner.describe()}")
        example = self.example = self.learner.example_board()
        self.robot("For example, this would be a win:")
        if self.settings.pictures:
            self._show_picture(example, "example", example)
        else:
            self._show_board(example)
        unsure = list(self.learner.unconfirmed() or [])
        if unsure:
            self.robot("I ran out of questions before I could check: " + "; ".join(map(str, unsure)) + ".")
        self.robot("Is that right?")

    def _on_state_back(self, text: str) -> None:
        ans = yes_no(text)
        if ans is None:
            self.robot("Please answer y or n: is that the way to win you showed me?")
            return
        if not ans:
            self.robot("Sorry, I got it wrong. Let's try that one again.")
            self._start_demonstration()
            return
        cond = self.condition
        assert cond is not None
        if "description" not in cond.extra:
            cond.extra["description"] = self.learner.describe()
        base = self.rules or RuleSet([], self.demo_board.rows, self.demo_board.columns)
        cond.name = unique_name(cond.name, {c.name for c in base.conditions})
        self.rules = RuleSet([*base.conditions, cond], base.rows, base.columns, base.extra)
        if self.save() is not None:
            self.progress = None
            forget(self.progress_file)
        self.phase = Phase.ANOTHER
        self.robot("Is there another way to win?")

    def _on_another(self, text: str) -> None:
        ans = yes_no(text)
        if ans is None:
            self.robot("Please answer y or n: is there another way to win?")
            return
        if ans:
            self._start_demonstration()
            return
        self.phase = Phase.PLAY_OFFER
        self.robot("Shall we play?")

    # -- play -----------------------------------------------------------------
    def _on_play_offer(self, text: str) -> None:
        ans = yes_no(text)
        if ans is None:
            self.robot("Please answer y or n: shall we play?")
            return
        if not ans:
            self._finish("All right. Thank you for teaching me! Goodbye.")
            return
        self._ask_level()

    def _ask_level(self) -> None:
        if self.rules is None or not self.rules.conditions:
            self.robot("I don't know any way to win yet, so we can't play.")
            self._start_demonstration()
            return
        self.phase = Phase.LEVEL
        self.robot(f"Which level shall I play: 1 (gentle) to 5 (strong), 'paper' or 'perfect'? "
                   f"Enter keeps level {self.level}.")

    def _on_level(self, text: str) -> None:
        if text:
            level = read_level(text)
            if level is None:
                self.robot(f"'{text}' is not a level: say 1, 2, 3, 4, 5, 'paper' or 'perfect'.")
                return
            self.level = level
        self.robot(f"I will play at level {self.level}.")
        self._ask_starter()

    def _ask_starter(self) -> None:
        self.phase = Phase.STARTER
        self.robot("Who starts: you or me? Whoever starts plays yellow. (say 'me' or 'you')")

    def _on_starter(self, text: str) -> None:
        t = text.lower().strip().rstrip(".!")
        if t in ("me", "i", "i do", "i start", "person", "human", "i'll start", "me first"):
            person = YELLOW
        elif t in ("you", "you do", "you start", "robot", "baxter", "you first"):
            person = RED
        else:
            self.robot("Please say 'me' (you start) or 'you' (I start)." if t else
                       "Who starts? Say 'me' or 'you'.")
            return
        self._start_game(person)

    def _start_game(self, person: int) -> None:
        from c4drake.search.engine import Engine

        assert self.rules is not None
        self.body.clear_board()
        self.game = Game(self.rules.new_board(), person, other(person), self.level, Engine(self.rules))
        self.phase = Phase.MOVE
        self.robot(f"You play {NAME[person]}, I play {NAME[other(person)]}. The board is empty.")
        if person == YELLOW:
            self.robot("Your move: which column?")
        else:
            self._robot_turn()

    def _on_move(self, text: str) -> None:
        g = self.game
        assert g is not None
        low = text.lower()
        if not low:
            self.robot(f"Type a column number, 0 to {g.board.columns - 1}.")
            return
        if low == "show":
            self._show_board(g.board)
            return
        if low in ("resign", "give up", "i give up"):
            self.robot("You gave up this game, so I win.")
            self._game_over()
            return
        if low == "undo":
            self.robot("No take-backs in a game, sorry.")
            return
        drop = parse_drop(low)
        if drop is None:
            self.robot(f"I don't understand '{text}'. Type a column number, 0 to {g.board.columns - 1}.")
            return
        column = drop[1]
        if not self._column_ok(g.board, column):
            return
        landed = self._person_drop(column, g.person)
        if landed is None:
            return
        g.board.drop(landed, g.person)
        g.moves.append(landed)
        self._after_move(f"You dropped a {NAME[g.person]} chip in column {landed}.")
        if self.phase is Phase.MOVE:
            self._robot_turn()

    def _robots_turn(self) -> bool:
        """Whose turn it is, from the moves made (yellow started); True after an interrupted robot move."""
        g = self.game
        assert g is not None
        yellow_to_move = len(g.moves) % 2 == 0
        return yellow_to_move == (g.robot == YELLOW)

    def _robot_turn(self) -> None:
        g = self.game
        assert g is not None
        choice = g.engine.choose(g.board, g.robot, level=g.level, time_limit=self.settings.time_limit,
                                 rng=self.rng)
        column = int(choice.column)
        reason = choice.reason
        if reason:
            self.robot(f"{reason[0].upper()}{reason[1:]}.".replace("..", "."))
        self.robot(f"I'll drop my {NAME[g.robot]} chip in column {column}. (my arm is moving)")
        report = self.body.robot_move(column, g.robot)
        landed = report.landed_column
        seen = report.seen_board
        if not report.ok:
            self.robot(f"Oops: {report.message or 'my move did not go as planned'}.")
            if landed is None or not g.board.can_drop(landed):
                # The arm could not get a chip into the board: the person helps, in the simulation too.
                self.robot(f"(you drop my {NAME[g.robot]} chip into column {column} for me)")
                cell = self.body.person_drop(column, g.robot)
                landed = int(cell[1]) if cell is not None else column
                seen = None
        g.board.drop(landed, g.robot)
        g.moves.append(landed)
        self._after_move(f"My chip is in column {landed}.", seen=seen)
        if self.phase is Phase.MOVE:
            self.robot("Your move: which column?")

    def _after_move(self, words: str, seen: Board | None = None) -> None:
        """Read the board with the camera, show it, and announce the end if the move decided it."""
        g = self.game
        assert g is not None and self.rules is not None
        self.robot(words)
        if seen is None:
            seen = self._look()
        if seen is None or seen == g.board:
            self.robot("The board, as my camera reads it:" if seen is not None else "The board:")
            self.say(board_text(g.board, [g.board.history[-1]]))
        else:
            self.robot("My camera sees something different from the moves we made:")
            self._show_board(seen)
            self.robot("I'll go by the moves we made:")
            self.say(board_text(g.board, [g.board.history[-1]]))
        outcome = self.rules.outcome_after_move(g.board)
        if outcome is None:
            return
        if outcome == 0:
            self.robot("The board is full: it's a draw.")
        else:
            cond = self.rules.winning_condition(g.board, outcome)
            how = win_words(cond, outcome) if cond else "a way to win"
            who = "I win" if outcome == g.robot else "You win"
            self.robot(f"{who}: {how}.")
        self._game_over()

    def _game_over(self) -> None:
        self.games_played += 1
        self.phase = Phase.AGAIN
        self.robot("Again?")

    def _on_again(self, text: str) -> None:
        ans = yes_no(text)
        if ans is None:
            self.robot("Please answer y or n: shall we play again?")
            return
        if ans:
            self._ask_level()
            return
        self._finish("Thank you for playing with me! Goodbye.")


_LETTER = {"Y": "\x1b[1;93mY\x1b[0m", "R": "\x1b[1;91mR\x1b[0m",
           "y": "\x1b[1;4;93mY\x1b[0m", "r": "\x1b[1;4;91mR\x1b[0m", "·": "\x1b[2m·\x1b[0m"}


def board_text(board: Board, highlight: Iterable[tuple[int, int]] = ()) -> str:
    """The board as coloured letters (Y yellow, R red, the last chip underlined).

    Letters rather than coloured dots, so the board still reads on a terminal
    without colour (or for a person who cannot tell yellow from red)."""
    lines = board.pretty(colour=False, highlight=highlight).splitlines()
    body = ["".join(_LETTER.get(ch, ch) for ch in line) for line in lines[:-2]]
    return "\n".join(body + lines[-2:])


def side_by_side(left: str, right: str, left_width: int, gap: int = 3) -> str:
    """Two blocks of terminal text next to each other, ``right`` centred on ``left``'s height."""
    a, b = left.splitlines(), right.splitlines()
    top = max(0, (len(a) - len(b)) // 2)
    b = [""] * top + b
    a = a + [" " * left_width] * (len(b) - len(a))
    return "\n".join(la + " " * gap + (b[i] if i < len(b) else "") for i, la in enumerate(a))


def parse_drop(text: str) -> tuple[int, int] | None:
    """'3' -> (yellow, 3); 'r 3' / 'red 3' / 'y 3' -> (colour, 3); else None."""
    m = re.fullmatch(r"\s*(?:(y|yellow|r|red)\s*)?(-?\d+)\s*", text.lower())
    if not m:
        return None
    colour = RED if m.group(1) in ("r", "red") else YELLOW
    return colour, int(m.group(2))
