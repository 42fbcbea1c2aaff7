"""The co-simulation master of the scenarios and campaigns.

`cosimulate` couples an initialised plant and controller instance the way
docs/scenarios.md prescribes: at every communication point the controller
steps first on the plant's sensor values, then the plant on the
controller's commands, both over the same step. `run_pair` instantiates
both FMUs, couples them and frees them.
"""

from __future__ import annotations

from ctypes import c_double, c_int, c_uint

import numpy as np
from fmpy.fmi1 import FMICallException

from cablerobot.fmu import Fmu, H
from cablerobot.logs import FMI2_WARNING
from cablerobot.paths import CONTROLLER, PLANT

# The wiring of docs/scenarios.md: plant sensor outputs -> controller inputs
# of the same names, controller commands -> plant inputs.
SENSORS = ["s_meas", "l1_meas", "l2_meas", "F1_meas", "F2_meas", "acc_x_meas", "acc_z_meas", "omega_meas"]
COMMANDS = ["u_s", "u_l1", "u_l2"]


class _Block:
    """A fixed list of Real (or Boolean) variables of one FMU with a reusable
    ctypes buffer."""

    def __init__(self, fmu: Fmu, names, buffer=None, ctype=c_double):
        self.fmu = fmu
        self.names = list(names)
        self.n = len(self.names)
        self.vr = (c_uint * self.n)(*fmu.vrs(self.names))
        self.buf = buffer if buffer is not None else (ctype * self.n)()
        self.view = np.ctypeslib.as_array(self.buf) if self.n else np.empty(0)


def _split_by_type(fmu, names) -> tuple[list[str], list[str]]:
    """(Real names, Boolean names) of `names`, in their order."""
    names = list(names)
    bools = [n for n in names if fmu.var(n).type == "Boolean"]
    return [n for n in names if n not in bools], bools


def _check(res: int, fname: str) -> None:
    if res > FMI2_WARNING:
        raise FMICallException(function=fname, status=res)


