"""LEO missions of paper 001 §V from Python: the paper's setup, the result arrays and summary,
input errors raised before anything runs, and interruption by the progress callback."""

import math
import pickle

import numpy as np
import pytest

import solarsail as ss


def test_the_paper_setup_runs_and_returns_arrays_and_a_summary():
    m = ss.Mission.leo_inclination(altitude_m=700e3, a0=2e-4, days=0.25, law="srp_only", sample_days=0.05)
    r = m.run()
    for name in ["t", "a", "e", "i", "perigee_altitude"]:
        x = getattr(r, name)
        assert isinstance(x, np.ndarray) and x.dtype == np.float64 and x.shape == (len(r.t),)
        assert np.all(np.isfinite(x))
    assert r.t[0] == 0.0 and math.isclose(r.t[-1], 0.25 * 86400.0)
    assert math.isclose(r.a[0], ss.R_EARTH_PAPER_M + 700e3)
    assert np.all(np.diff(r.i) > 0)  # the law raises the inclination from the start
    s = r.summary
    assert s["end"] == "completed" and s["impact_t_s"] is None
    assert s["delta_i_rad"] == pytest.approx(r.i[-1] - r.i[0])
    assert s["switches"] >= 4 and s["evaluations"] > 0
    assert r.acceleration_tnh.shape == (len(r.t), 3)


def test_the_default_law_is_the_papers():
    # maximize di/dt subject to da/dt >= 0 and a sun-facing plate (paper 001 §III-C), the
    # attitude solved at every evaluation
    r = ss.Mission.leo_inclination(altitude_m=700e3, a0=2e-4, days=1.0, sample_days=0.1).run()
    s = r.summary
    assert s["end"] == "completed" and s["law"] == "constrained_attitude"
    assert np.all(np.diff(r.i) > 0) and s["delta_i_rad"] > 0
    assert np.all(np.diff(r.a) > -1.0)  # da/dt >= 0 (to the short-period swing of a)
    assert s["delta_a_m"] > 0
    srp = ss.Mission.leo_inclination(altitude_m=700e3, a0=2e-4, days=1.0, law="srp_only").run().summary
    assert s["law"] != srp["law"]


def test_the_averaged_mode_tracks_the_full_one():
    kw = dict(altitude_m=700e3, a0=2e-4, days=5.0, law="srp_only", atmosphere="none")
    full = ss.Mission.leo_inclination(**kw).run().summary
    avg = ss.Mission.leo_inclination(**kw, mode="averaged").run()
    assert avg.acceleration_tnh is None
    assert avg.summary["delta_i_rad"] == pytest.approx(full["delta_i_rad"], rel=0.01)
    assert avg.summary["evaluations"] * 10 < full["evaluations"]


def test_the_full_run_starts_short_where_the_law_jumps_onto_a_point_just_born():
    # from about day 30 at 700 km / 0.2 mm/s^2 the law leaves the seam for points of the
    # boundary a_t = 0 born at that instant, whose path goes as sqrt(t - t0): a first step as
    # long as the last one failed the error test about eight times in a row there (at rtol
    # 1e-10, 30 % of the steps over these 100 days were rejected, 9.5 % with the short first
    # step; 3.3 % at the default 1e-9)
    s = ss.Mission.leo_inclination(altitude_m=700e3, a0=2e-4, days=100.0).run().summary
    assert s["switches"] > 6000
    assert s["rejected_steps"] < 0.15 * s["steps"]


def test_the_averaged_modes_default_tolerance_moves_the_gains_less_than_the_mode_differs_from_the_full_run():
    # the paper's law with air, 700 km / 0.3 mm/s^2 (over the year the default's tolerance
    # moves the nine cells' gains by at most 4.1e-4 deg and 0.31 km, against the mode's own
    # 0.0021 deg and 0.54 km from the full run); over 60 days the default is 3.1e-4 deg and
    # 0.012 km from a run at 1e-10, in 517 evaluations against 1447 (of each, 369 are the
    # first revolution, run in full)
    kw = dict(altitude_m=700e3, a0=3e-4, days=60.0, mode="averaged")
    default = ss.Mission.leo_inclination(**kw).run().summary
    tight = ss.Mission.leo_inclination(**kw, averaged_rtol=1e-10).run().summary
    assert abs(default["delta_i_rad"] - tight["delta_i_rad"]) < np.radians(6.1e-4)
    assert abs(default["delta_a_m"] - tight["delta_a_m"]) < 580.0
    assert default["evaluations"] < 0.4 * tight["evaluations"]


