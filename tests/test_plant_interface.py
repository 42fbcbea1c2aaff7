"""The plant FMU as a file: validation, modelDescription.xml against the
interface of docs/interface.md, ModelStructure, and a first run through
fmpy.simulate_fmu."""

from __future__ import annotations

import math
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from cablerobot.testing import (
    BOOLEAN_OUTPUTS,
    EXACT_OUTPUTS,
    EXTRA_OUTPUTS,
    INPUTS,
    INTEGER_PARAMETERS,
    NO_NOISE,
    PARAMETERS,
    SENSOR_OUTPUTS,
    by_name,
    variable_unit,
)


def test_validate_fmu_reports_no_problems(plant_path):
    problems = validate_fmu(str(plant_path))
    assert problems == [], "fmpy.validate_fmu found problems:\n" + "\n".join(problems)


def test_fmi_version_identifier_and_binary(plant_path, plant_md):
    md = plant_md
    assert md.fmiVersion == "2.0"
    assert md.coSimulation is not None, "not a Co-Simulation FMU"
    assert md.coSimulation.modelIdentifier == "CableRobotPlant"
    with zipfile.ZipFile(plant_path) as zf:
        names = zf.namelist()
    assert "modelDescription.xml" in names
    assert "binaries/linux64/CableRobotPlant.so" in names


def test_capability_flags(plant_md):
    cs = plant_md.coSimulation
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canGetAndSetFMUstate
    assert cs.canSerializeFMUstate
    assert cs.canNotUseMemoryManagementFunctions


def test_default_experiment_step_size(plant_md):
    de = plant_md.defaultExperiment
    assert de is not None and de.stepSize is not None
    assert float(de.stepSize) == pytest.approx(0.01, abs=0, rel=1e-12)


def test_unit_definitions(plant_md):
    units = {u.name: u for u in plant_md.unitDefinitions}
    for name in ["m", "m/s", "m/s2", "rad", "rad/s", "N", "kg", "kg.m2", "N.s/m", "s"]:
        assert name in units, f"unit {name!r} missing from UnitDefinitions (have {sorted(units)})"
    deg = [d for d in units["rad"].displayUnits if d.name == "deg"]
    assert deg, "unit 'rad' has no display unit 'deg'"
    # display value = factor * value + offset
    assert deg[0].factor == pytest.approx(180 / math.pi, rel=1e-9)
    assert deg[0].offset == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("name", INPUTS)
def test_inputs(plant_md, name):
    v = by_name(plant_md).get(name)
    assert v is not None, f"input {name} missing"
    assert (v.type, v.causality, v.variability) == ("Real", "input", "continuous")
    assert variable_unit(v) == "m/s"
    assert v.start is not None and float(v.start) == 0.0


@pytest.mark.parametrize("name,unit", sorted({**SENSOR_OUTPUTS, **EXACT_OUTPUTS}.items()))
def test_real_outputs(plant_md, name, unit):
    v = by_name(plant_md).get(name)
    assert v is not None, f"output {name} missing"
    assert (v.type, v.causality, v.variability) == ("Real", "output", "continuous")
    assert variable_unit(v) == unit


@pytest.mark.parametrize("name", ["delta_p", "phi"])
def test_angle_outputs_display_in_degrees(plant_md, name):
    v = by_name(plant_md)[name]
    display = v.displayUnit or (v.declaredType.displayUnit if v.declaredType else None)
    assert display == "deg", f"{name}: displayUnit {display!r}"


@pytest.mark.parametrize("name", BOOLEAN_OUTPUTS)
def test_boolean_outputs(plant_md, name):
    v = by_name(plant_md).get(name)
    assert v is not None, f"output {name} missing"
    assert (v.type, v.causality) == ("Boolean", "output")
    assert v.variability == "discrete"


@pytest.mark.parametrize("name,unit", sorted(EXTRA_OUTPUTS.items()))
def test_energy_outputs_used_by_this_suite(plant_md, name, unit):
    v = by_name(plant_md).get(name)
    assert v is not None, f"output {name} (needed by the energy balance test) missing"
    assert (v.type, v.causality) == ("Real", "output")
    assert variable_unit(v) == unit


@pytest.mark.parametrize("name", sorted(PARAMETERS))
def test_parameters(plant_md, name):
    default, unit = PARAMETERS[name]
    v = by_name(plant_md).get(name)
    assert v is not None, f"parameter {name} missing"
    assert v.causality == "parameter" and v.variability == "fixed", (v.causality, v.variability)
    expected_type = "Integer" if name in INTEGER_PARAMETERS else "Real"
    assert v.type == expected_type
    if unit is not None:
        assert variable_unit(v) == unit
    assert v.start is not None, f"parameter {name} has no start value"
    assert float(v.start) == pytest.approx(default, rel=1e-12, abs=0.0), (
        f"{name}: start {v.start}, spec default {default}"
    )


def test_integrator_parameters_are_fixed_parameters(plant_md):
    """Whatever the integrator needs beyond the spec's list is a parameter too."""
    spec = set(PARAMETERS)
    for v in plant_md.modelVariables:
        if v.causality == "parameter" and v.name not in spec:
            assert v.variability in ("fixed", "tunable"), v.name
            assert v.start is not None, f"{v.name} has no default"


