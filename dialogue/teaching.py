"""Teaching: the person shows the robot a way to win, and the robot asks until it knows it.

The flow follows the paper (Ayub & Wagner 2020, sections 4.1-4.2): the two
pre-win questions, "Can you please show me a way to win?", the robot reading
the demonstration with its camera, yes/no questions about pictures of
hypothetical boards, the condition stated back, "Is there another way to
win?". The pre-win answers set up the game tree (`c4drake.game.gametree.GameTree`)
that every demonstration becomes a branch of; this board supports two players
taking turns, and any other answer is told so, with a way on. Every chip of
the demonstration goes where the camera saw it (or, where the camera cannot
tell, where the person says). A session that stopped mid-questions goes on
from its notes (`dialogue.progress`). Each public function here is an action
or a handler that the phase table (`dialogue.phases`) names.
"""
from __future__ import annotations

import re

from c4drake.game.board import NAME, Board
from c4drake.game.gametree import GameTree, GameTreeError
from c4drake.game.rules import RuleSet
from c4drake.game.words import read_number, unique_name
from c4drake.learn.learner import ConditionLearner, Question

from .conversation import Conversation, Pending, Phase
from .progress import Answer, Progress, forget
from .text import board_text
from .words import DONE_WORDS, Drop, command, parse_drop

PLAYERS_QUESTION = "How many players can play this game?"
TURNS_QUESTION = "Is this a type of game in which players take alternative turns?"
TWO_TAKING_TURNS = ("This board is made for two players who take turns, so a game for two players "
                    "taking turns is what I can learn here.")
OTHER_GAME_QUESTION = "Shall we teach me a game for two players who take turns instead? (n stops)"
SHOW_ME = "Can you please show me a way to win?"
SEEN_QUESTION = "Is that what is on the board?"
WHY_WORDS = {"why", "why?", "explain"}


# -- pre-win questions: the game tree ----------------------------------------------
def board_size(d: Conversation) -> tuple[int, int]:
    """(rows, columns) of the board being taught: the rules' so far, else the standard 6 x 7."""
    return (d.rules.rows, d.rules.columns) if d.rules else (6, 7)


def on_players(d: Conversation, text: str) -> None:
    t = text.lower().strip().rstrip(".")
    n = read_number(re.sub(r"\s*players?$", "", t))
    if n is None:
        d.robot("Please tell me a number, like 2." if t else
                "I didn't hear a number: how many players can play this game?")
        return
    rows, cols = board_size(d)
    try:
        d.tree = GameTree(n, True, cols, rows)  # whether they take turns is asked next
    except GameTreeError:
        d.tree = None
        other_game(d)
        return
    d.begin(Phase.TURNS)


def turn_taking(d: Conversation) -> None:
    d.robot("Good: two players, taking turns. Yellow moves first.")
    start_demonstration(d)


def no_turns(d: Conversation) -> None:
    d.tree = None
    other_game(d)


def other_game(d: Conversation) -> None:
    """A game this board does not support: say what can be learned here and offer a way on."""
    d.robot(TWO_TAKING_TURNS)
    d.begin(Phase.OTHER_GAME)


def two_players_taking_turns(d: Conversation) -> None:
    rows, cols = board_size(d)
    d.tree = GameTree(2, True, cols, rows)
    turn_taking(d)


def game_tree(d: Conversation) -> GameTree:
    """The game the pre-win answers set up; a session that went on from its notes, or from
    saved rules, answered them before: two players taking turns (the only game taught here)."""
    if d.tree is None:
        rows, cols = board_size(d)
        d.tree = GameTree(2, True, cols, rows)
    return d.tree


