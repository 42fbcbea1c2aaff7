"""Independent reference solution of the planar cable robot.

Implements the model of ``docs/model.md`` from its equations alone (it
shares no code with the Rust plant, nor with the rest of this package) and
regenerates the reference data of the tests in ``tests/reference/data/``:

* ``plant_accuracy.csv``   scenario "accuracy" (0..20 s, 2001 rows)
* ``sway_excitation.csv``  scenario S2's open-loop excitation (0..5.5 s)
* ``reference_summary.json`` static equilibria, slack onset, largest sway,
  drift and energy balance figures used by the test suite

Model
-----
Redundant coordinates ``y = [s, l1, l2, x_p, z_p, delta_p]`` (z down),
``M y'' = q(y, y') + C(y)^T lambda + B u`` with the two cable constraints
``c_i(y) = l_i - |P_i - A_i| = 0``; ``lambda_i`` is the tension of cable i.

Integration
-----------
The index-1 formulation

    [ M  -C^T ] [ y''    ]   [ q + B u     ]
    [ C   0   ] [ lambda ] = [ -Cdot y'    ]

is integrated with ``scipy.integrate.solve_ivp(method="DOP853",
rtol=1e-12, atol=1e-12)`` one 10 ms communication step at a time (the inputs
are held constant over each step, zero-order hold at ``t_k = k * 0.01``).
No Baumgarte term is used. At every communication point the positions and
velocities are projected back onto the constraint manifold with the
mass-weighted (M^-1 metric) projection

    y  <- y  - M^-1 C^T (C M^-1 C^T)^-1 c(y)      (Newton, until |c| < 1e-15)
    y' <- y' - M^-1 C^T (C M^-1 C^T)^-1 C y'

The drift accumulated within one step (before projection) is reported as the
"max constraint residual"; it stays many orders of magnitude below 1e-9 m.

Every row of the CSV files holds the state at ``t_k`` (after projection) and
the algebraic quantities (tensions, accelerations) evaluated with the input
applied from ``t_k`` on, ``u(t_k)`` (the value a master sets at ``t_k``
before it reads the direct-feedthrough outputs and calls doStep).

Run ``python -m cablerobot.reference`` to regenerate the data;
``--check-convergence`` re-runs scenario "accuracy" with tighter tolerances
and prints the differences instead (about 1e-13 m in the positions).
"""

from __future__ import annotations

import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import root

DATA_DIR = Path(__file__).resolve().parents[2] / "tests" / "reference" / "data"

H_COMM = 0.01  # communication step, s
RTOL = 1e-12
ATOL = 1e-12

# The defaults of docs/model.md
DEFAULT_PARAMETERS = {
    "m_p": 18.9,
    "I_p": 2.5,
    "m_s": 1000.0,
    "m_w": 1000.0,
    "k_s": 2.0e4,
    "k_w": 2.0e4,
    "a": 0.5,
    "b": 0.5,
    "h": 0.18,
    "g": 9.81,
    "d_x": 0.0,
    "d_z": 0.0,
    "d_delta": 0.0,
    "tension_min": 1.0,
}

DEFAULT_POSE = {
    "s_start": 16.0,
    "x_p_start": 16.0,
    "z_p_start": 5.53,
    "delta_p_start": 0.0,
    "v_s_start": 0.0,
    "v_x_p_start": 0.0,
    "v_z_p_start": 0.0,
    "omega_p_start": 0.0,
}

COORDINATES = ["s", "l1", "l2", "x_p", "z_p", "delta_p"]
VELOCITIES = ["v_s", "v_l1", "v_l2", "v_x_p", "v_z_p", "omega_p"]


# ---------------------------------------------------------------------------
# Model
# ---------------------------------------------------------------------------


