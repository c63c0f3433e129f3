"""A half-learned way to win (or to lose), kept on disk so that stopping mid-questions loses nothing.

The rules file holds only confirmed conditions (the spec's format). While the
robot is still asking about a demonstration, the demonstration (the board it
read and the chips as they were dropped), whose way it shows and everything
the person said since live in a small side file next to it: each answer, each
"no" to the rule stated back, each board shown "somewhere else" (or that there
is none). The learner is deterministic, so replaying them brings it back to
the same question, and replaying the drops brings the board in the simulation
back as it was.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from c4drake.game.board import RED, YELLOW, Board, BoardError
from c4drake.game.storage import beside, write_json

from .words import Drop

FORMAT = "c4drake.progress/1"
SUFFIX = ".progress.json"
MAX_BYTES = 1 << 20
ANSWER, REJECTED, ELSEWHERE, NOWHERE = "answer", "rejected", "elsewhere", "nowhere"
KINDS = (ANSWER, REJECTED, ELSEWHERE, NOWHERE)


def progress_path(rules_path: Path) -> Path:
    """The notes beside a rules file (:func:`c4drake.game.storage.beside`)."""
    return beside(rules_path, SUFFIX)


@dataclass
class Answer:
    """One thing the person said: a question's answer (its board, top row first), a "no" to
    the rule stated back, a board shown somewhere else, or "there is no other place"."""

    board: list[str]
    player: int
    yes: bool
    kind: str = ANSWER


@dataclass
class Progress:
    demo: Board
    answers: list[Answer] = field(default_factory=list)
    drops: list[Drop] = field(default_factory=list)  # the demonstration's chips, in the order dropped
    player: int = YELLOW  # whose way the demonstration shows
    asks: str = "win"  # a way to win, or to lose

    @property
    def questions(self) -> int:
        return sum(a.kind == ANSWER for a in self.answers)

    def save(self, path: Path) -> None:
        """Atomic and checked (`c4drake.game.storage`): a failure keeps the previous file and names this one."""
        write_json(path, {"format": FORMAT, "demo": self.demo.to_text(), "player": self.player, "asks": self.asks,
                          "drops": [[drop.colour, drop.column] for drop in self.drops],
                          "answers": [{"board": a.board, "player": a.player, "yes": a.yes, "kind": a.kind}
                                      for a in self.answers]})

    @classmethod
    def read(cls, path: Path) -> Progress:
        """The notes in ``path``; ValueError saying why they cannot be read (OSError when the file cannot)."""
        if path.stat().st_size > MAX_BYTES:
            raise ValueError(f"more than {MAX_BYTES} bytes")
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
            if not isinstance(data, dict) or data.get("format") != FORMAT:
                raise ValueError(f"not a {FORMAT} file")
            answers = [Answer([str(row) for row in a["board"]], int(a["player"]), bool(a["yes"]),
                              str(a.get("kind", ANSWER))) for a in data["answers"]]
            if any(a.kind not in KINDS for a in answers):
                raise ValueError(f"a note of an unknown kind (kinds: {', '.join(KINDS)})")
            drops = [Drop(int(colour), int(column)) for colour, column in data.get("drops", [])]
            if any(drop.colour not in (YELLOW, RED) for drop in drops):
                raise ValueError("a drop of no colour")
            player, asks = int(data.get("player", YELLOW)), str(data.get("asks", "win"))
            if player not in (YELLOW, RED) or asks not in ("win", "loss"):
                raise ValueError(f"a way for player {player} to {asks!r} (1 or 2; 'win' or 'loss')")
            return cls(Board.from_text(data["demo"]), answers, drops, player, asks)
        except (UnicodeDecodeError, json.JSONDecodeError, RecursionError) as e:
            raise ValueError(f"not JSON ({type(e).__name__})") from None
        except (KeyError, TypeError, AttributeError) as e:
            raise ValueError(f"a part is missing or of the wrong kind ({type(e).__name__}: {e})") from None
        except BoardError as e:
            raise ValueError(f"the board: {e}") from None

    @classmethod
    def load(cls, path: Path) -> Progress | None:
        """The saved progress, or None when there is none or it cannot be read."""
        try:
            return cls.read(path)
        except (OSError, ValueError):
            return None


def forget(path: Path) -> bool:
    """Remove the notes; False when they could not be removed (a read-only folder): they stay, to be offered again."""
    try:
        path.unlink(missing_ok=True)
    except OSError:
        return False
    return True
