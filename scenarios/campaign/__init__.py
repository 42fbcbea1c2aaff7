"""Campaigns of co-simulations on Dask: the LQR Pareto front of S2 and the
Monte-Carlo robustness of S3.

`python -m scenarios.campaign pareto|montecarlo|rerun|bench|throughput ...`
(see `cli.py`). Each task is one co-simulation of the plant and controller
FMU, built from the scenario's own `definition()` (`s2_sway.py`,
`s3_tracking.py`), so the campaigns follow when a scenario changes.

The modules import the scenario scripts as flat modules (`fmus`,
`s2_sway`, ...), as `run_all.py` does: the folder above this package goes on
`sys.path` here, before any of them is imported. Dask workers started from
this process inherit that path; remote workers get the same layout as an
uploaded zip (`runner.code_archive`).
"""

from __future__ import annotations

import sys
from pathlib import Path

_SCENARIOS = str(Path(__file__).resolve().parents[1])
if _SCENARIOS not in sys.path:
    sys.path.insert(0, _SCENARIOS)
