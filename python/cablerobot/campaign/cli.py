"""Command line of the campaigns.

    python -m cablerobot.campaign pareto --points 64 --out out/pareto
    python -m cablerobot.campaign montecarlo --runs 200 --out out/mc
    python -m cablerobot.campaign rerun out/mc ID       # one task alone, in this process (or: run=16 mode=1)
    python -m cablerobot.campaign bench                  # fmi2Reset against fresh instances
    python -m cablerobot.campaign throughput --workers 1 2

`--scheduler ADDRESS` runs on a running Dask cluster, otherwise a
LocalCluster with one single-threaded worker per core (`--workers N`).
Results go into the `--out` folder as they complete (`results.csv`); a
rerun of the same command skips what is already there.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from pathlib import Path

from cablerobot.campaign import code, montecarlo, pareto, runner, worker
from cablerobot.campaign.store import read_rows

KINDS = {pareto.KIND: pareto, montecarlo.KIND: montecarlo}
RERUN = "python -m cablerobot.campaign rerun"


def _common(p: argparse.ArgumentParser, out: str) -> None:
    p.add_argument("--out", default=out, help=f"folder for the results and the figure (default {out})")
    p.add_argument("--scheduler", metavar="ADDRESS", help="address of a running Dask scheduler, e.g. tcp://host:8786")
    p.add_argument("--workers", type=int, help="LocalCluster worker processes (default: one per core)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--retry-failed", action="store_true", help="run the tasks recorded as failed again")
    p.add_argument("--t-end", type=float, help="shorter co-simulations, for a quick try (default: the scenario's)")
    p.add_argument("--no-upload", action="store_true", help="with --scheduler: the workers have this package installed, do not send it")
    p.add_argument("--stall-timeout", type=float, default=runner.STALL_TIMEOUT, metavar="SECONDS",
                   help=f"write the remaining tasks as lost after this long without any result (default {runner.STALL_TIMEOUT:.0f})")


def _meta(kind: str, args, digests: dict) -> dict:
    import dask
    import distributed

    opts = {k: v for k, v in vars(args).items() if k not in ("command", "no_progress", "fn")}
    return {
        "kind": kind,
        "options": opts,
        "fmus": digests,
        "code": code.digest(),
        "python": platform.python_version(),
        "dask": dask.__version__,
        "distributed": distributed.__version__,
    }


def _run(kind: str, args, tasks: list[dict], files: dict, digests: dict) -> runner.Outcome:
    out = Path(args.out)
    outcome = runner.run(
        out,
        tasks,
        KINDS[kind].COLUMNS,
        files,
        scheduler=args.scheduler,
        workers=args.workers,
        upload_code=False if args.no_upload else None,
        stall_timeout=args.stall_timeout,
        progress=not args.no_progress,
        retry_failed=args.retry_failed,
        meta=_meta(kind, args, digests),
    )
    print(outcome.line())
    return outcome


def cmd_pareto(args) -> None:
    files = worker.local_files()
    digests = {r: worker.digest_bytes(b) for r, b in files.items()}
    tasks = pareto.tasks(args.points, digests, span=args.span, extra=args.add_point or (), t_end=args.t_end)
    outcome = _run(pareto.KIND, args, tasks, files, digests)
    print(pareto.report(outcome.rows, Path(args.out)))


def cmd_montecarlo(args) -> None:
    files = worker.local_files()
    digests = {r: worker.digest_bytes(b) for r, b in files.items()}
    tasks = montecarlo.tasks(args.runs, digests, args.modes, args.model_error, args.seed, t_end=args.t_end)
    outcome = _run(montecarlo.KIND, args, tasks, files, digests)
    print(montecarlo.report(outcome.rows, Path(args.out), f"{RERUN} {args.out}"))


def cmd_rerun(args) -> None:
    """One task of a finished campaign again, alone in this process, with its figure."""
    out = Path(args.dir)
    meta = json.loads((out / "campaign.json").read_text())
    module = KINDS[meta["kind"]]
    rows = read_rows(out / "results.csv", module.COLUMNS)
    if len(args.select) == 1 and "=" not in args.select[0]:
        want = {"id": args.select[0]}
    else:  # key=value pairs, e.g. run=16 mode=1: the same run after a rebuild changed its id
        want = dict(kv.split("=", 1) for kv in args.select)
    rows = [r for r in rows if all(str(r.get(k)) == v for k, v in want.items())]
    if not rows:
        raise SystemExit(f"no task with {want} in {out / 'results.csv'}")
    ids = list(dict.fromkeys(r["id"] for r in rows))
    if len(ids) > 1:
        raise SystemExit(f"{len(ids)} tasks match {want} ({', '.join(ids[:5])}, ...): give more KEY=VALUE")
    old = rows[-1]
    args.id = old["id"]
    files = worker.local_files()
    digests = worker.add_files(files)
    task = module.task_from_params(old, digests)
    if task["id"] != old["id"]:
        print(f"note: the FMUs or the scenario changed since {args.id} ran (now {task['id']}); comparing anyway")
    print("plant parameters:", json.dumps(task["cosim"]["plant_params"], sort_keys=True))
    print("controller parameters:", json.dumps(task["cosim"]["controller_params"], sort_keys=True))
    t0 = time.perf_counter()
    try:
        r, _ = worker.simulate(task)
    except Exception as e:
        row = worker.run_task(task)  # the same failure, with the FMU's message
        print(f"failed after {time.perf_counter() - t0:.1f} s: {row['message'] or e}")
        return
    new = module.metrics(r)
    print(f"co-simulation: {time.perf_counter() - t0:.1f} s")
    for k, v in new.items():
        print(f"  {k:10s} {v!r:24s} (campaign: {old.get(k)!r})")
    folder = out / f"rerun-{args.id}"
    folder.mkdir(exist_ok=True)
    if meta["kind"] == montecarlo.KIND:
        from cablerobot.scenarios import s3_tracking as scenario
    else:
        from cablerobot.scenarios import s2_sway as scenario
    print(f"figure: {scenario.plot({old['controller']: r}, folder)}")
    worker.free_instances()


def cmd_bench(args) -> None:
    from cablerobot.campaign import bench

    bench.reuse(args.repeat)


def cmd_throughput(args) -> None:
    from cablerobot.campaign import bench

    bench.throughput(args.workers, args.points, args.t_end)


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(prog="python -m cablerobot.campaign", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)

    p = sub.add_parser("pareto", help="S2 over LQR weight scalings, DAE- and ODE-based")
    p.add_argument("--points", type=int, default=64, help="points of the design per controller (default 64)")
    p.add_argument("--span", type=float, default=3.0, help="factors from 2^-span to 2^span (default 3)")
    p.add_argument("--add-point", nargs=2, type=float, action="append", metavar=("SWAY", "INPUT"), help="one more point (scalings)")
    _common(p, "out/pareto")
    p.set_defaults(fn=cmd_pareto)

    p = sub.add_parser("montecarlo", help="S3 over noise seeds and model errors, several controller modes")
    p.add_argument("--runs", type=int, default=200, help="runs per controller mode (default 200; run 0 is S3 itself)")
    p.add_argument("--modes", type=int, nargs="+", help="controller modes (default 1 2 and 5 where declared)")
    p.add_argument("--model-error", type=float, default=0.2, help="largest relative error of m_p, I_p, k_w (default 0.2)")
    p.add_argument("--seed", type=int, default=1, help="seed of the model-error sequence (default 1)")
    _common(p, "out/mc")
    p.set_defaults(fn=cmd_montecarlo)

    p = sub.add_parser("rerun", help="run one task of a campaign again, alone, and plot it")
    p.add_argument("dir", help="the campaign's --out folder")
    p.add_argument("select", nargs="+", metavar="ID | KEY=VALUE", help="the task's id (column id of results.csv), or columns to match, e.g. run=16 mode=1")
    p.set_defaults(fn=cmd_rerun)

    p = sub.add_parser("bench", help="time fmi2Reset against fresh instances, per task")
    p.add_argument("--repeat", type=int, default=20)
    p.set_defaults(fn=cmd_bench)

    p = sub.add_parser("throughput", help="co-simulations per second on LocalClusters of 1, 2, ... workers")
    p.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    p.add_argument("--points", type=int, default=8, help="Pareto points per controller per measurement")
    p.add_argument("--t-end", type=float)
    p.set_defaults(fn=cmd_throughput)

    args = ap.parse_args(argv)
    try:
        args.fn(args)
    except KeyboardInterrupt:
        raise SystemExit("interrupted: the results so far are kept, the same command goes on from them") from None


if __name__ == "__main__":
    sys.exit(main())
