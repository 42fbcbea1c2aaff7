"""A forged or damaged FMU state never takes the host down.

FMU states leave the process (files, workers, bug reports), and the FNV-1a
checksum of the envelope catches accidents only: anyone can recompute it.
For each FMU (the plant, the controller in two configurations, the crane) a
real state after 50 steps is forged by the seeded generator below (single
bits, bytes, runs of 0xFF, f64-sized runs of random bytes, lengths), its
payload length and checksum recomputed as the envelope's documentation
describes, then handed to ``fmi2DeSerializeFMUstate``, ``fmi2SetFMUstate``
and five ``fmi2DoStep``. Each batch runs in its own process under a 1 GiB
address-space limit (as a container or a job scheduler imposes): a failed
allocation aborts the process, which fails the test.

For every forged state:

- the process survives (exit code 0, within a generous time limit);
- a refusal is ``fmi2Error`` with an error message, and the instance keeps
  its previous state (its outputs unchanged, bit for bit);
- no output read after an accepted state or a step is non-finite;
- an accepted state whose parameters differ from the real state's has a
  configuration that initialisation accepts too (checked by initialising a
  second instance with those parameters).

Besides the random forgeries, every parameter is given values that
initialisation refuses (checked the same way) in the state's copy of the
parameters and, where the model keeps its own copy, in the model's part of
the state: each such state must be refused.

Run by hand: ``python tests/test_forged_states.py <fmu> <count>`` prints the
counts of one batch without the address-space limit.
"""

from __future__ import annotations

import json
import math
import os
import random
import resource
import struct
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from ctypes import byref
from pathlib import Path

from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

REPO_ROOT = Path(__file__).resolve().parents[1]
FMU_DIR = REPO_ROOT / "target" / "fmu"
REPORT = REPO_ROOT / "target" / "test-reports" / "forged_states.txt"

ADDRESS_SPACE_LIMIT = 1 << 30  # bytes
BATCH_TIMEOUT = 300  # s, against a hang; a batch takes a few seconds
H = 0.01  # communication step, s
STEPS_BEFORE = 50  # the real state is taken after this many steps
STEPS_AFTER = 5  # steps after an accepted forged state

# (name, FMU file, forged states, batches)
CASES = [
    ("plant", "CableRobotPlant", 4000, 2),
    ("controller", "CableRobotController", 2000, 2),
    ("controller_live", "CableRobotController", 2000, 2),
    ("crane", "OverheadCrane", 4000, 2),
]

FMI2_OK, FMI2_WARNING, FMI2_DISCARD, FMI2_ERROR, FMI2_FATAL = range(5)
FMI2_LAST_SUCCESSFUL_TIME = 2

# ---------------------------------------------------------------------------
# The envelope and the layer's part of the payload (fmi-export/src/fmu_state.rs)
# ---------------------------------------------------------------------------

MAGIC = b"RSFMI2ST"


def fnv1a_64(data: bytes) -> int:
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def open_envelope(state: bytes) -> tuple[bytes, bytes]:
    """(header up to the payload length, payload) of a sealed state."""
    assert state[:8] == MAGIC, "not a serialized state"
    pos = 12
    for _ in range(2):  # GUID, state layout
        (n,) = struct.unpack_from("<I", state, pos)
        pos += 4 + n
    (length,) = struct.unpack_from("<Q", state, pos)
    payload = state[pos + 8 : pos + 8 + length]
    assert len(payload) == length and len(state) == pos + 8 + length + 8
    return state[:pos], payload


def seal(header: bytes, payload: bytes) -> bytes:
    """The envelope around `payload`: its length, then FNV-1a 64 of every byte before."""
    body = header + struct.pack("<Q", len(payload)) + payload
    return body + struct.pack("<Q", fnv1a_64(body))


def varint(n: int) -> bytes:
    out = bytearray()
    while True:
        b = n & 0x7F
        n >>= 7
        if n:
            out.append(b | 0x80)
        else:
            out.append(b)
            return bytes(out)


def zigzag32(n: int) -> int:
    return ((n << 1) ^ (n >> 31)) & 0xFFFFFFFF


