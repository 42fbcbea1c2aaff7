"""Shared fixtures and helpers for the CableRobotPlant FMU tests (fmpy).

The FMU is expected at ``target/fmu/CableRobotPlant.fmu`` (``cargo xtask
fmu``). A missing FMU makes every test that needs it *fail* with a message
saying how to build it; nothing is skipped.

The test modules import the helpers of this file (``from conftest import
...``); the fixtures below hand out ready-made plant instances.
"""

from __future__ import annotations

import itertools
import json
import math
from ctypes import byref
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

TESTS_DIR = Path(__file__).resolve().parent
REPO_ROOT = Path(__file__).resolve().parents[1]
FMU_DIR = REPO_ROOT / "target/fmu"
FMU_PATH = FMU_DIR / "CableRobotPlant.fmu"
REFERENCE_DATA = TESTS_DIR / "reference" / "data"
REPORT_DIR = REPO_ROOT / "target" / "test-reports"

H = 0.01  # communication step of every scenario, s

FMI2_OK, FMI2_WARNING, FMI2_DISCARD, FMI2_ERROR, FMI2_FATAL = range(5)
STATUS_LABEL = ["OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING"]

# ---------------------------------------------------------------------------
# The interface contract (spec/fmu-interface.md, spec/cable-robot.md)
# ---------------------------------------------------------------------------

INPUTS = ["u_s", "u_l1", "u_l2"]

# name -> unit
SENSOR_OUTPUTS = {
    "s_meas": "m",
    "l1_meas": "m",
    "l2_meas": "m",
    "F1_meas": "N",
    "F2_meas": "N",
    "acc_x_meas": "m/s2",
    "acc_z_meas": "m/s2",
    "omega_meas": "rad/s",
}
EXACT_OUTPUTS = {
    "s": "m",
    "l1": "m",
    "l2": "m",
    "x_p": "m",
    "z_p": "m",
    "delta_p": "rad",
    "v_s": "m/s",
    "v_l1": "m/s",
    "v_l2": "m/s",
    "v_x_p": "m/s",
    "v_z_p": "m/s",
    "omega_p": "rad/s",
    "F1": "N",
    "F2": "N",
    "phi": "rad",
    "constraint_residual": "m",
}
BOOLEAN_OUTPUTS = ["cable_slack"]

# Outputs this test suite needs beyond the interface spec's list.
EXTRA_OUTPUTS = {"energy": "J", "drive_work": "J"}

# name -> (default, unit); unit None: not checked (no unit in the spec's list)
PARAMETERS = {
    "m_p": (18.9, "kg"),
    "I_p": (2.5, "kg.m2"),
    "m_s": (1000.0, "kg"),
    "m_w": (1000.0, "kg"),
    "k_s": (2.0e4, "N.s/m"),
    "k_w": (2.0e4, "N.s/m"),
    "a": (0.5, "m"),
    "b": (0.5, "m"),
    "h": (0.18, "m"),
    "g": (9.81, "m/s2"),
    "d_x": (0.0, "N.s/m"),
    "d_z": (0.0, "N.s/m"),
    "d_delta": (0.0, None),
    "s_start": (16.0, "m"),
    "x_p_start": (16.0, "m"),
    "z_p_start": (5.53, "m"),
    "delta_p_start": (0.0, "rad"),
    "v_s_start": (0.0, "m/s"),
    "v_x_p_start": (0.0, "m/s"),
    "v_z_p_start": (0.0, "m/s"),
    "omega_p_start": (0.0, "rad/s"),
    "sigma_encoder": (1e-4, "m"),
    "sigma_force": (0.5, "N"),
    "sigma_acc": (0.02, "m/s2"),
    "sigma_gyro": (0.002, "rad/s"),
    "noise_seed": (1, None),
    "tension_min": (1.0, "N"),
}
INTEGER_PARAMETERS = {"noise_seed"}

SIGMAS = ["sigma_encoder", "sigma_force", "sigma_acc", "sigma_gyro"]
NO_NOISE = {name: 0.0 for name in SIGMAS}

POSITIONS = ["s", "l1", "l2", "x_p", "z_p", "delta_p"]
VELOCITIES = ["v_s", "v_l1", "v_l2", "v_x_p", "v_z_p", "omega_p"]


# ---------------------------------------------------------------------------
# FMU file
# ---------------------------------------------------------------------------


