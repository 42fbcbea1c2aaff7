"""The plant against the independent reference solution
(`cablerobot.reference`, data in tests/reference/data/).

Scenario "accuracy": default parameters and pose, sigmas 0, inputs
u_s = 0.3 sin(0.7 t), u_l1 = 0.05 sin(0.5 t), u_l2 = -0.04 sin(0.9 t + 0.3)
sampled at t_k = k * 0.01 and held over each step, 0..20 s. The inputs are
taken from the CSV itself, so FMU and reference see identical numbers.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from cablerobot.testing import (
    EXTRA_OUTPUTS,
    NO_NOISE,
    POSITIONS,
    REPORT_DIR,
    VELOCITIES,
    H,
    load_csv,
    run_zoh,
    static_hold_inputs,
)

POSITION_TOL = 1e-6  # m (and rad for delta_p)
VELOCITY_TOL = 1e-5  # m/s, rad/s
FORCE_TOL = 1e-3  # N
ACC_TOL = 1e-3  # m/s^2
PHI_TOL = 1e-6  # rad
RESIDUAL_TOL = 1e-9  # m
BALANCE_TOL = 1e-6  # relative to max |W|
ENERGY_TOL = 1e-3  # J, plant energy against the reference (positions 1e-6 m -> 2e-4 J)
WORK_TOL = 1e-4  # relative to max |W|, plant drive_work against the reference

EXACT = POSITIONS + VELOCITIES + ["F1", "F2", "phi", "constraint_residual"]
SENSORS = ["acc_x_meas", "acc_z_meas"]


@pytest.fixture(scope="module")
def reference():
    return load_csv("plant_accuracy.csv")


@pytest.fixture(scope="module")
def accuracy_run(make_plant, plant_md, reference):
    """Drive the FMU through the accuracy scenario once; compare; write a report."""
    available = {v.name for v in plant_md.modelVariables}
    extra = [n for n in EXTRA_OUTPUTS if n in available]
    names = EXACT + SENSORS + extra
    plant = make_plant("accuracy")
    try:
        plant.initialize(NO_NOISE)
        u = np.column_stack([reference["u_s"], reference["u_l1"], reference["u_l2"]])
        out = run_zoh(plant, u, names)
    finally:
        plant.free()
    fmu = {n: out[:, i] for i, n in enumerate(names)}
    t = reference["t"]

    errors = {}
    for n in POSITIONS + VELOCITIES + ["F1", "F2", "phi"]:
        e = np.abs(fmu[n] - reference[n])
        errors[n] = (float(np.max(e)), float(t[int(np.argmax(e))]))
    for n, col in [("acc_x_meas", "acc_x"), ("acc_z_meas", "acc_z")]:
        e = np.abs(fmu[n] - reference[col])
        errors[n] = (float(np.max(e)), float(t[int(np.argmax(e))]))
    res = np.abs(fmu["constraint_residual"])
    errors["constraint_residual (value)"] = (float(np.max(res)), float(t[int(np.argmax(res))]))
    w_scale = float(np.max(np.abs(reference["work"])))
    if "energy" in fmu and "drive_work" in fmu:
        dE = fmu["energy"] - fmu["energy"][0]
        W = fmu["drive_work"] - fmu["drive_work"][0]
        bal = np.abs(dE - W) / w_scale
        errors["|dE - W| / max|W| (plant)"] = (float(np.max(bal)), float(t[int(np.argmax(bal))]))
        e = np.abs(fmu["energy"] - reference["energy"])
        errors["energy"] = (float(np.max(e)), float(t[int(np.argmax(e))]))
        e = np.abs(W - reference["work"]) / w_scale
        errors["drive_work / max|W|"] = (float(np.max(e)), float(t[int(np.argmax(e))]))

    lines = [
        "CableRobotPlant against the reference solution, scenario 'accuracy' (0..20 s, 2001 points)",
        f"{'quantity':32s} {'worst error':>12s}   at t [s]",
    ]
    for n, (err, at) in errors.items():
        lines.append(f"{n:32s} {err:12.3e}   {at:7.2f}")
    report = "\n".join(lines) + "\n"
    print("\n" + report)
    REPORT_DIR.mkdir(parents=True, exist_ok=True)
    (REPORT_DIR / "plant_accuracy.txt").write_text(report)
    return {"fmu": fmu, "errors": errors, "w_scale": w_scale, "t": t}


def _assert_close(run, reference, names, tol, what):
    bad = []
    for n in names:
        e = np.abs(run["fmu"][n] - reference[n])
        k = int(np.argmax(e))
        if not e[k] <= tol:
            bad.append(f"{n}: {e[k]:.3e} at t = {reference['t'][k]:.2f} s "
                       f"(plant {run['fmu'][n][k]!r}, reference {reference[n][k]!r})")
    assert not bad, f"{what} differ from the reference by more than {tol:g}:\n" + "\n".join(bad)


def test_positions_match_reference(accuracy_run, reference):
    _assert_close(accuracy_run, reference, POSITIONS, POSITION_TOL, "positions")


def test_velocities_match_reference(accuracy_run, reference):
    _assert_close(accuracy_run, reference, VELOCITIES, VELOCITY_TOL, "velocities")


def test_tensions_match_reference(accuracy_run, reference):
    _assert_close(accuracy_run, reference, ["F1", "F2"], FORCE_TOL, "tensions")


def test_sway_angle_output_matches_reference(accuracy_run, reference):
    _assert_close(accuracy_run, reference, ["phi"], PHI_TOL, "sway angle phi")


def test_imu_matches_reference(accuracy_run, reference):
    for n, col in [("acc_x_meas", "acc_x"), ("acc_z_meas", "acc_z")]:
        e = np.abs(accuracy_run["fmu"][n] - reference[col])
        k = int(np.argmax(e))
        assert e[k] <= ACC_TOL, f"{n}: {e[k]:.3e} at t = {reference['t'][k]:.2f} s"


def test_constraint_residual_output(accuracy_run, reference):
    res = accuracy_run["fmu"]["constraint_residual"]
    assert np.all(np.isfinite(res))
    assert np.all(res >= 0.0), "constraint_residual is the largest |c_i|, never negative"
    assert np.max(res) < RESIDUAL_TOL, f"largest constraint residual {np.max(res):.3e} m"
    # and it is what it says: l_i against the geometric distance of the reported pose
    f = accuracy_run["fmu"]
    a = b = 0.5
    h = 0.18
    cd, sd = np.cos(f["delta_p"]), np.sin(f["delta_p"])
    for l, sign in [(f["l1"], -1.0), (f["l2"], 1.0)]:
        px = f["x_p"] + cd * sign * b + sd * h
        pz = f["z_p"] + sd * sign * b - cd * h
        dist = np.hypot(px - (f["s"] + sign * a), pz)
        assert np.max(np.abs(l - dist)) < 1e-9


def test_energy_balance(accuracy_run, reference):
    f = accuracy_run["fmu"]
    missing = [n for n in EXTRA_OUTPUTS if n not in f]
    assert not missing, f"the plant does not expose {missing}"
    t = accuracy_run["t"]
    w_scale = accuracy_run["w_scale"]
    dE = f["energy"] - f["energy"][0]
    W = f["drive_work"] - f["drive_work"][0]
    bal = np.abs(dE - W) / w_scale
    k = int(np.argmax(bal))
    assert bal[k] <= BALANCE_TOL, (
        f"|dE - W| / max|W| = {bal[k]:.3e} at t = {t[k]:.2f} s (dE {dE[k]!r} J, W {W[k]!r} J)"
    )
    # the plant's energy and work are the quantities of the reference
    e = np.abs(f["energy"] - reference["energy"])
    assert np.max(e) <= ENERGY_TOL, f"energy differs from the reference by {np.max(e):.3e} J"
    e = np.abs(W - reference["work"]) / w_scale
    assert np.max(e) <= WORK_TOL, f"drive_work differs from the reference by {np.max(e):.3e} max|W|"


def test_variable_communication_step_size(new_plant, reference):
    """Steps of 4 ms and 6 ms, inputs still held on the 10 ms grid."""
    n = 200
    p = new_plant().initialize(NO_NOISE)
    u = np.column_stack([reference["u_s"], reference["u_l1"], reference["u_l2"]])[: n + 1]
    out = np.empty((n + 1, len(POSITIONS)))
    for k in range(n + 1):
        p.set_inputs(u[k])
        out[k] = p.get(POSITIONS)
        if k < n:
            p.step(k * H, 0.004)
            p.step(k * H + 0.004, 0.006)
    err = np.max(np.abs(out - np.column_stack([reference[c][: n + 1] for c in POSITIONS])), axis=0)
    assert np.all(err < POSITION_TOL), dict(zip(POSITIONS, err))


# ---------------------------------------------------------------------------
# Scenario S2's open-loop sway excitation
# ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def sway_reference():
    return load_csv("sway_excitation.csv")


def test_sway_excitation(new_plant, sway_reference, reference_summary):
    ref = sway_reference
    u = np.column_stack([ref["u_s"], ref["u_l1"], ref["u_l2"]])
    p = new_plant().initialize()  # noise at its defaults: it must not touch the true state
    out = run_zoh(p, u, ["phi", "s", "x_p", "z_p"])
    phi_deg = np.degrees(out[:, 0])
    largest = float(np.max(np.abs(phi_deg)))
    ref_largest = float(np.max(np.abs(ref["phi_deg"])))
    print(f"\nS2 excitation: largest sway {largest:.4f} deg (reference {ref_largest:.4f} deg)")
    assert ref_largest == pytest.approx(reference_summary["sway"]["phi_max_deg"], abs=1e-12)
    assert 7.2 <= largest <= 8.2, f"largest sway {largest:.3f} deg, expected 7.7 +- 0.5 deg"
    assert abs(largest - ref_largest) <= 1e-3, f"{largest:.6f} deg against reference {ref_largest:.6f} deg"
    assert np.max(np.abs(phi_deg - ref["phi_deg"])) <= 1e-3
    # the trolley went backwards (u_s = -0.5 m/s for 2 s): about 1 m
    assert out[-1, 1] == pytest.approx(ref["s"][-1], abs=1e-6)
    assert 14.9 < out[-1, 1] < 15.1


# ---------------------------------------------------------------------------
# Statics and the IMU at rest
# ---------------------------------------------------------------------------


def _hold(new_plant, summary_entry, params, n_steps=100):
    p = new_plant().initialize({**NO_NOISE, **params})
    u = static_hold_inputs(summary_entry, n_steps)
    names = ["s", "l1", "l2", "x_p", "z_p", "delta_p", "F1", "F2", "acc_x_meas", "acc_z_meas",
             "omega_meas", "v_x_p", "v_z_p", "omega_p"]
    return run_zoh(p, u, names), names


def test_static_tensions_at_default_pose(new_plant, reference_summary):
    st = reference_summary["static_default"]
    out, names = _hold(new_plant, st, {})
    r = dict(zip(names, out.T))
    g = 9.81
    assert st["F1"] == pytest.approx(18.9 * g / 2, abs=1e-9)  # the reference itself
    for n in ["F1", "F2"]:
        assert np.max(np.abs(r[n] - 18.9 * g / 2)) < 1e-6, (n, r[n][[0, -1]])
    assert np.max(np.abs(r["l1"] - 5.35)) < 1e-9 and np.max(np.abs(r["l2"] - 5.35)) < 1e-9
    assert np.max(np.abs(r["delta_p"])) < 1e-10
    assert np.max(np.abs(r["x_p"] - 16.0)) < 1e-9 and np.max(np.abs(r["z_p"] - 5.53)) < 1e-9
    assert np.max(np.abs(r["acc_x_meas"])) < 1e-6
    assert np.max(np.abs(r["acc_z_meas"] - g)) < 1e-6


def test_imu_at_rest_on_a_tilted_static_pose(new_plant, reference_summary):
    """The equilibrium at delta_p = 5 deg of scenario S1, held by the winches."""
    st = reference_summary["static_tilted_5deg"]
    params = {"s_start": st["s"], "x_p_start": st["x_p"], "z_p_start": st["z_p"],
              "delta_p_start": st["delta_p"]}
    out, names = _hold(new_plant, st, params)
    r = dict(zip(names, out.T))
    d = st["delta_p"]
    g = 9.81
    # initial cable lengths from the geometry (S1: l1 = 5.30711, l2 = 5.39426)
    assert r["l1"][0] == pytest.approx(st["l1"], abs=1e-9)
    assert r["l2"][0] == pytest.approx(st["l2"], abs=1e-9)
    assert np.max(np.abs(r["delta_p"] - d)) < 1e-8
    assert np.max(np.abs(r["F1"] - st["F1"])) < 1e-5
    assert np.max(np.abs(r["F2"] - st["F2"])) < 1e-5
    assert np.max(np.abs(r["acc_x_meas"] + g * math.sin(d))) < 1e-6
    assert np.max(np.abs(r["acc_z_meas"] - g * math.cos(d))) < 1e-6
    # the paper's inclinometer formula recovers the tilt
    tilt = np.arctan(-r["acc_x_meas"] / r["acc_z_meas"])
    assert np.max(np.abs(tilt - d)) < 1e-6
    assert np.max(np.abs(r["omega_meas"])) < 1e-9
