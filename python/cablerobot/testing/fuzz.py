"""The parameter fuzz: every parameter of an FMU set to each of the values
a careless user or a broken script would send (Reals 0, -1, 1e-300,
1e300, NaN, +-inf; Integers and Enumerations -1, 0, 99, 2^31-1), each case
in a process of its own (the test master's `fuzz` run) with a time and a
memory limit, two at a time.

A case ends in one of three ways:

- `refused`: the set call or fmi2ExitInitializationMode returned an error
  and an error message names the parameter;
- `working`: accepted, and alone for 2 s (the controller also in closed
  loop with a plant at its defaults for 2 s) every step succeeded, every
  Real output stayed finite, the initialisation and each step stayed within
  the work budget (`INIT_CPU_S`, `INIT_MB`, `STEP_CPU_S`) and the
  controller's estimate was valid within `VALID_WITHIN_S`;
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


def parameters(md) -> list[tuple[str, str]]:
    """(name, type) of every Real, Integer and Enumeration parameter."""
    return [
        (v.name, v.type)
        for v in md.modelVariables
        if v.causality == "parameter" and v.type in ("Real", "Integer", "Enumeration")
    ]


def cases(fmu: str, md) -> list[Case]:
    out = []
    for name, ty in parameters(md):
        values = REALS if ty == "Real" else INTEGERS
        out.extend(Case(fmu, name, float(v)) for v in values)
    return out


def _limits() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT_B, MEMORY_LIMIT_B))
    resource.setrlimit(resource.RLIMIT_CPU, (CPU_LIMIT_S, CPU_LIMIT_S))


def names_parameter(message: str, name: str) -> bool:
    """Whether `message` names `name` as the project's messages do: quoted
    (`'Ts'`) or in a quoted or parenthesised list of names."""
    for group in re.findall(r"'([^']*)'|\(([^()]*)\)", message):
        for text in group:
            if name in (part.strip() for part in text.split(",")):
                return True
    return False


def _parse(case: Case, text: str) -> dict:
    got: dict = {}
    for line in text.splitlines():
        key, _, rest = line.partition("\t")
        if key == "log":
            case.log.append(rest)
        else:
            got[key] = rest
    return got


def judge(case: Case, got: dict, controller: bool) -> None:
    """Sets `case.outcome` and `case.why` from the master's lines."""
    errors = [m.split("\t", 1)[1] for m in case.log if int(m.split("\t", 1)[0]) > FMI2_WARNING]
    refused = int(got.get("set", 0)) > FMI2_WARNING or int(got.get("exit", 0)) > FMI2_WARNING
    if refused:
        stage = "set" if int(got["set"]) > FMI2_WARNING else "init"
        if any(names_parameter(e, case.name) for e in errors):
            case.outcome, case.why = "refused", stage
        else:
            case.outcome, case.why = "other", f"refused at {stage} without naming it: {errors}"
        return
    case.init_cpu_s = float(got["init_cpu_s"])
    case.init_mb = float(got["init_mb"])
    runs = ["alone", "loop"] if controller else ["alone"]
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
    if controller:
        v = got.get("valid_at", "none")
        case.valid_at = None if v == "none" else float(v)
        if case.valid_at is None or case.valid_at > VALID_WITHIN_S:
            problems.append(f"the estimate was not valid within {VALID_WITHIN_S} s (valid at {v})")
    case.outcome, case.why = ("other", "; ".join(problems)) if problems else ("working", "")


def run(master: str, case: Case, fmu_dir: str, plant_dir: str | None) -> Case:
    """One case in its own process (the test master), judged."""
    args = [master, "fuzz", fmu_dir, case.name, repr(case.value)]
    if plant_dir is not None:
        args.append(plant_dir)
    try:
        p = subprocess.run(args, capture_output=True, text=True, timeout=WALL_LIMIT_S, preexec_fn=_limits)
    except subprocess.TimeoutExpired:
        case.outcome, case.why = "other", f"no answer within {WALL_LIMIT_S} s"
        return case
    if p.returncode != 0:
        case.outcome, case.why = "other", f"exit status {p.returncode}: {p.stderr.strip()[-500:]}"
        return case
    judge(case, _parse(case, p.stdout), plant_dir is not None)
    return case


def run_all(master: str, jobs: list[tuple[Case, str, str | None]], workers: int = 2) -> list[Case]:
    """Every `(case, fmu dir, plant dir)`, `workers` processes at a time."""
    with ThreadPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(lambda j: run(master, *j), jobs))


def table(results: list[Case]) -> str:
    """Per FMU: cases refused by name, accepted and working, other."""
    rows = ["| FMU | cases | refused by name (at set / at init) | accepted and working | other |", "|---|---|---|---|---|"]
    for fmu in dict.fromkeys(c.fmu for c in results):
        cs = [c for c in results if c.fmu == fmu]
        at_set = sum(c.outcome == "refused" and c.why == "set" for c in cs)
        at_init = sum(c.outcome == "refused" and c.why == "init" for c in cs)
        working = sum(c.outcome == "working" for c in cs)
        other = sum(c.outcome == "other" for c in cs)
        rows.append(f"| {fmu} | {len(cs)} | {at_set + at_init} ({at_set} / {at_init}) | {working} | {other} |")
    return "\n".join(rows)
