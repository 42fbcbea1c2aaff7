"""Runs the scenarios S1-S4 and the plant alone, prints their tables and
writes the figures (`--out out`).

The same as `python -m cablerobot.scenarios`; kept as a script because it is
the command the documentation gives.
"""

from cablerobot.scenarios.__main__ import main

if __name__ == "__main__":
    main()