class Reader:
    """postcard, as far as the layer's data needs it."""

    def __init__(self, data: bytes, pos: int = 0):
        self.data, self.pos = data, pos

    def take(self, n: int) -> bytes:
        out = self.data[self.pos : self.pos + n]
        if len(out) != n:
            raise ValueError("truncated")
        self.pos += n
        return out

    def varint(self) -> int:
        n = shift = 0
        while True:
            b = self.take(1)[0]
            n |= (b & 0x7F) << shift
            shift += 7
            if not b & 0x80:
                return n
            if shift > 63:
                raise ValueError("varint too long")

    def f64(self) -> float:
        return struct.unpack("<d", self.take(8))[0]

    def zigzag(self) -> int:
        n = self.varint()
        return (n >> 1) ^ -(n & 1)

    def option_f64(self):
        return self.f64() if self.take(1)[0] else None


def parse_payload(payload: bytes) -> dict:
    """The layer's part: time, state-machine state, store (with the offsets of
    its lengths and values); the rest is the model's part."""
    r = Reader(payload)
    time_ = r.f64()
    machine = r.take(1)[0]
    r.take(1)  # dirty
    lengths = []  # (offset, size in bytes) of every length field
    values = {"Real": [], "Integer": [], "Boolean": [], "String": []}
    offsets = {"Real": [], "Integer": [], "Boolean": [], "String": []}
    for kind, read in [
        ("Real", lambda: r.f64()),
        ("Integer", lambda: r.zigzag()),
        ("Boolean", lambda: bool(r.take(1)[0])),
        ("String", None),
    ]:
        at = r.pos
        n = r.varint()
        lengths.append((at, r.pos - at))
        for _ in range(n):
            offsets[kind].append(r.pos)
            if read is None:
                at = r.pos
                m = r.varint()
                lengths.append((at, r.pos - at))
                values[kind].append(r.take(m).decode("utf-8", "replace"))
            else:
                values[kind].append(read())
    experiment = (r.f64(), r.option_f64(), r.option_f64())
    model_length_at = r.pos
    (model_length,) = struct.unpack("<Q", r.take(8))
    lengths.append((model_length_at, 8))
    model = (r.pos, r.pos + model_length)
    r.take(model_length)
    if r.pos != len(payload):
        raise ValueError("trailing bytes")
    return {
        "time": time_,
        "machine": machine,
        "values": values,
        "offsets": offsets,
        "experiment": experiment,
        "lengths": lengths,
        "model": model,
    }


# ---------------------------------------------------------------------------
# The generator of forged states
# ---------------------------------------------------------------------------

KINDS = ["bit", "byte", "0xff run", "f64 run", "length"]
WEIGHTS = [30, 20, 15, 20, 15]


def forge(rng: random.Random, payload: bytes, layout: dict) -> tuple[str, bytes]:
    """One forged payload (never equal to the real one) and what was done."""
    while True:
        kind = rng.choices(KINDS, WEIGHTS)[0]
        b = bytearray(payload)
        n = len(b)
        if kind == "bit":
            b[rng.randrange(n)] ^= 1 << rng.randrange(8)
        elif kind == "byte":
            b[rng.randrange(n)] = rng.randrange(256)
        elif kind == "0xff run":
            k = rng.randint(2, 16)
            i = rng.randrange(n - k)
            b[i : i + k] = b"\xff" * k
        elif kind == "f64 run":
            i = rng.randrange(n - 8)
            b[i : i + 8] = rng.randbytes(8)
        else:
            big = rng.choice([rng.randrange(1, 64), 1 << rng.randrange(7, 64), rng.randrange(1 << 64)])
            if rng.random() < 0.5:
                # a length field of the layer's part, replaced (the bytes after it move)
                at, size = rng.choice(layout["lengths"])
                new = struct.pack("<Q", big) if size == 8 else varint(big)
                b[at : at + size] = new
            else:
                # a varint anywhere in the model's part, written over what was there
                lo, hi = layout["model"]
                new = varint(big)
                if hi - lo <= len(new):
                    continue
                i = rng.randrange(lo, hi - len(new))
                b[i : i + len(new)] = new
        if bytes(b) != payload:
            return kind, bytes(b)


# ---------------------------------------------------------------------------
# One batch (run in a child process)
# ---------------------------------------------------------------------------


LOG: list[tuple[int, str]] = []  # (status, message) of this process's instances


def _log_target(env, instance, status, category, message):
    LOG.append((int(status), (message or b"").decode("utf-8", "replace")))


_LOG_TARGET = fmi2CallbackLoggerTYPE(_log_target)
_ALLOCATE = fmi2CallbackAllocateMemoryTYPE(calloc)
_FREE = fmi2CallbackFreeMemoryTYPE(free)


