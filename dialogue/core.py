"""The conversation with the person, as a state machine free of terminal I/O.

`Dialogue` takes one line of the person's input at a time (`handle`), speaks
through a `say` callback, and tells the shell what to ask next (`prompt`,
`expects_yes_no`, `toolbar`). The prompt_toolkit shell (`dialogue.shell`),
the simulated-teacher demo (`dialogue.person`) and the tests all drive this
same class, so what the tests check is what a person gets.

What each phase asks and what each answer does is the phase table
(`dialogue.phases`); teaching and playing are `dialogue.teaching` and
`dialogue.playing`, choosing a saved game `dialogue.choice`. Here: the
start, the line dispatch (every line cleaned first, `dialogue.lines`),
'quit', 'help', 'save to', 'call it', Ctrl-C, end of input and faults.
"""
from __future__ import annotations

from c4drake.game.board import NAME, BoardError

from .conversation import Conversation, Phase
from .library import is_folder, occupied, writable
from .lines import MAX_LINE, clean, too_long
from .phases import PHASES, Step, ask_again, words_for
from .playing import stop_thinking
from .progress import Progress
from .words import HELP_WORDS, QUIT_WORDS, call_it, command, save_to, ways_to_win

COMMON_HELP = ("'help' shows this, 'quit' stops (I save first), 'save to FILE' saves somewhere else, "
               "'call it NAME' names the game, Ctrl-C asks to stop, Ctrl-D saves and ends.")


class Dialogue(Conversation):
    """The robot's side of the conversation; feed it lines, it speaks through ``say``."""

    @property
    def finished(self) -> bool:
        return self.phase is Phase.DONE

    def expects_yes_no(self) -> bool:
        step = PHASES.get(self.phase)
        return step is not None and step.yes_no

    def prompt(self) -> str:
        """The short prompt shown before the cursor (the question itself was said)."""
        step = PHASES.get(self.phase)
        if step is None:
            return "you> "
        return "you (y/n)> " if step.yes_no else words_for(self, step.prompt)

    def toolbar(self) -> str:
        parts = [f"phase: {self.phase.value}"]
        if self.phase is Phase.QUESTION and self.learner is not None:
            parts.append(f"question {self.asked} of {self.learner.budget}")
        parts.append(f"{ways_to_win(len(self.rules.conditions) if self.rules else 0)} known")
        if self.game and self.phase is Phase.MOVE:
            parts.append(f"you: {NAME[self.game.person]}, level {self.game.level}")
        parts.append(f"rules: {self.rules_path or 'not saved yet'}")
        return " | ".join(parts)

    def begin(self, phase: Phase) -> None:
        self.phase = phase
        PHASES[phase].pose(self)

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
            self.recite(self.loaded, self.rules_path)
            self.begin(Phase.LEVEL)
            return
        self._where_it_goes()
        self.robot("You can type 'help' at any time.")
        if self.library is not None:
            if self.settings.offer_games and self.library.has_any():
                self.begin(Phase.GAMES)
            else:
                self.begin(Phase.PLAYERS)
            return
        last = Progress.load(self.progress_file)
        if last is not None:
            self.progress = last
            self.begin(Phase.RESUME)
            return
        self.begin(Phase.PLAYERS)

    def _where_it_goes(self) -> None:
        """Where what is taught will be saved, and, when nothing can be saved there, that and where else."""
        if self.library is not None:
            folder = self.library.folder
            self.robot(f"I keep every game you teach me in {folder}")
        else:
            assert self.rules_path is not None
            folder = self.rules_path.parent
            self.robot(f"I will save what you teach me in {self.rules_path}")
            if is_folder(self.rules_path):
                self.robot(f"(But {self.rules_path} is a folder, so I cannot save there: "
                           "type 'save to FILE' at any time to choose another place.)")
                return
            if occupied(self.rules_path):
                self.robot("(That file exists already; I will not write over it: a new game goes in a new file "
                           "beside it, unless we go on with the one in it.)")
        why = writable(folder)
        if why is not None:
            self.robot(f"(But I cannot save in {folder}: {why}. Type 'save to FILE' at any time "
                       f"to choose another place, for example 'save to {self._elsewhere(folder / 'x')}'.)")

    # -- the input loop's entry points ---------------------------------------
    def handle(self, line: str) -> None:
        """One line (or one y/n key) from the person: any text, of any length, gets an answer."""
        if self.finished:
            return
        if too_long(line):
            self.robot(f"That is too long for me (more than {MAX_LINE} characters): please answer in a few words.")
            return
        text = clean(line)
        step = PHASES[self.phase]
        if not step.commands:
            step.take(self, text)
            return
        if command(text) in QUIT_WORDS:
            self._ask_quit()
            return
        if command(text) in HELP_WORDS:
            self._help(step)
            return
        place, name = save_to(text), call_it(text)
        if place is not None:
            self.save_elsewhere(place)
            return
        if name is not None:
            self.rename(name)
            return
        try:
            step.take(self, text)
        except BoardError as e:
            self.robot(f"I can't do that: {e}.")

    def interrupt(self) -> None:
        """Ctrl-C: save first, then ask whether to quit (a second Ctrl-C quits)."""
        if self.finished:  # a Ctrl-C after goodbye: nothing to ask any more
            return
        if self.phase is Phase.QUIT_ASK:
            self.finish("Goodbye.")
            return
        self._ask_quit()

    def stop_thinking(self) -> None:
        """The session ends: so does the robot's pondering (:func:`dialogue.playing.stop_thinking`)."""
        stop_thinking(self)

    def eof(self) -> None:
        """End of input (Ctrl-D or a closed pipe): save and say goodbye."""
        if self.finished:
            return
        self.save(offer=False)
        if self.unsaved():
            self.robot("Since I could not save it, what you taught me this time is lost when I stop.")
        self.finish("Goodbye.")

    def failure(self, error: Exception) -> None:
        """Something inside the robot failed: say so in one line, keep what was learned, go on."""
        self.robot(f"Something went wrong inside me ({type(error).__name__}: {error}).")
        if self.rules is not None and self.rules.conditions:
            self.save()
        try:
            ask_again(self)
        except Exception as again:  # the same fault twice: stop cleanly rather than loop
            self.robot(f"It failed again ({again}), so I have to stop.")
            self.exit_code = 1
            self.phase = Phase.DONE

    def _ask_quit(self) -> None:
        self.save(offer=False)
        if self.unsaved():
            self.robot("If we stop now, what you taught me is lost: answer n, then type 'save to FILE' "
                       f"to keep it, for example 'save to {self._elsewhere(self.rules_path or self.progress_file)}'.")
        self.paused = self.phase
        self.begin(Phase.QUIT_ASK)

    def _help(self, step: Step) -> None:
        if step.help is not None:
            self.robot(words_for(self, step.help))
        else:
            self.robot("Answer with y or n." if step.yes_no else "Answer the question above.")
        self.robot(COMMON_HELP)
