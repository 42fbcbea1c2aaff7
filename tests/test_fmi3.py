"""The FMI 3.0 FMUs (`target/fmu/fmi3/<id>.fmu`, the same libraries as the
FMI 2.0 ones) through fmpy: validation, what FMI 3.0 adds to the
interface (arrays, enumerations, time, a token distinct from the GUID),
S1-S4 against the FMI 2.0 runs, the misuse cases in FMI 3.0's calls, and
the controller alone and half-wired.
"""

from __future__ import annotations

import io
import math
import shutil
import xml.etree.ElementTree as ET
import zipfile
from ctypes import byref, c_bool, c_double, c_size_t, c_uint

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave, fmi3LogMessageCallback
from fmpy.validation import validate_fmu

from cablerobot import paths
from cablerobot.cosim import using_fmi3
from cablerobot.fmu import H
from cablerobot.fmu3 import Fmu3, fmu3_path
from cablerobot.logs import FMI2_ERROR, FMI2_WARNING
from cablerobot.scenarios import s1_orientation, s2_sway, s3_tracking, s4_waypoints

MODELS = [paths.PLANT, paths.CONTROLLER, paths.CRANE]
OK, ERROR = 0, 3


def _path(model):
    p = fmu3_path(model)
    if not p.is_file():
        pytest.fail(f"{p} missing (build it with `cargo xtask fmu`)", pytrace=False)
    return p


@pytest.fixture(scope="module")
def made():
    created = []

    def make(model, **kw):
        f = Fmu3(model, path=_path(model), **kw)
        created.append(f)
        return f

    yield make
    for f in created:
        f.free()


def errors(f):
    return [r.message for r in f.logs(FMI2_ERROR)]


# --- the archives and their model descriptions ------------------------------


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validates_the_fmi3_fmu(model):
    path = _path(model)
    assert validate_fmu(str(path)) == []
    md = read_model_description(str(path))
    md2 = read_model_description(str(paths.require_fmu(model)))
    assert md.fmiVersion == "3.0" and md2.fmiVersion == "2.0"
    assert md.guid != md2.guid, "the instantiation token is not the FMI 2.0 GUID"
    assert md.coSimulation.modelIdentifier == md2.coSimulation.modelIdentifier
    names3 = {v.name for v in md.modelVariables}
    # Every FMI 2.0 variable is there, as itself or as an element of an array.
    for v in md2.modelVariables:
        base = v.name.split("[")[0]
        assert v.name in names3 or base in names3, v.name
    assert md.modelVariables[0].name == "time" and md.modelVariables[0].causality == "independent"


def test_controller_weights_are_arrays_and_selectors_enumerations():
    md = read_model_description(str(_path(paths.CONTROLLER)))
    v = {x.name: x for x in md.modelVariables}
    assert (v["Q_LQR"].type, [int(d.start) for d in v["Q_LQR"].dimensions]) == ("Float64", [12])
    assert (v["R_LQR"].type, [int(d.start) for d in v["R_LQR"].dimensions]) == ("Float64", [3])
    assert v["controller"].type == "Enumeration"
    assert v["reference_source"].type == "Enumeration"
    assert all(x.type != "Integer" for x in md.modelVariables)


# --- S1-S4: the same figures as FMI 2.0 ---------------------------------------

# One run of each scenario (the FMI 2.0 ones come from the session's runs).
CASES = [
    ("S1", "s1_runs", s1_orientation, "descriptor LQR", lambda: s1_orientation.run(3)),
    ("S2", "s2_runs", s2_sway, "DAE-based", lambda: s2_sway.run(s2_sway.DAE)),
    ("S3", "s3_runs", s3_tracking, "LTV", lambda: s3_tracking.run(2)),
    ("S4", "s4_runs", s4_waypoints, "LTV", lambda: s4_waypoints.run(2)),
]


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_scenarios_bit_identical_to_fmi2(case, request):
    name, fixture, module, label, run3 = case
    fmi2 = request.getfixturevalue(fixture)[label]
    with using_fmi3():
        fmi3 = run3()
    assert fmi3.keys() == fmi2.keys()
    for key in fmi2:
        assert np.array_equal(fmi3[key], fmi2[key]), f"{name} {label}: {key} differs"
    rows2 = module.metrics({label: fmi2})
    rows3 = module.metrics({label: fmi3})
    print(f"\n{name} {label} FMI 3.0: " + "; ".join(f"{r[0]} {r[1]}" for r in rows3))
    assert rows3 == rows2


