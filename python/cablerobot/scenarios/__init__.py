"""The paper's three experiments S1-S3 and S4 (targets at run time) as
co-simulations of the plant and controller FMUs, and the plant alone under
S2's excitation.

Each scenario module has `definition()` or `run()` (one co-simulation),
`run_all()` (every controller of the scenario), `metrics(runs)` (the rows
printed next to the expected values), `plot(runs, out)` and the
scenario's own summary functions, which the tests, the campaigns and
`cablerobot.docs` use. `python -m cablerobot.scenarios --out out` runs them
all (see `__main__.py`).
"""

from cablerobot.scenarios import plant_sway, s1_orientation, s2_sway, s3_tracking, s4_waypoints

SCENARIOS = {
    "S1": ("S1 platform orientation (paper Fig. 3)", s1_orientation),
    "S2": ("S2 sway damping, DAE- against ODE-based LQR (paper Fig. 6)", s2_sway),
    "S3": ("S3 trajectory tracking, feedforward / LTI / LTV / online (paper Fig. 7)", s3_tracking),
    "S4": ("S4 waypoints from the inputs at run time, LTI / LTV / online", s4_waypoints),
}

__all__ = ["SCENARIOS", "plant_sway", "s1_orientation", "s2_sway", "s3_tracking", "s4_waypoints"]
