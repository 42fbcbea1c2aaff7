"""Scenario S1: platform orientation (paper Fig. 3).

Plant at its default pose; controller on the fixed-trolley variant with the
reference delta_p,d = 5 deg, z_p,d = 5.53 m and the weights of paper
Eqs. (22)-(23). Run twice, with the LQR on the Maggi/QR projection
(controller = 1) and the descriptor LQR of Bender and Laub (controller = 3),
0-90 s.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from cablerobot.cosim import H, q_r_parameters, run_pair
from cablerobot.plotting import setup_matplotlib

T_END = 90.0
DELTA_P_D = math.radians(5.0)
Q = [1.87, 7.95, 6.03, 2.58, 2.03, 0.20, 1.59, 6.15, 2.68, 1.23]  # [l1, l2, x_p, z_p, delta_p, ...']
R = [8000.0, 8000.0]
CONTROLLERS = {"Maggi/QR LQR": 1, "descriptor LQR": 3}

PLANT_PARAMS = {"noise_seed": 1}
PLANT_OUTPUTS = ["s", "l1", "l2", "x_p", "z_p", "delta_p", "F1", "F2", "phi"]
CONTROLLER_OUTPUTS = [
    "u_s", "u_l1", "u_l2", "u_l1_ff", "u_l2_ff",
    "delta_p_est", "x_p_est", "l1_est", "l2_est",
    "delta_p_d", "x_p_d", "z_p_d", "l1_d", "l2_d",
]  # fmt: skip

# docs/scenarios.md (reference with exact state feedback) and the paper
EXPECTED = {"delta_p_10": 1.43, "delta_p_45": 3.87, "delta_p_80": 4.62, "x_p_d": 15.98424, "l1_d": 5.30711, "l2_d": 5.39426}


def controller_parameters(controller: int) -> dict:
    return {
        "model_variant": 1,
        "controller": controller,
        "delta_p_d_end": DELTA_P_D,
        "z_p_d_end": 5.53,
        **q_r_parameters(Q, R),
    }


def run(controller: int = 1, t_end: float = T_END, h: float = H) -> dict:
    """One run; arrays by name (plant's exact outputs, controller outputs)."""
    return run_pair(
        PLANT_PARAMS,
        controller_parameters(controller),
        t_end,
        PLANT_OUTPUTS,
        CONTROLLER_OUTPUTS,
        h=h,
    )


def run_all(t_end: float = T_END) -> dict:
    return {label: run(c, t_end) for label, c in CONTROLLERS.items()}


def at(r: dict, name: str, t: float) -> float:
    return float(np.interp(t, r["t"], r[name]))


def deg(x):
    return np.degrees(x)


def metrics(runs: dict) -> list[tuple[str, str, str]]:
    rows = []
    for label, r in runs.items():
        d = deg(r["delta_p"])
        rows += [
            (f"{label}: delta_p at 10 s", f"{deg(at(r, 'delta_p', 10)):.2f} deg", f"{EXPECTED['delta_p_10']} deg"),
            (f"{label}: delta_p at 45 s", f"{deg(at(r, 'delta_p', 45)):.2f} deg", f"{EXPECTED['delta_p_45']} deg (paper: 5 deg reached after 45 s)"),
            (f"{label}: delta_p at 80 s", f"{deg(at(r, 'delta_p', 80)):.2f} deg", f"{EXPECTED['delta_p_80']} deg"),
            (f"{label}: largest delta_p", f"{d.max():.3f} deg", "<= 5 deg (no overshoot)"),
            (f"{label}: largest fall of delta_p", f"{max(0.0, float(np.max(np.maximum.accumulate(d) - d))):.3f} deg", "0 (monotone rise)"),
            (f"{label}: estimated delta_p at 80 s", f"{deg(at(r, 'delta_p_est', 80)):.2f} deg", "close to the true value"),
            (f"{label}: x_p shift at 90 s", f"{100 * (r['x_p'][-1] - r['x_p'][0]):.2f} cm", "about -1.6 cm"),
            (f"{label}: x_p,d / l1,d / l2,d", f"{r['x_p_d'][-1]:.5f} / {r['l1_d'][-1]:.5f} / {r['l2_d'][-1]:.5f} m", f"{EXPECTED['x_p_d']} / {EXPECTED['l1_d']} / {EXPECTED['l2_d']} m"),
        ]  # fmt: skip
    if len(runs) == 2:
        a, b = runs.values()
        diff = float(np.max(np.abs(deg(a["delta_p"]) - deg(b["delta_p"]))))
        rows.append(("largest delta_p difference of the two", f"{diff:.1e} deg", "small (paper: nearly similar results)"))
    return rows


def plot(runs: dict, out: Path) -> Path:
    plt = setup_matplotlib()
    fig, ax = plt.subplots(2, 2, figsize=(8, 5.6), sharex=True)
    styles = ["-", "--"]
    for (label, r), ls in zip(runs.items(), styles):
        t = r["t"]
        ax[0, 0].plot(t, deg(r["delta_p"]), ls, label=f"{label}, true")
        ax[0, 0].plot(t, deg(r["delta_p_est"]), ls, lw=0.6, alpha=0.7, label=f"{label}, estimated")
        ax[0, 1].plot(t, 100 * (r["x_p"] - r["x_p"][0]), ls, label=label)
        ax[1, 0].plot(t, r["l1"], ls, label=label)
        ax[1, 1].plot(t, r["l2"], ls, label=label)
    first = next(iter(runs.values()))
    ax[0, 0].plot(first["t"], deg(first["delta_p_d"]), "k:", lw=0.8, label="desired")
    ax[0, 0].set_ylabel("delta_p [deg]")
    ax[0, 1].set_ylabel("x_p - x_p(0) [cm]")
    ax[1, 0].set_ylabel("l1 [m]")
    ax[1, 1].set_ylabel("l2 [m]")
    for a in ax.flat:
        a.axvline(0.0, color="k", ls="--", lw=0.8)
        a.legend(loc="best")
    for a in ax[1]:
        a.set_xlabel("t [s]")
    fig.suptitle("S1 platform orientation: delta_p,d = 5 deg, fixed trolley (cf. paper Fig. 3)", fontsize=9)
    fig.tight_layout()
    path = Path(out) / "s1_orientation.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
