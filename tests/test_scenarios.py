"""The paper's three experiments in co-simulation (`cablerobot.scenarios`:
s1_orientation, s2_sway, s3_tracking: plant and controller FMU, controller
first, 10 ms, plant noise on with noise_seed = 1), checked against the
expectations of docs/scenarios.md; and the SSP file of S3 run by fmpy's SSP
master and by Ecos.

Each scenario runs once per session (`s1_runs` ... in conftest.py, shared
with the docs check) and its tests share the arrays. Angles are compared in
degrees, on the plant's true state.
"""

from __future__ import annotations

import math
import zipfile

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from cablerobot import ssp as make_ssp
from cablerobot.scenarios import s1_orientation as s1
from cablerobot.scenarios import s2_sway as s2
from cablerobot.scenarios import s3_tracking as s3

# ---------------------------------------------------------------------------
# S1 platform orientation
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("label", list(s1.CONTROLLERS))
def test_s1_rises_monotonically_without_overshoot(s1_runs, label):
    d = np.degrees(s1_runs[label]["delta_p"])
    fall = float(np.max(np.maximum.accumulate(d) - d))
    print(f"\n{label}: largest delta_p {d.max():.3f} deg, largest fall {fall:.4f} deg")
    assert fall <= 0.05, f"{label}: delta_p falls back by {fall:.3f} deg (not monotone)"
    assert d.max() <= 5.0 + 0.1, f"{label}: delta_p overshoots to {d.max():.3f} deg"
    assert d[-1] > 4.0, f"{label}: delta_p only reaches {d[-1]:.2f} deg at 90 s"


@pytest.mark.parametrize("label", list(s1.CONTROLLERS))
@pytest.mark.parametrize("t, expected", [(10.0, 1.43), (45.0, 3.87), (80.0, 4.62)])
def test_s1_orientation_over_time(s1_runs, label, t, expected):
    got = math.degrees(s1.at(s1_runs[label], "delta_p", t))
    assert got == pytest.approx(expected, abs=0.3), f"{label}: delta_p({t} s) = {got:.2f} deg"


@pytest.mark.parametrize("label", list(s1.CONTROLLERS))
def test_s1_centre_of_gravity_shifts_towards_minus_x(s1_runs, label):
    r = s1_runs[label]
    shift = 100 * (r["x_p"][-1] - r["x_p"][0])
    # docs/scenarios.md: about -1.6 cm once at 5 deg; at 90 s delta_p is ~4.7 deg
    assert -2.1 < shift < -1.1, f"{label}: x_p shift {shift:.2f} cm"


def test_s1_both_controllers_give_nearly_the_same_curves(s1_runs):
    a, b = (np.degrees(r["delta_p"]) for r in s1_runs.values())
    diff = float(np.max(np.abs(a - b)))
    print(f"\nlargest difference Maggi/QR against descriptor LQR: {diff:.2e} deg")
    assert diff <= 0.25


# ---------------------------------------------------------------------------
# S2 sway damping
# ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def s2_energies(s2_runs):
    runs = s2_runs
    return runs, {label: s2.energies(r) for label, r in runs.items()}


@pytest.mark.parametrize("label", list(s2.CONTROLLERS))
def test_s2_excitation_sway(s2_energies, label):
    sway = s2_energies[1][label]["sway"]
    assert 6.5 <= sway <= 8.5, f"{label}: largest sway before t_on {sway:.2f} deg"


@pytest.mark.parametrize("label", list(s2.CONTROLLERS))
def test_s2_sway_is_damped(s2_energies, label):
    e = s2_energies[1][label]
    assert e["phi_end"] < 0.2 * e["sway"], f"{label}: still {e['phi_end']:.2f} deg of sway over the last 5 s"


def test_s2_manual_excitation_then_hold_until_t_on(s2_energies):
    for label, r in s2_energies[0].items():
        t = r["t"]
        assert np.all(r["u_s"][t < 2.0 - 1e-9] == -0.5), f"{label}: u_s is not the manual -0.5 m/s before 2 s"
        assert np.all(r["u_s"][(t >= 2.0 - 1e-9) & (t < 5.5 - 1e-9)] == 0.0), f"{label}: u_s not 0 before t_on"
        assert np.any(r["u_s"][t >= 5.5 - 1e-9] != 0.0), f"{label}: the controller never acts"


def test_s2_ode_controller_uses_more_input_energy(s2_energies):
    e = s2_energies[1]
    ratio = e["ODE-based"]["E_u"] / e["DAE-based"]["E_u"]
    print(f"\nE_u: DAE {e['DAE-based']['E_u']:.4f}, ODE {e['ODE-based']['E_u']:.4f}, ratio {ratio:.2f}")
    assert 2.0 <= ratio <= 5.0


def test_s2_dae_controller_leaves_more_sway(s2_energies):
    e = s2_energies[1]
    ratio = e["DAE-based"]["E_phi"] / e["ODE-based"]["E_phi"]
    print(f"\nE_phi: DAE {e['DAE-based']['E_phi']:.5f}, ODE {e['ODE-based']['E_phi']:.5f}, ratio {ratio:.2f}")
    assert 1.3 <= ratio <= 4.5


# ---------------------------------------------------------------------------
# S3 trajectory tracking
# ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def s3_summary(s3_runs):
    runs = s3_runs
    return runs, {label: s3.summary(r) for label, r in runs.items()}


def test_s3_feedforward_alone_keeps_swinging(s3_summary):
    late = s3_summary[1]["feedforward only"]["late"]
    assert late > 0.05, f"feedforward only: largest error at 15-20 s {100 * late:.1f} cm (expected undamped)"


