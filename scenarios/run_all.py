"""Runs the scenarios S1-S4 and the plant alone, prints their tables and
writes the figures (`--out out`).

The same as `python -m cablerobot.scenarios`; kept as a script because it is
the command the documentation gives.
"""

from cablerobot.paths import FmuMissing
from cablerobot.scenarios.__main__ import main

if __name__ == "__main__":
    try:
        main()
    except FmuMissing as e:
        raise SystemExit(str(e)) from None
