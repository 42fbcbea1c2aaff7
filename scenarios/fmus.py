"""Thin helpers to drive the packaged FMUs with fmpy's low-level API."""

from __future__ import annotations

import shutil
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[1]
FMU_DIR = ROOT / "target" / "fmu"


class Fmu:
    """One instance of an FMU, with variables addressed by name."""

    def __init__(self, name: str, instance: str | None = None, start: dict | None = None):
        path = FMU_DIR / f"{name}.fmu"
        if not path.exists():
            raise SystemExit(f"{path} is missing: build it with `cargo xtask fmu`")
        self.md = read_model_description(str(path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.dir = extract(str(path))
        self.slave = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance or name,
        )
        self.slave.instantiate()
        self.slave.setupExperiment(startTime=0.0)
        self.slave.enterInitializationMode()
        if start:
            self.set(start)
        self.slave.exitInitializationMode()

    def set(self, values: dict) -> None:
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Real":
                self.slave.setReal([v.valueReference], [float(value)])
            elif v.type == "Integer":
                self.slave.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                self.slave.setBoolean([v.valueReference], [bool(value)])
            else:
                self.slave.setString([v.valueReference], [str(value)])

    def get(self, names) -> dict:
        out = {}
        for name in names:
            v = self.vars[name]
            if v.type == "Real":
                out[name] = self.slave.getReal([v.valueReference])[0]
            elif v.type == "Integer":
                out[name] = self.slave.getInteger([v.valueReference])[0]
            elif v.type == "Boolean":
                out[name] = self.slave.getBoolean([v.valueReference])[0]
            else:
                out[name] = self.slave.getString([v.valueReference])[0]
        return out

    def step(self, t: float, h: float) -> None:
        self.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self) -> None:
        self.slave.terminate()
        self.slave.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)
