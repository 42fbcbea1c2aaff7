"""The Python side of the cable-robot FMUs.

- `cablerobot.fmu`: `Fmu`, one FMI 2.0 co-simulation instance with its
  variables addressed by name and its log messages captured
  (`cablerobot.logs`);
- `cablerobot.cosim`: the master that couples plant and controller
  (`cosimulate`, `run_pair`);
- `cablerobot.scenarios`: the paper's experiments S1-S3 and S4 (targets at
  run time), `python -m cablerobot.scenarios`;
- `cablerobot.ssp`: the S3 scenario as an SSP file, `python -m cablerobot.ssp`;
- `cablerobot.campaign`: campaigns of co-simulations on Dask,
  `python -m cablerobot.campaign`;
- `cablerobot.reference`: the independent model of the plant in NumPy/SciPy
  and the reference data of the tests;
- `cablerobot.docs`: the numbers of the README and docs/ regenerated from
  the runs that produce them;
- `cablerobot.testing`: the interface tables and assertion helpers of the
  test suite.

Importing the package loads nothing heavy; each module imports what it needs.
"""

__version__ = "0.1.0"
