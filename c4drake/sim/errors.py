"""What the scene refuses: operations that cannot be done in it."""
from __future__ import annotations


class StationError(ValueError):
    """A scene operation that cannot be done (full column, no chip left, no robot)."""


class ColumnFullError(StationError):
    """The measured state shows the column already holds `rows` chips."""
