"""Where the dialogue keeps what it learns: the user's data directory."""
from __future__ import annotations

import os
from pathlib import Path


def data_dir() -> Path:
    """``$XDG_DATA_HOME/c4drake`` or ``~/.local/share/c4drake`` (the XDG default)."""
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "c4drake"


def games_dir() -> Path:
    """The library of saved games (`dialogue.library`): one rules file per game taught."""
    return data_dir() / "games"


def pictures_dir() -> Path:
    return data_dir() / "pictures"
