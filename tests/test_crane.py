"""OverheadCrane, the second multibody FMU on the kit (examples/crane-fmu):
valid for fmpy, and simulated by fmpy against closed-form results.

A trolley of mass m_c free on its rail (no force, no friction) with a load
m_l on a cable of length L swings with the angular frequency
w^2 = g (m_c + m_l) / (m_c L) for small angles (the load swings about the
common centre of mass), so the period is T_0 = 2 pi sqrt(m_c L / (g (m_c + m_l))). At the amplitude
phi_0 the period follows from the conserved momentum and energy as a
quadrature: with mu = m_l / (m_c + m_l),
phi'^2 = 2 g (cos phi - cos phi_0) / (L (1 - mu cos^2 phi)) and
T = 4 int_0^phi_0 dphi / phi' (here with phi = phi_0 sin theta, which
removes the end-point singularity). The horizontal position of the centre of
mass stays where it was and the energy is conserved.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu
from scipy.integrate import quad

M_C, M_L, L, G = 10.0, 5.0, 2.0, 9.81  # the FMU's defaults


def test_the_crane_fmu_is_valid(crane_path):
    assert validate_fmu(str(crane_path)) == []
    md = read_model_description(str(crane_path))
    names = {v.name: v for v in md.modelVariables}
    for n in ["F", "x_c", "x_l", "z_l", "v_c", "T", "phi", "m_c", "m_l", "L", "phi_start", "tension_min", "rel_tol"]:
        assert n in names, n
    assert names["F"].causality == "input" and names["T"].causality == "output"


def crossings(t, x):
    """Times of the upward zero crossings of x (linear interpolation)."""
    i = np.nonzero((x[:-1] < 0) & (x[1:] >= 0))[0]
    return t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])


def period(m_c: float, phi0: float) -> float:
    """The exact swing period of the free-trolley crane at amplitude phi0."""
    mu = M_L / (m_c + M_L)

    def integrand(theta):
        phi = phi0 * math.sin(theta)
        # cos phi - cos phi0 = 2 sin((phi0 + phi)/2) sin((phi0 - phi)/2), with
        # phi0 - phi = phi0 cos^2 theta / (1 + sin theta): no cancellation,
        # and the factor cos theta cancels against the numerator's.
        half_gap = phi0 * math.cos(theta) ** 2 / (2 * (1 + math.sin(theta)))
        drop = 2 * math.sin((phi0 + phi) / 2) * math.sin(half_gap)
        rate = math.sqrt(2 * G * drop / (L * (1 - mu * math.cos(phi) ** 2)))
        return phi0 * math.cos(theta) / rate

    value, _ = quad(integrand, 0.0, math.pi / 2, epsabs=0.0, epsrel=1e-13, limit=200)
    return 4 * value


@pytest.mark.parametrize("m_c", [10.0, 40.0])
def test_small_swings_have_the_closed_form_period(crane_path, m_c):
    phi0 = 0.05
    r = simulate_fmu(
        str(crane_path),
        stop_time=20.0,
        output_interval=0.001,
        start_values={"m_c": m_c, "phi_start": phi0},
        output=["phi", "x_c", "x_l", "energy", "T", "constraint_residual"],
    )
    up = crossings(r["time"], r["phi"])
    periods = np.diff(up)
    small = 2 * math.pi * math.sqrt(m_c * L / (G * (m_c + M_L)))
    expected = period(m_c, phi0)
    err = periods.mean() / expected - 1
    print(f"\nm_c = {m_c} kg: {len(periods)} periods, mean {periods.mean():.7f} s; quadrature {expected:.7f} s "
          f"(relative {err:+.1e}); small-swing T_0 {small:.7f} s")
    assert len(periods) >= 5
    assert abs(err) < 1e-9
    assert expected > small  # a larger swing is slower
    # The centre of mass does not move sideways; energy is conserved.
    com = (m_c * r["x_c"] + M_L * r["x_l"]) / (m_c + M_L)
    assert np.ptp(com) < 1e-9
    assert np.ptp(r["energy"]) < 1e-8 * abs(r["energy"][0])
    assert r["T"].min() > 0 and np.max(r["constraint_residual"]) < 1e-10


def test_a_bad_parameter_is_refused_by_name(crane_path):
    messages = []

    def logger(*args):
        messages.append(args[-1].decode() if isinstance(args[-1], bytes) else str(args[-1]))

    with pytest.raises(FMICallException):
        simulate_fmu(str(crane_path), stop_time=1.0, start_values={"L": -1.0}, logger=logger)
    assert any("'L'" in m for m in messages), messages
