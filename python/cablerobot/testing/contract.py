"""The interface of the FMUs as tables: the names, units and defaults that
docs/interface.md and docs/model.md promise, which the tests check the
modelDescription.xml files against."""

from __future__ import annotations

# ---------------------------------------------------------------------------
# CableRobotPlant
# ---------------------------------------------------------------------------

INPUTS = ["u_s", "u_l1", "u_l2"]

# name -> unit
SENSOR_OUTPUTS = {
    "s_meas": "m",
    "l1_meas": "m",
    "l2_meas": "m",
    "F1_meas": "N",
    "F2_meas": "N",
    "acc_x_meas": "m/s2",
    "acc_z_meas": "m/s2",
    "omega_meas": "rad/s",
}
EXACT_OUTPUTS = {
    "s": "m",
    "l1": "m",
    "l2": "m",
    "x_p": "m",
    "z_p": "m",
    "delta_p": "rad",
    "v_s": "m/s",
    "v_l1": "m/s",
    "v_l2": "m/s",
    "v_x_p": "m/s",
    "v_z_p": "m/s",
    "omega_p": "rad/s",
    "F1": "N",
    "F2": "N",
    "phi": "rad",
    "constraint_residual": "m",
}
BOOLEAN_OUTPUTS = ["cable_slack"]

# Outputs the test suite needs beyond the interface's list.
EXTRA_OUTPUTS = {"energy": "J", "drive_work": "J"}

# name -> (default, unit); unit None: not checked (no unit in the interface's list)
PARAMETERS = {
    "m_p": (18.9, "kg"),
    "I_p": (2.5, "kg.m2"),
    "m_s": (1000.0, "kg"),
    "m_w": (1000.0, "kg"),
    "k_s": (2.0e4, "N.s/m"),
    "k_w": (2.0e4, "N.s/m"),
    "a": (0.5, "m"),
    "b": (0.5, "m"),
    "h": (0.18, "m"),
    "g": (9.81, "m/s2"),
    "d_x": (0.0, "N.s/m"),
    "d_z": (0.0, "N.s/m"),
    "d_delta": (0.0, None),
    "s_start": (16.0, "m"),
    "x_p_start": (16.0, "m"),
    "z_p_start": (5.53, "m"),
    "delta_p_start": (0.0, "rad"),
    "v_s_start": (0.0, "m/s"),
    "v_x_p_start": (0.0, "m/s"),
    "v_z_p_start": (0.0, "m/s"),
    "omega_p_start": (0.0, "rad/s"),
    "sigma_encoder": (1e-4, "m"),
    "sigma_force": (0.5, "N"),
    "sigma_acc": (0.02, "m/s2"),
    "sigma_gyro": (0.002, "rad/s"),
    "noise_seed": (1, None),
    "tension_min": (1.0, "N"),
}
INTEGER_PARAMETERS = {"noise_seed"}

SIGMAS = ["sigma_encoder", "sigma_force", "sigma_acc", "sigma_gyro"]
NO_NOISE = {name: 0.0 for name in SIGMAS}

POSITIONS = ["s", "l1", "l2", "x_p", "z_p", "delta_p"]
VELOCITIES = ["v_s", "v_l1", "v_l2", "v_x_p", "v_z_p", "omega_p"]

# ---------------------------------------------------------------------------
# CableRobotController
# ---------------------------------------------------------------------------

SENSORS = list(SENSOR_OUTPUTS)
COMMANDS = ["u_s", "u_l1", "u_l2"]
MANUAL = ["u_s_manual", "u_l1_manual", "u_l2_manual"]
FEEDFORWARD = ["u_s_ff", "u_l1_ff", "u_l2_ff"]
POS_UNITS = {"s": "m", "l1": "m", "l2": "m", "x_p": "m", "z_p": "m", "delta_p": "rad"}
VEL_UNITS = {"v_s": "m/s", "v_l1": "m/s", "v_l2": "m/s", "v_x_p": "m/s", "v_z_p": "m/s", "omega_p": "rad/s"}
ESTIMATES = {f"{n}_est": u for n, u in POS_UNITS.items()}
ESTIMATES.update({f"{n}_est": u for n, u in VEL_UNITS.items() if n != "omega_p"})
ESTIMATES.update({"F1_est": "N", "F2_est": "N", "phi_est": "rad"})
# the rate of delta_p: "their velocities v_*_est" -- omega_p_est (the plant's
# name) or v_delta_p_est
RATE_ESTIMATE = ("omega_p_est", "v_delta_p_est")
DESIRED = {f"{n}_d": u for n, u in {**POS_UNITS, **VEL_UNITS}.items()}
REFERENCE = ["x_p_d_start", "z_p_d_start", "delta_p_d_start", "x_p_d_end", "z_p_d_end", "delta_p_d_end",
             "t_ref_start", "t_ref_duration"]  # fmt: skip
S3_Q = [1, 1, 1, 10, 10, 10, 0.1, 0.1, 0.1, 1, 1, 1]
S3_R = [1, 1, 1]
MODEL_PARAMETERS = ["m_p", "I_p", "m_s", "m_w", "k_s", "k_w", "a", "b", "h", "g", "d_x", "d_z", "d_delta"]
START_POSE = ["s_start", "x_p_start", "z_p_start", "delta_p_start"]