@dataclass
class CableRobot:
    """The full model y = [s, l1, l2, x_p, z_p, delta_p]."""

    p: dict = field(default_factory=lambda: dict(DEFAULT_PARAMETERS))

    def __post_init__(self):
        p = self.p
        self.M = np.diag([p["m_s"], p["m_w"], p["m_w"], p["m_p"], p["m_p"], p["I_p"]])
        self.Minv = np.diag(1.0 / np.diag(self.M))
        # body coordinates (xi, zeta) of the platform attachment points
        self.r = np.array([[-p["b"], -p["h"]], [p["b"], -p["h"]]])
        # trolley exits are at s + ax[i]
        self.ax = np.array([-p["a"], p["a"]])

    # --- kinematics -------------------------------------------------------

    def _geometry(self, y):
        """Cable vectors d_i = P_i - A_i, lengths, unit vectors, R r_i, R' r_i."""
        s, _, _, xp, zp, dp = y
        cd, sd = math.cos(dp), math.sin(dp)
        xi, ze = self.r[:, 0], self.r[:, 1]
        Rr = np.stack([cd * xi - sd * ze, sd * xi + cd * ze], axis=1)  # R r_i
        dRr = np.stack([-sd * xi - cd * ze, cd * xi - sd * ze], axis=1)  # R' r_i
        d = np.empty((2, 2))
        d[:, 0] = xp + Rr[:, 0] - (s + self.ax)
        d[:, 1] = zp + Rr[:, 1]
        L = np.hypot(d[:, 0], d[:, 1])
        e = d / L[:, None]
        return d, L, e, Rr, dRr

    def c(self, y):
        _, L, _, _, _ = self._geometry(y)
        return np.array([y[1] - L[0], y[2] - L[1]])

    def C(self, y):
        """Analytic constraint Jacobian dc/dy (2 x 6)."""
        _, _, e, _, dRr = self._geometry(y)
        J = np.zeros((2, 6))
        for i in range(2):
            J[i, 0] = e[i, 0]  # d(-|d|)/ds, dd/ds = (-1, 0)
            J[i, 1 + i] = 1.0
            J[i, 3] = -e[i, 0]
            J[i, 4] = -e[i, 1]
            J[i, 5] = -(e[i] @ dRr[i])
        return J

    def Cdot_v(self, y, v):
        """Analytic (d/dt C) y' = sum_jk d2c/dy_j dy_k v_j v_k."""
        _, L, e, Rr, dRr = self._geometry(y)
        vs, _, _, vx, vz, om = v
        out = np.empty(2)
        for i in range(2):
            dd = np.array([-vs + vx + dRr[i, 0] * om, vz + dRr[i, 1] * om])
            ed = e[i] @ dd
            out[i] = -(dd @ dd - ed * ed) / L[i] + om * om * (e[i] @ Rr[i])
        return out

    # --- dynamics ---------------------------------------------------------

    def q(self, v):
        p = self.p
        return np.array(
            [
                -p["k_s"] * v[0],
                -p["k_w"] * v[1],
                -p["k_w"] * v[2],
                -p["d_x"] * v[3],
                p["m_p"] * p["g"] - p["d_z"] * v[4],
                -p["d_delta"] * v[5],
            ]
        )

    def Bu(self, u):
        p = self.p
        return np.array([p["k_s"] * u[0], p["k_w"] * u[1], p["k_w"] * u[2], 0.0, 0.0, 0.0])

    def accel(self, y, v, u):
        """Solve the index-1 system; returns (y'', lambda)."""
        Cm = self.C(y)
        A = np.zeros((8, 8))
        A[:6, :6] = self.M
        A[:6, 6:] = -Cm.T
        A[6:, :6] = Cm
        rhs = np.concatenate([self.q(v) + self.Bu(u), -self.Cdot_v(y, v)])
        sol = np.linalg.solve(A, rhs)
        return sol[:6], sol[6:]

    def drive_power(self, v, u):
        p = self.p
        return (
            p["k_s"] * (u[0] - v[0]) * v[0]
            + p["k_w"] * (u[1] - v[1]) * v[1]
            + p["k_w"] * (u[2] - v[2]) * v[2]
        )

    def rhs(self, _t, x, u):
        y, v = x[:6], x[6:12]
        ydd, _ = self.accel(y, v, u)
        return np.concatenate([v, ydd, [self.drive_power(v, u)]])

    # --- derived outputs --------------------------------------------------

    def energy(self, y, v):
        return 0.5 * v @ self.M @ v - self.p["m_p"] * self.p["g"] * y[4]

    def phi(self, y):
        s, _, _, xp, zp, dp = y
        h = self.p["h"]
        mx = xp + math.sin(dp) * h  # (x_p, z_p) + R(delta_p) (0, -h)
        mz = zp - math.cos(dp) * h
        return math.atan2(mx - s, mz)

    def imu(self, y, ydd):
        """Specific force in IMU axes (x along the platform, z up out of it)."""
        dp = y[5]
        fx, fz = ydd[3], ydd[4] - self.p["g"]  # world frame, z down
        cd, sd = math.cos(dp), math.sin(dp)
        return fx * cd + fz * sd, fx * sd - fz * cd

    # --- consistency ------------------------------------------------------

    def consistent_state(self, pose):
        """Cable lengths from the geometry, cable speeds from C y' = 0."""
        y = np.array(
            [pose["s_start"], 0.0, 0.0, pose["x_p_start"], pose["z_p_start"], pose["delta_p_start"]]
        )
        _, L, _, _, _ = self._geometry(y)
        y[1:3] = L
        v = np.array(
            [pose["v_s_start"], 0.0, 0.0, pose["v_x_p_start"], pose["v_z_p_start"], pose["omega_p_start"]]
        )
        Cm = self.C(y)
        v[1:3] = -(Cm[:, [0, 3, 4, 5]] @ v[[0, 3, 4, 5]])  # C[:, 1:3] is the identity
        return y, v

    def project(self, y, v):
        """Mass-weighted projection onto c(y) = 0 and C(y) y' = 0."""
        y = y.copy()
        for _ in range(10):
            cv = self.c(y)
            if np.max(np.abs(cv)) < 1e-15:
                break
            Cm = self.C(y)
            W = Cm @ self.Minv @ Cm.T
            y -= self.Minv @ Cm.T @ np.linalg.solve(W, cv)
        Cm = self.C(y)
        W = Cm @ self.Minv @ Cm.T
        v = v - self.Minv @ Cm.T @ np.linalg.solve(W, Cm @ v)
        return y, v


