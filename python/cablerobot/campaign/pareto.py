"""Pareto campaign: scenario S2 over a low-discrepancy set of LQR weight
scalings, for the DAE-based and the ODE-based controller.

Each point scales S2's weights (paper Eqs. 26-29, from `s2_sway.py`) by two
factors: the sway weights (DAE-based: `x_p` and `x_p'`, the platform's
horizontal position and velocity in `[s, l, x_p, z_p, s', l', x_p', z_p']`;
ODE-based: `phi` and `phi'` in `[s, l, phi, s', l', phi']`) and all input
weights `R_LQR`. With the other state weights fixed, these two factors span
every ratio of the three groups (scaling Q and R together leaves the gain
unchanged). The factors are `2 ** (span * (2 u - 1))` for the points `u` of
an unscrambled 2-D Sobol sequence, with its centre (the paper's weights,
both factors exactly 1) first, so a larger campaign contains every point of
a smaller one. Both controllers run on the same set; E_u and E_phi per point
as `s2_sway.energies` computes them.
"""

from __future__ import annotations

import math
import warnings
from pathlib import Path

from cablerobot.campaign.runner import COMMON_COLUMNS, TRAILING_COLUMNS, make_task
from cablerobot.campaign.store import finite, write_table
from cablerobot.scenarios import s2_sway as s2

KIND = "pareto"
# 0-based entries of Q_LQR that weight the sway, per controller of s2_sway.CONTROLLERS
SWAY_WEIGHTS = {"DAE-based": (2, 6), "ODE-based": (2, 5)}
METRICS = ["E_u", "E_phi", "sway", "phi_end"]
PARAMS = ["controller", "sway_scale", "input_scale", "t_end"]
SHOWN_ROWS = 10  # front rows per controller printed; front.md has all
COLUMNS = COMMON_COLUMNS[:2] + PARAMS + COMMON_COLUMNS[2:] + METRICS + TRAILING_COLUMNS


def design(points: int, span: float = 3.0) -> list[tuple[float, float]]:
    """(sway scale, input scale) of `points` points; the first is (1, 1)."""
    from scipy.stats import qmc

    m = max(1, math.ceil(math.log2(max(points, 2))))
    u = qmc.Sobol(d=2, scramble=False).random_base2(m)
    u[[0, 1]] = u[[1, 0]]  # the centre, 0.5 -> factor exactly 1, first
    return [(float(2.0 ** (span * (2 * a - 1))), float(2.0 ** (span * (2 * b - 1)))) for a, b in u[:points]]


def weights(label: str, sway_scale: float, input_scale: float) -> dict:
    """S2's weight set of controller `label` with the sway weights and R scaled."""
    spec = s2.CONTROLLERS[label]
    q = [float(v) for v in spec["Q"]]
    for i in SWAY_WEIGHTS[label]:
        q[i] *= sway_scale
    return {**spec, "Q": q, "R": [float(v) * input_scale for v in spec["R"]]}


def task(index: int, label: str, sway_scale: float, input_scale: float, digests: dict, t_end: float | None = None) -> dict:
    t_end = float(s2.T_END if t_end is None else t_end)
    params = {"controller": label, "sway_scale": sway_scale, "input_scale": input_scale, "t_end": t_end}
    cosim = s2.definition(weights(label, sway_scale, input_scale), t_end)
    return make_task(KIND, index, params, cosim, digests)


def task_from_params(p: dict, digests: dict) -> dict:
    return task(p["index"], p["controller"], p["sway_scale"], p["input_scale"], digests, p["t_end"])


def tasks(points: int, digests: dict, span: float = 3.0, extra=(), t_end: float | None = None, controllers=None) -> list[dict]:
    """Every point of `design(points, span)` plus the (sway, input) scalings `extra`, for each controller."""
    pts = design(points, span) + [(float(a), float(b)) for a, b in extra]
    labels = list(controllers or s2.CONTROLLERS)
    return [task(i, label, a, b, digests, t_end) for label in labels for i, (a, b) in enumerate(pts)]


def metrics(r: dict) -> dict:
    e = s2.energies(r)
    return {k: float(e[k]) for k in METRICS}


# ---------------------------------------------------------------------------
# The non-dominated front, the table and the figure
# ---------------------------------------------------------------------------


def non_dominated(points: list[tuple[float, float]]) -> list[int]:
    """Indices of the points no other point dominates (both coordinates minimised), sorted by the first.

    q dominates p if q <= p in both and q != p; equal points do not dominate each other.
    """
    order = sorted(range(len(points)), key=lambda i: points[i])
    front: list[int] = []
    best = math.inf
    for i in order:
        x, y = points[i]
        if y < best:
            front.append(i)
            best = y
        elif front and points[i] == points[front[-1]]:
            front.append(i)  # a duplicate of the last front point
    return front


