"""Assertion helpers, reference data and small drivers of the test suite.

The pytest fixtures that hand out FMU instances are in tests/conftest.py;
what a test imports is here.
"""

from __future__ import annotations

import json

import numpy as np
from fmpy.fmi1 import FMICallException

from cablerobot.fmu import Fmu, H
from cablerobot.logs import FMI2_ERROR, STATUS_LABEL
from cablerobot.paths import ROOT
from cablerobot.scenarios import s3_tracking
from cablerobot.testing.contract import INPUTS

REFERENCE_DATA = ROOT / "tests" / "reference" / "data"
REPORT_DIR = ROOT / "target" / "test-reports"

# The plant at rest at its default pose, as its sensors read it without noise.
REST = {"s_meas": 16.0, "l1_meas": 5.35, "l2_meas": 5.35, "F1_meas": 18.9 * 9.81 / 2, "F2_meas": 18.9 * 9.81 / 2,
        "acc_x_meas": 0.0, "acc_z_meas": 9.81, "omega_meas": 0.0}  # fmt: skip

# S3 with the controller told where the plant starts (pose and the -0.5 m/s).
S3_START = dict(s3_tracking.START)
S3_PLANT = dict(s3_tracking.PLANT_PARAMS)
S3_CONTROLLER = {**s3_tracking.controller_parameters(2), **S3_START}


# ---------------------------------------------------------------------------
# Model descriptions
# ---------------------------------------------------------------------------


def by_name(md) -> dict:
    return {v.name: v for v in md.modelVariables}


def variable_unit(v) -> str | None:
    if v.unit is not None:
        return v.unit
    if v.declaredType is not None:
        return v.declaredType.unit
    return None


def start_value(v):
    """A variable's start value as a Python value of its type (None if it has none)."""
    if v.start is None:
        return None
    if v.type == "Boolean":
        return v.start in (True, "true", "1", 1)
    if v.type in ("Integer", "Enumeration"):
        return int(v.start)
    if v.type == "Real":
        return float(v.start)
    return v.start


# ---------------------------------------------------------------------------
# Refusals
# ---------------------------------------------------------------------------


def expect_fmi_error(call, what: str) -> FMICallException:
    """`call()` must be refused with fmi2Error (fmpy raises FMICallException)."""
    try:
        call()
    except FMICallException as e:
        assert e.status == FMI2_ERROR, f"{what}: expected fmi2Error, got status {e.status}"
        return e
    raise AssertionError(f"{what} was accepted (expected fmi2Error)")


def assert_logged(fmu: Fmu, keywords, what: str, min_status=FMI2_ERROR):
    """Some message of `fmu` at `min_status` or above names one of `keywords`."""
    kws = [k.lower() for k in keywords]
    for r in fmu.logs(min_status):
        if any(k in r.message.lower() for k in kws):
            return r
    raise AssertionError(
        f"{what}: no log message (status >= {STATUS_LABEL[min_status]}) names any of {list(keywords)}; "
        f"logged:\n{fmu.log_text()}"
    )


# ---------------------------------------------------------------------------
# The reference data (cablerobot.reference) and the plant driven with it
# ---------------------------------------------------------------------------


def load_csv(name: str) -> dict[str, np.ndarray]:
    """A reference CSV as a dict column name -> array."""
    path = REFERENCE_DATA / name
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    return {col: data[:, i] for i, col in enumerate(header)}


def load_summary() -> dict:
    with open(REFERENCE_DATA / "reference_summary.json") as f:
        return json.load(f)


def run_zoh(plant: Fmu, u_table, names, t0=0.0, h=H) -> np.ndarray:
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
        plant.slave.setReal(vr_u, [float(x) for x in u_table[k]])
        out[k] = plant.slave.getReal(vr_y)
        if k < n:
            plant.slave.doStep(currentCommunicationPoint=t0 + k * h, communicationStepSize=h)
    return out


def static_hold_inputs(summary_entry: dict, n_steps: int) -> np.ndarray:
    """Inputs that hold a static pose (they cancel the winch droop)."""
    u = np.array([summary_entry["u_s_hold"], summary_entry["u_l1_hold"], summary_entry["u_l2_hold"]])
    return np.tile(u, (n_steps + 1, 1))