# --- misuse in FMI 3.0's calls ----------------------------------------------


def raw(f, name):
    return f.slave._functions[name]


def vr(f, name):
    return f.var(name).valueReference


def test_calls_out_of_order_are_refused_and_logged(made):
    c = made(paths.CONTROLLER)
    ev, term, early, last = c_bool(), c_bool(), c_bool(), c_double()
    st = raw(c, "fmi3DoStep")(c.slave.component, 0.0, H, True, byref(ev), byref(term), byref(early), byref(last))
    assert st == ERROR
    assert any("fmi3DoStep: not allowed in Instantiated" in m for m in errors(c)), errors(c)
    # An error ends the run (Terminated): values stay readable, a reset starts over.
    assert c.values(["Ts"])["Ts"] == pytest.approx(0.01)
    c.reset()
    c.initialize({})
    c.step(0.0)
    assert c.get1("time") == pytest.approx(H)


def test_nan_and_out_of_range_values_name_the_variable(made):
    c = made(paths.CONTROLLER)
    with pytest.raises(FMICallException):
        c.slave.setFloat64([vr(c, "Ts")], [math.nan])
    assert any("'Ts' = NaN is not a finite number" in m for m in errors(c)), errors(c)
    c.reset()
    with pytest.raises(FMICallException):
        c.slave.setInt64([vr(c, "controller")], [99])
    assert any("'controller' = 99 is not one of its choices" in m for m in errors(c)), errors(c)
    c.reset()
    with pytest.raises(FMICallException):
        c.slave.setInt64([vr(c, "controller")], [2**40])
    assert any("outside the 32-bit range" in m for m in errors(c)), errors(c)
    c.reset()
    # An element of an array: named with its index.
    q = c.values(["Q_LQR"])["Q_LQR"]
    q[4] = math.inf
    with pytest.raises(FMICallException):
        c.slave.setFloat64([vr(c, "Q_LQR")], q)
    assert any("is not a finite number (element 5 of the array 'Q_LQR')" in m for m in errors(c)), errors(c)
    c.reset()
    # Nothing of the refused call was written.
    assert math.isfinite(c.values(["Q_LQR"])["Q_LQR"][4])
    # A weight outside its range: refused at the set call, named as its
    # element of the array.
    c.enter()
    with pytest.raises(FMICallException):
        c.set({"R_LQR[1]": -1.0})
    assert any("R_LQR" in m and "outside its range" in m for m in errors(c)), errors(c)


def test_arrays_of_the_wrong_size_and_wrong_types(made):
    c = made(paths.CONTROLLER)
    with pytest.raises(FMICallException):
        c.slave.setFloat64([vr(c, "Q_LQR")], [1.0, 2.0, 3.0])
    assert any("nValues = 3" in m and "'Q_LQR' (12 values)" in m for m in errors(c)), errors(c)
    c.reset()
    with pytest.raises(FMICallException):
        c.slave.getFloat64([vr(c, "controller")])
    assert any("'controller'" in m and "fmi3GetInt64" in m for m in errors(c)), errors(c)
    c.reset()
    with pytest.raises(FMICallException):
        c.slave.setFloat64([vr(c, "time")], [1.0])
    assert any("'time' is the independent variable" in m for m in errors(c)), errors(c)
    c.reset()
    with pytest.raises(FMICallException):
        c.slave.getFloat64([99999])
    assert any("value reference 99999 is not a variable" in m for m in errors(c)), errors(c)


