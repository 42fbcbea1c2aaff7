"""Builds target/ssp/CableRobotS3.ssp: scenario S3 (LTV controller) as an SSP.

The archive holds `SystemStructure.ssd` and both FMUs under `resources/`.
The SSD lists the controller before the plant (the order in which a master
that follows the document order steps them), declares the connectors that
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
"""

from __future__ import annotations

import argparse
import shutil
import zipfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

from fmpy import read_model_description

from cablerobot.cosim import COMMANDS, SENSORS
from cablerobot.fmu import H
from cablerobot.paths import CONTROLLER, PLANT, ROOT, fmu_path
from cablerobot.scenarios import s3_tracking

SSP_PATH = ROOT / "target" / "ssp" / "CableRobotS3.ssp"
T_END = s3_tracking.T_END
COMPONENTS = {"controller": CONTROLLER, "plant": PLANT}  # document order = stepping order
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


def _parameter_xml(name: str, value, variable) -> str:
    if variable.type == "Real":
        unit = variable.unit or (variable.declaredType.unit if variable.declaredType is not None else None)
        u = f" unit={quoteattr(unit)}" if unit else ""
        return f'<ssv:Parameter name={quoteattr(name)}><ssv:Real value="{float(value)!r}"{u}/></ssv:Parameter>'
    if variable.type in ("Integer", "Enumeration"):
        # An enumeration by its number: Ecos and libcosim cannot read
        # ssv:Enumeration (they refuse or abort on the whole file); with
        # ssv:Integer they load it, and fmpy applies it.
        return f'<ssv:Parameter name={quoteattr(name)}><ssv:Integer value="{int(value)}"/></ssv:Parameter>'
    if variable.type == "Boolean":
        return f'<ssv:Parameter name={quoteattr(name)}><ssv:Boolean value="{"true" if value else "false"}"/></ssv:Parameter>'
    raise ValueError(f"{name}: type {variable.type} not supported here")


def _component_xml(name: str, model: str, connectors: list[tuple[str, str]], params: dict) -> str:
    md = read_model_description(str(fmu_path(model)))
    variables = {v.name: v for v in md.modelVariables}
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
        unit = f" unit={quoteattr(v.unit)}" if v.type == "Real" and v.unit else ""
        return (f"        <ssd:Connector name={quoteattr(c)} kind={quoteattr(kind)}>"
                f"<ssc:{v.type}{unit}/></ssd:Connector>")  # fmt: skip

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


def ssd_xml() -> str:
    plant_params, controller_params = s3_tracking.ssp_parameters()
    ctrl = _component_xml(
        "controller",
        CONTROLLER,
        [(n, "input") for n in SENSORS] + [(n, "output") for n in COMMANDS + CONTROLLER_MONITORED],
        controller_params,
    )
    plant = _component_xml(
        "plant",
        PLANT,
        [(n, "input") for n in COMMANDS] + [(n, "output") for n in SENSORS + PLANT_MONITORED],
        plant_params,
    )
    connections = [("plant", n, "controller", n) for n in SENSORS] + [("controller", n, "plant", n) for n in COMMANDS]
    conns = "\n".join(
        f'      <ssd:Connection startElement="{a}" startConnector="{b}" endElement="{c}" endConnector="{d}"/>'
        for a, b, c, d in connections
    )
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="{NS["ssd"]}" xmlns:ssc="{NS["ssc"]}" xmlns:ssv="{NS["ssv"]}"
    version="1.0" name="CableRobotS3"
    description="Scenario S3 of the cable robot: LTV tracking of a straight line (4, 4) -> (6, 6) m with the initial error x_p' = -0.5 m/s. Communication step 0.01 s (the controller's Ts); step the controller before the plant at every communication point.">
  <ssd:System name="CableRobotS3">
    <ssd:Elements>
{ctrl}
{plant}
    </ssd:Elements>
    <ssd:Connections>
{conns}
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0.0" stopTime="{T_END}"/>
</ssd:SystemStructureDescription>
"""


def build(path: Path = SSP_PATH) -> Path:
    for model in COMPONENTS.values():
        if not fmu_path(model).exists():
            raise SystemExit(f"{fmu_path(model)} is missing: build it with `cargo xtask fmu`")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd_xml())
        for model in COMPONENTS.values():
            z.write(fmu_path(model), f"resources/{model}.fmu")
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
