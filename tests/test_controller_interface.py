"""The controller FMU as a file: validation, modelDescription.xml against the
interface of docs/interface.md (names, causality, variability, units,
defaults), outputs without direct feedthrough.
"""

from __future__ import annotations

import math
import zipfile

import pytest
from fmpy.validation import validate_fmu

from cablerobot.testing import (
    COMMANDS,
    DESIRED,
    ESTIMATES,
    FEEDFORWARD,
    MANUAL,
    MODEL_PARAMETERS,
    RATE_ESTIMATE,
    REFERENCE,
    S3_Q,
    S3_R,
    SENSOR_OUTPUTS,
    SENSORS,
    SIGMAS,
    START_POSE,
    by_name,
    start_value,
    variable_unit,
)
from cablerobot.testing import (
    PARAMETERS as PLANT_PARAMETERS,
)

# ---------------------------------------------------------------------------
# The file
# ---------------------------------------------------------------------------


def test_validate_fmu_reports_no_problems(controller_path):
    problems = validate_fmu(str(controller_path))
    assert problems == [], "fmpy.validate_fmu found problems:\n" + "\n".join(problems)


def test_fmi_version_identifier_and_binary(controller_path, controller_md):
    md = controller_md
    assert md.fmiVersion == "2.0"
    assert md.coSimulation is not None, "not a Co-Simulation FMU"
    assert md.coSimulation.modelIdentifier == "CableRobotController"
    with zipfile.ZipFile(controller_path) as zf:
        names = zf.namelist()
    assert "binaries/linux64/CableRobotController.so" in names


def test_capability_flags(controller_md):
    cs = controller_md.coSimulation
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canGetAndSetFMUstate
    assert cs.canSerializeFMUstate
    assert cs.canNotUseMemoryManagementFunctions


def test_default_experiment_step_size(controller_md):
    de = controller_md.defaultExperiment
    assert de is not None and de.stepSize is not None
    assert float(de.stepSize) == pytest.approx(0.01, rel=1e-12)


def test_unit_definitions_with_degrees(controller_md):
    units = {u.name: u for u in controller_md.unitDefinitions}
    for name in ["m", "m/s", "rad", "rad/s", "N", "s"]:
        assert name in units, f"unit {name!r} missing from UnitDefinitions (have {sorted(units)})"
    assert any(d.name == "deg" for d in units["rad"].displayUnits), "unit 'rad' has no display unit 'deg'"


# ---------------------------------------------------------------------------
# Variables
# ---------------------------------------------------------------------------


def _check(v, name, causality, type_, unit=None, variabilities=None):
    assert v is not None, f"variable {name!r} missing"
    assert v.causality == causality, f"{name}: causality {v.causality!r}, expected {causality!r}"
    assert v.type == type_ or (type_ == "Integer" and v.type == "Enumeration"), f"{name}: type {v.type}"
    if variabilities:
        assert v.variability in variabilities, f"{name}: variability {v.variability!r}, expected one of {variabilities}"
    if unit is not None:
        assert variable_unit(v) == unit, f"{name}: unit {variable_unit(v)!r}, expected {unit!r}"


SIGNAL = ("continuous", "discrete")
PARAM = ("fixed", "tunable")


@pytest.mark.parametrize("name", SENSORS)
def test_sensor_inputs(controller_md, name):
    v = by_name(controller_md).get(name)
    _check(v, name, "input", "Real", SENSOR_OUTPUTS[name], SIGNAL)


def test_enable_and_manual_inputs(controller_md):
    vs = by_name(controller_md)
    _check(vs.get("enable"), "enable", "input", "Boolean", None, ("discrete",))
    assert start_value(vs["enable"]) is True, "enable must start true"
    for name in MANUAL:
        _check(vs.get(name), name, "input", "Real", "m/s", SIGNAL)
        assert start_value(vs[name]) == 0.0, f"{name} must start at 0"


@pytest.mark.parametrize("name", COMMANDS + FEEDFORWARD)
def test_command_outputs(controller_md, name):
    _check(by_name(controller_md).get(name), name, "output", "Real", "m/s", SIGNAL)


