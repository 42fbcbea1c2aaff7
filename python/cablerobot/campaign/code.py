"""This package as a zip, for workers and schedulers that do not have it.

`digest()` is a digest of the package's Python sources (names and bytes),
computed the same way from the files on the client and from the zip on a
worker, so that a worker can tell whether it runs the campaign's code
(`worker.run_task` refuses a task of other code).
"""

from __future__ import annotations

import functools
import hashlib
import zipfile
from importlib import resources
from pathlib import Path

PACKAGE = "cablerobot"
_EPOCH = (1980, 1, 1, 0, 0, 0)  # fixed member times: the same sources give the same zip


def _walk(node, prefix: str):
    for child in sorted(node.iterdir(), key=lambda c: c.name):
        name = f"{prefix}/{child.name}"
        if child.is_dir():
            if child.name != "__pycache__":
                yield from _walk(child, name)
        elif child.name.endswith(".py"):
            yield name, child.read_bytes()


def sources() -> list[tuple[str, bytes]]:
    """(path in the zip, bytes) of every Python source of the package, sorted."""
    return list(_walk(resources.files(PACKAGE), PACKAGE))


@functools.cache
def digest() -> str:
    h = hashlib.sha256()
    for name, data in sources():
        h.update(name.encode() + b"\0" + hashlib.sha256(data).digest())
    return h.hexdigest()[:16]


def archive(directory: str | Path) -> Path:
    """Write `cablerobot-code-<digest>.zip` into `directory`; Dask's
    `UploadFile` puts it on the worker's path and imports the package."""
    path = Path(directory) / f"{PACKAGE}-code-{digest()}.zip"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in sources():
            z.writestr(zipfile.ZipInfo(name, _EPOCH), data)
    return path
