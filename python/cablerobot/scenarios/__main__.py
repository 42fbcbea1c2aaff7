"""`python -m cablerobot.scenarios --out out`: runs the scenarios, prints
their metrics as tables next to the expected values, writes the figures.

The plant alone (sway excitation of S2), then the co-simulations of the
paper's three experiments S1, S2, S3 and of S4, targets sent at run time
(plant and controller FMU coupled with a 10 ms communication step, see
`cablerobot.cosim.cosimulate`).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from cablerobot.paths import FmuMissing
from cablerobot.scenarios import SCENARIOS, plant_sway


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


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(prog="python -m cablerobot.scenarios", description=__doc__)
    ap.add_argument("--out", default="out", help="folder for the figures")
    ap.add_argument("--only", nargs="*", choices=["plant", *SCENARIOS], help="run only these parts")
    ap.add_argument("--markdown", action="store_true", help="also print the tables as Markdown")
    args = ap.parse_args(argv)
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
    try:
        main()
    except FmuMissing as e:
        raise SystemExit(str(e)) from None
