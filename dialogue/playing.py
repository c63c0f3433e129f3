"""Playing: a game of the taught rules, with the robot's arm making its moves and the dialogue as referee.

The board the game goes on from (`Game.board`) is what the camera saw: after
every drop, the person's or the robot's, the robot looks, and the chip is where
it saw it. Where the camera cannot tell (not sure, or a change no single chip
makes), the robot says so and asks the person (phase WHERE: look again, or type
the column), for the demonstration's chips too. Each public function here is
an action or a handler that the phase table (`dialogue.phases`) names.
"""
from __future__ import annotations

import time

from c4drake.game.board import NAME, RED, YELLOW, other
from c4drake.game.words import plural, read_number
from c4drake.game_runner import seen_drop
from c4drake.search.engine import Choice, Engine
from c4drake.search.explain import verdict
from c4drake.search.levels import STRONG, learns, read_level
from c4drake.search.ponder import Ponderer

from .conversation import Conversation, Game, Pending, Phase
from .recall import recall
from .teaching import demo_chip, start_demonstration
from .text import board_text
from .words import I_START, RESIGN_WORDS, SURE_WORDS, WHY_WORDS, YOU_START, colour_named, command, parse_drop, win_words

YOUR_MOVE = "Your move: which column?"
LOOK_AGAIN_WORDS = {"again", "look", "look again", "try again"}
NOWHERE_WORDS = {"none", "nowhere", "not on the board", "missed", "gone"}
LEARN_MOVES = 5  # after a lost game, this many moves' time limits to find the moves that lost it


# -- level and who starts -----------------------------------------------------------
def ask_level(d: Conversation) -> None:
    if d.rules is None or not d.rules.conditions:
        d.robot("I don't know any way to win or to lose yet, so we can't play.")
        d.asks = "win"
        start_demonstration(d)
        return
    d.phase = Phase.LEVEL
    d.robot(f"Which level shall I play: 1 (gentle) to 5 (strong), 'paper' or 'perfect'? "
            f"Enter keeps level {d.level}.")


def on_level(d: Conversation, text: str) -> None:
    if text:
        level = read_level(text)
        if level is None:
            d.robot(f"'{text}' is not a level: say 1, 2, 3, 4, 5, 'paper' or 'perfect'.")
            return
        d.level = level
    d.robot(f"I will play at level {d.level}.")
    d.begin(Phase.STARTER)


def on_starter(d: Conversation, text: str) -> None:
    t = command(text)
    if t in I_START:
        person = YELLOW
    elif t in YOU_START:
        person = RED
    else:
        d.robot("Please say 'me' (you start) or 'you' (I start)." if t else "Who starts? Say 'me' or 'you'.")
        return
    start_game(d, person)


def start_game(d: Conversation, person: int) -> None:
    assert d.rules is not None
    stop_thinking(d)  # a game left without an end (one taught anew) does not go on pondering
    d.body.clear_board()
    # the engine of the last game of these rules carries on: what it learned from losses stays
    if d.game is not None and d.game.engine.rules is d.rules:
        engine, recalled, ponder = d.game.engine, None, d.game.ponder
    else:
        engine, ponder = Engine(d.rules), None
        engine.memory, recalled = recall(d.rules, d.rules_path)
    if ponder is None and learns(d.level) and d.settings.ponder and Ponderer.applies(engine):
        ponder = Ponderer(engine)
    d.game = Game(d.rules.new_board(), person, other(person), d.level, engine, ponder=ponder)
    d.phase = Phase.MOVE
    if recalled is not None:
        d.robot(recalled)
    d.robot(f"You play {NAME[person]}, I play {NAME[other(person)]}. The board is empty.")
    if person == YELLOW:
        d.robot(YOUR_MOVE)
        think(d.game)
    else:
        robot_turn(d)


# -- moves --------------------------------------------------------------------------
def move_prompt(d: Conversation) -> str:
    return f"you (column 0-{d.rules.columns - 1 if d.rules else 6})> "


def ask_for_move(d: Conversation) -> None:
    """The board again, and whoever is to move moves (the robot's move may have been interrupted)."""
    g = d.game
    assert g is not None
    d.show_board(g.board)
    if robots_turn(g):
        robot_turn(d)
    else:
        d.robot(f"{YOUR_MOVE} (you play {NAME[g.person]})")
        think(g)


def stop_thinking(d: Conversation) -> None:
    """End the robot's pondering in the person's turn (at the person's drop, the game's end, the
    session's; the robot's turn makes sure): what it proved joins the engine's memory. A study
    that failed is said, once, and the robot plays on without pondering (it is only an aid)."""
    g = d.game
    if g is None or g.ponder is None:
        return
    g.ponder.stop()
    if g.ponder.error is not None:
        d.robot(f"(I could not think during your turn, so I stop trying in this game: {g.ponder.error}.)")
        g.ponder = None


