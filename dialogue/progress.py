"""A half-learned way to win (or to lose), kept on disk so that stopping mid-questions loses nothing.

The rules file holds only confirmed conditions (the spec's format). While the
robot is still asking about a demonstration, the demonstration, whose way it
shows and everything the person said since live in a small side file next to
it: each answer, each "no" to the rule stated back, each board shown "somewhere
else" (or that there is none). The learner is deterministic, so replaying them
brings it back to the same question.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from c4drake.game.board import RED, YELLOW, Board, BoardError

FORMAT = "c4drake.progress/1"


def progress_path(rules_path: Path) -> Path:
    return rules_path.with_name(rules_path.stem + ".progress.json")


ANSWER, REJECTED, ELSEWHERE, NOWHERE = "answer", "rejected", "elsewhere", "nowhere"
KINDS = (ANSWER, REJECTED, ELSEWHERE, NOWHERE)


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
    player: int = YELLOW  # whose way the demonstration shows
    asks: str = "win"  # a way to win, or to lose

    @property
    def questions(self) -> int:
        return sum(a.kind == ANSWER for a in self.answers)

    def save(self, path: Path) -> None:
        """Atomic, like `RuleSet.save`: a crash mid-write keeps the previous file."""
        data = {"format": FORMAT, "demo": self.demo.to_text(), "player": self.player, "asks": self.asks,
                "answers": [{"board": a.board, "player": a.player, "yes": a.yes, "kind": a.kind}
                            for a in self.answers]}
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text(json.dumps(data, indent=1) + "\n")
        tmp.replace(path)

    @classmethod
    def load(cls, path: Path) -> Progress | None:
        """The saved progress, or None when there is none or it cannot be read."""
        try:
            data = json.loads(path.read_text())
            if data.get("format") != FORMAT:
                return None
            answers = [Answer(list(a["board"]), int(a["player"]), bool(a["yes"]), str(a.get("kind", ANSWER)))
                       for a in data["answers"]]
            player, asks = int(data.get("player", YELLOW)), str(data.get("asks", "win"))
            if player not in (YELLOW, RED) or asks not in ("win", "loss") or any(a.kind not in KINDS for a in answers):
                return None
            return cls(Board.from_text(data["demo"]), answers, player, asks)
        except (OSError, ValueError, KeyError, TypeError, AttributeError, BoardError):
            return None


def forget(path: Path) -> None:
    path.unlink(missing_ok=True)
