"""Builds target/ssp/CableRobotS3.ssp: scenario S3 (LTV controller) as an SSP.

The archive holds `SystemStructure.ssd` and both FMUs under `resources/`.
The SSD lists the controller (component `control`) before the plant,
declares the connectors that
are wired (plant sensors -> controller inputs of the same names, controller
commands -> plant inputs) and a few unconnected outputs to record (the
platform pose, the reference) and binds the S3 parameter set to each component
as an inline `ssv:ParameterSet` (`ssd:ParameterBindings`, names relative to
the component, i.e. the FMU's variable names), every one under the same
name, `S3`.

`python -m cablerobot.ssp --check` (or `python scenarios/make_ssp.py --check`) also simulates the file with
`fmpy.ssp.simulation.simulate_ssp` (10 ms, 0-20 s) and prints where the
platform ends. fmpy 0.3.32 reads the inline parameter sets but does not
apply the SSD's bindings itself: it takes one `parameter_set` argument with
names `<component>.<variable>`, which `check()` builds from the bindings it
reads back from the file.

`build(path, fmi=3)` writes the same system with the FMI 3.0 FMUs
(`target/fmu/fmi3/`): connectors and parameters by their SSP 1.0 types
(`Float64` as `ssc:Real`, enumerations by number). SSP 1.0 has no array
parameter values: an element `Q_LQR[k]` equal to the array's start value
is left out (S3's weights are the controller's defaults), any other is
refused. fmpy 0.3.32's SSP master instantiates FMI 2.0 FMUs only
(`FMU2Slave` for every FMU that is not FMI 1.0); Ecos (libcosim) reads
FMI 3.0.
"""

from __future__ import annotations

import argparse
import shutil
import zipfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np
from fmpy import read_model_description

from cablerobot.cosim import COMMANDS, SENSORS
from cablerobot.fmu import H
from cablerobot.paths import CONTROLLER, PLANT, ROOT, fmu_path
from cablerobot.scenarios import s3_tracking

SSP_PATH = ROOT / "target" / "ssp" / "CableRobotS3.ssp"
SSP3_PATH = ROOT / "target" / "ssp" / "CableRobotS3-fmi3.ssp"


def _fmu(model: str, fmi: int) -> Path:
    if fmi == 3:
        from cablerobot.fmu3 import fmu3_path

        return fmu3_path(model)
    return fmu_path(model)


def _ssp_type(t: str) -> str:
    """The SSP 1.0 type of an FMI 2.0 or FMI 3.0 variable type."""
    return {"Float64": "Real", "Int32": "Integer", "UInt64": "Integer", "Enumeration": "Integer"}.get(t, t)
T_END = s3_tracking.T_END
# Component names that are no variable's name: OMSimulator's Python API
# drops every part of a parameter's path that also names the component
# (`controller.controller` became `model.root.controller`: "Unknown signal").
CONTROLLER_COMPONENT = "control"
COMPONENTS = {CONTROLLER_COMPONENT: CONTROLLER, "plant": PLANT}  # document order = stepping order
# Every SSP reader here (fmpy, Ecos, libcosim, OMSimulator) steps both
# components and exchanges afterwards (Jacobi): the plant applies each
# command one communication step late, which the controller's observer is
# told (the project's own master passes each command on at once: 0).
JACOBI = {"command_delay": 1}
# OMSimulator needs its own annotation to know the system is a
# co-simulation system with a fixed communication step, and one in the
# default experiment (without it: "Wrong/deprecated content detected"); SSP
# allows vendor annotations, the other readers ignore them.
OMS_NS = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
# One name for the parameter sets of all components: masters such as Ecos
# apply a parameter set by name to every component (`--parameterSet S3`).
PARAMETER_SET = "S3"
# outputs exposed as (unconnected) connectors so that a master records them
PLANT_MONITORED = ["x_p", "z_p", "delta_p", "phi"]
CONTROLLER_MONITORED = ["x_p_d", "z_p_d"]

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}


def _unit(variable) -> str | None:
    """The unit on the variable or (FMI 3.0 here) on its declared type."""
    return variable.unit or (variable.declaredType.unit if variable.declaredType is not None else None)


def _parameter_xml(name: str, value, variable) -> str:
    if _ssp_type(variable.type) == "Real":
        unit = _unit(variable)
        u = f" unit={quoteattr(unit)}" if unit else ""
        return f'<ssv:Parameter name={quoteattr(name)}><ssv:Real value="{float(value)!r}"{u}/></ssv:Parameter>'
    if _ssp_type(variable.type) == "Integer":
        # An enumeration by its number: Ecos and libcosim cannot read
        # ssv:Enumeration (they refuse or abort on the whole file); with
        # ssv:Integer they load it, and fmpy applies it.
        return f'<ssv:Parameter name={quoteattr(name)}><ssv:Integer value="{int(value)}"/></ssv:Parameter>'
    if variable.type == "Boolean":
        return f'<ssv:Parameter name={quoteattr(name)}><ssv:Boolean value="{"true" if value else "false"}"/></ssv:Parameter>'
    raise ValueError(f"{name}: type {variable.type} not supported here")


