"""The numbers of README.md and docs/ that runs produce, regenerated from
those runs instead of copied by hand.

A generated block in a Markdown file is

    <!-- generated: s1 (python -m cablerobot.docs) -->
    ...
    <!-- end: s1 -->

and holds what `BLOCKS["s1"]` renders. The sources are deterministic (the
scenarios' plant noise is seeded):

- the scenarios S1-S4 run as `cablerobot.scenarios` runs them, and a few
  variants of S3 (noise off, the controller told the plant's start);
- the plant against the reference solution (`cablerobot.reference`'s data);
- the Pareto and Monte-Carlo campaigns, whose rows are kept in
  `docs/data/` (they take minutes: `--campaigns` reruns them);
- the model descriptions in `modelDescription/` (the variable tables of
  docs/interface.md).

    python -m cablerobot.docs               # rewrite every block (the scenarios: about half a minute)
    python -m cablerobot.docs --campaigns   # the same after rerunning both campaigns into docs/data/
    python -m cablerobot.docs --check       # change nothing; exit 1 and show the difference if a block is stale

tests/test_docs.py runs the check in the test command on the session's own
scenario runs, and reruns a sample of the campaigns' rows to see that
docs/data/ belongs to the FMUs as built.
"""

from __future__ import annotations

import argparse
import difflib
import math
import re
import sys
import tempfile
from pathlib import Path

import numpy as np

from cablerobot.paths import ROOT

FILES = ["README.md", "CONTRIBUTING.md", "docs/interface.md", "docs/scenarios.md", "docs/model.md"]
DATA = ROOT / "docs" / "data"
MODEL_DESCRIPTIONS = ROOT / "modelDescription"
COMMAND = "python -m cablerobot.docs"

_BLOCK = re.compile(r"(<!-- generated: (?P<name>[\w-]+)[^\n]*-->\n)(?P<body>.*?)(<!-- end: (?P=name) -->)", re.S)


# ---------------------------------------------------------------------------
# The sources, each computed once when a block needs it
# ---------------------------------------------------------------------------


class Sources:
    """What the blocks are rendered from; a test passes the runs it has already."""

    def __init__(self, **given):
        self._given = given

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        if name not in self._given:
            self._given[name] = getattr(self, f"_make_{name}")()
        return self._given[name]

    # --- scenarios ---

    def _make_s1(self):
        from cablerobot.scenarios import s1_orientation

        return s1_orientation.run_all()

    def _make_s2(self):
        from cablerobot.scenarios import s2_sway

        return s2_sway.run_all()

    def _make_s3(self):
        from cablerobot.scenarios import s3_tracking

        return s3_tracking.run_all()

    def _make_s4(self):
        from cablerobot.scenarios import s4_waypoints

        return s4_waypoints.run_all()

    def _make_s3_variants(self):
        return s3_variants()

    def _make_accuracy(self):
        return plant_accuracy()

    # --- campaigns and model descriptions ---

    def _make_pareto(self):
        from cablerobot.campaign import pareto

        return read_data("pareto.csv", pareto)

    def _make_montecarlo(self):
        from cablerobot.campaign import montecarlo

        return read_data("montecarlo.csv", montecarlo)

    def _make_md(self):
        from fmpy import read_model_description

        return {p.stem: read_model_description(str(p)) for p in sorted(MODEL_DESCRIPTIONS.glob("*.xml"))}


def s3_variants() -> dict:
    """S3 LTI with the sensor noise off, and S3 LTI / LTV with the controller
    told the plant's start (`init_from_readings = false`)."""
    from cablerobot.scenarios import s3_tracking as s3
    from cablerobot.testing.contract import NO_NOISE

    out = {}
    d = s3.definition(1)
    out["quiet LTI"] = _run({**d, "plant_params": {**d["plant_params"], **NO_NOISE}})
    for label, mode in (("told LTI", 1), ("told LTV", 2)):
        d = s3.definition(mode)
        told = {"init_from_readings": False, **s3.START}
        out[label] = _run({**d, "controller_params": {**d["controller_params"], **told}})
    return out


