"""What the robot learned from the games it lost, kept beside the game's rules file.

At `perfect` the robot proves, after a game it lost, which of its moves lost
it (:mod:`c4drake.search.memory`). That is kept in ``game.memory.json`` beside
``game.json`` once the game is saved, and read back when a game of the same
rules starts, so a person cannot win the same way again in another session.
A file that cannot be read is said and left as it is, never written over.
"""
from __future__ import annotations

from pathlib import Path

from c4drake.game.rules import RuleSet
from c4drake.game.storage import beside
from c4drake.game.words import plural
from c4drake.search.memory import SUFFIX, LossMemory

_NOTHING_THERE = (FileNotFoundError, NotADirectoryError)  # no such file, or no such folder to hold one


def memory_path(rules_path: Path) -> Path:
    return beside(rules_path, SUFFIX)


def recall(rules: RuleSet, rules_path: Path | None) -> tuple[LossMemory, str | None]:
    """The memory kept beside ``rules_path`` for ``rules`` (empty when there is none), and what to say of it."""
    if rules_path is None:
        return LossMemory(), None
    path = memory_path(rules_path)
    try:
        memory = LossMemory.read(path, rules)
    except _NOTHING_THERE:
        return LossMemory(), None
    except (OSError, ValueError) as e:
        return LossMemory(), (f"I cannot read what I learned from earlier games in {path} "
                              f"({_why(e)}), so I play without it.")
    if not memory:
        return memory, None
    return memory, f"I remember {plural(len(memory), 'losing move')} from earlier games of these rules."


def keep(memory: LossMemory, rules: RuleSet, rules_path: Path) -> str | None:
    """Write ``memory`` beside ``rules_path``, with whatever a file there holds for ``rules``
    already; the failure in one sentence, else None."""
    path = memory_path(rules_path)
    try:
        memory.update(LossMemory.read(path, rules))
    except _NOTHING_THERE:
        pass
    except (OSError, ValueError) as e:
        return f"I did not keep what I learned: {path} holds something I cannot read ({_why(e)}), so I leave it as it is."
    try:
        memory.save(path, rules)
    except OSError as e:
        return f"I could not keep what I learned from this game ({_why(e)})."
    return None


def _why(e: Exception) -> str:
    return str(e.strerror or e) if isinstance(e, OSError) else str(e)