# ---------------------------------------------------------------------------
# Self checks
# ---------------------------------------------------------------------------


def check_derivatives(robot: CableRobot, rng: np.random.Generator) -> dict:
    """Compare C and Cdot*y' with finite differences at random states."""
    worst_C = 0.0
    worst_Cd = 0.0
    worst_Cd2 = 0.0
    for _ in range(20):
        y = np.array([16.0, 5.0, 5.0, 16.0, 5.5, 0.0]) + rng.normal(scale=[1, 0.5, 0.5, 1, 0.5, 0.3])
        v = rng.normal(size=6)
        # Jacobian by central differences
        eps = 1e-6
        Cfd = np.empty((2, 6))
        for j in range(6):
            dy = np.zeros(6)
            dy[j] = eps
            Cfd[:, j] = (robot.c(y + dy) - robot.c(y - dy)) / (2 * eps)
        worst_C = max(worst_C, np.max(np.abs(Cfd - robot.C(y))))
        # Cdot y' as second directional derivative of c along y'
        eps2 = 1e-4
        sec = (robot.c(y + eps2 * v) - 2 * robot.c(y) + robot.c(y - eps2 * v)) / eps2**2
        ref = robot.Cdot_v(y, v)
        worst_Cd = max(worst_Cd, np.max(np.abs(sec - ref)) / max(1.0, np.max(np.abs(ref))))
        # ... and as the directional derivative of C along y', applied to y'
        dC = (robot.C(y + eps * v) - robot.C(y - eps * v)) / (2 * eps)
        worst_Cd2 = max(worst_Cd2, np.max(np.abs(dC @ v - ref)) / max(1.0, np.max(np.abs(ref))))
    assert worst_C < 1e-8, f"constraint Jacobian disagrees with finite differences: {worst_C:.3e}"
    assert worst_Cd < 1e-5, f"Cdot*y' disagrees with the second difference: {worst_Cd:.3e}"
    assert worst_Cd2 < 1e-7, f"Cdot*y' disagrees with dC/dt*y': {worst_Cd2:.3e}"
    return {"jacobian_fd_error": worst_C, "cdot_fd2_error": worst_Cd, "cdot_fd1_error": worst_Cd2}


