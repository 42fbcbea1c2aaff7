"""Runs the scenarios, prints their metrics as tables, writes the figures."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import plant_sway  # noqa: E402


def table(title: str, rows: list[tuple[str, str, str]]) -> str:
    w0 = max(len(r[0]) for r in rows + [("metric", "", "")])
    w1 = max(len(r[1]) for r in rows + [("", "measured", "")])
    lines = [title, f"  {'metric':<{w0}}  {'measured':<{w1}}  expected"]
    lines += [f"  {a:<{w0}}  {b:<{w1}}  {c}" for a, b, c in rows]
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default="out", help="folder for the figures")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    r = plant_sway.run()
    print(table("Plant alone, sway excitation of S2", plant_sway.report(r)))
    print(f"  figure: {plant_sway.plot(r, out)}")


if __name__ == "__main__":
    main()
