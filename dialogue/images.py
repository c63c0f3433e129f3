"""After a confirmed rule: its symmetric images, asked about on pictures, each one the person confirms kept.

The images (mirror, turns, the other line directions) come from
`c4drake.learn.symmetry`, several on one board where they fit: "Is this a win
for yellow?" about a board with two shapes is answered once, a "no" settling
both. Each image a "yes" leaves is then stated ("So four yellow chips in a row,
anywhere, too, as on this board?") and kept only on a second yes, saved at
once like every rule. Then "Is there another way to win?".
"""
from __future__ import annotations

from c4drake.game.rules import Condition, RuleSet
from c4drake.game.words import unique_name
from c4drake.learn.composer import Composer
from c4drake.learn.learner import ConditionLearner
from c4drake.learn.questions import Lesson
from c4drake.learn.symmetry import Proposal, proposing

from .conversation import Conversation, Phase
from .progress import forget


def add_rule(d: Conversation, cond: Condition) -> None:
    """Add ``cond`` to the rules (under a name of its own) and save them at once."""
    base = d.rules or RuleSet([], d.demo_board.rows, d.demo_board.columns)
    cond.name = unique_name(cond.name, {c.name for c in base.conditions})
    d.rules = RuleSet([*base.conditions, cond], base.rows, base.columns, base.extra)
    notes, d.progress = d.progress, None  # saved, the rule needs no notes; unsaved, the notes stay
    if d.save() is not None:
        forget(d.progress_file)
    else:
        d.progress = notes


def propose_images(d: Conversation, cond: Condition, lesson: Lesson, learner: ConditionLearner) -> None:
    """Start asking about ``cond``'s symmetric images (boards made from the demonstration's branch)."""
    assert d.rules is not None

    def composer_for(rules: RuleSet) -> Composer:
        return Composer(learner.demo, learner.demo_branch, rules, lesson.asks)

    d.proposal = Proposal(proposing(cond, lesson, learner.demo, composer_for, d.rules))
    d.images = []
    if d.proposal.question is not None:
        d.robot("Shapes like yours, mirrored or turned, might count too. Let me ask about them.")
    next_image_question(d)


def next_image_question(d: Conversation) -> None:
    proposal = d.proposal
    assert proposal is not None
    if proposal.question is not None:
        d.question = proposal.question
        d.asked += 1
        d.phase = Phase.IMAGE
        d.show_question(proposal.question, "shape")
        return
    assert proposal.result is not None
    d.images = list(zip(proposal.result.found, proposal.result.examples))
    d.proposal = None
    confirm_next_image(d)


def answer_image(d: Conversation, yes: bool) -> None:
    assert d.proposal is not None
    d.proposal.answer(yes)
    next_image_question(d)


def confirm_next_image(d: Conversation) -> None:
    d.begin(Phase.IMAGE_BACK if d.images else Phase.ANOTHER)


def ask_image_back(d: Conversation) -> None:
    cond, board = d.images[0]
    if d.settings.pictures:
        d.show_picture(board, f"shape-rule-{len(d.images)}", board, reuse=True)
    else:
        d.show_board(board)
    d.robot(f"So {cond.extra.get('description', cond.name)} too, as on this board?")


def keep_image(d: Conversation) -> None:
    cond, _ = d.images.pop(0)
    add_rule(d, cond)
    confirm_next_image(d)


def drop_image(d: Conversation) -> None:
    cond, _ = d.images.pop(0)
    d.robot(f"All right: I will not count {cond.extra.get('description', cond.name)}.")
    confirm_next_image(d)


def image_text(d: Conversation) -> str:
    cond, _ = d.images[0]
    return f"does {cond.extra.get('description', cond.name)} count too?"
