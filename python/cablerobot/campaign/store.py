"""The campaign's journal: one CSV row per finished task, appended as it
completes.

Each row is written with one `write` of a whole line, flushed and synced, so
a run killed at any instant leaves at most a torn last line; `Journal`
drops it on opening (and truncates the file there, so that the next row
starts on a line of its own). Floats are written with `repr`, which reads
back bit for bit. Only the process that drives the campaign writes; a lock
keeps a second one off the same folder.
"""

from __future__ import annotations

import csv
import fcntl
import io
import math
import os
from pathlib import Path

import numpy as np

FINISHED = ("ok", "failed")  # "lost" (worker died twice, unexpected error) is retried by a rerun


def _cell(v) -> str:
    if v is None:
        return ""
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, (float, np.floating)):
        return repr(float(v))  # shortest string that reads back to the same double
    if isinstance(v, np.integer):
        return str(int(v))
    return " ".join(str(v).split())  # one physical line per row


def parse(v: str):
    """A journal cell back to int, float, bool or str."""
    if v == "":
        return None
    if v in ("true", "false"):
        return v == "true"
    try:
        return int(v)
    except ValueError:
        pass
    try:
        return float(v)
    except ValueError:
        return v


class Journal:
    """Append-only CSV of result rows with a fixed header."""

    def __init__(self, path: Path, columns: list[str]):
        self.path = Path(path)
        self.columns = list(columns)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._lockf = open(self.path.parent / f".{self.path.stem}.lock", "w")
        try:
            fcntl.flock(self._lockf, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            self._lockf.close()
            raise SystemExit(f"{self.path.parent} is in use by another campaign run") from None
        self._repair()
        self.rows = self._read()
        new = not self.path.exists() or self.path.stat().st_size == 0
        self._f = open(self.path, "a", newline="")
        if new:
            self._write(self.columns)

    def _repair(self) -> None:
        """Drop a torn last line (a run killed while writing it)."""
        if not self.path.exists():
            return
        data = self.path.read_bytes()
        if data and not data.endswith(b"\n"):
            with open(self.path, "r+b") as f:
                f.truncate(data.rfind(b"\n") + 1)

    def _read(self) -> list[dict]:
        if not self.path.exists() or self.path.stat().st_size == 0:
            return []
        with open(self.path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader)
            if header != self.columns:
                raise SystemExit(
                    f"{self.path} was written with other columns ({', '.join(header)}); use another --out folder"
                )
            return [dict(zip(header, map(parse, r))) for r in reader if len(r) == len(header)]

    def _write(self, cells: list[str]) -> None:
        buf = io.StringIO()
        csv.writer(buf, lineterminator="\n").writerow(cells)
        self._f.write(buf.getvalue())
        self._f.flush()
        os.fsync(self._f.fileno())

    def finished(self) -> dict[str, dict]:
        """id -> the last finished row of each task."""
        return {r["id"]: r for r in self.rows if r.get("status") in FINISHED}

    def append(self, row: dict) -> None:
        self._write([_cell(row.get(c)) for c in self.columns])
        self.rows.append({c: parse(_cell(row.get(c))) for c in self.columns})

    def close(self) -> None:
        self._f.close()
        self._lockf.close()


def read_rows(path: Path, columns: list[str]) -> list[dict]:
    """The complete rows of a journal, without taking its lock (a run may be writing it)."""
    path = Path(path)
    if not path.exists():
        return []
    data = path.read_text()
    lines = data[: data.rfind("\n") + 1].splitlines()  # without a torn last line
    if not lines:
        return []
    rows = list(csv.reader(lines))
    if rows[0] != columns:
        raise SystemExit(f"{path} was written with other columns ({', '.join(rows[0])})")
    return [dict(zip(columns, map(parse, r))) for r in rows[1:] if len(r) == len(columns)]


def write_table(path: Path, rows: list[dict], columns: list[str]) -> Path:
    """A plain CSV of `rows` (same cell format as the journal)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for r in rows:
        w.writerow([_cell(r.get(c)) for c in columns])
    Path(path).write_text(buf.getvalue())
    return Path(path)


def finite(*values) -> bool:
    return all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in values)
