"""Runs a campaign's tasks on Dask and writes each result as it arrives.

A task is a dict: `id` (a digest of everything that defines the
co-simulation: parameters, events, end time, step and the FMUs' contents),
`kind`, `index` (its place in the campaign's design), `params` (the few
numbers the campaign varies, written into the journal) and `cosim` (the
arguments of `fmus.couple`). A rerun into the same folder skips every id the
journal already holds as "ok" or "failed"; a task whose worker died twice
(`KilledWorker`) or that raised unexpectedly is written as "lost" and runs
again next time.

Without a scheduler address, a `LocalCluster` with one single-threaded
worker process per core. A worker that dies is restarted by its nanny and
the scheduler gives its task to another worker once (`allowed_failures=1`);
against a running scheduler that number is the scheduler's own setting
(`distributed.scheduler.allowed-failures`). The FMUs go to the workers as a
worker plugin (`worker.FmuFiles`), and, for a scheduler given by address, this
package and the scenario modules as an uploaded zip, so a worker needs only
Python with the pinned packages.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import sys
import tempfile
import time
import uuid
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import fmus
from campaign import worker
from campaign.store import Journal

SCENARIOS = Path(fmus.__file__).resolve().parent

COMMON_COLUMNS = ["id", "index", "status"]
TRAILING_COLUMNS = ["warnings", "seconds", "cpu_seconds", "worker", "message"]


def make_task(kind: str, index: int, params: dict, cosim: dict, digests: dict) -> dict:
    cosim = {"h": fmus.H, **cosim}
    ident = json.dumps({"kind": kind, "params": params, "cosim": cosim, "fmus": digests}, sort_keys=True, default=str)
    return {
        "id": f"{kind[:2]}-{hashlib.sha256(ident.encode()).hexdigest()[:12]}",
        "kind": kind,
        "index": index,
        "params": params,
        "cosim": cosim,
        "fmus": dict(digests),
    }


def code_archive(directory: str) -> str:
    """A zip of this package and the scenario modules it imports, for `Client.upload_file`."""
    path = os.path.join(directory, "cable_robot_campaign.zip")
    with zipfile.ZipFile(path, "w") as z:
        for f in sorted(SCENARIOS.glob("*.py")):  # all of them: the scenarios may import each other
            z.write(f, f.name)
        for f in sorted((SCENARIOS / "campaign").glob("*.py")):
            z.write(f, f"campaign/{f.name}")
    return path


def start_client(scheduler: str | None = None, workers: int | None = None, upload: bool | None = None):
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
    if upload if upload is not None else scheduler is not None:
        upload_code(client)
    return client, cluster


def upload_code(client) -> None:
    """Send this package and the scenario modules to the scheduler (it unpickles
    the task graph) and to every worker, also to later ones. Not for a
    scheduler in this process (a LocalCluster): it would reload this
    process's modules from the zip."""
    with tempfile.TemporaryDirectory() as tmp:
        client.upload_file(code_archive(tmp))


@dataclass
class Outcome:
    total: int = 0
    skipped: int = 0
    ran: int = 0
    counts: dict = field(default_factory=dict)
    seconds: float = 0.0  # from the first submission to the last result
    cpu_seconds: float = 0.0  # the workers' CPU time summed over the tasks run
    rows: list = field(default_factory=list)  # the finished row of each current task, in design order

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
    progress: bool = True,
    retry_failed: bool = False,
    task_fn=None,
    meta: dict | None = None,
) -> Outcome:
    """Run the tasks not yet in `out`/results.csv, appending each row as it completes.

    `client`: an existing Dask client (then `scheduler`/`workers` are unused
    and it stays open). `task_fn` (default `worker.run_task`) must be
    importable on the workers.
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
            _submit_all(journal, todo, files, outcome, scheduler, workers, client, progress, task_fn or worker.run_task)
        finished = journal.finished()
        outcome.rows = [finished[t["id"]] for t in tasks if t["id"] in finished]
        return outcome
    finally:
        journal.close()


def _submit_all(journal, todo, files, outcome, scheduler, workers, client, progress, task_fn) -> None:
    from distributed import as_completed

    own = client is None
    cluster = None
    if own:
        client, cluster = start_client(scheduler, workers)
    futures = []
    try:
        plugin = worker.FmuFiles(files)
        client.register_plugin(plugin, name=plugin.name)
        token = uuid.uuid4().hex[:8]
        t0 = time.perf_counter()
        futures = [
            client.submit(task_fn, t, key=f"cosim-{t['id']}-{token}", retries=1, pure=False) for t in todo
        ]
        by_key = {f.key: t for f, t in zip(futures, todo)}
        bar = _progress(len(todo), todo[0]["kind"], progress)
        try:
            for fut in as_completed(futures):
                t = by_key[fut.key]
                try:
                    row = fut.result()
                except Exception as e:  # KilledWorker after two deaths, or a bug: rerun retries it
                    row = {"id": t["id"], "index": t["index"], **t["params"], "status": "lost"}
                    row["message"] = f"{type(e).__name__}: {e}"
                journal.append(row)
                outcome.ran += 1
                outcome.cpu_seconds += row.get("cpu_seconds") or 0.0
                outcome.counts[row["status"]] = outcome.counts.get(row["status"], 0) + 1
                fut.release()
                if bar is not None:
                    bar.update(1)
                    bar.set_postfix_str(", ".join(f"{n} {k}" for k, n in sorted(outcome.counts.items())), refresh=False)
        finally:
            if bar is not None:
                bar.close()
        outcome.seconds = time.perf_counter() - t0
    finally:
        for f in futures:
            if not f.done():
                f.cancel()
        if own:
            client.close()
            if cluster is not None:
                cluster.close()


def _progress(total: int, desc: str, enabled: bool):
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="co-sim", file=sys.stderr, smoothing=0.05, mininterval=0.5)
