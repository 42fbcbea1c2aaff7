"""Task functions for test_campaigns.py that misbehave on purpose; a module
of its own so that Dask workers can import it (they inherit sys.path)."""

from __future__ import annotations

import os
from pathlib import Path

from campaign import worker


def die_once(task: dict) -> dict:
    """Kill the worker process the first time (marker file absent), then run the task."""
    marker = Path(task["die_marker"])
    if not marker.exists():
        marker.write_text(str(os.getpid()))
        os._exit(17)
    return worker.run_task(task)
