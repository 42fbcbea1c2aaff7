#!/usr/bin/env python3
"""Wall-clock time of one S3 co-simulation (20 s, both FMUs, fmpy, 10 ms
steps, the master of `cablerobot.cosim`) per controller mode: the median
and range of `--repeat` runs, instantiation and initialisation included.

    python benchmarks/cosim.py [--repeat 5]
"""

from __future__ import annotations

import argparse
import statistics
import time

from cablerobot.scenarios import s3_tracking


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    for label, mode in s3_tracking.CONTROLLERS.items():
        times = []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            s3_tracking.run(mode)
            times.append(time.perf_counter() - t0)
        print(f"S3 {label} (controller = {mode}): median {statistics.median(times):.3f} s, range {min(times):.3f}-{max(times):.3f} s")


if __name__ == "__main__":
    main()
