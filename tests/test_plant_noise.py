"""Sensor noise: seeded, reproducible bit for bit, with the configured
standard deviations, and switched off by sigmas 0.

The still runs hold the platform at the default pose with the winch commands
that cancel the drive droop (u_l = -m_p g / (2 k_w)), so the true
accelerations are (0, g) and every sensor error is pure noise.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from cablerobot.testing import NO_NOISE, PARAMETERS, run_zoh, static_hold_inputs

N_STILL = 2000  # 20 s at 10 ms
G = 9.81

MEAS = ["s_meas", "l1_meas", "l2_meas", "F1_meas", "F2_meas", "acc_x_meas", "acc_z_meas", "omega_meas"]
EXACT = ["s", "l1", "l2", "F1", "F2", "omega_p", "x_p", "z_p", "delta_p", "v_x_p", "v_z_p"]
NAMES = MEAS + EXACT

# sensor -> (exact counterpart or constant, sigma parameter)
SENSORS = {
    "s_meas": ("s", "sigma_encoder"),
    "l1_meas": ("l1", "sigma_encoder"),
    "l2_meas": ("l2", "sigma_encoder"),
    "F1_meas": ("F1", "sigma_force"),
    "F2_meas": ("F2", "sigma_force"),
    "acc_x_meas": (0.0, "sigma_acc"),
    "acc_z_meas": (G, "sigma_acc"),
    "omega_meas": ("omega_p", "sigma_gyro"),
}


def still_run(new_plant, summary, params=None, n=N_STILL):
    p = new_plant().initialize(params or {})
    out = run_zoh(p, static_hold_inputs(summary["static_default"], n), NAMES)
    p.free()
    return {name: out[:, i] for i, name in enumerate(NAMES)}


def errors(run, sensor):
    exact, _ = SENSORS[sensor]
    ref = run[exact] if isinstance(exact, str) else exact
    return run[sensor] - ref


@pytest.fixture(scope="module")
def seed1_runs(make_plant, reference_summary):
    runs = []
    for _ in range(2):
        p = make_plant()
        try:
            p.initialize({"noise_seed": 1})
            out = run_zoh(p, static_hold_inputs(reference_summary["static_default"], N_STILL), NAMES)
        finally:
            p.free()
        runs.append({name: out[:, i] for i, name in enumerate(NAMES)})
    return runs


def test_same_seed_is_bit_identical(seed1_runs):
    a, b = seed1_runs
    for name in NAMES:
        assert a[name].tobytes() == b[name].tobytes(), f"{name} differs between two runs with noise_seed = 1"


def test_different_seed_differs_but_not_the_true_state(new_plant, reference_summary, seed1_runs):
    a = seed1_runs[0]
    c = still_run(new_plant, reference_summary, {"noise_seed": 2}, n=200)
    for name in MEAS:
        differ = np.count_nonzero(a[name][:201] != c[name])
        assert differ > 190, f"{name}: only {differ} of 201 samples differ between seeds 1 and 2"
    for name in EXACT:  # noise must not feed back into the dynamics
        assert a[name][:201].tobytes() == c[name].tobytes(), name


@pytest.mark.parametrize("sensor", sorted(SENSORS))
def test_noise_statistics_default_sigmas(seed1_runs, sensor):
    _, sigma_name = SENSORS[sensor]
    sigma = PARAMETERS[sigma_name][0]
    e = errors(seed1_runs[0], sensor)
    n = len(e)
    std = float(np.std(e, ddof=1))
    # sample std of n normal draws: relative standard error 1 / sqrt(2 (n - 1)); 5 of them
    assert abs(std / sigma - 1.0) < 5.0 / math.sqrt(2 * (n - 1)), f"{sensor}: std {std:.4g}, {sigma_name} {sigma:g}"
    assert abs(float(np.mean(e))) < 5.0 * sigma / math.sqrt(n), f"{sensor}: mean {np.mean(e):.3g}"
    # white: successive samples uncorrelated
    r1 = float(np.corrcoef(e[:-1], e[1:])[0, 1])
    assert abs(r1) < 5.0 / math.sqrt(n), f"{sensor}: lag-1 autocorrelation {r1:.3f}"


def test_sensors_are_mutually_independent(seed1_runs):
    run = seed1_runs[0]
    n = len(run["F1"])
    e = np.array([errors(run, s) / PARAMETERS[SENSORS[s][1]][0] for s in sorted(SENSORS)])
    corr = np.corrcoef(e)
    off = corr[~np.eye(len(SENSORS), dtype=bool)]
    assert np.max(np.abs(off)) < 5.0 / math.sqrt(n), np.round(corr, 3)


def test_sigma_parameters_are_used(new_plant, reference_summary):
    """A changed sigma changes the spread (nothing hard-coded)."""
    params = {"sigma_force": 2.0, "sigma_encoder": 1e-3, "sigma_acc": 0.1, "sigma_gyro": 0.01}
    run = still_run(new_plant, reference_summary, params)
    n = len(run["F1"])
    for sensor, (_, sigma_name) in SENSORS.items():
        std = float(np.std(errors(run, sensor), ddof=1))
        assert abs(std / params[sigma_name] - 1.0) < 5.0 / math.sqrt(2 * (n - 1)), (sensor, std)


def test_zero_sigmas_give_exact_values(new_plant, reference_summary):
    run = still_run(new_plant, reference_summary, NO_NOISE, n=300)
    for sensor, (exact, _) in SENSORS.items():
        if isinstance(exact, str):
            assert run[sensor].tobytes() == run[exact].tobytes(), f"{sensor} != {exact} with sigmas 0"
        else:
            assert np.max(np.abs(run[sensor] - exact)) < 1e-9, sensor
