#!/usr/bin/env python3
"""The controller's sample against what a user would script instead.

The peer is the same controller step written in Python the obvious way: an
unscented Kalman filter from filterpy on the state x = [y, y'] of the full
model, propagated by one classical Runge-Kutta step of Maggi's formulation
(paper Eq. 9; QR decomposition of C^T by numpy) and projected onto the
constraints, measured by the eight sensors (tensions from Eq. 19, the IMU
from the accelerations), and the command u = u_d - K (x_hat - x_d) with the
LTI gain from SciPy's algebraic Riccati solver on the tangent coordinates.
The model equations are those of the independent reference solution
(`cablerobot.reference`); no code is shared with the FMUs.

Both run in the same process on the same readings: scenario S3 with the LTI
controller (controller = 1) is co-simulated once through fmpy and the
readings the controller was fed are recorded; then a fresh controller FMU
and the peer take those readings sample by sample, each sample timed
(readings set, fmi2DoStep, commands read, through the raw C functions that
fmpy loaded; the peer: predict, update, command). Printed: the median and
the quartiles of each, their ratio, and how far the two estimates are apart
(they solve the same problem with different filters, so they agree to about
the estimation error, not to round-off).

Also timed: the design at a new reference point in Python (Jacobian of
Eq. 9 by central differences, tangent restriction, SciPy CARE), the
counterpart of the design benchmark of the Rust crate.

    python benchmarks/peer.py [--samples 300] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from ctypes import c_double, c_int, c_uint
from pathlib import Path

import numpy as np
import scipy.linalg
from filterpy.kalman import MerweScaledSigmaPoints, UnscentedKalmanFilter

from cablerobot.cosim import SENSORS, cosimulate
from cablerobot.fmu import Fmu
from cablerobot.paths import CONTROLLER, PLANT
from cablerobot.reference import CableRobot
from cablerobot.scenarios import s3_tracking

TS = 0.01
SIGMAS = {"encoder": 1e-4, "force": 0.5, "acc": 0.02, "gyro": 0.002}
PROCESS_NOISE = 1e-3  # m^2/s^3, the controller's default


class Maggi:
    """Eq. 9 and Eq. 19 of the reference model with numpy's QR."""

    def __init__(self, robot: CableRobot):
        self.robot = robot

    def rhs(self, y, v, u):
        r = self.robot
        c = r.C(y)
        q, rr = np.linalg.qr(c.T, mode="complete")
        q1, j, r1 = q[:, :2], q[:, 2:], rr[:2, :]
        gamma = -q1 @ np.linalg.solve(r1.T, r.Cdot_v(y, v))
        m = r.M
        f = r.q(v) + r.Bu(u)
        a = np.linalg.solve(j.T @ m @ j, j.T @ (f - m @ gamma))
        ydd = j @ a + gamma
        lam = np.linalg.solve(r1, q1.T @ (m @ ydd - f))
        return v - q1 @ (q1.T @ v), ydd, lam

    def derivative(self, x, u):
        vt, ydd, _ = self.rhs(x[:6], x[6:], u)
        return np.concatenate([vt, ydd])

    def rk4(self, x, u, h):
        k1 = self.derivative(x, u)
        k2 = self.derivative(x + 0.5 * h * k1, u)
        k3 = self.derivative(x + 0.5 * h * k2, u)
        k4 = self.derivative(x + h * k3, u)
        x1 = x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        y, v = self.robot.project(x1[:6], x1[6:])
        return np.concatenate([y, v])

    def sensors(self, x, u):
        y, v = x[:6], x[6:]
        _, ydd, lam = self.rhs(y, v, u)
        acc_x, acc_z = self.robot.imu(y, ydd)
        return np.array([y[0], y[1], y[2], lam[0], lam[1], acc_x, acc_z, v[5]])


