"""Writes target/ssp/CableRobotS3.ssp, scenario S3 as an SSP file
(`--check` also runs it in fmpy's SSP master).

The same as `python -m cablerobot.ssp`; kept as a script because it is the
command the documentation gives.
"""

from cablerobot.ssp import main

if __name__ == "__main__":
    main()