@pytest.mark.parametrize("label", ["LTI", "LTV", "online"])
def test_s3_feedback_tracks(s3_summary, label):
    late = s3_summary[1][label]["late"]
    assert late < 0.005, f"{label}: largest error at 15-20 s {1000 * late:.2f} mm"


def test_s3_ltv_cost_not_larger_than_lti(s3_summary):
    s = s3_summary[1]
    print(f"\nJ: LTI {s['LTI']['J']:.4f}, LTV {s['LTV']['J']:.4f}")
    print(f"position RMS: LTI {100 * s['LTI']['rms']:.2f} cm, LTV {100 * s['LTV']['rms']:.2f} cm (not asserted)")
    print(f"largest tilt error: LTI {s['LTI']['tilt']:.2f} deg, LTV {s['LTV']['tilt']:.2f} deg")
    assert s["LTV"]["J"] <= s["LTI"]["J"]


def test_s3_online_design_works_along_the_reference(s3_summary):
    """Mode 5 designs at every sample's desired state: at the final point it
    is the LTI design, along the move it sees the local linearisation like
    LTV, without LTV's look-ahead. Its cost is reported; it must track (see
    test_s3_feedback_tracks) and stay within the LTI-LTV range widened by
    10 %."""
    s = s3_summary[1]
    j = {k: s[k]["J"] for k in ("LTI", "LTV", "online")}
    print(f"\nJ: LTI {j['LTI']:.4f}, LTV {j['LTV']:.4f}, online {j['online']:.4f}; RMS online {100 * s['online']['rms']:.2f} cm")
    lo, hi = min(j["LTI"], j["LTV"]), max(j["LTI"], j["LTV"])
    assert 0.9 * lo <= j["online"] <= 1.1 * hi


def test_s3_reference_ends_at_the_target(s3_summary):
    for r in s3_summary[0].values():
        assert r["x_p_d"][-1] == pytest.approx(6.0, abs=1e-9) and r["z_p_d"][-1] == pytest.approx(6.0, abs=1e-9)
        assert r["x_p_d"][0] == pytest.approx(4.0, abs=1e-9) and r["z_p_d"][0] == pytest.approx(4.0, abs=1e-9)


# ---------------------------------------------------------------------------
# S3 as an SSP file, run by fmpy.ssp
# ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def ssp_file(scenario_fmus, tmp_path_factory):
    return make_ssp.build(tmp_path_factory.mktemp("ssp") / "CableRobotS3.ssp")


def test_ssp_archive_layout(ssp_file):
    with zipfile.ZipFile(ssp_file) as z:
        names = set(z.namelist())
        ssd = z.read("SystemStructure.ssd").decode()
    assert {"SystemStructure.ssd", "resources/CableRobotPlant.fmu", "resources/CableRobotController.fmu"} <= names
    ssd_model, params = make_ssp.bound_parameters(ssp_file)  # parses and validates against the SSP 1.0 schema
    names = {p.name: p.value for p in params.parameters}
    assert float(names["plant.v_x_p_start"]) == -0.5 and int(names["controller.controller"]) == 2
    assert float(names["controller.x_p_d_end"]) == 6.0 and float(names["controller.t_ref_duration"]) == 10.0
    assert 'startElement="controller" startConnector="u_s" endElement="plant" endConnector="u_s"' in ssd
    assert 'startElement="plant" startConnector="F1_meas" endElement="controller" endConnector="F1_meas"' in ssd


def test_ssp_runs_in_fmpy_and_reaches_the_target(ssp_file):
    """fmpy's SSP master (0.3.32) sets every connector to 0.0 before its
    first step and exchanges values only after all components have stepped,
    so the controller's first sample sees all sensors at 0 and the plant gets
    each command one step later than in docs/scenarios.md. The loop must survive
    both and still reach the target."""
    try:
        result = make_ssp.simulate(ssp_file)
    except FMICallException as e:
        pytest.fail(f"fmpy.ssp.simulate_ssp failed: {e} (see the FMUs' log above)", pytrace=False)
    t = result["time"]
    assert t[1] - t[0] == pytest.approx(0.01)
    x, z = result["plant.x_p"][-1], result["plant.z_p"][-1]
    late = t >= 15.0
    swing = np.max(np.hypot(result["plant.x_p"][late] - 6.0, result["plant.z_p"][late] - 6.0))
    print(f"\nfmpy.ssp: t = {t[-1] + 0.01:.2f} s, x_p = {x:.4f} m, z_p = {z:.4f} m, largest error at 15-20 s {1000 * swing:.1f} mm")
    assert abs(x - 6.0) < 0.02 and abs(z - 6.0) < 0.02, f"platform at ({x:.3f}, {z:.3f}) at 20 s"
    assert swing < 0.02


def test_ssp_runs_in_ecos_with_one_parameter_set_for_both(ssp_file):
    """A second SSP reader: Ecos applies a parameter set by name to every
    component (`--parameterSet S3`); both components must get theirs."""
    from ecospy import EcosSimulation

    with EcosSimulation(ssp_path=str(ssp_file), step_size=0.01) as sim:
        sim.init(parameter_set=make_ssp.PARAMETER_SET)
        # Parameters of both FMUs were applied: the plant starts at S3's
        # pose, the controller's reference is S3's.
        assert sim.get_real("plant::x_p") == pytest.approx(4.0)
        assert sim.get_real("plant::v_x_p") == pytest.approx(-0.5)
        assert sim.get_real("controller::t_ref_duration") == pytest.approx(10.0)
        assert sim.get_real("controller::x_p_d_end") == pytest.approx(6.0)
        sim.step_until(20.0)
        x, z = sim.get_real("plant::x_p"), sim.get_real("plant::z_p")
    print(f"\nEcos: x_p = {x:.4f} m, z_p = {z:.4f} m at 20 s")
    assert abs(x - 6.0) < 0.02 and abs(z - 6.0) < 0.02
