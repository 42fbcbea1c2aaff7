"""Monte-Carlo campaign: scenario S3 (`s3_tracking.py`) over sensor-noise
seeds and model errors, for several controller modes.

Run 0 is S3 as it stands (its noise seed, no model error). Run i >= 1 has
the plant's `noise_seed` = S3's seed + i and the controller's `m_p`, `I_p`,
`k_w` set to the plant's values times factors in [1 - e, 1 + e] (e = 0.2 by
default) from a scrambled 3-D Sobol sequence (seed `--seed`), so a larger
campaign contains every run of a smaller one. Every run is done with each
controller mode, on the same noise and model error. Modes: those the
controller's modelDescription declares (enumeration items or Integer range);
by default 1 (LTI), 2 (LTV) and 5 (online LQR) where declared. Per run:
the largest position error over 15-20 s, J and the largest tilt error as
`s3_tracking.summary` computes them.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
from fmpy import read_model_description

from cablerobot.campaign.runner import COMMON_COLUMNS, TRAILING_COLUMNS, make_task
from cablerobot.campaign.store import finite, write_table
from cablerobot.paths import CONTROLLER, PLANT, fmu_path
from cablerobot.scenarios import s3_tracking as s3

KIND = "montecarlo"
FACTORS = ["m_p", "I_p", "k_w"]  # controller model parameters that get an error
METRICS = ["late", "J", "tilt", "rms", "fb_early", "fb_late"]
PARAMS = ["run", "mode", "controller", "noise_seed"] + [f"{n}_factor" for n in FACTORS] + ["t_end"]
COLUMNS = COMMON_COLUMNS[:2] + PARAMS + COMMON_COLUMNS[2:] + METRICS + TRAILING_COLUMNS
PREFERRED_MODES = [1, 2, 5]


def available_modes(controller_md=None) -> dict[int, str]:
    """mode -> label of the controller's `controller` parameter (Enumeration items or Integer min..max)."""
    md = controller_md or read_model_description(str(fmu_path(CONTROLLER)))
    v = next(x for x in md.modelVariables if x.name == "controller")
    names = {c: label for label, c in s3.CONTROLLERS.items()}
    items = getattr(v.declaredType, "items", None) or []
    if items:
        return {int(i.value): names.get(int(i.value)) or i.name or f"mode {i.value}" for i in items}
    lo = int(v.min) if v.min is not None else 0
    hi = int(v.max) if v.max is not None else max(names)
    return {m: names.get(m, f"mode {m}") for m in range(lo, hi + 1)}


def default_modes(available: dict[int, str]) -> list[int]:
    return [m for m in PREFERRED_MODES if m in available]


def plant_values(plant_params: dict, plant_md=None) -> dict[str, float]:
    """The plant's m_p, I_p, k_w in S3 (its parameters, else the FMU's start values)."""
    md = plant_md or read_model_description(str(fmu_path(PLANT)))
    start = {v.name: v.start for v in md.modelVariables}
    return {n: float(plant_params.get(n, start[n])) for n in FACTORS}


def design(runs: int, error: float = 0.2, seed: int = 1) -> list[dict]:
    """Noise seed and model-error factors of runs 0 .. runs-1 (run 0: S3 unchanged)."""
    from scipy.stats import qmc

    seed0 = int(s3.PLANT_PARAMS.get("noise_seed", 1))
    out = [{"run": 0, "noise_seed": seed0, **{f"{n}_factor": 1.0 for n in FACTORS}}]
    if runs > 1:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the balance warning for n != 2^m; the prefix is what we want
            u = qmc.Sobol(d=len(FACTORS), scramble=True, seed=seed).random(runs - 1)
        for i, row in enumerate(u, start=1):
            f = {f"{n}_factor": float(1.0 + error * (2.0 * x - 1.0)) for n, x in zip(FACTORS, row)}
            out.append({"run": i, "noise_seed": seed0 + i, **f})
    return out


def task(run: dict, mode: int, label: str, digests: dict, base: dict, t_end: float | None = None) -> dict:
    t_end = float(s3.T_END if t_end is None else t_end)
    cosim = s3.definition(mode, t_end)
    cosim["plant_params"]["noise_seed"] = run["noise_seed"]
    for n in FACTORS:
        cosim["controller_params"][n] = base[n] * run[f"{n}_factor"]
    params = {"run": run["run"], "mode": mode, "controller": label, "noise_seed": run["noise_seed"]}
    params.update({f"{n}_factor": run[f"{n}_factor"] for n in FACTORS})
    params["t_end"] = t_end
    return make_task(KIND, run["run"], params, cosim, digests)


def tasks(runs: int, digests: dict, modes=None, error: float = 0.2, seed: int = 1, t_end: float | None = None) -> list[dict]:
    if t_end is not None and t_end <= s3.LATE_FROM:
        raise SystemExit(f"--t-end must be over {s3.LATE_FROM} s: S3's late error is taken from {s3.LATE_FROM} s on")
    available = available_modes()
    modes = list(modes) if modes else default_modes(available)
    unknown = [m for m in modes if m not in available]
    if unknown:
        raise SystemExit(f"controller modes {unknown} are not declared by the controller FMU (it has {sorted(available)})")
    base = plant_values(s3.definition(modes[0])["plant_params"])
    return [task(r, m, available[m], digests, base, t_end) for m in modes for r in design(runs, error, seed)]


