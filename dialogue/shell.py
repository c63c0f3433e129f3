"""The terminal side of the dialogue: prompt_toolkit on a terminal, plain lines from a pipe or a file.

Why a `PromptSession` and not a full-screen `Application`: the conversation
is turn-taking, one line at a time, and the person should be able to scroll
back through the pictures and boards already shown. A PromptSession gives line
editing and history, a bottom toolbar (phase, question k of budget) and
per-prompt key bindings (single-key y/n) while leaving everything printed in
the terminal's own scrollback; a full-screen layout would hide it.

Input that is no terminal (``c4drake < answers.txt``, a pipe) is read line by
line without prompt_toolkit (`LineShell`): each prompt printed once, each line
echoed after it, so the output reads as the session went. Colour codes go
only to a terminal, never when NO_COLOR is set (`dialogue.text`).
"""
from __future__ import annotations

import contextlib
import os
import signal
import sys
import threading
from collections.abc import Callable, Iterator
from typing import BinaryIO, TextIO

from prompt_toolkit import PromptSession
from prompt_toolkit.buffer import Buffer
from prompt_toolkit.filters import Condition
from prompt_toolkit.formatted_text import ANSI
from prompt_toolkit.input import Input
from prompt_toolkit.key_binding import KeyBindings
from prompt_toolkit.keys import Keys
from prompt_toolkit.output import ColorDepth, Output
from prompt_toolkit.shortcuts import print_formatted_text

from .core import Dialogue
from .lines import MAX_LINE, LineReader, clean
from .text import plain, wants_colour
from .words import yes_no

BeforePrompt = Callable[[Dialogue], None]
KEY_WAIT = 0.25  # seconds a lone 'y' or 'n' waits for more of a word ('yes', 'nah') before it answers


def colour_depth() -> ColorDepth | None:
    """24-bit colour where the terminal says it has it (the pictures need it); else the default."""
    if os.environ.get("COLORTERM", "").lower() in ("truecolor", "24bit"):
        return ColorDepth.TRUE_COLOR
    return None


class Loop:
    """The input loop both shells share: Ctrl-C and end of input go to the dialogue, which saves."""

    colour = True

    def __init__(self, before_prompt: BeforePrompt | None = None) -> None:
        self.before_prompt = before_prompt
        self.dialogue: Dialogue | None = None

    def say(self, text: str) -> None:
        raise NotImplementedError

    def read(self, dialogue: Dialogue) -> str:
        """The person's next line; EOFError at the end of input, KeyboardInterrupt for Ctrl-C."""
        raise NotImplementedError

    @contextlib.contextmanager
    def _finish_first(self) -> Iterator[list[bool]]:
        """Defer Ctrl-C while the robot acts: the arm finishes its move, then the robot asks.

        An interrupt in the middle of a Drake simulation step leaves the
        simulator unusable, which would lose the game (and the person's trust).
        """
        asked: list[bool] = []
        if self.dialogue is None or threading.current_thread() is not threading.main_thread():
            yield asked
            return
        dialogue = self.dialogue

        def request(signum: int, frame: object) -> None:
            if not asked:
                dialogue.robot("(Ctrl-C: let me finish this first, then I'll ask whether to stop.)")
            asked.append(True)

        previous = signal.signal(signal.SIGINT, request)
        try:
            yield asked
        finally:
            signal.signal(signal.SIGINT, previous)

    def run(self, dialogue: Dialogue) -> int:
        """Talk until the dialogue ends."""
        self.dialogue = dialogue
        with self._finish_first() as asked:
            try:
                dialogue.start()
            except Exception as e:  # the greeting must not lose the session either
                dialogue.failure(e)
        while not dialogue.finished:
            if asked and not dialogue.finished:
                asked = []
                dialogue.interrupt()
                continue
            if self.before_prompt:
                self.before_prompt(dialogue)
            try:
                line = self.read(dialogue)
            except KeyboardInterrupt:
                dialogue.interrupt()
                continue
            except EOFError:
                dialogue.eof()
                break
            with self._finish_first() as asked:
                try:
                    dialogue.handle(line)
                except KeyboardInterrupt:  # only where Ctrl-C could not be deferred
                    dialogue.interrupt()
                except Exception as e:  # a fault inside the robot must not lose what was taught
                    dialogue.failure(e)
        dialogue.stop_thinking()
        return dialogue.exit_code


