"""Scenario S2: sway damping, DAE-based against ODE-based LQR (paper Fig. 6).

For 0 <= t < 2 s the trolley is driven open loop through the controller's
manual input (u_s_manual = -0.5 m/s, cables held), then the manual commands
are zero until t_on = 5.5 s, when the controller takes over and holds the
position it estimates at that instant (hold_at_on). DAE-based: LQR on the
synchronous-cables variant (controller = 1, model_variant = 2, paper
Eqs. 26-27); ODE-based: LQR on the minimal coordinates [s, l, phi]
(controller = 4, paper Eqs. 28-29). 0-40 s.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from cablerobot.cosim import H, integral, q_r_parameters, run_pair
from cablerobot.plotting import setup_matplotlib

T_END = 40.0
T_ON = 5.5
T_EXCITE = 2.0
U_EXCITE = -0.5

DAE = {"controller": 1, "Q": [1.87, 7.95, 6.03, 2.58, 0.2, 1.6, 6.15, 2.69], "R": [30.0, 30.0]}
ODE = {"controller": 4, "Q": [0.0025, 2.168, 2.5274, 0.0024, 2.168, 0.0009], "R": [0.019, 2.4023]}
CONTROLLERS = {"DAE-based": DAE, "ODE-based": ODE}

PLANT_PARAMS = {"noise_seed": 1}
PLANT_OUTPUTS = ["s", "l1", "l2", "x_p", "z_p", "delta_p", "phi", "F1", "F2"]
CONTROLLER_OUTPUTS = ["u_s", "u_l1", "u_l2", "u_s_ff", "phi_est", "s_est", "x_p_est", "s_d", "x_p_d", "l1_d"]

# docs/scenarios.md: reference with exact state feedback, and the paper (lab robot)
EXPECTED = {
    "sway": 7.7,
    "sway_paper": 7.3,
    "DAE-based": {"E_u": 0.173, "E_phi": 0.0151},
    "ODE-based": {"E_u": 0.509, "E_phi": 0.0056},
    "E_u_ratio": 3.0,
    "E_u_ratio_paper": 3.5,
    "E_phi_ratio": 2.7,
    "E_phi_ratio_paper": 1.8,
}


def controller_parameters(spec: dict) -> dict:
    return {
        "model_variant": 2,
        "controller": spec["controller"],
        "t_on": T_ON,
        "hold_at_on": True,
        **q_r_parameters(spec["Q"], spec["R"]),
    }


EVENTS = {0.0: {"u_s_manual": U_EXCITE}, T_EXCITE: {"u_s_manual": 0.0}}


def definition(spec: dict = DAE, t_end: float = T_END) -> dict:
    """The co-simulation of one S2 run as the arguments of `cosim.run_pair` (the campaigns build theirs from it)."""
    return {
        "plant_params": dict(PLANT_PARAMS),
        "controller_params": controller_parameters(spec),
        "t_end": t_end,
        "plant_outputs": list(PLANT_OUTPUTS),
        "controller_outputs": list(CONTROLLER_OUTPUTS),
        "events": {t: dict(v) for t, v in EVENTS.items()},
    }


def run(spec: dict = DAE, t_end: float = T_END, h: float = H) -> dict:
    return run_pair(**definition(spec, t_end), h=h)


def run_all(t_end: float = T_END) -> dict:
    return {label: run(spec, t_end) for label, spec in CONTROLLERS.items()}


def energies(r: dict, t_on: float = T_ON, h: float = H) -> dict:
    """Largest sway before t_on; E_u, E_phi over [t_on, end] (true phi)."""
    t = r["t"]
    after = t >= t_on - 1e-9
    return {
        "sway": math.degrees(float(np.max(np.abs(r["phi"][t < t_on - 1e-9])))),
        "E_u": integral(t[after], r["u_s"][after] ** 2, h),
        "E_phi": integral(t[after], r["phi"][after] ** 2, h),
        "phi_end": math.degrees(float(np.max(np.abs(r["phi"][t >= t[-1] - 5.0])))),
    }


def metrics(runs: dict) -> list[tuple[str, str, str]]:
    e = {label: energies(r) for label, r in runs.items()}
    rows = []
    for label, m in e.items():
        x = EXPECTED[label]
        rows += [
            (f"{label}: largest sway before t_on", f"{m['sway']:.2f} deg", f"about {EXPECTED['sway']} deg (paper: {EXPECTED['sway_paper']})"),
            (f"{label}: E_u = int u_s^2 dt", f"{m['E_u']:.3f} m2/s", f"{x['E_u']} m2/s"),
            (f"{label}: E_phi = int phi^2 dt", f"{m['E_phi']:.4f} rad2 s", f"{x['E_phi']} rad2 s"),
            (f"{label}: largest sway over the last 5 s", f"{m['phi_end']:.3f} deg", "damped"),
        ]  # fmt: skip
    if "DAE-based" in e and "ODE-based" in e:
        d, o = e["DAE-based"], e["ODE-based"]
        rows += [
            ("E_u ratio ODE / DAE", f"{o['E_u'] / d['E_u']:.2f}", f"about {EXPECTED['E_u_ratio']} (paper: {EXPECTED['E_u_ratio_paper']})"),
            ("E_phi ratio DAE / ODE", f"{d['E_phi'] / o['E_phi']:.2f}", f"about {EXPECTED['E_phi_ratio']} (paper: {EXPECTED['E_phi_ratio_paper']})"),
        ]  # fmt: skip
    return rows


def plot(runs: dict, out: Path) -> Path:
    plt = setup_matplotlib()
    fig, ax = plt.subplots(2, 2, figsize=(8, 5.6), sharex=True)
    for (label, r), ls in zip(runs.items(), ["-", "--"]):
        t = r["t"] - T_ON
        ax[0, 0].plot(t, np.degrees(r["phi"]), ls, label=f"{label}, true")
        ax[0, 0].plot(t, np.degrees(r["phi_est"]), ls, lw=0.6, alpha=0.7, label=f"{label}, estimated")
        ax[0, 1].plot(t, r["u_s"], ls, label=label)
        ax[1, 0].plot(t, r["s"], ls, label=label)
        after = r["t"] >= T_ON
        cum = np.concatenate([[0.0], np.cumsum(r["u_s"][after] ** 2) * H])[:-1]
        ax[1, 1].plot(t[after], cum, ls, label=label)
    ax[0, 0].set_ylabel("sway phi [deg]")
    ax[0, 1].set_ylabel("u_s [m/s]")
    ax[1, 0].set_ylabel("trolley s [m]")
    ax[1, 1].set_ylabel("int u_s^2 dt from t_on [m2/s]")
    for a in ax.flat:
        a.axvline(0.0, color="k", ls="--", lw=0.8)
        a.legend(loc="best")
    for a in ax[1]:
        a.set_xlabel("t - t_on [s]")
    fig.suptitle("S2 sway damping: DAE-based against ODE-based LQR, activation at t_on = 5.5 s (cf. paper Fig. 6)", fontsize=9)
    fig.tight_layout()
    path = Path(out) / "s2_sway.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
