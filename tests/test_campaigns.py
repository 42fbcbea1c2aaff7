"""The campaign runner (`cablerobot.campaign`) on a 2-worker Dask
LocalCluster: a 6-point Pareto campaign of S2 against the scenario itself,
its front, resuming a killed campaign, a task that fails, a worker that
dies, and the reuse of FMU instances across tasks (fmi2Reset) against fresh
instances. test_campaigns_cluster.py runs campaigns on separate scheduler
and worker processes.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from cablerobot.campaign import montecarlo, pareto, runner, worker
from cablerobot.campaign.store import Journal, read_rows
from cablerobot.paths import ROOT
from cablerobot.scenarios import s2_sway as s2

POINTS = 6
METRIC_COLUMNS = ["id", "index", "controller", "sway_scale", "input_scale", "status"] + pareto.METRICS


@pytest.fixture(scope="module")
def files(plant_path, controller_path):
    return worker.local_files()


@pytest.fixture(scope="module")
def digests(files):
    return {r: worker.digest_bytes(b) for r, b in files.items()}


@pytest.fixture(scope="module")
def client(files):
    """One 2-worker LocalCluster for the module, built the way the CLI builds it."""
    c, cluster = runner.start_client(workers=2)
    yield c
    c.close()
    cluster.close()


@pytest.fixture(scope="module")
def campaign6(client, files, digests, tmp_path_factory):
    out = tmp_path_factory.mktemp("pareto6")
    tasks = pareto.tasks(POINTS, digests)
    outcome = runner.run(out, tasks, pareto.COLUMNS, files, client=client, progress=False)
    pareto.report(outcome.rows, out)
    return out, tasks, outcome


def table(rows):
    return [tuple(r[c] for c in METRIC_COLUMNS) for r in rows]


def dominated(p, q):
    """q dominates p."""
    return q[0] <= p[0] and q[1] <= p[1] and q != p


def test_pareto_campaign_reproduces_s2_at_the_paper_weights(campaign6, s2_runs):
    out, tasks, outcome = campaign6
    assert outcome.counts == {"ok": 2 * POINTS}, outcome.line()
    got = pareto.default_energies(outcome.rows)
    for label in s2.CONTROLLERS:
        want = s2.energies(s2_runs[label])  # the scenario itself, fresh instances in this process
        for key in ("E_u", "E_phi"):
            rel = abs(got[label][key] / want[key] - 1.0)
            print(f"\n{label} {key}: campaign {got[label][key]:.6g}, S2 {want[key]:.6g}, relative difference {rel:.1e}")
            assert rel <= 0.01, f"{label}: {key} at the paper's weights is {got[label][key]}, S2 gives {want[key]}"


def test_pareto_front_is_exactly_the_non_dominated_set(campaign6):
    out, tasks, outcome = campaign6
    front = pareto.fronts(outcome.rows)
    assert set(front) == set(s2.CONTROLLERS)
    for label, frows in front.items():
        pts = [(r["E_u"], r["E_phi"]) for r in outcome.rows if r["controller"] == label and r["status"] == "ok"]
        assert len(pts) == POINTS
        fpts = [(r["E_u"], r["E_phi"]) for r in frows]
        want = {p for p in pts if not any(dominated(p, q) for q in pts)}
        for p in fpts:
            assert not any(dominated(p, q) for q in pts), f"{label}: front point {p} is dominated"
        assert want <= set(fpts), f"{label}: non-dominated points missing from the front: {want - set(fpts)}"
        assert [p[0] for p in fpts] == sorted(p[0] for p in fpts)
    written = (out / "front.md").read_text()
    assert written.count("\n| ") == sum(len(f) for f in front.values())
    assert (out / "pareto.png").stat().st_size > 10_000


def cli(*args) -> list[str]:
    return [sys.executable, "-m", "cablerobot.campaign", *map(str, args)]


def results_count(path) -> int:
    """Complete result lines (without the header) of a journal that may be being written."""
    return max(0, path.read_text().count("\n") - 1) if path.exists() else 0


def test_killed_campaign_resumes_with_only_the_rest(client, files, digests, tmp_path):
    """The CLI (its own 2-worker LocalCluster) killed after some results; a
    rerun runs only the missing tasks and gives the table of an uninterrupted
    run."""
    t_end = 12.0  # short co-simulations: the point is the bookkeeping
    tasks = pareto.tasks(POINTS, digests, t_end=t_end)
    ref = runner.run(tmp_path / "uninterrupted", tasks, pareto.COLUMNS, files, client=client, progress=False)
    assert ref.counts == {"ok": len(tasks)}

    out = tmp_path / "killed"
    results = out / "results.csv"
    cmd = cli("pareto", "--points", POINTS, "--t-end", t_end, "--out", out, "--workers", 2, "--no-progress")
    proc = subprocess.Popen(cmd, cwd=ROOT, start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None and results_count(results) < 3:
            time.sleep(0.02)
        assert proc.poll() is None, f"the campaign ended before it was killed:\n{proc.stdout.read().decode()}"
        os.killpg(proc.pid, signal.SIGKILL)  # the client and its LocalCluster, at once
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
    done_before = results_count(results)
    assert 3 <= done_before < len(tasks)

    outcome = runner.run(out, tasks, pareto.COLUMNS, files, client=client, progress=False)
    print(f"\nkilled after {done_before} results; rerun: {outcome.line()}")
    assert outcome.skipped == done_before and outcome.ran == len(tasks) - done_before
    ids = [r["id"] for r in read_rows(results, pareto.COLUMNS)]
    assert len(ids) == len(set(ids)) == len(tasks), "a task ran twice or is missing"
    assert table(outcome.rows) == table(ref.rows)
    pareto.report(outcome.rows, out)
    pareto.report(ref.rows, tmp_path / "uninterrupted")
    assert (out / "front.md").read_text() == (tmp_path / "uninterrupted" / "front.md").read_text()


def test_failed_task_is_recorded_with_the_fmu_message(client, files, digests, tmp_path):
    """An input weight of 0 is refused by the controller; the campaign goes on."""
    tasks = pareto.tasks(1, digests, extra=[(1.0, 0.0)], t_end=6.0)
    outcome = runner.run(tmp_path, tasks, pareto.COLUMNS, files, client=client, progress=False)
    assert outcome.counts == {"ok": 2, "failed": 2}, outcome.line()
    for r in outcome.rows:
        if r["input_scale"] == 0.0:
            assert r["status"] == "failed"
            assert "R_LQR" in r["message"] and "fmi2SetReal" in r["message"], r["message"]
        else:
            assert r["status"] == "ok" and np.isfinite(r["E_u"]) and r["E_u"] > 0
    assert all(r["input_scale"] != 0.0 for f in pareto.fronts(outcome.rows).values() for r in f)
    again = runner.run(tmp_path, tasks, pareto.COLUMNS, files, client=client, progress=False)
    assert again.ran == 0 and again.skipped == len(tasks)  # a failure is a result, not retried by a rerun


def test_dead_worker_is_replaced_and_its_task_retried(client, files, digests, tmp_path):
    run_task = worker.run_task
    marker = tmp_path / "died"

    def die_once(task: dict) -> dict:
        """Kill the worker process the first time (marker file absent), then run the task
        (a local function: Dask pickles it by value, the workers need no module of the tests)."""
        if not marker.exists():
            marker.write_text(str(os.getpid()))
            os._exit(17)
        return run_task(task)

    task = pareto.tasks(1, digests, t_end=6.0, controllers=["DAE-based"])[0]
    before = set(client.scheduler_info()["workers"])
    outcome = runner.run(tmp_path / "out", [task], pareto.COLUMNS, files, client=client, progress=False, task_fn=die_once)
    assert (tmp_path / "died").exists(), "the task never ran"
    assert outcome.counts == {"ok": 1}, f"{outcome.line()}: {outcome.rows}"
    dead_pid = (tmp_path / "died").read_text()
    assert not outcome.rows[0]["worker"].endswith(f":{dead_pid}"), "the result came from the process that died"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:  # the nanny starts a new worker in place of the dead one
        now = set(client.scheduler_info()["workers"])
        if len(now) == 2 and now != before:
            break
        time.sleep(0.1)
    assert len(now) == 2 and now != before, f"workers before {before}, now {now}"


def test_reused_instances_match_fresh_ones_bit_for_bit(files):
    """fmi2Reset between tasks leaves nothing of the previous task behind:
    S2 (synchronous-cables variant, manual inputs, hold_at_on) and S3 (full
    model, model errors, another noise seed) after each other on the same
    instances equal each on fresh instances."""
    digests = worker.add_files(files)
    a = pareto.task(0, "ODE-based", 2.0, 0.5, digests, t_end=6.5)
    mc_run = {"run": 7, "noise_seed": 11, "m_p_factor": 1.15, "I_p_factor": 0.85, "k_w_factor": 1.1}
    base = montecarlo.plant_values(montecarlo.s3.definition(2)["plant_params"])
    b = montecarlo.task(mc_run, 2, "LTV", digests, base, t_end=3.0)

    def fresh(task):
        worker.free_instances()
        r, _ = worker.simulate(task)
        worker.free_instances()
        return r

    want = {"a": fresh(a), "b": fresh(b)}
    assert worker.REUSE == "reset"
    try:
        for order in (("a", "b"), ("b", "a")):
            worker.free_instances()
            for name in order:
                r, _ = worker.simulate(a if name == "a" else b)
                for key, x in want[name].items():
                    assert np.array_equal(r[key], x), f"{'-'.join(order)}: {key} of {name} differs from a fresh instance"
    finally:
        worker.free_instances()


def test_journal_drops_a_torn_last_line(tmp_path):
    path = tmp_path / "results.csv"
    cols = ["id", "status", "x"]
    j = Journal(path, cols)
    j.append({"id": "t-1", "status": "ok", "x": 0.1})
    j.close()
    with open(path, "a") as f:
        f.write("t-2,ok,0.2")  # killed before the newline
    assert [r["id"] for r in read_rows(path, cols)] == ["t-1"]  # a reader while a run writes
    j = Journal(path, cols)
    assert [r["id"] for r in j.rows] == ["t-1"] and j.rows[0]["x"] == 0.1
    j.append({"id": "t-3", "status": "failed", "x": float("nan")})
    j.close()
    lines = path.read_text().splitlines()
    assert lines == ["id,status,x", "t-1,ok,0.1", "t-3,failed,nan"]


def test_monte_carlo_modes_follow_the_controller_model_description(files):
    """Modes come from the controller's `controller` parameter: an Integer
    range today, an Enumeration (maybe with item 5, online LQR) later."""
    from types import SimpleNamespace as NS

    def md(var):
        return NS(modelVariables=[NS(name="m_p"), var])

    integer = NS(name="controller", type="Integer", min="0", max="4", declaredType=None)
    modes = montecarlo.available_modes(md(integer))
    assert sorted(modes) == [0, 1, 2, 3, 4] and montecarlo.default_modes(modes) == [1, 2]
    items = [NS(name=n, value=str(v), description=None) for v, n in enumerate(["ff", "lti", "ltv", "descriptor", "ode", "online"])]
    enum = NS(name="controller", type="Enumeration", min=None, max=None, declaredType=NS(items=items))
    modes = montecarlo.available_modes(md(enum))
    assert montecarlo.default_modes(modes) == [1, 2, 5]
    assert modes[1] == "LTI" and modes[2] == "LTV" and modes[5] == "online"  # S3's labels where it has them
    real = montecarlo.available_modes()  # the controller FMU as built
    assert {1, 2} <= set(real) and montecarlo.default_modes(real)[:2] == [1, 2]
