"""`Fmu3`: one instance of an FMI 3.0 co-simulation FMU
(`target/fmu/fmi3/<id>.fmu`), with the interface of `cablerobot.fmu.Fmu`
so that the scenarios, the master of `cablerobot.cosim` and the tests run
either standard unchanged.

Names are those of the FMI 2.0 FMU: an element `Q_LQR[3]` is element 3 of
the FMI 3.0 array `Q_LQR` (set by reading the array, changing the element
and writing the whole array back: FMI 3.0 exchanges arrays whole); an
array's own name takes a sequence. Log messages are captured per instance:
fmpy gives every FMI 3.0 instance its own callback, the message arrives
as a plain string (no format).
"""

from __future__ import annotations

import re
import shutil
from ctypes import byref, c_bool, c_double
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave

from cablerobot import paths
from cablerobot.fmu import H
from cablerobot.logs import FMI2_OK, LogRecord

_ELEMENT = re.compile(r"^(.*)\[(\d+)\]$")
FMI3_DIR = "fmi3"


def fmu3_path(model: str) -> Path:
    """The packaged FMI 3.0 FMU of `model`."""
    return paths.FMU_DIR / FMI3_DIR / f"{model}.fmu"


def require_fmu3(model: str) -> Path:
    path = fmu3_path(model)
    if not path.is_file():
        raise paths.FmuMissing(f"{model} FMI 3.0 FMU not found at {path} (build it with `cargo xtask fmu`)")
    return path


def _length(v) -> int:
    n = 1
    for d in v.dimensions:
        n *= int(d.start)
    return n


class _Capture:
    """The log of one instance (fmpy calls each instance's own callback)."""

    def __init__(self, name: str, echo: bool):
        self.name = name
        self.echo = echo
        self.records: list[LogRecord] = []

    def __call__(self, env, status, category, message):
        r = LogRecord(None, self.name, int(status), (category or b"").decode("utf-8", "replace"),
                      (message or b"").decode("utf-8", "replace"))
        self.records.append(r)
        if self.echo:
            print(str(r))


