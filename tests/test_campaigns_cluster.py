"""Campaigns on a cluster that changes while they run: a `dask scheduler`
and `dask worker` processes of their own on the loopback address, in a
Python environment that has the pinned packages but not this repository's
package (as a cluster's machines would), so everything a worker needs has
to come from the client.

- a worker killed in mid-campaign, restarted by its nanny: the new process
  gets the package and the FMUs and runs tasks; the killed task runs again;
- a worker added in mid-campaign gets them too and runs tasks;
- a worker that joins between two campaigns (the second from a new client,
  the way the command line makes one) runs the second campaign alone, and a
  rerun of the first skips every task;
- a cluster without workers: the campaign writes its tasks as lost within
  the stall timeout instead of waiting, and a rerun on a worker runs them.

Tasks wait at a gate (a file the test creates) until the cluster has
changed, so that the change happens while tasks are in flight; the gate is a
local function, which Dask pickles by value.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import sysconfig
import threading
import time
from pathlib import Path

import pytest

from cablerobot.campaign import pareto, runner, worker
from cablerobot.campaign.store import read_rows
from cablerobot.paths import ROOT

LIMIT = 120.0  # s: every campaign here must end within this (they take seconds)
T_END = 3.0  # s of simulated time per co-simulation: the point is the bookkeeping


# ---------------------------------------------------------------------------
# The cluster: a Python without this package, a scheduler, workers
# ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def bare_python(tmp_path_factory) -> str:
    """A venv whose only packages are this venv's site-packages as a plain
    path entry: the pinned packages import, but the editable install of
    `cablerobot` (a .pth file there) is not processed."""
    venv = tmp_path_factory.mktemp("bare-venv")
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    python = venv / "bin" / "python"
    purelib = subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                             check=True, capture_output=True, text=True).stdout.strip()  # fmt: skip
    Path(purelib, "pinned-packages.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    probe = "import fmpy, numpy, distributed\ntry:\n import cablerobot\nexcept ModuleNotFoundError:\n print('bare')"
    out = subprocess.run([str(python), "-c", probe], cwd=venv, check=True, capture_output=True, text=True).stdout
    assert out.strip() == "bare", "the workers' Python must not have this package"
    return str(python)


def _env() -> dict:
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES"] = "1"  # as the README asks of a cluster
    return env


class Cluster:
    def __init__(self, python: str, folder: Path):
        self.python, self.folder = python, folder
        self.procs: list[subprocess.Popen] = []
        self.address = ""

    def _start(self, *args, log: str) -> subprocess.Popen:
        out = open(self.folder / log, "ab")
        p = subprocess.Popen([self.python, "-m", "dask", *args], cwd=self.folder, env=_env(),
                             start_new_session=True, stdout=out, stderr=subprocess.STDOUT)  # fmt: skip
        self.procs.append(p)
        return p

    def start_scheduler(self) -> str:
        info = self.folder / "scheduler.json"
        self._start("scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard", "--scheduler-file", str(info),
                    log="scheduler.log")  # fmt: skip
        deadline = time.monotonic() + 60
        while not info.exists() and time.monotonic() < deadline:
            time.sleep(0.05)
        time.sleep(0.1)  # written in one go, but give it the moment
        self.address = json.loads(info.read_text())["address"]
        return self.address

    def start_worker(self, name: str) -> subprocess.Popen:
        """One nanny with one single-threaded worker process."""
        return self._start("worker", self.address, "--nworkers", "1", "--nthreads", "1", "--no-dashboard",
                           "--host", "127.0.0.1", "--name", name, log=f"worker-{name}.log")  # fmt: skip

    def log(self, name: str) -> str:
        path = self.folder / name
        return path.read_text(errors="replace") if path.exists() else ""

    def stop(self, p: subprocess.Popen) -> None:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGTERM)
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait(timeout=20)

    def stop_workers(self) -> None:
        for p in self.procs[1:]:
            self.stop(p)

    def stop_all(self) -> None:
        for p in reversed(self.procs):
            self.stop(p)


def workers(client) -> dict[str, dict]:
    """address -> the scheduler's information (name, ...) on the workers connected now."""
    return dict(client.scheduler_info(n_workers=-1)["workers"])


def worker_pids(client) -> dict[str, int]:
    """address -> process id of the workers connected now."""
    return client.run(os.getpid)