class PeerController:
    """filterpy UKF + SciPy LTI gain + the two-degree-of-freedom law."""

    def __init__(self, maggi: Maggi, x0, gain):
        self.maggi = maggi
        self.u = np.zeros(3)
        points = MerweScaledSigmaPoints(12, alpha=1.0, beta=2.0, kappa=0.0)
        ukf = UnscentedKalmanFilter(
            dim_x=12,
            dim_z=8,
            dt=TS,
            fx=lambda x, dt: maggi.rk4(x, self.u, dt),
            hx=lambda x: maggi.sensors(x, self.u),
            points=points,
        )
        ukf.x = np.array(x0, dtype=float)
        # The start velocity is unknown (S3 starts with an error of 0.5 m/s).
        ukf.P = np.diag([0.1**2] * 6 + [1.0**2] * 6)
        q, h = PROCESS_NOISE, TS
        eye = np.eye(6)
        ukf.Q = q * np.block([[h**3 / 3 * eye, h**2 / 2 * eye], [h**2 / 2 * eye, h * eye]])
        s = SIGMAS
        ukf.R = np.diag(
            [s["encoder"] ** 2] * 3 + [s["force"] ** 2] * 2 + [s["acc"] ** 2] * 2 + [s["gyro"] ** 2]
        )
        self.ukf = ukf
        self.k = gain

    def sample(self, z, u_ff, x_d, first=False):
        """One sample: predict with the command held since the last one
        (not before the first), correct, command."""
        if not first:
            self.ukf.predict()
        self.ukf.update(z)
        self.u = u_ff - self.k @ (self.ukf.x - x_d)
        return self.u


def design(maggi: Maggi, y, u, q_diag, r_diag, eps=1e-6):
    """LTI LQR at (y, 0, u): central differences of Eq. 9, tangent
    restriction x = T xi, T = blockdiag(J, J), SciPy CARE, K = K_t T^T."""
    x0 = np.concatenate([y, np.zeros(6)])
    a = np.empty((12, 12))
    for i in range(12):
        d = np.zeros(12)
        d[i] = eps
        a[:, i] = (maggi.derivative(x0 + d, u) - maggi.derivative(x0 - d, u)) / (2 * eps)
    b = np.empty((12, 3))
    for i in range(3):
        d = np.zeros(3)
        d[i] = eps
        b[:, i] = (maggi.derivative(x0, u + d) - maggi.derivative(x0, u - d)) / (2 * eps)
    q, _ = np.linalg.qr(maggi.robot.C(y).T, mode="complete")
    j = q[:, 2:]
    t = scipy.linalg.block_diag(j, j)
    at, bt = t.T @ a @ t, t.T @ b
    qt = t.T @ np.diag(q_diag) @ t
    p = scipy.linalg.solve_continuous_are(at, bt, qt, np.diag(r_diag))
    kt = np.linalg.solve(np.diag(r_diag), bt.T @ p)
    return kt @ t.T


