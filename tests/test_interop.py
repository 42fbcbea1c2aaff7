"""The S3 .ssp of `scenarios/make_ssp.py` in SSP readers other than the
project's own master, each run unchanged in a process of its own
(`cablerobot.interop`) and held to the same three things:

- the mode the file asks for is applied: the controller's `controller` (2,
  LTV) and `command_delay` (1) read back from the running instance (Ecos,
  libcosim, OMSimulator's Python API);
- S3's bands: the platform within 2 cm of (6, 6) m at 20 s and within 5 mm
  of it over 15-20 s (`tests/test_scenarios.py`);
- a clean start: no warning of either FMU (no outlier, refusal or restart
  of the observer), and no complaint of the reader about a variable it
  cannot set.

fmpy, Ecos (`ecospy`) and OSP libcosim (`libcosimpy`) come from the pinned
packages. OMSimulator is on no package registry; its command line and
Python API are run by `scripts/interop.sh` where it finds an installation
(`OMSIMULATOR_HOME`), and skipped, saying so, otherwise.
"""

from __future__ import annotations

import zipfile
from pathlib import Path

import pytest

from cablerobot import ssp as make_ssp
from cablerobot.fmu import H
from cablerobot.interop import (
    EXPECTED,
    OMSIMULATOR,
    READERS,
    T_END,
    fmu_warnings,
    oms_home,
    reader_refusals,
    run_reader,
)


def _ssp_schema():
    """The SSP 1.0 schema of the SystemStructureDescription, as fmpy ships it."""
    import fmpy
    from lxml import etree

    return etree.XMLSchema(file=str(Path(fmpy.__file__).parent / "ssp" / "schema" / "SystemStructureDescription.xsd"))


def test_ssd_is_valid_ssp_1_0(ssp_file):
    from lxml import etree

    schema = _ssp_schema()
    ssd = etree.fromstring(zipfile.ZipFile(ssp_file).read("SystemStructure.ssd"))
    assert ssd.get("version") == "1.0"
    assert schema.validate(ssd), "\n".join(str(e) for e in schema.error_log)
    # the check can fail: an attribute SSP 1.0 does not define is refused
    ssd.find("{http://ssp-standard.org/SSP1/SystemStructureDescription}System").set("stepSize", "0.01")
    assert not schema.validate(ssd)


def test_ssd_tells_omsimulator_its_master(ssp_file):
    """OMSimulator reads the kind of system from its own annotation (without
    it: '[NewSystem] internal error', 'Unable to add System')."""
    from lxml import etree

    ssd = etree.fromstring(zipfile.ZipFile(ssp_file).read("SystemStructure.ssd"))
    ns = {"ssd": make_ssp.NS["ssd"], "ssc": make_ssp.NS["ssc"], "oms": make_ssp.OMS_NS}
    master = ssd.findall(
        "ssd:System/ssd:Annotations/ssc:Annotation[@type='org.openmodelica']"
        "/oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster",
        ns,
    )
    assert len(master) == 1 and float(master[0].get("stepSize")) == H


def _check(master: str, result: dict, log: str) -> None:
    print(f"\n{master}: {result}")
    if "read" in result:
        assert result["read"] == EXPECTED, f"{master} did not apply the file's selectors: {result['read']}"
    assert not reader_refusals(log), "\n".join(reader_refusals(log))
    assert not fmu_warnings(log), "\n".join(fmu_warnings(log))
    assert result["end"] < 0.02 and result["late"] < 0.005


@pytest.fixture(scope="module")
def jacobi_unknown_ssp(ssp_file, tmp_path_factory):
    """The same file with the controller not told of the Jacobi coupling
    (`command_delay` = 0): the start-up cascade the warnings check must see."""
    path = tmp_path_factory.mktemp("delay0") / "CableRobotS3.ssp"
    with zipfile.ZipFile(ssp_file) as src, zipfile.ZipFile(path, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "SystemStructure.ssd":
                told = b'<ssv:Parameter name="command_delay"><ssv:Integer value="1"/>'
                assert data.count(told) == 1
                data = data.replace(told, told.replace(b'"1"', b'"0"'))
            dst.writestr(item, data)
    return path


@pytest.fixture(scope="module")
def runs(ssp_file, jacobi_unknown_ssp):
    """Every pinned reader on the file, and libcosim on the file with
    `command_delay` = 0, at the same time (each is one process)."""
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(len(READERS) + 1) as pool:
        futures = {m: pool.submit(run_reader, m, ssp_file) for m in READERS}
        futures["libcosim, command_delay = 0"] = pool.submit(run_reader, "libcosim", jacobi_unknown_ssp)
        return {m: f.result() for m, f in futures.items()}


def test_the_warnings_check_sees_the_cascade(runs):
    """Not told of the Jacobi coupling, the controller warns at the start
    (outliers, refusals, a restart): the check above can fail."""
    result, log = runs["libcosim, command_delay = 0"]
    assert result["read"]["command_delay"] == 0
    warned = fmu_warnings(log)
    assert any("outliers" in w for w in warned) and any("refused" in w for w in warned), "\n".join(warned)


@pytest.mark.parametrize("master", sorted(READERS))
def test_s3_ssp_runs_with_its_mode_and_a_clean_start(runs, master):
    result, log = runs[master]
    if master in ("ecos", "libcosim"):
        assert "read" in result, f"{master}: the selectors were not read back"
    _check(master, result, log)


def test_the_readers_agree(runs):
    """All three step both components and exchange afterwards: the same run."""
    ends = {m: runs[m][0]["end"] for m in READERS}
    assert max(ends.values()) - min(ends.values()) < 1e-6, ends


@pytest.mark.parametrize("master", sorted(OMSIMULATOR))
def test_s3_ssp_runs_in_omsimulator(ssp_file, master):
    """Run by scripts/interop.sh where OMSimulator is installed (it is on no
    package registry). OMSimulator exchanges after stepping both FMUs, but
    evaluates the plant's outputs again after setting its new inputs, so the
    readings of the direct-feedthrough sensors (forces, IMU) at t_k belong
    to the command the plant applies from t_k on, its motion to the one
    before; the controller takes readings that are outliers under the
    applied command with the new one when they fit it better. The command
    line writes no parameters: there the mode shows only in the run itself
    (docs/interop.md compares the errors)."""
    if oms_home() is None:
        pytest.skip("OMSimulator not installed: run scripts/interop.sh (it says where it looks)")
    result, log = run_reader(master, ssp_file)
    if "read" not in result:
        assert result["t_end"] == pytest.approx(T_END)
    _check(master, result, log)
