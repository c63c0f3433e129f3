"""Learner figures: questions per family, CPU per condition, exact agreement, noise.

Run: python bench/learner.py [--quick]
Prints, per family of truths, the mean and max questions per learned condition,
the mean and max CPU seconds per condition (``time.process_time`` around each
condition's questions and stated-back check, as the teach report gives it; one
process), how many were learned exactly (10,000 boards and 300 random games each,
both players) and how many stated-back conditions the teacher rejected; then the
same figures for the random patterns of ``c4drake experiment variants`` at its
default settings (CPU per pattern: the whole session); then the noisy-teacher
recovery rate. The issue asks for under a second of CPU per condition.
"""
from __future__ import annotations

import argparse
import random
import sys
from pathlib import Path
from statistics import mean

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from c4drake.experiments.agreement import agreement  # noqa: E402
from c4drake.experiments.variants import random_pattern, run_variants  # noqa: E402
from c4drake.game.board import YELLOW  # noqa: E402
from c4drake.game.rules import Condition, RuleSet, standard  # noqa: E402
from c4drake.learn.session import teach  # noqa: E402
from c4drake.learn.teacher import SimulatedTeacher  # noqa: E402

ROW4 = ((0, 0, "own"), (0, 1, "own"), (0, 2, "own"), (0, 3, "own"))
SQUARE = ((0, 0, "own"), (0, 1, "own"), (1, 0, "own"), (1, 1, "own"))


def families(quick: bool) -> dict[str, list[RuleSet]]:
    """The truths the tests teach (tests/test_learner.py), by family."""
    st = standard()
    rng = random.Random(11)
    variants = [
        RuleSet([Condition("bottom-row", ROW4, tuple((0, c) for c in range(7)))]),
        RuleSet([Condition("col3", ((0, 0, "own"), (1, 0, "own"), (2, 0, "own")), tuple((r, 3) for r in range(6)))]),
        RuleSet([Condition("corner", SQUARE, ((0, 0),))]),
        RuleSet([Condition("yrry", ((0, 0, "own"), (0, 1, "other"), (0, 2, "other"), (0, 3, "own")))]),
        RuleSet([Condition("capped", ((0, 0, "own"), (1, 0, "own"), (2, 0, "own"), (3, 0, "empty")))]),
        RuleSet([Condition("gap", ((0, 0, "own"), (0, 1, "own"), (0, 2, "empty"), (0, 3, "own")))]),
        RuleSet([Condition("y-diag3", ((0, 0, "own"), (1, 1, "own"), (2, 2, "own")), "any", (YELLOW,))]),
        RuleSet([Condition("yr", ((0, 0, "own"), (0, 1, "other"), (1, 0, "own")), ((0, 2),))]),
    ]
    def anchors(rows: range | list[int], cols: range | list[int]) -> tuple[tuple[int, int], ...]:
        return tuple((r, c) for r in rows for c in cols)

    col3, row3 = ((0, 0, "own"), (1, 0, "own"), (2, 0, "own")), ((0, 0, "own"), (0, 1, "own"), (0, 2, "own"))
    diag3 = ((0, 0, "own"), (1, 1, "own"), (2, 2, "own"))
    skew = ((0, 0, "own"), (0, 1, "own"), (1, 1, "own"), (1, 2, "own"))
    places = [Condition("mid", col3, anchors(range(0, 4), range(2, 5))),
              Condition("ends", SQUARE, anchors(range(0, 5), [0, 1, 4, 5])),
              Condition("low", row3, anchors(range(0, 2), range(0, 5))),
              Condition("top", row3, anchors(range(3, 6), range(0, 5))),
              Condition("up", ROW4, anchors(range(1, 6), range(0, 4))),
              Condition("region", diag3, anchors(range(0, 2), range(1, 4))),
              Condition("skew", skew, anchors(range(0, 5), range(0, 3))),
              Condition("diag-ends", diag3, anchors(range(0, 4), [0, 4])),
              Condition("col-left", ((0, 0, "own"), (1, 0, "own"), (2, 0, "own"), (3, 0, "own")),
                        anchors(range(0, 3), range(0, 3)))]
    return {
        "standard, each alone": [RuleSet([c]) for c in st.conditions],
        "places (rows, columns, regions)": [RuleSet([c]) for c in places],
        "standard, one session": [st],
        "variant kinds": variants,
        "standard + house rule": [RuleSet(st.conditions + [Condition("square", SQUARE)])],
        "random patterns": [RuleSet([random_pattern(rng, f"p{i}")]) for i in range(10 if quick else 50)],
    }


