"""The S3 `.ssp` (`cablerobot.ssp`) in SSP readers other than the project's
own master, each as a user runs it, reporting what tests/test_interop.py and
scripts/interop.sh hold every reader to:

- the selectors the file sets (`controller` = 2, LTV; `command_delay` = 1),
  read back from the running controller where the reader can;
- the platform's distance from (6, 6) m at 20 s (`end`) and the largest
  over 15-20 s (`late`), S3's bands;
- (in the reader's output) the FMUs' warnings and the reader's own
  complaints about variables it cannot set.

    python -m cablerobot.interop READER [SSP]

runs one reader (`fmpy`, `ecos`, `libcosim`, `omsimulator-cli`,
`omsimulator-python`) on the file (default target/ssp/CableRobotS3.ssp)
and prints, after the reader's own log, one line `RESULT {...}`. Each runs
in a process of its own when tested (a reader's native log goes to that
process's output, and a crash cannot take the tests with it).

OMSimulator is on no package registry: `omsimulator-*` use the
installation at `OMSIMULATOR_HOME` (scripts/interop.sh finds one).
"""

from __future__ import annotations

import csv
import json
import math
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from cablerobot.fmu import H
from cablerobot.ssp import CONTROLLER_COMPONENT, PARAMETER_SET, SSP_PATH, T_END

TARGET = (6.0, 6.0)
SELECTORS = ("controller", "model_variant", "reference_source", "command_delay")
# What the file asks of the controller (cablerobot.ssp: S3 with LTV, Jacobi).
EXPECTED = {"controller": 2, "model_variant": 0, "reference_source": 0, "command_delay": 1}
# Lines by which a reader says that it could not handle or set a variable.
READER_REFUSALS = (
    "not supported",  # libcosim: FMI 2.0 Enumeration variable type not supported
    "No such variable",  # libcosim: SSP parameter set, unknown variable
    "No variable named",  # Ecos: no int variable registered under that name
    "Unknown signal",  # OMSimulator
)
# How each reader words an FMU's warning or error in its output.
WARNING_MARKS = ("fmi2Warning", "fmi2Error", "FMI status=warning", "FMI status=error", "[WARNING]", "[ERROR]")


def errors(ts, xs, zs) -> tuple[float, float]:
    """(distance from the target at the end, largest distance over 15-20 s), m."""
    end = math.hypot(xs[-1] - TARGET[0], zs[-1] - TARGET[1])
    late = max(math.hypot(x - TARGET[0], z - TARGET[1]) for t, x, z in zip(ts, xs, zs) if t >= 15.0 - 1e-9)
    return end, late


def run_fmpy(ssp: str) -> dict:
    """fmpy's SSP master (`cablerobot.ssp.simulate`); fmpy prints the FMUs'
    warnings (they log them with logging off too)."""
    from cablerobot import ssp as make_ssp

    r = make_ssp.simulate(Path(ssp))
    out = {}
    out["end"], out["late"] = errors(r["time"], r["plant.x_p"], r["plant.z_p"])
    return out


def run_ecos(ssp: str) -> dict:
    from ecospy import EcosSimulation
    from ecospy.lib import EcosLib

    EcosLib.set_log_level("debug")  # Ecos passes the FMUs' messages on at debug level
    out = {}
    with EcosSimulation(ssp_path=ssp, step_size=H) as sim:
        sim.init(parameter_set=PARAMETER_SET)
        out["read"] = {n: sim.get_integer(f"{CONTROLLER_COMPONENT}::{n}") for n in SELECTORS}
        ts, xs, zs = [], [], []
        while sim.get_time() < T_END - 1e-9:
            sim.step()
            ts.append(sim.get_time())
            xs.append(sim.get_real("plant::x_p"))
            zs.append(sim.get_real("plant::z_p"))
    out["end"], out["late"] = errors(ts, xs, zs)
    return out


def run_libcosim(ssp: str) -> dict:
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.INFO)  # the FMUs' warnings come as libcosim warnings
    ex = CosimExecution.from_ssp_file(ssp, step_size=round(H * 1e9))  # nanoseconds
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    c, p = index[CONTROLLER_COMPONENT], index["plant"]
    cvars = {v.name.decode(): v.reference for v in ex.slave_variables(c)}
    pvars = {v.name.decode(): v.reference for v in ex.slave_variables(p)}
    out = {"listed": [n for n in SELECTORS if n in cvars]}
    ts, xs, zs = [], [], []
    for k in range(round(T_END / H)):
        ex.step()
        if k == 0:
            out["read"] = {n: obs.last_integer_values(c, [cvars[n]])[0] for n in SELECTORS if n in cvars}
        x, z = obs.last_real_values(p, [pvars["x_p"], pvars["z_p"]])
        ts.append((k + 1) * H)
        xs.append(x)
        zs.append(z)
    out["end"], out["late"] = errors(ts, xs, zs)
    return out