# ---------------------------------------------------------------------------
# ModelStructure
# ---------------------------------------------------------------------------

DIRECT_FEEDTHROUGH = ["F1_meas", "F2_meas", "acc_x_meas", "acc_z_meas", "F1", "F2"]
OPTIONAL_DIRECT_FEEDTHROUGH = ["acc_x", "acc_z", "a_x_p", "a_z_p", "alpha_p"]  # true accelerations, if present
NO_FEEDTHROUGH = [
    "s", "l1", "l2", "x_p", "z_p", "delta_p", "phi", "constraint_residual",
    "s_meas", "l1_meas", "l2_meas",
    "v_s", "v_l1", "v_l2", "v_x_p", "v_z_p", "omega_p", "omega_meas",
]


def output_dependencies(md):
    """output name -> set of names it depends on (None: depends on all knowns)."""
    deps = {}
    for u in md.outputs:
        deps[u.variable.name] = None if u.dependencies is None else {d.name for d in u.dependencies}
    return deps


def test_every_output_in_model_structure(plant_md):
    listed = set(output_dependencies(plant_md))
    outputs = {v.name for v in plant_md.modelVariables if v.causality == "output"}
    assert outputs == listed, f"outputs missing from ModelStructure: {sorted(outputs - listed)}"


@pytest.mark.parametrize("name", DIRECT_FEEDTHROUGH)
def test_direct_feedthrough_declared(plant_md, name):
    deps = output_dependencies(plant_md)
    assert name in deps, f"{name} not listed in ModelStructure/Outputs"
    d = deps[name]
    if d is not None:  # no 'dependencies' attribute means: depends on every input
        missing = set(INPUTS) - d
        assert not missing, f"{name} must depend directly on {sorted(missing)}"


def test_true_accelerations_feedthrough_if_present(plant_md):
    deps = output_dependencies(plant_md)
    for name in OPTIONAL_DIRECT_FEEDTHROUGH:
        if name in deps and deps[name] is not None:
            assert set(INPUTS) <= deps[name], name


@pytest.mark.parametrize("name", NO_FEEDTHROUGH)
def test_no_feedthrough_declared(plant_md, name):
    deps = output_dependencies(plant_md)
    assert name in deps, f"{name} not listed in ModelStructure/Outputs"
    d = deps[name]
    assert d is not None, f"{name}: no 'dependencies' attribute, i.e. it would depend on every input"
    assert not (d & set(INPUTS)), f"{name} must not depend directly on the inputs (lists {sorted(d)})"


# ---------------------------------------------------------------------------
# fmpy.simulate_fmu with an input table
# ---------------------------------------------------------------------------


def test_simulate_fmu_with_input_table(plant_path):
    # 0..1.5 s: trolley forward (+x); 1.5..3 s: trolley stops, both cables paid out
    signals = np.array(
        [(0.0, 0.4, 0.0, 0.0), (1.5, 0.4, 0.0, 0.0), (1.5, 0.0, 0.1, 0.1), (3.0, 0.0, 0.1, 0.1)],
        dtype=[("time", np.float64), ("u_s", np.float64), ("u_l1", np.float64), ("u_l2", np.float64)],
    )
    result = simulate_fmu(
        str(plant_path),
        start_time=0.0,
        stop_time=3.0,
        output_interval=0.01,
        input=signals,
        start_values=dict(NO_NOISE),
        output=["s", "x_p", "z_p", "l1", "l2", "phi", "F1", "F2", "s_meas", "cable_slack"],
    )
    t = result["time"]
    assert t[0] == pytest.approx(0.0) and t[-1] == pytest.approx(3.0)
    for name in ["s", "x_p", "z_p", "l1", "l2", "phi", "F1", "F2", "s_meas"]:
        assert np.all(np.isfinite(result[name])), name
    i0 = 0
    i1 = int(np.argmin(np.abs(t - 1.4)))
    i2 = int(np.argmin(np.abs(t - 1.6)))
    i3 = len(t) - 1
    # trolley moves in the commanded direction, about 0.4 m/s (drive lag 0.05 s)
    ds = result["s"][i1] - result["s"][i0]
    assert 0.4 * 1.3 < ds < 0.4 * 1.41, ds
    assert np.all(np.diff(result["s"][: i1 + 1]) >= 0.0)
    # the platform lags behind: positive sway towards +x is negative here
    assert np.min(result["phi"][: i1 + 1]) < -math.radians(0.5)
    assert 16.1 < result["x_p"][i1] < result["s"][i1]
    # cables paid out: both lengths grow by about 0.1 m/s * 1.4 s, platform goes down (z down)
    for name in ["l1", "l2"]:
        dl = result[name][i3] - result[name][i2]
        assert 0.1 * 1.3 < dl < 0.1 * 1.5, (name, dl)
    assert result["z_p"][i3] > result["z_p"][i2] + 0.1
    # cables stay taut: tensions near m_p g / 2 = 92.7 N, no slack
    assert np.all(result["F1"] > 50) and np.all(result["F2"] > 50)
    assert not np.any(result["cable_slack"])
    # sigmas 0: the encoder reads the exact position
    np.testing.assert_array_equal(result["s_meas"], result["s"])
