"""Bad input is refused with fmi2Error and a log message that names the
variable or the call; the process survives. Slack cables are reported with a
warning and the run goes on with finite values.

Instances are created with loggingOn = false: errors and warnings must be
logged regardless of debug logging.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from cablerobot.testing import (
    FMI2_ERROR,
    FMI2_WARNING,
    NO_NOISE,
    H,
    assert_logged,
    expect_fmi_error,
)

# ---------------------------------------------------------------------------
# Inputs and value references
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf], ids=["nan", "inf", "-inf"])
@pytest.mark.parametrize("name", ["u_s", "u_l2"])
def test_non_finite_input_refused(new_plant, plant_alive, name, value):
    p = new_plant().initialize(NO_NOISE)
    p.step(0.0)
    vr = p.var(name).valueReference

    def set_and_step():
        p.slave.setReal([vr], [value])
        p.step(H)  # if the value was taken, the step must refuse it

    expect_fmi_error(set_and_step, f"{name} = {value}")
    assert_logged(p, [name], f"{name} = {value}")
    plant_alive()


def test_unknown_value_reference_refused(new_plant, plant_alive):
    p = new_plant().initialize(NO_NOISE)
    vr = max(v.valueReference for v in p.md.modelVariables) + 1000
    expect_fmi_error(lambda: p.slave.setReal([vr], [1.0]), "fmi2SetReal of an unknown value reference")
    assert_logged(p, [str(vr)], "fmi2SetReal of an unknown value reference")
    q = new_plant().initialize(NO_NOISE)
    expect_fmi_error(lambda: q.slave.getReal([vr]), "fmi2GetReal of an unknown value reference")
    assert_logged(q, [str(vr)], "fmi2GetReal of an unknown value reference")
    plant_alive()


def test_value_reference_of_another_type_refused(new_plant, plant_alive):
    """fmi2SetInteger / fmi2GetBoolean on a value reference that is no variable of that type."""
    p = new_plant()
    p.slave.setupExperiment(startTime=0.0)
    p.slave.enterInitializationMode()
    md = p.md
    integer_vrs = {v.valueReference for v in md.modelVariables if v.type == "Integer"}
    vr = next(v.valueReference for v in md.modelVariables
              if v.type == "Real" and v.valueReference not in integer_vrs)
    expect_fmi_error(lambda: p.slave.setInteger([vr], [2]), f"fmi2SetInteger on value reference {vr}")
    assert_logged(p, [f"reference {vr}", f"vr {vr}", "fmi2SetInteger"], f"fmi2SetInteger on value reference {vr}")
    q = new_plant().initialize(NO_NOISE)
    boolean_vrs = {v.valueReference for v in md.modelVariables if v.type == "Boolean"}
    vr = max(boolean_vrs) + 1
    expect_fmi_error(lambda: q.slave.getBoolean([vr]), f"fmi2GetBoolean on value reference {vr}")
    assert_logged(q, [f"reference {vr}", f"vr {vr}", "fmi2GetBoolean"], f"fmi2GetBoolean on value reference {vr}")
    plant_alive()


@pytest.mark.parametrize("name", ["m_p", "k_w", "z_p_start"])
def test_fixed_parameter_after_initialization_refused(new_plant, plant_alive, name):
    p = new_plant().initialize(NO_NOISE)
    p.step(0.0)
    expect_fmi_error(lambda: p.set({name: 1.5 * float(p.var(name).start)}), f"setting {name} after initialisation")
    assert_logged(p, [name], f"setting {name} after initialisation")
    plant_alive()


# ---------------------------------------------------------------------------
# Parameters refused at fmi2ExitInitializationMode
# ---------------------------------------------------------------------------


def _init_refused(p, params, what):
    """Refused at the set call (outside the parameter's declared range) or
    at fmi2ExitInitializationMode."""
    p.slave.setupExperiment(startTime=0.0)
    p.slave.enterInitializationMode()
    try:
        p.set(params)
    except FMICallException as e:
        assert e.status == FMI2_ERROR, f"{what}: expected fmi2Error, got status {e.status}"
        return
    expect_fmi_error(p.slave.exitInitializationMode, what)


@pytest.mark.parametrize("name", ["m_p", "I_p", "m_s", "m_w"])
def test_non_positive_mass_refused(new_plant, plant_alive, name):
    p = new_plant()
    _init_refused(p, {name: -1.0}, f"{name} = -1")
    assert_logged(p, [name], f"{name} = -1")
    plant_alive()


@pytest.mark.parametrize(
    "case,params",
    [
        ("platform above the rail", {"z_p_start": -1.0}),
        ("platform at rail height", {"z_p_start": 0.0}),
        ("cables of zero length", {"z_p_start": 0.18}),  # x_p = s, a = b: P_i = A_i
    ],
)
def test_slack_or_degenerate_start_pose_refused(new_plant, plant_alive, case, params):
    p = new_plant()
    _init_refused(p, params, case)
    assert_logged(p, ["z_p_start", "slack", "length", "cable"], case)
    plant_alive()


# ---------------------------------------------------------------------------
# fmi2DoStep misuse
# ---------------------------------------------------------------------------

DOSTEP_WORDS = ["fmi2DoStep", "doStep", "communicationStepSize", "step size"]


@pytest.mark.parametrize("h", [0.0, -0.01])
def test_non_positive_step_refused(new_plant, plant_alive, h):
    p = new_plant().initialize(NO_NOISE)
    expect_fmi_error(lambda: p.step(0.0, h), f"doStep with h = {h}")
    assert_logged(p, DOSTEP_WORDS, f"doStep with h = {h}")
    plant_alive()


def test_mismatching_communication_point_refused(new_plant, plant_alive):
    p = new_plant().initialize(NO_NOISE)
    p.step(0.0)
    expect_fmi_error(lambda: p.step(0.5), "doStep at t = 0.5 when the instance is at t = 0.01")
    assert_logged(p, ["currentCommunicationPoint", "communication point", "fmi2DoStep", "doStep"],
                  "mismatching currentCommunicationPoint")
    plant_alive()


def test_step_past_stop_time_refused(new_plant, plant_alive):
    p = new_plant().initialize(NO_NOISE, stop_time=0.05)
    for k in range(5):
        p.step(k * H)  # up to the stop time: fine
    expect_fmi_error(lambda: p.step(5 * H), "doStep beyond stopTime = 0.05")
    assert_logged(p, ["stopTime", "stop time", "fmi2DoStep", "doStep"], "doStep beyond stopTime")
    plant_alive()


UNSUPPORTED = {
    # Co-Simulation without asynchronous steps, input interpolation or output derivatives
    "fmi2CancelStep": lambda p: p.slave.cancelStep(),
    "fmi2SetRealInputDerivatives": lambda p: p.slave.setRealInputDerivatives(p.vrs(["u_s"]), [1], [0.1]),
    "fmi2GetRealOutputDerivatives": lambda p: p.slave.getRealOutputDerivatives(p.vrs(["s"]), [1]),
}


@pytest.mark.parametrize("function", sorted(UNSUPPORTED))
def test_unsupported_functions_return_error(new_plant, plant_alive, plant_md, function):
    """Every FMI 2.0 function is exported; unsupported ones refuse without crashing."""
    cs = plant_md.coSimulation
    if function == "fmi2SetRealInputDerivatives" and cs.canInterpolateInputs:
        return  # supported: nothing to refuse
    if function == "fmi2GetRealOutputDerivatives" and cs.maxOutputDerivativeOrder > 0:
        return
    if function == "fmi2CancelStep" and cs.canRunAsynchronuously:
        return
    p = new_plant().initialize(NO_NOISE)
    expect_fmi_error(lambda: UNSUPPORTED[function](p), function)
    assert_logged(p, [function, function[4:]], function)
    plant_alive()


# ---------------------------------------------------------------------------
# Cable slack
# ---------------------------------------------------------------------------

CABLE_NAME = {
    1: re.compile(r"cable\s*(#|no\.?\s*)?1\b|cable_1\b|\bl1\b|\bF1\b|lambda_?1\b", re.I),
    2: re.compile(r"cable\s*(#|no\.?\s*)?2\b|cable_2\b|\bl2\b|\bF2\b|lambda_?2\b", re.I),
}
NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


@pytest.mark.parametrize("cable", [1, 2])
def test_cable_slack_reported_and_run_goes_on(new_plant, reference_summary, cable):
    """Pay out one winch at 2 m/s for 0.1 <= t < 0.6 s."""
    n = 100
    u = np.zeros((n + 1, 3))
    u[10:60, cable] = 2.0
    p = new_plant().initialize(NO_NOISE)
    names = p.real_outputs()
    out = np.empty((n + 1, len(names)))
    slack = np.zeros(n + 1, dtype=bool)
    for k in range(n + 1):
        p.set_inputs(u[k])
        out[k] = p.get(names)
        slack[k] = p.get_bool("cable_slack")
        if k < n:
            p.step(k * H)  # must not raise: the plant goes on
    bad = [nm for i, nm in enumerate(names) if not np.all(np.isfinite(out[:, i]))]
    assert not bad, f"non-finite outputs during slack: {bad}"
    F = out[:, names.index(f"F{cable}")]
    # the reference: the tension drops below tension_min as soon as the payout starts
    if cable == 1:
        assert reference_summary["slack"]["first_time_F1_below_tension_min"] == pytest.approx(0.1)
    assert np.all(F[:10] > 50.0), "taut before the payout"
    assert F[10] < 1.0 or F[11] < 1.0, f"F{cable} does not drop below tension_min: {F[9:13]}"
    assert not np.any(slack[:10]), "cable_slack raised before any cable went slack"
    first = int(np.argmax(slack)) if np.any(slack) else None
    assert first is not None, "cable_slack never raised"
    assert 10 <= first <= 11, f"cable_slack first raised at t = {first * H:.2f} s, slack began at 0.1 s"
    # the warning names the cable and the time
    warnings = [r for r in p.logs(FMI2_WARNING) if r.status == FMI2_WARNING]
    assert warnings, f"no warning logged; logged:\n{p.log_text()}"
    hits = [r for r in warnings if CABLE_NAME[cable].search(r.message)]
    assert hits, f"no warning names cable {cable}:\n{p.log_text()}"
    timed = [r for r in hits if any(0.09 <= float(x) <= 0.125 for x in NUMBER.findall(r.message))]
    assert timed, f"no warning about cable {cable} gives the time (0.1 .. 0.11 s):\n{p.log_text()}"
