"""Runs the scenarios, prints their metrics as tables, writes the figures.

The plant alone (sway excitation of S2), then the co-simulations of the
paper's three experiments S1, S2, S3 and of S4, targets sent at run time
(plant and controller FMU coupled with a 10 ms communication step, see
`fmus.cosimulate`).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import plant_sway  # noqa: E402
import s1_orientation  # noqa: E402
import s2_sway  # noqa: E402
import s3_tracking  # noqa: E402
import s4_waypoints  # noqa: E402

SCENARIOS = {
    "S1": ("S1 platform orientation (paper Fig. 3)", s1_orientation),
    "S2": ("S2 sway damping, DAE- against ODE-based LQR (paper Fig. 6)", s2_sway),
    "S3": ("S3 trajectory tracking, feedforward / LTI / LTV / online (paper Fig. 7)", s3_tracking),
    "S4": ("S4 waypoints from the inputs at run time, LTI / LTV / online", s4_waypoints),
}


def table(title: str, rows: list[tuple[str, str, str]]) -> str:
    w0 = max(len(r[0]) for r in rows + [("metric", "", "")])
    w1 = max(len(r[1]) for r in rows + [("", "measured", "")])
    lines = [title, f"  {'metric':<{w0}}  {'measured':<{w1}}  expected"]
    lines += [f"  {a:<{w0}}  {b:<{w1}}  {c}" for a, b, c in rows]
    return "\n".join(lines)


def markdown_table(rows: list[tuple[str, str, str]]) -> str:
    lines = ["| metric | measured | expected |", "|---|---|---|"]
    lines += [f"| {a} | {b} | {c} |" for a, b, c in rows]
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default="out", help="folder for the figures")
    ap.add_argument("--only", nargs="*", choices=["plant", *SCENARIOS], help="run only these parts")
    ap.add_argument("--markdown", action="store_true", help="also print the tables as Markdown")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    only = set(args.only or ["plant", *SCENARIOS])

    if "plant" in only:
        r = plant_sway.run()
        print(table("Plant alone, sway excitation of S2", plant_sway.report(r)))
        print(f"  figure: {plant_sway.plot(r, out)}")

    for key, (title, module) in SCENARIOS.items():
        if key not in only:
            continue
        t0 = time.perf_counter()
        runs = module.run_all()
        rows = module.metrics(runs)
        print()
        print(table(title, rows))
        print(f"  figure: {module.plot(runs, out)}  ({time.perf_counter() - t0:.1f} s)")
        if args.markdown:
            print()
            print(markdown_table(rows))


if __name__ == "__main__":
    main()
