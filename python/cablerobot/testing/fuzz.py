"""The parameter fuzz: every parameter of an FMU set to each of the values
a careless user or a broken script would send (Reals 0, -1, 1e-300,
1e300, NaN, +-inf; Integers and Enumerations -1, 0, 99, 2^31-1), and the
model parameters of the robot (`MODEL`) also to the ends of their ranges
and values inside (`range_values`); each case in a process of its own
(the test master's `fuzz` run) with a time and a memory limit, two at a
time.

A case ends in one of four ways:

- `refused`: the set call or fmi2ExitInitializationMode returned an error
  and every error message that names parameters names this one; for a
  model parameter, none names the weights or the reference (`BLAMED`);
- `working`: accepted, and alone for 2 s and in closed loop for 2 s (the
  controller with a plant: for a model parameter the plant with the same
  value, the robot the model describes, otherwise at its defaults; the
  plant with a controller at its defaults) every step succeeded, every
  Real output stayed finite, the initialisation and each step stayed within
  the work budget (`INIT_CPU_S`, `INIT_MB`, `STEP_CPU_S`) and the
  controller's estimate was valid within `VALID_WITHIN_S`;
- `mismatch`: a case that works alone and, in closed loop, every step
  succeeded and every output stayed finite, but the estimate was not valid
  within `VALID_WITHIN_S` because the plant differs from what the
  controller models and cannot know: a plant case of `UNMODELLED` (the
  robot's parameters, the sensors' noise, the drives' limits) with the
  default controller, or a controller model parameter whose robot the
  plant refuses (`plant_refused`), run with the default plant;
- `other`: anything else (with the reason), which the test refuses.
"""

from __future__ import annotations

import math
import re
import resource
import subprocess
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field

REALS = [0.0, -1.0, 1e-300, 1e300, math.nan, math.inf, -math.inf]
INTEGERS = [-1, 0, 99, 2**31 - 1]

# The model parameters of the robot, in both FMUs.
MODEL = ["m_p", "I_p", "m_s", "m_w", "k_s", "k_w", "a", "b", "h", "g", "d_x", "d_z", "d_delta"]
# What a refusal for a model parameter must not blame unless it is the case's.
BLAMED = {"Q_LQR", "R_LQR"} | {f"{v}_d_{e}" for v in ("x_p", "z_p", "delta_p") for e in ("start", "end")}
# Plant parameters the default controller does not know: with one of them
# changed the controller's model or noise model differs from the plant.
UNMODELLED = set(MODEL) | {"sigma_encoder", "sigma_force", "sigma_acc", "sigma_gyro", "u_s_drive_max", "u_l1_drive_max", "u_l2_drive_max"}

INIT_CPU_S = 1.0  # exit of initialisation, CPU time
INIT_MB = 200.0  # growth of the peak resident memory over it
STEP_CPU_S = 0.01  # each fmi2DoStep of 10 ms, CPU time
VALID_WITHIN_S = 1.0  # the controller's estimate in closed loop

# The guard of each case's process: it is killed beyond these.
WALL_LIMIT_S = 60.0
CPU_LIMIT_S = 30
MEMORY_LIMIT_B = 2 << 30

FMI2_WARNING = 1


@dataclass
class Case:
    fmu: str
    name: str
    value: float
    outcome: str = ""
    why: str = ""
    init_cpu_s: float = 0.0
    init_mb: float = 0.0
    step_cpu_s: float = 0.0
    valid_at: float | None = None
    log: list[str] = field(default_factory=list)

    @property
    def label(self) -> str:
        return f"{self.fmu} {self.name} = {self.value:g}"


def parameters(md) -> list[tuple[str, str]]:
    """(name, type) of every Real, Integer and Enumeration parameter."""
    return [
        (v.name, v.type)
        for v in md.modelVariables
        if v.causality == "parameter" and v.type in ("Real", "Integer", "Enumeration")
    ]


def range_values(lo: float, hi: float) -> list[float]:
    """The ends of `[lo, hi]` and three values inside, evenly spaced on a
    log scale (from `hi / 1e4` when `lo` is 0)."""
    base = lo if lo > 0 else hi * 1e-4
    return [lo, hi] + [base * (hi / base) ** (k / 4) for k in (1, 2, 3)]


def cases(fmu: str, md) -> list[Case]:
    out = []
    ranges = {v.name: (float(v.min), float(v.max)) for v in md.modelVariables if v.min is not None and v.max is not None}
    for name, ty in parameters(md):
        values = REALS if ty == "Real" else INTEGERS
        if name in MODEL:
            values = values + range_values(*ranges[name])
        out.extend(Case(fmu, name, float(v)) for v in values)
    return out


def _limits() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT_B, MEMORY_LIMIT_B))
    resource.setrlimit(resource.RLIMIT_CPU, (CPU_LIMIT_S, CPU_LIMIT_S))


def named(message: str) -> set[str]:
    """The names `message` quotes (`'Ts'`) or lists in quotes or
    parentheses, as the project's messages name parameters."""
    return {part.strip() for group in re.findall(r"'([^']*)'|\(([^()]*)\)", message) for text in group for part in text.split(",")}


def names_parameter(message: str, name: str) -> bool:
    """Whether `message` names `name` as the project's messages do."""
    return name in named(message)


