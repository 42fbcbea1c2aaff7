"""Targets at run time (reference_source = 1): the controller takes its goal
from the inputs x_p_target, z_p_target, delta_p_target, starts each move from
the current desired output with its first four derivatives, marches the
inverse model along with the samples, designs the gain of its mode for each
new target, refuses targets the robot cannot hold, and rolls back bit for bit
in the middle of a move.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from cablerobot.cosim import cosimulate
from cablerobot.scenarios import s3_tracking
from cablerobot.scenarios import s4_waypoints as s4
from cablerobot.testing import FMI2_ERROR, FMI2_WARNING, SENSORS, H, expect_fmi_error

PLANT_OUT = ["x_p", "z_p", "delta_p", "F1", "F2"]
CTRL_OUT = ["u_s", "u_l1", "u_l2", "x_p_d", "z_p_d", "delta_p_d", "moving"]
TARGET = ["x_p_target", "z_p_target", "delta_p_target"]


def s3_through_the_inputs(controller: int) -> dict:
    """S3's controller, its reference from the inputs: target (6, 6, 0) from t = 0, moves of 10 s."""
    p = {k: v for k, v in s3_tracking.controller_parameters(controller).items()
         if k not in ("x_p_d_start", "z_p_d_start", "x_p_d_end", "z_p_d_end", "t_ref_start")}  # fmt: skip
    p.update(reference_source=1, t_ref_duration=10.0, x_p_target=6.0, z_p_target=6.0, delta_p_target=0.0)
    return p


def run(new_pair, plant_params, controller_params, t_end, events=None):
    p, c = new_pair(plant_params, controller_params)
    ev = {int(round(t / H)): [(c, v)] for t, v in (events or {}).items()}
    r = cosimulate(p, c, t_end, H, PLANT_OUT, CTRL_OUT, ev)
    r["warnings"] = [str(x) for x in c.logs(FMI2_WARNING)]
    r["errors"] = [str(x) for x in p.logs(FMI2_ERROR) + c.logs(FMI2_ERROR)]
    return r


@pytest.mark.parametrize("controller", [1, 2, 5], ids=["LTI", "LTV", "online"])
def test_s3_through_the_inputs_matches_s3_through_the_parameters(new_pair, controller):
    plant = dict(s3_tracking.PLANT_PARAMS)
    a = run(new_pair, plant, s3_tracking.controller_parameters(controller), s3_tracking.T_END)
    b = run(new_pair, plant, s3_through_the_inputs(controller), s3_tracking.T_END)
    d = np.hypot(a["x_p"] - b["x_p"], a["z_p"] - b["z_p"])
    dd = np.hypot(a["x_p_d"] - b["x_p_d"], a["z_p_d"] - b["z_p_d"])
    # LTV: through the inputs the table of the move is made over the samples
    # after the target's arrival, the online design at the desired state
    # commanding until it is handed over (before 5.5 s); from then on both
    # follow the same table (to round-off: through the inputs it ends with
    # the move, where the other is carried on at rest to the LTV horizon).
    late = a["t"] >= 5.5 if controller == 2 else a["t"] >= 0.0
    print(
        f"controller {controller}: platforms apart by at most {1e3 * d.max():.3f} mm "
        f"({1e3 * d[late].max():.3f} mm from {a['t'][late][0]:.0f} s), desired outputs by {1e3 * dd.max():.3f} mm"
    )
    assert d[late].max() < 1e-3, f"the platforms are {1e3 * d[late].max():.2f} mm apart"
    assert d.max() < 2e-3, f"the platforms are {1e3 * d.max():.2f} mm apart"
    # The reference starts at the pose the first readings imply (encoder
    # noise), then both end at rest at (6, 6).
    assert dd.max() < 1e-3
    assert abs(b["x_p_d"][-1] - 6.0) < 1e-9 and abs(b["z_p_d"][-1] - 6.0) < 1e-9
    # moving: [0, 10) s in both
    assert np.array_equal(a["moving"], b["moving"])
    assert b["moving"].sum() == 1000 and b["moving"][0] and not b["moving"][1000]
    assert not a["errors"] and not b["errors"]


