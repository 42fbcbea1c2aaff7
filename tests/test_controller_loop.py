"""Plant and controller coupled (controller first, then the plant, 10 ms):
the defaults hold the platform still; manual commands and `enable`; the
reference law of the inverse model; communication steps that are multiples
and divisors of the sample time Ts give the same trajectory (and, with the
noise on, the same readings at the same instants), others are
refused with a message or handled.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from cablerobot.cosim import cosimulate
from cablerobot.testing import FMI2_ERROR, NO_NOISE, S3_CONTROLLER, S3_PLANT, H

PLANT_OUT = ["s", "l1", "l2", "x_p", "z_p", "delta_p", "v_x_p", "F1", "F2", "phi"]
CTRL_OUT = ["u_s", "u_l1", "u_l2", "u_s_ff", "x_p_d", "z_p_d", "delta_p_d", "v_x_p_d", "v_z_p_d", "x_p_est", "z_p_est"]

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
def baseline(make_plant, make_controller):
    """S3 with the LTV controller over T_STEPS at h = Ts = 10 ms."""
    p = make_plant("baseline_plant").initialize(S3_PLANT)
    c = make_controller("baseline_controller").initialize(S3_CONTROLLER)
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
    assert dx < 5.0, f"x_p drifts by {dx:.3f} mm"
    assert dz < 5.0, f"z_p drifts by {dz:.3f} mm"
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


def s3_quiet(new_pair, h, ts=H, t_end=T_STEPS):
    """S3 (LTV) without sensor noise (so that runs differ only by the step
    size, not by the noise drawn at different instants), Ts = ts."""
    p, c = new_pair({**S3_PLANT, **NO_NOISE}, {**S3_CONTROLLER, "Ts": ts})
    r = cosimulate(p, c, t_end, h, PLANT_OUT, CTRL_OUT)
    p.free()
    c.free()
    return r


def deviation(a, b):
    a, b = common_grid(a), common_grid(b)
    return float(np.max(np.hypot(a["x_p"] - b["x_p"], a["z_p"] - b["z_p"])))


@pytest.fixture(scope="module")
def quiet_baseline(make_plant, make_controller):
    p = make_plant("quiet_plant").initialize({**S3_PLANT, **NO_NOISE})
    c = make_controller("quiet_controller").initialize(S3_CONTROLLER)
    try:
        return cosimulate(p, c, T_STEPS, H, PLANT_OUT, CTRL_OUT)
    finally:
        p.free()
        c.free()


@pytest.mark.parametrize("h", [0.005, 0.0025])
def test_divisors_of_ts_give_the_same_trajectory(new_pair, quiet_baseline, h):
    """The samples fall on the same instants with the same inputs: the runs
    agree to the plant's integration accuracy."""
    r = s3_quiet(new_pair, h)
    dev = deviation(quiet_baseline, r)
    print(f"\nh = {h}: largest deviation from the 10 ms run {dev:.3e} m")
    assert dev < 1e-6, f"h = {h}: trajectory differs from the 10 ms run by {1000 * dev:.3f} mm"


SENSORS = ["s_meas", "l1_meas", "l2_meas", "F1_meas", "F2_meas", "acc_x_meas", "acc_z_meas", "omega_meas"]
T_NOISY = 3.0  # length of the runs with noise, s


@pytest.fixture(scope="module")
def noisy_runs(make_plant, make_controller):
    """S3 (LTV) with the sensor noise on at h = 10, 5 and 2.5 ms."""
    runs = {}
    for h in [H, 0.005, 0.0025]:
        p = make_plant(f"noisy_plant_{h}").initialize(S3_PLANT)
        c = make_controller(f"noisy_controller_{h}").initialize(S3_CONTROLLER)
        try:
            runs[h] = cosimulate(p, c, T_NOISY, h, SENSORS + ["s"], ["u_s", "u_l1", "u_l2"])
        finally:
            p.free()
            c.free()
    return runs


def at_samples(r):
    """The rows at the sensors' samples, every 10 ms."""
    k = np.round(np.arange(0, T_NOISY - 1e-9, H) / (r["t"][1] - r["t"][0])).astype(int)
    return {n: v[k] for n, v in r.items()}