# ---------------------------------------------------------------------------
# Simulation
# ---------------------------------------------------------------------------


@dataclass
class Run:
    t: np.ndarray
    u: np.ndarray  # (N+1, 3) input applied from t_k on
    y: np.ndarray
    v: np.ndarray
    lam: np.ndarray
    acc: np.ndarray  # (N+1, 2) acc_x, acc_z
    phi: np.ndarray
    energy: np.ndarray
    work: np.ndarray
    drift_pos: float  # largest |c| before projection
    drift_vel: float  # largest |C y'| before projection
    residual_after: float  # largest |c| after projection


def simulate(robot: CableRobot, u_table: np.ndarray, pose=None) -> Run:
    """Co-simulate with ZOH inputs u_table[k] on [t_k, t_k+1)."""
    pose = DEFAULT_POSE if pose is None else pose
    n = len(u_table) - 1
    y, v = robot.consistent_state(pose)
    w = 0.0
    rec = {k: [] for k in ("y", "v", "lam", "acc", "phi", "energy", "work")}
    drift_pos = drift_vel = residual_after = 0.0
    for k in range(n + 1):
        u = u_table[k]
        ydd, lam = robot.accel(y, v, u)
        rec["y"].append(y.copy())
        rec["v"].append(v.copy())
        rec["lam"].append(lam)
        rec["acc"].append(robot.imu(y, ydd))
        rec["phi"].append(robot.phi(y))
        rec["energy"].append(robot.energy(y, v))
        rec["work"].append(w)
        residual_after = max(residual_after, np.max(np.abs(robot.c(y))))
        if k == n:
            break
        t0 = k * H_COMM
        sol = solve_ivp(
            robot.rhs,
            (t0, (k + 1) * H_COMM),
            np.concatenate([y, v, [w]]),
            method="DOP853",
            rtol=RTOL,
            atol=ATOL,
            args=(u,),
        )
        if not sol.success:
            raise RuntimeError(f"integration failed at t = {t0}: {sol.message}")
        x = sol.y[:, -1]
        y, v, w = x[:6], x[6:12], x[12]
        drift_pos = max(drift_pos, np.max(np.abs(robot.c(y))))
        drift_vel = max(drift_vel, np.max(np.abs(robot.C(y) @ v)))
        y, v = robot.project(y, v)
    return Run(
        t=np.arange(n + 1) * H_COMM,
        u=np.asarray(u_table, dtype=float),
        y=np.array(rec["y"]),
        v=np.array(rec["v"]),
        lam=np.array(rec["lam"]),
        acc=np.array(rec["acc"]),
        phi=np.array(rec["phi"]),
        energy=np.array(rec["energy"]),
        work=np.array(rec["work"]),
        drift_pos=drift_pos,
        drift_vel=drift_vel,
        residual_after=residual_after,
    )


# ---------------------------------------------------------------------------
# Scenarios (inputs sampled at t_k = k * 0.01, held over the step)
# ---------------------------------------------------------------------------


def accuracy_inputs(n_steps: int = 2000) -> np.ndarray:
    t = np.arange(n_steps + 1) * H_COMM
    return np.stack(
        [0.3 * np.sin(0.7 * t), 0.05 * np.sin(0.5 * t), -0.04 * np.sin(0.9 * t + 0.3)], axis=1
    )


