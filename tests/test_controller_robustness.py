"""The controller wherever it is wired: told only the reference, started
next to a plant somewhere else, left alone with its inputs never set,
sensors unplugged for a second, a single wrong reading, a heavier platform
than it assumes, and both FMUs alone in fmpy's own master. It must keep its
head, command nothing dangerous, say what is wrong in a few log lines, and
never end the co-simulation with an error.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from cablerobot.cosim import cosimulate
from cablerobot.scenarios import s3_tracking
from cablerobot.testing import FMI2_WARNING, H

PLANT_OUT = ["s", "l1", "l2", "x_p", "z_p", "delta_p", "F1", "F2", "cable_slack"]
CTRL_OUT = ["u_s", "u_l1", "u_l2", "x_p_d", "z_p_d", "x_p_est", "z_p_est", "estimate_valid", "saturated"]
U_MAX = np.array([2.0, 1.0, 1.0])


def s3(new_pair, controller: int, plant_extra=None, readings=None, t_end=s3_tracking.T_END, seed=1):
    """S3 as `cablerobot.scenarios.s3_tracking` scripts it: the controller is told only the reference."""
    p, c = new_pair({**s3_tracking.PLANT_PARAMS, "noise_seed": seed, **(plant_extra or {})},
                    s3_tracking.controller_parameters(controller))  # fmt: skip
    r = cosimulate(p, c, t_end, H, PLANT_OUT, CTRL_OUT, readings=readings)
    r["warnings"] = [str(x) for x in p.logs(FMI2_WARNING) + c.logs(FMI2_WARNING)]
    return r


def error(r):
    return np.hypot(r["x_p"] - r["x_p_d"], r["z_p"] - r["z_p_d"])


def commands(r):
    return np.column_stack([r["u_s"], r["u_l1"], r["u_l2"]])


def late(r):
    return float(np.max(error(r)[r["t"] >= 15.0 - 1e-9]))


@pytest.fixture(scope="module")
def told_only_the_reference(make_plant, make_controller):
    runs = {}
    for label, mode in [("LTI", 1), ("LTV", 2)]:
        p = make_plant(f"p_{label}").initialize(s3_tracking.PLANT_PARAMS)
        c = make_controller(f"c_{label}").initialize(
            s3_tracking.controller_parameters(mode))
        try:
            runs[label] = cosimulate(p, c, s3_tracking.T_END, H, PLANT_OUT, CTRL_OUT)
            runs[label]["J"] = None
        finally:
            p.free()
            c.free()
    return runs


@pytest.mark.parametrize("label", ["LTI", "LTV"])
def test_s3_with_the_controller_told_only_the_reference(told_only_the_reference, label):
    r = told_only_the_reference[label]
    e = late(r)
    valid_from = r["t"][np.argmax(r["estimate_valid"])]
    print(f"\n{label}: largest error 15-20 s {1000 * e:.2f} mm, RMS {100 * np.sqrt(np.mean(error(r) ** 2)):.2f} cm, "
          f"estimate valid from t = {valid_from:.2f} s")  # fmt: skip
    assert e < 0.005, f"{label}: {1000 * e:.2f} mm at 15-20 s"
    assert not np.any(r["cable_slack"]), "a cable went slack"
    assert valid_from <= 0.1, f"the estimate settles late, at {valid_from} s"
    assert np.all(r["estimate_valid"][r["t"] >= 0.1]), "the estimate became invalid in mid-run"


@pytest.mark.parametrize(
    "case,start",
    [
        ("trolley and platform 0.3 m along the rail", {"s_start": 16.3, "x_p_start": 16.3}),
        ("platform swung out by 0.3 m", {"x_p_start": 16.3}),
    ],
)
def test_defaults_bring_a_plant_started_elsewhere_to_the_default_pose(new_pair, case, start):
    p, c = new_pair({"noise_seed": 1, **start}, {})
    r = cosimulate(p, c, 20.0, H, PLANT_OUT, CTRL_OUT)
    end = r["t"] >= 19.0
    dx = 1000 * np.max(np.abs(r["x_p"][end] - 16.0))
    dz = 1000 * np.max(np.abs(r["z_p"][end] - 5.53))
    print(f"\n{case}: after 19-20 s |x_p - 16| <= {dx:.2f} mm, |z_p - 5.53| <= {dz:.2f} mm")
    assert dx < 5.0 and dz < 5.0
    assert np.all(np.abs(commands(r)) <= U_MAX + 1e-12)
    assert not np.any(r["cable_slack"])


def test_the_controller_alone_with_its_inputs_never_set(new_controller):
    """What a compliance checker or a half-wired diagram does: 10 s with
    every input at its start value 0."""
    c = new_controller(logging_on=True)
    c.initialize({})
    outs = ["u_s", "u_l1", "u_l2", "x_p_est"]
    for k in range(1000):
        c.step(k * H)  # raises on any status above warning
        assert np.all(c.get(outs[:3]) == 0.0), f"t = {k * H}: commands {c.get(outs[:3])}"
        assert not c.get_bool("estimate_valid")
        assert all(math.isfinite(x) for x in c.get(outs))
    c.slave.terminate()
    # With debug logging on every FMI call is traced under logCalls; the
    # rest is what the controller has to say.
    lines = [x for x in c.logs() if x.category != "logCalls"]
    print(f"\n{len(lines)} log lines in 10 s:\n  " + "\n  ".join(str(x) for x in lines))
    assert len(lines) <= 20
    warnings = c.logs(FMI2_WARNING)
    assert any("implausible" in str(w) and "l1_meas = 0" in str(w) for w in warnings), warnings
    assert all(w.status == FMI2_WARNING for w in warnings), "no error"


def test_unplugged_sensors_for_a_second_in_mid_move(new_pair):
    """All readings 0 for t in [5, 6) s (in the middle of S3's move), then
    back. The platform stays within 5 cm of the reference from the dropout
    on (the first seconds belong to S3's initial disturbance)."""

    def unplug(k, values):
        if 500 <= k < 600:
            values[:] = 0.0

    for label, mode in [("LTI", 1), ("LTV", 2)]:
        clean = s3(new_pair, mode)
        r = s3(new_pair, mode, readings=unplug)
        e = error(r)
        u = commands(r)
        est = np.hypot(r["x_p_est"] - r["x_p"], r["z_p_est"] - r["z_p"])
        after = r["t"] >= 6.0 - 1e-9
        from_dropout = r["t"] >= 5.0 - 1e-9
        blind = from_dropout & ~after
        back = np.argmax(after & r["estimate_valid"] & (est < 0.005))
        moved = np.hypot(r["x_p"] - clean["x_p"], r["z_p"] - clean["z_p"])
        print(f"\n{label}: from the dropout on: largest error {100 * np.max(e[from_dropout]):.2f} cm "
              f"(without the dropout {100 * np.max(error(clean)[from_dropout]):.2f} cm), "
              f"largest deviation from the run without it {100 * np.max(moved):.2f} cm; "
              f"estimate error while blind up to {100 * np.max(est[blind]):.2f} cm, "
              f"within 5 mm again {r['t'][back] - 6.0:.2f} s after the sensors return")  # fmt: skip
        assert np.max(e[from_dropout]) < 0.05, f"{label}: {100 * np.max(e[from_dropout]):.1f} cm from the reference"
        assert np.all(np.abs(u) <= U_MAX + 1e-12) and np.all(np.isfinite(u))
        assert np.all(r["estimate_valid"][blind]), "a 1 s dropout is bridged by the prediction"
        assert r["t"][back] - 6.0 < 0.5, f"{label}: no recovery"
        assert late(r) < 0.005
        assert any("implausible" in w for w in r["warnings"])


@pytest.fixture(scope="module")
def s3_clean_and_noise(make_plant, make_controller):
    """S3 LTV with seeds 1 and 2: the command's spread due to sensor noise."""
    runs = []
    for seed in (1, 2):
        p = make_plant(f"pn{seed}").initialize({**s3_tracking.PLANT_PARAMS, "noise_seed": seed})
        c = make_controller(f"cn{seed}").initialize(s3_tracking.controller_parameters(2))
        try:
            runs.append(cosimulate(p, c, 14.0, H, PLANT_OUT, CTRL_OUT))
        finally:
            p.free()
            c.free()
    return runs


@pytest.mark.parametrize("sensor", range(8))
def test_one_reading_off_by_ten_is_ignored(new_pair, s3_clean_and_noise, sensor):
    clean, other = s3_clean_and_noise
    k_bad = 1200  # t = 12 s

    def off(k, values):
        if k == k_bad:
            values[sensor] *= 10.0

    r = s3(new_pair, 2, readings=off, t_end=14.0)
    window = (r["t"] >= 12.0 - 1e-9) & (r["t"] < 13.0)
    moved = np.max(np.abs(commands(r)[window] - commands(clean)[window]))
    noise = np.std(commands(clean)[window] - commands(other)[window]) / math.sqrt(2)
    print(f"\nsensor {sensor}: the command moved by {moved:.2e} m/s; noise moves it by {noise:.2e} m/s")
    assert moved < noise


def test_a_platform_20_percent_heavier_than_the_controller_assumes(new_pair):
    for label, mode in [("LTI", 1), ("LTV", 2)]:
        r = s3(new_pair, mode, plant_extra={"m_p": 1.2 * 18.9})
        print(f"\n{label}, m_p + 20 %: largest error 15-20 s {1000 * late(r):.2f} mm; "
              f"{len(r['warnings'])} warnings: {r['warnings'][:2]}")  # fmt: skip
        assert late(r) < 0.01
        assert not np.any(r["cable_slack"])


@pytest.mark.parametrize("which", ["plant", "controller"])
def test_each_fmu_alone_runs_its_default_experiment_in_fmpy(plant_path, controller_path, which):
    path = plant_path if which == "plant" else controller_path
    messages = []

    def logger(component, instanceName, status, category, message):
        messages.append((status, category.decode(), message.decode()))

    result = simulate_fmu(str(path), fmi_type="CoSimulation", logger=logger, debug_logging=False)
    warnings = [m for m in messages if m[0] >= FMI2_WARNING]
    print(f"\n{which}: {len(result)} rows to t = {result['time'][-1]} s, warnings: {warnings}")
    assert result["time"][-1] == pytest.approx(20.0)
    if which == "plant":
        assert warnings == []
        assert np.all(np.isfinite(result["x_p"]))
    else:
        # Its sensors read 0: refused from the start, still so at the end.
        assert len(warnings) == 2, warnings
        assert "implausible" in warnings[0][2] and "still present" in warnings[1][2]
        assert np.all(result["u_s"] == 0.0)