def fronts(rows: list[dict]) -> dict[str, list[dict]]:
    """controller -> its front rows, by increasing E_u."""
    out = {}
    for label in dict.fromkeys(r["controller"] for r in rows):
        ok = [r for r in rows if r["controller"] == label and r["status"] == "ok" and finite(r["E_u"], r["E_phi"])]
        out[label] = [ok[i] for i in non_dominated([(r["E_u"], r["E_phi"]) for r in ok])]
    return out


def is_default(r: dict) -> bool:
    return r["sway_scale"] == 1.0 and r["input_scale"] == 1.0


def thin(rows: list[dict], n: int) -> list[dict]:
    """About `n` rows spread evenly along the front, always with the paper's point."""
    if len(rows) <= n:
        return rows
    keep = {round(i * (len(rows) - 1) / (n - 1)) for i in range(n)}
    return [r for i, r in enumerate(rows) if i in keep or is_default(r)]


def front_table(front: dict[str, list[dict]], rows_per_controller: int | None = None) -> str:
    lines = [
        "| controller | sway weight x | input weight x | E_u [m2/s] | E_phi [rad2 s] |",
        "|---|---|---|---|---|",
    ]
    for label, rows in front.items():
        if rows_per_controller:
            rows = thin(rows, rows_per_controller)
        for r in rows:
            mark = " (paper's weights)" if is_default(r) else ""
            lines.append(
                f"| {label}{mark} | {r['sway_scale']:.3g} | {r['input_scale']:.3g} | {r['E_u']:.4g} | {r['E_phi']:.4g} |"
            )
    return "\n".join(lines)


def report(rows: list[dict], out: Path) -> str:
    """Writes points.csv, front.csv, front.md and pareto.png into `out`; returns the text to print."""
    out = Path(out)
    front = fronts(rows)
    write_table(out / "points.csv", rows, COLUMNS)
    write_table(out / "front.csv", [r for f in front.values() for r in f], COLUMNS)
    table = front_table(front)
    (out / "front.md").write_text(table + "\n")
    lines = []
    for label in front:
        mine = [r for r in rows if r["controller"] == label]
        failed = [r for r in mine if r["status"] != "ok"]
        lines.append(f"{label}: {len(mine)} points, {len(failed)} failed, {len(front[label])} on the front")
        for r in failed[:5]:
            lines.append(f"  failed {r['id']} (sway x{r['sway_scale']:.3g}, input x{r['input_scale']:.3g}): {r['message']}")
        d = [r for r in mine if is_default(r) and r["status"] == "ok"]
        if d:
            lines.append(f"  paper's weights: E_u = {d[0]['E_u']:.4f} m2/s, E_phi = {d[0]['E_phi']:.5f} rad2 s")
    if sum(len(f) for f in front.values()) > 2 * SHOWN_ROWS:
        lines += ["", f"front, {SHOWN_ROWS} points per controller (all in {out / 'front.md'}):"]
        table = front_table(front, SHOWN_ROWS)
    lines += ["", table, "", f"figure: {plot(rows, front, out)}"]
    return "\n".join(lines)


def plot(rows: list[dict], front: dict[str, list[dict]], out: Path) -> Path:
    from cablerobot.plotting import setup_matplotlib

    plt = setup_matplotlib()
    fig, ax = plt.subplots(figsize=(7, 5))
    colors = {label: f"C{i}" for i, label in enumerate(front)}
    for label, c in colors.items():
        ok = [r for r in rows if r["controller"] == label and r["status"] == "ok" and finite(r["E_u"], r["E_phi"])]
        ax.scatter([r["E_u"] for r in ok], [r["E_phi"] for r in ok], s=10, color=c, alpha=0.35, label=f"{label}: all points")
        f = front[label]
        ax.plot([r["E_u"] for r in f], [r["E_phi"] for r in f], "-o", ms=3.5, lw=1.2, color=c, label=f"{label}: front")
        for r in ok:
            if is_default(r):
                ax.plot(r["E_u"], r["E_phi"], "*", ms=15, mec="k", mew=0.8, color=c, label=f"{label}: paper's weights")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("E_u = int u_s^2 dt over [t_on, 40 s] [m2/s]")
    ax.set_ylabel("E_phi = int phi^2 dt over [t_on, 40 s] [rad2 s]")
    n = len(rows)
    nf = sum(r["status"] != "ok" for r in rows)
    ax.set_title(f"S2 LQR weight scalings: {n} co-simulations ({nf} failed), non-dominated fronts", fontsize=9)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ax.legend(loc="best")
    fig.tight_layout()
    path = out / "pareto.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def default_energies(rows: list[dict]) -> dict[str, dict]:
    """controller -> E_u, E_phi at the paper's weights (for tests and the README)."""
    return {r["controller"]: {"E_u": r["E_u"], "E_phi": r["E_phi"]} for r in rows if is_default(r) and r["status"] == "ok"}