def quartiles(v):
    q = statistics.quantiles(v, n=4)
    return q[0], statistics.median(v), q[2]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--samples", type=int, default=300, help="samples of S3 to time (from t = 0)")
    ap.add_argument("--json", type=Path, help="write the figures here")
    args = ap.parse_args()
    n = args.samples

    # 1. The readings of S3 with the LTI controller.
    params = s3_tracking.controller_parameters(1)
    state = s3_tracking.STATE
    plant = Fmu(PLANT, "plant", echo=True).initialize(dict(s3_tracking.PLANT_PARAMS))
    ctrl = Fmu(CONTROLLER, "controller", echo=True).initialize(params)
    rec = cosimulate(
        plant,
        ctrl,
        n * TS,
        plant_outputs=["x_p"],
        controller_outputs=["u_s_ff", "u_l1_ff", "u_l2_ff"] + [f"{s}_d" for s in state],
        record_fed=True,
    )
    ctrl.free()
    plant.free()
    fed = rec["fed"]
    u_ff = np.stack([rec[f"{c}_ff"] for c in ("u_s", "u_l1", "u_l2")], axis=1)
    x_d = np.stack([rec[f"{s}_d"] for s in state], axis=1)

    # 2. The FMU alone on those readings, every sample timed.
    fmu = Fmu(CONTROLLER, "timed", echo=True).initialize(params)
    c = fmu.slave.component
    set_real, get_real, do_step = (fmu.raw(f) for f in ("fmi2SetReal", "fmi2GetReal", "fmi2DoStep"))
    vr_in = (c_uint * 8)(*fmu.vrs(SENSORS))
    vr_u = (c_uint * 3)(*fmu.vrs(["u_s", "u_l1", "u_l2"]))
    vr_est = (c_uint * 12)(*fmu.vrs([f"{s}_est" for s in state]))
    buf_in, buf_u, buf_est = (c_double * 8)(), (c_double * 3)(), (c_double * 12)()
    yes = c_int(1)
    fmu_ns, fmu_est = [], np.empty((n, 12))
    for k in range(n):
        buf_in[:] = fed[k].tolist()
        t0 = time.perf_counter_ns()
        set_real(c, vr_in, 8, buf_in)
        do_step(c, c_double(k * TS), c_double(TS), yes)
        get_real(c, vr_u, 3, buf_u)
        fmu_ns.append(time.perf_counter_ns() - t0)
        get_real(c, vr_est, 12, buf_est)
        fmu_est[k] = buf_est[:]
    fmu.free()

    # 3. The peer on the same readings.
    robot = CableRobot()
    maggi = Maggi(robot)
    pose = {
        "s_start": 4.0, "x_p_start": 4.0, "z_p_start": 4.0, "delta_p_start": 0.0,
        "v_s_start": 0.0, "v_x_p_start": 0.0, "v_z_p_start": 0.0, "omega_p_start": 0.0,
    }
    y0, v0 = robot.consistent_state(pose)
    # The gain at the end point, as the LTI controller's (its equilibrium
    # is where the recorded desired state comes to rest).
    y_end, u_end = x_d[-1, :6], u_ff[-1]
    t0 = time.perf_counter_ns()
    gain = design(maggi, y_end, u_end, s3_tracking.Q, s3_tracking.R)
    design_first = time.perf_counter_ns() - t0
    design_ns = []
    for _ in range(20):
        t0 = time.perf_counter_ns()
        design(maggi, y_end, u_end, s3_tracking.Q, s3_tracking.R)
        design_ns.append(time.perf_counter_ns() - t0)
    peer = PeerController(maggi, np.concatenate([y0, v0]), gain)
    peer_ns, peer_est = [], np.empty((n, 12))
    for k in range(n):
        t0 = time.perf_counter_ns()
        peer.sample(fed[k], u_ff[k], x_d[k], first=k == 0)
        peer_ns.append(time.perf_counter_ns() - t0)
        peer_est[k] = peer.ukf.x

    f_lo, f_med, f_hi = (v / 1e3 for v in quartiles(fmu_ns))
    p_lo, p_med, p_hi = (v / 1e6 for v in quartiles(peer_ns))
    d_lo, d_med, d_hi = (v / 1e6 for v in quartiles(design_ns))
    ratio = p_med * 1e3 / f_med
    late = slice(3 * n // 4, n)
    apart = float(np.max(np.abs(fmu_est[late, 3] - peer_est[late, 3])))
    # The plant's x_p at t_k + h, where the estimate of the sample at t_k
    # is (it corrects with the readings at the end of its prediction).
    truth = rec["x_p"]
    err_fmu = float(np.max(np.abs(fmu_est[late, 3] - truth[late])))
    err_peer = float(np.max(np.abs(peer_est[late, 3] - truth[late])))
    print(f"controller sample, S3 LTI, {n} samples of the same readings:")
    print(f"  FMU (Rust, fmi2SetReal + fmi2DoStep + fmi2GetReal): median {f_med:8.1f} us  (quartiles {f_lo:.1f} - {f_hi:.1f} us)")
    print(f"  Python peer (filterpy UKF + Maggi/QR RK4, SciPy gain): median {p_med:8.2f} ms  (quartiles {p_lo:.2f} - {p_hi:.2f} ms)")
    print(f"  ratio peer / FMU: {ratio:.0f}")
    print(f"  estimates of x_p apart by at most {apart * 1e3:.2f} mm over the last quarter; off the plant's by at most {err_fmu * 1e3:.2f} mm (FMU), {err_peer * 1e3:.2f} mm (peer)")
    print(f"design at a new point in Python (central differences, QR, SciPy CARE): median {d_med:.2f} ms (quartiles {d_lo:.2f} - {d_hi:.2f}; first call {design_first / 1e6:.2f} ms)")
    if args.json:
        args.json.write_text(
            json.dumps(
                {
                    "samples": n,
                    "fmu_us": {"q1": f_lo, "median": f_med, "q3": f_hi},
                    "peer_ms": {"q1": p_lo, "median": p_med, "q3": p_hi},
                    "ratio": ratio,
                    "design_ms": {"q1": d_lo, "median": d_med, "q3": d_hi},
                    "x_p_estimates_apart_m": apart,
                },
                indent=2,
            )
        )
    # The comparison only means something if both did the same job.
    if not apart < 0.01:
        print("the two estimates disagree by more than 1 cm: the comparison is void", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