def _scalar_params(params: dict, variables: dict, model: str) -> dict:
    """FMI 3.0: array elements left out where they equal the start value."""
    out = {}
    for n, v in params.items():
        if n in variables or "[" not in n:
            out[n] = v
            continue
        base, k = n[:-1].split("[")
        start = [float(x) for x in str(variables[base].start).split()]
        if float(v) != start[int(k) - 1]:
            raise SystemExit(f"{model}: {n} = {v} differs from its start value; SSP 1.0 cannot set an array element")
    return out


def _component_xml(name: str, model: str, connectors: list[tuple[str, str]], params: dict, fmi: int = 2) -> str:
    md = read_model_description(str(_fmu(model, fmi)))
    variables = {v.name: v for v in md.modelVariables}
    if fmi == 3:
        params = _scalar_params(params, variables, model)
    for c, kind in connectors:
        v = variables.get(c)
        if v is None or v.causality != kind:
            raise SystemExit(f"{model}: no {kind} named {c!r}")
    missing = [p for p in params if p not in variables]
    if missing:
        raise SystemExit(f"{model}: no variables {missing}")
    def connector(c: str, kind: str) -> str:
        # The type element is optional in SSP 1.0, but some masters (libcosim) need it.
        v = variables[c]
        t = _ssp_type(v.type)
        unit = f" unit={quoteattr(_unit(v))}" if t == "Real" and _unit(v) else ""
        return (f"        <ssd:Connector name={quoteattr(c)} kind={quoteattr(kind)}>"
                f"<ssc:{t}{unit}/></ssd:Connector>")  # fmt: skip

    conn = "\n".join(connector(c, k) for c, k in connectors)
    pars = "\n".join(f"              {_parameter_xml(n, v, variables[n])}" for n, v in params.items())
    return f"""    <ssd:Component name={quoteattr(name)} type="application/x-fmu-sharedlibrary" source="resources/{model}.fmu">
      <ssd:Connectors>
{conn}
      </ssd:Connectors>
      <ssd:ParameterBindings>
        <ssd:ParameterBinding>
          <ssd:ParameterValues>
            <ssv:ParameterSet version="1.0" name={quoteattr(PARAMETER_SET)}>
              <ssv:Parameters>
{pars}
              </ssv:Parameters>
            </ssv:ParameterSet>
          </ssd:ParameterValues>
        </ssd:ParameterBinding>
      </ssd:ParameterBindings>
    </ssd:Component>"""


def ssd_xml(fmi: int = 2) -> str:
    plant_params, controller_params = s3_tracking.ssp_parameters()
    controller_params = {**controller_params, **JACOBI}
    c = CONTROLLER_COMPONENT
    ctrl = _component_xml(
        c,
        CONTROLLER,
        [(n, "input") for n in SENSORS] + [(n, "output") for n in COMMANDS + CONTROLLER_MONITORED],
        controller_params,
        fmi,
    )
    plant = _component_xml(
        "plant",
        PLANT,
        [(n, "input") for n in COMMANDS] + [(n, "output") for n in SENSORS + PLANT_MONITORED],
        plant_params,
        fmi,
    )
    connections = [("plant", n, c, n) for n in SENSORS] + [(c, n, "plant", n) for n in COMMANDS]
    conns = "\n".join(
        f'      <ssd:Connection startElement="{a}" startConnector="{b}" endElement="{c}" endConnector="{d}"/>'
        for a, b, c, d in connections
    )
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="{NS["ssd"]}" xmlns:ssc="{NS["ssc"]}" xmlns:ssv="{NS["ssv"]}" xmlns:oms="{OMS_NS}"
    version="1.0" name="CableRobotS3"
    description="Scenario S3 of the cable robot: LTV tracking of a straight line (4, 4) -> (6, 6) m with the initial error x_p' = -0.5 m/s. Communication step 0.01 s (the controller's Ts). Written for masters that step both components and exchange afterwards (Jacobi), as every SSP reader does: the controller's command_delay = 1.">
  <ssd:System name="CableRobotS3">
    <ssd:Elements>
{ctrl}
{plant}
    </ssd:Elements>
    <ssd:Connections>
{conns}
    </ssd:Connections>
    <ssd:Annotations>
      <ssc:Annotation type="org.openmodelica">
        <oms:Annotations>
          <oms:SimulationInformation>
            <oms:FixedStepMaster description="oms-ma" stepSize="{H}" relativeTolerance="1e-4"/>
          </oms:SimulationInformation>
        </oms:Annotations>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0.0" stopTime="{T_END}">
    <ssd:Annotations>
      <ssc:Annotation type="org.openmodelica">
        <oms:Annotations>
          <oms:SimulationInformation resultFile="CableRobotS3_res.mat" loggingInterval="0" bufferSize="10"/>
        </oms:Annotations>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"""


def build(path: Path = SSP_PATH, fmi: int = 2) -> Path:
    for model in COMPONENTS.values():
        if not _fmu(model, fmi).exists():
            raise SystemExit(f"{_fmu(model, fmi)} is missing: build it with `cargo xtask fmu`")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd_xml(fmi))
        for model in COMPONENTS.values():
            z.write(_fmu(model, fmi), f"resources/{model}.fmu")
    shutil.move(tmp, path)
    return path


def bound_parameters(path: Path = SSP_PATH):
    """The SSD's component bindings as one fmpy ParameterSet named `<component>.<variable>`."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, find_components, read_ssd

    ssd = read_ssd(str(path))  # validates against the SSP 1.0 schema
    merged = ParameterSet(name="bindings")
    for component in find_components(ssd.system):
        for binding in component.parameterBindings:
            for pset in binding.parameterValues:
                for p in pset.parameters:
                    merged.parameters.append(
                        Parameter(name=f"{component.name}.{p.name}", type=p.type, value=p.value, unit=p.unit)
                    )
    return ssd, merged