def _run(definition: dict) -> dict:
    from cablerobot.cosim import run_pair

    return run_pair(**definition)


def plant_accuracy() -> dict:
    """The plant against the reference solution over 20 s (the accuracy
    scenario of tests/test_plant_accuracy.py): the largest differences."""
    from cablerobot.fmu import Fmu
    from cablerobot.paths import PLANT
    from cablerobot.testing import NO_NOISE, POSITIONS, VELOCITIES, load_csv, run_zoh

    ref = load_csv("plant_accuracy.csv")
    names = POSITIONS + VELOCITIES + ["F1", "F2", "constraint_residual", "energy", "drive_work"]
    plant = Fmu(PLANT, "accuracy").initialize(NO_NOISE)
    try:
        u = np.column_stack([ref["u_s"], ref["u_l1"], ref["u_l2"]])
        out = run_zoh(plant, u, names)
    finally:
        plant.free()
    r = {n: out[:, i] for i, n in enumerate(names)}
    ref_names = {"v_s": "v_s", "drive_work": "work"}
    diff = {n: float(np.max(np.abs(r[n] - ref[ref_names.get(n, n)]))) for n in POSITIONS + VELOCITIES + ["F1", "F2"]}
    work = r["drive_work"]
    return {
        "position": max(diff[n] for n in POSITIONS),
        "velocity": max(diff[n] for n in VELOCITIES),
        "tension": max(diff["F1"], diff["F2"]),
        "residual": float(np.max(r["constraint_residual"])),
        "balance": float(np.max(np.abs((r["energy"] - r["energy"][0]) - work)) / np.max(np.abs(work))),
    }


# Columns of the campaign journals that are kept in docs/data/: not the task
# ids (they change with every build of the FMUs), timings, hosts, nor the
# messages (the first warning of each run; `warnings` counts them).
def data_columns(module) -> list[str]:
    return [c for c in module.COLUMNS if c not in ("id", "seconds", "cpu_seconds", "worker", "message")]


def read_data(name: str, module) -> list[dict]:
    from cablerobot.campaign.store import read_rows

    path = DATA / name
    if not path.exists():
        raise SystemExit(f"{path} is missing: run `{COMMAND} --campaigns`")
    return read_rows(path, data_columns(module))


# ---------------------------------------------------------------------------
# Formatting
# ---------------------------------------------------------------------------


def bound(x: float) -> str:
    """The power of ten just above |x|: a round-off-level figure shown as the bound it stays below."""
    if x <= 0 or not math.isfinite(x):
        return "0"
    return f"1e{math.ceil(math.log10(abs(x)) + 1e-12):d}"