def callbacks() -> fmi2CallbackFunctions:
    cb = fmi2CallbackFunctions()
    cb.logger = _LOG_TARGET
    addLoggerProxy(byref(cb))  # fmpy's native proxy formats the variadic message
    cb.allocateMemory = _ALLOCATE
    cb.freeMemory = _FREE
    return cb


class Instance:
    """One FMU instance through fmpy's low-level API."""

    def __init__(self, unzipdir: str, md, name: str):
        self.md = md
        self.vars = {v.name: v for v in md.modelVariables}
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.callbacks = callbacks()
        self.fmu.instantiate(callbacks=self.callbacks)
        self.outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
        self.params = [v for v in md.modelVariables if v.causality == "parameter"]

    def set(self, values: dict):
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Real":
                self.fmu.setReal([v.valueReference], [float(value)])
            elif v.type in ("Integer", "Enumeration"):
                self.fmu.setInteger([v.valueReference], [int(value)])
            else:
                self.fmu.setBoolean([v.valueReference], [bool(value)])

    def real(self, names) -> list[float]:
        return self.fmu.getReal([self.vars[n].valueReference for n in names])

    def initialise(self, params: dict):
        self.fmu.setupExperiment(startTime=0.0)
        self.set(params)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def output_values(self) -> list[float]:
        return self.fmu.getReal(self.outputs)


SENSORS = ["s_meas", "l1_meas", "l2_meas", "F1_meas", "F2_meas", "acc_x_meas", "acc_z_meas", "omega_meas"]
COMMANDS = ["u_s", "u_l1", "u_l2"]
S3_START = {"s_start": 4.0, "x_p_start": 4.0, "z_p_start": 4.0, "v_x_p_start": -0.5, "noise_seed": 1}
CONTROLLER_PARAMS = {
    # a tabulated reference along the parameters, LTI gains (the LTV design
    # is forged in fmu-controller/tests/forged_state.rs)
    "controller": {
        "model_variant": 0,
        "controller": 1,
        "x_p_d_start": 4.0,
        "z_p_d_start": 4.0,
        "x_p_d_end": 6.0,
        "z_p_d_end": 6.0,
        "t_ref_start": 0.2,
        "t_ref_duration": 3.5,
        "ltv_horizon": 4.0,
    },
    # the reference from the inputs, marched with the samples; the gain designed online
    "controller_live": {"model_variant": 0, "controller": 5, "reference_source": 1, "t_ref_duration": 3.0},
}


def real_state(case: str, dirs: dict, mds: dict) -> Instance:
    """The instance of `case` after STEPS_BEFORE steps."""
    if case == "crane":
        c = Instance(dirs["OverheadCrane"], mds["OverheadCrane"], "crane")
        c.initialise({"phi_start": 0.2})
        for k in range(STEPS_BEFORE):
            c.set({"F": 20.0 * math.sin(0.9 * k * H)})
            c.fmu.doStep(k * H, H)
        return c
    plant = Instance(dirs["CableRobotPlant"], mds["CableRobotPlant"], "plant")
    plant.initialise(S3_START)
    if case == "plant":
        for k in range(STEPS_BEFORE):
            t = k * H
            plant.set({"u_s": 0.3 * math.sin(0.7 * t), "u_l1": 0.05 * math.sin(t), "u_l2": -0.04 * math.sin(t)})
            plant.fmu.doStep(t, H)
        return plant
    c = Instance(dirs["CableRobotController"], mds["CableRobotController"], case)
    c.initialise(CONTROLLER_PARAMS[case])
    if case == "controller_live":
        c.set({"x_p_target": 4.5, "z_p_target": 4.3, "delta_p_target": 0.0})
    for k in range(STEPS_BEFORE):
        t = k * H
        c.fmu.setReal([c.vars[n].valueReference for n in SENSORS], plant.real(SENSORS))
        c.fmu.doStep(t, H)
        plant.fmu.setReal([plant.vars[n].valueReference for n in COMMANDS], c.real(COMMANDS))
        plant.fmu.doStep(t, H)
    return c


def all_finite(values) -> bool:
    return all(math.isfinite(v) for v in values)


