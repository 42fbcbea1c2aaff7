"""Scenario S3: trajectory tracking with feedforward, LTI and LTV feedback
(paper Fig. 7).

Straight line of the platform from (x_p, z_p) = (4, 4) to (6, 6) m with the
degree-9 rest-to-rest law over 10 s, then held; full model; the plant starts
on the reference with the initial error x_p' = -0.5 m/s; the controller is
told only the reference (its observer starts from the first readings, at
rest, and learns the velocity error from them). Four controllers:
feedforward u_d alone (controller = 0), feedforward plus LTI LQR
(controller = 1), feedforward plus LTV LQR (controller = 2), and
feedforward plus the LQR designed online at every sample's desired state
(controller = 5, the paper's real-time scheme). 0-20 s.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from cablerobot.cosim import H, integral, q_r_parameters, run_pair
from cablerobot.plotting import setup_matplotlib

T_END = 20.0
LATE_FROM = 15.0  # the late position error is the largest over [LATE_FROM, T_END]
Q = [1, 1, 1, 10, 10, 10, 0.1, 0.1, 0.1, 1, 1, 1]  # on [y, y'], y = [s, l1, l2, x_p, z_p, delta_p]
R = [1, 1, 1]
CONTROLLERS = {"feedforward only": 0, "LTI": 1, "LTV": 2, "online": 5}

START = {"s_start": 4.0, "x_p_start": 4.0, "z_p_start": 4.0, "v_x_p_start": -0.5}
PLANT_PARAMS = {**START, "noise_seed": 1}
REFERENCE = {
    "x_p_d_start": 4.0,
    "z_p_d_start": 4.0,
    "x_p_d_end": 6.0,
    "z_p_d_end": 6.0,
    "t_ref_start": 0.0,
    "t_ref_duration": 10.0,
}

POSITIONS = ["s", "l1", "l2", "x_p", "z_p", "delta_p"]
VELOCITIES = ["v_s", "v_l1", "v_l2", "v_x_p", "v_z_p", "omega_p"]
STATE = POSITIONS + VELOCITIES
DESIRED = [f"{n}_d" for n in STATE]
COMMANDS = ["u_s", "u_l1", "u_l2"]
FEEDFORWARD = [f"{n}_ff" for n in COMMANDS]

PLANT_OUTPUTS = STATE + ["phi", "F1", "F2"]
CONTROLLER_OUTPUTS = COMMANDS + FEEDFORWARD + DESIRED + ["x_p_est", "z_p_est", "delta_p_est"]

# docs/scenarios.md (reference with exact state feedback)
EXPECTED = {
    "feedforward only": {"rms": "23.9 cm", "late": "34 cm (never damped)", "J": "-", "tilt": "-"},
    "LTI": {"rms": "4.05 cm", "late": "< 0.1 mm", "J": "0.935", "tilt": "1.06 deg"},
    "LTV": {"rms": "4.65 cm", "late": "< 0.1 mm", "J": "0.861 (lower than LTI)", "tilt": "0.91 deg (lower than LTI)"},
    # not in docs/scenarios.md: the frozen-time design along the reference
    "online": {"rms": "-", "late": "< 0.1 mm", "J": "between LTV and LTI", "tilt": "-"},
}


def controller_parameters(controller: int) -> dict:
    """The controller is told the reference, not where the plant starts."""
    return {
        "model_variant": 0,
        "controller": controller,
        **REFERENCE,
        **q_r_parameters(Q, R),
    }


def ssp_parameters() -> tuple[dict, dict]:
    """(plant, controller) parameters of S3 with the LTV controller, for the SSP file."""
    return dict(PLANT_PARAMS), controller_parameters(2)


def definition(controller: int = 2, t_end: float = T_END) -> dict:
    """The co-simulation of one S3 run as the arguments of `cosim.run_pair` (the campaigns build theirs from it)."""
    return {
        "plant_params": dict(PLANT_PARAMS),
        "controller_params": controller_parameters(controller),
        "t_end": t_end,
        "plant_outputs": list(PLANT_OUTPUTS),
        "controller_outputs": list(CONTROLLER_OUTPUTS),
        "events": {},
    }


def run(controller: int = 2, t_end: float = T_END, h: float = H) -> dict:
    return run_pair(**definition(controller, t_end), h=h)


def run_all(t_end: float = T_END) -> dict:
    return {label: run(c, t_end) for label, c in CONTROLLERS.items()}


def sigma(tau):
    """The degree-9 rest-to-rest time law of docs/scenarios.md."""
    tau = np.clip(tau, 0.0, 1.0)
    return 126 * tau**5 - 420 * tau**6 + 540 * tau**7 - 315 * tau**8 + 70 * tau**9


def position_error(r: dict) -> np.ndarray:
    return np.hypot(r["x_p"] - r["x_p_d"], r["z_p"] - r["z_p_d"])


def cost(r: dict, h: float = H) -> float:
    """J = int (x - x_d)^T Q (x - x_d) + (u - u_d)^T R (u - u_d) dt on the true state."""
    dx = np.column_stack([r[n] - r[d] for n, d in zip(STATE, DESIRED)])
    du = np.column_stack([r[n] - r[f] for n, f in zip(COMMANDS, FEEDFORWARD)])
    return integral(r["t"], dx**2 @ np.array(Q, float) + du**2 @ np.array(R, float), h)


def feedback_rms(r: dict, t0: float, t1: float) -> float:
    """RMS over [t0, t1) of |u - u_d| (the feedback part of the commands), m/s."""
    m = (r["t"] >= t0 - 1e-9) & (r["t"] < t1 - 1e-9)
    du2 = sum((r[n][m] - r[f][m]) ** 2 for n, f in zip(COMMANDS, FEEDFORWARD))
    return float(np.sqrt(np.mean(du2)))


def summary(r: dict) -> dict:
    e = position_error(r)
    late = r["t"] >= LATE_FROM - 1e-9
    return {
        "rms": float(np.sqrt(np.mean(e**2))),
        "late": float(np.max(e[late])),
        "J": cost(r),
        "tilt": math.degrees(float(np.max(np.abs(r["delta_p"] - r["delta_p_d"])))),
        "final": (float(r["x_p"][-1]), float(r["z_p"][-1])),
        "fb_early": feedback_rms(r, 0.0, 5.0),
        "fb_late": feedback_rms(r, 5.0, T_END),
    }


def metrics(runs: dict) -> list[tuple[str, str, str]]:
    rows = []
    s = {label: summary(r) for label, r in runs.items()}
    for label, m in s.items():
        x = EXPECTED[label]
        rows += [
            (f"{label}: e RMS 0-20 s", f"{100 * m['rms']:.2f} cm", x["rms"]),
            (f"{label}: largest e 15-20 s", f"{1000 * m['late']:.3f} mm", x["late"]),
            (f"{label}: J", f"{m['J']:.3f}", x["J"]),
            (f"{label}: largest tilt error", f"{m['tilt']:.2f} deg", x["tilt"]),
            (f"{label}: RMS of u - u_d, 0-5 s / 5-20 s", f"{m['fb_early']:.4f} / {m['fb_late']:.4f} m/s", "feedback visible only in the first seconds" if label != "feedforward only" else "0 / 0"),
        ]  # fmt: skip
    if "LTI" in s and "LTV" in s:
        rows.append(("J(LTV) / J(LTI)", f"{s['LTV']['J'] / s['LTI']['J']:.3f}", "0.921 (< 1)"))
    if "LTI" in s and "online" in s:
        rows.append(("J(online) / J(LTI)", f"{s['online']['J'] / s['LTI']['J']:.3f}", "-"))
    return rows


def plot(runs: dict, out: Path) -> Path:
    plt = setup_matplotlib()
    fig = plt.figure(figsize=(8, 7))
    gs = fig.add_gridspec(3, 2)
    ax_path = fig.add_subplot(gs[0, 0])
    ax_tilt = fig.add_subplot(gs[0, 1])
    ax_u = [fig.add_subplot(gs[1, 0]), fig.add_subplot(gs[1, 1]), fig.add_subplot(gs[2, 0])]
    ax_e = fig.add_subplot(gs[2, 1])
    first = next(iter(runs.values()))
    ax_path.plot(first["x_p_d"], first["z_p_d"], "k:", lw=1.0, label="reference")
    ax_tilt.plot(first["t"], np.degrees(first["delta_p_d"]), "k:", lw=1.0, label="desired")
    colors = {"feedforward only": "C0", "LTI": "C1", "LTV": "C2", "online": "C3"}
    for label, r in runs.items():
        c = colors.get(label)
        ax_path.plot(r["x_p"], r["z_p"], color=c, lw=0.9, label=label)
        ax_tilt.plot(r["t"], np.degrees(r["delta_p"]), color=c, lw=0.9, label=label)
        ax_e.semilogy(r["t"], np.maximum(position_error(r), 1e-7), color=c, lw=0.9, label=label)
        if label == "feedforward only":
            continue
        for a, n in zip(ax_u, COMMANDS):
            a.plot(r["t"], r[n], color=c, lw=0.9, label=f"{label}: {n}")
    for a, n in zip(ax_u, COMMANDS):
        a.plot(first["t"], first[f"{n}_ff"], "k--", lw=0.8, label=f"{n}_ff = u_d")
        a.set_ylabel(f"{n} [m/s]")
    ax_path.invert_yaxis()  # z points down
    ax_path.set_xlabel("x_p [m]")
    ax_path.set_ylabel("z_p [m] (down)")
    ax_tilt.set_ylabel("delta_p [deg]")
    ax_e.set_ylabel("|(x_p, z_p) - (x_p,d, z_p,d)| [m]")
    for a in [ax_tilt, ax_e] + ax_u:
        a.axvline(0.0, color="k", ls="--", lw=0.8)
        a.set_xlabel("t [s]")
    for a in [ax_path, ax_tilt, ax_e] + ax_u:
        a.legend(loc="best")
    fig.suptitle("S3 tracking a straight line (4, 4) -> (6, 6) m with x_p'(0) = -0.5 m/s (cf. paper Fig. 7)", fontsize=9)
    fig.tight_layout()
    path = Path(out) / "s3_tracking.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