@pytest.mark.parametrize("name", sorted(ESTIMATES))
def test_estimate_outputs(controller_md, name):
    _check(by_name(controller_md).get(name), name, "output", "Real", ESTIMATES[name], SIGNAL)


def test_rotation_rate_estimate(controller_md):
    vs = by_name(controller_md)
    present = [n for n in RATE_ESTIMATE if n in vs]
    assert present, f"none of {RATE_ESTIMATE} is an output"
    _check(vs[present[0]], present[0], "output", "Real", "rad/s", SIGNAL)


@pytest.mark.parametrize("name", sorted(DESIRED))
def test_desired_state_outputs(controller_md, name):
    _check(by_name(controller_md).get(name), name, "output", "Real", DESIRED[name], SIGNAL)


def test_angles_display_in_degrees(controller_md):
    vs = by_name(controller_md)
    for name in ["delta_p_est", "phi_est", "delta_p_d", "delta_p_d_end"]:
        assert vs[name].displayUnit == "deg" or (
            vs[name].declaredType is not None and vs[name].declaredType.displayUnit == "deg"
        ), f"{name} has no display unit deg"


def test_outputs_have_no_direct_feedthrough(controller_md):
    outputs = {v.name for v in controller_md.modelVariables if v.causality == "output"}
    listed = {u.variable.name: u.dependencies for u in controller_md.outputs}
    assert outputs == set(listed), f"outputs missing from ModelStructure: {sorted(outputs - set(listed))}"
    bad = [n for n, d in listed.items() if d is None or len(d) > 0]
    assert not bad, f'outputs without dependencies="" (they would depend on the inputs): {sorted(bad)}'


def test_controller_and_variant_parameters(controller_md):
    vs = by_name(controller_md)
    for name, default in [("controller", 1), ("model_variant", 0)]:
        _check(vs.get(name), name, "parameter", "Integer", None, PARAM)
        assert start_value(vs[name]) == default, f"{name}: default {vs[name].start}, expected {default}"
    _check(vs.get("Ts"), "Ts", "parameter", "Real", "s", PARAM)
    assert start_value(vs["Ts"]) == pytest.approx(0.01, rel=1e-12)
    _check(vs.get("t_on"), "t_on", "parameter", "Real", "s", PARAM)
    assert start_value(vs["t_on"]) == 0.0
    _check(vs.get("hold_at_on"), "hold_at_on", "parameter", "Boolean", None, PARAM)
    assert start_value(vs["hold_at_on"]) is False


def test_enumerations_list_the_choices(controller_md):
    """controller and model_variant are FMI enumerations with named items,
    values and defaults as before (0..4 and 0..2)."""
    vs = by_name(controller_md)
    for name, n, names in [
        ("controller", 5, ["feedforward_only", "maggi_lti", "maggi_ltv", "descriptor_lti", "ode_minimal_lti"]),
        ("model_variant", 3, ["full", "fixed_trolley", "synchronous_cables"]),
    ]:
        v = vs[name]
        assert v.type == "Enumeration", f"{name}: type {v.type}"
        items = v.declaredType.items
        assert sorted(int(i.value) for i in items)[:n] == list(range(n)), f"{name}: items {items}"
        got = {int(i.value): i.name for i in items}
        assert [got[k] for k in range(n)] == names
        assert all(i.description for i in items), f"{name}: items without a description"


def test_robustness_parameters_and_outputs(controller_md):
    vs = by_name(controller_md)
    _check(vs.get("init_from_readings"), "init_from_readings", "parameter", "Boolean", None, PARAM)
    assert start_value(vs["init_from_readings"]) is True
    for name, default in [("u_s_max", 2.0), ("u_l_max", 1.0)]:
        _check(vs.get(name), name, "parameter", "Real", "m/s", PARAM)
        assert start_value(vs[name]) == default
    for name in ["estimate_valid", "saturated", "active"]:
        _check(vs.get(name), name, "output", "Boolean", None, ("discrete",))


