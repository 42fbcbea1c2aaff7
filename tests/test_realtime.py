"""`python -m cablerobot.realtime`: a short paced run reports every sample
(no timing is asserted: speed is measured, not tested)."""

from __future__ import annotations

import math

from cablerobot import realtime


def test_a_paced_run_reports_latency_and_tracking(scenario_fmus):
    r = realtime.run(1.5, controller=2)
    assert r["samples"] == 150
    for part in ("latency", "wake_up", "controller_step"):
        q = r[part]
        assert 0.0 <= q["median"] <= q["p99"] <= q["p99.9"] <= q["worst"], part
    assert 0 <= r["overruns"] <= r["samples"]
    # The S3 start's -0.5 m/s is learnt in the first tenths of a second;
    # after that the platform follows the desired one (S4's figures: 22-24 cm
    # at most at the start).
    assert r["tracking_worst_after_1s"] < 0.3
    assert math.isnan(r["settled_worst"])  # no move has settled in 1.5 s
    text = realtime.report(r)
    assert "overruns" in text and "controller fmi2DoStep" in text