# -- demonstration ----------------------------------------------------------------
def start_demonstration(d: Conversation) -> None:
    """An empty board (the simulation's too) and the request to show a way to win."""
    d.phase = Phase.DEMONSTRATE
    d.progress = None
    forget(d.progress_file)
    rows, cols = board_size(d)
    d.demo_board = Board(rows, cols)
    d.drops = []
    d.seen = None
    d.body.clear_board()
    d.robot(SHOW_ME)
    d.robot(f"Drop chips: '3' drops a yellow chip in column 3, 'r 3' a red one; "
            f"columns are 0 to {cols - 1} from your left. 'undo', 'clear', 'show', 'help'; "
            "say 'done' (or 'I am done') when you are done.")


def ask_for_demonstration(d: Conversation) -> None:
    d.show_board(d.demo_board)
    d.robot(f"{SHOW_ME} Say 'done' when you are done.")


def demonstration_help(d: Conversation) -> str:
    return (f"Drop chips to show me a won position: '3' drops a yellow chip in column 3 "
            f"(columns 0-{d.demo_board.columns - 1}, left to right as you see the board), "
            "'r 2' drops a red chip in column 2, 'undo' takes the last chip back, "
            "'clear' empties the board, 'show' shows it, 'done' (or 'I am done') when you are done.")


def on_demonstrate(d: Conversation, text: str) -> None:
    low = command(text)
    if not low:
        d.robot("Type a column number to drop a yellow chip ('r 2' for red), or 'done'.")
        return
    if low in DONE_WORDS:
        demonstration_done(d)
        return
    if low == "show":
        if d.settings.pictures:
            d.show_picture(None, "board", d.demo_board)
        else:
            d.show_board(d.demo_board)
        return
    if low == "clear":
        clear_demonstration(d)
        d.robot("I emptied the board.")
        return
    if low == "undo":
        undo_drop(d)
        return
    drop = parse_drop(low)
    if drop is None:
        d.robot(f"I don't understand '{text}'. Type a column (e.g. 3), 'r 3' for red, "
                "'undo', 'clear', 'show' or 'done'.")
        return
    if not d.column_ok(d.demo_board, drop.column):
        return
    d.body.person_drop(drop.column, drop.colour)
    pending = Pending(d.demo_board.copy(), drop.colour, drop.column, Phase.DEMONSTRATE)
    column = d.find_chip(pending)
    if column is not None:
        demo_chip(d, pending, column, told=False)


def demo_chip(d: Conversation, pending: Pending, column: int | None, told: bool) -> None:
    """The demonstration's chip is where the camera saw it, or where the person says (None: not on the board)."""
    d.phase = Phase.DEMONSTRATE
    colour = NAME[pending.colour]
    if column is None:
        d.robot(f"Then the {colour} chip is not on the board; drop it again if you want it there.")
        return
    row = d.demo_board.drop(column, pending.colour)
    d.drops.append(Drop(pending.colour, column))
    d.say(board_text(d.demo_board, [(row, column)]))
    if told:
        d.robot(f"All right: the {colour} chip is in column {column}.")
    elif column != pending.column:
        d.robot(f"I saw the {colour} chip land in column {column}, not in column {pending.column}.")
    else:
        d.robot(f"I saw a {colour} chip land in column {column}.")


def clear_demonstration(d: Conversation) -> None:
    d.body.clear_board()
    d.demo_board = Board(d.demo_board.rows, d.demo_board.columns)
    d.drops = []


def undo_drop(d: Conversation) -> None:
    """Take the last chip back and check the board that is left with the camera."""
    if not d.drops:
        d.robot("There is nothing to undo: the board is empty.")
        return
    last = d.drops.pop()
    # The simulation has no "lift a chip out": empty the board and drop the rest again.
    d.body.clear_board()
    left = Board(d.demo_board.rows, d.demo_board.columns)
    for drop in d.drops:
        d.body.person_drop(drop.column, drop.colour)
        left.drop(drop.column, drop.colour)
    sight = d.body.look()
    if not sight.confident or sight.board != left:
        why = f"I am not sure what I see ({sight.reason})" if not sight.confident else "I see another board"
        d.robot(f"I took back the {NAME[last.colour]} chip in column {last.column}, but {why}, "
                "so I emptied the board: please drop your chips again.")
        clear_demonstration(d)
        return
    d.demo_board = left
    d.show_board(d.demo_board)
    d.robot(f"I took back the {NAME[last.colour]} chip in column {last.column}.")


