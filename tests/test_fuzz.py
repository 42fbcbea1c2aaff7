"""Every parameter of every FMU with the values a careless user sends, the
robot's model parameters also across their ranges
(`cablerobot.testing.fuzz`): each case in a process of its own, with a time
and a memory limit, two at a time. Each case must be refused with messages
that name the parameter (and, for a model parameter, not the weights or the
reference), or accepted and working: finite outputs, the work budget of the
initialisation and of each step kept, and the controller's estimate valid
within 1 s in closed loop (controller cases with the plant, plant cases
with the default controller; a plant the controller does not model must
only stay finite and running).
"""

from __future__ import annotations

import time

import pytest

from cablerobot import paths
from cablerobot.testing import fuzz

MASTER = paths.ROOT / "target" / "release" / "fmu-test-master"


@pytest.fixture(scope="module")
def fuzzed(plant_md, plant_unzipdir, controller_md, controller_unzipdir, crane_md, crane_unzipdir):
    if not MASTER.is_file():
        pytest.fail(f"{MASTER.relative_to(paths.ROOT)} not found (build it with `cargo build --release -p fmu-test-master`)", pytrace=False)
    names = {fmu: {n for n, _ in fuzz.parameters(md)} for fmu, md in [("plant", plant_md), ("controller", controller_md), ("crane", crane_md)]}
    jobs = [(c, plant_unzipdir, ("controller", controller_unzipdir), names["plant"]) for c in fuzz.cases("plant", plant_md)]
    jobs += [
        (c, controller_unzipdir, ("shared-plant" if c.name in fuzz.MODEL else "plant", plant_unzipdir), names["controller"])
        for c in fuzz.cases("controller", controller_md)
    ]
    jobs += [(c, crane_unzipdir, None, names["crane"]) for c in fuzz.cases("crane", crane_md)]
    start = time.perf_counter()
    results = fuzz.run_all(str(MASTER), jobs)
    print(f"\n{len(results)} cases in {time.perf_counter() - start:.1f} s")
    print(fuzz.table(results))
    mismatched = [c.label for c in results if c.outcome == "mismatch"]
    print(f"plant cases the default controller does not model (finite, running, estimate not valid within 1 s): {mismatched}")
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
    other = [f"{c.label}: {c.why}" for c in cases if c.outcome == "other"]
    assert not other, f"{len(other)} cases neither refused by name nor working:\n" + "\n".join(other)


def test_every_parameter_is_fuzzed_with_every_value(fuzzed, plant_md, controller_md, crane_md):
    for fmu, md in [("plant", plant_md), ("controller", controller_md), ("crane", crane_md)]:
        for name, ty in fuzz.parameters(md):
            values = [c.value for c in fuzzed if c.fmu == fmu and c.name == name]
            expected = len(fuzz.REALS if ty == "Real" else fuzz.INTEGERS) + (5 if name in fuzz.MODEL else 0)
            assert len(values) == expected, (fmu, name)


def test_model_parameters_are_fuzzed_across_their_ranges(fuzzed, plant_md, controller_md):
    # Both FMUs: the ends of each range and values inside, each refused by
    # name or working (the controller with a plant of the same value).
    for fmu, md in [("plant", plant_md), ("controller", controller_md)]:
        ranges = {v.name: (float(v.min), float(v.max)) for v in md.modelVariables if v.name in fuzz.MODEL}
        for name in fuzz.MODEL:
            values = {c.value for c in fuzzed if c.fmu == fmu and c.name == name}
            assert set(fuzz.range_values(*ranges[name])) <= values, (fmu, name)
        cases = [c for c in fuzzed if c.fmu == fmu and c.name in fuzz.MODEL]
        assert all(c.outcome in ("refused", "working", "mismatch") for c in cases), [(c.label, c.why) for c in cases if c.outcome == "other"]


def test_the_judge_tells_a_refusal_that_names_no_parameter():
    # The judge itself: a message without the name is not a refusal by name.
    assert fuzz.names_parameter("fmi2SetReal: 'Ts' = 0 is outside its range [0.0001, 1]", "Ts")
    assert fuzz.names_parameter("start pose (s_start, x_p_start, z_p_start): cable 1", "x_p_start")
    assert not fuzz.names_parameter("the start pose would leave F1 slack: its tension NaN N", "m_p")
    assert not fuzz.names_parameter("parameter 'a_b': must be positive", "a")
    names = {"m_p", "h", "Q_LQR", "R_LQR", "x_p_d_end", "z_p_d_end", "delta_p_d_end"}
    case = fuzz.Case("plant", "m_p", 1e-300, log=["3\tthe start pose would leave F1 slack"])
    fuzz.judge(case, {"set": "0", "exit": "3"}, names, closed_loop=False)
    assert case.outcome == "other"
    # A model parameter blamed on the weights or on the reference's pose.
    for message in [
        "parameter 'Q_LQR, R_LQR': with these weights the Riccati equation has no stabilising solution",
        "parameter 'x_p_d_end, z_p_d_end, delta_p_d_end': holding the platform needs a cable tension of -92.7 N",
        "parameter 'h, x_p_d_end': the model cannot hold the platform",
    ]:
        case = fuzz.Case("controller", "h", 10.0, log=[f"3\t{message}"])
        fuzz.judge(case, {"set": "0", "exit": "3"}, names, closed_loop=True)
        assert case.outcome == "other", message
    case = fuzz.Case("controller", "h", 10.0, log=["3\tparameter 'h': the controller's model cannot hold the platform"])
    fuzz.judge(case, {"set": "0", "exit": "3"}, names, closed_loop=True)
    assert (case.outcome, case.why) == ("refused", "init")
    # The reference's own field may be blamed for itself.
    case = fuzz.Case("controller", "x_p_d_end", 1e3, log=["3\tparameter 'x_p_d_end, z_p_d_end, delta_p_d_end': no pose"])
    fuzz.judge(case, {"set": "0", "exit": "3"}, names, closed_loop=True)
    assert case.outcome == "refused"


def test_the_judge_tells_an_unmodelled_plant_from_a_failure():
    loop = {"set": "0", "exit": "0", "init_cpu_s": "1e-3", "init_mb": "1", "alone_steps": "200", "alone_step_cpu_s": "1e-4",
            "alone_nonfinite": "0", "loop_steps": "200", "loop_step_cpu_s": "1e-4", "loop_nonfinite": "0", "valid_at": "none"}  # fmt: skip
    case = fuzz.Case("plant", "m_p", 1e4)
    fuzz.judge(case, dict(loop), set(), closed_loop=True)
    assert case.outcome == "mismatch"
    # The controller knows the start pose (it starts from the readings).
    case = fuzz.Case("plant", "x_p_start", 16.5)
    fuzz.judge(case, dict(loop), set(), closed_loop=True)
    assert case.outcome == "other"
    # An unmodelled plant must still run and stay finite.
    case = fuzz.Case("plant", "m_p", 1e4)
    fuzz.judge(case, {**loop, "loop_nonfinite": "3"}, set(), closed_loop=True)
    assert case.outcome == "other"
