"""The robot's body as the dialogue and the game runner use it: one Drake
station simulation with the arm, the cameras and vision behind five methods.

The robot knows the board only through its camera: at start-up it locates the
board (unless `known_board`), plans its column moves to the slots it measured,
and after every drop, the person's or its own, the camera tells where the chip
went (the person's drop returns nothing: the simulator's own record of the
chips is for tests and benches to check the camera with). The board itself is
kept by the caller, who hands it to each move of the arm.

A move of the arm can fail in three ways, each reported in words, never
silently accepted. The suction cup seals only on a chip it meets squarely
(`c4drake.sim.hand.Grasp`): a pick that misses is planned afresh from the
scene as the robot knows it and tried again, `GRASP_TRIES` times in all, after
which the chip stays in the feeder's cradle for the person to set right. A chip
that misses the board is tidied away and the drop tried again (`DROP_TRIES`
in all). A chip that lands elsewhere is reported with where the camera saw it.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from pydrake.geometry import Meshcat
from pydrake.math import RigidTransform

from c4drake.game.board import NAME, Board
from c4drake.game.rules import RuleSet
from c4drake.game_runner import seen_drop
from c4drake.perceive.localise import BoardFix, locate
from c4drake.perceive.render import board_picture, render_state
from c4drake.perceive.vision import VisionResult, read_board
from c4drake.sim.hand import Grasp
from c4drake.sim.station import build_station
from planning.execute import ArmDriver, Execution
from planning.ik import IkError
from planning.model import SceneFrames
from planning.planner import ColumnPlanner, PlanningError
from planning.scene_frames import board_body_pose, frames_from_plant

GRASP_TRIES = 3   # picks (each planned afresh after a miss) before the person is asked to help
DROP_TRIES = 2    # drops of a held chip when it misses the board entirely


@dataclass
class MoveReport:
    """How a robot move went, as the robot itself can tell (camera + arm).

    landed_column: where the camera saw the one new chip (None when it saw none,
    saw some other change, or could not read the board); seen_board: the
    camera's board after the move (None when not sure). message: what went
    wrong, in one sentence ("" when the chip landed where aimed); retried: each
    failure the robot got over on the way, in one sentence. grasps: the suction
    cup's measurement at each pick; executions: the arm's own measurements
    (release error, the plant's cell of the chip) for checks and benchmarks.
    """
    ok: bool
    landed_column: int | None
    seen_board: Board | None
    message: str
    wall_s: float
    retried: list[str] = field(default_factory=list)
    grasps: list[Grasp] = field(default_factory=list)
    executions: list[Execution] = field(default_factory=list)

    @property
    def attempts(self) -> int:
        return len(self.executions)


class Robot:
    """Baxter in the Drake scene, with camera-checked moves (see the module docstring).

    rules: the rule set in play, kept for callers (the body does not judge games).
    known_board: plan to the board pose in the model instead of locating it.
    board_pose: where the board really stands (tests move it; default the model's).
    occluder: the scene has a cardboard box (`Station.place_occluder`) that tests put
    between the camera and the board.
    """

    def __init__(self, rules: RuleSet | None = None, meshcat: bool = False, known_board: bool = False,
                 board_pose: RigidTransform | None = None, occluder: bool = False):
        self.rules = rules
        self.meshcat = Meshcat() if meshcat else None
        self.station = build_station(meshcat=self.meshcat, board_pose=board_pose, occluder=occluder)
        self.context = self.station.create_context()
        # Pictures come from a second context of the same diagram, posed like the
        # simulation's before each shot (`make_simulator` took the renderer out of this one).
        self._eyes = self.station.diagram.CreateDefaultContext()
        self.simulator = self.station.make_simulator(self.context)
        plant_context = self.station.plant_context(self.context)
        self._frames = frames_from_plant(self.station.plant, self.station.scene_graph, plant_context)
        self._X_WB_plant = board_body_pose(self.station.plant, plant_context)
        self.fix: BoardFix | None = None
        self.planner = ColumnPlanner(self._frames)
        self.driver = ArmDriver(self.station, self.simulator, self.planner.model)
        self.driver.place(self.planner.home)
        self._cradle: int | None = None   # the chip waiting in the feeder's cradle, if any
        if not known_board:
            self.relocate()
        if self.meshcat is not None:
            self.simulator.set_target_realtime_rate(1.0)

    # -- board localisation ------------------------------------------------
    def relocate(self) -> BoardFix:
        """Look for the board with the camera and re-plan every column to the slots seen
        (between moves, with the arm at home).

        The prior is the scene model's nominal pose (height, tilt); plans depend on
        the measured pose only (the plant's pose merely carries the board's
        collision shapes over to it)."""
        self.fix = locate(self.station, self._posed_eyes(), self.station.scenario.nominal_board_pose())
        self.plan_afresh()
        return self.fix

    def scene(self) -> SceneFrames:
        """The scene as the robot knows it: the modelled feeder and table, the board where it was seen."""
        if self.fix is None:
            return self._frames
        return self._frames.with_board_pose(self.fix.X_WB, self._X_WB_plant)

    def plan_afresh(self) -> None:
        """Drop every plan made so far and plan from `scene` (between moves, with the arm at
        home: it is set at rest at the new plans' start, as at start-up)."""
        self.planner = ColumnPlanner(self.scene())
        self.driver = ArmDriver(self.station, self.simulator, self.planner.model)
        self.driver.place(self.planner.home)

    def _posed_eyes(self):
        """The picture context, with every body where the simulation has it."""
        q = self.station.plant.GetPositions(self.station.plant_context(self.context))
        self.station.plant.SetPositions(self.station.plant_context(self._eyes), q)
        return self._eyes

    @property
    def meshcat_url(self) -> str | None:
        return self.meshcat.web_url() if self.meshcat is not None else None

    # -- the body protocol ---------------------------------------------------
    def person_drop(self, column: int, colour: int) -> None:
        """The person drops a chip through slot `column` and it settles (simulated); where it
        went is for the camera to tell (`look`)."""
        self.station.chips.drop(self.simulator, column, colour)

    def look(self) -> VisionResult:
        """Read the board from the robot camera's current picture."""
        image = render_state(self.station, self._posed_eyes(), "robot")
        g = self.station.geometry
        return read_board(image, g.rows, g.columns, "robot", g)

    def robot_move(self, board: Board, column: int, colour: int) -> MoveReport:
        """Pick a chip of `colour` from the feeder and drop it into `column` of `board` (the board
        as the caller keeps it); the camera says where it went."""
        t0 = time.perf_counter()
        report = MoveReport(False, None, None, "", 0.0)

        def done(message: str, seen: Board | None = None, landed: int | None = None) -> MoveReport:
            report.ok, report.message = landed == column and not message, message
            report.landed_column, report.seen_board = landed, seen
            report.wall_s = time.perf_counter() - t0
            return report

        if not board.can_drop(column):
            return done(f"column {column} is full or not on the board")
        misses = 0
        while True:
            try:
                plan = self.planner.plan(column)
            except (IkError, PlanningError) as e:
                return done(f"I cannot plan a safe move to column {column}: {e}")
            chip = self._chip_in_cradle(colour)
            report.executions.append(self.driver.run(plan, chip, lambda p: self.planner.slot_line_distance(column, p)))
            grasp = self.station.hand.last_grasp
            assert grasp is not None and grasp.chip == chip, "the arm's move never switched the suction on"
            report.grasps.append(grasp)
            if not grasp.held:
                if sum(not g.held for g in report.grasps) == GRASP_TRIES:  # the chip is still in the cradle
                    return done(f"I could not take hold of my {NAME[colour]} chip in the feeder in {GRASP_TRIES} "
                                f"tries ({grasp}); please put it back in the feeder's cradle", self.look().board)
                report.retried.append(f"My suction cup did not take hold of my chip in the feeder ({grasp}), "
                                      "so I planned the pick again and tried once more.")
                self.plan_afresh()
                continue
            self._cradle = None
            seen = self.look()
            if seen.board is None:
                return done(f"I dropped my chip toward column {column} but cannot read the board: {seen.reason}")
            landed = seen_drop(board, seen.board, colour).column
            if landed == column:
                return done("", seen.board, landed)
            if landed is not None:
                return done(f"I aimed at column {column} but my chip landed in column {landed}", seen.board, landed)
            if seen.board != board:
                return done(f"after my move to column {column} the board is not what I expected:\n"
                            + "\n".join(seen.board.to_text()), seen.board)
            # The chip is not on the board at all: tidy it away (the person's help) and try again.
            self.station.chips.park(self.context, chip)
            misses += 1
            if misses == DROP_TRIES:
                return done(f"my {NAME[colour]} chip missed column {column} {DROP_TRIES} times; please drop it for me",
                            seen.board)
            report.retried.append(f"My chip missed the board, so I tidied it away and tried column {column} again.")

    def _chip_in_cradle(self, colour: int) -> int:
        """The chip of `colour` in the feeder's cradle: the one left there, or the next one presented."""
        chips = self.station.chips
        if self._cradle is not None and chips[self._cradle].colour != colour:
            chips.park(self.context, self._cradle)
            self._cradle = None
        if self._cradle is None:
            self._cradle = chips.present(self.context, colour)
        return self._cradle

    def clear_board(self) -> None:
        """Every chip back to storage (the feeder's too), suction off."""
        self.station.hand.release(self.context)
        for chip in self.station.chips:
            if not self.station.chips.is_parked(self.context, chip.index):
                self.station.chips.park(self.context, chip.index)
        self._cradle = None

    def person_picture(self, board: Board | None = None) -> np.ndarray:
        """What the person sees: the live board (None) or a picture of any `board`."""
        if board is None:
            return render_state(self.station, self._posed_eyes(), "person")
        return board_picture(board, "person")
