"""Campaigns of co-simulations on Dask: the LQR Pareto front of S2 and the
Monte-Carlo robustness of S3.

`python -m cablerobot.campaign pareto|montecarlo|rerun|bench|throughput ...`
(see `cli.py`). Each task is one co-simulation of the plant and controller
FMU, built from the scenario's own `definition()`
(`cablerobot.scenarios.s2_sway`, `s3_tracking`), so the campaigns follow
when a scenario changes. The runner (`runner.py`) ships the FMUs, and to a
cluster that lacks it this package, with Dask's own plugins, so workers
that join late or are restarted get them too.
"""