def think(g: Game) -> None:
    """At a level that learns (`perfect`), the robot thinks while the person does: its pondering
    (:mod:`c4drake.search.ponder`) ends when the person's chip is dropped (the simulation then has
    both cores: pondering beside the arm's motion made a move 0.64 -> 0.99 s of wall), or the game
    or the session ends."""
    if g.ponder is not None and learns(g.level):
        g.ponder.start(g.board, g.robot)


def on_move(d: Conversation, text: str) -> None:
    g = d.game
    assert g is not None
    low = text.lower()
    if not low:
        d.robot(f"Type a column number, 0 to {g.board.columns - 1}.")
        return
    if low == "show":
        d.show_board(g.board)
        return
    if low in SURE_WORDS:
        d.robot(how_sure(g))
        return
    if low in WHY_WORDS:
        d.robot(why_that_move(g))
        return
    if low in RESIGN_WORDS:
        d.robot("You gave up this game, so I win.")
        game_over(d)
        return
    if low == "undo":
        d.robot("No take-backs in a game, sorry.")
        return
    drop = parse_drop(low)
    if drop is None:
        d.robot(f"I don't understand '{text}'. Type a column number, 0 to {g.board.columns - 1}.")
        return
    named = colour_named(low)
    if named is not None and named != g.person:
        d.robot(f"You play {NAME[g.person]}; the {NAME[named]} chips are mine. "
                f"Type just the column for your chip, e.g. '{drop.column}'.")
        return
    if not d.column_ok(g.board, drop.column):
        return
    pending = Pending(g.board.copy(), g.person, drop.column, Phase.MOVE)
    stop_thinking(d)
    column = d.person_drops(pending)
    if column is not None:
        person_moved(d, pending, column, told=False)


def person_moved(d: Conversation, pending: Pending, column: int | None, told: bool) -> None:
    """The person's chip is where the camera saw it, or where they say (None: not on the board); the robot's turn."""
    g = d.game
    assert g is not None
    d.phase = Phase.MOVE
    if column is None:
        d.robot(f"Then please drop your {NAME[g.person]} chip again. (column 0-{g.board.columns - 1})")
        return
    g.board.drop(column, g.person)
    g.moves.append(column)
    if told:
        words = f"All right: your {NAME[g.person]} chip is in column {column}."
    elif column != pending.column:
        words = f"I saw your {NAME[g.person]} chip land in column {column}, not in column {pending.column}."
    else:
        words = f"I saw your {NAME[g.person]} chip land in column {column}."
    after_move(d, words, told)
    if d.phase is Phase.MOVE:
        robot_turn(d)


def robots_turn(g: Game) -> bool:
    """Whose turn it is, from the moves made (yellow started); True after an interrupted robot move."""
    yellow_to_move = len(g.moves) % 2 == 0
    return yellow_to_move == (g.robot == YELLOW)


def robot_turn(d: Conversation) -> None:
    """The engine picks a column, the arm drops the chip, the camera says where it went;
    where the arm could not get the chip onto the board, the person drops it for the robot."""
    g = d.game
    assert g is not None
    stop_thinking(d)
    choice = g.engine.choose(g.board, g.robot, level=g.level, time_limit=d.settings.time_limit, rng=d.rng)
    column = int(choice.column)
    g.last = choice
    if choice.reason:
        d.robot(sentence(choice.reason))
    say_what_is_proved(d, g, choice)
    d.robot(f"I'll drop my {NAME[g.robot]} chip in column {column}. (my arm is moving)")
    before = g.board.copy()
    report = d.body.robot_move(before, column, g.robot)
    for line in report.retried:
        d.robot(line)
    if report.message:
        d.robot(f"Oops: {report.message}.")
    pending = Pending(before, g.robot, column, Phase.MOVE)
    if report.landed_column is not None:
        robot_chip(d, pending, report.landed_column, told=False)
    elif report.seen_board == before:  # the camera is sure the chip never reached the board
        drop_my_chip_for_me(d, pending)
    else:
        d.ask_where(pending, seen_drop(before, report.seen_board, g.robot).problem)


def say_what_is_proved(d: Conversation, g: Game, choice: Choice) -> None:
    """At the strong levels, which solve what they can, whether the move is proved or a best
    guess: said when it changes, so a person hears "I have a forced win" the move it is found."""
    if g.level not in STRONG:
        return
    said = verdict(choice.proof)
    if said != g.verdict:
        d.robot(said)
        g.verdict = said


def how_sure(g: Game) -> str:
    """The answer to "how sure are you?" during a game."""
    if g.level not in STRONG:
        return f"At level {g.level} I play by a short look ahead and do not try to prove my moves."
    return verdict(g.last.proof) if g.last is not None else "I have not moved yet in this game."


def sentence(words: str) -> str:
    """A reason from :mod:`c4drake.search.explain` as a sentence of its own."""
    return f"{words[0].upper()}{words[1:]}.".replace("..", ".")