def blames(errors: list[str], name: str, parameters: set[str]) -> str:
    """Why the refusal `errors` of the case `name` does not blame it
    ("": it does): a message naming parameters but not `name`, or, for a
    model parameter, one naming the weights or the reference."""
    naming = [e for e in errors if named(e) & parameters]
    if not naming:
        return f"no message names a parameter: {errors}"
    for e in naming:
        if name not in named(e):
            return f"a message names other parameters: {e}"
        if name in MODEL and named(e) & (BLAMED - {name}):
            return f"a model parameter's refusal names {sorted(named(e) & BLAMED)}: {e}"
    return ""


def _parse(case: Case, text: str) -> dict:
    got: dict = {}
    for line in text.splitlines():
        key, _, rest = line.partition("\t")
        if key == "log":
            case.log.append(rest)
        else:
            got[key] = rest
    return got


def judge(case: Case, got: dict, parameters: set[str], closed_loop: bool) -> None:
    """Sets `case.outcome` and `case.why` from the master's lines
    (`parameters`: the names of the FMU's parameters)."""
    errors = [m.split("\t", 1)[1] for m in case.log if int(m.split("\t", 1)[0]) > FMI2_WARNING]
    refused = int(got.get("set", 0)) > FMI2_WARNING or int(got.get("exit", 0)) > FMI2_WARNING
    if refused:
        stage = "set" if int(got["set"]) > FMI2_WARNING else "init"
        why = blames(errors, case.name, parameters | {case.name})
        case.outcome, case.why = ("other", f"refused at {stage}: {why}") if why else ("refused", stage)
        return
    case.init_cpu_s = float(got["init_cpu_s"])
    case.init_mb = float(got["init_mb"])
    runs = ["alone", "loop"] if closed_loop else ["alone"]
    case.step_cpu_s = max(float(got[f"{r}_step_cpu_s"]) for r in runs)
    problems = []
    for r in runs:
        if f"{r}_failed" in got:
            problems.append(f"{r}: a step failed after {got[f'{r}_steps']} steps: {errors}")
        if int(got[f"{r}_nonfinite"]):
            problems.append(f"{r}: {got[f'{r}_nonfinite']} non-finite outputs")
    if case.init_cpu_s > INIT_CPU_S:
        problems.append(f"initialisation took {case.init_cpu_s:.3g} s of CPU")
    if case.init_mb > INIT_MB:
        problems.append(f"initialisation took {case.init_mb:.3g} MB")
    if case.step_cpu_s > STEP_CPU_S:
        problems.append(f"a step took {case.step_cpu_s:.3g} s of CPU")
    late = False
    if closed_loop:
        v = got.get("valid_at", "none")
        case.valid_at = None if v == "none" else float(v)
        late = case.valid_at is None or case.valid_at > VALID_WITHIN_S
        # What the controller cannot know: a plant it does not model, or
        # (`plant_refused`) a robot its model describes that the plant
        # refuses, so that it runs with the default plant.
        unmodelled = (case.fmu == "plant" and case.name in UNMODELLED) or "plant_refused" in got
        if late and not unmodelled:
            problems.append(f"the estimate was not valid within {VALID_WITHIN_S} s (valid at {v})")
    if problems:
        case.outcome, case.why = "other", "; ".join(problems)
    elif late:
        refused = f"; the plant refuses it: {got['plant_refused']}" if "plant_refused" in got else ""
        case.outcome, case.why = "mismatch", f"estimate valid at {got.get('valid_at')}{refused}"
    else:
        case.outcome, case.why = "working", ""


def run(master: str, case: Case, fmu_dir: str, partner: tuple[str, str] | None, parameters: set[str]) -> Case:
    """One case in its own process (the test master), judged; `partner`:
    `("plant" | "shared-plant" | "controller", dir)` for the closed loop."""
    args = [master, "fuzz", fmu_dir, case.name, repr(case.value), *(partner or ())]
    try:
        p = subprocess.run(args, capture_output=True, text=True, timeout=WALL_LIMIT_S, preexec_fn=_limits)
    except subprocess.TimeoutExpired:
        case.outcome, case.why = "other", f"no answer within {WALL_LIMIT_S} s"
        return case
    if p.returncode != 0:
        case.outcome, case.why = "other", f"exit status {p.returncode}: {p.stderr.strip()[-500:]}"
        return case
    judge(case, _parse(case, p.stdout), parameters, partner is not None)
    return case


def run_all(master: str, jobs: list[tuple[Case, str, tuple[str, str] | None, set[str]]], workers: int = 2) -> list[Case]:
    """Every `(case, fmu dir, partner, parameter names)`, `workers`
    processes at a time."""
    with ThreadPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(lambda j: run(master, *j), jobs))


def table(results: list[Case]) -> str:
    """Per FMU: cases refused by name, accepted and working, accepted with a
    plant the controller does not model, other."""
    rows = [
        "| FMU | cases | refused by name (at set / at init) | accepted and working | plant the controller does not model | other |",
        "|---|---|---|---|---|---|",
    ]
    for fmu in dict.fromkeys(c.fmu for c in results):
        cs = [c for c in results if c.fmu == fmu]
        at_set = sum(c.outcome == "refused" and c.why == "set" for c in cs)
        at_init = sum(c.outcome == "refused" and c.why == "init" for c in cs)
        count = {o: sum(c.outcome == o for c in cs) for o in ("working", "mismatch", "other")}
        rows.append(f"| {fmu} | {len(cs)} | {at_set + at_init} ({at_set} / {at_init}) | {count['working']} | {count['mismatch']} | {count['other']} |")
    return "\n".join(rows)
