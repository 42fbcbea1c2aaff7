"""FMU state: rollback (get/setFMUstate), serialisation into a fresh
instance, refusal of corrupt bytes, fmi2Reset, and many instances at once.

Noise is on (default sigmas, noise_seed = 1) throughout, so the generator's
state has to travel with the FMU state for the continuations to be
bit-identical.
"""

from __future__ import annotations

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from cablerobot.testing import FMI2_ERROR, Fmu, H, load_csv, run_zoh

N1 = 100  # state taken at t = 1 s
N2 = 200  # compared up to t = 2 s


@pytest.fixture(scope="module")
def inputs():
    ref = load_csv("plant_accuracy.csv")
    return np.column_stack([ref["u_s"], ref["u_l1"], ref["u_l2"]])


def recorded(plant: Fmu) -> list[str]:
    return plant.real_outputs()


def continue_run(plant, u, k0, k1, names):
    """Set u(t_k), read, doStep for k = k0 .. k1 - 1, then read at k1 (after setting u(t_k1))."""
    return run_zoh(plant, u[k0 : k1 + 1], names, t0=k0 * H)


def first_part(plant, u, names):
    """Run 0 .. t_N1 and stop just before setting u(t_N1)."""
    out = run_zoh(plant, u[:N1], names)  # reads at k = 0 .. N1-1, steps up to k = N1-2
    plant.set_inputs(u[N1 - 1])
    plant.step((N1 - 1) * H)  # now at t_N1
    return out


def assert_bit_identical(a, b, names, what):
    bad = [n for i, n in enumerate(names) if a[:, i].tobytes() != b[:, i].tobytes()]
    assert not bad, f"{what}: {bad} not bit-identical"


def test_rollback_is_bit_identical(new_plant, inputs):
    p = new_plant().initialize()
    names = recorded(p)
    first_part(p, inputs, names)
    state = p.slave.getFMUstate()
    a = continue_run(p, inputs, N1, N2, names)
    slack_a = p.get_bool("cable_slack")
    p.slave.setFMUstate(state)
    b = continue_run(p, inputs, N1, N2, names)
    assert_bit_identical(a, b, names, "continuation after setFMUstate")
    assert p.get_bool("cable_slack") == slack_a
    # the same state can be restored more than once
    p.slave.setFMUstate(state)
    c = continue_run(p, inputs, N1, N2, names)
    assert_bit_identical(a, c, names, "second continuation after setFMUstate")
    p.slave.freeFMUstate(state)


def test_rollback_then_different_input_then_back(new_plant, inputs):
    """A rejected step (other inputs) leaves no trace after the rollback."""
    p = new_plant().initialize()
    names = recorded(p)
    first_part(p, inputs, names)
    state = p.slave.getFMUstate()
    a = continue_run(p, inputs, N1, N1 + 20, names)
    p.slave.setFMUstate(state)
    other = inputs.copy()
    other[:, 0] += 0.2
    x = continue_run(p, other, N1, N1 + 20, names)
    assert not np.array_equal(a, x), "different inputs gave the same outputs"
    p.slave.setFMUstate(state)
    b = continue_run(p, inputs, N1, N1 + 20, names)
    assert_bit_identical(a, b, names, "continuation after the rolled-back detour")
    p.slave.freeFMUstate(state)


def test_serialized_state_continues_in_a_fresh_instance(new_plant, inputs):
    p = new_plant().initialize()
    names = recorded(p)
    first_part(p, inputs, names)
    state = p.slave.getFMUstate()
    data = p.slave.serializeFMUstate(state)
    p.slave.freeFMUstate(state)
    assert isinstance(data, bytes) and len(data) > 0
    a = continue_run(p, inputs, N1, N2, names)

    # as fmpy.simulate_fmu(fmu_state=bytes) does: instantiate, deserialize, set
    q = new_plant()
    restored = q.slave.deSerializeFMUstate(data)
    q.slave.setFMUstate(restored)
    q.slave.freeFMUstate(restored)
    b = continue_run(q, inputs, N1, N2, names)
    assert_bit_identical(a, b, names, "continuation of the deserialized state")

    # the restored instance carries on like any other: its own state serializes and restores
    s2 = q.slave.getFMUstate()
    data2 = q.slave.serializeFMUstate(s2)
    q.slave.freeFMUstate(s2)
    r = new_plant()
    restored = r.slave.deSerializeFMUstate(data2)
    r.slave.setFMUstate(restored)
    r.slave.freeFMUstate(restored)
    assert r.get(names).tobytes() == q.get(names).tobytes()


