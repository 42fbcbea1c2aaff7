"""Communication steps from 1 ms to several seconds give the same motion.

With the inputs held constant, the plant's state after a long step must not
depend on how the master splits the time: the integrator's own error
control, not the communication step, sets the accuracy.
"""

import numpy as np

STATE = ["s", "l1", "l2", "x_p", "z_p", "delta_p", "v_s", "v_l1", "v_l2", "v_x_p", "v_z_p", "omega_p"]
NO_NOISE = {"sigma_encoder": 0.0, "sigma_force": 0.0, "sigma_acc": 0.0, "sigma_gyro": 0.0}
U = [0.2, 0.03, -0.02]


def run(new_plant, h: float, t_end: float = 4.0) -> np.ndarray:
    plant = new_plant()
    plant.initialize(NO_NOISE)
    plant.set_inputs(U)
    n = int(round(t_end / h))
    for k in range(n):
        plant.step(k * h, h)
    out = plant.get(STATE + ["constraint_residual"])
    plant.free()
    return out


def test_one_long_step_equals_many_short_ones(new_plant):
    fine = run(new_plant, 0.001)
    for h in (0.01, 0.5, 2.0, 4.0):
        coarse = run(new_plant, h)
        worst = np.max(np.abs(coarse[:12] - fine[:12]))
        print(f"h = {h} s: largest state difference to 1 ms steps {worst:.2e}")
        assert worst < 1e-9, f"h = {h}: state differs by {worst}"
        assert coarse[12] < 1e-9, f"h = {h}: constraint residual {coarse[12]}"
    # The motion is real: the trolley moved and the platform swings.
    assert fine[0] - 16.0 > 0.5
    assert abs(fine[9]) > 1e-3