class Shell(Loop):
    """Runs a `Dialogue` on a terminal (or on pipe input and dummy output in tests), with prompt_toolkit."""

    def __init__(self, input: Input | None = None, output: Output | None = None,
                 before_prompt: BeforePrompt | None = None) -> None:
        super().__init__(before_prompt)
        self.session: PromptSession[str] = PromptSession(input=input, output=output)
        self.session.app.timeoutlen = KEY_WAIT
        self.session.default_buffer.on_text_changed += _cut_to_length
        self.colour = not os.environ.get("NO_COLOR")
        self.depth = colour_depth() if self.colour else ColorDepth.MONOCHROME
        self._bindings: KeyBindings | None = None
        self._answered_by_key: str | None = None
        self._previous_key: str | None = None

    def say(self, text: str) -> None:
        print_formatted_text(ANSI(text if self.colour else plain(text)), output=self.session.output,
                             color_depth=self.depth)

    def _key_bindings(self, dialogue: Dialogue) -> KeyBindings:
        """A lone y or n answers a yes/no question at once; followed by more letters it is a word, read whole."""
        kb = KeyBindings()
        yes_no_now = Condition(lambda: dialogue.expects_yes_no() and not self.session.default_buffer.text)

        def by_key(event, key: str) -> None:  # type: ignore[no-untyped-def]
            self._answered_by_key = key
            event.current_buffer.insert_text(key)
            event.current_buffer.validate_and_handle()

        def answer(key: str) -> None:
            for k in (key, key.upper()):
                @kb.add(k, filter=yes_no_now)
                def _alone(event) -> None:  # type: ignore[no-untyped-def]
                    by_key(event, key)

                @kb.add(k, Keys.Any, filter=yes_no_now)
                def _word(event) -> None:  # type: ignore[no-untyped-def]
                    first, second = event.key_sequence
                    if second.key in (Keys.ControlM, Keys.ControlJ):
                        by_key(event, key)
                        return
                    event.current_buffer.insert_text(first.data)
                    event.app.key_processor.feed(second, first=True)

        answer("y")
        answer("n")
        return kb

    def _leftover(self, line: str, previous_key: str | None) -> bool:
        """True for the rest of a word typed slowly after its first key already answered ('es' of 'yes').

        A lone key waits `KEY_WAIT` for more of a word; a person slower than that
        leaves the rest (or a bare Enter) for the next prompt, where it is dropped
        instead of being answered as an unknown word."""
        if previous_key is None:
            return False
        rest = line.strip()
        return rest == "" or yes_no(previous_key + rest) is not None

    def read(self, dialogue: Dialogue) -> str:
        if self._bindings is None:
            self._bindings = self._key_bindings(dialogue)
        while True:
            try:
                line = self.session.prompt(dialogue.prompt(), bottom_toolbar=dialogue.toolbar,
                                           key_bindings=self._bindings)
            except (KeyboardInterrupt, EOFError):
                self._answered_by_key = self._previous_key = None
                raise
            by_key, self._answered_by_key = self._answered_by_key, None
            if self._leftover(line, self._previous_key):
                self._previous_key = None
                if self.before_prompt:
                    self.before_prompt(dialogue)
                continue
            self._previous_key = by_key
            return line


def _cut_to_length(buffer: Buffer) -> None:
    """Keep a line being typed or pasted short enough to show and read at once (the dialogue refuses it)."""
    if len(buffer.text) > MAX_LINE + 1:
        buffer.text = buffer.text[:MAX_LINE + 1]


class LineShell(Loop):
    """Runs a `Dialogue` on lines from a pipe or a file: each prompt once, each line echoed after it."""

    def __init__(self, stdin: BinaryIO, stdout: TextIO, echo: bool = True,
                 before_prompt: BeforePrompt | None = None) -> None:
        super().__init__(before_prompt)
        self.reader = LineReader(stdin)
        self.out = stdout
        self.echo = echo
        self.colour = wants_colour(stdout)

    def say(self, text: str) -> None:
        self.out.write((text if self.colour else plain(text)) + "\n")
        self.out.flush()

    def read(self, dialogue: Dialogue) -> str:
        self.out.write(dialogue.prompt())
        self.out.flush()
        try:
            line = self.reader.read()
        except EOFError:
            self.out.write("\n")
            raise
        if self.echo:  # as the dialogue reads it: no escape codes from the input reach the output
            shown = clean(line)
            self.out.write((shown if len(shown) <= 200 else shown[:200] + "...") + "\n")
        self.out.flush()
        return line


def terminal_shell() -> Loop:
    """prompt_toolkit when both ends are a terminal; else plain lines (a pipe, a redirected file)."""
    if sys.stdin.isatty() and sys.stdout.isatty():
        return Shell()
    return LineShell(sys.stdin.buffer, sys.stdout, echo=not sys.stdin.isatty())