class Batch:
    def __init__(self, case: str, dirs: dict, mds: dict):
        self.case = case
        self.inst = real_state(case, dirs, mds)
        self.md = self.inst.md
        self.identifier = self.md.coSimulation.modelIdentifier
        self.unzipdir = dirs[self.identifier]
        fmu = self.inst.fmu
        self.good = fmu.getFMUstate()
        self.good_bytes = fmu.serializeFMUstate(self.good)
        self.good_outputs = self.inst.output_values()
        self.header, self.payload = open_envelope(self.good_bytes)
        self.layout = parse_payload(self.payload)
        self.base_params = self.param_values(self.layout)
        self.oracle_inst = None
        self.oracle_cache: dict = {}
        self.counts = {
            "forged": 0,
            "refused_deserialize": 0,
            "refused_set": 0,
            "accepted": 0,
            "steps_refused": 0,
            "oracle_runs": 0,
            "config_cases": 0,
            "config_refused": 0,
        }
        self.kinds: dict = {}
        self.failures: list[str] = []

    # --- helpers -----------------------------------------------------------

    def fail(self, what: str):
        if len(self.failures) < 20:
            self.failures.append(what)

    def param_values(self, layout: dict) -> dict:
        vals = layout["values"]
        out = {}
        for v in self.inst.params:
            table = vals["Integer" if v.type == "Enumeration" else v.type]
            out[v.name] = (v.type, table[v.valueReference] if v.valueReference < len(table) else None)
        out["<experiment>"] = ("Experiment", layout["experiment"])
        return out

    def back_to_good(self):
        self.inst.fmu.setFMUstate(self.good)

    def oracle(self, params: dict) -> tuple[bool, str]:
        """Whether initialisation accepts these parameters (and experiment)."""
        key = json.dumps(sorted((k, repr(v)) for k, v in params.items()))
        if key in self.oracle_cache:
            return self.oracle_cache[key]
        if self.oracle_inst is None:
            self.oracle_inst = Instance(self.unzipdir, self.md, "oracle")
        o = self.oracle_inst
        self.counts["oracle_runs"] += 1
        result = (True, "")
        try:
            o.fmu.reset()
            start, stop, tol = params["<experiment>"][1]
            o.fmu.setupExperiment(tolerance=tol, startTime=start, stopTime=stop)
            for name, (kind, value) in params.items():
                if name == "<experiment>" or value is None:
                    continue
                vr = [o.vars[name].valueReference]
                if kind == "Real":
                    o.fmu.setReal(vr, [value])
                elif kind in ("Integer", "Enumeration"):
                    o.fmu.setInteger(vr, [value])
                elif kind == "Boolean":
                    o.fmu.setBoolean(vr, [value])
                else:
                    o.fmu.setString(vr, [value])
            o.fmu.enterInitializationMode()
            o.fmu.exitInitializationMode()
        except FMICallException as e:
            result = (False, f"{e}")
        except OverflowError as e:  # a value ctypes cannot pass: the host cannot set it either
            result = (False, f"{e}")
        self.oracle_cache[key] = result
        return result

    # --- one forged state --------------------------------------------------

    def try_state(self, forged_payload: bytes, what: str) -> str:
        """'deserialize', 'set' (refused there) or 'accepted'."""
        fmu = self.inst.fmu
        data = seal(self.header, forged_payload)
        LOG.clear()
        try:
            s = fmu.deSerializeFMUstate(data)
        except FMICallException as e:
            self.check_refusal(e, "fmi2DeSerializeFMUstate", what)
            self.back_to_good()
            return "deserialize"
        try:
            fmu.setFMUstate(s)
        except FMICallException as e:
            self.check_refusal(e, "fmi2SetFMUstate", what)
            if self.inst.output_values() != self.good_outputs:
                self.fail(f"{what}: refused, but the outputs changed")
            fmu.freeFMUstate(s)
            self.back_to_good()
            return "set"
        fmu.freeFMUstate(s)
        self.after_accepted(forged_payload, what)
        self.back_to_good()
        return "accepted"

    def check_refusal(self, e, function: str, what: str):
        if e.status != FMI2_ERROR:
            self.fail(f"{what}: {function} returned status {e.status}, not fmi2Error")
        if not any(st == FMI2_ERROR and m.startswith(f"{function}: ") for st, m in LOG):
            self.fail(f"{what}: {function} refused without an error message: {LOG[:3]}")

    def after_accepted(self, forged_payload: bytes, what: str):
        fmu = self.inst.fmu
        try:
            out = self.inst.output_values()
        except FMICallException:
            out = []  # not readable in the state-machine state restored
        if not all_finite(out):
            self.fail(f"{what}: accepted with a non-finite output")
        try:
            layout = parse_payload(forged_payload)
        except (ValueError, struct.error):
            self.fail(f"{what}: accepted, but the layer's data does not parse")
            return
        params = self.param_values(layout)
        if params != self.base_params:
            ok, why = self.oracle(params)
            if not ok:
                changed = [k for k in params if params[k] != self.base_params[k]]
                self.fail(f"{what}: accepted, but initialisation refuses its parameters {changed}: {why}")
        try:
            t = fmu.getRealStatus(FMI2_LAST_SUCCESSFUL_TIME)
            for _ in range(STEPS_AFTER):
                fmu.doStep(t, H)
                t += H
                if not all_finite(self.inst.output_values()):
                    self.fail(f"{what}: a step after the accepted state left a non-finite output")
                    break
        except FMICallException:
            self.counts["steps_refused"] += 1

    # --- the batch ---------------------------------------------------------

    def random_states(self, seed: int, count: int):
        rng = random.Random(seed)
        for i in range(count):
            kind, forged = forge(rng, self.payload, self.layout)
            outcome = self.try_state(forged, f"{self.case} seed {seed} #{i} ({kind})")
            self.counts["forged"] += 1
            key = {"deserialize": "refused_deserialize", "set": "refused_set"}.get(outcome, "accepted")
            self.counts[key] += 1
            k = self.kinds.setdefault(kind, [0, 0])
            k[0 if outcome != "accepted" else 1] += 1

    def refused_configurations(self):
        """Each parameter at values initialisation refuses, in the store and (reals)
        in the model's part wherever it holds the same value: refused at restore."""
        values = self.layout["values"]
        lo, hi = self.layout["model"]
        for v in self.inst.params:
            kind = "Integer" if v.type == "Enumeration" else v.type
            if kind == "String":
                continue
            base = values[kind][v.valueReference]
            if kind == "Real":
                candidates = [-1.0, 0.0, 1e6, -1e6]
            elif kind == "Integer":
                candidates = [-1, 0, 7, 100000]
            else:
                candidates = [not base]
            for new in candidates:
                if new == base:
                    continue
                params = dict(self.base_params)
                params[v.name] = (v.type, new)
                ok, _ = self.oracle(params)
                if ok:
                    continue
                at = self.layout["offsets"][kind][v.valueReference]
                if kind == "Real":
                    old_bytes, new_bytes = struct.pack("<d", base), struct.pack("<d", new)
                elif kind == "Integer":
                    old_bytes, new_bytes = varint(zigzag32(base)), varint(zigzag32(new))
                else:
                    old_bytes, new_bytes = bytes([base]), bytes([new])
                p = self.payload
                store_forged = p[:at] + new_bytes + p[at + len(old_bytes) :]
                cases = [("in the store", store_forged)]
                if kind == "Real" and old_bytes in p[lo:hi]:
                    model = p[lo:hi].replace(old_bytes, new_bytes)
                    cases.append(("in the model's part", p[:lo] + model + p[hi:]))
                    cases.append(("in both", store_forged[:lo] + model + store_forged[hi:]))
                for where, forged in cases:
                    self.counts["config_cases"] += 1
                    what = f"{self.case}: {v.name} = {new} {where}"
                    if self.try_state(forged, what) == "accepted":
                        self.fail(f"{what}: accepted, but initialisation refuses it")
                    else:
                        self.counts["config_refused"] += 1