@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(altitude_m=-10e3), "altitude_m"),
        (dict(a0=-2e-4), "a0"),
        (dict(days=float("nan")), "days"),
        (dict(days=float("inf")), "days"),
        (dict(law="best"), "law"),
        (dict(mode="fast"), "mode"),
        (dict(attitude="held", hold_s=0.0), "hold_s"),
        (dict(sample_days=0.0), "sample_days"),
        (dict(floor_altitude_m=900e3), "floor_altitude_m"),
    ],
)
def test_bad_input_names_the_argument(kwargs, name):
    with pytest.raises(ss.InvalidInputError, match=f"`{name}"):
        ss.Mission.leo_inclination(**{"days": 1.0, **kwargs})


def test_the_callback_sees_progress_and_can_interrupt():
    seen = []

    def progress(t_days):
        seen.append(t_days)
        return t_days < 1.0

    r = ss.Mission.leo_inclination(altitude_m=700e3, days=3.0).run(progress)
    assert r.summary["end"] == "interrupted"
    assert 1.0 <= r.summary["final_t_s"] / 86400.0 < 2.0
    assert seen and seen == sorted(seen)
    assert r.t[-1] <= r.summary["final_t_s"]


def test_a_keyboard_interrupt_stops_a_run_grinding_through_one_segment():
    # The SRP-only law from 185 km slides along cos theta = 0 and takes tiny steps without
    # reaching a segment's end (a simulated day): the run still looks at Python's signals
    # every half second of wall time, and a SIGINT ends it, marked as interrupted.
    import os
    import signal
    import threading
    import time

    m = ss.Mission.leo_inclination(altitude_m=185e3, a0=2e-4, days=1.0, law="srp_only")
    timer = threading.Timer(0.2, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    try:
        r = m.run()
    finally:
        timer.cancel()
    assert r.summary["end"] == "interrupted"
    assert 0.0 < r.summary["final_t_s"] < 86400.0
    # (a generous bound: the run alone would take minutes)
    assert time.perf_counter() - start < 30.0


def test_a_callback_that_raises_propagates():
    def progress(_t):
        raise RuntimeError("boom")

    with pytest.raises(RuntimeError, match="boom"):
        ss.Mission.leo_inclination(days=2.0).run(progress)


def test_nrlmsise00_atmosphere_and_sun_start():
    # NRLMSISE-00 at moderate activity against the study's table: the same SRP, other drag. The
    # SRP-only optimum faces the Sun whatever the flow, so at 400 km drag takes tens of km of
    # semi-major axis in 0.05 day (under the no-drag law, edge-on, a moves by about a
    # millimetre in a day, at the level of the integration's own error)
    kw = dict(altitude_m=400e3, a0=2e-4, days=0.05, law="srp_only")
    base = ss.Mission.leo_inclination(**kw)
    msis = ss.Mission.leo_inclination(**kw, atmosphere="nrlmsise00")
    quiet = ss.Mission.leo_inclination(**kw, atmosphere="nrlmsise00", f107=70.0, f107_average=70.0, ap=4.0)
    a, b, c = (m.run().summary for m in (base, msis, quiet))
    for s in (a, b, c):
        assert s["end"] == "completed" and s["delta_i_rad"] > 0 and s["delta_a_m"] < -1e3
    assert abs(b["delta_a_m"] - a["delta_a_m"]) > 1e3
    # quiet space weather: a thinner atmosphere, less semi-major axis lost (5 km against 43 km)
    assert abs(c["delta_a_m"]) < 0.5 * abs(b["delta_a_m"])
    # the Sun's starting longitude moves the Sun, so the gains
    a = ss.Mission.leo_inclination(400e3, 2e-4, 1.0, law="no_drag").run().summary
    moved = ss.Mission.leo_inclination(400e3, 2e-4, 1.0, law="no_drag", sun_longitude_deg=90.0).run().summary
    assert moved["delta_i_rad"] != a["delta_i_rad"]
    again = pickle.loads(pickle.dumps(quiet)).run().summary
    assert again == c


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"atmosphere": "nrlmsise00", "f107": 500.0}, "f107"),
        ({"atmosphere": "nrlmsise00", "f107_average": float("nan")}, "f107_average"),
        ({"atmosphere": "nrlmsise00", "ap": 300.0}, "ap"),
        ({"sun_longitude_deg": float("inf")}, "sun_longitude_deg"),
        ({"atmosphere": "msis"}, "atmosphere"),
    ],
)
def test_bad_atmosphere_options_are_named(kwargs, name):
    with pytest.raises(ss.InvalidInputError, match=f"`{name}`"):
        ss.Mission.leo_inclination(500e3, 2e-4, 1.0, **kwargs)
