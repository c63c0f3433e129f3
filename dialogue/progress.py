"""A half-learned way to win, kept on disk so that stopping mid-questions loses nothing.

The rules file holds only confirmed conditions (the spec's format). While the
robot is still asking about a demonstration, the demonstration and every
answer so far live in a small side file next to it; the learner is
deterministic, so replaying the answers brings it back to the same question.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from c4drake.game.board import Board, BoardError

FORMAT = "c4drake.progress/1"


def progress_path(rules_path: Path) -> Path:
    return rules_path.with_name(rules_path.stem + ".progress.json")


@dataclass
class Answer:
    board: list[str]  # the question's board text (top row first)
    player: int
    yes: bool


@dataclass
class Progress:
    demo: Board
    answers: list[Answer] = field(default_factory=list)

    def save(self, path: Path) -> None:
        """Atomic, like `RuleSet.save`: a crash mid-write keeps the previous file."""
        data = {"format": FORMAT, "demo": self.demo.to_text(),
                "answers": [{"board": a.board, "player": a.player, "yes": a.yes} for a in self.answers]}
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text(json.dumps(data, indent=1) + "\n")
        tmp.replace(path)

    @classmethod
    def load(cls, path: Path) -> "Progress | None":
        """The saved progress, or None when there is none or it cannot be read."""
        try:
            data = json.loads(path.read_text())
            if data.get("format") != FORMAT:
                return None
            answers = [Answer(list(a["board"]), int(a["player"]), bool(a["yes"])) for a in data["answers"]]
            return cls(Board.from_text(data["demo"]), answers)
        except (OSError, ValueError, KeyError, TypeError, AttributeError, BoardError):
            return None


def forget(path: Path) -> None:
    path.unlink(missing_ok=True)
