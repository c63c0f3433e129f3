"""Writing files so that a crash, a full disk or a read-only folder never loses what was there.

Everything the project keeps (rules files, notes of a half-taught rule, reports,
transcripts) is written through :func:`write_text`: the text goes to a temporary
file beside the target, is flushed to the disk and read back, and only then
replaces the old file in one atomic rename. A failure leaves the old file as it
was and raises ``OSError`` with a message that names the file.
"""
from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any


def why_unwritten(e: OSError, folder: Path) -> str:
    """Why nothing could be written in ``folder``, in words: a file standing where a folder must be
    is named (the system says only 'File exists' or 'Not a directory')."""
    try:
        for step in reversed((folder, *folder.parents)):
            if step.exists() and not step.is_dir():
                return f"{step} is a file, not a folder"
    except OSError:
        pass
    return str(e.strerror or e)


def write_text(path: str | Path, text: str) -> None:
    """Replace ``path``'s contents with ``text`` atomically, checked by reading it back."""
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        if path.is_dir():
            raise IsADirectoryError(21, "Is a directory", str(path))
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as e:
        raise OSError(e.errno, f"cannot write {path}: {why_unwritten(e, path.parent)}") from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        if Path(tmp).read_text(encoding="utf-8") != text:
            raise OSError(5, "what was written did not read back the same")
        os.replace(tmp, path)
    except OSError as e:
        Path(tmp).unlink(missing_ok=True)
        raise OSError(e.errno, f"cannot write {path}: {e.strerror or e}") from None


def beside(path: Path, suffix: str) -> Path:
    """The file kept beside ``path`` with ``suffix``: ``game.json`` keeps its notes in
    ``game.progress.json``; a name without ``.json`` keeps its whole name (``b.-2`` in
    ``b.-2.progress.json``, not in ``b.progress.json``, which is ``b.json``'s)."""
    base = path.stem if path.suffix == ".json" else path.name
    return path.with_name(base + suffix)


def write_json(path: str | Path, data: Any) -> None:
    """``write_text`` of ``data`` as indented JSON, one trailing newline."""
    write_text(path, json.dumps(data, indent=1) + "\n")
