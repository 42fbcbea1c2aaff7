"""Every parameter of every FMU with the values a careless user sends
(`cablerobot.testing.fuzz`): each case in a process of its own, with a time
and a memory limit, two at a time. Each case must be refused with a message
naming the parameter, or accepted and working: finite outputs, the work
budget of the initialisation and of each step kept, and the controller's
estimate valid within 1 s in closed loop with the plant.
"""

from __future__ import annotations

import pytest

from cablerobot import paths
from cablerobot.testing import fuzz

MASTER = paths.ROOT / "target" / "release" / "fmu-test-master"


@pytest.fixture(scope="module")
def fuzzed(plant_md, plant_unzipdir, controller_md, controller_unzipdir, crane_md, crane_unzipdir):
    if not MASTER.is_file():
        pytest.fail(f"{MASTER.relative_to(paths.ROOT)} not found (build it with `cargo build --release -p fmu-test-master`)", pytrace=False)
    jobs = [(c, plant_unzipdir, None) for c in fuzz.cases("plant", plant_md)]
    jobs += [(c, controller_unzipdir, plant_unzipdir) for c in fuzz.cases("controller", controller_md)]
    jobs += [(c, crane_unzipdir, None) for c in fuzz.cases("crane", crane_md)]
    results = fuzz.run_all(str(MASTER), jobs)
    print("\n" + fuzz.table(results))
    slowest = max((c for c in results if c.outcome == "working"), key=lambda c: c.init_cpu_s)
    print(f"slowest accepted initialisation: {slowest.fmu} {slowest.name} = {slowest.value:g}: "
          f"{slowest.init_cpu_s * 1000:.1f} ms CPU, {slowest.init_mb:.1f} MB")  # fmt: skip
    worst = max((c for c in results if c.outcome == "working"), key=lambda c: c.step_cpu_s)
    print(f"slowest step: {worst.fmu} {worst.name} = {worst.value:g}: {worst.step_cpu_s * 1000:.2f} ms CPU")
    return results


@pytest.mark.parametrize("fmu", ["plant", "controller", "crane"])
def test_every_case_is_refused_by_name_or_works(fuzzed, fmu):
    cases = [c for c in fuzzed if c.fmu == fmu]
    assert cases, f"no parameters of the {fmu} were fuzzed"
    other = [f"{c.name} = {c.value:g}: {c.why}" for c in cases if c.outcome == "other"]
    assert not other, f"{len(other)} cases neither refused by name nor working:\n" + "\n".join(other)


def test_every_parameter_is_fuzzed_with_every_value(fuzzed, plant_md, controller_md, crane_md):
    for fmu, md in [("plant", plant_md), ("controller", controller_md), ("crane", crane_md)]:
        for name, ty in fuzz.parameters(md):
            values = [c.value for c in fuzzed if c.fmu == fmu and c.name == name]
            assert len(values) == len(fuzz.REALS if ty == "Real" else fuzz.INTEGERS), (fmu, name)


def test_the_judge_tells_a_refusal_that_names_no_parameter():
    # The judge itself: a message without the name is not a refusal by name.
    assert fuzz.names_parameter("fmi2SetReal: 'Ts' = 0 is outside its range [0.0001, 1]", "Ts")
    assert fuzz.names_parameter("start pose (s_start, x_p_start, z_p_start): cable 1", "x_p_start")
    assert not fuzz.names_parameter("the start pose would leave F1 slack: its tension NaN N", "m_p")
    assert not fuzz.names_parameter("parameter 'a_b': must be positive", "a")
    case = fuzz.Case("plant", "m_p", 1e-300, log=["3\tthe start pose would leave F1 slack"])
    fuzz.judge(case, {"set": "0", "exit": "3"}, controller=False)
    assert case.outcome == "other"