def test_null_pointers_are_refused(made):
    p = made(paths.PLANT)
    get = raw(p, "fmi3GetFloat64")
    vrs = (c_uint * 1)(vr(p, "x_p"))
    assert get(p.slave.component, vrs, 1, None, 1) == ERROR
    assert any("values is NULL" in m for m in errors(p)), errors(p)
    p.reset()
    assert get(p.slave.component, None, 1, (c_double * 1)(), 1) == ERROR
    assert any("valueReferences is NULL" in m for m in errors(p)), errors(p)
    p.reset()
    p.initialize({})
    ev, term = c_bool(), c_bool()
    st = raw(p, "fmi3DoStep")(p.slave.component, 0.0, H, True, byref(ev), byref(term), None, byref(c_double()))
    assert st == ERROR
    assert any("earlyReturn is NULL" in m for m in errors(p)), errors(p)
    # A NULL instance: an error, nothing logged, nothing crashes.
    assert raw(p, "fmi3Terminate")(None) == ERROR


def test_states_of_the_other_fmu_and_of_an_fmi2_instance_are_refused(made):
    p = made(paths.PLANT).initialize({})
    c = made(paths.CONTROLLER).initialize({})
    s = p.slave.getFMUState()
    with pytest.raises(FMICallException):
        c.slave.setFMUState(s)
    assert any("was not created by this instance" in m for m in errors(c)), errors(c)
    # The plant's own state restores its trajectory exactly.
    p.set_inputs([0.1, 0.0, 0.0])
    for k in range(10):
        p.step(k * H)
    a = p.get(["x_p", "z_p", "delta_p"])
    p.slave.setFMUState(s)
    assert p.get1("time") == 0.0
    p.set_inputs([0.1, 0.0, 0.0])
    for k in range(10):
        p.step(k * H)
    assert np.array_equal(p.get(["x_p", "z_p", "delta_p"]), a)
    # Serialized and read back: the same; bytes of another FMU: refused.
    blob = p.slave.serializeFMUState(s)
    s2 = p.slave.deserializeFMUState(blob)
    p.slave.setFMUState(s2)
    assert p.get1("time") == 0.0
    other = c.slave.serializeFMUState(c.slave.getFMUState())
    with pytest.raises(FMICallException):
        p.slave.deserializeFMUState(other)
    assert errors(p), "a foreign state is named"
    p.slave.freeFMUState(s)
    p.slave.freeFMUState(s2)


def test_the_fmi2_guid_and_other_interface_types_do_not_instantiate():
    md2 = read_model_description(str(paths.require_fmu(paths.PLANT)))
    md3 = read_model_description(str(_path(paths.PLANT)))
    md3.guid = md2.guid
    folder = extract(str(_path(paths.PLANT)))
    try:
        with pytest.raises(Exception, match="Failed to instantiate"):
            Fmu3(paths.PLANT, md=md3, unzipdir=folder)
        slave = FMU3Slave(guid=md3.guid, unzipDirectory=folder, modelIdentifier=paths.PLANT, instanceName="me")
        got = []
        log = fmi3LogMessageCallback(lambda env, st, cat, msg: got.append((st, cat, msg.decode())))
        inst = slave.fmi3InstantiateModelExchange(b"me", md2.guid.encode(), b"", False, False, None, log)
        assert not inst
        assert got and got[0][1] and "Co-Simulation only" in got[0][2], got
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def test_do_step_never_returns_early_and_reports_the_time_reached(made):
    p = made(paths.PLANT).initialize({})
    ev, term, early, last = c_bool(True), c_bool(True), c_bool(True), c_double()
    st = raw(p, "fmi3DoStep")(p.slave.component, 0.0, 0.05, True, byref(ev), byref(term), byref(early), byref(last))
    assert st == OK
    assert (ev.value, term.value, early.value, last.value) == (False, False, False, 0.05)
    assert p.get1("time") == 0.05


def test_unsupported_functions_return_an_error_with_a_reason(made):
    p = made(paths.PLANT).initialize({})
    assert raw(p, "fmi3EnterEventMode")(p.slave.component) == ERROR
    assert any("hasEventMode" in m for m in errors(p)), errors(p)
    n = c_size_t()
    p.reset()
    assert raw(p, "fmi3GetNumberOfContinuousStates")(p.slave.component, byref(n)) == ERROR
    assert any("Co-Simulation only" in m for m in errors(p)), errors(p)


# --- the controller alone and half-wired ----------------------------------------