def task_from_params(p: dict, digests: dict) -> dict:
    run = {k: p[k] for k in ["run", "noise_seed"] + [f"{n}_factor" for n in FACTORS]}
    base = plant_values(s3.definition(p["mode"])["plant_params"])
    return task(run, p["mode"], p["controller"], digests, base, p["t_end"])


def metrics(r: dict) -> dict:
    s = s3.summary(r)
    return {k: float(s[k]) for k in METRICS}


# ---------------------------------------------------------------------------
# Distributions, the worst run, the figure
# ---------------------------------------------------------------------------

SHOWN = {"late": ("largest position error 15-20 s", "mm", 1000.0), "J": ("J", "", 1.0), "tilt": ("largest tilt error", "deg", 1.0)}


def worst(rows: list[dict], metric: str = "J") -> dict | None:
    ok = [r for r in rows if r["status"] == "ok" and finite(r[metric])]
    return max(ok, key=lambda r: r[metric]) if ok else None


def describe(r: dict) -> str:
    f = ", ".join(f"controller {n} x{r[f'{n}_factor']:.4f}" for n in FACTORS)
    return f"run {r['run']} ({r['controller']}, controller = {r['mode']}): plant noise_seed = {r['noise_seed']}, {f}"


def summary_table(rows: list[dict]) -> str:
    lines = [
        "| controller | runs (failed) | metric | nominal (run 0) | median | 95 % | largest |",
        "|---|---|---|---|---|---|---|",
    ]
    for label in dict.fromkeys(r["controller"] for r in rows):
        mine = [r for r in rows if r["controller"] == label]
        ok = [r for r in mine if r["status"] == "ok"]
        nominal = next((r for r in ok if r["run"] == 0), None)
        for key, (name, unit, scale) in SHOWN.items():
            x = np.array([r[key] for r in ok if finite(r[key])]) * scale
            if not len(x):
                continue
            u = f" [{unit}]" if unit else ""
            nom = f"{nominal[key] * scale:.4g}" if nominal else "-"
            lines.append(
                f"| {label} | {len(mine)} ({len(mine) - len(ok)}) | {name}{u} | {nom} | "
                f"{np.median(x):.4g} | {np.percentile(x, 95):.4g} | {x.max():.4g} |"
            )
    return "\n".join(lines)


def report(rows: list[dict], out: Path, rerun_hint: str) -> str:
    out = Path(out)
    write_table(out / "runs.csv", rows, COLUMNS)
    lines = [summary_table(rows), ""]
    for label in dict.fromkeys(r["controller"] for r in rows):
        mine = [r for r in rows if r["controller"] == label]
        for key in SHOWN:
            w = worst(mine, key)
            if w is not None:
                name, unit, scale = SHOWN[key]
                value = f"{w[key] * scale:.4g}" + (f" {unit}" if unit else "")
                lines.append(f"{label}: worst by {name}: {value} in {describe(w)} [{w['id']}]")
        failed = [r for r in mine if r["status"] != "ok"]
        for r in failed[:5]:
            lines.append(f"{label}: {r['status']} {describe(r)}: {r['message']}")
    w = worst(rows, "J")
    if w is not None:
        lines += ["", f"worst run (largest J = {w['J']:.4g}): {describe(w)}", f"  rerun alone: {rerun_hint} {w['id']}"]
    text = "\n".join(lines)
    (out / "summary.md").write_text(text + "\n")
    return text + f"\nfigure: {plot(rows, out)}"


def plot(rows: list[dict], out: Path) -> Path:
    from cablerobot.plotting import setup_matplotlib

    plt = setup_matplotlib()
    fig, axes = plt.subplots(2, 2, figsize=(8, 6))
    labels = list(dict.fromkeys(r["controller"] for r in rows))
    for ax, (key, (name, unit, scale)) in zip(axes.flat, SHOWN.items()):
        data = {
            label: np.array([r[key] for r in rows if r["controller"] == label and r["status"] == "ok" and finite(r[key])]) * scale
            for label in labels
        }
        allx = np.concatenate([x for x in data.values() if len(x)] or [np.zeros(1)])
        bins = np.linspace(allx.min(), allx.max(), 30) if allx.max() > allx.min() else 10
        for i, (label, x) in enumerate(data.items()):
            if len(x):
                ax.hist(x, bins=bins, histtype="step", lw=1.2, color=f"C{i}", label=f"{label} ({len(x)} runs)")
            nominal = [r[key] * scale for r in rows if r["controller"] == label and r["run"] == 0 and r["status"] == "ok"]
            for v in nominal:
                ax.axvline(v, color=f"C{i}", ls="--", lw=0.8)
        ax.set_xlabel(f"{name} [{unit}]" if unit else name)
        ax.set_ylabel("runs")
        ax.legend(loc="best")
    ax = axes[1, 1]
    for i, label in enumerate(labels):
        ok = [r for r in rows if r["controller"] == label and r["status"] == "ok" and finite(r["J"])]
        err = [100 * max(abs(r[f"{n}_factor"] - 1.0) for n in FACTORS) for r in ok]
        ax.scatter(err, [r["J"] for r in ok], s=8, alpha=0.6, color=f"C{i}", label=label)
    ax.set_xlabel("largest model error of m_p, I_p, k_w [%]")
    ax.set_ylabel("J")
    ax.legend(loc="best")
    n = len({r["run"] for r in rows})
    fig.suptitle(f"S3 Monte-Carlo: {n} runs of noise seed and model error per controller (dashed: run 0, S3 as it stands)", fontsize=9)
    fig.tight_layout()
    path = Path(out) / "montecarlo.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