def run_batch(job: dict) -> dict:
    started = time.monotonic()
    dirs = job["dirs"]
    mds = {name: read_model_description(d) for name, d in dirs.items()}
    b = Batch(job["case"], dirs, mds)
    if job.get("configurations"):
        b.refused_configurations()
    b.random_states(job["seed"], job["count"])

    return {
        "case": job["case"],
        "counts": b.counts,
        "kinds": b.kinds,
        "failures": b.failures,
        "seconds": time.monotonic() - started,
        "max_rss_mib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        "state_bytes": len(b.good_bytes),
    }


def worker_main(job_json: str) -> int:
    job = json.loads(job_json)
    resource.setrlimit(resource.RLIMIT_AS, (job["limit"], job["limit"]))
    print(json.dumps(run_batch(job)))
    return 0


# ---------------------------------------------------------------------------
# The test
# ---------------------------------------------------------------------------


def extracted(tmp_root: Path) -> dict:
    dirs = {}
    for name in sorted({c[1] for c in CASES}):
        path = FMU_DIR / f"{name}.fmu"
        assert path.is_file(), f"{path} not found (build it with `cargo xtask fmu`)"
        dirs[name] = str(extract(str(path), unzipdir=str(tmp_root / name)))
    return dirs


def run_child(job: dict) -> dict:
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")
    what = f"batch {job['case']} seed {job['seed']}"
    try:
        p = subprocess.run(
            [sys.executable, __file__, "--worker", json.dumps(job)],
            capture_output=True,
            text=True,
            timeout=BATCH_TIMEOUT,
            env=env,
        )
    except subprocess.TimeoutExpired as e:
        raise AssertionError(f"{what} hung (no end after {BATCH_TIMEOUT} s)") from e
    assert p.returncode == 0, f"{what} died (exit {p.returncode}):\n{p.stderr[-2000:]}"
    return json.loads(p.stdout.strip().splitlines()[-1])