def sway_inputs(n_steps: int = 550) -> np.ndarray:
    """Scenario S2: u_s = -0.5 m/s for 0 <= t < 2 s, cables held, then zero."""
    u = np.zeros((n_steps + 1, 3))
    u[:200, 0] = -0.5  # k < 200  <=>  t_k < 2 s
    return u


def slack_inputs(n_steps: int = 100) -> np.ndarray:
    """Cable 1 paid out at 2 m/s for 0.1 <= t < 0.6 s."""
    u = np.zeros((n_steps + 1, 3))
    u[10:60, 1] = 2.0
    return u


def static_equilibrium(robot: CableRobot, s: float, z_p: float, delta_p: float) -> dict:
    """Platform x_p and tensions for a platform hanging still at (s, z_p, delta_p)."""
    p = robot.p

    def residual(x):
        xp, lam = x[0], x[1:]
        y = np.array([s, 0.0, 0.0, xp, z_p, delta_p])
        Cm = robot.C(y)
        # platform rows of q + C^T lambda = 0 at rest: x, z and rotation
        return (Cm.T @ lam)[3:] + np.array([0.0, p["m_p"] * p["g"], 0.0])

    sol = root(residual, np.array([s, p["m_p"] * p["g"] / 2, p["m_p"] * p["g"] / 2]),
               method="hybr", tol=1e-14)
    if np.max(np.abs(residual(sol.x))) > 1e-10:
        raise RuntimeError(f"static equilibrium not found: {sol.message}")
    xp = float(sol.x[0])
    _, L, _, _, _ = robot._geometry(np.array([s, 0.0, 0.0, xp, z_p, delta_p]))
    lam = sol.x[1:]
    y = np.array([s, L[0], L[1], xp, z_p, delta_p])
    # check: with u = -lambda / k_w on the winches nothing accelerates
    u = np.array([0.0, -lam[0] / p["k_w"], -lam[1] / p["k_w"]])
    ydd, lam2 = robot.accel(y, np.zeros(6), u)
    return {
        "s": s,
        "x_p": xp,
        "z_p": z_p,
        "delta_p": delta_p,
        "l1": L[0],
        "l2": L[1],
        "F1": lam2[0],
        "F2": lam2[1],
        "u_s_hold": u[0],
        "u_l1_hold": u[1],
        "u_l2_hold": u[2],
        "max_abs_acceleration_when_held": float(np.max(np.abs(ydd))),
        "acc_x": robot.imu(y, ydd)[0],
        "acc_z": robot.imu(y, ydd)[1],
    }


# ---------------------------------------------------------------------------
# Output
# ---------------------------------------------------------------------------

ACCURACY_COLUMNS = (
    ["t"] + COORDINATES + VELOCITIES + ["F1", "F2", "energy", "work"]
    + ["u_s", "u_l1", "u_l2", "phi", "acc_x", "acc_z"]
)
SWAY_COLUMNS = ["t", "u_s", "u_l1", "u_l2"] + COORDINATES + ["F1", "F2", "phi", "phi_deg"]


def write_csv(path: Path, columns, table):
    path.parent.mkdir(parents=True, exist_ok=True)
    table = np.asarray(table, dtype=float) + 0.0  # no "-0" in the files
    np.savetxt(path, table, delimiter=",", header=",".join(columns), comments="", fmt="%.17g")


def check_convergence() -> int:
    """Re-run scenario "accuracy" with tighter tolerances; print the differences."""
    global RTOL, ATOL
    robot = CableRobot()
    base = simulate(robot, accuracy_inputs())
    RTOL, ATOL = 1e-13, 1e-14
    fine = simulate(robot, accuracy_inputs())
    print("scenario accuracy, rtol/atol 1e-12 against 1e-13/1e-14:")
    print(f"  positions {np.max(np.abs(base.y - fine.y)):.2e}, velocities "
          f"{np.max(np.abs(base.v - fine.v)):.2e}, tensions {np.max(np.abs(base.lam - fine.lam)):.2e}, "
          f"IMU {np.max(np.abs(base.acc - fine.acc)):.2e}")
    return 0


