"""`python -m cablerobot.realtime`: plant and controller paced to the wall
clock, as a hardware-in-the-loop rig would run them.

Sample k is released at `start + k * period`; in it the plant's sensor
values go into the controller, the controller steps, its commands go into
the plant and the plant steps (the rig's real plant would take the command
instead). A sample that ends after its deadline (the next release) is an
overrun; the schedule is kept (the next sample starts at its own release,
or at once when that has passed already). The targets are S4's (0, 6 and
20 s), repeated every 40 s for longer runs.

Reported: overruns, the latency of each sample (release to end) and its
parts (the wake-up's lateness and the controller's `fmi2DoStep`) as median,
p99, p99.9 and worst, and the tracking error (the plant's platform against
the desired one, and against the target once a move has settled).
"""

from __future__ import annotations

import argparse
import time
from ctypes import c_double, c_int

import numpy as np

from cablerobot.cosim import COMMANDS, SENSORS, _Block, _check
from cablerobot.fmu import Fmu
from cablerobot.paths import CONTROLLER, PLANT, FmuMissing
from cablerobot.scenarios import s4_waypoints as s4

CYCLE = 40.0  # s4 repeats its targets every CYCLE seconds


def target_at(t: float) -> tuple | None:
    """S4's target set at sample time t (repeated every CYCLE), or None."""
    tc = t % CYCLE
    for ts, z in s4.TARGETS:
        if abs(tc - ts) < 1e-9:
            return z
    return None


def quantiles(x: np.ndarray) -> dict:
    return {
        "median": float(np.median(x)),
        "p99": float(np.quantile(x, 0.99)),
        "p99.9": float(np.quantile(x, 0.999)),
        "worst": float(np.max(x)),
        "worst_at": float(np.argmax(x)),
    }


def run(duration: float, controller: int = 2, period: float = 0.01, spin: float = 2e-4) -> dict:
    """Run `duration` seconds paced at `period`; the last `spin` seconds
    before each release are waited out busily (a sleep alone wakes late)."""
    n = int(round(duration / period))
    plant = Fmu(PLANT, "plant")
    ctrl = Fmu(CONTROLLER, "controller")
    try:
        plant.initialize(dict(s4.PLANT_PARAMS))
        ctrl.initialize(s4.controller_parameters(controller))
        meas_p, cmd_c = _Block(plant, SENSORS), _Block(ctrl, COMMANDS)
        meas_c, cmd_p = _Block(ctrl, SENSORS, buffer=meas_p.buf), _Block(plant, COMMANDS, buffer=cmd_c.buf)
        pose_p, pose_d = _Block(plant, ["x_p", "z_p"]), _Block(ctrl, ["x_p_d", "z_p_d"])
        tgt = _Block(ctrl, ["x_p_target", "z_p_target", "delta_p_target"])
        pc, cc = plant.slave.component, ctrl.slave.component
        p_get, p_set, p_step = (plant.raw(f) for f in ("fmi2GetReal", "fmi2SetReal", "fmi2DoStep"))
        c_get, c_set, c_step = (ctrl.raw(f) for f in ("fmi2GetReal", "fmi2SetReal", "fmi2DoStep"))
        yes = c_int(1)
        late, latency, step = np.empty(n), np.empty(n), np.empty(n)
        err_d, err_target = np.empty(n), np.full(n, np.nan)
        target = None
        start = time.perf_counter() + period
        for k in range(n):
            release = start + k * period
            while (now := time.perf_counter()) < release - spin:
                time.sleep(release - spin - now)
            while (now := time.perf_counter()) < release:
                pass
            late[k] = now - release
            t = k * period
            z = target_at(t)
            if z is not None:
                target = z
                tgt.view[:] = z
                _check(c_set(cc, tgt.vr, 3, tgt.buf), "fmi2SetReal (targets)")
            _check(p_get(pc, meas_p.vr, 8, meas_p.buf), "fmi2GetReal (plant sensors)")
            _check(c_set(cc, meas_c.vr, 8, meas_c.buf), "fmi2SetReal (controller sensors)")
            t_c = time.perf_counter()
            _check(c_step(cc, c_double(t), c_double(period), yes), f"fmi2DoStep (controller, t = {t:.2f})")
            step[k] = time.perf_counter() - t_c
            _check(c_get(cc, cmd_c.vr, 3, cmd_c.buf), "fmi2GetReal (controller commands)")
            _check(c_get(cc, pose_d.vr, 2, pose_d.buf), "fmi2GetReal (desired pose)")
            _check(p_set(pc, cmd_p.vr, 3, cmd_p.buf), "fmi2SetReal (plant commands)")
            _check(p_get(pc, pose_p.vr, 2, pose_p.buf), "fmi2GetReal (plant pose)")
            _check(p_step(pc, c_double(t), c_double(period), yes), f"fmi2DoStep (plant, t = {t:.2f})")
            latency[k] = time.perf_counter() - release
            err_d[k] = np.hypot(*(pose_p.view - pose_d.view))
            tc = t % CYCLE
            settled = any(a <= tc < b for a, b, _ in s4.settled_moves())
            if settled and target is not None:
                err_target[k] = np.hypot(pose_p.view[0] - target[0], pose_p.view[1] - target[1])
    finally:
        ctrl.free()
        plant.free()
    over = np.flatnonzero(latency > period)
    return {
        "samples": n,
        "period": period,
        "controller": controller,
        "overruns": int(over.size),
        "overrun_times": [float(k * period) for k in over[:20]],
        "latency": quantiles(latency),
        "wake_up": quantiles(late),
        "controller_step": quantiles(step),
        "tracking_rms": float(np.sqrt(np.mean(err_d**2))),
        "tracking_worst_after_1s": float(np.max(err_d[int(1.0 / period) :], initial=0.0)),
        "settled_worst": float(np.nanmax(err_target)) if np.isfinite(err_target).any() else float("nan"),
    }


