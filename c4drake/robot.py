"""The robot's body as the dialogue and the game runner use it: one Drake
station simulation with the arm, the cameras and vision behind five methods.

The robot knows the board only through its camera: at start-up it locates the
board (unless `known_board`), plans its column moves to the slots it measured,
and after every move of its own it reads the board and compares it with the
move it meant to make. A chip that misses the board is tidied away and the
move retried once; any other mismatch is reported with what the camera saw,
never silently accepted.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from pydrake.geometry import Meshcat
from pydrake.math import RigidTransform

from c4drake.game.board import NAME, Board
from c4drake.game.rules import RuleSet
from c4drake.perceive.localise import BoardFix, locate
from c4drake.perceive.render import board_picture, render_state
from c4drake.perceive.vision import VisionResult, read_board
from c4drake.sim.errors import ColumnFullError
from c4drake.sim.station import build_station
from planning.execute import ArmDriver, Execution, without_rendering
from planning.ik import IkError
from planning.planner import ColumnPlanner, PlanningError
from planning.scene_frames import board_body_pose, frames_from_plant

RETRIES = 1     # extra attempts when a chip misses the board entirely


@dataclass
class MoveReport:
    """How a robot move went, as the robot itself can tell (camera + arm).

    landed_column: where the camera saw the new chip (None when it saw none or
    could not read the board). execution: the arm's own measurements (release
    error, the plant's cell of the chip) for checks and benchmarks.
    """
    ok: bool
    landed_column: int | None
    seen_board: Board | None
    message: str
    wall_s: float
    attempts: int = 1
    executions: list[Execution] = field(default_factory=list)


class Robot:
    """Baxter in the Drake scene, with camera-checked moves (see the module docstring).

    rules: the rule set in play, kept for callers (the body does not judge games).
    known_board: plan to the board pose in the model instead of locating it.
    board_pose: where the board really stands (tests move it; default the model's).
    """

    def __init__(self, rules: RuleSet | None = None, meshcat: bool = False, known_board: bool = False,
                 board_pose: RigidTransform | None = None):
        self.rules = rules
        self.meshcat = Meshcat() if meshcat else None
        self.station = build_station(meshcat=self.meshcat, board_pose=board_pose)
        self.context = self.station.create_context()
        without_rendering(self.station, self.context)
        # Pictures come from a second context of the same diagram, posed like the
        # simulation's before each shot (the simulating context has no renderer).
        self._eyes = self.station.diagram.CreateDefaultContext()
        self.simulator = self.station.make_simulator(self.context)
        plant_context = self.station.plant_context(self.context)
        self._frames = frames_from_plant(self.station.plant, self.station.scene_graph, plant_context)
        self._X_WB_plant = board_body_pose(self.station.plant, plant_context)
        self.board = Board(self.station.geometry.rows, self.station.geometry.columns)
        self.fix: BoardFix | None = None
        self.planner = ColumnPlanner(self._frames)
        self.driver = ArmDriver(self.station, self.simulator, self.planner.model)
        self.driver.place(self.planner.home)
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
        self.planner = ColumnPlanner(self._frames.with_board_pose(self.fix.X_WB, self._X_WB_plant))
        self.driver = ArmDriver(self.station, self.simulator, self.planner.model)
        self.driver.place(self.planner.home)
        return self.fix

    def _posed_eyes(self):
        """The picture context, with every body where the simulation has it."""
        q = self.station.plant.GetPositions(self.station.plant_context(self.context))
        self.station.plant.SetPositions(self.station.plant_context(self._eyes), q)
        return self._eyes

    @property
    def meshcat_url(self) -> str | None:
        return self.meshcat.web_url() if self.meshcat is not None else None

    # -- the body protocol ---------------------------------------------------
    def person_drop(self, column: int, colour: int) -> tuple[int, int] | None:
        """The person drops a chip: it falls through slot `column` and settles (simulated)."""
        if not self.board.can_drop(column):
            raise ColumnFullError(f"column {column} is full or not on the board")
        cell = self.station.chips.drop(self.simulator, column, colour)
        if cell is not None:
            self.board.drop(cell[1], colour)
        return cell

    def look(self) -> VisionResult:
        """Read the board from the robot camera's current picture."""
        image = render_state(self.station, self._posed_eyes(), "robot")
        return read_board(image, self.board.rows, self.board.columns, "robot", self.station.geometry)

    def robot_move(self, column: int, colour: int) -> MoveReport:
        """Pick a chip of `colour` from the feeder, drop it into `column`, check by camera."""
        t0 = time.perf_counter()
        if not self.board.can_drop(column):
            return MoveReport(False, None, None, f"column {column} is full or not on the board",
                              time.perf_counter() - t0)
        try:
            plan = self.planner.plan(column)
        except (IkError, PlanningError) as e:
            return MoveReport(False, None, None, f"I cannot plan a safe move to column {column}: {e}",
                              time.perf_counter() - t0)
        expected = self.board.copy()
        expected.drop(column, colour)
        executions: list[Execution] = []
        for attempt in range(1, RETRIES + 2):
            chip = self.station.chips.present(self.context, colour)
            executions.append(self.driver.run(plan, chip, lambda p: self.planner.slot_line_distance(column, p)))
            seen = self.look()
            if seen.board is not None and seen.board == expected:
                self.board = expected
                return MoveReport(True, column, seen.board, "", time.perf_counter() - t0, attempt, executions)
            if seen.board is None:
                return MoveReport(False, None, None,
                                  f"I dropped my chip toward column {column} but cannot read the board: {seen.reason}",
                                  time.perf_counter() - t0, attempt, executions)
            landed = self._new_chip_column(seen.board, colour)
            if landed is not None:
                self.board.drop(landed, colour)
                ok = seen.board == self.board
                return MoveReport(False, landed, seen.board,
                                  f"I aimed at column {column} but my chip landed in column {landed}"
                                  + ("" if ok else "; the board also differs elsewhere from what I expected"),
                                  time.perf_counter() - t0, attempt, executions)
            if seen.board != self.board:
                return MoveReport(False, None, seen.board,
                                  f"after my move to column {column} the board is not what I expected:\n"
                                  + "\n".join(seen.board.to_text()), time.perf_counter() - t0, attempt, executions)
            # The chip is not on the board at all: tidy it away (the person's help) and retry.
            self.station.chips.park(self.context, chip)
        return MoveReport(False, None, self.board.copy(),
                          f"my {NAME[colour]} chip missed column {column} {RETRIES + 1} times; please drop it for me",
                          time.perf_counter() - t0, RETRIES + 1, executions)

    def _new_chip_column(self, seen: Board, colour: int) -> int | None:
        """The column where `seen` has exactly one more chip of `colour` than the logical board."""
        for c in range(seen.columns):
            trial = self.board.copy()
            if trial.can_drop(c):
                trial.drop(c, colour)
                if trial == seen:
                    return c
        return None

    def clear_board(self) -> None:
        """Every chip back to storage, suction off; the logical board empties."""
        self.station.hand.release(self.context)
        for chip in self.station.chips:
            if not self.station.chips.is_parked(self.context, chip.index):
                self.station.chips.park(self.context, chip.index)
        self.board = Board(self.board.rows, self.board.columns)

    def person_picture(self, board: Board | None = None) -> np.ndarray:
        """What the person sees: the live board (None) or a picture of any `board`."""
        if board is None:
            return render_state(self.station, self._posed_eyes(), "person")
        return board_picture(board, "person")
