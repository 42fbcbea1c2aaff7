"""Runs a campaign's tasks on Dask and writes each result as it arrives.

A task is a dict: `id` (a digest of everything that defines the
co-simulation: parameters, events, end time, step and the FMUs' contents),
`kind`, `index` (its place in the campaign's design), `params` (the few
numbers the campaign varies, written into the journal) and `cosim` (the
arguments of `cosim.couple`). A rerun into the same folder skips every id
the journal already holds as "ok" or "failed"; a task whose worker died
twice (`KilledWorker`), that raised unexpectedly, or that had no result
when the campaign stalled is written as "lost" and runs again next time.

Without a scheduler address, a `LocalCluster` with one single-threaded
worker process per core. A worker that dies is restarted by its nanny and
the scheduler gives its task to another worker once (`allowed_failures=1`);
against a running scheduler that number is the scheduler's own setting
(`distributed.scheduler.allowed-failures`).

What the workers need reaches them through Dask's own plugins, registered
on the scheduler, which hands them to every worker that joins later or
replaces a dead one, before it takes a task. Unpickling them needs nothing
of this package: a worker that starts without it gets it first
(`UploadFile` of the package as a zip, for a scheduler given by address;
`SchedulerUploadFile` for the scheduler), then the FMU files (`UploadFile`
into its local directory). Each plugin is named after the digest of what it
carries, so a second campaign with the same code and FMUs registers
nothing. A worker that refuses a plugin is reported, not waited for;
neither is a cluster that stops returning results (`stall_timeout`).
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import sys
import tempfile
import threading
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path

from cablerobot.campaign import code, worker
from cablerobot.campaign.store import Journal
from cablerobot.fmu import H

COMMON_COLUMNS = ["id", "index", "status"]
TRAILING_COLUMNS = ["warnings", "seconds", "cpu_seconds", "worker", "message"]

REGISTER_TIMEOUT = 120.0  # s a plugin registration may take before the workers that did not answer are reported
STALL_TIMEOUT = 600.0  # s without any result before the remaining tasks are written as lost


def make_task(kind: str, index: int, params: dict, cosim: dict, digests: dict) -> dict:
    cosim = {"h": H, **cosim}
    ident = json.dumps({"kind": kind, "params": params, "cosim": cosim, "fmus": digests}, sort_keys=True, default=str)
    return {
        "id": f"{kind[:2]}-{hashlib.sha256(ident.encode()).hexdigest()[:12]}",
        "kind": kind,
        "index": index,
        "params": params,
        "cosim": cosim,
        "fmus": dict(digests),
    }


def start_client(scheduler: str | None = None, workers: int | None = None):
    """(client, cluster or None): a LocalCluster of `workers` processes, or the scheduler at `scheduler`."""
    from distributed import Client, LocalCluster

    cluster = None
    if scheduler is None:
        cluster = LocalCluster(
            n_workers=workers or os.cpu_count() or 1,
            threads_per_worker=1,  # an FMU instance is not shared between threads; one co-simulation per core
            processes=True,
            dashboard_address=None,
            silence_logs=logging.ERROR,
            scheduler_kwargs={"allowed_failures": 1},  # a task is retried once after its worker died
        )
        client = Client(cluster)
    else:
        client = Client(scheduler)
    return client, cluster


def _register(client, plugin, name: str, timeout: float) -> list[str]:
    """Register `plugin` as `name` (nothing happens if the scheduler has it);
    returns what went wrong, one line per worker, without waiting beyond
    `timeout` for workers that do not answer."""
    outcome: dict = {}
    plugin.idempotent = True  # the name says what it carries: registered once, not again

    def call():
        try:
            outcome["ok"] = client.register_plugin(plugin, name=name)
        except Exception as e:  # e.g. a worker's setup failed: the client raises the first error
            outcome["error"] = e

    t = threading.Thread(target=call, name=f"register {name}", daemon=True)
    t.start()
    t.join(timeout)
    if t.is_alive():
        return [f"plugin {name}: not confirmed by every worker within {timeout:.0f} s; going on without waiting"]
    if "error" in outcome:
        e = outcome["error"]
        return [f"plugin {name}: not registered on every worker: {type(e).__name__}: {e}"]
    return []


def ship(client, files: dict[str, bytes], *, upload_code: bool, timeout: float = REGISTER_TIMEOUT) -> list[str]:
    """Register what the workers need on the cluster of `client`: this package
    (if `upload_code`) and the FMU files. Returns the problems to report."""
    from distributed.diagnostics.plugin import SchedulerUploadFile, UploadFile

    problems = []
    with tempfile.TemporaryDirectory(prefix="cablerobot-ship-") as tmp:
        if upload_code:
            zip_path = code.archive(tmp)
            name = zip_path.stem
            problems += _register(client, SchedulerUploadFile(str(zip_path)), name, timeout)  # the scheduler unpickles task graphs
            problems += _register(client, UploadFile(str(zip_path)), name, timeout)
        for data in files.values():
            d = worker.digest_bytes(data)
            path = Path(tmp) / worker.file_name(d)
            path.write_bytes(data)
            problems += _register(client, UploadFile(str(path), load=False), path.stem, timeout)
    return problems


@dataclass
class Outcome:
    total: int = 0
    skipped: int = 0
    ran: int = 0
    counts: dict = field(default_factory=dict)
    seconds: float = 0.0  # from the first submission to the last result
    cpu_seconds: float = 0.0  # the workers' CPU time summed over the tasks run
    rows: list = field(default_factory=list)  # the finished row of each current task, in design order
    problems: list = field(default_factory=list)  # what was reported about the cluster

    @property
    def rate(self) -> float:
        return self.ran / self.seconds if self.seconds > 0 else float("nan")

    def line(self) -> str:
        c = ", ".join(f"{n} {k}" for k, n in sorted(self.counts.items()))
        s = f"{self.total} tasks: {self.skipped} already done, {self.ran} run ({c or 'none'})"
        if self.ran:
            s += f" in {self.seconds:.1f} s, {self.rate:.2f} co-simulations/s"
            s += f" (worker CPU {self.cpu_seconds / self.ran:.2f} s per co-simulation)"
        return s


def run(
    out: Path,
    tasks: list[dict],
    columns: list[str],
    files: dict[str, bytes],
    *,
    scheduler: str | None = None,
    workers: int | None = None,
    client=None,
    upload_code: bool | None = None,
    progress: bool = True,
    retry_failed: bool = False,
    task_fn=None,
    meta: dict | None = None,
    stall_timeout: float = STALL_TIMEOUT,
    register_timeout: float = REGISTER_TIMEOUT,
) -> Outcome:
    """Run the tasks not yet in `out`/results.csv, appending each row as it completes.

    `client`: an existing Dask client (then `scheduler`/`workers` are unused
    and it stays open). `upload_code`: send this package to the cluster
    (default: for a scheduler given by address, not for a LocalCluster,
    whose workers import it from this installation; never for a scheduler
    in this process, which would import the zip over this process's
    modules). `task_fn` (default
    `worker.run_task`) is pickled by reference if importable, by value
    otherwise.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    journal = Journal(out / "results.csv", columns)
    try:
        if meta is not None:
            (out / "campaign.json").write_text(json.dumps(meta, indent=1, sort_keys=True, default=str) + "\n")
        done = journal.finished()
        if retry_failed:
            done = {k: r for k, r in done.items() if r["status"] == "ok"}
        todo = [t for t in tasks if t["id"] not in done]
        outcome = Outcome(total=len(tasks), skipped=len(tasks) - len(todo))
        if todo:
            if upload_code is None:
                upload_code = scheduler is not None
            own = client is None
            cluster = None
            if own:
                client, cluster = start_client(scheduler, workers)
            try:
                _submit_all(journal, todo, files, outcome, client, upload_code, progress, task_fn or worker.run_task,
                            stall_timeout, register_timeout)  # fmt: skip
            finally:
                if own:
                    client.close()
                    if cluster is not None:
                        cluster.close()
        finished = journal.finished()
        outcome.rows = [finished[t["id"]] for t in tasks if t["id"] in finished]
        return outcome
    finally:
        journal.close()