def why_that_move(g: Game) -> str:
    """The answer to "why?" during a game: the last move's reason, else what it rested on."""
    if g.last is None:
        return "I have not moved yet in this game."
    if g.last.reason:
        return sentence(g.last.reason)
    if g.level in STRONG:
        return f"It makes or blocks nothing I can name; it was my search's best move. {verdict(g.last.proof)}"
    return "It makes or blocks nothing I can name; it was my search's best move."


def drop_my_chip_for_me(d: Conversation, pending: Pending) -> None:
    """The person drops the robot's chip where it aimed, in the simulation too; the camera checks it."""
    d.robot(f"(you drop my {NAME[pending.colour]} chip into column {pending.column} for me)")
    column = d.person_drops(pending)
    if column is not None:
        robot_chip(d, pending, column, told=False)


def robot_chip(d: Conversation, pending: Pending, column: int | None, told: bool) -> None:
    """The robot's chip is where the camera saw it, or where the person says; None: not on the board."""
    g = d.game
    assert g is not None
    d.phase = Phase.MOVE
    if column is None:
        drop_my_chip_for_me(d, pending)
        return
    g.board.drop(column, g.robot)
    g.moves.append(column)
    after_move(d, f"All right: my chip is in column {column}." if told else f"My chip is in column {column}.", told)
    if d.phase is Phase.MOVE:
        d.robot(YOUR_MOVE)
        think(g)


def after_move(d: Conversation, words: str, told: bool) -> None:
    """Show the board the game goes on from, and announce the end if the move decided it."""
    g = d.game
    assert g is not None and d.rules is not None
    d.robot(words)
    d.robot("The board, with that chip where you told me:" if told else "The board, as my camera reads it:")
    d.say(board_text(g.board, [g.board.history[-1]]))
    outcome = d.rules.outcome_after_move(g.board)
    if outcome is None:
        return
    if outcome == 0:
        d.robot("The board is full: it's a draw.")
    else:
        decided = d.rules.decided_by(g.board, outcome)
        if decided is None:
            how = "a way to win"
        elif decided[1]:  # the loser made a way to lose
            how = f"{win_words(decided[0], other(outcome))}, a way to lose"
        else:
            how = win_words(decided[0], outcome)
        who = "I win" if outcome == g.robot else "You win"
        d.robot(f"{who}: {how}.")
    game_over(d)


# -- a chip the camera could not place ------------------------------------------------
def ask_where(d: Conversation) -> None:
    p = d.pending
    assert p is not None
    if p.back is Phase.DEMONSTRATE:
        chip = f"the {NAME[p.colour]} chip you dropped into column {p.column}"
    elif d.game is not None and p.colour == d.game.person:
        chip = f"your {NAME[p.colour]} chip (you dropped it into column {p.column})"
    else:
        chip = f"my {NAME[p.colour]} chip (I aimed at column {p.column})"
    d.robot(f"Where is {chip}? Type the column it is in (0-{p.before.columns - 1}), 'again' and I will "
            "look again, or 'none' if it is not on the board.")


def on_where(d: Conversation, text: str) -> None:
    p = d.pending
    assert p is not None
    low = command(text)
    if low in LOOK_AGAIN_WORDS:
        d.robot("I'll look again.")
        column = d.find_chip(p)
        if column is not None:
            chip_placed(d, p, column, told=False)
        return
    if low in NOWHERE_WORDS:
        d.pending = None
        chip_placed(d, p, None, told=True)
        return
    column = read_number(low)
    if column is None:
        d.robot(f"Please type the column the {NAME[p.colour]} chip is in, 'again' or 'none'.")
        return
    if not d.column_ok(p.before, column):
        return
    d.pending = None
    chip_placed(d, p, column, told=True)


def chip_placed(d: Conversation, pending: Pending, column: int | None, told: bool) -> None:
    """Go on from where the chip is: in the demonstration, or in the game (the person's move or the robot's)."""
    if pending.back is Phase.DEMONSTRATE:
        demo_chip(d, pending, column, told)
    elif d.game is not None and pending.colour == d.game.person:
        person_moved(d, pending, column, told)
    else:
        robot_chip(d, pending, column, told)


def game_over(d: Conversation) -> None:
    """Count the game; at a level that learns (`perfect`), after a loss, find which of the robot's
    moves lost it (:mod:`c4drake.search.memory`), so that the person cannot win the same way twice."""
    g = d.game
    stop_thinking(d)
    if g is not None and d.rules is not None and learns(g.level) and d.rules.outcome_after_move(g.board) == g.person:
        d.robot("Let me see where I went wrong.")
        until = time.perf_counter() + LEARN_MOVES * d.settings.time_limit
        learned = g.engine.memory.learn(d.rules, g.engine.loses, g.board, g.robot, until)
        d.robot(f"I found {plural(learned, 'losing move')} in the positions of this game; I will not play "
                "them again there." if learned else "I could not prove in time which of my moves lost it.")
        if learned:
            d.keep_memory()
    d.games_played += 1
    d.begin(Phase.AGAIN)