def cosimulate(
    plant: Fmu,
    controller: Fmu,
    t_end: float,
    h: float = H,
    plant_outputs=(),
    controller_outputs=(),
    events: dict | None = None,
    t0: float = 0.0,
    record_fed: bool = False,
    readings=None,
) -> dict:
    """Run the coupled system from t0 to t_end with communication step h.

    `plant` and `controller` are initialised `Fmu` instances.

    At every communication point t_k the controller's inputs are set from the
    plant's sensor outputs at t_k, the controller steps doStep(t_k, h), its
    commands (held from t_k on) become the plant's inputs, the plant steps
    doStep(t_k, h). So the command of the sample at t_k acts on [t_k, t_k+1)
    with no extra delay.

    `events` maps a step index k to a list of (fmu, {name: value}) set just
    before the controller's step at t_k (e.g. manual commands).

    Returns arrays named "t", the plant outputs (read at t_k after its inputs
    u(t_k) are set, so direct-feedthrough outputs belong to u(t_k)) and the
    controller outputs (read after its step at t_k: the command held over
    [t_k, t_k+1) and what the sample at t_k computed); row k is t_k for
    k = 0 .. n-1, where n = round((t_end - t0) / h). With `record_fed`, also
    "fed" (n x 8): the sensor values exactly as set into the controller.
    `readings(k, values)`, if given, may change the eight sensor values
    (an array, in SENSORS order) in place before they are set into the
    controller at step k: a sensor unplugged, a wrong reading.
    """
    n = int(round((t_end - t0) / h))
    events = events or {}
    # sensors: one buffer read from the plant and written into the controller
    meas_p = _Block(plant, SENSORS)
    meas_c = _Block(controller, SENSORS, buffer=meas_p.buf)
    cmd_c = _Block(controller, COMMANDS)
    cmd_p = _Block(plant, COMMANDS, buffer=cmd_c.buf)
    p_reals, p_bools = _split_by_type(plant, plant_outputs)
    c_reals, c_bools = _split_by_type(controller, controller_outputs)
    rec_p = _Block(plant, p_reals)
    rec_c = _Block(controller, c_reals)
    rec_pb = _Block(plant, p_bools, ctype=c_int)
    rec_cb = _Block(controller, c_bools, ctype=c_int)
    out_p = np.empty((n, rec_p.n))
    out_c = np.empty((n, rec_c.n))
    out_pb = np.empty((n, rec_pb.n), dtype=bool)
    out_cb = np.empty((n, rec_cb.n), dtype=bool)
    fed = np.empty((n, 8)) if record_fed else None

    pc, cc = plant.slave.component, controller.slave.component
    p_get, p_set, p_step = (plant.raw(f) for f in ("fmi2GetReal", "fmi2SetReal", "fmi2DoStep"))
    c_get, c_set, c_step = (controller.raw(f) for f in ("fmi2GetReal", "fmi2SetReal", "fmi2DoStep"))
    p_getb, c_getb = plant.raw("fmi2GetBoolean"), controller.raw("fmi2GetBoolean")
    yes = c_int(1)

    for k in range(n):
        t = t0 + k * h
        for fmu, values in events.get(k, ()):
            fmu.set(values)
        _check(p_get(pc, meas_p.vr, 8, meas_p.buf), "fmi2GetReal (plant sensors)")
        if readings is not None:
            readings(k, meas_p.view)
        _check(c_set(cc, meas_c.vr, 8, meas_c.buf), "fmi2SetReal (controller sensors)")
        if fed is not None:
            fed[k] = meas_p.view
        _check(c_step(cc, c_double(t), c_double(h), yes), f"fmi2DoStep (controller, t = {t:.4f})")
        _check(c_get(cc, cmd_c.vr, 3, cmd_c.buf), "fmi2GetReal (controller commands)")
        if rec_c.n:
            _check(c_get(cc, rec_c.vr, rec_c.n, rec_c.buf), "fmi2GetReal (controller outputs)")
            out_c[k] = rec_c.view
        if rec_cb.n:
            _check(c_getb(cc, rec_cb.vr, rec_cb.n, rec_cb.buf), "fmi2GetBoolean (controller outputs)")
            out_cb[k] = rec_cb.view != 0
        _check(p_set(pc, cmd_p.vr, 3, cmd_p.buf), "fmi2SetReal (plant commands)")
        if rec_p.n:
            _check(p_get(pc, rec_p.vr, rec_p.n, rec_p.buf), "fmi2GetReal (plant outputs)")
            out_p[k] = rec_p.view
        if rec_pb.n:
            _check(p_getb(pc, rec_pb.vr, rec_pb.n, rec_pb.buf), "fmi2GetBoolean (plant outputs)")
            out_pb[k] = rec_pb.view != 0
        _check(p_step(pc, c_double(t), c_double(h), yes), f"fmi2DoStep (plant, t = {t:.4f})")

    r = {"t": t0 + h * np.arange(n)}
    for i, name in enumerate(rec_p.names):
        r[name] = out_p[:, i].copy()
    for i, name in enumerate(rec_pb.names):
        r[name] = out_pb[:, i].copy()
    for i, name in enumerate(rec_c.names):
        key = name if name not in r else f"ctrl.{name}"
        r[key] = out_c[:, i].copy()
    for i, name in enumerate(rec_cb.names):
        key = name if name not in r else f"ctrl.{name}"
        r[key] = out_cb[:, i].copy()
    if fed is not None:
        r["fed"] = fed
    return r


def q_r_parameters(q, r) -> dict:
    """The weights as the controller's parameters Q_LQR[i], R_LQR[j] (1-based)."""
    p = {f"Q_LQR[{i + 1}]": float(v) for i, v in enumerate(q)}
    p.update({f"R_LQR[{j + 1}]": float(v) for j, v in enumerate(r)})
    return p


def integral(t: np.ndarray, y: np.ndarray, h: float = H) -> float:
    """Integral of a signal sampled at t_k and held over [t_k, t_k + h)."""
    return float(np.sum(y) * h)


def run_pair(
    plant_params: dict,
    controller_params: dict,
    t_end: float,
    plant_outputs=(),
    controller_outputs=(),
    h: float = H,
    events=None,
    echo: bool = True,
) -> dict:
    """Instantiate plant and controller, couple them with `cosimulate`, free them.

    `events` maps a time (s) to a dict of controller variables set from that
    communication point on (e.g. `{0.0: {"u_s_manual": -0.5}}`). With `echo`
    the FMUs' log messages are printed as they come.
    """
    plant = Fmu(PLANT, "plant", echo=echo)
    try:
        plant.initialize(plant_params)
        ctrl = Fmu(CONTROLLER, "controller", echo=echo)
        try:
            ctrl.initialize(controller_params)
            return couple(plant, ctrl, t_end, plant_outputs, controller_outputs, h, events)
        finally:
            ctrl.free()
    finally:
        plant.free()


def couple(plant, ctrl, t_end: float, plant_outputs=(), controller_outputs=(), h: float = H, events=None) -> dict:
    """`cosimulate` two initialised instances, with `events` as in `run_pair` (time -> controller values)."""
    ev = {int(round(t / h)): [(ctrl, v)] for t, v in (events or {}).items()}
    return cosimulate(plant, ctrl, t_end, h, plant_outputs, controller_outputs, ev)
