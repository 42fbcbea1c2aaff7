"""Where the package finds the repository's files.

The packaged FMUs are in `target/fmu/` of the repository (`cargo xtask
fmu`); `CABLEROBOT_FMU_DIR` points elsewhere. On a campaign's workers the
FMUs arrive as bytes and none of these paths is used.
"""

from __future__ import annotations

import os
from pathlib import Path

# python/cablerobot/paths.py -> the repository (the package is installed in editable mode)
ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = Path(os.environ.get("CABLEROBOT_FMU_DIR") or ROOT / "target" / "fmu")

PLANT = "CableRobotPlant"
CONTROLLER = "CableRobotController"
CRANE = "OverheadCrane"


def fmu_path(model: str) -> Path:
    """The packaged FMU of `model` (its modelIdentifier)."""
    return FMU_DIR / f"{model}.fmu"


class FmuMissing(FileNotFoundError):
    """An FMU that has not been built."""


def require_fmu(model: str) -> Path:
    """The path of the packaged FMU, or FmuMissing saying how to build it."""
    path = fmu_path(model)
    if not path.is_file():
        try:
            shown = path.relative_to(ROOT)
        except ValueError:
            shown = path
        raise FmuMissing(f"{model} FMU not found at {shown} (build it with `cargo xtask fmu`)")
    return path