def require_fmu() -> Path:
    if not FMU_PATH.is_file():
        pytest.fail(
            f"CableRobotPlant FMU not found at {FMU_PATH.relative_to(REPO_ROOT)} "
            "(build it with `cargo xtask fmu`)",
            pytrace=False,
        )
    return FMU_PATH


@pytest.fixture(scope="session")
def fmu_path() -> Path:
    return require_fmu()


@pytest.fixture(scope="session")
def model_description(fmu_path):
    return read_model_description(str(fmu_path))


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory):
    return extract(str(fmu_path), unzipdir=str(tmp_path_factory.mktemp("CableRobotPlant")))


@pytest.fixture(scope="session")
def reference_summary():
    with open(REFERENCE_DATA / "reference_summary.json") as f:
        return json.load(f)


def load_csv(name: str) -> dict[str, np.ndarray]:
    """A reference CSV as a dict column name -> array."""
    path = REFERENCE_DATA / name
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    return {col: data[:, i] for i, col in enumerate(header)}


def variable_unit(v) -> str | None:
    if v.unit is not None:
        return v.unit
    if v.declaredType is not None:
        return v.declaredType.unit
    return None


# ---------------------------------------------------------------------------
# Log capture
#
# fmpy formats the FMU's variadic log messages with a native proxy
# (fmpy.logging.addLoggerProxy). The proxy keeps *one* Python target per
# process, so all instances share one Python logger here and the messages are
# told apart by the componentEnvironment pointer that each instance gets in its
# own fmi2CallbackFunctions (FMI 2.0: the FMU passes it back to the logger).
# ---------------------------------------------------------------------------


@dataclass
class LogRecord:
    env: int | None
    instance: str
    status: int
    category: str
    message: str

    def __str__(self):
        label = STATUS_LABEL[self.status] if 0 <= self.status < 6 else str(self.status)
        return f"[{label}] {self.instance} ({self.category}): {self.message}"


LOG: list[LogRecord] = []


def _log_target(env, instance_name, status, category, message):
    LOG.append(
        LogRecord(
            env=env,
            instance=(instance_name or b"").decode("utf-8", "replace"),
            status=int(status),
            category=(category or b"").decode("utf-8", "replace"),
            message=(message or b"").decode("utf-8", "replace"),
        )
    )


_LOG_TARGET = fmi2CallbackLoggerTYPE(_log_target)
_ALLOCATE = fmi2CallbackAllocateMemoryTYPE(calloc)
_FREE = fmi2CallbackFreeMemoryTYPE(free)
_env_keys = itertools.count(1)


def _proxy_logger():
    """(Re-)install the Python log target behind fmpy's native proxy."""
    cb = fmi2CallbackFunctions()
    cb.logger = _LOG_TARGET
    addLoggerProxy(byref(cb))  # replaces cb.logger by the formatting proxy
    return cb.logger


def make_callbacks(env_key: int) -> fmi2CallbackFunctions:
    cb = fmi2CallbackFunctions()
    cb.logger = _proxy_logger()
    cb.allocateMemory = _ALLOCATE
    cb.freeMemory = _FREE
    cb.componentEnvironment = env_key
    return cb


# ---------------------------------------------------------------------------
# A plant instance driven through fmpy's low-level FMI 2.0 API
# ---------------------------------------------------------------------------