def _garbage_cases(data: bytes):
    rng = np.random.default_rng(7)
    return {
        "random bytes": rng.integers(0, 256, len(data), dtype=np.uint8).tobytes(),
        "truncated to half": data[: len(data) // 2],
        "last byte missing": data[:-1],
        "one byte": b"\x00",
        "trailing bytes": data + b"\x00" * 8,
    }


@pytest.mark.parametrize("case", ["random bytes", "truncated to half", "last byte missing", "one byte",
                                  "trailing bytes"])
def test_corrupt_serialized_state_refused(new_plant, plant_alive, case):
    p = new_plant().initialize()
    p.step(0.0)
    state = p.slave.getFMUstate()
    data = p.slave.serializeFMUstate(state)
    p.slave.freeFMUstate(state)
    bad = _garbage_cases(data)[case]
    q = new_plant()
    with pytest.raises(FMICallException) as info:
        q.slave.deSerializeFMUstate(bad)
    assert info.value.status == FMI2_ERROR, info.value.status
    assert q.logs(FMI2_ERROR), f"no error message logged; logged:\n{q.log_text()}"
    plant_alive()
    # the good bytes still work in another fresh instance
    r = new_plant()
    good = r.slave.deSerializeFMUstate(data)
    r.slave.setFMUstate(good)
    r.slave.freeFMUstate(good)
    r.step(H)


def test_reset_reproduces_the_first_run(new_plant, inputs):
    p = new_plant()
    names = recorded(p)
    p.initialize({"noise_seed": 5})
    a = run_zoh(p, inputs[:N2 + 1], names)
    p.slave.reset()
    p.initialize({"noise_seed": 5})
    b = run_zoh(p, inputs[:N2 + 1], names)
    assert_bit_identical(a, b, names, "run after fmi2Reset")


def test_reset_restores_default_start_values(new_plant, inputs):
    p = new_plant()
    names = recorded(p)
    p.initialize({"noise_seed": 5, "z_p_start": 4.0, "sigma_force": 3.0})
    run_zoh(p, inputs[:50], names)
    p.slave.reset()
    p.initialize()  # defaults again
    a = run_zoh(p, inputs[:N1 + 1], names)
    q = new_plant().initialize()
    b = run_zoh(q, inputs[:N1 + 1], names)
    assert_bit_identical(a, b, names, "run after fmi2Reset against a fresh default instance")


def _instance_inputs(i, n):
    t = np.arange(n + 1) * H
    return np.stack(
        [0.2 * np.sin(0.5 * t + 0.06 * i), 0.03 * np.sin(0.7 * t + 0.1 * i), -0.03 * np.sin(0.6 * t + 0.05 * i)],
        axis=1,
    )


def test_hundred_instances_interleaved(new_plant):
    n_inst, n = 100, 100
    names = ["s", "l1", "l2", "x_p", "z_p", "delta_p", "F1", "F2", "F1_meas", "acc_z_meas", "s_meas", "phi"]
    plants = [new_plant(name=f"plant_{i:03d}") for i in range(n_inst)]
    u = [_instance_inputs(i, n) for i in range(n_inst)]
    for i, p in enumerate(plants):
        p.initialize({"noise_seed": i + 1})
    together = np.empty((n_inst, n + 1, len(names)))
    order = np.arange(n_inst)
    rng = np.random.default_rng(3)
    for k in range(n + 1):
        rng.shuffle(order)  # a different interleaving at every step
        for i in order:
            p = plants[i]
            p.set_inputs(u[i][k])
            together[i, k] = p.get(names)
            if k < n:
                p.step(k * H)
    for p in plants:
        p.free()
    for i in range(n_inst):
        q = new_plant(name=f"single_{i:03d}").initialize({"noise_seed": i + 1})
        alone = run_zoh(q, u[i], names)
        q.free()
        assert together[i].tobytes() == alone.tobytes(), f"instance {i} differs from its single run"
    assert not np.array_equal(together[0], together[1])
