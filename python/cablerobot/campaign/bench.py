"""Measurements behind the README's campaign numbers.

`reuse`: what it costs per task to get a plant and a controller instance
back to their start values and initialised: fmi2Reset on the reused
instances, fmi2FreeInstance + fmi2Instantiate on the loaded library, a new
instance from the extracted folder (the library loaded again), and
extracting the .fmu again for every task (what the workers avoid).

`throughput`: co-simulations per second of a small Pareto campaign on a
LocalCluster of 1, 2, ... single-threaded workers, from the first
submission to the last result (cluster start-up reported apart), and the
same tasks one after another in this process without Dask.
"""

from __future__ import annotations

import shutil
import statistics
import tempfile
import time

from cablerobot.campaign import pareto, runner, worker
from cablerobot.fmu import Fmu
from cablerobot.paths import CONTROLLER, PLANT


def _initialize(plant: Fmu, ctrl: Fmu, task: dict) -> None:
    plant.initialize(task["cosim"]["plant_params"])
    ctrl.initialize(task["cosim"]["controller_params"])


def reuse(repeat: int = 20) -> dict:
    files = worker.local_files()
    digests = worker.add_files(files)
    task = pareto.tasks(1, digests, controllers=["DAE-based"])[0]
    times: dict[str, list[float]] = {}

    def timed(label, fn):
        ts = []
        for _ in range(repeat):
            t0 = time.perf_counter()
            fn()
            ts.append(time.perf_counter() - t0)
        times[label] = ts

    # reused instances: fmi2Reset / free + instantiate on the loaded library
    for mode in ("reset", "reinstantiate"):
        worker.REUSE = mode
        inst = worker._instances(digests)  # create once
        _initialize(inst["plant"].fmu, inst["controller"].fmu, task)

        def again():
            i = worker._instances(digests)
            _initialize(i["plant"].fmu, i["controller"].fmu, task)

        timed("fmi2Reset of the reused instances" if mode == "reset" else "fmi2FreeInstance + fmi2Instantiate (library stays loaded)", again)
        worker.free_instances()
    worker.REUSE = "reset"

    # a new instance from the extracted folder: the library is loaded again
    def new_instance():
        p = Fmu(PLANT, "plant", unzipdir=worker.unzipped(digests["plant"]), md=worker.model_description(digests["plant"]))
        c = Fmu(CONTROLLER, "controller", unzipdir=worker.unzipped(digests["controller"]), md=worker.model_description(digests["controller"]))
        _initialize(p, c, task)
        p.free()
        c.free()

    timed("new instances from the extracted folder (library loaded again)", new_instance)

    def extract_each_time():
        p = Fmu(PLANT, "plant")  # extracts into a new temp folder
        c = Fmu(CONTROLLER, "controller")
        _initialize(p, c, task)
        p.free()
        c.free()

    timed("extract the .fmu files for every task (avoided)", extract_each_time)

    # one whole co-simulation, for scale
    t0 = time.perf_counter()
    row = worker.run_task(task)
    full = time.perf_counter() - t0
    worker.free_instances()

    print(f"per task, plant + controller ready for their first step (median of {repeat}; includes the controller's initialisation):")
    for label, ts in times.items():
        print(f"  {statistics.median(ts) * 1e3:8.2f} ms  {label}")
    print(f"  one S2 co-simulation (0-40 s) takes {full:.2f} s ({row['status']})")
    return {k: statistics.median(v) for k, v in times.items()}


def throughput(worker_counts=(1, 2), points: int = 8, t_end: float | None = None) -> list[dict]:
    files = worker.local_files()
    digests = {r: worker.digest_bytes(b) for r, b in files.items()}
    tasks = pareto.tasks(points, digests, t_end=t_end)
    results = []

    worker.add_files(files)
    t0, c0 = time.perf_counter(), time.process_time()
    for t in tasks:
        worker.run_task(t)
    serial, cpu = time.perf_counter() - t0, time.process_time() - c0
    worker.free_instances()
    print(f"in this process, no Dask: {len(tasks)} co-simulations in {serial:.1f} s, {len(tasks) / serial:.2f} /s (CPU {cpu / len(tasks):.2f} s each)")

    for n in worker_counts:
        tmp = tempfile.mkdtemp(prefix="campaign-throughput-")
        try:
            t0 = time.perf_counter()
            client, cluster = runner.start_client(workers=n)
            startup = time.perf_counter() - t0
            try:
                o = runner.run(tmp, tasks, pareto.COLUMNS, files, client=client, progress=False)
            finally:
                client.close()
                cluster.close()
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        cpu = o.cpu_seconds / max(o.ran, 1)
        results.append({"workers": n, "tasks": o.ran, "seconds": o.seconds, "rate": o.rate, "startup": startup, "cpu": cpu})
        print(
            f"LocalCluster, {n} worker(s): {o.ran} co-simulations in {o.seconds:.1f} s, {o.rate:.2f} /s "
            f"({o.rate / n:.2f} /s per worker; worker CPU {cpu:.2f} s per co-simulation; start-up {startup:.1f} s)"
        )
    return results
