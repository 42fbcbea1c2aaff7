"""`Fmu`: one instance of an FMI 2.0 co-simulation FMU, driven through
fmpy's low-level API, with its variables addressed by name and its log
messages captured (`cablerobot.logs`).

    plant = Fmu("CableRobotPlant", "plant").initialize({"noise_seed": 2})
    plant.set_inputs([0.1, 0.0, 0.0])
    plant.step(0.0, 0.01)
    x_p, z_p = plant.get(["x_p", "z_p"])
    plant.free()

An instance extracts its `.fmu` into a folder of its own (removed by
`free`) unless it is given one already extracted (`unzipdir`, with `md`,
the model description read from it): the tests and the campaign workers
extract each FMU once and make many instances from it.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

from cablerobot import paths
from cablerobot.logs import FMI2_OK, Capture, LogRecord, install_proxy

H = 0.01  # the communication step of every scenario and the controller's default Ts, s


class Fmu:
    """One instance of an FMU.

    `model` is the FMU's model identifier (`CableRobotPlant`, ...), found
    in `target/fmu/` unless `path`, or `unzipdir` and `md`, are given.
    `instance` is the instance name (default: the model's name and a
    number). The instance is only instantiated: call `initialize(start)`
    (setupExperiment, the start values in initialisation mode, exit), or
    `setup()`, `set()`, `enter()`, `exit()` one by one, e.g. to see a
    refusal at fmi2ExitInitializationMode. Every message the FMU logs is
    kept (`logs()`); with `echo` it is also printed.
    """

    def __init__(
        self,
        model: str | None = None,
        instance: str | None = None,
        *,
        path: Path | str | None = None,
        unzipdir: str | None = None,
        md=None,
        logging_on: bool = False,
        echo: bool = False,
    ):
        if md is None or unzipdir is None:
            path = Path(path) if path is not None else paths.require_fmu(model)
            md = read_model_description(str(path))
        self.path = Path(path) if path is not None else None
        self.md = md
        self.model = model or md.coSimulation.modelIdentifier
        self.variables = {v.name: v for v in md.modelVariables}
        self._own_dir = unzipdir is None
        self.dir = unzipdir if unzipdir is not None else extract(str(self.path))
        self.capture = Capture(echo=echo)
        self.name = instance or f"{self.model}{self.capture.env}"
        self.slave = FMU2Slave(
            guid=md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=self.name,
        )
        self.callbacks = self.capture.callbacks()
        try:
            self.slave.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
        except BaseException:
            self._release()
            raise
        self.freed = False
        self._vr_cache: dict[tuple, list[int]] = {}

    # --- life cycle ------------------------------------------------------------

    def initialize(self, start: dict | None = None, start_time: float = 0.0, stop_time=None, tolerance=None) -> Fmu:
        """setupExperiment, the `start` values in initialisation mode, exit it; returns self."""
        self.setup(start_time, stop_time, tolerance)
        self.enter()
        if start:
            self.set(start)
        self.exit()
        return self

    def setup(self, start_time: float = 0.0, stop_time: float | None = None, tolerance: float | None = None) -> None:
        self.slave.setupExperiment(tolerance=tolerance, startTime=start_time, stopTime=stop_time)

    def enter(self) -> None:
        self.slave.enterInitializationMode()

    def exit(self) -> None:
        self.slave.exitInitializationMode()

    def step(self, t: float, h: float = H) -> None:
        self.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def reset(self) -> None:
        """fmi2Reset: back to the just-instantiated state, every variable at its start value."""
        install_proxy()  # other code in the process may have replaced our log target
        self.slave.reset()

    def free(self) -> None:
        """fmi2Terminate where allowed, fmi2FreeInstance; the log stays readable."""
        if self.freed:
            return
        self.freed = True
        try:
            self.slave.terminate()
        except FMICallException:
            pass  # not allowed in every state (e.g. after an error); freeing is
        self.slave.freeInstance()
        self._release()

    def _release(self) -> None:
        self.capture.close()
        if self._own_dir:
            shutil.rmtree(self.dir, ignore_errors=True)

    # --- variables -------------------------------------------------------------

    def var(self, name: str):
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"{self.model} has no variable named {name!r}") from None

    def vrs(self, names) -> list[int]:
        key = tuple(names)
        if key not in self._vr_cache:
            self._vr_cache[key] = [self.var(n).valueReference for n in names]
        return self._vr_cache[key]

    def set(self, values: dict | None = None, **kw) -> None:
        """Set variables of any type by name."""
        for name, value in dict(values or {}, **kw).items():
            v = self.var(name)
            if v.type == "Real":
                self.slave.setReal([v.valueReference], [float(value)])
            elif v.type in ("Integer", "Enumeration"):
                self.slave.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                self.slave.setBoolean([v.valueReference], [bool(value)])
            else:
                self.slave.setString([v.valueReference], [str(value)])

    def values(self, names) -> dict:
        """Variables of any type by name, as a dict."""
        out = {}
        for name in names:
            v = self.var(name)
            if v.type == "Real":
                out[name] = self.slave.getReal([v.valueReference])[0]
            elif v.type in ("Integer", "Enumeration"):
                out[name] = self.slave.getInteger([v.valueReference])[0]
            elif v.type == "Boolean":
                out[name] = bool(self.slave.getBoolean([v.valueReference])[0])
            else:
                out[name] = self.slave.getString([v.valueReference])[0]
        return out

    def get(self, names) -> np.ndarray:
        """Real variables, in the order of `names`."""
        return np.array(self.slave.getReal(self.vrs(names)), dtype=float)

    def get1(self, name: str) -> float:
        return float(self.get([name])[0])

    def get_bool(self, name: str) -> bool:
        return bool(self.slave.getBoolean(self.vrs([name]))[0])

    def set_reals(self, names, values) -> None:
        self.slave.setReal(self.vrs(names), [float(x) for x in values])

    def real_inputs(self) -> list[str]:
        return [v.name for v in self.md.modelVariables if v.causality == "input" and v.type == "Real"]

    def set_inputs(self, values) -> None:
        """All Real inputs, in the order the model description declares them."""
        names = self.real_inputs()
        values = list(values)
        if len(values) != len(names):
            raise ValueError(f"{self.model} has {len(names)} Real inputs ({', '.join(names)}), got {len(values)} values")
        self.set_reals(names, values)

    def real_outputs(self) -> list[str]:
        return [v.name for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]

    # --- log -------------------------------------------------------------------

    def logs(self, min_status: int = FMI2_OK) -> list[LogRecord]:
        """What the FMU logged, at `min_status` or above."""
        return self.capture.at_least(min_status)

    def messages(self, status: int) -> list[str]:
        """The messages logged with exactly `status`."""
        return self.capture.messages(status)

    def log_text(self, min_status: int = FMI2_OK) -> str:
        return "\n".join(str(r) for r in self.logs(min_status)) or "(nothing logged)"

    # --- raw, low-overhead access for a master loop ----------------------------

    def raw(self, fname: str):
        """The ctypes function `fname` of the loaded library (no Python wrapper)."""
        return self.slave._functions[fname]