def report(r: dict) -> str:
    us = lambda q: (  # noqa: E731
        f"median {q['median'] * 1e6:.0f} us, p99 {q['p99'] * 1e6:.0f} us, p99.9 {q['p99.9'] * 1e6:.0f} us, "
        f"worst {q['worst'] * 1e6:.0f} us at t = {q['worst_at'] * r['period']:.2f} s"
    )
    lines = [
        f"{r['samples']} samples of {r['period'] * 1e3:g} ms paced to the wall clock, controller = {r['controller']}",
        f"overruns (sample ended after its deadline): {r['overruns']}"
        + (f" at t = {', '.join(f'{t:.2f}' for t in r['overrun_times'])} s" if r["overruns"] else ""),
        f"latency (release to end of sample): {us(r['latency'])}",
        f"  wake-up lateness: {us(r['wake_up'])}",
        f"  controller fmi2DoStep: {us(r['controller_step'])}",
        f"tracking: platform to desired platform RMS {r['tracking_rms'] * 1e3:.2f} mm, "
        f"worst after the first second {r['tracking_worst_after_1s'] * 1e3:.1f} mm; "
        f"to the target once settled, worst {r['settled_worst'] * 1e3:.2f} mm",
    ]
    return "\n".join(lines)


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(prog="python -m cablerobot.realtime", description=__doc__.split("\n\n")[0])
    ap.add_argument("--duration", type=float, default=60.0, help="seconds of wall clock (default 60)")
    ap.add_argument("--controller", type=int, default=2, help="controller mode 0-5 (default 2, LTV)")
    ap.add_argument("--period", type=float, default=0.01, help="sample period, s (default 0.01)")
    args = ap.parse_args(argv)
    try:
        r = run(args.duration, args.controller, args.period)
    except FmuMissing as e:
        raise SystemExit(str(e)) from None
    print(report(r))


if __name__ == "__main__":
    main()
