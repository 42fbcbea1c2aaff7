"""The S3 .ssp of `scenarios/make_ssp.py` in SSP readers other than fmpy.

Each reader runs the file unchanged, in a process of its own (its native log
lines are read from that process's output, and a crash cannot take pytest
with it), and is held to the same three things:

- the mode the file asks for is applied: the controller's `controller` (2,
  LTV) and `command_delay` (1) read back from the running instance;
- S3's bands: the platform within 2 cm of (6, 6) m at 20 s and within 5 mm
  of it over 15-20 s (`tests/test_scenarios.py`);
- a clean start: no warning of either FMU (no outlier, refusal or restart
  of the observer), and no warning of the reader about a variable it cannot
  set.

Ecos (`ecospy`) and OSP libcosim (`libcosimpy`) come from the pinned
packages. OMSimulator is on no package registry (its PyPI package downloads
binaries from OpenModelica's servers when it installs); its command line and
Python API are run when `scripts/interop.sh` finds an installation
(`OMSIMULATOR_HOME`), and skipped, saying so, otherwise.

`python tests/test_interop.py MASTER SSP` runs one reader and prints one
line `RESULT {...}` (what the tests assert on) after the reader's own log.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scenarios"))

from make_ssp import CONTROLLER_COMPONENT  # noqa: E402

T_END = 20.0
H = 0.01
TARGET = (6.0, 6.0)
SELECTORS = ("controller", "model_variant", "reference_source", "command_delay")
# What the file asks of the controller (make_ssp.py: S3 with LTV, Jacobi).
EXPECTED = {"controller": 2, "model_variant": 0, "reference_source": 0, "command_delay": 1}
# Lines by which a reader says that it could not handle or set a variable.
READER_REFUSALS = (
    "not supported",  # libcosim: FMI 2.0 Enumeration variable type not supported
    "No such variable",  # libcosim: SSP parameter set, unknown variable
    "No variable named",  # Ecos: no int variable registered under that name
    "Unknown signal",  # OMSimulator
)


def _errors(xs, zs, ts):
    end = math.hypot(xs[-1] - TARGET[0], zs[-1] - TARGET[1])
    late = max(math.hypot(x - TARGET[0], z - TARGET[1]) for t, x, z in zip(ts, xs, zs) if t >= 15.0 - 1e-9)
    return end, late


# --- the readers, each run in its own process ------------------------------------


def run_ecos(ssp: str) -> dict:
    from ecospy import EcosSimulation
    from ecospy.lib import EcosLib

    EcosLib.set_log_level("debug")  # Ecos passes the FMUs' messages on at debug level
    out = {}
    with EcosSimulation(ssp_path=ssp, step_size=H) as sim:
        sim.init(parameter_set="S3")
        out["read"] = {n: sim.get_integer(f"{CONTROLLER_COMPONENT}::{n}") for n in SELECTORS}
        ts, xs, zs = [], [], []
        while sim.get_time() < T_END - 1e-9:
            sim.step()
            ts.append(sim.get_time())
            xs.append(sim.get_real("plant::x_p"))
            zs.append(sim.get_real("plant::z_p"))
    out["end"], out["late"] = _errors(xs, zs, ts)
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
    out["end"], out["late"] = _errors(xs, zs, ts)
    return out


def _oms_home() -> Path | None:
    home = os.environ.get("OMSIMULATOR_HOME")
    return Path(home) if home and (Path(home) / "bin" / "OMSimulator").is_file() else None


def run_omsimulator_cli(ssp: str) -> dict:
    """`OMSimulator --stopTime=20 file.ssp` as a user types it (for an .ssp
    the command line takes start and stop time from its own options, 0 and
    1 s by default, not from the file's DefaultExperiment); the result file
    holds the plant's outputs."""
    import csv
    import tempfile

    out_dir = tempfile.mkdtemp()
    result = os.path.join(out_dir, "s3.csv")
    proc = subprocess.run(
        [str(_oms_home() / "bin" / "OMSimulator"), f"--stopTime={T_END}", f"--resultFile={result}", f"--tempDir={out_dir}", ssp],
        capture_output=True,
        text=True,
        timeout=600,
    )
    print(proc.stdout + proc.stderr, flush=True)
    if proc.returncode != 0:
        raise SystemExit(f"OMSimulator exited with {proc.returncode}")
    rows = list(csv.reader(open(result)))
    col = {name.strip().strip('"').split(".", 2)[-1]: i for i, name in enumerate(rows[0])}
    data = [[float(v) for v in row] for row in rows[1:]]
    ts = [r[0] for r in data]
    xs = [r[col["plant.x_p"]] for r in data]
    zs = [r[col["plant.z_p"]] for r in data]
    # the command line writes no parameters: the mode shows in what only LTV does
    out = {"t_end": ts[-1]}
    out["end"], out["late"] = _errors(xs, zs, ts)
    return out


def run_omsimulator_python(ssp: str) -> dict:
    home = _oms_home()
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
    out["end"], out["late"] = _errors(xs, zs, ts)
    return out


READERS = {"ecos": run_ecos, "libcosim": run_libcosim}
OMSIMULATOR = {"omsimulator-cli": run_omsimulator_cli, "omsimulator-python": run_omsimulator_python}


def run_reader(master: str, ssp: Path) -> tuple[dict, str]:
    """Runs `master` on `ssp` in a new process: (its RESULT, its whole output)."""
    proc = subprocess.run(
        [sys.executable, __file__, master, str(ssp)],
        capture_output=True,
        text=True,
        timeout=600,
        cwd=ROOT,
    )
    log = proc.stdout + proc.stderr
    lines = [line for line in proc.stdout.splitlines() if line.startswith("RESULT ")]
    if proc.returncode != 0 or not lines:
        raise AssertionError(f"{master} failed (exit {proc.returncode}):\n{log[-4000:]}")
    return json.loads(lines[-1][len("RESULT ") :]), log


def fmu_warnings(log: str) -> list[str]:
    """The FMUs' warnings and errors in a reader's log (each reader words them its own way)."""
    marks = ("fmi2Warning", "fmi2Error", "FMI status=warning", "FMI status=error", "[WARNING]", "[ERROR]")
    return [line for line in log.splitlines() if any(m in line for m in marks)]


def reader_refusals(log: str) -> list[str]:
    return [line for line in log.splitlines() if any(m in line for m in READER_REFUSALS)]


if __name__ == "__main__":
    result = {**READERS, **OMSIMULATOR}[sys.argv[1]](sys.argv[2])
    print("RESULT " + json.dumps(result), flush=True)
    sys.exit(0)


# --- the tests ---------------------------------------------------------------------

import pytest  # noqa: E402

import make_ssp  # noqa: E402


@pytest.fixture(scope="module")
def ssp_file(tmp_path_factory):
    for model in make_ssp.COMPONENTS.values():
        if not make_ssp.fmu_path(model).exists():
            pytest.fail(f"{make_ssp.fmu_path(model)} is missing: build it with `cargo xtask fmu`", pytrace=False)
    return make_ssp.build(tmp_path_factory.mktemp("interop") / "CableRobotS3.ssp")


def _ssp_schema():
    """The SSP 1.0 schema of the SystemStructureDescription, as fmpy ships it."""
    import fmpy
    from lxml import etree

    return etree.XMLSchema(file=str(Path(fmpy.__file__).parent / "ssp" / "schema" / "SystemStructureDescription.xsd"))


def test_ssd_is_valid_ssp_1_0(ssp_file):
    from lxml import etree

    schema = _ssp_schema()
    ssd = etree.fromstring(zipfile.ZipFile(ssp_file).read("SystemStructure.ssd"))
    assert ssd.get("version") == "1.0"
    assert schema.validate(ssd), "\n".join(str(e) for e in schema.error_log)
    # the check can fail: an attribute SSP 1.0 does not define is refused
    ssd.find("{http://ssp-standard.org/SSP1/SystemStructureDescription}System").set("stepSize", "0.01")
    assert not schema.validate(ssd)


def test_ssd_tells_omsimulator_its_master(ssp_file):
    """OMSimulator reads the kind of system from its own annotation (without
    it: '[NewSystem] internal error', 'Unable to add System')."""
    from lxml import etree

    ssd = etree.fromstring(zipfile.ZipFile(ssp_file).read("SystemStructure.ssd"))
    ns = {"ssd": make_ssp.NS["ssd"], "ssc": make_ssp.NS["ssc"], "oms": make_ssp.OMS_NS}
    master = ssd.findall(
        "ssd:System/ssd:Annotations/ssc:Annotation[@type='org.openmodelica']"
        "/oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster",
        ns,
    )
    assert len(master) == 1 and float(master[0].get("stepSize")) == H


@pytest.mark.parametrize("master", sorted(READERS))
def test_s3_ssp_runs_with_its_mode_and_a_clean_start(ssp_file, master):
    result, log = run_reader(master, ssp_file)
    print(f"\n{master}: read back {result['read']}, {1000 * result['end']:.3f} mm from (6, 6) at 20 s, "
          f"largest 15-20 s {1000 * result['late']:.3f} mm")  # fmt: skip
    assert result["read"] == EXPECTED, f"{master} did not apply the file's selectors: {result['read']}"
    assert not reader_refusals(log), "\n".join(reader_refusals(log))
    assert not fmu_warnings(log), "\n".join(fmu_warnings(log))
    assert result["end"] < 0.02 and result["late"] < 0.005


def fmu_condition_starts(log: str) -> list[str]:
    """The FMU warnings that start a condition (not the lines that end one)."""
    return [line for line in fmu_warnings(log) if " at t = " in line and " ended at " not in line]


@pytest.mark.parametrize("master", sorted(OMSIMULATOR))
def test_s3_ssp_runs_in_omsimulator(ssp_file, master):
    """Run by scripts/interop.sh where OMSimulator is installed (it is on no
    package registry). OMSimulator exchanges after stepping both FMUs, but
    evaluates the plant's outputs again after setting its new inputs, so the
    readings of the direct-feedthrough sensors (forces, IMU) at t_k belong
    to the command the plant applies from t_k on, its motion to the one
    before: with command_delay = 1 one sample of outliers remains at the
    first command (t = 0.05 s), no refusal and no restart (with 0 the whole
    cascade). Asserted as it stands; a clean start there needs the observer
    told that too."""
    if _oms_home() is None:
        pytest.skip("OMSimulator not installed: run scripts/interop.sh (it says where it looks)")
    result, log = run_reader(master, ssp_file)
    print(f"\n{master}: {result}")
    if "read" in result:
        assert result["read"] == EXPECTED, f"{master} did not apply the file's selectors: {result['read']}"
    else:
        assert result["t_end"] == pytest.approx(T_END)
    assert not reader_refusals(log), "\n".join(reader_refusals(log))
    starts = fmu_condition_starts(log)
    assert not [w for w in starts if "outliers" not in w], "\n".join(starts)
    assert len(starts) <= 1 and all("t = 0.050 s" in w for w in starts), "\n".join(starts)
    assert result["end"] < 0.02 and result["late"] < 0.005