def condition_cpu(report: dict) -> list[float]:
    """CPU seconds of every condition a session learned, rejected ones included."""
    return [c["cpu_seconds"] for c in report["conditions"] + report.get("rejected_conditions", [])]


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer seeds, patterns and boards")
    ap.add_argument("--seeds", type=int, default=3, help="teacher seeds per truth (default 3)")
    args = ap.parse_args()
    seeds = 1 if args.quick else args.seeds
    boards, games = (2000, 50) if args.quick else (10000, 300)
    print(f"{'family':32}{'conds':>6}{'q mean':>8}{'q max':>7}{'cpu mean':>10}{'cpu max':>9}{'exact':>9}"
          f"{'rejected':>10}{'sym q':>7}{'demos':>7}")
    for name, truths in families(args.quick).items():
        qs, cpu, exact, total, rejected, sym, demos = [], [], 0, 0, 0, 0, 0
        for i, truth in enumerate(truths):
            for seed in range(seeds if name != "random patterns" else 1):
                learned, report = teach(SimulatedTeacher(truth, seed=seed + i))
                cpu += condition_cpu(report)
                qs += [c["questions"] for c in report["conditions"] if "from_symmetry" not in c]
                sym += sum(c["symmetry_questions"] for c in report["conditions"])
                demos += report["demonstrations"]
                rejected += report["rejected"]
                exact += agreement(truth, learned, boards, games, seed=seed + i).ok
                total += 1
        print(f"{name:32}{len(qs):>6}{mean(qs):>8.2f}{max(qs):>7}{mean(cpu):>10.3f}{max(cpu):>9.3f}"
              f"{f'{exact}/{total}':>9}{rejected:>10}{sym:>7}{demos:>7}")
    print(f"(questions: the learner's own per demonstrated condition, symmetry questions apart ('sym q', per "
          f"family); cpu in seconds per condition; exact = learned rules agree with the truth on {boards} boards "
          f"and in {games} random games; rejected = statements the teacher said no to; demos = boards shown)")
    res = run_variants(patterns=10 if args.quick else 50)["ours"]
    exact_share = f"{res['exact']}/{res['patterns']}"
    print(f"{'experiment variants':32}{res['patterns']:>6}{res['questions_mean']:>8.2f}{res['questions_max']:>7}"
          f"{res['cpu_seconds_per_pattern']:>10.3f}{res['cpu_seconds_max']:>9.3f}{exact_share:>9}"
          f"   (cpu per pattern; exact on 600 boards; recognised {res['recognised']}/{res['decided']}, "
          f"false alarms {res['false_alarms']})")
    for noise in (0.05, 0.1):
        ok = n = flips = q = 0
        cpu = []
        for seed in range(5 if args.quick else 20):
            truth = RuleSet([standard().conditions[seed % 4]])
            teacher = SimulatedTeacher(truth, seed=seed, noise=noise)
            learned, report = teach(teacher)
            cpu += condition_cpu(report)
            ok += agreement(truth, learned, 2000, 50, seed).ok
            n += 1
            flips += teacher.flipped
            q += report["questions_total"]
        print(f"noise {noise}: exact rule recovered in {ok}/{n} sessions; {flips} answers flipped; "
              f"{q / n:.1f} questions per session (relearning after a rejected statement included); "
              f"cpu per condition mean {mean(cpu):.3f} s, max {max(cpu):.3f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
