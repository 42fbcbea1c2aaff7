"""What runs on a worker: one co-simulation per task, on FMU instances that
the worker process loads once and reuses.

FMU files reach a worker as bytes (`FmuFiles`, a Dask worker plugin, so a
replaced worker gets them too) or, in this process, as the paths of
`target/fmu/`. Each process extracts every FMU once (keyed by the digest of
its contents); each thread keeps one plant and one controller instance and
brings them back to their start values with fmi2Reset before the next task
(`REUSE`; `bench` in the CLI measures it against fresh instances). An
instance that failed is reset as well: FMI 2.0 allows fmi2Reset in the error
state; if even that fails, it is freed and instantiated anew.

A co-simulation that fails (refused parameters, a step that errs) gives a
row with status "failed" and the FMU's log messages; the task itself does not
raise, so Dask does not retry a deterministic failure.
"""

from __future__ import annotations

import atexit
import hashlib
import io
import itertools
import os
import shutil
import socket
import tempfile
import threading
import time
import zipfile
from ctypes import byref

from fmpy import calloc, free, read_model_description
from fmpy.fmi2 import (
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

import fmus

ROLES = {"plant": fmus.PLANT, "controller": fmus.CONTROLLER}

# How a reused instance gets back to its start values between tasks:
# "reset" (fmi2Reset) or "reinstantiate" (fmi2FreeInstance + fmi2Instantiate
# on the library already loaded). `cli bench` measures both.
REUSE = "reset"

FMI2_WARNING, FMI2_ERROR, FMI2_FATAL = 1, 3, 4

try:  # Dask is only needed when the campaign runs on a cluster
    from distributed.diagnostics.plugin import WorkerPlugin
except ImportError:  # pragma: no cover
    WorkerPlugin = object


# ---------------------------------------------------------------------------
# FMU files: digests, sources, one extraction per process
# ---------------------------------------------------------------------------


def digest_bytes(data: bytes) -> str:
    """Digest of an FMU's contents (member names and bytes, not the zip's timestamps)."""
    h = hashlib.sha256()
    with zipfile.ZipFile(io.BytesIO(data)) as z:
        for name in sorted(z.namelist()):
            h.update(name.encode() + b"\0" + hashlib.sha256(z.read(name)).digest())
    return h.hexdigest()[:16]


def local_files() -> dict[str, bytes]:
    """role -> bytes of the packaged FMUs in target/fmu/."""
    out = {}
    for role, name in ROLES.items():
        path = fmus.fmu_path(name)
        if not path.exists():
            raise SystemExit(f"{path} is missing: build it with `cargo xtask fmu`")
        out[role] = path.read_bytes()
    return out


_LOCK = threading.Lock()
_SOURCES: dict[str, bytes] = {}  # digest -> .fmu bytes
_DIRS: dict[str, str] = {}  # digest -> extracted folder
_MD: dict[str, object] = {}  # digest -> model description
_ROOT: list[str] = []  # this process's folder for extractions


def add_files(files: dict[str, bytes], directory: str | None = None, extract_now: bool = True) -> dict[str, str]:
    """Make FMU bytes known to this process; returns role -> digest."""
    digests = {}
    with _LOCK:
        if directory is not None and not _ROOT:
            _ROOT.append(tempfile.mkdtemp(prefix="cable-robot-fmus-", dir=directory))
        for role, data in files.items():
            d = digest_bytes(data)
            digests[role] = d
            _SOURCES.setdefault(d, data)
    if extract_now:
        for d in digests.values():
            unzipped(d)
    return digests


def unzipped(digest: str) -> str:
    """The folder the FMU `digest` is extracted to in this process (extracting it the first time)."""
    with _LOCK:
        if digest in _DIRS:
            return _DIRS[digest]
        if digest not in _SOURCES:
            raise RuntimeError(f"FMU {digest} was never sent to this worker ({socket.gethostname()}, pid {os.getpid()})")
        if not _ROOT:
            _ROOT.append(tempfile.mkdtemp(prefix="cable-robot-fmus-"))
        target = os.path.join(_ROOT[0], digest)
        with zipfile.ZipFile(io.BytesIO(_SOURCES[digest])) as z:
            z.extractall(target)
        _MD[digest] = read_model_description(target)
        _DIRS[digest] = target
        return target


def model_description(digest: str):
    unzipped(digest)
    return _MD[digest]


@atexit.register
def _remove_extractions() -> None:
    for root in _ROOT:
        shutil.rmtree(root, ignore_errors=True)


class FmuFiles(WorkerPlugin):
    """Worker plugin: hands the FMU bytes to every worker, also to one that
    joins or replaces a dead one later, and extracts them there once."""

    idempotent = True  # registering the same files again is a no-op

    def __init__(self, files: dict[str, bytes]):
        self.files = files
        # one plugin per set of FMUs
        self.name = "cable-robot-fmus-" + "-".join(digest_bytes(files[r]) for r in sorted(files))

    def setup(self, worker):
        add_files(self.files, directory=worker.local_directory)


# ---------------------------------------------------------------------------
# Log capture: one Python target behind fmpy's native formatting proxy per
# process, messages told apart by each instance's componentEnvironment.
# ---------------------------------------------------------------------------

_RECORDS: dict[int, list[tuple[int, str]]] = {}
_env_keys = itertools.count(1 << 24)  # far from the small keys other code in the process may use


def _log_target(env, instance_name, status, category, message):
    text = (message or b"").decode("utf-8", "replace")
    if env in _RECORDS:
        _RECORDS[env].append((int(status), text))
    else:  # an instance that is not ours: print it, as fmpy's default logger would
        print(f"[{int(status)}] {(instance_name or b'').decode('utf-8', 'replace')}: {text}")


_TARGET = fmi2CallbackLoggerTYPE(_log_target)
_ALLOCATE = fmi2CallbackAllocateMemoryTYPE(calloc)
_FREE = fmi2CallbackFreeMemoryTYPE(free)


def _install_proxy():
    """(Re-)install our target behind the proxy; other code in the process may have replaced it."""
    cb = fmi2CallbackFunctions()
    cb.logger = _TARGET
    addLoggerProxy(byref(cb))
    return cb.logger


def _callbacks(env: int) -> fmi2CallbackFunctions:
    cb = fmi2CallbackFunctions()
    cb.logger = _install_proxy()
    cb.allocateMemory = _ALLOCATE
    cb.freeMemory = _FREE
    cb.componentEnvironment = env
    return cb


# ---------------------------------------------------------------------------
# Reused instances, one plant and one controller per thread
# ---------------------------------------------------------------------------


class Instance:
    """An `fmus.Fmu` of one role that is reused from task to task."""

    def __init__(self, role: str, digest: str):
        self.role, self.digest = role, digest
        self.env = next(_env_keys)
        _RECORDS[self.env] = []
        self.callbacks = _callbacks(self.env)
        self.fmu = fmus.Fmu(
            ROLES[role],
            role,
            path=fmus.fmu_path(ROLES[role]),
            unzipdir=unzipped(digest),
            callbacks=self.callbacks,
            initialize=False,
            md=model_description(digest),
        )
        self.used = False
        self.broken = False

    def fresh(self) -> fmus.Fmu:
        """The instance at its start values, ready for setupExperiment."""
        _install_proxy()
        if self.used or self.broken:
            try:
                if REUSE == "reset":
                    self.fmu.reset()
                else:
                    self.fmu.slave.fmi2FreeInstance(self.fmu.slave.component)
                    self.fmu.slave.instantiate(callbacks=self.callbacks)
            except Exception:
                self.close()
                raise
        self.used, self.broken = True, False
        _RECORDS[self.env].clear()
        return self.fmu

    def messages(self, status: int) -> list[str]:
        return [m for s, m in _RECORDS.get(self.env, []) if s == status]

    def close(self) -> None:
        try:
            self.fmu.close()
        finally:
            _RECORDS.pop(self.env, None)


_local = threading.local()


def _instances(digests: dict[str, str]) -> dict[str, Instance]:
    cache = getattr(_local, "instances", None)
    if cache is None:
        cache = _local.instances = {}
    out = {}
    for role, digest in digests.items():
        inst = cache.get(role)
        if inst is not None and inst.digest != digest:
            inst.close()
            inst = None
        if inst is not None:
            try:
                inst.fresh()
            except Exception:
                inst = None  # could not be reset: instantiate anew
        if inst is None:
            inst = cache[role] = Instance(role, digest)
            inst.fresh()
        out[role] = inst
    return out


def free_instances() -> None:
    """Free this thread's instances."""
    for inst in getattr(_local, "instances", {}).values():
        inst.close()
    _local.instances = {}


# ---------------------------------------------------------------------------
# One task
# ---------------------------------------------------------------------------


def simulate(task: dict) -> tuple[dict, dict]:
    """Run the task's co-simulation; returns (arrays of `fmus.couple`, instances).

    Raises on a failed co-simulation (the instances are then marked broken).
    """
    c = task["cosim"]
    inst = _instances(task["fmus"])
    try:
        plant = inst["plant"].fmu
        ctrl = inst["controller"].fmu
        plant.initialize(c["plant_params"])
        ctrl.initialize(c["controller_params"])
        r = fmus.couple(plant, ctrl, c["t_end"], c["plant_outputs"], c["controller_outputs"], c["h"], c["events"])
        return r, inst
    except BaseException:
        for i in inst.values():
            i.broken = True
        raise


def _metrics(kind: str, r: dict) -> dict:
    if kind == "pareto":
        from campaign import pareto

        return pareto.metrics(r)
    if kind == "montecarlo":
        from campaign import montecarlo

        return montecarlo.metrics(r)
    raise ValueError(f"unknown campaign kind {kind!r}")


def _failure_message(inst: dict | None, exc: BaseException) -> str:
    msgs = []
    for role, i in (inst or {}).items():
        msgs += [f"{role}: {m}" for m in i.messages(FMI2_ERROR) + i.messages(FMI2_FATAL)]
    text = " | ".join(msgs) if msgs else f"{type(exc).__name__}: {exc}"
    return " ".join(text.split())  # one line: the journal has one row per line


def run_task(task: dict) -> dict:
    """One co-simulation -> one result row (status "ok" or "failed", never raises for a failed run)."""
    t0, c0 = time.perf_counter(), time.process_time()
    row = {"id": task["id"], "index": task["index"], **task["params"]}
    inst = None
    try:
        r, inst = simulate(task)
        row.update(_metrics(task["kind"], r))
        row["status"], row["message"] = "ok", ""
    except Exception as e:  # recorded, the campaign goes on
        if inst is None:
            inst = getattr(_local, "instances", None)
        row["status"], row["message"] = "failed", _failure_message(inst, e)
    warnings = []
    for role, i in (inst or {}).items():
        warnings += [f"{role}: {m}" for m in i.messages(FMI2_WARNING)]
    row["warnings"] = len(warnings)
    if row["status"] == "ok" and warnings:
        row["message"] = " ".join(warnings[0].split())  # the first warning, e.g. cable slack
    row["seconds"] = time.perf_counter() - t0
    row["cpu_seconds"] = time.process_time() - c0  # the worker process's CPU time: robust to a loaded machine
    row["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    return row