@pytest.mark.parametrize("h", [0.005, 0.0025])
def test_divisors_of_ts_give_the_same_readings_with_noise(noisy_runs, h):
    """The noise of a sensor sample is a function of the seed and the
    sample's index: at the same instants the readings, and so the commands,
    agree to the plant's integration accuracy whatever the step."""
    a, b = at_samples(noisy_runs[H]), at_samples(noisy_runs[h])
    noise = np.std(a["s_meas"] - a["s"])
    assert 0.5e-4 < noise < 2e-4, f"the trolley encoder's noise is {noise:.3g} m, not about 1e-4 m: is the noise on?"
    for n in SENSORS + ["u_s", "u_l1", "u_l2"]:
        dev = float(np.max(np.abs(a[n] - b[n])))
        scale = max(1.0, float(np.max(np.abs(a[n]))))
        print(f"h = {h}: {n} differs by {dev:.2e} at most")
        assert dev <= 1e-6 * scale, f"h = {h}: {n} differs from the 10 ms run by {dev:.3g}"


@pytest.mark.parametrize("h", [0.02, 0.05])
def test_multiples_of_ts_track_like_a_loop_sampled_at_h(new_pair, quiet_baseline, h):
    """A multiple h of Ts exchanges values only every h; the best such a loop
    can do is what the controller sampled at Ts = h does. The run with
    Ts = 0.01 must stay as close to the 10 ms run as that one (factor 2 +
    1 mm), its observer must keep its accuracy (the samples inside a step get
    no new inputs), and it must converge."""
    r = s3_quiet(new_pair, h)
    ref = s3_quiet(new_pair, h, ts=h)
    dev, dev_ref = deviation(quiet_baseline, r), deviation(quiet_baseline, ref)
    est = np.max(np.hypot(r["x_p_est"] - r["x_p"], r["z_p_est"] - r["z_p"]))
    est_ref = np.max(np.hypot(quiet_baseline["x_p_est"] - quiet_baseline["x_p"],
                              quiet_baseline["z_p_est"] - quiet_baseline["z_p"]))  # fmt: skip
    end = math.hypot(r["x_p"][-1] - r["x_p_d"][-1], r["z_p"][-1] - r["z_p_d"][-1])
    print(f"\nh = {h}, Ts = 0.01: deviation from the 10 ms run {1000 * dev:.2f} mm (Ts = h: {1000 * dev_ref:.2f} mm); "
          f"largest estimate error {1000 * est:.2f} mm (10 ms run: {1000 * est_ref:.2f} mm); "
          f"error at {T_STEPS} s {1000 * end:.2f} mm")  # fmt: skip
    assert np.all(np.isfinite(r["u_s"]))
    assert end < 0.05, f"h = {h}: still {100 * end:.1f} cm off the reference at {T_STEPS} s"
    assert dev <= 2 * dev_ref + 1e-3, (
        f"h = {h}: {1000 * dev:.1f} mm from the 10 ms run, the loop sampled at Ts = h only {1000 * dev_ref:.1f} mm"
    )
    assert est <= 3 * est_ref + 1e-3, (
        f"h = {h}: the observer's position error grows to {1000 * est:.1f} mm ({1000 * est_ref:.2f} mm at h = Ts)"
    )


@pytest.mark.parametrize("h", [0.005, 0.0025])
def test_commands_are_held_between_samples(new_pair, h):
    r = s3_run(new_pair, h, t_end=2.0)
    per = int(round(H / h))
    u = r["u_s"].reshape(-1, per)
    assert np.all(u == u[:, :1]), f"h = {h}: the command changes between the samples at k * Ts"
    assert np.any(np.diff(u[:, 0]) != 0), "the command never changes"


def test_step_that_is_neither_multiple_nor_divisor(new_pair, quiet_baseline):
    """h = 0.007 s: refused with fmi2Error and a message, or handled: the
    loop then stays within 1 cm of the 10 ms run."""
    p, c = new_pair({**S3_PLANT, **NO_NOISE}, S3_CONTROLLER)
    try:
        r = cosimulate(p, c, 7.7, 0.007, PLANT_OUT, CTRL_OUT)
    except FMICallException as e:
        assert e.status == FMI2_ERROR, f"expected fmi2Error, got status {e.status}"
        text = c.log_text(FMI2_ERROR)
        assert any(k in text for k in ["Ts", "step", "communicationStepSize"]), (
            f"refused without a message about the step size; logged:\n{c.log_text()}"
        )
        print(f"\nh = 0.007 refused: {text}")
        return
    t = np.arange(0.0, 7.7, 0.07)
    dev = np.max(np.hypot(np.interp(t, r["t"], r["x_p"]) - np.interp(t, quiet_baseline["t"], quiet_baseline["x_p"]),
                          np.interp(t, r["t"], r["z_p"]) - np.interp(t, quiet_baseline["t"], quiet_baseline["z_p"])))  # fmt: skip
    print(f"\nh = 0.007 handled: {1000 * dev:.2f} mm from the 10 ms run; logged: {c.log_text()}")
    assert dev < 0.01, f"h = 0.007: {1000 * dev:.1f} mm from the 10 ms run"