def demonstration_done(d: Conversation) -> None:
    """Read the demonstration with the camera and ask whether that is what the person sees."""
    if not d.drops:
        d.robot("The board is empty: please drop some chips to show me a way to win.")
        return
    d.robot("Let me look at the board with my camera...")
    seen = d.look()
    if seen is None:
        d.robot("I could not read the board, so I will go by the board as I saw it chip by chip.")
        seen = d.demo_board.copy()
    d.seen = seen
    d.robot("This is what I see, as you see it:")
    d.show_board(seen)
    if seen != d.demo_board:
        d.robot("That is not the board I saw chip by chip.")
    d.phase = Phase.SEEN
    d.robot(SEEN_QUESTION)


# -- what the camera saw ------------------------------------------------------------
def ask_seen(d: Conversation) -> None:
    d.show_board(d.seen or d.demo_board)
    d.robot(SEEN_QUESTION)


def seen_right(d: Conversation) -> None:
    assert d.seen is not None
    start_learning(d, d.seen)


def seen_wrong(d: Conversation) -> None:
    """The camera misread the board: go by the typed chips; else the demonstration itself needs fixing."""
    if d.seen != d.demo_board:
        d.robot("Then my camera got it wrong this time. I will use the board as I saw it chip by chip:")
        d.seen = d.demo_board.copy()
        d.show_board(d.seen)
        d.robot("Is that right?")
        return
    d.phase = Phase.DEMONSTRATE
    d.robot("Please fix the board ('undo', 'clear', or drop more chips) and say 'done' again.")


# -- questions ------------------------------------------------------------------------
def make_learner(d: Conversation, demo: Board) -> bool:
    """A learner for ``demo`` (knowing the rules taught so far); False, and why, when it cannot learn from it."""
    known = d.rules if d.rules and d.rules.conditions else None
    try:
        d.learner = ConditionLearner(demo, known=known, budget=d.settings.budget, tree=game_tree(d))
    except ValueError as e:
        d.phase = Phase.DEMONSTRATE
        d.robot(f"I can't learn from that board: {e}")
        d.robot("Please change it ('undo', 'clear', drops) and say 'done' again.")
        return False
    d.asked = 0
    return True


def start_learning(d: Conversation, demo: Board) -> None:
    if not make_learner(d, demo):
        return
    d.progress = Progress(demo.copy())
    keep_progress(d)
    d.robot("Thank you. Now I will ask you some questions about other boards.")
    next_question(d)


def next_question(d: Conversation) -> None:
    """Ask the learner's next question, or state the rule back when it has none left."""
    assert d.learner is not None
    q = d.learner.next_question()
    if q is None:
        state_back(d)
        return
    d.question = q
    d.asked += 1
    d.phase = Phase.QUESTION
    show_question(d, q)


def show_question(d: Conversation, q: Question, again: bool = False) -> None:
    if d.settings.pictures:
        d.show_picture(q.board, f"question-{d.asked:02d}", q.board, reuse=again)
    else:
        d.show_board(q.board)
    change = q.change
    if change and not again:
        d.robot(f"Question {d.asked}: {change}.".replace("..", "."))
    d.robot(q.text)


def ask_question_again(d: Conversation) -> None:
    assert d.question is not None
    show_question(d, d.question, again=True)