def test_the_controller_alone_with_its_inputs_never_set(made):
    c = made(paths.CONTROLLER, logging_on=True).initialize({})
    for k in range(1000):
        c.step(k * H)
        assert np.all(c.get(["u_s", "u_l1", "u_l2"]) == 0.0)
        assert not c.get_bool("estimate_valid")
    warnings = c.logs(FMI2_WARNING)
    assert any("implausible" in w.message and "l1_meas = 0" in w.message for w in warnings), warnings
    assert all(w.status == FMI2_WARNING for w in warnings), "no error"
    assert all(w.category for w in c.logs()), "every message has a category"
    # The model words its messages after FMI 2.0's calls; FMI 3.0 hosts read their own.
    assert warnings[0].message.startswith("fmi3DoStep: "), warnings[0].message
    assert not [w.message for w in c.logs() if "fmi2DoStep" in w.message or "fmi2Terminate" in w.message]


@pytest.mark.parametrize("model", [paths.PLANT, paths.CONTROLLER])
def test_each_fmu_alone_runs_its_default_experiment_in_fmpy(model):
    messages = []

    def logger(env, status, category, message):
        messages.append((status, category.decode(), message.decode()))

    result = simulate_fmu(str(_path(model)), fmi_type="CoSimulation", logger=logger, debug_logging=False)
    warnings = [m for m in messages if m[0] >= FMI2_WARNING]
    assert result["time"][-1] == pytest.approx(20.0)
    if model == paths.PLANT:
        assert warnings == []
        assert np.all(np.isfinite(result["x_p"]))
    else:
        assert len(warnings) == 2, warnings
        assert "implausible" in warnings[0][2] and "still present" in warnings[1][2]
        assert warnings[0][2].startswith("fmi3DoStep: ") and warnings[1][2].startswith("fmi3Terminate: "), warnings
        assert np.all(result["u_s"] == 0.0)


def test_half_wired_controller_holds_its_drives(made):
    """Plant and controller, only the cable lengths wired: the controller
    stays refused (implausible readings), its commands 0, no error."""
    p = made(paths.PLANT).initialize({})
    c = made(paths.CONTROLLER).initialize({})
    for k in range(300):
        c.set_reals(["l1_meas", "l2_meas"], p.get(["l1_meas", "l2_meas"]))
        c.step(k * H)
        u = c.get(["u_s", "u_l1", "u_l2"])
        p.set_inputs(u)
        p.step(k * H)
    assert np.all(c.get(["u_s", "u_l1", "u_l2"]) == 0.0)
    assert not errors(c) and not errors(p)
    assert c.logs(FMI2_WARNING), "the refused readings are explained"



# --- S3 as an SSP file with the FMI 3.0 FMUs ------------------------------------


def test_s3_ssp_with_the_fmi3_fmus_runs_in_ecos(tmp_path, capfd):
    """fmpy 0.3.32's SSP master instantiates FMI 2.0 FMUs only; Ecos
    (libcosim) reads FMI 3.0. The file validates against the SSP 1.0
    schema and Ecos brings the platform to S3's target. Ecos 0.7 has no
    FMI 3.0 Enumeration: it skips the selectors, saying so, and leaves the
    file's `controller = 2` unapplied (it says that too): the controller
    runs with its start values (controller = 1, the LTI LQR; model_variant
    = 0, as the file asks). The Int32 `command_delay` is applied and read
    back. README, "FMI 2.0 or FMI 3.0"."""
    from ecospy import EcosSimulation
    from ecospy.lib import EcosLib

    from cablerobot import ssp as make_ssp
    from cablerobot.interop import EXPECTED

    for model in (paths.PLANT, paths.CONTROLLER):
        _path(model)
    path = make_ssp.build(tmp_path / "CableRobotS3-fmi3.ssp", fmi=3)
    with zipfile.ZipFile(path) as z:
        md = read_model_description(io.BytesIO(z.read(f"resources/{paths.PLANT}.fmu")))
        assert md.fmiVersion == "3.0"
        ssd = z.read("SystemStructure.ssd").decode()
    assert '<ssv:Parameter name="controller"><ssv:Integer value="2"/>' in ssd
    make_ssp.bound_parameters(path)  # parses and validates against the SSP 1.0 schema
    EcosLib.set_log_level("warning")
    c = make_ssp.CONTROLLER_COMPONENT
    with EcosSimulation(ssp_path=str(path), step_size=0.01) as sim:
        sim.init(parameter_set=make_ssp.PARAMETER_SET)
        assert sim.get_integer(f"{c}::command_delay") == EXPECTED["command_delay"]
        for selector in ("controller", "model_variant", "reference_source"):
            with pytest.raises(Exception, match="No int property"):
                sim.get_integer(f"{c}::{selector}")
        assert sim.get_real("plant::x_p") == pytest.approx(4.0)
        assert sim.get_real(f"{c}::x_p_d_end") == pytest.approx(6.0)
        sim.step_until(20.0)
        x, z = sim.get_real("plant::x_p"), sim.get_real("plant::z_p")
    said = capfd.readouterr()
    said = said.out + said.err
    for selector in ("controller", "model_variant", "reference_source"):
        assert f"Variable named '{selector}' is of unsupported type, skipping" in said, said
    assert "No variable named 'controller' of type int registered for instance 'control'" in said, said
    print(f"\nEcos, FMI 3.0 (controller at its start value 1): x_p = {x:.4f} m, z_p = {z:.4f} m at 20 s")
    assert abs(x - 6.0) < 0.02 and abs(z - 6.0) < 0.02