def _report(outcome: Outcome, line: str) -> None:
    outcome.problems.append(line)
    print(f"campaign: {line}", file=sys.stderr, flush=True)


def _lost(t: dict, message: str) -> dict:
    return {"id": t["id"], "index": t["index"], **t["params"], "status": "lost", "message": message}


def _submit_all(journal, todo, files, outcome, client, upload_code, progress, task_fn, stall_timeout, register_timeout) -> None:
    from distributed import as_completed

    for p in ship(client, files, upload_code=upload_code, timeout=register_timeout):
        _report(outcome, p)
    the_code = code.digest()
    token = uuid.uuid4().hex[:8]
    todo = [{**t, "code": the_code} for t in todo]
    t0 = time.perf_counter()
    futures = [client.submit(task_fn, t, key=f"cosim-{t['id']}-{token}", retries=1, pure=False) for t in todo]
    by_key = {f.key: t for f, t in zip(futures, todo)}
    pending = set(by_key)
    bar = _progress(len(todo), todo[0]["kind"], progress)
    ac = as_completed(futures)
    last = time.monotonic()
    try:
        while pending:
            batch = ac.next_batch(block=False)
            if not batch:
                if time.monotonic() - last > stall_timeout:
                    n = len(client.scheduler_info(n_workers=-1).get("workers", {}))
                    _report(outcome, f"no result for {stall_timeout:.0f} s with {n} worker(s): {len(pending)} task(s) written as lost")
                    for key in sorted(pending, key=lambda k: by_key[k]["index"]):
                        _record(journal, outcome, bar, _lost(by_key[key], f"no result within {stall_timeout:.0f} s (cluster stalled)"))
                    break
                time.sleep(0.05)
                continue
            last = time.monotonic()
            for fut in batch:
                t = by_key[fut.key]
                try:
                    row = fut.result()
                except Exception as e:  # KilledWorker after two deaths, or a worker that cannot run it: rerun retries
                    row = _lost(t, f"{type(e).__name__}: {e}")
                _record(journal, outcome, bar, row)
                pending.discard(fut.key)
                fut.release()
    finally:
        if bar is not None:
            bar.close()
        for f in futures:
            if not f.done():
                f.cancel()
    outcome.seconds = time.perf_counter() - t0


def _record(journal, outcome: Outcome, bar, row: dict) -> None:
    journal.append(row)
    outcome.ran += 1
    outcome.cpu_seconds += row.get("cpu_seconds") or 0.0
    outcome.counts[row["status"]] = outcome.counts.get(row["status"], 0) + 1
    if bar is not None:
        bar.update(1)
        bar.set_postfix_str(", ".join(f"{n} {k}" for k, n in sorted(outcome.counts.items())), refresh=False)


def _progress(total: int, desc: str, enabled: bool):
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="co-sim", file=sys.stderr, smoothing=0.05, mininterval=0.5)
