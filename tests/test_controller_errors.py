"""Parameter sets that cannot work are refused at exitInitializationMode with
fmi2Error and a log message that names the parameter; the process survives
and a new instance works.

Instances are created with loggingOn = false: errors must be logged
regardless of debug logging.
"""

from __future__ import annotations

import math

import pytest
from fmpy.fmi1 import FMICallException

from cablerobot.testing import FMI2_ERROR, REST, H, assert_logged, expect_fmi_error

# case -> (parameters, words of which the error message must contain one)
REFUSED = {
    "Q_LQR[2] negative": ({"Q_LQR[2]": -1.0}, ["Q_LQR[2]", "Q_LQR"]),
    "R_LQR[1] zero": ({"R_LQR[1]": 0.0}, ["R_LQR[1]", "R_LQR"]),
    "R_LQR[2] negative, fixed trolley": ({"model_variant": 1, "R_LQR[2]": -5.0}, ["R_LQR[2]", "R_LQR"]),
    "controller 4 on the full model": ({"controller": 4, "model_variant": 0}, ["controller", "model_variant"]),
    "controller 4 with a fixed trolley": ({"controller": 4, "model_variant": 1}, ["controller", "model_variant"]),
    "reference above the trolley": ({"z_p_d_end": -3.0}, ["z_p_d_end"]),
    "reference start above the trolley": (
        {"z_p_d_start": -3.0, "t_ref_duration": 5.0}, ["z_p_d_start"]),  # fmt: skip
    "Ts zero": ({"Ts": 0.0}, ["Ts"]),
    "Ts negative": ({"Ts": -0.01}, ["Ts"]),
    "controller out of range": ({"controller": 7}, ["controller"]),
    "model_variant out of range": ({"model_variant": 5}, ["model_variant"]),
    "negative reference duration": ({"t_ref_duration": -1.0}, ["t_ref_duration"]),
}


@pytest.mark.parametrize("case", list(REFUSED))
def test_refused_at_exit_initialization_mode(new_controller, controller_alive, case):
    params, words = REFUSED[case]
    c = new_controller()
    c.slave.setupExperiment(startTime=0.0)
    c.slave.enterInitializationMode()
    try:
        c.set(params)  # normally accepted here: the set is judged as a whole ...
    except FMICallException as e:  # ... but a value out of its range may be refused at once
        assert e.status == FMI2_ERROR, f"setting {params}: expected fmi2Error, got status {e.status}"
    else:
        expect_fmi_error(c.slave.exitInitializationMode, f"exitInitializationMode with {params}")
    r = assert_logged(c, words, f"refusal of {params}")
    print(f"\n{case}: {r}")
    controller_alive()


def test_accepted_sets_are_not_refused(new_controller):
    """The sets of the scenarios and the documented variants initialise."""
    sets = [
        {},
        {"controller": 0},
        {"controller": 2},
        {"controller": 3},
        {"model_variant": 1, "controller": 1, "delta_p_d_end": math.radians(5)},
        {"model_variant": 2, "controller": 4, "t_on": 5.5, "hold_at_on": True},
    ]
    for params in sets:
        c = new_controller()
        c.initialize(params)
        c.set(REST)
        c.step(0.0, H)
        assert not c.logs(FMI2_ERROR), f"{params}: errors logged:\n{c.log_text()}"