class Plant:
    """One instance of CableRobotPlant (fmpy.fmi2.FMU2Slave)."""

    def __init__(self, unzipdir, model_description, name: str | None = None, logging_on=False):
        self.md = model_description
        self.env_key = next(_env_keys)
        self.name = name or f"plant{self.env_key}"
        self.variables = {v.name: v for v in model_description.modelVariables}
        self.fmu = FMU2Slave(
            guid=model_description.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=model_description.coSimulation.modelIdentifier,
            instanceName=self.name,
        )
        self.callbacks = make_callbacks(self.env_key)
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
        self.freed = False
        self._vr_cache: dict[tuple, list[int]] = {}

    # --- variables ---------------------------------------------------------

    def var(self, name):
        try:
            return self.variables[name]
        except KeyError:
            raise AssertionError(f"the plant has no variable named {name!r}") from None

    def vrs(self, names) -> list[int]:
        key = tuple(names)
        if key not in self._vr_cache:
            self._vr_cache[key] = [self.var(n).valueReference for n in names]
        return self._vr_cache[key]

    def set(self, values: dict | None = None, **kw):
        values = dict(values or {}, **kw)
        for name, value in values.items():
            v = self.var(name)
            if v.type == "Real":
                self.fmu.setReal([v.valueReference], [float(value)])
            elif v.type in ("Integer", "Enumeration"):
                self.fmu.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            else:
                raise AssertionError(f"cannot set {name} of type {v.type}")

    def set_inputs(self, u):
        self.fmu.setReal(self.vrs(INPUTS), [float(x) for x in u])

    def get(self, names) -> np.ndarray:
        return np.array(self.fmu.getReal(self.vrs(names)), dtype=float)

    def get1(self, name) -> float:
        return self.get([name])[0]

    def get_bool(self, name) -> bool:
        return bool(self.fmu.getBoolean(self.vrs([name]))[0])

    def real_outputs(self) -> list[str]:
        return [v.name for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]

    # --- life cycle --------------------------------------------------------

    def initialize(self, params: dict | None = None, start_time=0.0, stop_time=None, tolerance=None):
        self.fmu.setupExperiment(tolerance=tolerance, startTime=start_time, stopTime=stop_time)
        self.fmu.enterInitializationMode()
        if params:
            self.set(params)
        self.fmu.exitInitializationMode()
        return self

    def step(self, t, h=H):
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def free(self):
        if self.freed:
            return
        self.freed = True
        try:
            self.fmu.terminate()
        except Exception:
            pass  # not allowed in every state (e.g. after an error); freeing is
        self.fmu.freeInstance()

    # --- logging -----------------------------------------------------------

    def logs(self, min_status=FMI2_OK) -> list[LogRecord]:
        return [r for r in LOG if r.env == self.env_key and r.status >= min_status]

    def log_text(self, min_status=FMI2_OK) -> str:
        return "\n".join(str(r) for r in self.logs(min_status)) or "(nothing logged)"


def run_zoh(plant: Plant, u_table, names, t0=0.0, h=H) -> np.ndarray:
    """Drive the plant with inputs u_table[k] held on [t_k, t_k+1).

    At every communication point t_k the inputs u(t_k) are set first and the
    outputs are read before doStep(t_k, h), so direct-feedthrough outputs
    (tensions, accelerations) belong to u(t_k), as in the reference CSVs.
    Returns an array (len(u_table), len(names)).
    """
    n = len(u_table) - 1
    out = np.empty((n + 1, len(names)))
    vr_u = plant.vrs(INPUTS)
    vr_y = plant.vrs(names)
    for k in range(n + 1):
        plant.fmu.setReal(vr_u, [float(x) for x in u_table[k]])
        out[k] = plant.fmu.getReal(vr_y)
        if k < n:
            plant.fmu.doStep(currentCommunicationPoint=t0 + k * h, communicationStepSize=h)
    return out


def static_hold_inputs(summary_entry: dict, n_steps: int) -> np.ndarray:
    """Inputs that hold a static pose (they cancel the winch droop)."""
    u = np.array([summary_entry["u_s_hold"], summary_entry["u_l1_hold"], summary_entry["u_l2_hold"]])
    return np.tile(u, (n_steps + 1, 1))


@pytest.fixture
def new_plant(unzipdir, model_description):
    """Factory: new_plant(name=None, logging_on=False) -> instantiated Plant.

    Every instance is freed after the test.
    """
    created: list[Plant] = []

    def factory(name=None, logging_on=False) -> Plant:
        p = Plant(unzipdir, model_description, name=name, logging_on=logging_on)
        created.append(p)
        return p

    yield factory
    for p in created:
        p.free()


@pytest.fixture
def plant_alive(new_plant):
    """Call after provoking an error: a new instance still works in this process."""

    def check():
        p = new_plant()
        p.initialize(NO_NOISE)
        p.step(0.0)
        assert math.isfinite(p.get1("z_p"))
        p.free()

    return check


def expect_fmi_error(call, what: str):
    """`call()` must be refused with fmi2Error (fmpy raises FMICallException)."""
    try:
        call()
    except FMICallException as e:
        assert e.status == FMI2_ERROR, f"{what}: expected fmi2Error, got status {e.status}"
        return e
    raise AssertionError(f"{what} was accepted (expected fmi2Error)")


def assert_logged(plant: Plant, keywords, what: str, min_status=FMI2_ERROR):
    """Some message of `plant` at `min_status` or above names one of `keywords`."""
    records = plant.logs(min_status)
    kws = [k.lower() for k in keywords]
    for r in records:
        if any(k in r.message.lower() for k in kws):
            return r
    raise AssertionError(
        f"{what}: no log message (status >= {STATUS_LABEL[min_status]}) names any of {list(keywords)}; "
        f"logged:\n{plant.log_text()}"
    )