def wait_for(condition, what: str, timeout: float = 60.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = condition()
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError(f"timed out after {timeout} s waiting for {what}")


@pytest.fixture(scope="module")
def cluster(bare_python, tmp_path_factory):
    c = Cluster(bare_python, tmp_path_factory.mktemp("cluster"))
    c.start_scheduler()
    yield c
    c.stop_all()


@pytest.fixture
def client(cluster):
    from distributed import Client

    with Client(cluster.address, timeout=60) as c:
        yield c
        cluster.stop_workers()  # the next test starts with a scheduler without workers
        wait_for(lambda: not workers(c), "the workers to leave")


@pytest.fixture(scope="module")
def files(plant_path, controller_path):
    return worker.local_files()


@pytest.fixture(scope="module")
def digests(files):
    return {r: worker.digest_bytes(b) for r, b in files.items()}


def gated(gate: Path):
    """The campaign's task function, waiting until `gate` exists (at most a minute)."""
    run_task = worker.run_task

    def task_fn(task: dict) -> dict:
        deadline = time.monotonic() + 60.0
        while not gate.exists() and time.monotonic() < deadline:
            time.sleep(0.02)
        return run_task(task)

    return task_fn


class Background:
    """`runner.run` in a thread, with its outcome or its exception."""

    def __init__(self, **kw):
        self.result = None
        self.error = None
        self.started = time.monotonic()
        self.thread = threading.Thread(target=self._run, kwargs=kw, daemon=True)
        self.thread.start()

    def _run(self, **kw):
        try:
            self.result = runner.run(**kw)
        except BaseException as e:  # reported by join()
            self.error = e

    def join(self, timeout: float = LIMIT):
        self.thread.join(timeout)
        assert not self.thread.is_alive(), f"the campaign did not end within {timeout} s"
        if self.error is not None:
            raise self.error
        return self.result, time.monotonic() - self.started


def in_flight(client) -> int:
    return sum(len(v) for v in client.processing().values())


def pids(rows) -> set[int]:
    return {int(r["worker"].rsplit(":", 1)[1]) for r in rows if r.get("worker")}


# ---------------------------------------------------------------------------
# The tests
# ---------------------------------------------------------------------------


def test_worker_killed_mid_campaign_is_restarted_by_its_nanny(cluster, client, files, digests, tmp_path):
    cluster.start_worker("k1")
    cluster.start_worker("k2")
    wait_for(lambda: len(workers(client)) == 2, "two workers")
    tasks = pareto.tasks(4, digests, t_end=T_END)  # 8 co-simulations
    gate = tmp_path / "gate"
    t0 = time.monotonic()
    run = Background(out=tmp_path / "out", tasks=tasks, columns=pareto.COLUMNS, files=files, client=client,
                     upload_code=True, progress=False, task_fn=gated(gate))  # fmt: skip
    wait_for(lambda: in_flight(client) >= 2, "a task in flight on each worker")
    victim, name = next((a, i["name"]) for a, i in workers(client).items())
    dead_pid = worker_pids(client)[victim]
    os.kill(dead_pid, signal.SIGKILL)  # the worker process, not its nanny
    killed_at = time.monotonic()
    replaced = wait_for(lambda: [a for a, i in workers(client).items() if i["name"] == name and a != victim],
                        "the nanny to restart the killed worker")  # fmt: skip
    restarted_in = time.monotonic() - killed_at
    new_pid = worker_pids(client)[replaced[0]]
    gate.touch()
    outcome, took = run.join()
    print(f"\nkilled {victim} (pid {dead_pid}); restarted as pid {new_pid} in {restarted_in:.1f} s; "
          f"campaign {took:.1f} s in all ({time.monotonic() - t0:.1f} s with the cluster's start): {outcome.line()}")
    assert outcome.counts == {"ok": len(tasks)}, f"{outcome.line()}: {[r['message'] for r in outcome.rows]}"
    assert outcome.problems == [], outcome.problems
    ran_on = pids(outcome.rows)
    assert dead_pid not in ran_on, "a result came from the killed process"
    assert new_pid in ran_on, f"the restarted worker (pid {new_pid}) ran no task; results from {ran_on}"
    assert "ModuleNotFoundError" not in cluster.log("worker-k1.log") + cluster.log("worker-k2.log")


def test_worker_added_mid_campaign_gets_code_and_fmus(cluster, client, files, digests, tmp_path):
    cluster.start_worker("a1")
    wait_for(lambda: len(workers(client)) == 1, "one worker")
    tasks = pareto.tasks(4, digests, t_end=T_END)
    gate = tmp_path / "gate"
    run = Background(out=tmp_path / "out", tasks=tasks, columns=pareto.COLUMNS, files=files, client=client,
                     upload_code=True, progress=False, task_fn=gated(gate))  # fmt: skip
    wait_for(lambda: in_flight(client) >= 1, "a task in flight")
    before = set(workers(client))
    added_at = time.monotonic()
    cluster.start_worker("a2")
    new = wait_for(lambda: set(workers(client)) - before, "the added worker")
    joined_in = time.monotonic() - added_at
    new_pid = worker_pids(client)[next(iter(new))]
    gate.touch()
    outcome, took = run.join()
    print(f"\nadded a worker mid-campaign: registered in {joined_in:.1f} s; campaign {took:.1f} s: {outcome.line()}")
    assert outcome.counts == {"ok": len(tasks)}, f"{outcome.line()}: {[r['message'] for r in outcome.rows]}"
    assert outcome.problems == [], outcome.problems
    assert new_pid in pids(outcome.rows), "the worker added mid-campaign ran no task"
    assert "ModuleNotFoundError" not in cluster.log("worker-a2.log")


def cli(*args) -> list[str]:
    return [sys.executable, "-m", "cablerobot.campaign", *map(str, args)]


def test_worker_joining_between_campaigns_runs_the_next(cluster, client, files, digests, tmp_path):
    """Two campaigns from the command line (each its own client, as a user
    runs them); between them a worker joins and the first one leaves. The
    first campaign's results equal those computed in this process bit for
    bit; its rerun skips every task."""
    first = cluster.start_worker("b1")
    wait_for(lambda: len(workers(client)) == 1, "the first worker")
    one = tmp_path / "one"
    cmd1 = cli("pareto", "--points", 1, "--t-end", 6.0, "--out", one, "--scheduler", cluster.address, "--no-progress")
    t0 = time.monotonic()
    run = subprocess.run(cmd1, cwd=ROOT, capture_output=True, text=True, timeout=LIMIT)
    took1 = time.monotonic() - t0
    assert run.returncode == 0, run.stdout + run.stderr
    rows1 = read_rows(one / "results.csv", pareto.COLUMNS)
    assert [r["status"] for r in rows1] == ["ok", "ok"], rows1

    worker.add_files(files)
    local = {t["id"]: worker.run_task(t) for t in pareto.tasks(1, digests, t_end=6.0)}
    worker.free_instances()
    for r in rows1:
        assert r["E_u"] == local[r["id"]]["E_u"] and r["E_phi"] == local[r["id"]]["E_phi"]

    before = set(workers(client))
    cluster.start_worker("b2")
    new = wait_for(lambda: set(workers(client)) - before, "the joining worker")
    new_pid = worker_pids(client)[next(iter(new))]
    cluster.stop(first)  # its nanny and worker leave
    wait_for(lambda: set(workers(client)) == new, "the first worker to leave")

    two = tmp_path / "two"
    cmd2 = cli("pareto", "--points", 2, "--t-end", 4.0, "--out", two, "--scheduler", cluster.address, "--no-progress")
    t0 = time.monotonic()
    run = subprocess.run(cmd2, cwd=ROOT, capture_output=True, text=True, timeout=LIMIT)
    took2 = time.monotonic() - t0
    assert run.returncode == 0, run.stdout + run.stderr
    rows2 = read_rows(two / "results.csv", pareto.COLUMNS)
    assert [r["status"] for r in rows2] == ["ok"] * 4, rows2
    assert pids(rows2) == {new_pid}, f"the second campaign ran on {pids(rows2)}, the joined worker is {new_pid}"

    again = runner.run(one, pareto.tasks(1, digests, t_end=6.0), pareto.COLUMNS, files, client=client, progress=False)
    assert again.skipped == 2 and again.ran == 0, again.line()
    print(f"\nfirst campaign {took1:.1f} s, the second on the worker that joined {took2:.1f} s "
          "(each with the command's start); the rerun of the first skips both tasks")
    assert "ModuleNotFoundError" not in cluster.log("worker-b2.log")


def test_campaign_without_workers_writes_lost_tasks_and_a_rerun_runs_them(cluster, client, files, digests, tmp_path):
    assert workers(client) == {}, "the previous test left workers"
    tasks = pareto.tasks(1, digests, t_end=T_END)
    out = tmp_path / "out"
    t0 = time.monotonic()
    outcome = runner.run(out, tasks, pareto.COLUMNS, files, client=client, upload_code=True, progress=False,
                         stall_timeout=3.0)  # fmt: skip
    took = time.monotonic() - t0
    assert outcome.counts == {"lost": len(tasks)}, outcome.line()
    assert any("no result for 3 s with 0 worker(s)" in p for p in outcome.problems), outcome.problems
    assert took < 30.0, f"the stalled campaign took {took:.1f} s to give up"
    cluster.start_worker("c1")
    wait_for(lambda: len(workers(client)) == 1, "a worker")
    t1 = time.monotonic()
    again = runner.run(out, tasks, pareto.COLUMNS, files, client=client, upload_code=True, progress=False)
    print(f"\nno workers: {len(tasks)} tasks written as lost after {took:.1f} s; with a worker the rerun ran them in "
          f"{time.monotonic() - t1:.1f} s: {again.line()}")
    assert again.skipped == 0 and again.counts == {"ok": len(tasks)}, again.line()
