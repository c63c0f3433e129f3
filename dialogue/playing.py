"""Playing: a game of the taught rules, with the robot's arm making its moves and the dialogue as referee.

The logical board (`Game.board`) is the record both players agree on; the
camera reads the real board after every move, and where the two differ the
robot says so and goes by the moves made. Each public function here is an
action or a handler that the phase table (`dialogue.phases`) names.
"""
from __future__ import annotations

from c4drake.game.board import NAME, RED, YELLOW, Board, other
from c4drake.search.engine import Engine
from c4drake.search.levels import read_level

from .conversation import Conversation, Game, Phase
from .teaching import start_demonstration
from .text import board_text
from .words import I_START, RESIGN_WORDS, YOU_START, command, parse_drop, win_words

YOUR_MOVE = "Your move: which column?"


# -- level and who starts -----------------------------------------------------------
def ask_level(d: Conversation) -> None:
    if d.rules is None or not d.rules.conditions:
        d.robot("I don't know any way to win yet, so we can't play.")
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
    d.body.clear_board()
    d.game = Game(d.rules.new_board(), person, other(person), d.level, Engine(d.rules))
    d.phase = Phase.MOVE
    d.robot(f"You play {NAME[person]}, I play {NAME[other(person)]}. The board is empty.")
    if person == YELLOW:
        d.robot(YOUR_MOVE)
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
    if not d.column_ok(g.board, drop.column):
        return
    landed = d.person_drop(drop.column, g.person)
    if landed is None:
        return
    g.board.drop(landed, g.person)
    g.moves.append(landed)
    after_move(d, f"You dropped a {NAME[g.person]} chip in column {landed}.")
    if d.phase is Phase.MOVE:
        robot_turn(d)


def robots_turn(g: Game) -> bool:
    """Whose turn it is, from the moves made (yellow started); True after an interrupted robot move."""
    yellow_to_move = len(g.moves) % 2 == 0
    return yellow_to_move == (g.robot == YELLOW)


def robot_turn(d: Conversation) -> None:
    """The engine picks a column, the arm drops the chip; where the arm fails, the person helps."""
    g = d.game
    assert g is not None
    choice = g.engine.choose(g.board, g.robot, level=g.level, time_limit=d.settings.time_limit, rng=d.rng)
    column = int(choice.column)
    reason = choice.reason
    if reason:
        d.robot(f"{reason[0].upper()}{reason[1:]}.".replace("..", "."))
    d.robot(f"I'll drop my {NAME[g.robot]} chip in column {column}. (my arm is moving)")
    report = d.body.robot_move(column, g.robot)
    landed = report.landed_column
    seen = report.seen_board
    if not report.ok:
        d.robot(f"Oops: {report.message or 'my move did not go as planned'}.")
        if landed is None or not g.board.can_drop(landed):
            # The arm could not get a chip into the board: the person helps, in the simulation too.
            d.robot(f"(you drop my {NAME[g.robot]} chip into column {column} for me)")
            cell = d.body.person_drop(column, g.robot)
            landed = int(cell[1]) if cell is not None else column
            seen = None
    g.board.drop(landed, g.robot)
    g.moves.append(landed)
    after_move(d, f"My chip is in column {landed}.", seen=seen)
    if d.phase is Phase.MOVE:
        d.robot(YOUR_MOVE)


def after_move(d: Conversation, words: str, seen: Board | None = None) -> None:
    """Read the board with the camera, show it, and announce the end if the move decided it."""
    g = d.game
    assert g is not None and d.rules is not None
    d.robot(words)
    if seen is None:
        seen = d.look()
    if seen is None or seen == g.board:
        d.robot("The board, as my camera reads it:" if seen is not None else "The board:")
        d.say(board_text(g.board, [g.board.history[-1]]))
    else:
        d.robot("My camera sees something different from the moves we made:")
        d.show_board(seen)
        d.robot("I'll go by the moves we made:")
        d.say(board_text(g.board, [g.board.history[-1]]))
    outcome = d.rules.outcome_after_move(g.board)
    if outcome is None:
        return
    if outcome == 0:
        d.robot("The board is full: it's a draw.")
    else:
        cond = d.rules.winning_condition(g.board, outcome)
        how = win_words(cond, outcome) if cond else "a way to win"
        who = "I win" if outcome == g.robot else "You win"
        d.robot(f"{who}: {how}.")
    game_over(d)


def game_over(d: Conversation) -> None:
    d.games_played += 1
    d.begin(Phase.AGAIN)
