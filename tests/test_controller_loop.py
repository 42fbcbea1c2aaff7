"""Plant and controller coupled (controller first, then the plant, 10 ms):
the defaults hold the platform still; manual commands and `enable`; the
reference law of the inverse model; communication steps that are multiples
and divisors of the sample time Ts give the same trajectory, others are
refused with a message or handled.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fmpy.fmi1 import FMICallException

from conftest import FMI2_ERROR, H
from fmus import cosimulate
from test_controller_interface import (  # noqa: F401  (fixtures)
    controller_md,
    controller_path,
    controller_unzipdir,
    new_pair,
    plant_md,
    plant_unzipdir,
    q_r,
)

PLANT_OUT = ["s", "l1", "l2", "x_p", "z_p", "delta_p", "v_x_p", "F1", "F2", "phi"]
CTRL_OUT = ["u_s", "u_l1", "u_l2", "u_s_ff", "x_p_d", "z_p_d", "delta_p_d", "v_x_p_d", "v_z_p_d", "x_p_est", "z_p_est"]

S3_START = {"s_start": 4.0, "x_p_start": 4.0, "z_p_start": 4.0, "v_x_p_start": -0.5}
S3_PLANT = {**S3_START, "noise_seed": 1}
S3_CONTROLLER = {
    "model_variant": 0,
    "controller": 2,
    **S3_START,
    "x_p_d_start": 4.0,
    "z_p_d_start": 4.0,
    "x_p_d_end": 6.0,
    "z_p_d_end": 6.0,
    "t_ref_start": 0.0,
    "t_ref_duration": 10.0,
    **q_r([1, 1, 1, 10, 10, 10, 0.1, 0.1, 0.1, 1, 1, 1], [1, 1, 1]),
}
T_STEPS = 8.0  # length of the step-size comparison runs, s


def sigma(tau):
    tau = np.clip(tau, 0.0, 1.0)
    return 126 * tau**5 - 420 * tau**6 + 540 * tau**7 - 315 * tau**8 + 70 * tau**9


def dsigma(tau):
    inside = (tau > 0) & (tau < 1)
    tau = np.clip(tau, 0.0, 1.0)
    return np.where(inside, 630 * tau**4 - 2520 * tau**5 + 3780 * tau**6 - 2520 * tau**7 + 630 * tau**8, 0.0)


def s3_run(new_pair, h, t_end=T_STEPS, controller=2):
    p, c = new_pair(S3_PLANT, {**S3_CONTROLLER, "controller": controller})
    r = cosimulate(p, c, t_end, h, PLANT_OUT, CTRL_OUT)
    p.free()
    c.free()
    return r


@pytest.fixture(scope="module")
def baseline(plant_unzipdir, plant_md, controller_unzipdir, controller_md):
    """S3 with the LTV controller over T_STEPS at h = Ts = 10 ms."""
    from conftest import Plant

    p = Plant(plant_unzipdir, plant_md, name="baseline_plant").initialize(S3_PLANT)
    c = Plant(controller_unzipdir, controller_md, name="baseline_controller").initialize(S3_CONTROLLER)
    try:
        return cosimulate(p, c, T_STEPS, H, PLANT_OUT, CTRL_OUT)
    finally:
        p.free()
        c.free()


# ---------------------------------------------------------------------------
# Defaults: the platform is held still
# ---------------------------------------------------------------------------


def test_defaults_hold_the_platform_still(new_pair):
    p, c = new_pair()  # all defaults (plant noise on, seed 1)
    r = cosimulate(p, c, 20.0, H, PLANT_OUT, CTRL_OUT)
    dx = 1000 * np.max(np.abs(r["x_p"] - 16.0))
    dz = 1000 * np.max(np.abs(r["z_p"] - 5.53))
    dd = math.degrees(np.max(np.abs(r["delta_p"])))
    print(f"\nheld still 20 s: |x_p - 16| <= {dx:.3f} mm, |z_p - 5.53| <= {dz:.3f} mm, |delta_p| <= {dd:.4f} deg")
    assert dx < 3.0, f"x_p drifts by {dx:.3f} mm"
    assert dz < 3.0, f"z_p drifts by {dz:.3f} mm"
    assert dd < 0.1, f"delta_p moves by {dd:.4f} deg"
    for n in ["u_s", "u_l1", "u_l2"]:
        assert np.all(np.isfinite(r[n])), n
    assert np.min(r["F1"]) > 1.0 and np.min(r["F2"]) > 1.0, "a cable went slack"


def test_manual_commands_pass_through_while_disabled(new_pair):
    p, c = new_pair()
    events = {0: [(c, {"enable": False, "u_s_manual": 0.1, "u_l1_manual": 0.02, "u_l2_manual": -0.01})],
              100: [(c, {"enable": True})]}  # fmt: skip
    r = cosimulate(p, c, 3.0, H, PLANT_OUT, CTRL_OUT, events=events)
    off = r["t"] < 1.0 - 1e-9
    assert np.all(r["u_s"][off] == 0.1), "u_s is not the manual command while enable = false"
    assert np.all(r["u_l1"][off] == 0.02) and np.all(r["u_l2"][off] == -0.01)
    assert r["s"][100] == pytest.approx(16.0 + 0.1, abs=0.01), "the trolley did not follow the manual command"
    on = r["t"] >= 1.0 - 1e-9
    assert np.max(np.abs(r["u_s"][on] - 0.1)) > 0.05, "the controller did not take over when enabled"


# ---------------------------------------------------------------------------
# The reference of the inverse model (S3)
# ---------------------------------------------------------------------------


def test_desired_position_follows_the_degree_9_law(baseline):
    t = baseline["t"]
    # outputs read after doStep(t_k): the sample at t_k, or already t_k + h
    errs = {}
    for shift in (0.0, H):
        tau = (t + shift) / 10.0
        errs[shift] = max(
            np.max(np.abs(baseline["x_p_d"] - (4 + 2 * sigma(tau)))),
            np.max(np.abs(baseline["z_p_d"] - (4 + 2 * sigma(tau)))),
        )
    shift = min(errs, key=errs.get)
    print(f"\nx_p_d, z_p_d against 4 + 2 sigma(t/10): {errs} (best alignment t_k + {shift})")
    assert errs[shift] < 1e-9, f"desired position differs from the degree-9 law by {errs[shift]:.3e} m"
    tau = (t + shift) / 10.0
    v = 2 * dsigma(tau) / 10.0
    assert np.max(np.abs(baseline["v_x_p_d"] - v)) < 1e-8
    assert np.max(np.abs(baseline["v_z_p_d"] - v)) < 1e-8


# ---------------------------------------------------------------------------
# Communication step sizes
# ---------------------------------------------------------------------------


def common_grid(r, dt=0.1):
    k = np.round(np.arange(0, T_STEPS - 1e-9, dt) / (r["t"][1] - r["t"][0])).astype(int)
    return {n: v[k] for n, v in r.items()}


# largest allowed deviation of (x_p, z_p) from the 10 ms run, m. Divisors of
# Ts sample at the same instants with the same inputs: only the sensor noise
# drawn at the extra points differs. Multiples hold each command longer (the
# second sample inside a step sees the inputs of the step's start), which
# acts like a delay of up to h - Ts on the 0.5 m/s initial disturbance.
STEP_TOLERANCE = {0.005: 0.002, 0.0025: 0.002, 0.02: 0.01, 0.05: 0.04}


@pytest.mark.parametrize("h", [0.02, 0.05, 0.005, 0.0025])
def test_multiples_and_divisors_of_ts_give_the_same_trajectory(new_pair, baseline, h):
    r = s3_run(new_pair, h)
    a, b = common_grid(baseline), common_grid(r)
    dev = np.max(np.hypot(a["x_p"] - b["x_p"], a["z_p"] - b["z_p"]))
    tilt = math.degrees(np.max(np.abs(a["delta_p"] - b["delta_p"])))
    end = math.hypot(r["x_p"][-1] - r["x_p_d"][-1], r["z_p"][-1] - r["z_p_d"][-1])
    print(f"\nh = {h}: largest deviation from the 10 ms run {1000 * dev:.3f} mm, tilt {tilt:.4f} deg, "
          f"error at {T_STEPS} s {1000 * end:.3f} mm")  # fmt: skip
    assert dev < STEP_TOLERANCE[h], f"h = {h}: trajectory differs from the 10 ms run by {1000 * dev:.2f} mm"
    assert np.all(np.isfinite(r["u_s"]))


@pytest.mark.parametrize("h", [0.005, 0.0025])
def test_commands_are_held_between_samples(new_pair, h):
    r = s3_run(new_pair, h, t_end=2.0)
    per = int(round(H / h))
    u = r["u_s"].reshape(-1, per)
    assert np.all(u == u[:, :1]), f"h = {h}: the command changes between the samples at k * Ts"
    assert np.any(np.diff(u[:, 0]) != 0), "the command never changes"


def test_step_that_is_neither_multiple_nor_divisor(new_pair):
    """h = 0.007 s: refused with fmi2Error and a message, or handled (the
    loop still tracks)."""
    p, c = new_pair(S3_PLANT, S3_CONTROLLER)
    try:
        r = cosimulate(p, c, 4.9, 0.007, PLANT_OUT, CTRL_OUT)
    except FMICallException as e:
        assert e.status == FMI2_ERROR, f"expected fmi2Error, got status {e.status}"
        text = c.log_text(FMI2_ERROR)
        assert any(k in text for k in ["Ts", "step", "communicationStepSize"]), (
            f"refused without a message about the step size; logged:\n{c.log_text()}"
        )
        print(f"\nh = 0.007 refused: {text}")
        return
    e = np.hypot(r["x_p"] - r["x_p_d"], r["z_p"] - r["z_p_d"])
    print(f"\nh = 0.007 handled: largest position error {100 * np.max(e):.2f} cm")
    assert np.all(np.isfinite(e)) and np.max(e[r["t"] > 3.0]) < 0.1
