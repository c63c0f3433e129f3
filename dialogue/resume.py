"""Going on from a session that stopped mid-questions: last time's notes, replayed.

The notes (`dialogue.progress`) hold the demonstration, whose way it shows and
everything the person said about it; the learner is deterministic, so a new
one given the same lines reaches the same question. Notes that no longer fit
(another version, a changed file) are said to be so, and the way is shown again.
"""
from __future__ import annotations

from c4drake.game.board import NAME
from c4drake.game.rules import RuleSet
from c4drake.learn.questions import Lesson

from .conversation import Conversation, Phase
from .learning import keep_progress, make_learner, next_question, replay
from .progress import Progress, forget
from .teaching import drop_again, start_demonstration


def ask_resume(d: Conversation) -> None:
    assert d.progress is not None
    d.phase = Phase.RESUME
    n = d.progress.questions
    way = "lose" if d.progress.asks == "loss" else "win"
    known = saved_rules(d)
    d.robot(f"Last time we stopped while I was learning a way to {way} ({NAME[d.progress.player]}'s) from this board "
            f"(you had answered {n} question{'s' if n != 1 else ''}):")
    d.show_board(d.progress.demo)
    if known is not None:
        d.robot(f"and you had taught me {len(known.conditions)} other rule(s) before it.")
    d.robot("Shall we go on from there?")


def saved_rules(d: Conversation) -> RuleSet | None:
    path = d.settings.rules_path
    try:
        return RuleSet.load(path) if path.exists() else None
    except ValueError:
        return None


def _take_notes(d: Conversation) -> Progress | None:
    """Last time's notes, off the disk: from here on they are either replayed or dropped."""
    progress, d.progress = d.progress, None
    forget(d.progress_file)
    return progress


def go_on_from_last_time(d: Conversation) -> None:
    progress = _take_notes(d)
    assert progress is not None  # the resume question is asked only with notes (ask_resume)
    d.rules = saved_rules(d)
    d.saved_to = d.settings.rules_path if d.rules is not None else None  # the same file goes on
    resume_learning(d, progress)


def start_afresh(d: Conversation) -> None:
    _take_notes(d)
    d.robot("All right, we start afresh.")
    d.begin(Phase.PLAYERS)


def resume_learning(d: Conversation, progress: Progress) -> None:
    """Replay the saved notes into a new learner, then ask the next question."""
    demo = progress.demo
    why = drop_again(d, progress.drops)  # the chips fall again: the board, the camera and 'undo' agree
    if why is not None and progress.drops:
        d.robot(f"I could not set your chips up again ({why}); I will go by the board in my notes.")
    d.seen = demo.copy()
    d.asks = progress.asks
    if not make_learner(d, demo, Lesson(progress.player, progress.asks)):
        return
    d.progress = Progress(demo.copy(), drops=list(d.drops), player=progress.player, asks=progress.asks)
    if not replay(d, progress):
        d.robot("I could not replay your answers exactly, so let's do this way to win again.")
        start_demonstration(d)
        return
    keep_progress(d)
    d.robot(f"I remember your {progress.questions} answer(s). Let's go on.")
    next_question(d)