@pytest.mark.parametrize("label", list(s4.CONTROLLERS))
def test_s4_waypoints(s4_runs, label):
    r = s4_runs[label]
    m = s4.summary(r)
    print(f"S4 {label}: settled within {[round(1e3 * e, 2) for e in m['settle']]} mm, largest tilt error {m['tilt']:.2f} deg, "
          f"smallest tension {m['F_min']:.1f} N, switch ratios {m['smooth']}")  # fmt: skip
    # four times continuously differentiable across the mid-move change
    # (the criterion of s4_waypoints.switch_smoothness)
    assert m["smooth"]["D2 ratio"] <= 1.5 and m["smooth"]["D3 ratio"] <= 1.5, m["smooth"]
    for e in m["settle"]:
        assert e < s4.SETTLE_TOL, f"{1e3 * e:.2f} mm from the target"
    assert m["F_min"] > 0.0, "a cable went slack"
    assert m["tilt"] < 2.0
    # moving: the first move is cut at 6 s, the second and third last 10 s
    k = lambda t: int(round(t / H))  # noqa: E731
    mv = r["moving"]
    assert mv[: k(16.0)].all() and not mv[k(16.0) : k(20.0)].any() and mv[k(20.0) : k(30.0)].all() and not mv[k(30.0) :].any()
    # the second move starts from the first one's jet: no jump in velocity
    v = np.hypot(r["v_x_p_d"], r["v_z_p_d"])
    assert abs(v[k(6.0)] - v[k(6.0) - 1]) < 0.01 * v[k(6.0)]


def test_s4_switch_criterion_sees_a_jump(s4_runs):
    """The smoothness criterion fails for a reference that restarts from rest at the switch."""
    r = dict(s4_runs["LTI"])
    k = int(round(6.0 / H))
    bent = r["x_p_d"].copy()
    # a jump of 0.2 m/s in velocity at the switch (what a restart from rest would do)
    bent[k:] += 0.2 * H * np.arange(len(bent) - k)
    smooth = s4.switch_smoothness({"x_p_d": bent, "z_p_d": r["z_p_d"]}, 6.0)
    assert smooth["D2 ratio"] > 1.5


def test_a_target_with_a_pushing_cable_is_refused_and_the_run_goes_on(new_pair):
    events = {1.0: dict(zip(TARGET, (16.0, 5.53, 1.5))), 3.0: dict(zip(TARGET, (16.5, 5.53, 0.0)))}
    r = run(new_pair, {}, {"reference_source": 1, "t_ref_duration": 5.0}, 10.0, events)
    refused = [w for w in r["warnings"] if "refused" in w]
    assert len(refused) == 1, r["warnings"]
    assert "x_p_target" in refused[0] and "delta_p_target" in refused[0] and "can only pull" in refused[0]
    k1, k3 = int(round(1.0 / H)), int(round(3.0 / H))
    # the previous target (the default pose) is kept: no rotation commanded
    assert np.all(np.abs(r["delta_p_d"][k1:k3]) < 1e-3)
    # the run goes on and takes the next target
    assert abs(r["x_p_d"][-1] - 16.5) < 1e-9 and not r["errors"]
    assert r["F1"].min() > 0 and r["F2"].min() > 0


@pytest.mark.parametrize(
    "target, reason",
    [((16.0, -3.0, 0.0), "can only pull"), ((16.0, 5.53, 3.0), "reachable range")],
    ids=["above the rail", "upside down"],
)
def test_targets_out_of_reach_are_refused(new_pair, target, reason):
    r = run(new_pair, {}, {"reference_source": 1, "t_ref_duration": 5.0}, 2.0, {1.0: dict(zip(TARGET, target))})
    refused = [w for w in r["warnings"] if "refused" in w]
    assert len(refused) == 1 and reason in refused[0], r["warnings"]
    assert abs(r["z_p_d"][-1] - 5.53) < 1e-3 and abs(r["delta_p_d"][-1]) < 1e-3 and not r["errors"]


def test_a_non_finite_target_is_an_error(new_pair):
    p, c = new_pair({}, {"reference_source": 1, "t_ref_duration": 5.0})
    expect_fmi_error(lambda: c.set({"z_p_target": math.nan}), "z_p_target = NaN")
    assert any("z_p_target" in str(x) for x in c.logs(FMI2_ERROR)), [str(x) for x in c.logs()]


@pytest.mark.parametrize(
    "params, name",
    [({"t_ref_duration": 0.0}, "t_ref_duration"), ({"t_ref_duration": 5.0, "hold_at_on": True}, "hold_at_on"),
     ({"t_ref_duration": 5.0, "reference_source": 2}, "reference_source")],  # fmt: skip
    ids=["no duration", "hold_at_on", "no such source"],
)
def test_configurations_that_cannot_work_are_refused(new_controller, params, name):
    c = new_controller()
    c.slave.setupExperiment(startTime=0.0)
    c.slave.enterInitializationMode()
    try:
        c.set({"reference_source": 1, **params})
    except FMICallException as e:  # a value out of its range may be refused at once
        assert e.status == FMI2_ERROR
    else:
        expect_fmi_error(c.slave.exitInitializationMode, f"exitInitializationMode with {params}")
    assert any(name in str(x) for x in c.logs(FMI2_ERROR)), [str(x) for x in c.logs()]