def main() -> int:
    if "--check-convergence" in sys.argv[1:]:
        return check_convergence()
    robot = CableRobot()
    rng = np.random.default_rng(12345)
    fd = check_derivatives(robot, rng)

    # physics checks at the default pose
    y0, v0 = robot.consistent_state(DEFAULT_POSE)
    assert abs(y0[1] - 5.35) < 1e-12 and abs(y0[2] - 5.35) < 1e-12, y0
    static_default = static_equilibrium(robot, 16.0, 5.53, 0.0)
    expected_T = robot.p["m_p"] * robot.p["g"] / 2
    # static tensions: the winches hold still when commanded u_l = -T / k_w
    u_hold = np.array([0.0, -expected_T / robot.p["k_w"], -expected_T / robot.p["k_w"]])
    ydd0, lam0 = robot.accel(y0, v0, u_hold)
    assert np.allclose(lam0, expected_T, rtol=0, atol=1e-9), lam0
    assert np.max(np.abs(ydd0)) < 1e-12, ydd0
    assert np.allclose([static_default["F1"], static_default["F2"]], expected_T, rtol=0, atol=1e-9)
    # with u = 0 the loaded winches start to pay out: the tension at t = 0 is lower
    _, lam_free = robot.accel(y0, v0, np.zeros(3))
    assert abs(static_default["x_p"] - 16.0) < 1e-12
    static_tilted = static_equilibrium(robot, 16.0, 5.53, math.radians(5.0))
    # S1 of docs/scenarios.md: x_p,d = 15.98424, l1,d = 5.30711, l2,d = 5.39426
    assert abs(static_tilted["x_p"] - 15.98424) < 1e-5, static_tilted
    assert abs(static_tilted["l1"] - 5.30711) < 1e-5, static_tilted
    assert abs(static_tilted["l2"] - 5.39426) < 1e-5, static_tilted
    assert static_tilted["max_abs_acceleration_when_held"] < 1e-9

    # --- scenario "accuracy" ---------------------------------------------
    acc = simulate(robot, accuracy_inputs())
    table = np.column_stack(
        [acc.t, acc.y, acc.v, acc.lam, acc.energy, acc.work, acc.u, acc.phi, acc.acc]
    )
    write_csv(DATA_DIR / "plant_accuracy.csv", ACCURACY_COLUMNS, table)
    dE = acc.energy - acc.energy[0]
    balance = np.max(np.abs(dE - acc.work))
    w_scale = np.max(np.abs(acc.work))

    # --- parallelogram (a = b): l1 = l2 means delta_p = 0 --------------------
    # kinematics: a swung platform with delta_p = 0 and l1 = l2 satisfies c = 0
    par_kin = 0.0
    for phi_, L_ in zip(rng.uniform(-0.5, 0.5, 20), rng.uniform(1.0, 8.0, 20)):
        yk = np.array([16.0, L_, L_, 16.0 + L_ * math.sin(phi_), robot.p["h"] + L_ * math.cos(phi_), 0.0])
        par_kin = max(par_kin, float(np.max(np.abs(robot.c(yk)))))
    assert par_kin < 1e-13, par_kin
    # dynamics: hoisting with equal winch commands keeps l1 = l2 and delta_p = 0
    par_u = accuracy_inputs(500)
    par_u[:, 0] = 0.0
    par_u[:, 2] = par_u[:, 1]
    par = simulate(robot, par_u)
    par_delta = float(np.max(np.abs(par.y[:, 5])))
    par_dl = float(np.max(np.abs(par.y[:, 1] - par.y[:, 2])))
    assert par_delta < 1e-12 and par_dl < 1e-12, (par_delta, par_dl)

    # --- scenario S2 excitation -------------------------------------------
    sway = simulate(robot, sway_inputs())
    sway_table = np.column_stack(
        [sway.t, sway.u, sway.y, sway.lam, sway.phi, np.degrees(sway.phi)]
    )
    write_csv(DATA_DIR / "sway_excitation.csv", SWAY_COLUMNS, sway_table)
    k_max = int(np.argmax(np.abs(sway.phi)))
    phi_max_deg = float(np.degrees(abs(sway.phi[k_max])))

    # --- cable slack --------------------------------------------------------
    slack = simulate(robot, slack_inputs())
    below = np.nonzero(slack.lam[:, 0] < robot.p["tension_min"])[0]
    slack_first = float(slack.t[below[0]]) if len(below) else None

    summary = {
        "parameters": robot.p,
        "pose": DEFAULT_POSE,
        "derivative_checks": fd,
        "static_default": static_default,
        "static_tilted_5deg": static_tilted,
        "accuracy": {
            "n_rows": len(acc.t),
            "drift_position_max": acc.drift_pos,
            "drift_velocity_max": acc.drift_vel,
            "residual_after_projection_max": acc.residual_after,
            "energy_work_balance_max": balance,
            "work_abs_max": w_scale,
            "energy_change_abs_max": float(np.max(np.abs(dE))),
        },
        "parallelogram": {
            "kinematic_residual_max": par_kin,
            "hoisting_max_abs_delta_p": par_delta,
            "hoisting_max_abs_l1_minus_l2": par_dl,
        },
        "sway": {
            "phi_max_deg": phi_max_deg,
            "t_at_max": float(sway.t[k_max]),
            "drift_position_max": sway.drift_pos,
        },
        "slack": {
            "description": "u_l1 = 2 m/s for 0.1 <= t < 0.6 s, 0..1 s",
            "first_time_F1_below_tension_min": slack_first,
            "F1_min": float(np.min(slack.lam[:, 0])),
            "F2_min": float(np.min(slack.lam[:, 1])),
            "all_finite": bool(np.all(np.isfinite(slack.y)) and np.all(np.isfinite(slack.lam))),
        },
    }
    with open(DATA_DIR / "reference_summary.json", "w") as f:
        json.dump(summary, f, indent=2, sort_keys=True)
        f.write("\n")

    print("cable robot reference solution")
    print(f"  derivative checks (FD): C {fd['jacobian_fd_error']:.2e}, "
          f"Cdot*y' {fd['cdot_fd2_error']:.2e} / {fd['cdot_fd1_error']:.2e}")
    print(f"  static tensions at the default pose: F1 = {lam0[0]:.6f} N, F2 = {lam0[1]:.6f} N "
          f"(m_p g / 2 = {expected_T:.6f} N)")
    print(f"  tensions at the default pose at t = 0 with u = 0 (winches start to yield): "
          f"{lam_free[0]:.6f} N")
    print(f"  static pose at delta_p = 5 deg: x_p = {static_tilted['x_p']:.6f}, "
          f"l1 = {static_tilted['l1']:.6f}, l2 = {static_tilted['l2']:.6f}, "
          f"F1 = {static_tilted['F1']:.4f} N, F2 = {static_tilted['F2']:.4f} N")
    print(f"  accuracy: max constraint residual before projection {acc.drift_pos:.2e} m "
          f"(velocity {acc.drift_vel:.2e} m/s), after {acc.residual_after:.2e} m")
    print(f"  accuracy: max |dE - W| = {balance:.3e} J, max |W| = {w_scale:.4f} J, "
          f"relative {balance / w_scale:.2e}")
    print(f"  parallelogram: |c| = {par_kin:.1e} m at l1 = l2, delta_p = 0; hoisting with "
          f"u_l1 = u_l2: max |delta_p| = {par_delta:.1e} rad, max |l1 - l2| = {par_dl:.1e} m")
    print(f"  sway (S2 excitation): largest |phi| = {phi_max_deg:.4f} deg at t = {sway.t[k_max]:.2f} s")
    print(f"  slack: F1 < tension_min first at t = {slack_first} s, min F1 = "
          f"{summary['slack']['F1_min']:.1f} N")
    print(f"  wrote {', '.join(p.name for p in sorted(DATA_DIR.iterdir()))}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
