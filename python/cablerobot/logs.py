"""The log messages of FMU instances, captured per instance.

fmpy formats an FMU's variadic log message with a native proxy
(`fmpy.logging.addLoggerProxy`) that keeps *one* Python target per process.
So all instances of a process share the one target of this module, and
their messages are told apart by the componentEnvironment pointer that each
instance gets in its own fmi2CallbackFunctions (FMI 2.0: the FMU passes it
back to the logger). Other code in the process may put its own target
behind the proxy; `install_proxy()` puts ours back (`Capture.callbacks` and
`Fmu.reset` call it).
"""

from __future__ import annotations

import itertools
import threading
from ctypes import byref
from dataclasses import dataclass

from fmpy import calloc, free
from fmpy.fmi2 import (
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

FMI2_OK, FMI2_WARNING, FMI2_DISCARD, FMI2_ERROR, FMI2_FATAL = range(5)
STATUS_LABEL = ["OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING"]


def label(status: int) -> str:
    return STATUS_LABEL[status] if 0 <= status < len(STATUS_LABEL) else str(status)


@dataclass
class LogRecord:
    env: int | None
    instance: str
    status: int
    category: str
    message: str

    def __str__(self):
        return f"[{label(self.status)}] {self.instance} ({self.category}): {self.message}"


class Capture:
    """The log of one instance: its componentEnvironment key and its records.

    With `echo`, each message is also printed as fmpy's default logger
    prints it (`[WARNING] message`).
    """

    def __init__(self, echo: bool = False):
        self.env = next(_env_keys)
        self.records: list[LogRecord] = []
        self.echo = echo
        with _LOCK:
            _CAPTURES[self.env] = self

    def callbacks(self) -> fmi2CallbackFunctions:
        """fmi2CallbackFunctions that route this instance's messages here."""
        cb = fmi2CallbackFunctions()
        cb.logger = install_proxy()
        cb.allocateMemory = _ALLOCATE
        cb.freeMemory = _FREE
        cb.componentEnvironment = self.env
        return cb

    def at_least(self, min_status: int = FMI2_OK) -> list[LogRecord]:
        return [r for r in self.records if r.status >= min_status]

    def messages(self, status: int) -> list[str]:
        """The messages of exactly `status`."""
        return [r.message for r in self.records if r.status == status]

    def clear(self) -> None:
        self.records.clear()

    def close(self) -> None:
        """Stop routing: later messages under this key are printed as strangers'."""
        with _LOCK:
            _CAPTURES.pop(self.env, None)


_LOCK = threading.Lock()
_CAPTURES: dict[int, Capture] = {}
_env_keys = itertools.count(1)


def _decode(b) -> str:
    return (b or b"").decode("utf-8", "replace")


def _target(env, instance_name, status, category, message):
    record = LogRecord(env, _decode(instance_name), int(status), _decode(category), _decode(message))
    capture = _CAPTURES.get(env)
    if capture is None:  # an instance that is not ours: print it, as fmpy's default logger would
        print(f"[{label(record.status)}] {record.instance}: {record.message}")
        return
    capture.records.append(record)
    if capture.echo:
        print(f"[{label(record.status)}] {record.message}")


_TARGET = fmi2CallbackLoggerTYPE(_target)
_ALLOCATE = fmi2CallbackAllocateMemoryTYPE(calloc)
_FREE = fmi2CallbackFreeMemoryTYPE(free)


def install_proxy():
    """(Re-)install this module's target behind fmpy's formatting proxy; returns the proxy."""
    cb = fmi2CallbackFunctions()
    cb.logger = _TARGET
    addLoggerProxy(byref(cb))  # replaces cb.logger by the formatting proxy
    return cb.logger
