"""`python -m scenarios.campaign ...` (or `python -m campaign` from scenarios/)."""

import sys
from pathlib import Path

# One module name for the package, whichever way it was started: tasks and the
# worker plugin are pickled by reference as `campaign.*`.
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from campaign.cli import main  # noqa: E402

if __name__ == "__main__":
    main()