@pytest.mark.parametrize("variant, controller", [(1, 1), (2, 4), (2, 3)], ids=["fixed trolley LTI", "synchronous ODE", "synchronous descriptor"])
def test_reduced_variants_follow_targets(new_pair, variant, controller):
    """The fixed-trolley design prescribes (z_p, delta_p), the synchronous ones (x_p, z_p)."""
    target = (16.0, 5.2, 0.05) if variant == 1 else (17.0, 5.2, 0.0)
    params = {"reference_source": 1, "t_ref_duration": 4.0, "model_variant": variant, "controller": controller}
    r = run(new_pair, {}, params, 12.0, {0.5: dict(zip(TARGET, target))})
    late = r["t"] >= 10.0
    if variant == 1:
        err = max(np.max(np.abs(r["z_p"][late] - target[1])), 1.0 * np.max(np.abs(r["delta_p"][late] - target[2])))
    else:
        err = np.max(np.hypot(r["x_p"][late] - target[0], r["z_p"][late] - target[1]))
    print(f"variant {variant}, controller {controller}: {1e3 * err:.2f} mm (rad for the tilt) from the target after 10 s")
    assert err < 5e-3 and not r["errors"] and not [w for w in r["warnings"] if "refused" in w]


def loop_until(new_pair, controller, k0):
    p, c = new_pair(dict(s4.PLANT_PARAMS), s4.controller_parameters(controller))
    ev = {int(round(t / H)): [(c, v)] for t, v in s4.target_events().items()}
    cosimulate(p, c, k0 * H, H, events=ev)
    return p, c


def continue_loop(p, c, k0, n, targets):
    """Closed loop from t_k0 for n steps, the targets set at the given steps; the sensor values fed and all Real outputs."""
    outs = c.real_outputs()
    ev = {k - k0: [(c, v)] for k, v in targets.items()}
    r = cosimulate(p, c, (k0 + n) * H, H, controller_outputs=outs, t0=k0 * H, record_fed=True, events=ev)
    return r["fed"], np.column_stack([r[n] for n in outs]), outs


def replay(c, meas, k0, outs, targets):
    vr_in, vr_out, vr_t = c.vrs(SENSORS), c.vrs(outs), c.vrs(TARGET)
    rows = []
    for i, m in enumerate(meas):
        if k0 + i in targets:
            c.slave.setReal(vr_t, [targets[k0 + i][n] for n in TARGET])
        c.slave.setReal(vr_in, list(m))
        c.slave.doStep(currentCommunicationPoint=(k0 + i) * H, communicationStepSize=H)
        rows.append(c.slave.getReal(vr_out))
    return np.array(rows)


@pytest.mark.parametrize(
    "controller, k0",
    [(1, 550), (2, 550), (3, 550), (5, 550), (2, 1), (2, 50), (2, 400)],
    ids=["LTI", "LTV", "descriptor", "online", "LTV-first-sample", "LTV-table-ahead", "LTV-table-backwards"],
)
def test_rollback_in_mid_move_across_a_target_change_is_bit_for_bit(new_pair, new_controller, controller, k0):
    # From 5.5 s, across the new target at 6 s; for LTV also from inside the
    # first target's table (spread over the samples after t = 0: after the
    # first sample, before any bridging design is made; at 0.5 s the inverse
    # model runs ahead, at 4 s the Riccati equation backwards, handed over
    # at 5.8 s).
    n = 100
    p, c = loop_until(new_pair, controller, k0)
    targets = {600: dict(zip(TARGET, (5.0, 4.5, 0.0)))}
    state = c.slave.getFMUstate()
    data = c.slave.serializeFMUstate(state)
    meas, a, outs = continue_loop(p, c, k0, n, targets)
    assert np.ptp(a[:, outs.index("x_p_d")]) > 1e-3, "the reference does not move: nothing to compare"
    c.slave.setFMUstate(state)
    b = replay(c, meas, k0, outs, targets)
    bad = [m for i, m in enumerate(outs) if a[:, i].tobytes() != b[:, i].tobytes()]
    assert not bad, f"after setFMUstate these outputs differ: {bad}"
    c.slave.freeFMUstate(state)
    q = new_controller()
    restored = q.slave.deSerializeFMUstate(data)
    q.slave.setFMUstate(restored)
    q.slave.freeFMUstate(restored)
    b2 = replay(q, meas, k0, outs, targets)
    bad = [m for i, m in enumerate(outs) if a[:, i].tobytes() != b2[:, i].tobytes()]
    assert not bad, f"the deserialized state continues differently in {bad}"
