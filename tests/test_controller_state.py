"""Controller FMU state: rollback with get/setFMUstate reproduces the outputs
bit for bit, and a serialized state continues in a fresh instance.

The controller runs in the S3 loop (LTV, plant noise on) up to t = 1 s; the
sensor values of the next second are recorded and replayed into the
controller alone, so that any difference comes from the controller.
"""

from __future__ import annotations

import numpy as np
import pytest

from cablerobot.cosim import cosimulate
from cablerobot.testing import S3_CONTROLLER, S3_PLANT, SENSORS, H

K1 = 100  # state taken at t = 1 s
N = 100  # steps compared after it


def record_continuation(p, c, k0, n):
    """Closed loop from t_k0 for n steps; the sensor values fed at every step
    and all Real outputs of the controller after every step."""
    outs = c.real_outputs()
    r = cosimulate(p, c, (k0 + n) * H, H, controller_outputs=outs, t0=k0 * H, record_fed=True)
    return r["fed"], np.column_stack([r[n] for n in outs]), outs


def replay(c, meas, k0, outs):
    """The controller alone fed with the recorded sensor values."""
    vr_in, vr_out = c.vrs(SENSORS), c.vrs(outs)
    rows = []
    for i, m in enumerate(meas):
        c.slave.setReal(vr_in, list(m))
        c.slave.doStep(currentCommunicationPoint=k0 * H + i * H, communicationStepSize=H)
        rows.append(c.slave.getReal(vr_out))
    return np.array(rows)


def differing(a, b, names):
    return [n for i, n in enumerate(names) if a[:, i].tobytes() != b[:, i].tobytes()]


@pytest.fixture
def loop_at_k1(new_pair):
    p, c = new_pair(S3_PLANT, S3_CONTROLLER)
    cosimulate(p, c, K1 * H, H)
    return p, c


def test_rollback_reproduces_the_outputs_bit_for_bit(loop_at_k1):
    p, c = loop_at_k1
    state = c.slave.getFMUstate()
    meas, a, outs = record_continuation(p, c, K1, N)
    assert np.any(np.diff(a[:, outs.index("u_s")]) != 0), "the command is constant: nothing to compare"
    c.slave.setFMUstate(state)
    b = replay(c, meas, K1, outs)
    bad = differing(a, b, outs)
    assert not bad, f"after setFMUstate these outputs differ: {bad}"
    # a detour with other inputs leaves no trace after the second rollback
    c.slave.setFMUstate(state)
    replay(c, meas + 0.05, K1, outs)
    c.slave.setFMUstate(state)
    b2 = replay(c, meas, K1, outs)
    assert not differing(a, b2, outs), "the rolled-back detour left a trace"
    c.slave.freeFMUstate(state)


def test_serialized_state_continues_in_a_fresh_instance(loop_at_k1, new_controller):
    p, c = loop_at_k1
    state = c.slave.getFMUstate()
    data = c.slave.serializeFMUstate(state)
    c.slave.freeFMUstate(state)
    assert isinstance(data, bytes) and len(data) > 0
    meas, a, outs = record_continuation(p, c, K1, N)

    q = new_controller()  # instantiated only, as fmpy.simulate_fmu(fmu_state=...) does
    restored = q.slave.deSerializeFMUstate(data)
    q.slave.setFMUstate(restored)
    q.slave.freeFMUstate(restored)
    b = replay(q, meas, K1, outs)
    bad = differing(a, b, outs)
    assert not bad, f"the deserialized state continues differently in {bad}"
