"""The sway excitation of the paper's scenario S2 on the plant alone.

The trolley is driven open loop with u_s = -0.5 m/s for 2 s (cables held),
then all commands are zero: the platform swings freely (about 7.7 deg).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from cablerobot.fmu import Fmu
from cablerobot.paths import PLANT

OUTPUTS = ["s", "x_p", "z_p", "phi", "F1", "F2", "F1_meas", "constraint_residual"]


def run(t_end: float = 12.0, h: float = 0.01) -> dict:
    plant = Fmu(PLANT, "plant", echo=True).initialize()
    rows = []
    n = int(round(t_end / h))
    for k in range(n + 1):
        t = k * h
        plant.set({"u_s": -0.5 if t < 2.0 else 0.0, "u_l1": 0.0, "u_l2": 0.0})
        rows.append([t, *plant.get(OUTPUTS)])
        if k < n:
            plant.step(t, h)
    plant.free()
    a = np.array(rows)
    return {name: a[:, i] for i, name in enumerate(["t"] + OUTPUTS)}


def report(r: dict) -> list[tuple[str, str, str]]:
    largest = math.degrees(np.max(np.abs(r["phi"])))
    return [
        ("largest sway before t_on = 5.5 s", f"{math.degrees(np.max(np.abs(r['phi'][r['t'] < 5.5]))):.2f} deg", "about 7.7 deg (paper: 7.3)"),
        ("largest sway over the run", f"{largest:.2f} deg", "-"),
        ("largest constraint residual", f"{np.max(r['constraint_residual']):.1e} m", "< 1e-9 m"),
    ]


def plot(r: dict, out: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    ax[0].plot(r["t"], np.degrees(r["phi"]), label="sway angle phi")
    ax[0].set_ylabel("phi [deg]")
    ax[1].plot(r["t"], r["s"], label="trolley s")
    ax[1].plot(r["t"], r["x_p"], "--", label="platform x_p")
    ax[1].set_ylabel("position [m]")
    ax[2].plot(r["t"], r["F1_meas"], ".", ms=1.5, alpha=0.5, label="F1 measured")
    ax[2].plot(r["t"], r["F1"], label="F1")
    ax[2].plot(r["t"], r["F2"], label="F2")
    ax[2].set_ylabel("tension [N]")
    ax[2].set_xlabel("t [s]")
    for a in ax:
        a.axvline(2.0, color="k", ls=":", lw=0.8)
        a.grid(True, alpha=0.3)
        a.legend(loc="best", fontsize=8)
    fig.suptitle("Plant alone: sway excitation of scenario S2 (u_s = -0.5 m/s for 2 s)")
    fig.tight_layout()
    path = out / "plant_sway_excitation.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
