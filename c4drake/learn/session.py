"""Whole teaching sessions: the pre-win questions, demonstrations, the questions
for each, the stated-back check and "is there another way to win?".

``teach(teacher)`` drives a :class:`~c4drake.learn.learner.ConditionLearner`
per demonstration against anything with the simulated teacher's methods
(:class:`~c4drake.learn.teacher.SimulatedTeacher`), and reports what each
condition cost.
"""
from __future__ import annotations

import time
from typing import Any, Callable, NamedTuple, Sequence

from c4drake.game.board import YELLOW, Board
from c4drake.game.gametree import GameTree
from c4drake.game.rules import Condition, RuleSet
from c4drake.game.words import unique_name
from c4drake.learn.learner import ConditionLearner
from c4drake.learn.questions import ALL, Question

Oracle = Callable[[Board, int], bool]


def learn_condition(demo: Board, oracle: Oracle, known: RuleSet | None = None, budget: int = 15,
                    question_types: Sequence[str] = ALL) -> tuple[Condition, list[tuple[Question, bool]]]:
    """Learn one condition from ``demo``, asking ``oracle(board, player)``."""
    learner = ConditionLearner(demo, known, budget, question_types)
    while (q := learner.next_question()) is not None:
        learner.answer(q, oracle(q.board, q.player))
    return learner.result(), list(learner.history)


class TeachResult(NamedTuple):
    """What ``teach`` returns: unpack as ``rules, report`` or read ``.rules``."""

    rules: RuleSet
    report: dict[str, Any]


def transcript_entry(demonstration: int, q: Question, answer: bool) -> dict[str, Any]:
    """One question as the teaching transcript keeps it (a contract: docs/gametree.md says how
    its operations, applied to the demonstration's branch, give its board)."""
    return {"demonstration": demonstration, "board": q.board.to_text(), "player": q.player, "asks": "win",
            "answer": bool(answer), "type": q.type, "operations": [o.to_json() for o in q.operations]}


def teach(teacher: Any, budget: int = 15, question_types: Sequence[str] = ALL,
          log: Callable[[str], None] | None = None, max_conditions: int = 12) -> TeachResult:
    """A whole teaching session against ``teacher`` (see ``SimulatedTeacher``).

    Pre-win questions, then for each demonstration the questions and the
    stated-back check, then "is there another way to win?" until the teacher
    says no. A condition the teacher rejects is dropped and demonstrated again.
    Each report entry holds ``cpu_seconds``, the process CPU time that condition took
    (its questions, answers and the stated-back check), so speed can be checked per condition;
    ``report["transcript"]`` holds every demonstration and every question with the tree
    operations that made its board.
    """
    say = log or (lambda s: None)
    players = teacher.players()
    say(f"Robot: How many players can play this game?  Teacher: {players}")
    alternating = teacher.alternating()
    say(f"Robot: Do players take turns?  Teacher: {'yes' if alternating else 'no'}")
    if players != 2 or not alternating:
        raise ValueError("I can only learn Connect Four variants: two players taking turns")
    rows, cols = teacher.truth.rows, teacher.truth.columns
    tree = GameTree(players, alternating, cols, rows)  # the model every demonstration is a branch of
    conditions: list[Condition] = []
    transcript: dict[str, list[dict[str, Any]]] = {"demonstrations": [], "questions": []}
    report: dict[str, Any] = {"conditions": [], "questions_total": 0, "rejected": 0, "contradictions": 0,
                              "transcript": transcript}
    attempts = 0
    while attempts < max_conditions:
        attempts += 1
        learned = RuleSet(conditions, rows, cols) if conditions else None
        say("Robot: Can you please show me a way to win?" if not conditions else "Robot: Is there another way to win?")
        demo = teacher.demonstrate(learned)
        if demo is None:
            say("Teacher: No, there is no other way to win.")
            break
        say("Teacher: (drops chips) I am done.\n" + "\n".join(demo.to_text()))
        transcript["demonstrations"].append({"board": demo.to_text(), "winner": YELLOW, "kind": "win"})
        started = time.process_time()
        learner = ConditionLearner(demo, learned, budget, question_types, tree=tree)
        while (q := learner.next_question()) is not None:
            ans = teacher.is_win(q.board, q.player)
            transcript["questions"].append(transcript_entry(len(transcript["demonstrations"]) - 1, q, ans))
            say(f"Robot: Question {len(learner.history) + 1} [{'+'.join(q.kinds)}]: {q.change}. {q.text}\n"
                f"       calls: {', '.join(q.calls)}\n" + "\n".join("       " + ln for ln in q.board.to_text())
                + f"\nTeacher: {'yes' if ans else 'no'}")
            learner.answer(q, ans)
        cond = learner.result()
        example = learner.example_board()
        say(f"Robot: I think I've got it: {learner.describe()}. For example:\n" + "\n".join(example.to_text()))
        unsure = learner.unconfirmed()
        if unsure:
            say("Robot: I could not check " + "; ".join(unsure) + ".")
        ok = teacher.confirm(cond, example)
        say(f"Robot: Is that right?  Teacher: {'yes' if ok else 'no'}")
        report["contradictions"] += learner.contradictions
        entry = {"name": cond.name, "questions": len(learner.history), "description": learner.describe(),
                 "confirmed": ok, "unconfirmed": unsure,
                 "cpu_seconds": round(time.process_time() - started, 4)}
        report["questions_total"] += len(learner.history)
        if not ok:
            report["rejected"] += 1
            report.setdefault("rejected_conditions", []).append(entry)
            continue
        cond.name = unique_name(cond.name, {c.name for c in conditions})
        entry["name"] = cond.name
        conditions.append(cond)
        report["conditions"].append(entry)
    return TeachResult(RuleSet(conditions, rows, cols), report)