def explain_question(d: Conversation) -> None:
    """'why' at a question: the game tree's calls that made its board from the demonstration."""
    assert d.learner is not None and d.question is not None
    q = d.question
    d.robot(f"Your demonstration is this branch of the game tree: {d.learner.demo_branch}")
    if q.calls:
        d.robot("I made this question's board from it with these calls:")
        for call in q.calls:
            d.say(f"  {call}")
        d.robot(f"They give the question's branch: {q.branch}")
    else:
        d.robot("This question's board is that branch itself.")
    d.robot(q.text)


def question_text(d: Conversation) -> str:
    assert d.question is not None
    return d.question.text


def answer_question(d: Conversation, yes: bool) -> None:
    """Tell the learner, note the answer on disk (so stopping loses nothing), ask the next."""
    assert d.learner is not None and d.question is not None
    d.learner.answer(d.question, yes)
    if d.progress is not None:
        d.progress.answers.append(Answer(d.question.board.to_text(), d.question.player, yes))
        keep_progress(d)
    next_question(d)


# -- the rule stated back -------------------------------------------------------------
def state_back(d: Conversation) -> None:
    """Say the learned condition, show a board it wins, name what the budget left unchecked."""
    assert d.learner is not None
    d.condition = d.learner.result()
    d.phase = Phase.STATE_BACK
    d.robot(f"I think I've got it: {d.learner.describe()}")
    example = d.example = d.learner.example_board()
    d.robot("For example, this would be a win:")
    if d.settings.pictures:
        d.show_picture(example, "example", example)
    else:
        d.show_board(example)
    unsure = list(d.learner.unconfirmed() or [])
    if unsure:
        d.robot("I ran out of questions before I could check: " + "; ".join(map(str, unsure)) + ".")
    d.robot("Is that right?")


def keep_rule(d: Conversation) -> None:
    """The person confirmed the condition: add it to the rules and save them at once."""
    cond = d.condition
    assert cond is not None and d.learner is not None
    if "description" not in cond.extra:
        cond.extra["description"] = d.learner.describe()
    base = d.rules or RuleSet([], d.demo_board.rows, d.demo_board.columns)
    cond.name = unique_name(cond.name, {c.name for c in base.conditions})
    d.rules = RuleSet([*base.conditions, cond], base.rows, base.columns, base.extra)
    if d.save() is not None:
        d.progress = None
        forget(d.progress_file)
    d.begin(Phase.ANOTHER)


def try_again(d: Conversation) -> None:
    d.robot("Sorry, I got it wrong. Let's try that one again.")
    start_demonstration(d)


# -- going on from a session that stopped mid-questions ----------------------------------
def ask_resume(d: Conversation) -> None:
    assert d.progress is not None
    d.phase = Phase.RESUME
    n = len(d.progress.answers)
    known = saved_rules(d)
    d.robot(f"Last time we stopped while I was learning a way to win from this board "
            f"(you had answered {n} question{'s' if n != 1 else ''}):")
    d.show_board(d.progress.demo)
    if known is not None:
        d.robot(f"and you had taught me {len(known.conditions)} other way(s) to win before it.")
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
    """Replay the saved answers into a new learner (it is deterministic), then ask the next question."""
    demo = progress.demo
    d.demo_board, d.seen, d.drops = demo.copy(), demo.copy(), []
    if not make_learner(d, demo):
        return
    assert d.learner is not None
    d.progress = Progress(demo.copy())
    for a in progress.answers:
        q = d.learner.next_question()
        if q is None or q.board.to_text() != a.board or q.player != a.player:
            d.robot("I could not replay your answers exactly, so let's do this way to win again.")
            start_demonstration(d)
            return
        d.learner.answer(q, a.yes)
        d.asked += 1
        d.progress.answers.append(a)
    keep_progress(d)
    d.robot(f"I remember your {len(progress.answers)} answer(s). Let's go on.")
    next_question(d)


def keep_progress(d: Conversation) -> None:
    if d.progress is None:
        return
    try:
        d.progress.save(d.progress_file)
    except OSError as e:
        d.robot(f"(I could not keep my notes in {d.progress_file}: {e.strerror or e})")
