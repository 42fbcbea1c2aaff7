"""Scenario S4: waypoints at run time (reference_source = inputs).

The controller is told no move in advance: its targets come from the inputs
`x_p_target, z_p_target, delta_p_target` while the co-simulation runs, as a
task planner or a test script would send them. The plant starts as in S3
(at (4, 4) m with x_p' = -0.5 m/s); the targets are (6, 6, 0) from t = 0,
(5, 4.5, 0) from t = 6 s, in the middle of the first move, and (4.5, 5.5, 0)
from t = 20 s; every move lasts t_ref_duration = 10 s and starts from the
current desired output with its first four derivatives (degree-9 law), so
the second move bends the first one without a jump. Full model, 0-40 s,
LTI (controller = 1, designed at each target), LTV (2, the differential
Riccati equation along each new move when its target arrives) and the
online design (5, at every sample).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from cablerobot.cosim import H, q_r_parameters, run_pair
from cablerobot.plotting import setup_matplotlib

T_END = 40.0
DURATION = 10.0
# (time the target is set, target (x_p, z_p, delta_p))
TARGETS = [(0.0, (6.0, 6.0, 0.0)), (6.0, (5.0, 4.5, 0.0)), (20.0, (4.5, 5.5, 0.0))]
# Moves that come to their end, with the time of the next target (or the
# end of the run): the platform must be within SETTLE_TOL of the target
# from SETTLE_AFTER after the move's end (or the last second before the next
# target, if that comes earlier) until then.
SETTLE_AFTER = 5.0
SETTLE_TOL = 5e-3
Q = [1, 1, 1, 10, 10, 10, 0.1, 0.1, 0.1, 1, 1, 1]
R = [1, 1, 1]
CONTROLLERS = {"LTI": 1, "LTV": 2, "online": 5}

START = {"s_start": 4.0, "x_p_start": 4.0, "z_p_start": 4.0, "v_x_p_start": -0.5}
PLANT_PARAMS = {**START, "noise_seed": 1}

POSITIONS = ["s", "l1", "l2", "x_p", "z_p", "delta_p"]
COMMANDS = ["u_s", "u_l1", "u_l2"]
PLANT_OUTPUTS = POSITIONS + ["F1", "F2"]
CONTROLLER_OUTPUTS = COMMANDS + ["x_p_d", "z_p_d", "delta_p_d", "v_x_p_d", "v_z_p_d", "moving", "estimate_valid"]


def target_events() -> dict:
    return {t: {"x_p_target": z[0], "z_p_target": z[1], "delta_p_target": z[2]} for t, z in TARGETS}


def controller_parameters(controller: int) -> dict:
    return {
        "model_variant": 0,
        "controller": controller,
        "reference_source": 1,
        "t_ref_duration": DURATION,
        **q_r_parameters(Q, R),
    }


def definition(controller: int = 2, t_end: float = T_END) -> dict:
    return {
        "plant_params": dict(PLANT_PARAMS),
        "controller_params": controller_parameters(controller),
        "t_end": t_end,
        "plant_outputs": list(PLANT_OUTPUTS),
        "controller_outputs": list(CONTROLLER_OUTPUTS),
        "events": target_events(),
    }


def run(controller: int = 2, t_end: float = T_END, h: float = H) -> dict:
    return run_pair(**definition(controller, t_end), h=h)


def run_all(t_end: float = T_END) -> dict:
    return {label: run(c, t_end) for label, c in CONTROLLERS.items()}


def settled_moves() -> list[tuple[float, float, tuple]]:
    """(from, until, target) of each move that ends before the next target."""
    out = []
    for i, (t, z) in enumerate(TARGETS):
        until = TARGETS[i + 1][0] if i + 1 < len(TARGETS) else T_END
        if t + DURATION < until:
            out.append((min(t + DURATION + SETTLE_AFTER, until - 1.0), until, z))
    return out


def settle_errors(r: dict) -> list[float]:
    """Largest platform distance to the target over each settled window, m."""
    errs = []
    for t0, t1, z in settled_moves():
        m = (r["t"] >= t0 - 1e-9) & (r["t"] < t1 - 1e-9)
        errs.append(float(np.max(np.hypot(r["x_p"][m] - z[0], r["z_p"][m] - z[1]))))
    return errs


def differences(x: np.ndarray, order: int, h: float = H) -> np.ndarray:
    """The order-th finite difference over h^order; entry k belongs to t_k (central for even orders)."""
    return np.diff(x, order) / h**order


def switch_smoothness(r: dict, t_switch: float, h: float = H) -> dict:
    """How smooth the desired output is across a target change at t_switch.

    If the first derivative of x_p_d, z_p_d jumped by dv at the switch, the
    second difference there would be about dv / h; if the second derivative
    jumped by da, the third difference would be about da / h. With the four
    derivatives continuous, these differences change at the switch only by
    what the higher derivatives give over one step. Criterion: the largest
    second and third difference in the two steps around the switch are no
    larger than 1.5 times the largest in the 0.2 s on either side (ratio <= 1.5).
    """
    k = int(round(t_switch / h))
    out = {}
    for order in (2, 3):
        ratio = 0.0
        for n in ("x_p_d", "z_p_d"):
            d = np.abs(differences(r[n], order, h))
            # d[j] uses samples j..j+order: the ones that straddle sample k
            near = d[k - order : k + 1]
            side = np.concatenate([d[k - order - 20 : k - order], d[k + 1 : k + 21]])
            ratio = max(ratio, float(np.max(near) / max(np.max(side), 1e-300)))
        out[f"D{order} ratio"] = ratio
    return out


def summary(r: dict) -> dict:
    tilt = math.degrees(float(np.max(np.abs(r["delta_p"] - r["delta_p_d"]))))
    return {
        "settle": settle_errors(r),
        "tilt": tilt,
        "F_min": float(min(np.min(r["F1"]), np.min(r["F2"]))),
        "smooth": switch_smoothness(r, TARGETS[1][0]),
        "moving_s": float(np.sum(r["moving"]) * H),
        "e_max": float(np.max(np.hypot(r["x_p"] - r["x_p_d"], r["z_p"] - r["z_p_d"]))),
    }


def metrics(runs: dict) -> list[tuple[str, str, str]]:
    rows = []
    windows = settled_moves()
    for label, r in runs.items():
        m = summary(r)
        for (t0, t1, z), e in zip(windows, m["settle"]):
            rows.append((f"{label}: largest |p - target {z[:2]}|, {t0:.0f}-{t1:.0f} s", f"{1000 * e:.2f} mm", f"< {1000 * SETTLE_TOL:.0f} mm"))
        rows += [
            (f"{label}: largest |p - p_d| 0-40 s", f"{100 * m['e_max']:.2f} cm", "-"),
            (f"{label}: largest tilt error", f"{m['tilt']:.2f} deg", "-"),
            (f"{label}: smallest cable tension", f"{m['F_min']:.0f} N", "> 0 (no slack)"),
            (f"{label}: switch at 6 s, 2nd / 3rd difference ratio", f"{m['smooth']['D2 ratio']:.2f} / {m['smooth']['D3 ratio']:.2f}", "<= 1.5 (no jump in velocity or acceleration)"),
            (f"{label}: time moving", f"{m['moving_s']:.2f} s", "26 s (the first move cut at 6 s, then 10 + 10 s)"),
        ]  # fmt: skip
    return rows


def plot(runs: dict, out: Path) -> Path:
    plt = setup_matplotlib()
    fig, ax = plt.subplots(2, 2, figsize=(8, 6.5))
    ax_path, ax_xz, ax_tilt, ax_f = ax[0, 0], ax[0, 1], ax[1, 0], ax[1, 1]
    first = next(iter(runs.values()))
    ax_path.plot(first["x_p_d"], first["z_p_d"], "k:", lw=1.0, label="desired")
    colors = {"LTI": "C1", "LTV": "C2", "online": "C3"}
    for label, r in runs.items():
        c = colors.get(label)
        ax_path.plot(r["x_p"], r["z_p"], color=c, lw=0.9, label=label)
        ax_tilt.plot(r["t"], np.degrees(r["delta_p"] - r["delta_p_d"]), color=c, lw=0.9, label=label)
        ax_f.plot(r["t"], r["F1"], color=c, lw=0.8, label=f"{label}: F1")
        ax_f.plot(r["t"], r["F2"], color=c, lw=0.8, ls="--", label=f"{label}: F2")
    for t, z in TARGETS:
        ax_path.plot(z[0], z[1], "kx")
        ax_path.annotate(f"t = {t:.0f} s", (z[0], z[1]), fontsize=7, xytext=(4, 4), textcoords="offset points")
    ax_xz.plot(first["t"], first["x_p_d"], "k:", lw=1.0, label="x_p,d")
    ax_xz.plot(first["t"], first["z_p_d"], "k--", lw=1.0, label="z_p,d")
    for label, r in runs.items():
        ax_xz.plot(r["t"], r["x_p"], color=colors.get(label), lw=0.8, label=f"{label}: x_p")
        ax_xz.plot(r["t"], r["z_p"], color=colors.get(label), lw=0.8, ls="-.", label=f"{label}: z_p")
    ax_path.invert_yaxis()  # z points down
    ax_path.set_xlabel("x_p [m]")
    ax_path.set_ylabel("z_p [m] (down)")
    ax_xz.set_ylabel("[m]")
    ax_tilt.set_ylabel("delta_p - delta_p,d [deg]")
    ax_f.set_ylabel("cable tension [N]")
    for a in (ax_xz, ax_tilt, ax_f):
        a.set_xlabel("t [s]")
        for t, _ in TARGETS:
            a.axvline(t, color="k", ls=":", lw=0.6)
    for a in (ax_path, ax_xz, ax_tilt, ax_f):
        a.legend(loc="best", fontsize=6)
    fig.suptitle("S4 waypoints from the inputs: (6, 6) at 0 s, (5, 4.5) at 6 s (mid-move), (4.5, 5.5) at 20 s", fontsize=9)
    fig.tight_layout()
    path = Path(out) / "s4_waypoints.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
