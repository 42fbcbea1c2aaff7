"""What runs on a worker: one co-simulation per task, on FMU instances that
the worker process loads once and reuses.

FMU files reach a worker as files in its local directory, uploaded by
Dask's own `UploadFile` plugin (`runner.fmu_plugins`): a worker that joins
later or replaces a dead one gets them too, and unpickling the plugin needs
nothing of this package. In the client's own process they are added as
bytes (`add_files`). Each process extracts every FMU once (keyed by the
digest of its contents); each thread keeps one plant and one controller
instance and brings them back to their start values with fmi2Reset before
the next task (`REUSE`; `bench` in the CLI measures it against fresh
instances). An instance that failed is reset as well: FMI 2.0 allows
fmi2Reset in the error state; if even that fails, it is freed and
instantiated anew.

A co-simulation that fails (refused parameters, a step that errs) gives a
row with status "failed" and the FMU's log messages; the task itself does not
raise, so Dask does not retry a deterministic failure.
"""

from __future__ import annotations

import atexit
import hashlib
import io
import os
import shutil
import socket
import tempfile
import threading
import time
import zipfile
from pathlib import Path

from fmpy import read_model_description

from cablerobot.campaign import code
from cablerobot.cosim import couple
from cablerobot.fmu import Fmu
from cablerobot.logs import FMI2_ERROR, FMI2_FATAL, FMI2_WARNING, install_proxy
from cablerobot.paths import CONTROLLER, PLANT, require_fmu

ROLES = {"plant": PLANT, "controller": CONTROLLER}

# How a reused instance gets back to its start values between tasks:
# "reset" (fmi2Reset) or "reinstantiate" (fmi2FreeInstance + fmi2Instantiate
# on the library already loaded). `cli bench` measures both.
REUSE = "reset"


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


def file_name(digest: str) -> str:
    """The name an FMU is uploaded under into a worker's local directory."""
    return f"cablerobot-fmu-{digest}.fmu"


def local_files() -> dict[str, bytes]:
    """role -> bytes of the packaged FMUs in target/fmu/."""
    out = {}
    for role, name in ROLES.items():
        try:
            out[role] = require_fmu(name).read_bytes()
        except FileNotFoundError as e:
            raise SystemExit(str(e)) from None
    return out


_LOCK = threading.Lock()
_SOURCES: dict[str, bytes] = {}  # digest -> .fmu bytes given to this process
_DIRS: dict[str, str] = {}  # digest -> extracted folder
_MD: dict[str, object] = {}  # digest -> model description
_ROOT: list[str] = []  # this process's folder for extractions


def add_files(files: dict[str, bytes], extract_now: bool = True) -> dict[str, str]:
    """Make FMU bytes known to this process; returns role -> digest."""
    digests = {}
    with _LOCK:
        for role, data in files.items():
            d = digest_bytes(data)
            digests[role] = d
            _SOURCES.setdefault(d, data)
    if extract_now:
        for d in digests.values():
            unzipped(d)
    return digests


def _dask_worker():
    try:
        from distributed import get_worker

        return get_worker()
    except (ImportError, ValueError):  # not in a Dask worker
        return None


def _source(digest: str, worker) -> bytes:
    if digest in _SOURCES:
        return _SOURCES[digest]
    if worker is not None:
        path = Path(worker.local_directory) / file_name(digest)
        if path.is_file():
            return path.read_bytes()
    where = f"{socket.gethostname()}, pid {os.getpid()}" + (f", {worker.address}" if worker is not None else "")
    raise RuntimeError(f"FMU {digest} was never sent to this worker ({where})")


def unzipped(digest: str) -> str:
    """The folder the FMU `digest` is extracted to in this process (extracting it the first time)."""
    with _LOCK:
        if digest in _DIRS:
            return _DIRS[digest]
        worker = _dask_worker()
        data = _source(digest, worker)
        if not _ROOT:
            parent = worker.local_directory if worker is not None else None
            _ROOT.append(tempfile.mkdtemp(prefix="cablerobot-fmus-", dir=parent))
        target = os.path.join(_ROOT[0], digest)
        with zipfile.ZipFile(io.BytesIO(data)) as z:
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


# ---------------------------------------------------------------------------
# Reused instances, one plant and one controller per thread
# ---------------------------------------------------------------------------


class Instance:
    """An `Fmu` of one role that is reused from task to task."""

    def __init__(self, role: str, digest: str):
        self.role, self.digest = role, digest
        self.fmu = Fmu(ROLES[role], role, unzipdir=unzipped(digest), md=model_description(digest))
        self.used = False
        self.broken = False

    def fresh(self) -> Fmu:
        """The instance at its start values, ready for setupExperiment."""
        if self.used or self.broken:
            try:
                if REUSE == "reset":
                    self.fmu.reset()
                else:
                    install_proxy()
                    slave = self.fmu.slave
                    slave.fmi2FreeInstance(slave.component)
                    slave.instantiate(callbacks=self.fmu.callbacks)
            except Exception:
                self.close()
                raise
        self.used, self.broken = True, False
        self.fmu.capture.clear()
        return self.fmu

    def messages(self, status: int) -> list[str]:
        return self.fmu.messages(status)

    def close(self) -> None:
        self.fmu.free()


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
    """Run the task's co-simulation; returns (arrays of `cosim.couple`, instances).

    Raises on a failed co-simulation (the instances are then marked broken).
    """
    c = task["cosim"]
    inst = _instances(task["fmus"])
    try:
        plant = inst["plant"].fmu.initialize(c["plant_params"])
        ctrl = inst["controller"].fmu.initialize(c["controller_params"])
        r = couple(plant, ctrl, c["t_end"], c["plant_outputs"], c["controller_outputs"], c["h"], c["events"])
        return r, inst
    except BaseException:
        for i in inst.values():
            i.broken = True
        raise


def _metrics(kind: str, r: dict) -> dict:
    if kind == "pareto":
        from cablerobot.campaign import pareto

        return pareto.metrics(r)
    if kind == "montecarlo":
        from cablerobot.campaign import montecarlo

        return montecarlo.metrics(r)
    raise ValueError(f"unknown campaign kind {kind!r}")


def _failure_message(inst: dict | None, exc: BaseException) -> str:
    msgs = []
    for role, i in (inst or {}).items():
        msgs += [f"{role}: {m}" for m in i.messages(FMI2_ERROR) + i.messages(FMI2_FATAL)]
    text = " | ".join(msgs) if msgs else f"{type(exc).__name__}: {exc}"
    return " ".join(text.split())  # one line: the journal has one row per line


def check_code(task: dict) -> None:
    """A task of a campaign (it carries the digest of the client's package)
    runs only on the same code: a worker with another version of this
    package would write results the campaign cannot reproduce."""
    want = task.get("code")
    if want is not None and want != code.digest():
        raise RuntimeError(
            f"this worker ({socket.gethostname()}, pid {os.getpid()}) runs the package at {code.digest()}, "
            f"the campaign's client at {want}: restart the worker, or let the client upload its package"
        )


def run_task(task: dict) -> dict:
    """One co-simulation -> one result row (status "ok" or "failed", never raises for a failed run;
    raises for a worker that runs other code than the client, see `check_code`)."""
    check_code(task)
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