def table(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


# ---------------------------------------------------------------------------
# The blocks
# ---------------------------------------------------------------------------

BLOCKS = {}


def block(name: str):
    def register(fn):
        BLOCKS[name] = fn
        return fn

    return register


@block("plant-accuracy")
def _plant_accuracy(src: Sources) -> str:
    a = src.accuracy
    return (
        "Against the SciPy DOP853 solution of the index-1 formulation at tolerance 1e-12 "
        "(`cablerobot.reference`), over 20 s of sinusoidal drive commands, positions agree to "
        f"{bound(a['position'])} m, velocities to {bound(a['velocity'])} m/s and tensions to "
        f"{bound(a['tension'])} N; the constraint residual stays below {bound(a['residual'])} m, "
        f"and the energy changes by the drive work to {bound(a['balance'])} of the largest work."
    )


@block("s1")
def _s1(src: Sources) -> str:
    from cablerobot.scenarios import s1_orientation as s1

    runs = src.s1
    first = next(iter(runs.values()))
    d = np.degrees(first["delta_p"])
    at = [math.degrees(s1.at(first, "delta_p", t)) for t in (10, 45, 80)]
    a, b = (np.degrees(r["delta_p"]) for r in runs.values())
    x = s1.EXPECTED
    rows = [
        ["delta_p at 10 s / 45 s / 80 s", " / ".join(f"{v:.2f}" for v in at) + " deg",
         f"{x['delta_p_10']} / {x['delta_p_45']} / {x['delta_p_80']} deg (paper: 5 deg reached after about 45 s)"],
        ["largest delta_p over 90 s", f"{d.max():.2f} deg", "<= 5 deg, no overshoot"],
        ["largest fall of delta_p (monotone rise)", f"{max(0.0, float(np.max(np.maximum.accumulate(d) - d))):.3f} deg (sensor-noise floor)", "0"],
        ["estimated delta_p at 80 s", f"{math.degrees(s1.at(first, 'delta_p_est', 80)):.2f} deg", "the true value"],
        ["x_p shift at 90 s", f"{100 * (first['x_p'][-1] - first['x_p'][0]):.2f} cm", "about -1.6 cm at 5 deg"],
        ["x_p,d / l1,d / l2,d", f"{first['x_p_d'][-1]:.5f} / {first['l1_d'][-1]:.5f} / {first['l2_d'][-1]:.5f} m",
         f"{x['x_p_d']} / {x['l1_d']} / {x['l2_d']} m"],
        ["largest difference Maggi/QR against descriptor", f"below {bound(float(np.max(np.abs(a - b))))} deg", '"nearly similar results"'],
    ]  # fmt: skip
    return table(["metric (both controllers)", "measured", "expected"], rows)


@block("s2")
def _s2(src: Sources) -> str:
    from cablerobot.scenarios import s2_sway as s2

    e = {label: s2.energies(r) for label, r in src.s2.items()}
    d, o = e["DAE-based"], e["ODE-based"]
    x = s2.EXPECTED
    rows = [
        ["largest sway before t_on", f"{d['sway']:.2f} deg", f"{o['sway']:.2f} deg", f"{x['sway']} deg; paper {x['sway_paper']} deg"],
        ["E_u = int u_s^2 dt over [t_on, 40 s]", f"{d['E_u']:.3f} m2/s", f"{o['E_u']:.3f} m2/s", f"{x['DAE-based']['E_u']} / {x['ODE-based']['E_u']}"],
        ["E_phi = int phi^2 dt over [t_on, 40 s]", f"{d['E_phi']:.4f} rad2 s", f"{o['E_phi']:.4f} rad2 s", f"{x['DAE-based']['E_phi']} / {x['ODE-based']['E_phi']}"],
        ["largest sway over the last 5 s", f"{d['phi_end']:.3f} deg", f"{o['phi_end']:.3f} deg", "damped"],
        ["E_u ratio ODE / DAE", f"{o['E_u'] / d['E_u']:.2f}", "", f"{x['E_u_ratio']}; paper {x['E_u_ratio_paper']}"],
        ["E_phi ratio DAE / ODE", f"{d['E_phi'] / o['E_phi']:.2f}", "", f"{x['E_phi_ratio']}; paper {x['E_phi_ratio_paper']}"],
    ]  # fmt: skip
    return table(["metric", "DAE-based", "ODE-based", "expected (exact state feedback; paper)"], rows)


@block("s3")
def _s3(src: Sources) -> str:
    from cablerobot.scenarios import s3_tracking as s3

    s = {label: s3.summary(r) for label, r in src.s3.items()}
    labels = list(s)

    def cells(fmt):
        return [fmt(s[label], label) for label in labels]

    def late(m, label):
        return f"{100 * m['late']:.1f} cm" if m["late"] > 0.01 else f"{1000 * m['late']:.1f} mm"

    def fb(m, label):
        if label == "feedforward only":
            return "0 / 0" if m["fb_early"] == 0 and m["fb_late"] == 0 else f"{m['fb_early']:.2g} / {m['fb_late']:.2g} m/s"
        return f"{m['fb_early']:.2f} / {m['fb_late']:.3f} m/s"

    x = s3.EXPECTED
    rows = [
        ["position error RMS 0-20 s", *cells(lambda m, _: f"{100 * m['rms']:.2f} cm"),
         f"{x['feedforward only']['rms']} / {x['LTI']['rms']} / {x['LTV']['rms']}"],
        ["largest position error 15-20 s", *cells(late), "34 cm / < 0.1 mm / < 0.1 mm"],
        ["J", *cells(lambda m, _: f"{m['J']:.4g}"), "- / 0.935 / 0.861"],
        ["largest tilt error", *cells(lambda m, _: f"{m['tilt']:.2f} deg"), "- / 1.06 / 0.91 deg"],
        ["RMS of u - u_d, 0-5 s / 5-20 s", *cells(fb), "feedback visible only in the first seconds"],
    ]  # fmt: skip
    header = ["metric", *labels, "expected (exact state feedback: feedforward / LTI / LTV)"]
    return table(header, rows)


@block("s3-notes")
def _s3_notes(src: Sources) -> str:
    from cablerobot.scenarios import s3_tracking as s3

    s = {label: s3.summary(r) for label, r in src.s3.items()}
    v = {label: s3.summary(r) for label, r in src.s3_variants.items()}
    lti, ltv, online = s["LTI"], s["LTV"], s["online"]
    return (
        f"The residual {1000 * lti['late']:.1f} mm at 15-20 s is sway driven by the sensor noise through the "
        f"observer; with the plant's sigmas at 0 the same loop (LTI) ends within {1000 * v['quiet LTI']['late']:.3f} mm. "
        "Told the plant's start (pose and the -0.5 m/s) through `init_from_readings = false` and the `*_start` "
        f"parameters, the loop has RMS {100 * v['told LTI']['rms']:.2f} / {100 * v['told LTV']['rms']:.2f} cm and "
        f"J {v['told LTI']['J']:.3f} / {v['told LTV']['J']:.3f} (LTI / LTV): the first tenths of a second, while the "
        "observer learns the velocity error from the readings, cost the difference in J.\n\n"
        f"The online design lands on the LTV one, not between LTI and LTV: J {online['J']:.4g} against "
        f"{ltv['J']:.4g} (LTV) and {lti['J']:.4g} (LTI), J(online) / J(LTI) = {online['J'] / lti['J']:.3f}. Along "
        "this slow move the frozen-time design at each desired state is what the differential Riccati equation "
        "converges to; their gains differ where the reference accelerates, by little."
    )


@block("s4")
def _s4(src: Sources) -> str:
    from cablerobot.scenarios import s4_waypoints as s4

    s = {label: s4.summary(r) for label, r in src.s4.items()}
    labels = list(s)
    windows = s4.settled_moves()

    def cells(fmt):
        return [fmt(s[label]) for label in labels]

    rows = []
    for i, (t0, t1, z) in enumerate(windows):
        rows.append([f"largest distance to ({z[0]:g}, {z[1]:g}) over {t0:.0f}-{t1:.0f} s",
                     *cells(lambda m, i=i: f"{1000 * m['settle'][i]:.2f} mm"), f"< {1000 * s4.SETTLE_TOL:.0f} mm"])  # fmt: skip
    rows += [
        ["largest tilt error", *cells(lambda m: f"{m['tilt']:.2f} deg"), "-"],
        ["smallest cable tension", *cells(lambda m: f"{m['F_min']:.0f} N"), "> 0 (no slack)"],
        ["switch at 6 s: largest 2nd / 3rd difference of `x_p,d`, `z_p,d` at the switch over the largest in 0.2 s on either side",
         *cells(lambda m: f"{m['smooth']['D2 ratio']:.2f} / {m['smooth']['D3 ratio']:.2f}"), "<= 1.5"],
        ["`moving` true", *cells(lambda m: f"{m['moving_s']:.0f} s"), "6 + 10 + 10 s"],
    ]  # fmt: skip
    return table(["metric", *labels, "criterion"], rows)


@block("s4-notes")
def _s4_notes(src: Sources) -> str:
    from cablerobot.scenarios import s4_waypoints as s4

    r = next(iter(src.s4.values()))
    k = int(round(s4.TARGETS[1][0] / s4.H))
    speed = math.hypot(r["v_x_p_d"][k], r["v_z_p_d"][k])
    after = (r["t"] >= s4.TARGETS[1][0] - 1e-9) & (r["t"] < s4.TARGETS[2][0] - 1e-9)
    e = {label: float(np.max(np.hypot(x["x_p"] - x["x_p_d"], x["z_p"] - x["z_p_d"]))) for label, x in src.s4.items()}
    return (
        f"The second move starts from the first one's velocity, {speed:.2f} m/s towards (6, 6), so the desired "
        f"platform runs on to ({np.max(r['x_p_d'][after]):.2f}, {np.max(r['z_p_d'][after]):.2f}) before it turns "
        f"(upper left panel). The largest tracking error, {100 * min(e.values()):.0f}-{100 * max(e.values()):.0f} cm, "
        "is the S3 start (the -0.5 m/s the observer learns in the first tenths of a second)."
    )


@block("pareto")
def _pareto(src: Sources) -> str:
    from cablerobot.campaign import pareto

    rows = src.pareto
    front = pareto.fronts(rows)
    counts = []
    for label, f in front.items():
        mine = [r for r in rows if r["controller"] == label]
        failed = sum(r["status"] != "ok" for r in mine)
        counts.append(f"{label}: {len(mine)} points, {failed} failed, {len(f)} on the front")
    d = pareto.default_energies(rows)
    text = "; ".join(counts) + ". Every sixth point of each front or so (all of them in `out/pareto/front.md`):\n\n"
    text += pareto.front_table(front, pareto.SHOWN_ROWS) + "\n\n"
    text += "The paper's weights reproduce S2: " + ", ".join(
        f"{label} E_u = {v['E_u']:.4f} m2/s, E_phi = {v['E_phi']:.5f} rad2 s" for label, v in d.items()
    ) + "."
    return text


@block("montecarlo")
def _montecarlo(src: Sources) -> str:
    from cablerobot.campaign import montecarlo

    rows = src.montecarlo
    text = montecarlo.summary_table(rows) + "\n\n"
    ok = [r for r in rows if r["status"] == "ok"]
    nominal = {r["controller"]: r for r in ok if r["run"] == 0}
    late = max(r["late"] for r in ok)
    above = max(r["J"] / nominal[r["controller"]]["J"] - 1.0 for r in ok)
    by_run = {}
    for r in ok:
        by_run.setdefault(r["run"], {})[r["controller"]] = r["J"]
    both = [j for j in by_run.values() if {"LTI", "LTV", "online"} <= set(j)]
    below = sum(j["LTV"] < j["LTI"] and j["online"] < j["LTI"] for j in both)
    warn = max(r["warnings"] for r in ok)
    text += (
        f"Every run settles: the largest error over 15-20 s is {1000 * late:.1f} mm, J at most {100 * above:.0f} % "
        f"above the nominal run's. LTV and online are nearly the same; both are below LTI in {below} of the "
        f"{len(both)} runs. Up to {warn} warnings in a run: the force sensors flicker in and out of the gate when "
        "the controller's platform mass is near the right one (see below)."
    )
    return text


@block("montecarlo-worst")
def _montecarlo_worst(src: Sources) -> str:
    from cablerobot.campaign import montecarlo
    from cablerobot.paths import PLANT
    from cablerobot.testing import by_name, start_value

    w = montecarlo.worst(src.montecarlo, "J")
    plant = by_name(src.md[PLANT])
    nominal = next(r for r in src.montecarlo if r["run"] == 0 and r["controller"] == w["controller"])
    values = {n: start_value(plant[n]) * w[f"{n}_factor"] for n in montecarlo.FACTORS}
    factors = ", ".join(f"`{n}` x {w[f'{n}_factor']:.4f}" for n in montecarlo.FACTORS)
    rows = [
        ["task", f"run {w['run']}, {w['controller']} (`controller = {w['mode']}`)"],
        ["plant", f"S3's parameters, `noise_seed = {w['noise_seed']}`"],
        ["controller model error", factors],
        ["result", f"J = {w['J']:.4g} (S3: {nominal['J']:.4g}), largest position error 15-20 s {1000 * w['late']:.2f} mm, "
                   f"largest tilt error {w['tilt']:.2f} deg"],
    ]  # fmt: skip
    text = table(["", ""], rows) + "\n\n"
    text += "```sh\n"
    text += (f".venv/bin/python -m cablerobot.campaign rerun out/mc run={w['run']} mode={w['mode']}"
             "   # prints the parameter sets, compares, writes out/mc/rerun-ID/s3_tracking.png\n")  # fmt: skip
    text += "```\n\n"
    text += (
        "reruns it alone in this process (bit for bit the campaign's numbers) and plots it with S3's figure. "
        f"The same run in another master: S3's parameters with plant `noise_seed = {w['noise_seed']}` and controller "
        f"`controller = {w['mode']}`, "
        + ", ".join(f"`{n} = {v:.5g}`" for n, v in values.items())
        + " (the factors times the plant's "
        + ", ".join(f"{start_value(plant[n]):g}" for n in montecarlo.FACTORS)
        + ")."
    )
    return text


CRATES = ["numerics", "cable-robot", "fmi-export", "mbs-fmu", "fmu-plant", "fmu-controller", "xtask", "examples/crane-fmu"]


def rust_lines(path: Path) -> int:
    """Lines of a file, or of every .rs file under a folder, without blank lines."""
    files = [path] if path.is_file() else sorted(path.rglob("*.rs")) if path.is_dir() else []
    return sum(sum(1 for line in f.read_text().splitlines() if line.strip()) for f in files)


@block("crate-lines")
def _crate_lines(src: Sources) -> str:
    rows = []
    for crate in CRATES:
        d = ROOT / crate
        tests = rust_lines(d / "tests") + rust_lines(d / "benches")
        rows.append([f"`{crate}/`", str(rust_lines(d / "src")), str(tests)])
    return table(["crate", "sources", "tests and benches"], rows)


CRANE_FILES = {
    "src/model.rs": "`impl MultibodyModel<3, 1, 1>`: mass matrix, forces, constraint and its Jacobian, input matrix; the parameters and start as named tables (`mbs_numerics::params`), the names and units of inputs, coordinates and the tension; its unit test",
    "src/lib.rs": "`impl mbs_fmu::Plant<3, 1, 1>`: the FMU's name and description, one extra output (the swing angle), how it starts; `export_fmu!`",
    "src/bin/crane-fmu-describe.rs": "prints `modelDescription.xml` and the documentation for `cargo xtask`",
    "Cargo.toml": "`crate-type = [\"cdylib\", \"rlib\"]` and `[package.metadata.fmu]` (model identifier, describe binary)",
}


@block("crane-lines")
def _crane_lines(src: Sources) -> str:
    d = ROOT / "examples" / "crane-fmu"
    counts = {f: rust_lines(d / f) for f in CRANE_FILES}
    rows = [[f"`{f}`", str(n), CRANE_FILES[f]] for f, n in counts.items()]
    rest = sum(n for f, n in counts.items() if f != "src/model.rs")
    return table(["file", "lines", "what it holds"], rows) + f"\n\nThat is the model plus {rest} lines (without blank lines)."


def _variables_table(md, causality: str) -> str:
    from cablerobot.testing import variable_unit

    rows = []
    for v in md.modelVariables:
        if v.causality != causality:
            continue
        kind = v.declaredType.name if v.type == "Enumeration" and v.declaredType is not None else v.type
        start = "" if v.start is None else str(v.start)
        rows.append([f"`{v.name}`", kind, variable_unit(v) or "", start, _md_text(v.description)])
    return table(["name", "type", "unit", "start", "description"], rows) if rows else "(none)"


def _md_text(text: str | None) -> str:
    """A description as table text: no cell breaks, no emphasis by accident."""
    return (text or "").replace("|", "\\|").replace("*", "\\*")


def _enumerations(md) -> str:
    out = []
    for t in md.typeDefinitions:
        items = getattr(t, "items", None) or []
        if items:
            about = f" ({_md_text(t.description)})" if getattr(t, "description", None) else ""
            listed = "; ".join(f"{i.value} `{i.name}`" + (f": {_md_text(i.description)}" if i.description else "") for i in items)
            out.append(f"`{t.name}`{about}: {listed}.")
    return "\n".join(f"- {line}" for line in out)


def _interface(model: str):
    def render(src: Sources) -> str:
        md = src.md[model]
        parts = []
        for causality, title in (("input", "Inputs"), ("output", "Outputs"), ("parameter", "Parameters")):
            parts.append(f"{title}:\n\n" + _variables_table(md, causality))
        enums = _enumerations(md)
        if enums:
            parts.append("Enumerations:\n\n" + enums)
        return "\n\n".join(parts)

    return render


for _model, _name in (("CableRobotPlant", "plant"), ("CableRobotController", "controller"), ("OverheadCrane", "crane")):
    BLOCKS[f"variables-{_name}"] = _interface(_model)


# ---------------------------------------------------------------------------
# Files
# ---------------------------------------------------------------------------


def blocks_in(text: str) -> list[str]:
    return [m.group("name") for m in _BLOCK.finditer(text)]


def rewrite(text: str, rendered: dict[str, str]) -> str:
    def sub(m):
        if m.group("name") not in rendered:
            return m.group(0)
        return m.group(1) + rendered[m.group("name")].rstrip("\n") + "\n" + m.group(4)

    return _BLOCK.sub(sub, text)


def render(src: Sources, names) -> dict[str, str]:
    unknown = sorted(set(names) - set(BLOCKS))
    if unknown:
        raise SystemExit(f"unknown generated blocks {unknown} (known: {sorted(BLOCKS)})")
    return {n: BLOCKS[n](src) for n in names}


def update(src: Sources, root: Path = ROOT, write: bool = True, only=None) -> dict[str, str]:
    """Render every block of FILES (or those named in `only`); write the
    files (if `write`). Returns file -> unified diff of what changed (empty
    if nothing did)."""
    texts = {f: (root / f).read_text() for f in FILES if (root / f).exists()}
    names = sorted({n for t in texts.values() for n in blocks_in(t)})
    missing = sorted(set(BLOCKS) - set(names))
    if missing:
        raise SystemExit(f"blocks {missing} appear in none of {FILES}")
    if only:
        names = [n for n in names if n in set(only)]
    rendered = render(src, names)
    diffs = {}
    for f, old in texts.items():
        new = rewrite(old, rendered)
        if new != old:
            diffs[f] = "".join(difflib.unified_diff(old.splitlines(True), new.splitlines(True), f"{f} (committed)", f"{f} (regenerated)"))
            if write:
                (root / f).write_text(new)
    return diffs


def run_campaigns(workers: int | None = None) -> None:
    """The Pareto (64 points) and Monte-Carlo (200 runs) campaigns of the README, into docs/data/."""
    from cablerobot.campaign import montecarlo, pareto, runner, worker
    from cablerobot.campaign.store import write_table

    files = worker.local_files()
    digests = {r: worker.digest_bytes(b) for r, b in files.items()}
    DATA.mkdir(parents=True, exist_ok=True)
    for module, tasks, name in (
        (pareto, pareto.tasks(64, digests), "pareto.csv"),
        (montecarlo, montecarlo.tasks(200, digests), "montecarlo.csv"),
    ):
        with tempfile.TemporaryDirectory(prefix="cablerobot-docs-") as tmp:
            o = runner.run(tmp, tasks, module.COLUMNS, files, workers=workers, progress=True)
        print(o.line())
        write_table(DATA / name, o.rows, data_columns(module))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog=COMMAND, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="change nothing; exit 1 if a block differs")
    ap.add_argument("--campaigns", action="store_true", help="rerun the campaigns into docs/data/ first (minutes)")
    ap.add_argument("--workers", type=int, help="campaign workers (default: one per core)")
    ap.add_argument("--only", nargs="+", metavar="BLOCK", choices=sorted(BLOCKS), help="only these blocks (e.g. crate-lines, which runs nothing)")
    args = ap.parse_args(argv)
    if args.campaigns and not args.check:
        run_campaigns(args.workers)
    diffs = update(Sources(), write=not args.check, only=args.only)
    for d in diffs.values():
        sys.stdout.write(d)
    if args.check and diffs:
        print(f"\n{len(diffs)} file(s) differ from the runs: regenerate with `{COMMAND}`", file=sys.stderr)
        return 1
    print(f"{'checked' if args.check else 'updated'}: {', '.join(diffs) or 'nothing changed'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