def test_forged_states_never_abort_the_host(tmp_path_factory):
    dirs = extracted(tmp_path_factory.mktemp("forged"))
    jobs = []
    for case, _, count, batches in CASES:
        for i in range(batches):
            jobs.append(
                {
                    "case": case,
                    "seed": 1000 * (1 + len(jobs)),
                    "count": count // batches,
                    "configurations": i == 0,
                    "dirs": dirs,
                    "limit": ADDRESS_SPACE_LIMIT,
                }
            )
    started = time.monotonic()
    with ThreadPoolExecutor(max_workers=max(2, os.cpu_count() or 2)) as pool:
        results = list(pool.map(run_child, jobs))
    wall = time.monotonic() - started

    totals: dict = {}
    for r in results:
        t = totals.setdefault(r["case"], {"counts": {}, "kinds": {}, "failures": [], "rss": 0.0})
        for k, v in r["counts"].items():
            t["counts"][k] = t["counts"].get(k, 0) + v
        for k, (refused, accepted) in r["kinds"].items():
            a = t["kinds"].setdefault(k, [0, 0])
            a[0] += refused
            a[1] += accepted
        t["failures"] += r["failures"]
        t["rss"] = max(t["rss"], r["max_rss_mib"])
        t["state_bytes"] = r["state_bytes"]
    lines = [f"forged FMU states, {len(jobs)} batches in {wall:.1f} s, each under a {ADDRESS_SPACE_LIMIT >> 20} MiB address-space limit"]
    for case, t in totals.items():
        c = t["counts"]
        refused = c["refused_deserialize"] + c["refused_set"]
        lines.append(
            f"{case:16s} {c['forged']:5d} forged ({t['state_bytes']} bytes each): refused {refused} "
            f"({c['refused_deserialize']} at fmi2DeSerializeFMUstate, {c['refused_set']} at fmi2SetFMUstate), "
            f"accepted {c['accepted']} ({c['steps_refused']} of them then refused a step); "
            f"refused configurations {c['config_refused']}/{c['config_cases']}; "
            f"largest resident set {t['rss']:.0f} MiB"
        )
        lines.append("    " + ", ".join(f"{k}: {r} refused / {a} accepted" for k, (r, a) in sorted(t["kinds"].items())))
    for fmu in sorted({c[1] for c in CASES}):
        counts = [totals[c[0]]["counts"] for c in CASES if c[1] == fmu]
        forged, accepted = sum(c["forged"] for c in counts), sum(c["accepted"] for c in counts)
        lines.append(f"{fmu}: {forged} forged, {forged - accepted} refused, {accepted} accepted")
    report = "\n".join(lines)
    REPORT.parent.mkdir(parents=True, exist_ok=True)
    REPORT.write_text(report + "\n")
    print(report)

    failures = [f for t in totals.values() for f in t["failures"]]
    assert not failures, "\n".join(failures[:30])
    for case, t in totals.items():
        c = t["counts"]
        # the generator reaches both outcomes, and the configuration cases exist
        assert c["accepted"] > 0 and c["refused_deserialize"] + c["refused_set"] > 0, (case, c)
        assert c["config_cases"] > 0 and c["config_refused"] == c["config_cases"], (case, c)


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--worker":
        sys.exit(worker_main(sys.argv[2]))
    if len(sys.argv) == 3:
        case, count = sys.argv[1], int(sys.argv[2])
        with tempfile.TemporaryDirectory() as tmp:
            job = {"case": case, "seed": 1, "count": count, "configurations": True, "dirs": extracted(Path(tmp))}
            print(json.dumps(run_batch(job), indent=1))
        sys.exit(0)
    print(__doc__)
    sys.exit(2)
