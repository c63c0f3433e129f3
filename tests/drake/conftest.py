"""The Drake half of the suite: every test here is marked ``drake`` and shares one
scene of each kind per session (building a station takes seconds, and every
test that builds its own makes the suite slower, not truer).

Tests that change a shared object's state put it back (``clear_board``, a
fresh context) before they assert anything.
"""
from __future__ import annotations

from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    for item in items:
        if HERE in Path(str(item.fspath)).resolve().parents:
            item.add_marker(pytest.mark.drake)


@pytest.fixture(scope="session")
def station():
    """The scene without Baxter (chips, board, table, feeder, cameras)."""
    from c4drake.sim.station import build_station

    return build_station(with_robot=False)


@pytest.fixture(scope="session")
def robot_station():
    """The scene with Baxter and its suction welds."""
    from c4drake.sim.station import build_station

    return build_station(with_robot=True)


@pytest.fixture(scope="session")
def robot():
    """The whole robot (station, arm planning, camera); it locates the board with its camera."""
    from c4drake.robot import Robot

    return Robot()


@pytest.fixture(scope="session")
def renderer():
    """Pictures of arbitrary boards (a robot-less scene with spare chips)."""
    from c4drake.perceive.render import Renderer

    return Renderer()