def test_log_categories_and_default_experiment(controller_md, plant_md):
    for md, own in [(controller_md, {"logReadings", "logObserver", "logLimits", "logTiming"}), (plant_md, {"logSlack"})]:
        names = {c.name for c in md.logCategories}
        assert own | {"logStatusWarning", "logStatusError", "logAll"} <= names, names
        e = md.defaultExperiment
        assert float(e.stopTime) == 20.0 and float(e.stepSize) == 0.01


def test_initial_unknowns_name_their_dependencies(controller_md, plant_md):
    """Every InitialUnknown lists its dependencies (a missing list means
    "depends on every known" and makes masters see algebraic loops): the
    controller's initial commands depend on the manual inputs, never on the
    sensors; the plant's initial F*_meas and acc_* depend on u."""
    for md in (controller_md, plant_md):
        for u in md.initialUnknowns:
            assert u.dependencies is not None, f"{u.variable.name}: no dependencies attribute"
    deps = {u.variable.name: {d.name for d in u.dependencies} for u in controller_md.initialUnknowns}
    sensors = set(SENSORS)
    for name, d in deps.items():
        assert not (d & sensors), f"initial {name} depends on sensors {d & sensors}"
    assert "u_s_manual" in deps["u_s"]
    pdeps = {u.variable.name: {d.name for d in u.dependencies} for u in plant_md.initialUnknowns}
    for name in ["F1_meas", "F2_meas", "acc_x_meas", "acc_z_meas", "F1", "acc_x"]:
        assert {"u_s", "u_l1", "u_l2"} <= pdeps[name], name
    assert not ({"u_s", "u_l1", "u_l2"} & pdeps["s_meas"])


def test_reference_parameters_default_to_the_plants_pose(controller_md):
    vs = by_name(controller_md)
    for name in REFERENCE:
        _check(vs.get(name), name, "parameter", "Real", None, PARAM)
    d = {n: start_value(vs[n]) for n in REFERENCE}
    assert d["x_p_d_end"] == pytest.approx(16.0) and d["z_p_d_end"] == pytest.approx(5.53)
    assert d["delta_p_d_end"] == pytest.approx(0.0)
    constant = d["t_ref_duration"] == 0.0 or (
        d["x_p_d_start"] == d["x_p_d_end"] and d["z_p_d_start"] == d["z_p_d_end"]
        and d["delta_p_d_start"] == d["delta_p_d_end"]
    )  # fmt: skip
    assert constant, f"the default reference is not constant: {d}"


def test_weights_default_to_scenario_s3(controller_md):
    vs = by_name(controller_md)
    for i, q in enumerate(S3_Q):
        name = f"Q_LQR[{i + 1}]"
        _check(vs.get(name), name, "parameter", "Real", None, PARAM)
        assert start_value(vs[name]) == pytest.approx(q), f"{name}: default {vs[name].start}, expected {q}"
    for j, r in enumerate(S3_R):
        name = f"R_LQR[{j + 1}]"
        _check(vs.get(name), name, "parameter", "Real", None, PARAM)
        assert start_value(vs[name]) == pytest.approx(r), f"{name}: default {vs[name].start}, expected {r}"


def test_observer_parameters(controller_md):
    vs = by_name(controller_md)
    for name in SIGMAS:
        _check(vs.get(name), name, "parameter", "Real", PLANT_PARAMETERS[name][1], PARAM)
        assert start_value(vs[name]) == pytest.approx(PLANT_PARAMETERS[name][0]), name
    for name in ["ukf_alpha", "ukf_beta", "ukf_kappa"]:
        _check(vs.get(name), name, "parameter", "Real", None, PARAM)
        assert math.isfinite(start_value(vs[name]))


@pytest.mark.parametrize("name", MODEL_PARAMETERS + START_POSE)
def test_model_parameters_default_to_the_plants(controller_md, plant_md, name):
    c, p = by_name(controller_md).get(name), by_name(plant_md)[name]
    _check(c, name, "parameter", "Real", variable_unit(p), PARAM)
    assert start_value(c) == start_value(p), f"{name}: controller {c.start}, plant {p.start}"