def test_s3_ssp_with_the_fmi3_fmus_runs_through_fmpys_fmi3_api(tmp_path):
    """fmpy's SSP master reads FMI 2.0 FMUs only; `cablerobot.ssp.simulate_fmi3`
    reads the same file (the SSD checked by fmpy against the SSP 1.0 schema)
    and runs its FMI 3.0 FMUs through fmpy's FMI 3.0 API, with every bound
    parameter applied, the selectors among them, and Jacobi coupling. The
    platform ends within S3's band and no FMU warns."""
    from cablerobot import ssp as make_ssp
    from cablerobot.interop import EXPECTED, errors

    for model in (paths.PLANT, paths.CONTROLLER):
        _path(model)
    path = make_ssp.build(tmp_path / "CableRobotS3-fmi3.ssp", fmi=3)
    c = make_ssp.CONTROLLER_COMPONENT
    run = make_ssp.simulate_fmi3(path, outputs=("plant.x_p", "plant.z_p", f"{c}.estimate_valid"))
    read, rows = run["read"], run["rows"]
    assert run["warnings"] == []
    bound = {name: value for name, value in EXPECTED.items() if f"{c}.{name}" in read}
    assert {"controller", "command_delay"} <= bound.keys(), read
    for name, value in bound.items():
        assert read[f"{c}.{name}"] == value, (name, read[f"{c}.{name}"])
    assert rows[-1, 0] == pytest.approx(make_ssp.T_END)
    end, late = errors(rows[:, 0], rows[:, 1], rows[:, 2])
    print(f"\nfmpy FMI 3.0 API, S3 .ssp: end error {end * 1e3:.3f} mm, largest 15-20 s {late * 1e3:.3f} mm")
    assert end < 1e-3 and late < 3e-3, (end, late)
    assert rows[100:, 3].all(), "the estimate was not valid from 1 s on"
    # The FMI 2.0 file in fmpy's own SSP master: the same run, up to the
    # last digits that the two standards' value passing may round.
    two = make_ssp.simulate(make_ssp.build(tmp_path / "CableRobotS3.ssp"))
    end2, late2 = errors(two["time"], two["plant.x_p"], two["plant.z_p"])
    assert abs(end - end2) < 1e-8 and abs(late - late2) < 1e-8, (end, end2, late, late2)


# --- the noise seed: UInt64 in FMI 3.0, the same 32 bits as FMI 2.0's Integer ---


def _readings(fmu, steps=20, k0=0):
    rows = []
    for k in range(k0, k0 + steps):
        rows.append(fmu.get(["s_meas", "F1_meas", "acc_x_meas", "omega_meas"]))
        fmu.step(k * H)
    return np.array(rows)


