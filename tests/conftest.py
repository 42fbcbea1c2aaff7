"""Fixtures of the fmpy suite: the packaged FMUs and instances of them.

Every FMU is expected in `target/fmu/` (`cargo xtask fmu`). A missing FMU
makes every test that needs it *fail* with a message saying how to build
it; nothing is skipped.

Per FMU (`plant`, `controller`, `crane`), session-scoped:

- `<fmu>_path`: the `.fmu` file;
- `<fmu>_md`: its model description (fmpy);
- `<fmu>_unzipdir`: the FMU extracted once for the session;
- `make_<fmu>(name=None, logging_on=False)`: a new instantiated
  `cablerobot.fmu.Fmu` from that folder, which the caller frees (for
  module-scoped fixtures);

and function-scoped:

- `new_<fmu>(name=None, logging_on=False)`: the same, freed after the test;
- `new_pair(plant_params=None, controller_params=None, stop_time=None)`:
  an initialised (plant, controller), freed after the test;
- `plant_alive()`, `controller_alive()`: call after provoking an error, to
  check that a new instance still works in this process.

The scenario runs that several modules check (`s1_runs` ... `s4_runs`, the
scenarios' `run_all()`) are session-scoped too. Helpers and tables are in
`cablerobot.testing`; test modules import from there, not from each other.
"""

from __future__ import annotations

import math

import pytest
from fmpy import extract, read_model_description

from cablerobot import paths
from cablerobot.fmu import Fmu, H
from cablerobot.scenarios import s1_orientation, s2_sway, s3_tracking, s4_waypoints
from cablerobot.testing import NO_NOISE, REST, load_summary


def _require(model: str):
    try:
        return paths.require_fmu(model)
    except paths.FmuMissing as e:
        pytest.fail(str(e), pytrace=False)


def _maker(model: str, folder: str, md):
    def factory(name=None, logging_on=False) -> Fmu:
        return Fmu(model, name, unzipdir=folder, md=md, logging_on=logging_on)

    return factory


def _freed_after(factory):
    created: list[Fmu] = []

    def instance(name=None, logging_on=False) -> Fmu:
        f = factory(name, logging_on)
        created.append(f)
        return f

    return instance, created


# --- CableRobotPlant ---------------------------------------------------------


@pytest.fixture(scope="session")
def plant_path():
    return _require(paths.PLANT)


@pytest.fixture(scope="session")
def plant_md(plant_path):
    return read_model_description(str(plant_path))


@pytest.fixture(scope="session")
def plant_unzipdir(plant_path, tmp_path_factory):
    return extract(str(plant_path), unzipdir=str(tmp_path_factory.mktemp(paths.PLANT)))


@pytest.fixture(scope="session")
def make_plant(plant_unzipdir, plant_md):
    return _maker(paths.PLANT, plant_unzipdir, plant_md)


@pytest.fixture
def new_plant(make_plant):
    factory, created = _freed_after(make_plant)
    yield factory
    for f in created:
        f.free()


# --- CableRobotController ----------------------------------------------------


@pytest.fixture(scope="session")
def controller_path():
    return _require(paths.CONTROLLER)


@pytest.fixture(scope="session")
def controller_md(controller_path):
    return read_model_description(str(controller_path))


@pytest.fixture(scope="session")
def controller_unzipdir(controller_path, tmp_path_factory):
    return extract(str(controller_path), unzipdir=str(tmp_path_factory.mktemp(paths.CONTROLLER)))


@pytest.fixture(scope="session")
def make_controller(controller_unzipdir, controller_md):
    return _maker(paths.CONTROLLER, controller_unzipdir, controller_md)


@pytest.fixture
def new_controller(make_controller):
    factory, created = _freed_after(make_controller)
    yield factory
    for f in created:
        f.free()


# --- OverheadCrane -----------------------------------------------------------


@pytest.fixture(scope="session")
def crane_path():
    return _require(paths.CRANE)


@pytest.fixture(scope="session")
def crane_md(crane_path):
    return read_model_description(str(crane_path))


@pytest.fixture(scope="session")
def crane_unzipdir(crane_path, tmp_path_factory):
    return extract(str(crane_path), unzipdir=str(tmp_path_factory.mktemp(paths.CRANE)))


@pytest.fixture(scope="session")
def make_crane(crane_unzipdir, crane_md):
    return _maker(paths.CRANE, crane_unzipdir, crane_md)


@pytest.fixture
def new_crane(make_crane):
    factory, created = _freed_after(make_crane)
    yield factory
    for f in created:
        f.free()


# --- both robot FMUs ---------------------------------------------------------


@pytest.fixture
def new_pair(make_plant, make_controller):
    """Factory: (plant, controller) initialised with the given parameters; freed after the test."""
    created: list[Fmu] = []

    def factory(plant_params=None, controller_params=None, stop_time=None):
        p = make_plant(f"plant{len(created)}")
        created.append(p)
        c = make_controller(f"controller{len(created)}")
        created.append(c)
        p.initialize(plant_params or {}, stop_time=stop_time)
        c.initialize(controller_params or {}, stop_time=stop_time)
        return p, c

    yield factory
    for x in created:
        x.free()


@pytest.fixture
def plant_alive(new_plant):
    """Call after provoking an error: a new plant instance still works in this process."""

    def check():
        p = new_plant()
        p.initialize(NO_NOISE)
        p.step(0.0)
        assert math.isfinite(p.get1("z_p"))
        p.free()

    return check


@pytest.fixture
def controller_alive(new_controller):
    """Call after provoking an error: a new controller instance still works in this process."""

    def check():
        c = new_controller()
        c.initialize()
        c.set(REST)
        c.step(0.0, H)
        assert math.isfinite(c.get1("u_s"))

    return check


@pytest.fixture(scope="session")
def reference_summary():
    return load_summary()


# ---------------------------------------------------------------------------
# The scenario runs (each once per session)
# ---------------------------------------------------------------------------


@pytest.fixture(scope="session")
def scenario_fmus(plant_path, controller_path):
    """Both FMUs are there (the scenarios open them from target/fmu/ themselves)."""
    return plant_path, controller_path


@pytest.fixture(scope="session")
def s1_runs(scenario_fmus):
    return s1_orientation.run_all()


@pytest.fixture(scope="session")
def s2_runs(scenario_fmus):
    return s2_sway.run_all()


@pytest.fixture(scope="session")
def s3_runs(scenario_fmus):
    return s3_tracking.run_all()


@pytest.fixture(scope="session")
def s4_runs(scenario_fmus):
    return s4_waypoints.run_all()