def simulate(path: Path = SSP_PATH, step_size: float = H, stop_time: float = T_END):
    """fmpy's SSP master on the file, with the bound parameters and a 10 ms step."""
    from fmpy.ssp.simulation import simulate_ssp

    _, params = bound_parameters(path)
    return simulate_ssp(str(path), stop_time=stop_time, step_size=step_size, parameter_set=params)


def simulate_fmi3(path: Path, step_size: float = H, stop_time: float = T_END, outputs=(), echo: bool = False):
    """The SSP file run through fmpy's FMI 3.0 API, for FMI 3.0 FMUs (fmpy's
    own SSP master instantiates FMI 2.0 FMUs only): the SSD read and checked
    against the SSP 1.0 schema by fmpy, each component instantiated from its
    resource with the bound parameters, and every connection passed on at
    each communication point before all components step (Jacobi coupling,
    as the file's `command_delay = 1` assumes). Returns "read", the bound
    parameters as the instances hold them after initialisation
    (`"<component>.<name>"`), "rows", the time and the `outputs`
    (`"<component>.<name>"`) after each step, and "warnings", what the FMUs
    logged as warnings or errors."""
    import tempfile

    from fmpy.ssp.ssd import find_components

    from cablerobot.fmu3 import Fmu3
    from cablerobot.logs import FMI2_WARNING

    ssd, params = bound_parameters(path)
    components = list(find_components(ssd.system))
    bound: dict[str, dict] = {c.name: {} for c in components}
    for p in params.parameters:
        component, name = p.name.split(".", 1)
        bound[component][name] = p.value
    with tempfile.TemporaryDirectory() as tmp, zipfile.ZipFile(path) as z:
        fmus = {}
        try:
            for c in components:
                fmu = Path(tmp) / c.source.split("/")[-1]
                fmu.write_bytes(z.read(c.source))
                fmus[c.name] = Fmu3(path=fmu, instance=c.name, echo=echo)
                fmus[c.name].initialize(bound[c.name], stop_time=stop_time)
            read = {f"{c}.{n}": fmus[c].values([n])[n] for c, values in bound.items() for n in values}
            links = [
                (fmus[k.startElement], k.startConnector, fmus[k.endElement], k.endConnector)
                for k in ssd.system.connections
            ]
            recorded = [o.split(".", 1) for o in outputs]
            rows = []
            n = int(round(stop_time / step_size))
            for k in range(n):
                t = k * step_size
                values = [src.get1(out) for src, out, _, _ in links]
                for (_, _, dst, inp), v in zip(links, values):
                    dst.set({inp: v})
                for fmu in fmus.values():
                    fmu.step(t, step_size)
                rows.append([t + step_size] + [fmus[comp].get1(name) for comp, name in recorded])
            warnings = [f"{c}: {r.message}" for c, fmu in fmus.items() for r in fmu.logs(FMI2_WARNING)]
        finally:
            for fmu in fmus.values():
                fmu.free()
    return {"read": read, "rows": np.array(rows), "warnings": warnings}


def check(path: Path = SSP_PATH) -> dict:
    """Simulate with fmpy.ssp; the last recorded values of every connector."""
    result = simulate(path)
    last = result[-1]
    return {name: float(last[name]) for name in result.dtype.names}


def main() -> None:
    ap = argparse.ArgumentParser(prog="python -m cablerobot.ssp", description=__doc__)
    ap.add_argument("--out", default=str(SSP_PATH), help="the SSP file to write")
    ap.add_argument("--check", action="store_true", help="simulate it with fmpy.ssp and print the end state")
    args = ap.parse_args()
    path = build(Path(args.out))
    print(f"wrote {path}")
    if args.check:
        end = check(path)
        for k, v in end.items():
            print(f"  {k} = {v:.6g}")


if __name__ == "__main__":
    main()