def test_the_seed_is_a_uint64_of_the_fmi2_integers_bits(made):
    md = read_model_description(str(_path(paths.PLANT)))
    assert next(v for v in md.modelVariables if v.name == "noise_seed").type == "UInt64"
    # fmpy reads no bounds of a UInt64: the XML itself.
    with zipfile.ZipFile(_path(paths.PLANT)) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    seed = root.find("ModelVariables/UInt64[@name='noise_seed']")
    assert (seed.get("min"), seed.get("max"), seed.get("start")) == ("0", "4294967295", "1")
    p = made(paths.PLANT)
    vr_seed = vr(p, "noise_seed")
    p.slave.setUInt64([vr_seed], [2**32 - 1])
    assert list(p.slave.getUInt64([vr_seed])) == [2**32 - 1]
    # Past 32 bits: refused, named, nothing written.
    with pytest.raises(FMICallException):
        p.slave.setUInt64([vr_seed], [2**32])
    assert any("'noise_seed' = 4294967296 is outside its range [0, 4294967295]" in m for m in errors(p)), errors(p)
    p.reset()
    p.slave.setUInt64([vr_seed], [2**32 - 1])
    p.initialize({})
    three = _readings(p)
    # FMI 2.0's Integer -1 is the same bits: the same noise, bit for bit.
    from cablerobot.fmu import Fmu

    two = Fmu(paths.PLANT).initialize({"noise_seed": -1})
    try:
        assert np.array_equal(three, _readings(two))
    finally:
        two.free()
    other = made(paths.PLANT).initialize({"noise_seed": 1})
    assert not np.array_equal(three, _readings(other)), "the seed changes the noise"
    # Through a serialized state the seed comes back with the run.
    blob = p.slave.serializeFMUState(p.slave.getFMUState())
    after = _readings(p, 5, k0=20)
    q = made(paths.PLANT).initialize({})
    q.slave.setFMUState(q.slave.deserializeFMUState(blob))
    assert list(q.slave.getUInt64([vr_seed])) == [2**32 - 1]
    assert np.array_equal(_readings(q, 5, k0=20), after)
    # The wrong function for it is named.
    with pytest.raises(FMICallException):
        q.slave.getInt32([vr_seed])
    assert any("'noise_seed'" in m and "fmi3GetUInt64" in m for m in errors(q)), errors(q)


# --- terminalsAndIcons ------------------------------------------------------------


def _terminals_schema():
    from pathlib import Path

    import fmpy
    from lxml import etree

    xsd = Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3TerminalsAndIcons.xsd"
    return etree.XMLSchema(etree.parse(str(xsd)))


@pytest.mark.parametrize("model", MODELS)
def test_terminals_are_packed_valid_and_name_existing_variables(model):
    """The FMI 3.0 standard's schema (as fmpy ships it) accepts the file;
    every member is a variable of the FMU with a causality a signal
    allows; the FMI 2.0 archive carries none; the crane declares none."""
    from lxml import etree

    name = "terminalsAndIcons/terminalsAndIcons.xml"
    with zipfile.ZipFile(_path(model)) as z:
        names = z.namelist()
        text = z.read(name) if name in names else None
    with zipfile.ZipFile(paths.fmu_path(model)) as z2:
        assert not any(n.startswith("terminalsAndIcons") for n in z2.namelist())
    if model == paths.CRANE:
        assert text is None
        return
    assert text is not None, names
    doc = etree.fromstring(text)
    schema = _terminals_schema()
    assert schema.validate(doc), schema.error_log
    md = read_model_description(str(_path(model)))
    causality = {v.name: v.causality for v in md.modelVariables}
    members = doc.findall("Terminals/Terminal/TerminalMemberVariable")
    assert len(members) == 11
    for m in members:
        assert causality.get(m.get("variableName")) in ("input", "output"), m.get("variableName")
        assert m.get("memberName") == m.get("variableName") and m.get("variableKind") == "signal"
    kinds = {t.get("name"): t.get("terminalKind") for t in doc.findall("Terminals/Terminal")}
    expected = {
        paths.PLANT: {"drives": "_CableRobot.Drives", "sensors": "_CableRobot.Sensors"},
        paths.CONTROLLER: {"commands": "_CableRobot.Drives", "measurements": "_CableRobot.Sensors"},
    }[model]
    assert kinds == expected
