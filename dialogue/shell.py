"""The terminal side of the dialogue, on prompt_toolkit.

Why a `PromptSession` and not a full-screen `Application`: the conversation
is turn-taking, one line at a time, and the person should be able to scroll
back through the pictures and boards already shown. A PromptSession gives line
editing and history, a bottom toolbar (phase, question k of budget) and
per-prompt key bindings (single-key y/n) while leaving everything printed in
the terminal's own scrollback; a full-screen layout would hide it.
"""
from __future__ import annotations

import contextlib
import os
import signal
import threading
from collections.abc import Callable, Iterator

from prompt_toolkit import PromptSession
from prompt_toolkit.filters import Condition
from prompt_toolkit.formatted_text import ANSI
from prompt_toolkit.input import Input
from prompt_toolkit.key_binding import KeyBindings
from prompt_toolkit.output import ColorDepth, Output
from prompt_toolkit.shortcuts import print_formatted_text

from .core import Dialogue

BeforePrompt = Callable[[Dialogue], None]


def colour_depth() -> ColorDepth | None:
    """24-bit colour where the terminal says it has it (the pictures need it); else the default."""
    if os.environ.get("COLORTERM", "").lower() in ("truecolor", "24bit"):
        return ColorDepth.TRUE_COLOR
    return None


class Shell:
    """Runs a `Dialogue` on a terminal (or on pipe input and dummy output in tests)."""

    def __init__(self, input: Input | None = None, output: Output | None = None,
                 before_prompt: BeforePrompt | None = None) -> None:
        self.session: PromptSession[str] = PromptSession(input=input, output=output)
        self.depth = colour_depth()
        self.before_prompt = before_prompt
        self.dialogue: Dialogue | None = None
        self._answered_by_key: str | None = None

    def say(self, text: str) -> None:
        print_formatted_text(ANSI(text), output=self.session.output, color_depth=self.depth)

    def _bindings(self, dialogue: Dialogue) -> KeyBindings:
        kb = KeyBindings()
        yes_no_now = Condition(lambda: dialogue.expects_yes_no()
                               and not self.session.default_buffer.text)

        def answer(key: str) -> None:
            @kb.add(key, filter=yes_no_now)
            @kb.add(key.upper(), filter=yes_no_now)
            def _(event) -> None:  # type: ignore[no-untyped-def]
                self._answered_by_key = key
                event.current_buffer.insert_text(key)
                event.current_buffer.validate_and_handle()

        answer("y")
        answer("n")
        return kb

    def _leftover(self, line: str, previous_key: str | None) -> bool:
        """True for the tail of a 'yes'/'no' typed out after its first key already answered.

        Single-key y/n answers at once, so a person who types "yes" + Enter leaves
        "es" + Enter for the next prompt; that tail (or the bare Enter) is dropped
        instead of being answered as an unknown word.
        """
        if previous_key is None:
            return False
        rest = line.strip().lower()
        return rest == "" or any(w[0] == previous_key and w[1:] == rest
                                 for w in ("yes", "yeah", "yep", "no", "nope"))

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

        def request(signum: int, frame: object) -> None:
            if not asked:
                self.dialogue.robot("(Ctrl-C: let me finish this first, then I'll ask whether to stop.)")
            asked.append(True)

        previous = signal.signal(signal.SIGINT, request)
        try:
            yield asked
        finally:
            signal.signal(signal.SIGINT, previous)

    def run(self, dialogue: Dialogue) -> int:
        """Talk until the dialogue ends; Ctrl-C and EOF go to the dialogue, which saves."""
        self.dialogue = dialogue
        bindings = self._bindings(dialogue)
        dialogue.start()
        previous_key: str | None = None
        while not dialogue.finished:
            if self.before_prompt:
                self.before_prompt(dialogue)
            try:
                line = self.session.prompt(dialogue.prompt(), bottom_toolbar=dialogue.toolbar,
                                           key_bindings=bindings)
            except KeyboardInterrupt:
                self._answered_by_key = previous_key = None
                dialogue.interrupt()
                continue
            except EOFError:
                dialogue.eof()
                break
            by_key, self._answered_by_key = self._answered_by_key, None
            if self._leftover(line, previous_key):
                previous_key = None
                continue
            previous_key = by_key
            with self._finish_first() as asked:
                try:
                    dialogue.handle(line)
                except KeyboardInterrupt:  # only where Ctrl-C could not be deferred
                    dialogue.interrupt()
                    continue
                except Exception as e:  # a fault inside the robot must not lose what was taught
                    dialogue.failure(e)
            if asked and not dialogue.finished:
                dialogue.interrupt()
        return dialogue.exit_code
