"""Choosing a game: the numbered list the robot offers at the start when it knows games already.

The list holds every saved game (`dialogue.library`) and every teaching that
stopped mid-questions; a number (or a game's name) picks one, 'new' starts
teaching a new game, and anything else gets the list again. Files that cannot
be read are named, with the reason, and left alone. Each public function here
is an action or a handler that the phase table (`dialogue.phases`) names.
"""
from __future__ import annotations

import time

from c4drake.game.rules import RuleSet
from c4drake.game.words import read_number

from .conversation import Conversation, Phase
from .library import SavedGame, Unfinished, fits_the_table
from .resume import resume_learning
from .words import NEW_WORDS, command, ways_to_win

CHOOSE = "Which game shall we play? Say its number, or 'new' to teach me a new game."


def ask_game(d: Conversation) -> None:
    """The saved games and unfinished teachings, numbered; the unreadable files, named."""
    assert d.library is not None
    games = d.library.games()
    notes, unreadable = d.library.unfinished(games)
    d.choices = [g for g in games if g.rules is not None] + notes
    if d.choices:
        d.robot("These are the games I know, and what we had not finished:")
        for i, choice in enumerate(d.choices, 1):
            d.say(f"  {i}. {describe(choice)}")
    for bad in [g for g in games if g.rules is None] + unreadable:
        d.robot(f"I cannot read {bad.path} ({bad.error}), so I leave that file as it is.")
    d.robot(CHOOSE if d.choices else "Say 'new' to teach me a new game.")


def describe(choice: SavedGame | Unfinished) -> str:
    """One line of the list: a game with its number of ways to win, or what an unfinished teaching was."""
    if isinstance(choice, SavedGame):
        assert choice.rules is not None
        return f"{choice.name} ({ways_to_win(len(choice.rules.conditions))})"
    answers = f"{choice.answered} question{'s' if choice.answered != 1 else ''} answered"
    if choice.game is not None:
        return f"go on teaching '{choice.game.name}' another way to win ({answers})"
    try:
        when = time.strftime("%d %B, %H:%M", time.localtime(choice.path.stat().st_mtime))
    except OSError:
        when = "before"
    return f"go on teaching the new game we started on {when} ({answers})"


def game_prompt(d: Conversation) -> str:
    return f"you (1-{len(d.choices)} or new)> " if d.choices else "you (new)> "


def on_game(d: Conversation, text: str) -> None:
    low = command(text)
    if low in NEW_WORDS:
        d.robot("Good: teach me a new game.")
        d.begin(Phase.PLAYERS)
        return
    n = read_number(low)
    if n is not None and 1 <= n <= len(d.choices):
        choice: SavedGame | Unfinished | None = d.choices[n - 1]
    else:
        choice = next((c for c in d.choices if isinstance(c, SavedGame) and c.name.casefold() == low), None)
    if choice is None:
        shown = text if len(text) <= 40 else text[:40] + "..."
        d.robot(f"I don't know '{shown}' here." if text else "Please choose one.")
        ask_game(d)
    elif isinstance(choice, SavedGame):
        play_saved(d, choice)
    else:
        go_on_teaching(d, choice)


def play_saved(d: Conversation, game: SavedGame) -> None:
    assert game.rules is not None
    why = fits_the_table(game.rules)
    if why is not None:
        d.robot(f"I cannot play '{game.name}' here: {why}.")
        ask_game(d)
        return
    _take(d, game)
    d.recite(game.rules, f"'{game.name}' ({game.path})")
    d.begin(Phase.LEVEL)


def go_on_teaching(d: Conversation, notes: Unfinished) -> None:
    """Back to the questions where they stopped (the answers replayed), for a saved game or a new one."""
    if notes.game is not None:
        assert notes.game.rules is not None
        why = fits_the_table(notes.game.rules)
        if why is not None:
            d.robot(f"I cannot teach '{notes.game.name}' here: {why}.")
            ask_game(d)
            return
        _take(d, notes.game)
        d.robot(f"Let's go on teaching '{notes.game.name}' another way to win.")
    else:
        d.new_notes = notes.path
        d.robot("Let's go on teaching the new game.")
    d.robot("Last time you showed me this board:")
    d.show_board(notes.progress.demo)
    resume_learning(d, notes.progress)


def _take(d: Conversation, game: SavedGame) -> None:
    """From now on the session's game is ``game`` (a copy: the library's stays as read), kept in its own file."""
    assert game.rules is not None
    d.rules = d.loaded = RuleSet.from_dict(game.rules.to_dict())
    d.rules_path = d.saved_to = game.path
    d.saved_text = game.rules.dumps() + "\n"
    d.game_name = game.name