class Fmu3:
    """One instance of an FMI 3.0 FMU; see `cablerobot.fmu.Fmu` for the methods."""

    fmi = 3

    def __init__(self, model=None, instance=None, *, path=None, unzipdir=None, md=None,
                 logging_on=False, echo=False):
        if md is None or unzipdir is None:
            path = Path(path) if path is not None else require_fmu3(model)
            md = read_model_description(str(path))
        self.path = Path(path) if path is not None else None
        self.md = md
        self.model = model or md.coSimulation.modelIdentifier
        self.variables = {v.name: v for v in md.modelVariables}
        self._own_dir = unzipdir is None
        self.dir = unzipdir if unzipdir is not None else extract(str(self.path))
        self.name = instance or f"{self.model}-{id(self):x}"
        self.capture = _Capture(self.name, echo)
        self.slave = FMU3Slave(
            guid=md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=self.name,
        )
        try:
            self.slave.instantiate(loggingOn=logging_on, logMessage=self.capture)
        except BaseException:
            self._release()
            raise
        self.freed = False
        self._vr_cache: dict[tuple, list[int]] = {}
        self._out = [c_bool(), c_bool(), c_bool(), c_double()]

    # --- life cycle ------------------------------------------------------------

    def initialize(self, start=None, start_time=0.0, stop_time=None, tolerance=None) -> Fmu3:
        self.setup(start_time, stop_time, tolerance)
        self.enter()
        if start:
            self.set(start)
        self.exit()
        return self

    def setup(self, start_time=0.0, stop_time=None, tolerance=None) -> None:
        # FMI 3.0 has no fmi3SetupExperiment: the values go to fmi3EnterInitializationMode.
        self._experiment = (start_time, stop_time, tolerance)

    def enter(self) -> None:
        start, stop, tol = getattr(self, "_experiment", (0.0, None, None))
        self.slave.enterInitializationMode(tolerance=tol, startTime=start, stopTime=stop)

    def exit(self) -> None:
        self.slave.exitInitializationMode()

    def step(self, t: float, h: float = H) -> None:
        self.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def reset(self) -> None:
        self.slave.reset()

    def free(self) -> None:
        if self.freed:
            return
        self.freed = True
        try:
            self.slave.terminate()
        except FMICallException:
            pass
        self.slave.freeInstance()
        self._release()

    def _release(self) -> None:
        if self._own_dir:
            shutil.rmtree(self.dir, ignore_errors=True)

    # --- variables -------------------------------------------------------------

    def var(self, name: str):
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"{self.model} has no variable named {name!r}") from None

    def _element(self, name: str):
        """(variable, 0-based index or None) of an FMI 2.0 name."""
        if name in self.variables:
            return self.variables[name], None
        m = _ELEMENT.match(name)
        if m and m.group(1) in self.variables:
            v = self.variables[m.group(1)]
            k = int(m.group(2)) - 1
            if 0 <= k < _length(v):
                return v, k
        return self.var(name), None

    def vrs(self, names) -> list[int]:
        """Value references of scalar variables (the fast path of the master)."""
        key = tuple(names)
        if key not in self._vr_cache:
            self._vr_cache[key] = [self.var(n).valueReference for n in names]
        return self._vr_cache[key]

    def _get(self, v) -> list:
        vr, n = [v.valueReference], _length(v)
        t = v.type
        if t == "Float64":
            return list(self.slave.getFloat64(vr, n))
        if t == "Int32":
            return list(self.slave.getInt32(vr, n))
        if t == "UInt64":
            return list(self.slave.getUInt64(vr, n))
        if t == "Enumeration":
            return list(self.slave.getInt64(vr, n))
        if t == "Boolean":
            return [bool(b) for b in self.slave.getBoolean(vr, n)]
        return list(self.slave.getString(vr, n))

    def _set(self, v, values: list) -> None:
        vr, t = [v.valueReference], v.type
        if t == "Float64":
            self.slave.setFloat64(vr, [float(x) for x in values])
        elif t == "Int32":
            self.slave.setInt32(vr, [int(x) for x in values])
        elif t == "UInt64":
            self.slave.setUInt64(vr, [int(x) for x in values])
        elif t == "Enumeration":
            self.slave.setInt64(vr, [int(x) for x in values])
        elif t == "Boolean":
            self.slave.setBoolean(vr, [bool(x) for x in values])
        else:
            self.slave.setString(vr, [str(x) for x in values])

    def set(self, values=None, **kw) -> None:
        """Set variables by name: scalars, arrays (a sequence) or array elements `name[k]`."""
        pending: dict[str, tuple] = {}
        for name, value in dict(values or {}, **kw).items():
            v, k = self._element(name)
            if k is None and v.dimensions:
                pending[v.name] = (v, list(np.ravel(value)))
            elif k is None:
                self._set(v, [value])
            else:
                cur = pending.get(v.name, (v, self._get(v)))[1]
                cur[k] = value
                pending[v.name] = (v, cur)
        for v, vals in pending.values():
            self._set(v, vals)

    def values(self, names) -> dict:
        out = {}
        for name in names:
            v, k = self._element(name)
            vals = self._get(v)
            out[name] = vals[k] if k is not None else (vals if v.dimensions else vals[0])
        return out

    def get(self, names) -> np.ndarray:
        return np.array(self.slave.getFloat64(self.vrs(names)), dtype=float)

    def get1(self, name: str) -> float:
        return float(self.values([name])[name])

    def get_bool(self, name: str) -> bool:
        return bool(self.values([name])[name])

    def set_reals(self, names, values) -> None:
        self.slave.setFloat64(self.vrs(names), [float(x) for x in values])

    def real_inputs(self) -> list[str]:
        return [v.name for v in self.md.modelVariables if v.causality == "input" and v.type == "Float64"]

    def set_inputs(self, values) -> None:
        names = self.real_inputs()
        values = list(values)
        if len(values) != len(names):
            raise ValueError(f"{self.model} has {len(names)} Float64 inputs, got {len(values)} values")
        self.set_reals(names, values)

    def real_outputs(self) -> list[str]:
        return [v.name for v in self.md.modelVariables if v.causality == "output" and v.type == "Float64"]

    # --- log -------------------------------------------------------------------

    def logs(self, min_status: int = FMI2_OK) -> list[LogRecord]:
        return [r for r in self.capture.records if r.status >= min_status]

    def messages(self, status: int) -> list[str]:
        return [r.message for r in self.capture.records if r.status == status]

    def log_text(self, min_status: int = FMI2_OK) -> str:
        return "\n".join(str(r) for r in self.logs(min_status)) or "(nothing logged)"

    # --- raw access for the master loop ------------------------------------------

    def raw(self, fname: str):
        return self.slave._functions[fname]

    def fast(self):
        """(get_reals(vr, n, buf), set_reals(vr, n, buf), do_step(t, h)) as ctypes calls
        returning the status, the same shape as the FMI 2.0 ones in `cablerobot.cosim`."""
        c = self.slave.component
        get, set_, step = self.raw("fmi3GetFloat64"), self.raw("fmi3SetFloat64"), self.raw("fmi3DoStep")
        ev, term, early, last = self._out

        def do_step(t, h):
            return step(c, c_double(t), c_double(h), c_bool(True), byref(ev), byref(term), byref(early), byref(last))

        return (lambda vr, n, buf: get(c, vr, n, buf, n)), (lambda vr, n, buf: set_(c, vr, n, buf, n)), do_step

    def fast_bool(self):
        c = self.slave.component
        get = self.raw("fmi3GetBoolean")
        return lambda vr, n, buf: get(c, vr, n, buf, n)