def oms_home() -> Path | None:
    """The OMSimulator installation named by OMSIMULATOR_HOME, if any."""
    home = os.environ.get("OMSIMULATOR_HOME")
    return Path(home) if home and (Path(home) / "bin" / "OMSimulator").is_file() else None


def run_omsimulator_cli(ssp: str) -> dict:
    """`OMSimulator --stopTime=20 file.ssp` as a user types it (for an .ssp
    the command line takes start and stop time from its own options, 0 and
    1 s by default, not from the file's DefaultExperiment); the result file
    holds the plant's outputs."""
    out_dir = tempfile.mkdtemp()
    result = os.path.join(out_dir, "s3.csv")
    proc = subprocess.run(
        [str(oms_home() / "bin" / "OMSimulator"), f"--stopTime={T_END}", f"--resultFile={result}", f"--tempDir={out_dir}", ssp],
        capture_output=True,
        text=True,
        timeout=600,
    )
    print(proc.stdout + proc.stderr, flush=True)
    if proc.returncode != 0:
        raise SystemExit(f"OMSimulator exited with {proc.returncode}")
    with open(result) as f:
        rows = list(csv.reader(f))
    col = {name.strip().strip('"').split(".", 2)[-1]: i for i, name in enumerate(rows[0])}
    data = [[float(v) for v in row] for row in rows[1:]]
    ts = [r[0] for r in data]
    # the command line writes no parameters: the mode shows in the result
    # (LTV's error; tests/test_interop.py compares it with libcosim's)
    out = {"t_end": ts[-1]}
    out["end"], out["late"] = errors(ts, [r[col["plant.x_p"]] for r in data], [r[col["plant.z_p"]] for r in data])
    return out


def run_omsimulator_python(ssp: str) -> dict:
    home = oms_home()
    package = [home / lib for lib in ("lib", "lib64", "lib/x86_64-linux-gnu") if (home / lib / "OMSimulator").is_dir()]
    sys.path.insert(0, os.environ.get("OMSIMULATOR_PYTHONPATH") or str(package[0]))
    from OMSimulator import SSP, CRef

    model = SSP(ssp).instantiate()
    system = "CableRobotS3"
    # The Python API does not take the step from OMSimulator's annotation.
    model.setFixedStepSize(H)
    model.setResultFile("")
    model.initialize()
    out = {"read": {n: model.getValue(CRef(system, CONTROLLER_COMPONENT, n)) for n in SELECTORS}}
    ts, xs, zs = [], [], []
    for k in range(round(T_END / H)):
        t = (k + 1) * H
        model.stepUntil(t)
        ts.append(t)
        xs.append(model.getValue(CRef(system, "plant", "x_p")))
        zs.append(model.getValue(CRef(system, "plant", "z_p")))
    model.terminate()
    model.delete()
    out["end"], out["late"] = errors(ts, xs, zs)
    return out


READERS = {"fmpy": run_fmpy, "ecos": run_ecos, "libcosim": run_libcosim}
OMSIMULATOR = {"omsimulator-cli": run_omsimulator_cli, "omsimulator-python": run_omsimulator_python}


def run_reader(reader: str, ssp: Path, timeout: float = 600) -> tuple[dict, str]:
    """Runs `reader` on `ssp` in a new process: (its RESULT, its whole output)."""
    proc = subprocess.run(
        [sys.executable, "-m", "cablerobot.interop", reader, str(ssp)],
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    log = proc.stdout + proc.stderr
    lines = [line for line in proc.stdout.splitlines() if line.startswith("RESULT ")]
    if proc.returncode != 0 or not lines:
        raise AssertionError(f"{reader} failed (exit {proc.returncode}):\n{log[-4000:]}")
    return json.loads(lines[-1][len("RESULT ") :]), log


def fmu_warnings(log: str) -> list[str]:
    """The FMUs' warnings and errors in a reader's output."""
    return [line for line in log.splitlines() if any(m in line for m in WARNING_MARKS)]


def reader_refusals(log: str) -> list[str]:
    """The reader's complaints about variables it cannot handle or set."""
    return [line for line in log.splitlines() if any(m in line for m in READER_REFUSALS)]


def main() -> None:
    readers = {**READERS, **OMSIMULATOR}
    if len(sys.argv) not in (2, 3) or sys.argv[1] not in readers:
        raise SystemExit(f"usage: python -m cablerobot.interop {{{','.join(readers)}}} [SSP]")
    ssp = sys.argv[2] if len(sys.argv) == 3 else str(SSP_PATH)
    result = readers[sys.argv[1]](ssp)
    print("RESULT " + json.dumps(result), flush=True)


if __name__ == "__main__":
    main()
